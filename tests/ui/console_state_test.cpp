// The console's always-visible safety parts on the simulated machine, driven as an operator
// drives them (clicks and keys on the real window, offscreen): the chain lights the machine's
// state, only valid actions are enabled, hazardous ones need a held press, STOP and F1 reach
// E-stop from every state, a refusal shows the core's reason, the SIMULATION banner and the
// simulated clock are shown.
#include <gtest/gtest.h>

#include <QLabel>
#include <QLineEdit>

#include "tests/ui/ConsoleTestSupport.hpp"
#include "ui/console/SkyClock.hpp"
#include "ui/console/StateStrip.hpp"

namespace m3::ui {
namespace {

using test::find;
using test::waitUntil;

SupervisorState machineState(app::Console& console) {
    service::ServiceSnapshot s;
    console.service().latest(s);
    return s.state;
}

bool stageIs(app::Console& console, const char* text) {
    return console.window().stateStrip().currentStageText() == QLatin1String(text);
}

void clickStop(app::Console& console) {
    QTest::mouseClick(find(console.window(), "stopButton"), Qt::LeftButton);
}

void reachDisabled(app::Console& console) {
    auto* reset = find(console.window(), "resetButton");
    ASSERT_TRUE(waitUntil([&] { return reset->isEnabled(); }, 5.0));
    QTest::mouseClick(reset, Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return stageIs(console, "Disabled"); }, 5.0));
}

void reachEnabled(app::Console& console) {
    reachDisabled(console);
    auto* enable = find(console.window(), "enableButton");
    ASSERT_TRUE(waitUntil([&] { return enable->isEnabled(); }, 5.0));
    QTest::mouseClick(enable, Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return stageIs(console, "Enabled"); }, 5.0));
}

void expectStopReachesEStop(app::Console& console, const char* from) {
    clickStop(console);
    EXPECT_TRUE(waitUntil([&] { return stageIs(console, "E-stop"); }, 2.0)) << "from " << from;
    EXPECT_EQ(machineState(console), SupervisorState::EStop) << "from " << from;
}

TEST(ConsoleState, StopFromEveryStateReachesEStop) {
    auto console = test::makeConsole("stop");
    ASSERT_TRUE(waitUntil([&] { return stageIs(*console, "E-stop"); }, 5.0));

    reachDisabled(*console);
    expectStopReachesEStop(*console, "Disabled");

    reachEnabled(*console);
    expectStopReachesEStop(*console, "Enabled");

    // During homing (the machine moves).
    reachEnabled(*console);
    auto* home = find<HoldToConfirmButton>(console->window(), "homeButton");
    ASSERT_TRUE(waitUntil([&] { return home->isEnabled(); }, 5.0));
    test::pressAndHold(*home);
    service::ServiceSnapshot s;
    ASSERT_TRUE(waitUntil([&] { return console->service().latest(s) && s.homingInProgress; }, 5.0));
    expectStopReachesEStop(*console, "homing");

    // Homed, then F1 with the keyboard focus in a text field: it must not type, it stops.
    reachEnabled(*console);
    ASSERT_TRUE(waitUntil([&] { return home->isEnabled(); }, 5.0));
    test::pressAndHold(*home);
    ASSERT_TRUE(waitUntil([&] { return stageIs(*console, "Homed"); }, 60.0));
    expectStopReachesEStop(*console, "Homed");

    reachEnabled(*console);
    test::pressAndHold(*home);
    ASSERT_TRUE(waitUntil([&] { return stageIs(*console, "Homed"); }, 60.0));
    auto* field = new QLineEdit(&console->window());
    field->show();
    field->setFocus();
    QTest::keyClick(field, Qt::Key_F1);
    EXPECT_TRUE(waitUntil([&] { return stageIs(*console, "E-stop"); }, 2.0));
    EXPECT_EQ(machineState(*console), SupervisorState::EStop);
    EXPECT_TRUE(field->text().isEmpty());
}

TEST(ConsoleState, OnlyValidActionsAreEnabledAndHomeNeedsAHeldPress) {
    auto console = test::makeConsole("valid");
    MainWindow& w = console->window();
    ASSERT_TRUE(waitUntil([&] { return find(w, "resetButton")->isEnabled(); }, 5.0));
    // E-stop: only reset.
    for (const char* name : {"enableButton", "disableButton", "homeButton", "holdButton",
                             "resumeButton", "abortButton"})
        EXPECT_FALSE(find(w, name)->isEnabled()) << name;
    reachEnabled(*console);
    EXPECT_FALSE(find(w, "resetButton")->isEnabled());
    EXPECT_FALSE(find(w, "enableButton")->isEnabled());
    EXPECT_TRUE(find(w, "disableButton")->isEnabled());

    auto* home = find<HoldToConfirmButton>(w, "homeButton");
    ASSERT_TRUE(waitUntil([&] { return home->isEnabled(); }, 5.0));
    QTest::mouseClick(home, Qt::LeftButton);  // a plain click: nothing moves
    QTest::qWait(600);
    service::ServiceSnapshot s;
    ASSERT_TRUE(console->service().latest(s));
    EXPECT_FALSE(s.homingInProgress);
    EXPECT_EQ(s.state, SupervisorState::Enabled);
    // Released halfway: still nothing.
    QTest::mousePress(home, Qt::LeftButton);
    QTest::qWait(home->holdTimeMs() / 2);
    QTest::mouseRelease(home, Qt::LeftButton);
    QTest::qWait(400);
    ASSERT_TRUE(console->service().latest(s));
    EXPECT_FALSE(s.homingInProgress);
    // Held: homing starts.
    test::pressAndHold(*home);
    EXPECT_TRUE(waitUntil([&] { return console->service().latest(s) && s.homingInProgress; }, 3.0));
}

TEST(ConsoleState, ARefusedCommandShowsTheCoresReason) {
    auto console = test::makeConsole("refusal");
    ASSERT_TRUE(waitUntil([&] { return console->client().haveSnapshot(); }, 5.0));
    // A stale click that the state overtook: enable while e-stopped.
    service::CommandReply seen;
    QObject::connect(&console->client(), &MachineClient::replied,
                     [&](quint64, const QString&, const service::CommandReply& r) { seen = r; });
    console->client().send(service::Command::operatorCommand(OperatorCommand::Enable),
                           QStringLiteral("enable"));
    auto* reason = find<QLabel>(console->window(), "stateReason");
    ASSERT_TRUE(waitUntil([&] { return !seen.reason.empty(); }, 3.0));
    EXPECT_FALSE(seen.accepted);
    ASSERT_TRUE(waitUntil([&] { return reason->text().contains(QLatin1String("refused")); }, 2.0));
    EXPECT_TRUE(reason->text().contains(QString::fromUtf8(seen.reason.c_str())))
        << reason->text().toStdString();
    EXPECT_TRUE(find<QLabel>(console->window(), "replyLine")
                    ->text()
                    .contains(QString::fromUtf8(seen.reason.c_str())));
}

TEST(ConsoleState, SimulationBannerAndTheSimulatedClockAreShown) {
    auto console = test::makeConsole("banner", "2026-12-18T01:00:00Z");
    ASSERT_TRUE(waitUntil([&] { return console->client().haveSnapshot(); }, 5.0));
    auto* banner = find<QLabel>(console->window(), "simulationBanner");
    ASSERT_NE(banner, nullptr);
    EXPECT_TRUE(banner->isVisible());
    EXPECT_TRUE(banner->text().startsWith(QLatin1String("SIMULATION")));
    auto* clock = find<QLabel>(console->window(), "skyClock");
    ASSERT_TRUE(
        waitUntil([&] { return clock->text().contains(QLatin1String("2026-12-18 01:00")); }, 3.0))
        << clock->text().toStdString();
    // The LST follows the simulated UTC at the site: the snapshot's, formatted.
    service::ServiceSnapshot s;
    ASSERT_TRUE(console->service().latest(s));
    EXPECT_TRUE(clock->text().contains(formatSiderealTime(s.localSiderealDeg).left(5)));
}

}  // namespace
}  // namespace m3::ui
