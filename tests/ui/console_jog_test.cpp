// The commissioning jogs driven through the console's window (offscreen) as a commissioning
// engineer drives them, measured on the simulated machine (the service's snapshot, not the
// page's own labels): commissioning mode needs a held press and a homed machine; a continuous
// jog moves while − / + is held and stops on release and on focus loss; the keys jog, their
// auto-repeat neither starts a second jog nor outlives the release; one incremental click moves
// the leg's encoder by one step; the core's soft limit stops a jog and its reason (naming the
// limit) appears on the page; STOP and a switch to Step end a continuous jog.
//
// One console per test suite (each bring-up to Homed costs 5-20 s of real time); a test that
// leaves the machine un-homed is followed by a new bring-up in the next test. Under ctest each
// test is its own process and brings its own machine up.
#include <gtest/gtest.h>

#include <QApplication>
#include <QKeyEvent>
#include <QLabel>
#include <QRadioButton>
#include <QSlider>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "tests/ui/ConsoleTestSupport.hpp"
#include "ui/console/StateStrip.hpp"
#include "ui/jog/JogPage.hpp"

namespace m3::ui {
namespace {

using test::find;
using test::waitUntil;

/// The leg every test jogs (leg 2: axis 1), and leg 3 (axis 2) for the soft limit, whose
/// platform limit from home the README measured (+62.2 mm).
constexpr int kLeg = 1;
constexpr int kLimitLeg = 2;
/// The speed control's position for the continuous jogs: (707/1000)^2 = 0.4998 of the legs'
/// 10 mm/s, about 5 mm/s.
constexpr int kSpeedSlider = 707;
/// The legs' encoder resolution: 0.6 µm per count (the simulated motion controller's).
constexpr double kLegCountM = 0.6e-6;

service::ServiceSnapshot latest(app::Console& console) {
    service::ServiceSnapshot s;
    console.service().latest(s);
    return s;
}

double legLength(app::Console& console, int leg) {
    return latest(console).legs[leg].lengthM;
}

bool stageIs(app::Console& console, const char* text) {
    return console.window().stateStrip().currentStageText() == QLatin1String(text);
}

JogPage& jogPage(app::Console& console) {
    auto* page = console.window().findChild<JogPage*>(QStringLiteral("page_jog"));
    EXPECT_NE(page, nullptr);
    return *page;
}

QString reasonOf(app::Console& console) {
    return QString::fromUtf8(latest(console).jog.reason.c_str());
}

/// Reset, Enable, Home (held) as an operator does, until the Homed stage.
void bringUpHomed(app::Console& console) {
    if (latest(console).state == SupervisorState::Homed) return;
    MainWindow& w = console.window();
    w.showPage(QStringLiteral("operate"));
    auto* reset = find(w, "resetButton");
    if (latest(console).state != SupervisorState::Disabled &&
        latest(console).state != SupervisorState::Enabled) {
        ASSERT_TRUE(waitUntil([&] { return reset->isEnabled(); }, 5.0));
        QTest::mouseClick(reset, Qt::LeftButton);
        ASSERT_TRUE(waitUntil([&] { return stageIs(console, "Disabled"); }, 5.0));
    }
    if (latest(console).state != SupervisorState::Enabled) {
        auto* enable = find(w, "enableButton");
        ASSERT_TRUE(waitUntil([&] { return enable->isEnabled(); }, 5.0));
        QTest::mouseClick(enable, Qt::LeftButton);
        ASSERT_TRUE(waitUntil([&] { return stageIs(console, "Enabled"); }, 5.0));
    }
    auto* home = find<HoldToConfirmButton>(w, "homeButton");
    ASSERT_TRUE(waitUntil([&] { return home->isEnabled(); }, 5.0));
    test::pressAndHold(*home);
    ASSERT_TRUE(waitUntil([&] { return stageIs(console, "Homed"); }, 60.0));
    ASSERT_TRUE(waitUntil([&] { return latest(console).legs[kLeg].known; }, 5.0));
}

/// Waits until no jog moves (or ramps down) and every leg has settled: two readings 0.2 s apart
/// within two counts. (Homed is reached while the legs still travel to the home pose.)
bool waitJogAtRest(app::Console& console, double timeoutS = 5.0) {
    if (!waitUntil([&] { return !latest(console).jog.active; }, timeoutS)) return false;
    QElapsedTimer t;
    t.start();
    auto lengths = [&] {
        const service::ServiceSnapshot s = latest(console);
        std::array<double, 6> l{};
        for (int i = 0; i < 6; ++i) l[i] = s.legs[i].lengthM;
        return l;
    };
    std::array<double, 6> before = lengths();
    while (static_cast<double>(t.elapsed()) < timeoutS * 1000.0) {
        QTest::qWait(200);
        const std::array<double, 6> now = lengths();
        double largest = 0.0;
        for (int i = 0; i < 6; ++i) largest = std::max(largest, std::abs(now[i] - before[i]));
        if (largest <= 2 * kLegCountM) return true;
        before = now;
    }
    std::printf("waitJogAtRest: still moving after %.1f s\n", timeoutS);
    return false;
}

class ConsoleJog : public ::testing::Test {
  protected:
    static void TearDownTestSuite() { console_.reset(); }

    void SetUp() override {
        if (!console_) {
            console_ = test::makeConsole("jog");
            ASSERT_TRUE(waitUntil([&] { return console_->client().haveSnapshot(); }, 5.0));
        }
        page_ = &jogPage(*console_);
    }

    app::Console& console() { return *console_; }
    JogPage& page() { return *page_; }
    QPushButton* plus(int axis) {
        return find(*page_, QStringLiteral("jogPlus%1").arg(axis).toLatin1().constData());
    }
    QPushButton* minus(int axis) {
        return find(*page_, QStringLiteral("jogMinus%1").arg(axis).toLatin1().constData());
    }
    QLabel* label(const char* name) { return find<QLabel>(*page_, name); }

    /// Homed, the jog page shown and active, legs chosen, continuous, the speed at kSpeedSlider,
    /// in commissioning mode (entered with the held press).
    void readyToJog() {
        ASSERT_NO_FATAL_FAILURE(bringUpHomed(console()));
        MainWindow& w = console().window();
        ASSERT_TRUE(w.showPage(QStringLiteral("jog")));
        w.activateWindow();
        QApplication::setActiveWindow(&w);
        ASSERT_TRUE(waitUntil([&] { return w.isActiveWindow(); }, 2.0));
        if (!page().commissioning()) {
            auto* enter = find<HoldToConfirmButton>(page(), "enterCommissioning");
            ASSERT_TRUE(waitUntil([&] { return enter->isEnabled(); }, 5.0));
            test::pressAndHold(*enter);
            ASSERT_TRUE(waitUntil([&] { return page().commissioning(); }, 2.0));
        }
        page().selectKind(JogKind::Leg);
        page().setContinuous(true);
        find<QSlider>(page(), "jogSpeed")->setValue(kSpeedSlider);
        ASSERT_TRUE(waitJogAtRest(console(), 30.0));
    }

    /// The jog's speed at kSpeedSlider (m/s) and its ramp-down distance v^2 / (2 a).
    double jogSpeed() const {
        return jogSpeedFraction(kSpeedSlider) * console_->config().jog.legMaxSpeedMPerS;
    }
    double rampDownM() const {
        const double v = jogSpeed();
        return v * v / (2.0 * console_->config().jog.legAccelMPerS2);
    }
    /// How far a leg may go after the console has let go: the ramp down plus 0.15 s at speed
    /// (the newest snapshot is up to 36 ms old when the test reads it, the stop waits for the
    /// service's next command slot, the snapshot showing the rest is up to 36 ms late again;
    /// README: 1.3 mm beyond the ideal at 10 mm/s through the service, 0.13 s). A stop left to
    /// the core's 0.3 s deadman instead goes 0.3 s x 5 mm/s = 1.5 mm further, past this bound.
    double stopBoundM() const { return rampDownM() + 0.15 * jogSpeed(); }

    static std::unique_ptr<app::Console> console_;
    JogPage* page_ = nullptr;
};

std::unique_ptr<app::Console> ConsoleJog::console_;

// 1. Commissioning mode: locked until entered; a plain click does nothing; a held press enters
// it; it is refused with the reason when the machine is not homed.
TEST_F(ConsoleJog, CommissioningModeNeedsAHeldPressAndAHomedMachine) {
    MainWindow& w = console().window();
    ASSERT_TRUE(w.showPage(QStringLiteral("jog")));
    auto* enter = find<HoldToConfirmButton>(page(), "enterCommissioning");
    ASSERT_NE(enter, nullptr);
    // Not homed (E-stop at start): the page is locked and entering is not offered.
    ASSERT_NE(latest(console()).state, SupervisorState::Homed);
    EXPECT_FALSE(page().commissioning());
    EXPECT_FALSE(enter->isEnabled());
    for (int i = 0; i < 6; ++i) {
        EXPECT_FALSE(plus(i)->isEnabled()) << i;
        EXPECT_FALSE(minus(i)->isEnabled()) << i;
    }
    test::pressAndHold(*enter);  // on the disabled button: nothing
    EXPECT_FALSE(page().commissioning());
    // A confirmation that arrives while not homed (a stale press the state overtook) is
    // refused with the reason.
    emit enter->confirmed();
    EXPECT_FALSE(page().commissioning());
    EXPECT_TRUE(label("jogReason")->text().contains(QLatin1String("needs the machine homed")))
        << label("jogReason")->text().toStdString();
    EXPECT_TRUE(
        label("jogReason")->text().contains(QLatin1String(toString(latest(console()).state))))
        << label("jogReason")->text().toStdString();
    // A jog press while locked moves nothing and asks the core for nothing.
    const std::uint64_t startedBefore = latest(console()).jog.started;
    QTest::mousePress(plus(kLeg), Qt::LeftButton);
    QTest::qWait(300);
    QTest::mouseRelease(plus(kLeg), Qt::LeftButton);
    EXPECT_EQ(latest(console()).jog.started, startedBefore);

    ASSERT_NO_FATAL_FAILURE(bringUpHomed(console()));
    ASSERT_TRUE(w.showPage(QStringLiteral("jog")));
    ASSERT_TRUE(waitUntil([&] { return enter->isEnabled(); }, 5.0));
    // Homed but not yet in the mode: the jog buttons stay disabled.
    for (int i = 0; i < 6; ++i) EXPECT_FALSE(plus(i)->isEnabled()) << i;
    // A plain click: nothing.
    QTest::mouseClick(enter, Qt::LeftButton);
    QTest::qWait(enter->holdTimeMs() + 200);
    EXPECT_FALSE(page().commissioning());
    EXPECT_FALSE(plus(kLeg)->isEnabled());
    // Released halfway: nothing.
    QTest::mousePress(enter, Qt::LeftButton);
    QTest::qWait(enter->holdTimeMs() / 2);
    QTest::mouseRelease(enter, Qt::LeftButton);
    QTest::qWait(enter->holdTimeMs());
    EXPECT_FALSE(page().commissioning());
    // Held: entered, the jog buttons enabled, the mode named.
    test::pressAndHold(*enter);
    ASSERT_TRUE(waitUntil([&] { return page().commissioning(); }, 2.0));
    for (int i = 0; i < 6; ++i) {
        EXPECT_TRUE(plus(i)->isEnabled()) << i;
        EXPECT_TRUE(minus(i)->isEnabled()) << i;
    }
    EXPECT_TRUE(label("commissioningState")->text().startsWith(QLatin1String("COMMISSIONING")));
    // Leaving (a click) locks the buttons again.
    QTest::mouseClick(find(page(), "leaveCommissioning"), Qt::LeftButton);
    EXPECT_FALSE(page().commissioning());
    EXPECT_FALSE(plus(kLeg)->isEnabled());
}

// 2. Continuous: held + lengthens the leg, release stops it within the ramp down.
TEST_F(ConsoleJog, ContinuousJogMovesWhileHeldAndStopsOnRelease) {
    ASSERT_NO_FATAL_FAILURE(readyToJog());
    const std::uint64_t started = latest(console()).jog.started;
    const double start = legLength(console(), kLeg);
    QTest::mousePress(plus(kLeg), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return latest(console()).jog.active; }, 2.0));
    // Held 2 s (longer than the 0.3 s deadman: the page renews it): the leg keeps lengthening.
    std::vector<double> held;
    for (int i = 0; i < 5; ++i) {
        QTest::qWait(400);
        held.push_back(legLength(console(), kLeg));
    }
    for (std::size_t i = 1; i < held.size(); ++i)
        EXPECT_GT(held[i], held[i - 1] + 0.5 * jogSpeed() * 0.4)
            << "sample " << i << ": the jog did not keep moving while held";
    EXPECT_TRUE(latest(console()).jog.active);
    EXPECT_EQ(latest(console()).jog.started, started + 1);
    const double atRelease = legLength(console(), kLeg);
    QTest::mouseRelease(plus(kLeg), Qt::LeftButton);
    ASSERT_TRUE(waitJogAtRest(console()));
    const double rest = legLength(console(), kLeg);
    std::printf(
        "[measured] held %.3f mm in 2 s; after release %.4f mm (bound %.4f mm: ramp "
        "%.4f mm + 0.15 s at %.3f mm/s)\n",
        (atRelease - start) * 1e3, (rest - atRelease) * 1e3, stopBoundM() * 1e3, rampDownM() * 1e3,
        jogSpeed() * 1e3);
    EXPECT_GE(rest - atRelease, 0.0);
    EXPECT_LE(rest - atRelease, stopBoundM());
    EXPECT_TRUE(reasonOf(console()).contains(QLatin1String("released")))
        << reasonOf(console()).toStdString();
    EXPECT_EQ(label("jogReason")->text(), reasonOf(console()));
    // At rest: stable within two counts over a second.
    QTest::qWait(1000);
    EXPECT_NEAR(legLength(console(), kLeg), rest, 2 * kLegCountM);
    EXPECT_EQ(latest(console()).jog.finished, latest(console()).jog.started);
}

void sendKey(QWidget& to, QEvent::Type type, int key, const QString& text, bool autoRepeat) {
    QKeyEvent e(type, key, Qt::NoModifier, text, autoRepeat);
    QApplication::sendEvent(&to, &e);
}

// 2b. Focus loss while held stops the jog: another top-level window becomes active, first with
// the + button held down by the mouse, then with the + key held (no button down: only the
// page's own focus-loss handling stops that one).
TEST_F(ConsoleJog, FocusLossWhileHeldStopsTheJog) {
    ASSERT_NO_FATAL_FAILURE(readyToJog());
    MainWindow& w = console().window();
    QWidget other;
    other.setWindowTitle(QStringLiteral("another application's window"));
    other.resize(200, 100);
    other.show();
    auto activate = [](QWidget& window) {
        window.activateWindow();
        QApplication::setActiveWindow(&window);
        return waitUntil([&] { return window.isActiveWindow(); }, 2.0);
    };
    // The platform activates a newly shown window by itself, later: let it, then take it back.
    ASSERT_TRUE(QTest::qWaitForWindowActive(&other));
    ASSERT_TRUE(activate(w));
    QTest::qWait(200);
    ASSERT_TRUE(w.isActiveWindow());
    for (const bool byKey : {false, true}) {
        SCOPED_TRACE(byKey ? "+ key held" : "+ button held");
        if (byKey) {
            page().setFocus();
            sendKey(page(), QEvent::KeyPress, Qt::Key_2, QStringLiteral("2"), false);
            sendKey(page(), QEvent::KeyPress, Qt::Key_Plus, QStringLiteral("+"), false);
        } else {
            QTest::mousePress(plus(kLeg), Qt::LeftButton);
        }
        ASSERT_TRUE(waitUntil([&] { return latest(console()).jog.active; }, 2.0))
            << "commissioning " << page().commissioning() << ", down " << plus(kLeg)->isDown()
            << ", reason " << label("jogReason")->text().toStdString();
        QTest::qWait(1200);  // at speed (the ramp up takes 0.25 s)
        ASSERT_TRUE(latest(console()).jog.active);
        const double atLoss = legLength(console(), kLeg);
        ASSERT_TRUE(activate(other));
        ASSERT_TRUE(waitJogAtRest(console()));
        const double rest = legLength(console(), kLeg);
        std::printf("[measured] %s: after focus loss %.4f mm (bound %.4f mm), \"%s\"\n",
                    byKey ? "key" : "button", (rest - atLoss) * 1e3, stopBoundM() * 1e3,
                    latest(console()).jog.reason.c_str());
        EXPECT_GE(rest - atLoss, 0.0);
        EXPECT_LE(rest - atLoss, stopBoundM());
        EXPECT_TRUE(reasonOf(console()).contains(QLatin1String("focus lost")))
            << reasonOf(console()).toStdString();
        // Still held (button down, no key release): nothing moves.
        QTest::qWait(800);
        EXPECT_NEAR(legLength(console(), kLeg), rest, 2 * kLegCountM);
        EXPECT_FALSE(latest(console()).jog.active);
        if (byKey)
            sendKey(page(), QEvent::KeyRelease, Qt::Key_Plus, QStringLiteral("+"), false);
        else
            QTest::mouseRelease(plus(kLeg), Qt::LeftButton);
        ASSERT_TRUE(activate(w));
    }
}

// 3. Keys: holding + jogs; the keyboard's auto-repeat (release+press pairs marked autoRepeat,
// as X11 sends them) neither starts another jog nor stops this one, and after the release
// stray auto-repeat presses start nothing.
TEST_F(ConsoleJog, HeldPlusKeyJogsAndAutoRepeatNeitherRestartsNorExtends) {
    ASSERT_NO_FATAL_FAILURE(readyToJog());
    page().setFocus();
    sendKey(page(), QEvent::KeyPress, Qt::Key_2, QStringLiteral("2"), false);  // leg 2
    sendKey(page(), QEvent::KeyRelease, Qt::Key_2, QStringLiteral("2"), false);
    const std::uint64_t started = latest(console()).jog.started;
    const double start = legLength(console(), kLeg);
    sendKey(page(), QEvent::KeyPress, Qt::Key_Plus, QStringLiteral("+"), false);
    ASSERT_TRUE(waitUntil([&] { return latest(console()).jog.active; }, 2.0));
    EXPECT_EQ(latest(console()).jog.axis, kLeg);
    // 1.5 s of auto-repeat at 30 Hz.
    for (int i = 0; i < 45; ++i) {
        QTest::qWait(33);
        sendKey(page(), QEvent::KeyRelease, Qt::Key_Plus, QStringLiteral("+"), true);
        sendKey(page(), QEvent::KeyPress, Qt::Key_Plus, QStringLiteral("+"), true);
    }
    const service::ServiceSnapshot during = latest(console());
    EXPECT_TRUE(during.jog.active);
    EXPECT_EQ(during.jog.started, started + 1) << "auto-repeat started another jog";
    EXPECT_GT(during.legs[kLeg].lengthM - start, 0.5 * jogSpeed() * 1.5)
        << "the held key did not keep the jog moving";
    const double atRelease = during.legs[kLeg].lengthM;
    sendKey(page(), QEvent::KeyRelease, Qt::Key_Plus, QStringLiteral("+"), false);
    // Stray auto-repeat after the release (a late repeat from the keyboard).
    for (int i = 0; i < 15; ++i) {
        QTest::qWait(33);
        sendKey(page(), QEvent::KeyPress, Qt::Key_Plus, QStringLiteral("+"), true);
        sendKey(page(), QEvent::KeyRelease, Qt::Key_Plus, QStringLiteral("+"), true);
    }
    ASSERT_TRUE(waitJogAtRest(console()));
    const double rest = legLength(console(), kLeg);
    std::printf(
        "[measured] key held %.3f mm; after key release %.4f mm (bound %.4f mm + the "
        "0.5 s of stray repeats must add nothing)\n",
        (atRelease - start) * 1e3, (rest - atRelease) * 1e3, stopBoundM() * 1e3);
    EXPECT_EQ(latest(console()).jog.started, started + 1) << "auto-repeat started a jog";
    EXPECT_LE(rest - atRelease, stopBoundM());
    EXPECT_TRUE(reasonOf(console()).contains(QLatin1String("released")))
        << reasonOf(console()).toStdString();
    QTest::qWait(600);
    EXPECT_NEAR(legLength(console(), kLeg), rest, 2 * kLegCountM);
}

double millimetresOf(QLabel* label) {
    bool ok = false;
    const double v = label->text().toDouble(&ok);
    EXPECT_TRUE(ok) << label->objectName().toStdString() << ": " << label->text().toStdString();
    return v;
}

// 4. Incremental: one click of a 1 mm step.
TEST_F(ConsoleJog, OneIncrementalClickMovesTheLegsEncoderByOneStep) {
    ASSERT_NO_FATAL_FAILURE(readyToJog());
    page().setContinuous(false);
    auto* step = find<QComboBox>(page(), "jogStep");
    ASSERT_TRUE(step->isEnabled());
    const int oneMm = step->findData(0.001);
    ASSERT_GE(oneMm, 0) << "no 1 mm step offered";
    page().selectStepIndex(oneMm);
    // A first increment makes the readout the legs' (commanded from the jog, actual from the
    // encoders); then the measured one.
    QTest::mouseClick(minus(kLeg), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return latest(console()).jog.active; }, 2.0));
    ASSERT_TRUE(waitJogAtRest(console()));
    QTest::qWait(300);
    const service::ServiceSnapshot before = latest(console());
    const double commandedBefore = millimetresOf(label("jogCommanded1"));
    const std::uint64_t started = before.jog.started;
    QTest::mouseClick(plus(kLeg), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return latest(console()).jog.started == started + 1; }, 2.0));
    ASSERT_TRUE(waitJogAtRest(console()));
    QTest::qWait(300);
    const service::ServiceSnapshot after = latest(console());
    const double moved = after.legs[kLeg].lengthM - before.legs[kLeg].lengthM;
    const double movedJog = after.jog.actual[kLeg] - before.jog.actual[kLeg];
    const double commanded = after.jog.commanded[kLeg] - before.jog.commanded[kLeg];
    ASSERT_TRUE(waitUntil(
        [&] {
            return std::abs(millimetresOf(label("jogCommanded1")) - commandedBefore - 1.0) < 2e-3;
        },
        2.0));
    const double shownCommanded = millimetresOf(label("jogCommanded1")) - commandedBefore;
    std::printf(
        "[measured] 1 mm step: encoder %.5f mm (legs[].lengthM), %.5f mm (jog.actual), "
        "commanded %.6f mm, readout commanded %+.3f mm; error %.2f µm = %.2f counts\n",
        moved * 1e3, movedJog * 1e3, commanded * 1e3, shownCommanded, (moved - 0.001) * 1e6,
        (moved - 0.001) / kLegCountM);
    // Each reading is quantised to a count (0.6 µm), so a difference of two readings is within
    // two counts; the servo's static error near home changes by less than that over 1 mm
    // (README: 1.00037 mm measured, 0.6 counts).
    EXPECT_NEAR(moved, 0.001, 2 * kLegCountM);
    EXPECT_NEAR(movedJog, 0.001, 2 * kLegCountM);
    EXPECT_NEAR(commanded, 0.001, 1e-9);
    EXPECT_NEAR(shownCommanded, 1.0, 1.5e-3);  // the label's 3 decimals (1 µm) each side
    EXPECT_EQ(after.jog.finished, after.jog.started);
}

// 6b. Switching Continuous → Step while + is held stops the jog.
TEST_F(ConsoleJog, SwitchingToStepWhileHeldStopsTheJog) {
    ASSERT_NO_FATAL_FAILURE(readyToJog());
    QTest::mousePress(plus(kLeg), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return latest(console()).jog.active; }, 2.0));
    QTest::qWait(1000);
    ASSERT_TRUE(latest(console()).jog.active);
    const double atSwitch = legLength(console(), kLeg);
    // Chosen while the mouse holds + (the radio button's click(), as its keyboard activation
    // does: a mouse click on it would take the focus from the held button, whose release
    // would stop the jog by itself).
    find<QRadioButton>(page(), "jogIncremental")->click();
    ASSERT_TRUE(waitJogAtRest(console()));
    const double rest = legLength(console(), kLeg);
    std::printf("[measured] after the switch to Step %.4f mm (bound %.4f mm)\n",
                (rest - atSwitch) * 1e3, stopBoundM() * 1e3);
    EXPECT_LE(rest - atSwitch, stopBoundM());
    EXPECT_TRUE(reasonOf(console()).contains(QLatin1String("mode changed")))
        << reasonOf(console()).toStdString();
    QTest::qWait(600);
    EXPECT_NEAR(legLength(console(), kLeg), rest, 2 * kLegCountM);
    const std::uint64_t started = latest(console()).jog.started;
    QTest::mouseRelease(plus(kLeg), Qt::LeftButton);
    QTest::qWait(300);
    EXPECT_EQ(latest(console()).jog.started, started);
    EXPECT_FALSE(latest(console()).jog.active);
    page().setContinuous(true);
}

// 5. A continuous jog into the soft limit stops there with the core's reason naming the limit
// on the page; an increment beyond is refused with its reason on the page.
TEST_F(ConsoleJog, AJogIntoTheSoftLimitStopsAndTheReasonIsShown) {
    ASSERT_NO_FATAL_FAILURE(readyToJog());
    find<QSlider>(page(), "jogSpeed")->setValue(1000);  // 10 mm/s: about 6 s to the limit
    const double start = latest(console()).legs[kLimitLeg].lengthM;
    QTest::mousePress(plus(kLimitLeg), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return latest(console()).jog.active; }, 2.0));
    // Held until the core stops it (the button still down).
    ASSERT_TRUE(waitUntil([&] { return !latest(console()).jog.active; }, 20.0))
        << "the jog did not stop at a limit";
    QTest::qWait(500);
    const service::ServiceSnapshot s = latest(console());
    const QString why = QString::fromUtf8(s.jog.reason.c_str());
    std::printf("[measured] leg %d stopped %+.3f mm from home: \"%s\"\n", kLimitLeg + 1,
                (s.legs[kLimitLeg].lengthM - start) * 1e3, s.jog.reason.c_str());
    EXPECT_TRUE(why.startsWith(QLatin1String("jog stopped at"))) << why.toStdString();
    // The limit named with its value (one leg alone tilts the platform out of the task
    // sphere long before its stroke ends).
    EXPECT_TRUE(why.contains(QLatin1String("leg 3"))) << why.toStdString();
    EXPECT_TRUE(why.contains(QLatin1String("soft task sphere of 73.00 mm"))) << why.toStdString();
    EXPECT_EQ(s.state, SupervisorState::Homed);
    EXPECT_TRUE(page().commissioning());
    EXPECT_TRUE(waitUntil([&] { return label("jogReason")->text() == why; }, 1.0))
        << label("jogReason")->text().toStdString();
    QTest::mouseRelease(plus(kLimitLeg), Qt::LeftButton);
    // An increment further: refused, the reply's reason on the page.
    page().setContinuous(false);
    page().selectStepIndex(0);
    const double atLimit = latest(console()).legs[kLimitLeg].lengthM;
    const std::uint64_t started = latest(console()).jog.started;
    QTest::mouseClick(plus(kLimitLeg), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(
        [&] { return label("jogReason")->text().startsWith(QLatin1String("jog refused")); }, 2.0))
        << label("jogReason")->text().toStdString();
    const QString refused = label("jogReason")->text();
    std::printf("[measured] increment beyond: \"%s\"\n", refused.toUtf8().constData());
    EXPECT_TRUE(refused.contains(QLatin1String("soft limit"))) << refused.toStdString();
    EXPECT_TRUE(refused.contains(QLatin1String("task sphere"))) << refused.toStdString();
    QTest::qWait(500);
    EXPECT_EQ(latest(console()).jog.started, started);
    EXPECT_NEAR(latest(console()).legs[kLimitLeg].lengthM, atLimit, 2 * kLegCountM);
    // A continuous jog further, held: refused at its start, and the refusal stays shown while
    // the button is held (the page stops renewing what the core does not hold).
    page().setContinuous(true);
    label("jogReason")->clear();
    QTest::mousePress(plus(kLimitLeg), Qt::LeftButton);
    ASSERT_TRUE(waitUntil(
        [&] { return label("jogReason")->text().startsWith(QLatin1String("jog refused")); }, 2.0))
        << label("jogReason")->text().toStdString();
    QTest::qWait(600);  // six renewal periods
    EXPECT_TRUE(label("jogReason")->text().contains(QLatin1String("soft limit")))
        << label("jogReason")->text().toStdString();
    EXPECT_EQ(latest(console()).jog.started, started);
    QTest::mouseRelease(plus(kLimitLeg), Qt::LeftButton);
    find<QSlider>(page(), "jogSpeed")->setValue(kSpeedSlider);
}

// 6. STOP while a continuous jog runs: the machine e-stops, the jog ends, the page leaves
// commissioning mode and says why. (Leg 3 shortening: back inside after the soft-limit test
// when the suite shares its console.)
TEST_F(ConsoleJog, StopWhileHeldEndsTheJogAndLeavesCommissioningMode) {
    ASSERT_NO_FATAL_FAILURE(readyToJog());
    QTest::mousePress(minus(kLimitLeg), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return latest(console()).jog.active; }, 2.0));
    QTest::qWait(800);
    ASSERT_TRUE(latest(console()).jog.active);
    const double atStop = legLength(console(), kLimitLeg);
    QTest::mouseClick(find(console().window(), "stopButton"), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return latest(console()).state == SupervisorState::EStop; }, 2.0));
    ASSERT_TRUE(waitUntil([&] { return !latest(console()).jog.active; }, 2.0));
    ASSERT_TRUE(waitUntil([&] { return !page().commissioning(); }, 2.0));
    QTest::qWait(500);
    const double rest = legLength(console(), kLimitLeg);
    std::printf("[measured] after STOP %.4f mm; core: \"%s\"; page: \"%s\"\n",
                (atStop - rest) * 1e3, latest(console()).jog.reason.c_str(),
                label("commissioningState")->text().toUtf8().constData());
    const QString mode = label("commissioningState")->text();
    EXPECT_TRUE(mode.contains(QLatin1String("jogs are locked"))) << mode.toStdString();
    EXPECT_TRUE(mode.contains(QLatin1String("left Homed"))) << mode.toStdString();
    EXPECT_TRUE(mode.contains(QLatin1String(toString(SupervisorState::EStop))))
        << mode.toStdString();
    EXPECT_TRUE(reasonOf(console()).startsWith(QLatin1String("jog cancelled")))
        << reasonOf(console()).toStdString();
    for (int i = 0; i < 6; ++i) EXPECT_FALSE(minus(i)->isEnabled()) << i;
    QTest::mouseRelease(minus(kLimitLeg), Qt::LeftButton);
    EXPECT_FALSE(latest(console()).jog.active);
}

}  // namespace
}  // namespace m3::ui
