// The observations page clicked through end to end on the simulators (the real machine service,
// its simulated world in real time): select a source, add it, run the queue, see it observing
// and then completed; a second one held, resumed and aborted (with the confirm step); refused
// adds and coordinates showing their reasons; the queue reordered by buttons and by a drop.
// What is asserted is what the window shows (the table's texts, the labels).
//
// One service for the whole program (homing takes 18 s of real time): the tests run in order
// and each leaves the queue stopped with nothing active. About two and a half minutes of wall
// time, most of it the machine's own (homing, slews, preadjustments, the 25 s track).
#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTest>
#include <QTreeWidget>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "app/service/MachineService.hpp"
#include "core/sky/Catalogue.hpp"
#include "core/sky/UtcTime.hpp"
#include "tests/core/ObservationFixtures.hpp"
#include "tests/core/ScratchFiles.hpp"
#include "tests/integration/SessionFixture.hpp"
#include "ui/observations/ObservationsPage.hpp"

namespace m3::ui {
namespace {

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new test::ScratchFiles("m3-observations-page"));

/// Processes events until pred holds (true) or timeoutS of wall time pass (false).
template <typename Pred>
bool waitUntil(double timeoutS, Pred pred) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < static_cast<qint64>(timeoutS * 1000.0)) {
        if (pred()) return true;
        QTest::qWait(20);
    }
    return pred();
}

/// 3C 48 (dec 33.16 deg) transits about a degree from the zenith of the field model's site
/// (latitude 34.12): the service's UTC starts a minute before its transit on 2026-12-18, so
/// the slew from the zenith, where the machine powers up, is short and the source high.
double transitOf3C48(const sky::SkyModel& sky, const sky::SourceCoordinates& source) {
    double t0 = 0.0;
    std::string error;
    EXPECT_TRUE(sky::parseIso8601("2026-12-18T00:00:00Z", t0, error)) << error;
    double best = t0, bestEl = -90.0;
    for (double t = t0; t < t0 + 86400.0; t += 60.0) {
        const double el = sky.observe(source, t).elDeg;
        if (el > bestEl) {
            bestEl = el;
            best = t;
        }
    }
    return best;
}

class ObservationsPageOnTheSimulators : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        catalogue_ = new sky::Catalogue;
        catalogue_->load(sky::defaultCataloguePath());
        const sky::CatalogueEntry* e = catalogue_->find("3C 48");
        ASSERT_NE(e, nullptr);
        const Config& config = test::shippedFiftyMetreModel();
        const sky::SkyModel sky(config);
        transitUnixS_ = transitOf3C48(sky, e->coordinates);
        app::MachineServiceOptions options;
        options.session.seed = 3;
        options.utcStartUnixS = transitUnixS_ - 60.0;
        options.queuePath = (test::ScratchFiles::freshDir("queue") / "queue.sqlite").string();
        service_ = new app::MachineService(config, sim::loadSimSettings(test::defaultConfigPath()),
                                           options);
        service_->start();
        client_ = new MachineClient(*service_);
        page_ = new ObservationsPage(*client_, *catalogue_);
        page_->resize(1400, 900);
        page_->show();
        std::string reason;
        const auto t0 = std::chrono::steady_clock::now();
        brought_ = service_->bringUp(reason);
        std::printf("  bring-up %s in %.1f s %s\n", brought_ ? "done" : "FAILED",
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                    reason.c_str());
    }
    static void TearDownTestSuite() {
        delete page_;
        delete client_;
        service_->stop();
        delete service_;
        delete catalogue_;
    }
    void SetUp() override {
        ASSERT_TRUE(brought_);
        ASSERT_TRUE(waitUntil(5.0, [] { return client_->haveSnapshot(); }));
    }

    template <typename T>
    static T* find(const char* name) {
        T* w = page_->findChild<T*>(QString::fromLatin1(name));
        EXPECT_NE(w, nullptr) << name;
        return w;
    }
    static void click(const char* button) {
        QPushButton* b = find<QPushButton>(button);
        ASSERT_TRUE(b->isEnabled()) << button << " is disabled";
        QTest::mouseClick(b, Qt::LeftButton);
    }
    static void type(const char* lineEdit, const QString& text) {
        QLineEdit* e = find<QLineEdit>(lineEdit);
        e->clear();
        QTest::keyClicks(e, text);
    }
    static void choose(const char* combo, const QString& itemText) {
        QComboBox* c = find<QComboBox>(combo);
        const int k = c->findText(itemText);
        ASSERT_GE(k, 0) << itemText.toStdString();
        c->setCurrentIndex(k);
    }
    /// Clicks the list's row of that name (it must be shown by the filter).
    static void clickSource(const QString& name) {
        auto* list = find<QTreeWidget>("sourceList");
        const QList<QTreeWidgetItem*> items = list->findItems(name, Qt::MatchExactly, 0);
        ASSERT_FALSE(items.isEmpty()) << name.toStdString();
        ASSERT_FALSE(items.front()->isHidden()) << name.toStdString();
        list->scrollToItem(items.front());
        const QRect r = list->visualItemRect(items.front());
        QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, r.center());
        ASSERT_TRUE(items.front()->isSelected()) << name.toStdString();
    }
    /// Adds what the form says; returns the new entry's id (0: refused).
    static std::int64_t addFromForm(double timeoutS = 15.0) {
        qint64 added = 0;
        QString refusedReason;
        bool refused = false;
        const QMetaObject::Connection a = QObject::connect(
            page_, &ObservationsPage::observationAdded, [&](qint64 id) { added = id; });
        const QMetaObject::Connection r =
            QObject::connect(page_, &ObservationsPage::addRefused, [&](const QString& why) {
                refused = true;
                refusedReason = why;
            });
        click("addToQueue");
        EXPECT_TRUE(waitUntil(timeoutS, [&] { return added != 0 || refused; }));
        QObject::disconnect(a);
        QObject::disconnect(r);
        return added;
    }
    static QueueView& queue() { return *page_->queueView(); }
    /// What the window says about the runner, for failure messages.
    static std::string runnerShown() {
        return find<QLabel>("runnerStatus")->text().toStdString() + " | pick planned in at most " +
               std::to_string(client_->snapshot().timing.pickPlanMsMax) + " ms";
    }
    /// Leaves the machine as the next test expects it: nothing active, the queue stopped.
    void TearDown() override {
        if (service_ == nullptr || !brought_) return;
        app::ServiceSnapshot s;
        if (service_->latest(s) && s.activeId != 0)
            service_->submit(service::Command::queueAction(service::QueueAction::Abort)).get();
        service_->submit(service::Command::queueAction(service::QueueAction::Stop)).get();
        waitUntil(5.0, [] {
            return !client_->snapshot().queueRunning && client_->snapshot().activeId == 0;
        });
    }
    static QString stateOf(std::int64_t id) { return queue().stateText(id); }

    static inline sky::Catalogue* catalogue_ = nullptr;
    static inline app::MachineService* service_ = nullptr;
    static inline MachineClient* client_ = nullptr;
    static inline ObservationsPage* page_ = nullptr;
    static inline double transitUnixS_ = 0.0;
    static inline bool brought_ = false;
};

TEST_F(ObservationsPageOnTheSimulators, SelectAddRunObservingCompleted) {
    // Search: the filter keeps 3C 48 and hides the rest of what does not match.
    // Nothing selected yet: nothing to add or preview.
    EXPECT_FALSE(find<QPushButton>("addToQueue")->isEnabled());
    EXPECT_FALSE(find<QPushButton>("previewPath")->isEnabled());
    type("sourceSearch", QStringLiteral("3c48"));
    auto* list = find<QTreeWidget>("sourceList");
    int shown = 0;
    for (int k = 0; k < list->topLevelItemCount(); ++k)
        if (!list->topLevelItem(k)->isHidden()) ++shown;
    EXPECT_EQ(shown, 1);
    EXPECT_TRUE(list->findItems(QStringLiteral("3C 286"), Qt::MatchExactly).front()->isHidden());
    type("sourceSearch", QStringLiteral("flux_calibrator"));  // by its type
    EXPECT_FALSE(list->findItems(QStringLiteral("3C 286"), Qt::MatchExactly).front()->isHidden());
    EXPECT_TRUE(list->findItems(QStringLiteral("Cas A"), Qt::MatchExactly).front()->isHidden());
    type("sourceSearch", QStringLiteral("3C 48"));
    clickSource(QStringLiteral("3C 48"));

    // Its visibility arrives from the worker thread: the curve is the service's sky's.
    VisibilityPlot* plot = page_->visibilityPlot();
    ASSERT_TRUE(
        waitUntil(10.0, [&] { return plot->hasCurve() && plot->curve().source.name == "3C 48"; }));
    const VisibilityCurve& c = plot->curve();
    EXPECT_DOUBLE_EQ(c.limitElevationDeg, 90.0 - client_->config().reflector.maxZenithDeg);
    for (std::size_t k : {std::size_t{0}, c.timesUnixS.size() / 2, c.timesUnixS.size() - 1})
        EXPECT_NEAR(c.elevationDeg[k],
                    client_->link().sky().observe(c.source, c.timesUnixS[k]).elDeg, 1e-9);
    EXPECT_NEAR(c.nowUnixS, client_->snapshot().utcUnixS, 5.0);  // the machine's UTC, not ours
    ASSERT_FALSE(c.windows.empty());
    EXPECT_LE(c.windows.front().startUnixS, c.nowUnixS);  // visible now
    EXPECT_TRUE(find<QLabel>("visibilitySummary")->text().contains(QStringLiteral("observable")));

    // The form's defaults: track, now + the margin from the machine's UTC.
    EXPECT_EQ(find<QComboBox>("modeCombo")->currentText(), QStringLiteral("Track"));
    EXPECT_EQ(find<QComboBox>("startKind")->currentText(), QStringLiteral("Now + margin"));
    {
        double shownStart = 0.0;
        std::string error;
        ASSERT_TRUE(
            sky::parseIso8601(find<QLineEdit>("startUtc")->text().toStdString(), shownStart, error))
            << error;
        EXPECT_NEAR(shownStart, client_->snapshot().utcUnixS + 120.0, 3.0);
    }

    // The preview's path is on the focal sphere, where the sky puts 3C 48's feed.
    std::vector<Vec3> path;
    QObject::connect(page_, &ObservationsPage::previewPath,
                     [&](const std::vector<Vec3>& p) { path = p; });
    choose("startKind", QStringLiteral("As soon as visible"));
    find<QDoubleSpinBox>("duration")->setValue(25.0);
    click("previewPath");
    ASSERT_TRUE(waitUntil(10.0, [&] { return !path.empty(); }))
        << page_->previewStatusText().toStdString();
    const Config& config = client_->config();
    for (const Vec3& q : path)
        EXPECT_NEAR((q - config.reflector.centreM).norm(), config.reflector.focalRadiusM(), 1e-3);
    const Vec3 sky3C48 =
        sky::feedForAxis(config.reflector,
                         client_->link().sky().observe(c.source, client_->snapshot().utcUnixS).axis)
            .positionM;
    EXPECT_LT((path.front() - sky3C48).norm(), 0.05);
    EXPECT_TRUE(page_->previewStatusText().contains(QStringLiteral("3D view")));

    // Add: the table shows it queued.
    const std::int64_t id = addFromForm();
    ASSERT_NE(id, 0) << page_->addStatusText().toStdString();
    EXPECT_TRUE(page_->addStatusText().contains(QStringLiteral("Added observation")));
    ASSERT_TRUE(waitUntil(5.0, [&] { return stateOf(id) == QStringLiteral("Queued"); }));
    const int row = queue().rowOf(id);
    EXPECT_EQ(queue().table()->item(row, QueueView::Source)->text(), QStringLiteral("3C 48"));
    EXPECT_EQ(queue().table()->item(row, QueueView::Mode)->text(), QStringLiteral("track"));
    EXPECT_EQ(queue().table()->item(row, QueueView::Position)->text(), QStringLiteral("1"));
    EXPECT_FALSE(queue().table()->item(row, QueueView::PlannedStart)->text().isEmpty());
    // Nothing runs yet: hold, resume and abort are off; run is on.
    EXPECT_FALSE(find<QPushButton>("queueHold")->isEnabled());
    EXPECT_FALSE(find<QPushButton>("queueResume")->isEnabled());
    EXPECT_FALSE(find<QPushButton>("queueAbort")->isEnabled());
    EXPECT_FALSE(find<QPushButton>("queueStop")->isEnabled());

    // Run: slewing / preadjusting, then observing, then completed.
    QElapsedTimer wall;
    wall.start();
    click("queueRun");
    ASSERT_TRUE(waitUntil(5.0, [] { return find<QPushButton>("queueStop")->isEnabled(); }));
    EXPECT_FALSE(find<QPushButton>("queueRun")->isEnabled());
    ASSERT_TRUE(waitUntil(120.0, [&] { return stateOf(id) == QStringLiteral("Observing"); }))
        << stateOf(id).toStdString() << " " << queue().reasonText(id).toStdString() << " "
        << runnerShown();
    std::printf("  observing %.1f s after Run (%s)\n", static_cast<double>(wall.elapsed()) / 1000.0,
                runnerShown().c_str());
    EXPECT_TRUE(find<QPushButton>("queueHold")->isEnabled());
    EXPECT_TRUE(find<QPushButton>("queueAbort")->isEnabled());
    EXPECT_TRUE(find<QLabel>("runnerStatus")->text().contains(QStringLiteral("Queue running")));
    ASSERT_TRUE(waitUntil(90.0, [&] { return stateOf(id) == QStringLiteral("Completed"); }))
        << stateOf(id).toStdString() << " " << queue().reasonText(id).toStdString();
    std::printf("  completed %.1f s after Run: %s\n", static_cast<double>(wall.elapsed()) / 1000.0,
                queue().reasonText(id).toStdString().c_str());
    EXPECT_EQ(queue().table()->item(queue().rowOf(id), QueueView::Position)->text(),
              QStringLiteral("–"));  // history has no place
    EXPECT_EQ(service_->queue().entry(id)->state, obs::State::Completed);
    EXPECT_TRUE(waitUntil(5.0, [] { return !find<QPushButton>("queueHold")->isEnabled(); }));
    click("queueStop");
    ASSERT_TRUE(waitUntil(5.0, [] { return find<QPushButton>("queueRun")->isEnabled(); }));
    EXPECT_TRUE(find<QLabel>("runnerStatus")->text().contains(QStringLiteral("Queue stopped")));
}

TEST_F(ObservationsPageOnTheSimulators, HoldResumeAndAbortWithItsConfirmStep) {
    clickSource(QStringLiteral("3C 48"));
    choose("startKind", QStringLiteral("As soon as visible"));
    find<QDoubleSpinBox>("duration")->setValue(60.0);
    const std::int64_t id = addFromForm();
    ASSERT_NE(id, 0) << page_->addStatusText().toStdString();
    ASSERT_TRUE(waitUntil(5.0, [] { return find<QPushButton>("queueRun")->isEnabled(); }));
    click("queueRun");
    ASSERT_TRUE(waitUntil(120.0, [&] { return stateOf(id) == QStringLiteral("Observing"); }))
        << stateOf(id).toStdString() << " " << queue().reasonText(id).toStdString() << " "
        << runnerShown();
    QTest::qWait(2000);  // a little of it tracked

    // Hold: the table marks it held, with the supervisor's reason.
    ASSERT_TRUE(waitUntil(5.0, [] { return find<QPushButton>("queueHold")->isEnabled(); }));
    click("queueHold");
    ASSERT_TRUE(waitUntil(5.0, [&] { return stateOf(id).contains(QStringLiteral("held")); }))
        << stateOf(id).toStdString();
    EXPECT_EQ(stateOf(id), QStringLiteral("Observing (held)"));
    EXPECT_TRUE(queue().reasonText(id).contains(QStringLiteral("hold")))
        << queue().reasonText(id).toStdString();
    EXPECT_TRUE(find<QPushButton>("queueResume")->isEnabled());
    EXPECT_FALSE(find<QPushButton>("queueHold")->isEnabled());
    QTest::qWait(1000);

    // Resume: no longer held; the observation goes on (taken up where the sky is now).
    click("queueResume");
    ASSERT_TRUE(waitUntil(5.0, [&] { return !stateOf(id).contains(QStringLiteral("held")); }))
        << stateOf(id).toStdString();
    EXPECT_FALSE(obs::isFinal(service_->queue().entry(id)->state));
    ASSERT_TRUE(waitUntil(40.0,
                          [&] {
                              return stateOf(id) == QStringLiteral("Observing") &&
                                     client_->snapshot().state == SupervisorState::Tracking;
                          }))
        << stateOf(id).toStdString() << " " << runnerShown();

    // Abort: the first press only arms it; nothing is sent.
    click("queueAbort");
    EXPECT_TRUE(queue().abortArmed());
    EXPECT_EQ(find<QPushButton>("queueAbort")->text(), QStringLiteral("Confirm abort"));
    QTest::qWait(1500);
    EXPECT_EQ(stateOf(id), QStringLiteral("Observing"));
    EXPECT_FALSE(obs::isFinal(service_->queue().entry(id)->state));
    // The second press aborts: the table shows it aborted with the reason.
    click("queueAbort");
    EXPECT_FALSE(queue().abortArmed());
    ASSERT_TRUE(waitUntil(10.0, [&] { return stateOf(id) == QStringLiteral("Aborted"); }))
        << stateOf(id).toStdString();
    EXPECT_TRUE(queue().reasonText(id).contains(QStringLiteral("aborted by the operator")))
        << queue().reasonText(id).toStdString();
    EXPECT_EQ(service_->queue().entry(id)->state, obs::State::Aborted);

    // Leave the queue stopped for the next tests.
    click("queueStop");
    ASSERT_TRUE(waitUntil(5.0, [] { return find<QPushButton>("queueRun")->isEnabled(); }));
    EXPECT_TRUE(find<QLabel>("runnerStatus")->text().contains(QStringLiteral("Queue stopped")));
}

TEST_F(ObservationsPageOnTheSimulators, RefusedAddsAndCoordinatesShowTheirReasons) {
    auto* list = find<QTreeWidget>("sourceList");
    const int sourcesBefore = list->topLevelItemCount();
    const int rowsBefore = queue().table()->rowCount();

    // A malformed coordinate: the reason, and nothing added to the list.
    type("coordName", QStringLiteral("typo"));
    type("coordRa", QStringLiteral("12h30m"));
    type("coordDec", QStringLiteral("10"));
    click("coordAdd");
    EXPECT_TRUE(find<QLabel>("coordError")->text().contains(QStringLiteral("RA")));
    EXPECT_TRUE(find<QLabel>("coordError")->text().contains(QStringLiteral("not a number")));
    EXPECT_EQ(list->topLevelItemCount(), sourcesBefore);
    type("coordRa", QStringLiteral("10"));
    type("coordDec", QStringLiteral("91"));
    QTest::keyClick(find<QLineEdit>("coordDec"), Qt::Key_Return);
    EXPECT_TRUE(find<QLabel>("coordError")->text().contains(QStringLiteral("Dec")));
    EXPECT_EQ(list->topLevelItemCount(), sourcesBefore);

    // A source far below the zenith-angle limit at a fixed start: the core's reason.
    type("sourceSearch", QStringLiteral("Sgr A"));
    clickSource(QStringLiteral("Sgr A*"));
    choose("startKind", QStringLiteral("At UTC"));
    type("startUtc",
         QString::fromStdString(sky::formatIso8601(client_->snapshot().utcUnixS + 300.0)));
    find<QDoubleSpinBox>("duration")->setValue(60.0);
    EXPECT_EQ(addFromForm(), 0);
    EXPECT_TRUE(page_->addStatusText().startsWith(QStringLiteral("Refused")))
        << page_->addStatusText().toStdString();
    EXPECT_TRUE(page_->addStatusText().contains(QStringLiteral("zenith angle")))
        << page_->addStatusText().toStdString();
    EXPECT_TRUE(page_->addStatusText().contains(QStringLiteral("40 deg limit")))
        << page_->addStatusText().toStdString();
    QTest::qWait(300);
    EXPECT_EQ(queue().table()->rowCount(), rowsBefore);

    // A start without its zone is refused by the page itself, naming the text.
    type("startUtc", QStringLiteral("2026-12-18T01:00:00"));
    click("addToQueue");
    EXPECT_TRUE(page_->addStatusText().startsWith(QStringLiteral("Start:")))
        << page_->addStatusText().toStdString();
    QTest::qWait(300);
    EXPECT_EQ(queue().table()->rowCount(), rowsBefore);
}

TEST_F(ObservationsPageOnTheSimulators, ReorderByButtonsAndByADrop) {
    ASSERT_FALSE(client_->snapshot().queueRunning);
    // Two sources by coordinates, near 3C 48 (visible now): added and selected.
    const auto* e = catalogue_->find("3C 48");
    const auto addSource = [&](const char* name, double dRa) {
        type("coordName", QString::fromLatin1(name));
        type("coordRa", QString::number(e->coordinates.raDeg + dRa, 'f', 4));
        type("coordDec", QString::number(e->coordinates.decDeg, 'f', 4));
        click("coordAdd");
        EXPECT_TRUE(find<QLabel>("coordError")->text().isEmpty())
            << find<QLabel>("coordError")->text().toStdString();
        ASSERT_TRUE(page_->selectedSource().has_value());
        EXPECT_EQ(page_->selectedSource()->name, name);
    };
    type("sourceSearch", QString());
    choose("startKind", QStringLiteral("As soon as visible"));
    find<QDoubleSpinBox>("duration")->setValue(30.0);
    addSource("east field", 1.0);
    const std::int64_t a = addFromForm();
    addSource("further east", 2.0);
    const std::int64_t b = addFromForm();
    ASSERT_NE(a, 0) << page_->addStatusText().toStdString();
    ASSERT_NE(b, 0) << page_->addStatusText().toStdString();
    ASSERT_TRUE(waitUntil(5.0, [&] { return queue().rowOf(a) >= 0 && queue().rowOf(b) >= 0; }));
    EXPECT_LT(queue().rowOf(a), queue().rowOf(b));
    const auto queuedOrder = [] {
        std::vector<std::int64_t> out;
        for (const obs::QueueEntry& x : service_->queue().list())
            if (x.state == obs::State::Queued) out.push_back(x.id);
        return out;
    };
    EXPECT_EQ(queuedOrder(), (std::vector<std::int64_t>{a, b}));

    // The later one selected: Up on, Down off; Up moves it first in the table and the queue.
    queue().selectId(b);
    EXPECT_TRUE(find<QPushButton>("queueMoveUp")->isEnabled());
    EXPECT_FALSE(find<QPushButton>("queueMoveDown")->isEnabled());
    click("queueMoveUp");
    ASSERT_TRUE(waitUntil(5.0, [&] { return queue().rowOf(b) < queue().rowOf(a); }));
    EXPECT_EQ(queuedOrder(), (std::vector<std::int64_t>{b, a}));
    EXPECT_EQ(queue().table()->item(queue().rowOf(b), QueueView::Position)->text(),
              QStringLiteral("1"));
    EXPECT_EQ(queue().selectedId(), b);  // the selection follows the entry
    EXPECT_FALSE(find<QPushButton>("queueMoveUp")->isEnabled());

    // A stale click (the button off, the slot still reached): the core's refusal is shown.
    queue().moveSelectedUp();
    ASSERT_TRUE(
        waitUntil(5.0, [] { return queue().statusText().contains(QStringLiteral("refused")); }));
    std::printf("  %s\n", queue().statusText().toStdString().c_str());
    EXPECT_EQ(queuedOrder(), (std::vector<std::int64_t>{b, a}));

    // Down again by the button.
    click("queueMoveDown");
    ASSERT_TRUE(waitUntil(5.0, [&] { return queue().rowOf(a) < queue().rowOf(b); }));
    EXPECT_EQ(queuedOrder(), (std::vector<std::int64_t>{a, b}));

    // A drop: the later row dragged onto the earlier one moves it there.
    QueueTable* table = queue().table();
    queue().selectId(b);
    const QRect target = table->visualItemRect(table->item(queue().rowOf(a), QueueView::Source));
    table->dropCurrentRowAt(target.center());
    ASSERT_TRUE(waitUntil(5.0, [&] { return queue().rowOf(b) < queue().rowOf(a); }));
    EXPECT_EQ(queuedOrder(), (std::vector<std::int64_t>{b, a}));

    // Remove both.
    for (std::int64_t id : {a, b}) {
        queue().selectId(id);
        click("queueRemove");
        ASSERT_TRUE(waitUntil(5.0, [&] { return queue().rowOf(id) < 0; }));
    }
    EXPECT_TRUE(queuedOrder().empty());
}

}  // namespace
}  // namespace m3::ui
