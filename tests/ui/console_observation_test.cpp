// The whole console on the simulated machine, clicked through as an operator runs a night's
// first observation (offscreen, real time): bring-up on the strip, 3C 48 chosen and added on
// the Observations page, the queue run; the strip and the queue table say Observing; Hold and
// Resume on the strip; STOP while tracking reaches E-stop and the entry ends with the reason;
// brought up again, the next observation held, and STOP from Holding reaches E-stop too.
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QTreeWidget>

#include "tests/ui/ConsoleTestSupport.hpp"
#include "ui/console/StateStrip.hpp"
#include "ui/observations/ObservationsPage.hpp"
#include "ui/observations/QueueView.hpp"

namespace m3::ui {
namespace {

using test::find;
using test::waitUntil;

/// When 3C 48 (dec 33.2 deg) is highest on 2026-12-18 at the field model's site (lat 34.1):
/// about a degree from the zenith, where the machine powers up, so the slew is short.
double transitOf3C48(const sky::SkyModel& sky, const sky::SourceCoordinates& source) {
    const double t0 = test::utcOf("2026-12-18T00:00:00Z");
    double best = t0, bestEl = -90.0;
    for (double t = t0; t < t0 + 86400.0; t += 60.0)
        if (const double el = sky.observe(source, t).elDeg; el > bestEl) {
            bestEl = el;
            best = t;
        }
    return best;
}

bool stageIs(app::Console& c, const char* text) {
    return c.window().stateStrip().currentStageText() == QLatin1String(text);
}

SupervisorState machineState(app::Console& c) {
    service::ServiceSnapshot s;
    c.service().latest(s);
    return s.state;
}

void bringUp(app::Console& c) {
    MainWindow& w = c.window();
    ASSERT_TRUE(waitUntil([&] { return find(w, "resetButton")->isEnabled(); }, 5.0));
    QTest::mouseClick(find(w, "resetButton"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return find(w, "enableButton")->isEnabled(); }, 5.0));
    QTest::mouseClick(find(w, "enableButton"), Qt::LeftButton);
    auto* home = find<HoldToConfirmButton>(w, "homeButton");
    ASSERT_TRUE(waitUntil([&] { return home->isEnabled(); }, 5.0));
    test::pressAndHold(*home);
    ASSERT_TRUE(waitUntil([&] { return stageIs(c, "Homed"); }, 60.0));
}

/// Select 3C 48 on the page, track it for `durationS`, add it; the new entry's id.
std::int64_t addTrackOf3C48(app::Console& c, double durationS) {
    MainWindow& w = c.window();
    EXPECT_TRUE(w.showPage(QStringLiteral("observations")));
    auto* page = w.findChild<ObservationsPage*>(QStringLiteral("page_observations"));
    EXPECT_NE(page, nullptr);
    QTest::qWait(200);  // the page laid out and shown
    auto* search = find<QLineEdit>(w, "sourceSearch");
    search->clear();
    QTest::keyClicks(search, QStringLiteral("3C 48"));
    auto* list = find<QTreeWidget>(w, "sourceList");
    const QList<QTreeWidgetItem*> items =
        list->findItems(QStringLiteral("3C 48"), Qt::MatchExactly, 0);
    EXPECT_FALSE(items.isEmpty());
    if (items.isEmpty()) return 0;
    list->scrollToItem(items.front());
    QTest::qWait(100);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier,
                      list->visualItemRect(items.front()).center());
    EXPECT_TRUE(items.front()->isSelected());
    EXPECT_TRUE(waitUntil(
        [&] { return page->selectedSource() && page->selectedSource()->name == "3C 48"; }, 5.0));
    auto* duration = find<QDoubleSpinBox>(w, "duration");
    EXPECT_NE(duration, nullptr);
    if (duration != nullptr) duration->setValue(durationS);
    // Start 45 s from now (the form's default is 2 min): the slew and the 10 s preadjustment
    // take about 25 s, the rest is the feed waiting on the source's path for its start.
    auto* margin = find<QSpinBox>(w, "startMargin");
    EXPECT_NE(margin, nullptr);
    if (margin != nullptr) margin->setValue(45);
    qint64 added = 0;
    QString refused;
    const auto a =
        QObject::connect(page, &ObservationsPage::observationAdded, [&](qint64 id) { added = id; });
    const auto r = QObject::connect(page, &ObservationsPage::addRefused,
                                    [&](const QString& why) { refused = why; });
    auto* add = find(w, "addToQueue");
    EXPECT_TRUE(waitUntil([&] { return add->isEnabled(); }, 10.0));
    QTest::mouseClick(add, Qt::LeftButton);
    EXPECT_TRUE(waitUntil([&] { return added != 0 || !refused.isEmpty(); }, 20.0));
    QObject::disconnect(a);
    QObject::disconnect(r);
    EXPECT_TRUE(refused.isEmpty()) << refused.toStdString();
    return added;
}

TEST(ConsoleObservation, ClickedThroughWithHoldResumeAndStopFromTrackingAndHolding) {
    // Built once to find the transit, then the console at a minute before it.
    std::unique_ptr<app::Console> probe = test::makeConsole("observation-probe");
    sky::Catalogue catalogue;
    catalogue.load(sky::defaultCataloguePath());
    const double transit =
        transitOf3C48(probe->service().sky(), catalogue.find("3C 48")->coordinates);
    probe.reset();
    const std::string utc = sky::formatIso8601(transit - 60.0);
    auto console = test::makeConsole("observation", utc.c_str());
    app::Console& c = *console;
    MainWindow& w = c.window();
    bringUp(c);

    const std::int64_t first = addTrackOf3C48(c, 60.0);
    ASSERT_NE(first, 0);
    auto* queue = w.findChild<QueueView*>(QStringLiteral("queueView"));
    ASSERT_NE(queue, nullptr);
    ASSERT_TRUE(
        waitUntil([&] { return queue->stateText(first).contains(QLatin1String("Queued")); }, 5.0));
    QTest::mouseClick(find(w, "queueRun"), Qt::LeftButton);

    // Observing (after the slew and the preadjustment, which the machine also tracks): the
    // table says so, the machine tracks the source, the strip lights its last stage.
    ASSERT_TRUE(waitUntil(
        [&] { return queue->stateText(first).contains(QLatin1String("Observing")); }, 120.0))
        << queue->stateText(first).toStdString();
    EXPECT_TRUE(waitUntil([&] { return machineState(c) == SupervisorState::Tracking; }, 3.0));
    EXPECT_TRUE(waitUntil([&] { return stageIs(c, "Observing"); }, 2.0));

    // Hold on the strip: the machine holds and says why; Resume: tracking again.
    auto* hold = find(w, "holdButton");
    ASSERT_TRUE(hold->isEnabled());
    QTest::mouseClick(hold, Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return machineState(c) == SupervisorState::Holding; }, 3.0));
    EXPECT_TRUE(waitUntil([&] { return !w.stateStrip().reasonText().isEmpty(); }, 2.0));
    EXPECT_FALSE(find(w, "holdButton")->isEnabled());
    auto* resume = find(w, "resumeButton");
    ASSERT_TRUE(waitUntil([&] { return resume->isEnabled(); }, 2.0));
    QTest::mouseClick(resume, Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return machineState(c) == SupervisorState::Tracking; }, 15.0));

    // STOP while tracking: E-stop, the observation ends with the reason.
    QTest::mouseClick(find(w, "stopButton"), Qt::LeftButton);
    EXPECT_TRUE(waitUntil([&] { return stageIs(c, "E-stop"); }, 2.0));
    EXPECT_EQ(machineState(c), SupervisorState::EStop);
    EXPECT_TRUE(waitUntil(
        [&] {
            const QString st = queue->stateText(first);
            return st.contains(QLatin1String("Failed")) || st.contains(QLatin1String("Aborted"));
        },
        10.0))
        << queue->stateText(first).toStdString();
    EXPECT_FALSE(queue->reasonText(first).isEmpty());

    // Up again, the next observation, held; STOP from Holding.
    bringUp(c);
    const std::int64_t second = addTrackOf3C48(c, 60.0);
    ASSERT_NE(second, 0);
    if (!find(w, "queueStop")->isEnabled()) QTest::mouseClick(find(w, "queueRun"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(
        [&] { return queue->stateText(second).contains(QLatin1String("Observing")); }, 120.0))
        << queue->stateText(second).toStdString();
    ASSERT_TRUE(waitUntil([&] { return machineState(c) == SupervisorState::Tracking; }, 3.0));
    QTest::mouseClick(find(w, "holdButton"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return machineState(c) == SupervisorState::Holding; }, 3.0));
    QTest::keyClick(&w, Qt::Key_F1);
    EXPECT_TRUE(waitUntil([&] { return stageIs(c, "E-stop"); }, 2.0));
    EXPECT_EQ(machineState(c), SupervisorState::EStop);
}

}  // namespace
}  // namespace m3::ui
