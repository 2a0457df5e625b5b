// The observations page against a scripted link (no machine): the search, the form's
// observation as sent, the add's reply shown, the visibility and the preview delivered from
// the worker thread (only the newest request's). The real machine is in
// observations_page_e2e_test.
#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTest>
#include <QTreeWidget>

#include "core/sky/UtcTime.hpp"
#include "tests/ui/observations_scripted_link.hpp"
#include "ui/observations/ObservationsPage.hpp"

namespace m3::ui {
namespace {

using service::QueueAction;
using test::ScriptedLink;

template <typename Pred>
bool waitUntil(double timeoutS, Pred pred) {
    for (int k = 0; k < static_cast<int>(timeoutS * 100.0); ++k) {
        if (pred()) return true;
        QTest::qWait(10);
    }
    return pred();
}

double utc(const char* text) {
    double t = 0.0;
    std::string error;
    EXPECT_TRUE(sky::parseIso8601(text, t, error)) << error;
    return t;
}

class ObservationsPageScripted : public ::testing::Test {
  protected:
    void SetUp() override {
        catalogue_.load(sky::defaultCataloguePath());
        service::ServiceSnapshot s{};
        s.state = SupervisorState::Homed;
        s.utcUnixS = utc("2026-12-18T01:00:00Z");
        link_.set(s, {});
        client_ = std::make_unique<MachineClient>(link_);
        client_->setPollIntervalMs(10);
        page_ = std::make_unique<ObservationsPage>(*client_, catalogue_);
        page_->resize(1200, 800);
        page_->show();
        ASSERT_TRUE(waitUntil(3.0, [&] { return client_->haveSnapshot(); }));
    }
    template <typename T>
    T* find(const char* name) {
        T* w = page_->findChild<T*>(QString::fromLatin1(name));
        EXPECT_NE(w, nullptr) << name;
        return w;
    }
    void type(const char* name, const QString& text) {
        auto* e = find<QLineEdit>(name);
        e->clear();
        QTest::keyClicks(e, text);
    }
    void choose(const char* combo, const QString& text) {
        auto* c = find<QComboBox>(combo);
        const int k = c->findText(text);
        ASSERT_GE(k, 0) << text.toStdString();
        c->setCurrentIndex(k);
    }
    QStringList shownSources() {
        QStringList out;
        auto* list = find<QTreeWidget>("sourceList");
        for (int k = 0; k < list->topLevelItemCount(); ++k)
            if (!list->topLevelItem(k)->isHidden()) out << list->topLevelItem(k)->text(0);
        return out;
    }
    std::vector<service::Command> adds() {
        std::vector<service::Command> out;
        for (const service::Command& c : link_.commands())
            if (c.kind == service::Command::Kind::Queue && c.queue == QueueAction::Add)
                out.push_back(c);
        return out;
    }

    sky::Catalogue catalogue_;
    ScriptedLink link_;
    std::unique_ptr<MachineClient> client_;
    std::unique_ptr<ObservationsPage> page_;
};

TEST_F(ObservationsPageScripted, TheSearchFiltersByNameCoordinatesTypeAndNotes) {
    EXPECT_EQ(shownSources().size(), static_cast<qsizetype>(catalogue_.entries().size()));
    type("sourceSearch", QStringLiteral("3c-286"));  // as the catalogue matches names
    EXPECT_EQ(shownSources(), QStringList{QStringLiteral("3C 286")});
    type("sourceSearch", QStringLiteral("pulsar"));
    EXPECT_GE(shownSources().size(), 4);
    for (const QString& name : shownSources()) EXPECT_TRUE(name.startsWith(QStringLiteral("PSR")));
    type("sourceSearch", QStringLiteral("202.78"));  // its RA
    EXPECT_EQ(shownSources(), QStringList{QStringLiteral("3C 286")});
    type("sourceSearch", QStringLiteral("polarisation calibrator"));  // words of its notes
    EXPECT_EQ(shownSources(), QStringList{QStringLiteral("3C 286")});
    type("sourceSearch", QStringLiteral("no such source"));
    EXPECT_TRUE(shownSources().isEmpty());
    EXPECT_FALSE(page_->selectSource(QStringLiteral("3C 286")));  // hidden: not selectable
}

TEST_F(ObservationsPageScripted, TheFormSendsTheObservationItDescribes) {
    EXPECT_FALSE(find<QPushButton>("addToQueue")->isEnabled());  // nothing selected
    EXPECT_FALSE(find<QPushButton>("previewPath")->isEnabled());
    ASSERT_TRUE(page_->selectSource(QStringLiteral("3C 286")));
    EXPECT_TRUE(find<QPushButton>("addToQueue")->isEnabled());

    // The default: track, 60 s, starting the margin after the machine's UTC (not the PC's).
    QTest::mouseClick(find<QPushButton>("addToQueue"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(2.0, [&] { return adds().size() == 1; }));
    obs::Observation o = adds().back().observation;
    EXPECT_EQ(o.source.name, "3C 286");
    EXPECT_DOUBLE_EQ(o.source.raDeg, catalogue_.find("3C 286")->coordinates.raDeg);
    EXPECT_EQ(o.mode, obs::Mode::Track);
    EXPECT_DOUBLE_EQ(o.durationS, 60.0);
    ASSERT_TRUE(o.startUnixS.has_value());
    EXPECT_DOUBLE_EQ(*o.startUnixS, utc("2026-12-18T01:02:00Z"));

    // On-off at a UTC instant, its parameters.
    choose("modeCombo", QStringLiteral("On-off"));
    choose("startKind", QStringLiteral("At UTC"));
    type("startUtc", QStringLiteral("2026-12-18T09:05:00+08:00"));
    find<QDoubleSpinBox>("duration")->setValue(90.0);
    find<QDoubleSpinBox>("offOffset")->setValue(-0.3);
    choose("offFrame", QStringLiteral("Az/El"));
    find<QSpinBox>("cycles")->setValue(3);
    QTest::mouseClick(find<QPushButton>("addToQueue"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(2.0, [&] { return adds().size() == 2; }));
    o = adds().back().observation;
    EXPECT_EQ(o.mode, obs::Mode::OnOff);
    EXPECT_DOUBLE_EQ(*o.startUnixS, utc("2026-12-18T01:05:00Z"));
    EXPECT_DOUBLE_EQ(o.durationS, 90.0);
    EXPECT_DOUBLE_EQ(o.onOff.offsetDeg, -0.3);
    EXPECT_EQ(o.onOff.frame, obs::OffsetFrame::Horizontal);
    EXPECT_EQ(o.onOff.cycles, 3);

    // An OTF map as soon as visible.
    choose("modeCombo", QStringLiteral("OTF map"));
    choose("startKind", QStringLiteral("As soon as visible"));
    find<QDoubleSpinBox>("mapWidth")->setValue(0.2);
    find<QDoubleSpinBox>("mapHeight")->setValue(0.1);
    find<QDoubleSpinBox>("rowSpacing")->setValue(0.05);
    find<QDoubleSpinBox>("scanSpeed")->setValue(0.005);
    choose("mapFrame", QStringLiteral("RA/Dec"));
    QTest::mouseClick(find<QPushButton>("addToQueue"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(2.0, [&] { return adds().size() == 3; }));
    o = adds().back().observation;
    EXPECT_EQ(o.mode, obs::Mode::Otf);
    EXPECT_FALSE(o.startUnixS.has_value());
    EXPECT_DOUBLE_EQ(o.otf.widthDeg, 0.2);
    EXPECT_DOUBLE_EQ(o.otf.heightDeg, 0.1);
    EXPECT_DOUBLE_EQ(o.otf.rowSpacingDeg, 0.05);
    EXPECT_DOUBLE_EQ(o.otf.scanSpeedDegPerS, 0.005);
    EXPECT_EQ(o.otf.frame, obs::OffsetFrame::Equatorial);

    // Refused by the page itself, nothing sent: an off offset of 0, a start without a zone.
    choose("modeCombo", QStringLiteral("On-off"));
    find<QDoubleSpinBox>("offOffset")->setValue(0.0);
    QTest::mouseClick(find<QPushButton>("addToQueue"), Qt::LeftButton);
    EXPECT_TRUE(page_->addStatusText().contains(QStringLiteral("Off offset")));
    find<QDoubleSpinBox>("offOffset")->setValue(1.0);
    choose("startKind", QStringLiteral("At UTC"));
    type("startUtc", QStringLiteral("2026-12-18T01:05:00"));
    QTest::mouseClick(find<QPushButton>("addToQueue"), Qt::LeftButton);
    EXPECT_TRUE(page_->addStatusText().startsWith(QStringLiteral("Start:")));
    QTest::qWait(200);
    EXPECT_EQ(adds().size(), 3u);
}

TEST_F(ObservationsPageScripted, TheAddsReplyIsShownWithTheCoresReason) {
    link_.replyWith([](const service::Command& c) {
        service::CommandReply r;
        r.accepted = c.observation.durationS < 100.0;
        r.id = r.accepted ? 7 : 0;
        if (!r.accepted)
            r.reason =
                "outside the workspace: cable robot: tension on cable 3 under 200 N, on "
                "source at 02:10 into the observation";
        return r;
    });
    ASSERT_TRUE(page_->selectSource(QStringLiteral("Cas A")));
    qint64 added = 0;
    QString refused;
    QObject::connect(page_.get(), &ObservationsPage::observationAdded,
                     [&](qint64 id) { added = id; });
    QObject::connect(page_.get(), &ObservationsPage::addRefused,
                     [&](const QString& r) { refused = r; });
    find<QDoubleSpinBox>("duration")->setValue(600.0);
    QTest::mouseClick(find<QPushButton>("addToQueue"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(2.0, [&] { return !refused.isEmpty(); }));
    EXPECT_TRUE(page_->addStatusText().startsWith(QStringLiteral("Refused")));
    EXPECT_TRUE(page_->addStatusText().contains(QStringLiteral("tension on cable 3 under 200 N")));
    EXPECT_TRUE(page_->addStatusText().contains(QStringLiteral("Cas A")));
    find<QDoubleSpinBox>("duration")->setValue(30.0);
    QTest::mouseClick(find<QPushButton>("addToQueue"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(2.0, [&] { return added != 0; }));
    EXPECT_EQ(added, 7);
    EXPECT_TRUE(page_->addStatusText().startsWith(QStringLiteral("Added observation 7")));
}

TEST_F(ObservationsPageScripted, ASourceByCoordinatesJoinsTheListSelectedOrSaysWhyNot) {
    const int before = find<QTreeWidget>("sourceList")->topLevelItemCount();
    type("coordName", QStringLiteral("my field"));
    type("coordRa", QStringLiteral("12:30:00"));
    type("coordDec", QStringLiteral("30"));
    QTest::mouseClick(find<QPushButton>("coordAdd"), Qt::LeftButton);
    EXPECT_TRUE(page_->coordinateErrorText().contains(QStringLiteral("RA")));
    EXPECT_EQ(find<QTreeWidget>("sourceList")->topLevelItemCount(), before);
    EXPECT_FALSE(page_->selectedSource().has_value());
    type("coordRa", QStringLiteral("187.5"));
    QTest::keyClick(find<QLineEdit>("coordRa"), Qt::Key_Return);
    EXPECT_TRUE(page_->coordinateErrorText().isEmpty());
    EXPECT_EQ(find<QTreeWidget>("sourceList")->topLevelItemCount(), before + 1);
    ASSERT_TRUE(page_->selectedSource().has_value());
    EXPECT_EQ(page_->selectedSource()->name, "my field");
    EXPECT_DOUBLE_EQ(page_->selectedSource()->raDeg, 187.5);
    EXPECT_DOUBLE_EQ(page_->selectedSource()->decDeg, 30.0);
}

TEST_F(ObservationsPageScripted, OnlyTheNewestSelectionsVisibilityIsShownAndThePreviewIsEmitted) {
    QStringList shown;
    QObject::connect(page_.get(), &ObservationsPage::visibilityShown,
                     [&](const QString& name) { shown << name; });
    ASSERT_TRUE(page_->selectSource(QStringLiteral("Cas A")));
    ASSERT_TRUE(page_->selectSource(QStringLiteral("3C 286")));  // before Cas A's came back
    ASSERT_TRUE(waitUntil(10.0, [&] { return !shown.isEmpty(); }));
    QTest::qWait(500);
    EXPECT_EQ(shown, QStringList{QStringLiteral("3C 286")});
    const VisibilityCurve& c = page_->visibilityPlot()->curve();
    EXPECT_EQ(c.source.name, "3C 286");
    EXPECT_DOUBLE_EQ(c.nowUnixS, utc("2026-12-18T01:00:00Z"));  // the machine's UTC
    EXPECT_NEAR(c.elevationDeg.front(), link_.sky().observe(c.source, c.timesUnixS.front()).elDeg,
                1e-9);
    EXPECT_TRUE(find<QLabel>("visibilitySummary")->text().contains(QStringLiteral("3C 286")));

    std::vector<Vec3> path;
    QObject::connect(page_.get(), &ObservationsPage::previewPath,
                     [&](const std::vector<Vec3>& p) { path = p; });
    choose("startKind", QStringLiteral("At UTC"));
    type("startUtc", QStringLiteral("2026-12-18T01:10:00Z"));
    find<QDoubleSpinBox>("duration")->setValue(30.0);
    QTest::mouseClick(find<QPushButton>("previewPath"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(10.0, [&] { return !path.empty(); }))
        << page_->previewStatusText().toStdString();
    const Config& config = link_.config();
    const Vec3 expected =
        sky::feedForAxis(config.reflector,
                         link_.sky().observe(c.source, utc("2026-12-18T01:10:00Z")).axis)
            .positionM;
    EXPECT_LT((path.front() - expected).norm(), 3e-3);
    EXPECT_TRUE(link_.commands().empty());  // a preview sends nothing to the machine

    // A preview that cannot be made says why and emits nothing.
    path.clear();
    choose("modeCombo", QStringLiteral("OTF map"));
    find<QDoubleSpinBox>("mapHeight")->setValue(0.1);
    find<QDoubleSpinBox>("rowSpacing")->setValue(0.2);
    QTest::mouseClick(find<QPushButton>("previewPath"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(
        10.0, [&] { return page_->previewStatusText().startsWith(QStringLiteral("No path")); }));
    EXPECT_TRUE(page_->previewStatusText().contains(QStringLiteral("row spacing")));
    EXPECT_TRUE(path.empty());
}

}  // namespace
}  // namespace m3::ui
