// The supervisor: every transition allowed and refused with its reason, e-stop from every state,
// reset never restarting motion, each limit tripping with its alarm, NaN anywhere, and the
// command gates never passing NaN or out-of-limit commands. Expected texts and states come
// from the rules of issue 4 and the transition table in Supervisor.hpp, not from running it.
#include "core/runtime/Supervisor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "core/devices/StewartController.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "tests/core/AllocationCounter.hpp"
#include "tests/core/TestConfig.hpp"

// Allocation counter for the hot-path checks (this test executable only). GCC cannot see that
// the replaced new and delete pair malloc with free.

namespace m3 {
namespace {

using S = SupervisorState;
using C = OperatorCommand;
using E = SupervisorEvent;

constexpr double kDt = 1.0 / 330.0;

SafetyLimits testLimits() {
    return SafetyLimits::fromConfig(test::fiftyMetreModel());
}

double midStroke(const SafetyLimits& limits) {
    return 0.5 * (limits.legGeometry.legMinM + limits.legGeometry.legMaxM);
}

/// Everything well inside the limits, tracker fresh.
SafetyInputs nominalInputs(const SafetyLimits& limits) {
    SafetyInputs in;
    in.trackerLocked = true;
    in.trackerAgeS = 0.004;
    in.cabinPose << 0.0, 0.0, 13.0, 0.0, 0.0, 0.0;
    in.cableTensionN.fill(1000.0);
    in.legLengthsM.setConstant(midStroke(limits));
    return in;
}

/// A supervisor and a clock, with helpers to walk it to any state.
struct Rig {
    SafetyLimits limits = testLimits();
    Supervisor sup{limits};
    SafetyInputs in = nominalInputs(limits);
    SafetyVerdict verdict;
    double t = 0.0;

    void tick() {
        t += kDt;
        sup.check(in, t, verdict);
    }
    CommandResult cmd(C c) { return sup.command(c, t); }
    CommandResult ev(E e) { return sup.notify(e, t); }

    void walkTo(S target) {
        tick();
        if (target == S::EStop) return;
        ASSERT_TRUE(cmd(C::Reset).accepted);
        tick();
        if (target == S::Disabled) return;
        ASSERT_TRUE(cmd(C::Enable).accepted);
        tick();
        if (target == S::Enabled) return;
        if (target == S::Fault) {
            in.winchFaultBits[0] = devices::cable_fault::kDriveAlarm;
            tick();
            in.winchFaultBits[0] = 0;
            tick();
            ASSERT_EQ(sup.state(), S::Fault);
            return;
        }
        ASSERT_TRUE(cmd(C::Home).accepted);
        tick();
        ASSERT_TRUE(ev(E::HomingDone).accepted);
        tick();
        if (target == S::Homed) return;
        ASSERT_TRUE(ev(E::PathLoaded).accepted);
        tick();
        if (target == S::Ready) return;
        ASSERT_TRUE(cmd(C::Start).accepted);
        tick();
        if (target == S::Preadjusting) return;
        ASSERT_TRUE(ev(E::PreadjustDone).accepted);
        tick();
        if (target == S::Tracking) return;
        ASSERT_TRUE(cmd(C::Hold).accepted);
        tick();
        ASSERT_EQ(target, S::Holding);
    }
};

const S kAllStates[] = {S::EStop,        S::Disabled, S::Enabled, S::Homed, S::Ready,
                        S::Preadjusting, S::Tracking, S::Holding, S::Fault};

// ----------------------------------------------------------------------------------------------
// Transitions

TEST(Supervisor, StartsInEStopWithEverythingStopped) {
    Rig rig;
    EXPECT_EQ(rig.sup.state(), S::EStop);
    rig.tick();
    EXPECT_EQ(rig.verdict.state, S::EStop);
    EXPECT_FALSE(rig.verdict.drivesEnabled);
    EXPECT_FALSE(rig.verdict.allowWinchMotion);
    EXPECT_FALSE(rig.verdict.allowLegMotion);
    EXPECT_TRUE(rig.verdict.holdFeed);
}

TEST(Supervisor, EnableNeedsACheckFirst) {
    Rig rig;
    ASSERT_TRUE(rig.cmd(C::Reset).accepted);
    const CommandResult r = rig.cmd(C::Enable);
    EXPECT_FALSE(r.accepted);
    EXPECT_EQ(r.reason.view(), "enable refused: no safety check yet");
}

// What each state lets the actuators do (the table in Supervisor.hpp).
TEST(Supervisor, VerdictPerState) {
    struct Row {
        S state;
        bool drives, winches, legs, holdFeed;
    };
    const Row rows[] = {
        {S::EStop, false, false, false, true},  {S::Disabled, false, false, false, true},
        {S::Enabled, true, false, false, true}, {S::Homed, true, false, true, true},
        {S::Ready, true, false, true, true},    {S::Preadjusting, true, false, true, true},
        {S::Tracking, true, true, true, false}, {S::Holding, true, false, true, true},
        {S::Fault, false, false, false, true},
    };
    for (const Row& row : rows) {
        Rig rig;
        rig.walkTo(row.state);
        rig.tick();
        SCOPED_TRACE(toString(row.state));
        ASSERT_EQ(rig.verdict.state, row.state);
        EXPECT_EQ(rig.verdict.drivesEnabled, row.drives);
        EXPECT_EQ(rig.verdict.allowWinchMotion, row.winches);
        EXPECT_EQ(rig.verdict.allowLegMotion, row.legs);
        EXPECT_EQ(rig.verdict.holdFeed, row.holdFeed);
    }
}

struct Expectation {
    bool accepted;
    S after;
    const char* reason;  // exact refusal text ("" when accepted)
};

// Every operator command in every state: accepted with the next state, or refused with the
// reason the rules give.
TEST(Supervisor, EveryCommandInEveryState) {
    const auto refused = [](S s, const char* why) { return Expectation{false, s, why}; };
    const auto to = [](S s) { return Expectation{true, s, ""}; };
    struct Case {
        S from;
        C command;
        Expectation expected;
    };
    const std::vector<Case> cases = {
        // enable
        {S::EStop, C::Enable, refused(S::EStop, "enable refused: e-stop active; reset first")},
        {S::Disabled, C::Enable, to(S::Enabled)},
        {S::Enabled, C::Enable,
         refused(S::Enabled, "enable refused: already enabled (state enabled)")},
        {S::Homed, C::Enable, refused(S::Homed, "enable refused: already enabled (state homed)")},
        {S::Ready, C::Enable, refused(S::Ready, "enable refused: already enabled (state ready)")},
        {S::Preadjusting, C::Enable,
         refused(S::Preadjusting, "enable refused: already enabled (state preadjusting)")},
        {S::Tracking, C::Enable,
         refused(S::Tracking, "enable refused: already enabled (state tracking)")},
        {S::Holding, C::Enable,
         refused(S::Holding, "enable refused: already enabled (state holding)")},
        {S::Fault, C::Enable, refused(S::Fault, "enable refused: fault latched; reset first")},
        // disable
        {S::EStop, C::Disable,
         refused(S::EStop, "disable refused: drives already off (state estop)")},
        {S::Disabled, C::Disable,
         refused(S::Disabled, "disable refused: drives already off (state disabled)")},
        {S::Enabled, C::Disable, to(S::Disabled)},
        {S::Homed, C::Disable, to(S::Disabled)},
        {S::Ready, C::Disable, to(S::Disabled)},
        {S::Preadjusting, C::Disable,
         refused(S::Preadjusting,
                 "disable refused: motion in progress (state preadjusting); hold or abort first")},
        {S::Tracking, C::Disable,
         refused(S::Tracking,
                 "disable refused: motion in progress (state tracking); hold or abort first")},
        {S::Holding, C::Disable,
         refused(S::Holding,
                 "disable refused: motion in progress (state holding); hold or abort first")},
        {S::Fault, C::Disable,
         refused(S::Fault, "disable refused: drives already off (state fault)")},
        // home
        {S::EStop, C::Home, refused(S::EStop, "home refused: not enabled (state estop)")},
        {S::Disabled, C::Home, refused(S::Disabled, "home refused: not enabled (state disabled)")},
        {S::Enabled, C::Home, to(S::Enabled)},
        {S::Homed, C::Home, to(S::Enabled)},
        {S::Ready, C::Home, to(S::Enabled)},
        {S::Preadjusting, C::Home,
         refused(S::Preadjusting, "home refused: motion in progress (state preadjusting)")},
        {S::Tracking, C::Home,
         refused(S::Tracking, "home refused: motion in progress (state tracking)")},
        {S::Holding, C::Home,
         refused(S::Holding, "home refused: motion in progress (state holding)")},
        {S::Fault, C::Home, refused(S::Fault, "home refused: not enabled (state fault)")},
        // start
        {S::EStop, C::Start, refused(S::EStop, "start refused: e-stop active")},
        {S::Disabled, C::Start, refused(S::Disabled, "start refused: not enabled")},
        {S::Enabled, C::Start, refused(S::Enabled, "start refused: not homed")},
        {S::Homed, C::Start, refused(S::Homed, "start refused: no path loaded")},
        {S::Ready, C::Start, to(S::Preadjusting)},
        {S::Preadjusting, C::Start,
         refused(S::Preadjusting, "start refused: already running (state preadjusting)")},
        {S::Tracking, C::Start,
         refused(S::Tracking, "start refused: already running (state tracking)")},
        {S::Holding, C::Start,
         refused(S::Holding, "start refused: already running (state holding)")},
        {S::Fault, C::Start, refused(S::Fault, "start refused: fault latched")},
        // hold
        {S::EStop, C::Hold, refused(S::EStop, "hold refused: not moving (state estop)")},
        {S::Disabled, C::Hold, refused(S::Disabled, "hold refused: not moving (state disabled)")},
        {S::Enabled, C::Hold, refused(S::Enabled, "hold refused: not moving (state enabled)")},
        {S::Homed, C::Hold, refused(S::Homed, "hold refused: not moving (state homed)")},
        {S::Ready, C::Hold, refused(S::Ready, "hold refused: not moving (state ready)")},
        {S::Preadjusting, C::Hold, to(S::Holding)},
        {S::Tracking, C::Hold, to(S::Holding)},
        {S::Holding, C::Hold, refused(S::Holding, "hold refused: already holding")},
        {S::Fault, C::Hold, refused(S::Fault, "hold refused: not moving (state fault)")},
        // resume
        {S::EStop, C::Resume, refused(S::EStop, "resume refused: not holding (state estop)")},
        {S::Disabled, C::Resume,
         refused(S::Disabled, "resume refused: not holding (state disabled)")},
        {S::Enabled, C::Resume, refused(S::Enabled, "resume refused: not holding (state enabled)")},
        {S::Homed, C::Resume, refused(S::Homed, "resume refused: not holding (state homed)")},
        {S::Ready, C::Resume, refused(S::Ready, "resume refused: not holding (state ready)")},
        {S::Preadjusting, C::Resume,
         refused(S::Preadjusting, "resume refused: not holding (state preadjusting)")},
        {S::Tracking, C::Resume,
         refused(S::Tracking, "resume refused: not holding (state tracking)")},
        {S::Holding, C::Resume, to(S::Tracking)},
        {S::Fault, C::Resume, refused(S::Fault, "resume refused: not holding (state fault)")},
        // abort
        {S::EStop, C::Abort, refused(S::EStop, "abort refused: nothing to abort (state estop)")},
        {S::Disabled, C::Abort,
         refused(S::Disabled, "abort refused: nothing to abort (state disabled)")},
        {S::Enabled, C::Abort,
         refused(S::Enabled, "abort refused: nothing to abort (state enabled)")},
        {S::Homed, C::Abort, refused(S::Homed, "abort refused: nothing to abort (state homed)")},
        {S::Ready, C::Abort, to(S::Homed)},
        {S::Preadjusting, C::Abort, to(S::Homed)},
        {S::Tracking, C::Abort, to(S::Homed)},
        {S::Holding, C::Abort, to(S::Homed)},
        {S::Fault, C::Abort, refused(S::Fault, "abort refused: nothing to abort (state fault)")},
        // reset
        {S::EStop, C::Reset, to(S::Disabled)},
        {S::Disabled, C::Reset,
         refused(S::Disabled, "reset refused: nothing to reset (state disabled)")},
        {S::Enabled, C::Reset,
         refused(S::Enabled, "reset refused: nothing to reset (state enabled)")},
        {S::Homed, C::Reset, refused(S::Homed, "reset refused: nothing to reset (state homed)")},
        {S::Ready, C::Reset, refused(S::Ready, "reset refused: nothing to reset (state ready)")},
        {S::Preadjusting, C::Reset,
         refused(S::Preadjusting, "reset refused: nothing to reset (state preadjusting)")},
        {S::Tracking, C::Reset,
         refused(S::Tracking, "reset refused: nothing to reset (state tracking)")},
        {S::Holding, C::Reset,
         refused(S::Holding, "reset refused: nothing to reset (state holding)")},
        {S::Fault, C::Reset, to(S::Disabled)},
    };
    ASSERT_EQ(cases.size(), 8u * 9u);  // e-stop has its own test
    for (const Case& c : cases) {
        Rig rig;
        rig.walkTo(c.from);
        SCOPED_TRACE(std::string(toString(c.command)) + " in " + toString(c.from));
        const CommandResult r = rig.cmd(c.command);
        EXPECT_EQ(r.accepted, c.expected.accepted);
        EXPECT_EQ(r.before, c.from);
        EXPECT_EQ(r.after, c.expected.after);
        EXPECT_EQ(rig.sup.state(), c.expected.after);
        EXPECT_EQ(r.reason.view(), c.expected.reason);
    }
}

TEST(Supervisor, EveryEventInEveryState) {
    struct Case {
        S from;
        E event;
        Expectation expected;
    };
    std::vector<Case> cases;
    for (S s : kAllStates) {
        const std::string st = toString(s);
        const bool moving = s == S::Preadjusting || s == S::Tracking || s == S::Holding;
        static std::vector<std::string> texts;  // keep the reasons alive for the table
        texts.reserve(64);
        const auto refused = [&](const std::string& why) {
            texts.push_back(why);
            return Expectation{false, s, texts.back().c_str()};
        };
        // HomingDone: only while homing (Enabled after `home`; walkTo(Enabled) has not homed).
        cases.push_back({s, E::HomingDone,
                         refused("homing done refused: no homing in progress (state " + st + ")")});
        if (s == S::Homed || s == S::Ready)
            cases.push_back({s, E::PathLoaded, {true, S::Ready, ""}});
        else if (moving)
            cases.push_back(
                {s, E::PathLoaded,
                 refused("path loaded refused: motion in progress (state " + st + ")")});
        else
            cases.push_back(
                {s, E::PathLoaded, refused("path loaded refused: not homed (state " + st + ")")});
        if (s == S::Preadjusting)
            cases.push_back({s, E::PreadjustDone, {true, S::Tracking, ""}});
        else
            cases.push_back(
                {s, E::PreadjustDone,
                 refused("preadjust done refused: not preadjusting (state " + st + ")")});
        if (s == S::Tracking)
            cases.push_back({s, E::PathDone, {true, S::Homed, ""}});
        else
            cases.push_back(
                {s, E::PathDone, refused("path done refused: not tracking (state " + st + ")")});
    }
    for (const Case& c : cases) {
        Rig rig;
        rig.walkTo(c.from);
        SCOPED_TRACE(std::string(toString(c.event)) + " in " + toString(c.from));
        const CommandResult r = rig.ev(c.event);
        EXPECT_EQ(r.accepted, c.expected.accepted);
        EXPECT_EQ(rig.sup.state(), c.expected.after);
        EXPECT_EQ(r.reason.view(), c.expected.reason);
    }
}

TEST(Supervisor, HomingRunsFromHomeToHomingDone) {
    Rig rig;
    rig.walkTo(S::Enabled);
    EXPECT_FALSE(rig.sup.homingInProgress());
    ASSERT_TRUE(rig.cmd(C::Home).accepted);
    EXPECT_TRUE(rig.sup.homingInProgress());
    const CommandResult again = rig.cmd(C::Home);
    EXPECT_FALSE(again.accepted);
    EXPECT_EQ(again.reason.view(), "home refused: homing in progress");
    ASSERT_TRUE(rig.ev(E::HomingDone).accepted);
    EXPECT_EQ(rig.sup.state(), S::Homed);
    EXPECT_FALSE(rig.sup.homingInProgress());
}

TEST(Supervisor, ResumeReturnsToTheStateHeldFrom) {
    Rig rig;
    rig.walkTo(S::Preadjusting);
    ASSERT_TRUE(rig.cmd(C::Hold).accepted);
    rig.tick();
    EXPECT_EQ(rig.sup.stopReason().view(), "holding: operator hold");
    const CommandResult r = rig.cmd(C::Resume);
    EXPECT_TRUE(r.accepted);
    EXPECT_EQ(rig.sup.state(), S::Preadjusting);
}

TEST(Supervisor, PathDoneEndsInHomedWithTheWinchesStopped) {
    Rig rig;
    rig.walkTo(S::Tracking);
    ASSERT_TRUE(rig.ev(E::PathDone).accepted);
    rig.tick();
    EXPECT_EQ(rig.verdict.state, S::Homed);
    EXPECT_FALSE(rig.verdict.allowWinchMotion);
    EXPECT_TRUE(rig.verdict.holdFeed);
}

// Positioning moves in Homed and Ready need no tracker: a dropout there blocks only `start`.
TEST(Supervisor, PositioningMovesInHomedAndReadyNeedNoTracker) {
    for (S s : {S::Homed, S::Ready}) {
        Rig rig;
        rig.walkTo(s);
        rig.in.trackerLocked = false;
        rig.in.trackerAgeS = HUGE_VAL;
        rig.tick();
        EXPECT_EQ(rig.verdict.state, s);
        EXPECT_TRUE(rig.verdict.allowLegMotion);
        GateResult g;
        Vec6 target = rig.in.legLengthsM;
        target[0] += 0.0005;
        EXPECT_TRUE(rig.sup.gateLegLengths(target, rig.t, g)) << g.reason.c_str();
    }
}

// ----------------------------------------------------------------------------------------------
// E-stop and reset

TEST(Supervisor, EStopCommandFromEveryStateStopsEverythingInTheSameCycle) {
    for (S s : kAllStates) {
        Rig rig;
        rig.walkTo(s);
        SCOPED_TRACE(toString(s));
        const CommandResult r = rig.cmd(C::EStop);
        EXPECT_TRUE(r.accepted);
        EXPECT_TRUE(r.reason.empty());
        EXPECT_EQ(rig.sup.state(), S::EStop);
        // The same cycle's check already says stop.
        rig.sup.check(rig.in, rig.t, rig.verdict);
        EXPECT_EQ(rig.verdict.state, S::EStop);
        EXPECT_FALSE(rig.verdict.drivesEnabled);
        EXPECT_FALSE(rig.verdict.allowWinchMotion);
        EXPECT_FALSE(rig.verdict.allowLegMotion);
        EXPECT_TRUE(rig.verdict.holdFeed);
        const Alarm* a = rig.sup.alarms().newest();
        ASSERT_NE(a, nullptr);
        EXPECT_EQ(a->code, AlarmCode::EStopCommanded);
        EXPECT_EQ(a->severity, AlarmSeverity::Emergency);
        EXPECT_EQ(a->text.view(), "e-stop commanded by the operator");
        // Gates refuse at once, even before the next check.
        GateResult g;
        EXPECT_FALSE(rig.sup.gateLegLengths(rig.in.legLengthsM, rig.t + kDt, g));
    }
}

TEST(Supervisor, EStopInputFromEveryStateTakesEffectInThatCheck) {
    for (S s : kAllStates) {
        Rig rig;
        rig.walkTo(s);
        SCOPED_TRACE(toString(s));
        rig.in.eStopPressed = true;
        rig.tick();
        EXPECT_EQ(rig.verdict.state, S::EStop);
        EXPECT_FALSE(rig.verdict.drivesEnabled);
        EXPECT_FALSE(rig.verdict.allowWinchMotion);
        EXPECT_FALSE(rig.verdict.allowLegMotion);
        EXPECT_EQ(rig.sup.stopReason().view(), "e-stop: e-stop input pressed");
        // Reset is refused while the chain is open, accepted once it closes.
        const CommandResult held = rig.cmd(C::Reset);
        EXPECT_FALSE(held.accepted);
        EXPECT_EQ(held.reason.view(), "reset refused: e-stop input still pressed");
        rig.in.eStopPressed = false;
        rig.tick();
        EXPECT_TRUE(rig.cmd(C::Reset).accepted);
        EXPECT_EQ(rig.sup.state(), S::Disabled);
    }
}

// From Fault and EStop, reset goes to Disabled and no event or command but the operator's own
// enable/home/start sequence brings motion back.
TEST(Supervisor, ResetNeverRestartsMotion) {
    for (S stopped : {S::EStop, S::Fault}) {
        for (S before : {S::Preadjusting, S::Tracking, S::Holding}) {
            Rig rig;
            rig.walkTo(before);
            SCOPED_TRACE(std::string(toString(before)) + " -> " + toString(stopped));
            if (stopped == S::EStop) {
                rig.cmd(C::EStop);
            } else {
                rig.in.legFaultBits[2] = devices::axis_fault::kFollowingError;
                rig.tick();
                rig.in.legFaultBits[2] = 0;
            }
            ASSERT_EQ(rig.sup.state(), stopped);
            ASSERT_TRUE(rig.cmd(C::Reset).accepted);
            EXPECT_EQ(rig.sup.state(), S::Disabled);
            rig.tick();
            EXPECT_FALSE(rig.verdict.drivesEnabled);
            EXPECT_FALSE(rig.verdict.allowWinchMotion);
            EXPECT_FALSE(rig.verdict.allowLegMotion);
            // Nothing the runtime or the operator says short of a new sequence moves it.
            for (E e : {E::HomingDone, E::PathLoaded, E::PreadjustDone, E::PathDone})
                EXPECT_FALSE(rig.ev(e).accepted) << toString(e);
            for (C c : {C::Resume, C::Start, C::Home, C::Hold, C::Reset})
                EXPECT_FALSE(rig.cmd(c).accepted) << toString(c);
            rig.tick();
            EXPECT_EQ(rig.verdict.state, S::Disabled);
            EXPECT_FALSE(rig.verdict.allowLegMotion);
        }
    }
}

// ----------------------------------------------------------------------------------------------
// Limits

struct LimitCase {
    const char* name;
    std::function<void(SafetyInputs&, const SafetyLimits&)> inject;
    AlarmCode code;
    int axis;
    std::string textStart;  // the alarm text starts with this
    S state;                // reached from Tracking
};

std::vector<LimitCase> limitCases(const SafetyLimits& limits) {
    namespace cf = devices::cable_fault;
    namespace af = devices::axis_fault;
    const StewartGeometry& g = limits.legGeometry;
    char aboveMax[120];
    std::snprintf(aboveMax, sizeof aboveMax, "leg 2 length %.5f m above the maximum %.5f m",
                  g.legMaxM + 0.002, g.legMaxM);
    char belowMin[120];
    std::snprintf(belowMin, sizeof belowMin, "leg 5 length %.5f m below the minimum %.5f m",
                  g.legMinM - 0.002, g.legMinM);
    return {
        // The tension window of the default configuration is [200, 5000] N (Config.hpp).
        {"tension low", [](SafetyInputs& in, const SafetyLimits&) { in.cableTensionN[2] = 150.0; },
         AlarmCode::TensionLow, 3, "cable 3 tension 150.0 N below the minimum 200.0 N", S::Fault},
        {"tension high",
         [](SafetyInputs& in, const SafetyLimits&) { in.cableTensionN[5] = 5200.0; },
         AlarmCode::TensionHigh, 6, "cable 6 tension 5200.0 N above the maximum 5000.0 N",
         S::Fault},
        {"leg too long",
         [](SafetyInputs& in, const SafetyLimits& l) {
             in.legLengthsM[1] = l.legGeometry.legMaxM + 0.002;
         },
         AlarmCode::LegStroke, 2, aboveMax, S::Fault},
        {"leg too short",
         [](SafetyInputs& in, const SafetyLimits& l) {
             in.legLengthsM[4] = l.legGeometry.legMinM - 0.002;
         },
         AlarmCode::LegStroke, 5, belowMin, S::Fault},
        // 0.305 m/s and 7.7 m/s^2 (DESIGN §1) times the 1.25 allowance for measured rates.
        {"leg speed", [](SafetyInputs& in, const SafetyLimits&) { in.legSpeedsMPerS[3] = -0.5; },
         AlarmCode::LegSpeed, 4, "leg 4 speed 0.5000 m/s above the limit 0.381", S::Fault},
        {"leg accel", [](SafetyInputs& in, const SafetyLimits&) { in.legAccelsMPerS2[0] = 12.0; },
         AlarmCode::LegAccel, 1, "leg 1 acceleration 12.000 m/s^2 above the limit 9.62", S::Fault},
        {"winch following error",
         [](SafetyInputs& in, const SafetyLimits&) { in.winchFollowingErrorM[4] = 0.03; },
         AlarmCode::WinchFollowingError, 5,
         "winch 5 following error 30.0 mm above the limit 5.0 mm", S::Fault},
        // Half the motion controller's 2 mm trip.
        {"leg following error",
         [](SafetyInputs& in, const SafetyLimits&) { in.legFollowingErrorM[5] = -0.0015; },
         AlarmCode::LegFollowingError, 6, "leg 6 following error 1.500 mm above the limit 1.000 mm",
         S::Fault},
        {"winch drive alarm",
         [](SafetyInputs& in, const SafetyLimits&) { in.winchFaultBits[1] = cf::kDriveAlarm; },
         AlarmCode::WinchDriveFault, 2, "winch 2 drive fault: drive alarm", S::Fault},
        {"winch overload and following",
         [](SafetyInputs& in, const SafetyLimits&) {
             in.winchFaultBits[3] = cf::kOverload | cf::kFollowingError;
         },
         AlarmCode::WinchDriveFault, 4, "winch 4 drive fault: following error, overload", S::Fault},
        {"leg overload",
         [](SafetyInputs& in, const SafetyLimits&) { in.legFaultBits[4] = af::kOverload; },
         AlarmCode::LegDriveFault, 5, "leg 5 drive fault: overload", S::Fault},
        {"leg limit switch",
         [](SafetyInputs& in, const SafetyLimits&) { in.legFaultBits[0] = af::kLimitSwitch; },
         AlarmCode::LegDriveFault, 1, "leg 1 drive fault: limit switch", S::Fault},
        {"leg controller silent",
         [](SafetyInputs& in, const SafetyLimits&) { in.legFaultBits[2] = af::kNotResponding; },
         AlarmCode::LegDriveFault, 3, "leg 3 drive fault: not responding", S::Fault},
        {"tracker lost", [](SafetyInputs& in, const SafetyLimits&) { in.trackerLocked = false; },
         AlarmCode::TrackerLost, 0, "tracker lock lost", S::Holding},
        {"tracker stale", [](SafetyInputs& in, const SafetyLimits&) { in.trackerAgeS = 0.12; },
         AlarmCode::TrackerStale, 0, "tracker data stale (age 0.12 s > 0.05 s)", S::Holding},
        {"tracker never seen",
         [](SafetyInputs& in, const SafetyLimits&) { in.trackerAgeS = HUGE_VAL; },
         AlarmCode::TrackerStale, 0, "tracker data stale (no sample yet)", S::Holding},
        {"tracker frozen",
         [](SafetyInputs& in, const SafetyLimits&) { in.trackerRepeatedSamples = 10; },
         AlarmCode::TrackerFrozen, 0, "tracker data frozen (10 identical samples, limit 10)",
         S::Holding},
    };
}

TEST(Supervisor, EachLimitTripsWithItsAlarmAndState) {
    const SafetyLimits limits = testLimits();
    for (const LimitCase& c : limitCases(limits)) {
        Rig rig;
        rig.walkTo(S::Tracking);
        SCOPED_TRACE(c.name);
        const std::uint64_t before = rig.sup.alarms().latestSequence();
        c.inject(rig.in, rig.limits);
        rig.tick();
        EXPECT_EQ(rig.verdict.state, c.state);
        // Whatever the cause, the winches stop and the feed is held in the same cycle; a fault
        // stops every axis (no leg motion, drives off), a tracker dropout holds the legs too.
        EXPECT_FALSE(rig.verdict.allowWinchMotion);
        EXPECT_TRUE(rig.verdict.holdFeed);
        EXPECT_FALSE(rig.verdict.allowLegMotion);
        EXPECT_EQ(rig.verdict.drivesEnabled, c.state != S::Fault);
        ASSERT_EQ(rig.sup.alarms().latestSequence(), before + 1);
        const Alarm* a = rig.sup.alarms().newest();
        ASSERT_NE(a, nullptr);
        EXPECT_EQ(a->code, c.code);
        EXPECT_EQ(a->axis, c.axis);
        EXPECT_EQ(a->severity, c.state == S::Fault ? AlarmSeverity::Fault : AlarmSeverity::Hold);
        EXPECT_EQ(a->text.view().substr(0, c.textStart.size()), c.textStart) << a->text.c_str();
        EXPECT_TRUE(rig.sup.conditionActive(c.code));
        const std::string expectedPrefix = c.state == S::Fault ? "fault: " : "holding: ";
        EXPECT_EQ(std::string(rig.sup.stopReason().view()), expectedPrefix + a->text.c_str());
        // Alarms are raised on the onset, not every cycle.
        rig.tick();
        EXPECT_EQ(rig.sup.alarms().latestSequence(), before + 1);
    }
}

TEST(Supervisor, ConditionsWhileDisabledWarnAndBlockEnable) {
    const SafetyLimits limits = testLimits();
    for (const LimitCase& c : limitCases(limits)) {
        if (c.code == AlarmCode::LegDriveFault && c.axis == 1) continue;  // end switch: see below
        Rig rig;
        rig.walkTo(S::Disabled);
        SCOPED_TRACE(c.name);
        c.inject(rig.in, rig.limits);
        rig.tick();
        EXPECT_EQ(rig.sup.state(), S::Disabled);
        const Alarm* a = rig.sup.alarms().newest();
        ASSERT_NE(a, nullptr);
        EXPECT_EQ(a->code, c.code);
        EXPECT_EQ(a->severity, AlarmSeverity::Warning);
        const CommandResult r = rig.cmd(C::Enable);
        EXPECT_FALSE(r.accepted);
        EXPECT_EQ(std::string(r.reason.view()),
                  "enable refused: fault active: " + std::string(a->text.c_str()));
        // Once the condition clears, enable is accepted.
        rig.in = nominalInputs(rig.limits);
        rig.tick();
        EXPECT_TRUE(rig.cmd(C::Enable).accepted);
    }
}

// The retracted end switch is where homing goes and where the legs rest until the positioning
// move leaves it: not a fault while homing or homed, a fault once a path runs.
TEST(Supervisor, EndSwitchIsAFaultOnlyWhileAPathRuns) {
    Rig rig;
    rig.walkTo(S::Enabled);
    ASSERT_TRUE(rig.cmd(C::Home).accepted);
    rig.in.legFaultBits.fill(devices::axis_fault::kLimitSwitch);
    rig.tick();
    EXPECT_EQ(rig.sup.state(), S::Enabled);
    ASSERT_TRUE(rig.ev(E::HomingDone).accepted);
    rig.tick();
    EXPECT_EQ(rig.sup.state(), S::Homed);
    ASSERT_TRUE(rig.ev(E::PathLoaded).accepted);
    rig.in.legFaultBits.fill(0);
    rig.tick();
    ASSERT_TRUE(rig.cmd(C::Start).accepted);
    rig.in.legFaultBits[3] = devices::axis_fault::kLimitSwitch;
    rig.tick();
    EXPECT_EQ(rig.sup.state(), S::Fault);
    EXPECT_EQ(rig.sup.alarms().newest()->text.view(), "leg 4 drive fault: limit switch");
}

// Status bits (disabled, not homed, stream timeout) are not faults.
TEST(Supervisor, AxisStatusBitsAreNotFaults) {
    Rig rig;
    rig.walkTo(S::Holding);
    namespace af = devices::axis_fault;
    rig.in.legFaultBits.fill(af::kDisabled | af::kNotHomed | af::kStreamTimeout);
    rig.tick();
    EXPECT_EQ(rig.sup.state(), S::Holding);
}

TEST(Supervisor, TrackerDropoutHoldsAndResumesOnlyByOperatorOnceFresh) {
    Rig rig;
    rig.walkTo(S::Tracking);
    rig.in.trackerAgeS = 0.12;
    rig.tick();
    ASSERT_EQ(rig.sup.state(), S::Holding);
    EXPECT_FALSE(rig.verdict.allowWinchMotion);
    EXPECT_TRUE(rig.verdict.holdFeed);
    EXPECT_FALSE(rig.verdict.allowLegMotion);  // no data to compensate with
    // The example refusal, word for word.
    CommandResult r = rig.cmd(C::Resume);
    EXPECT_FALSE(r.accepted);
    EXPECT_EQ(r.reason.view(),
              "resume refused: fault active: tracker data stale (age 0.12 s > 0.05 s)");
    // Fresh data alone does not resume: the operator must.
    rig.in.trackerAgeS = 0.004;
    for (int i = 0; i < 10; ++i) rig.tick();
    EXPECT_EQ(rig.sup.state(), S::Holding);
    EXPECT_TRUE(rig.verdict.allowLegMotion);  // compensating again while holding
    EXPECT_FALSE(rig.verdict.allowWinchMotion);
    r = rig.cmd(C::Resume);
    EXPECT_TRUE(r.accepted);
    rig.tick();
    EXPECT_EQ(rig.verdict.state, S::Tracking);
    EXPECT_TRUE(rig.verdict.allowWinchMotion);
    EXPECT_FALSE(rig.verdict.holdFeed);
}

TEST(Supervisor, StartRefusedWhileTrackerIsBad) {
    Rig rig;
    rig.walkTo(S::Ready);
    rig.in.trackerLocked = false;
    rig.tick();
    EXPECT_EQ(rig.sup.state(), S::Ready);
    const CommandResult r = rig.cmd(C::Start);
    EXPECT_FALSE(r.accepted);
    EXPECT_EQ(r.reason.view(), "start refused: fault active: tracker lock lost");
}

TEST(Supervisor, FaultWinsOverTrackerDropoutInTheSameCycle) {
    Rig rig;
    rig.walkTo(S::Tracking);
    rig.in.trackerAgeS = 0.2;
    rig.in.cableTensionN[0] = 6000.0;
    rig.tick();
    EXPECT_EQ(rig.sup.state(), S::Fault);
    EXPECT_EQ(rig.sup.stopReason().view(),
              "fault: cable 1 tension 6000.0 N above the maximum 5000.0 N");
}

// Every number in the inputs, set to NaN in turn, faults the machine with the field's name.
TEST(Supervisor, NanInAnyInputTrips) {
    struct Field {
        std::string text;
        std::function<void(SafetyInputs&)> poison;
    };
    std::vector<Field> fields;
    const char* poseNames[] = {"x", "y", "z", "psi", "phi", "theta"};
    for (int k = 0; k < 6; ++k)
        fields.push_back({std::string("non-finite input: cabin pose ") + poseNames[k],
                          [k](SafetyInputs& in) { in.cabinPose[k] = NAN; }});
    for (int i = 0; i < 6; ++i) {
        const std::string n = std::to_string(i + 1);
        fields.push_back({"non-finite input: cable " + n + " tension",
                          [i](SafetyInputs& in) { in.cableTensionN[i] = NAN; }});
        fields.push_back({"non-finite input: winch " + n + " following error",
                          [i](SafetyInputs& in) { in.winchFollowingErrorM[i] = NAN; }});
        fields.push_back({"non-finite input: leg " + n + " length",
                          [i](SafetyInputs& in) { in.legLengthsM[i] = NAN; }});
        fields.push_back({"non-finite input: leg " + n + " speed",
                          [i](SafetyInputs& in) { in.legSpeedsMPerS[i] = NAN; }});
        fields.push_back({"non-finite input: leg " + n + " acceleration",
                          [i](SafetyInputs& in) { in.legAccelsMPerS2[i] = NAN; }});
        fields.push_back({"non-finite input: leg " + n + " following error",
                          [i](SafetyInputs& in) { in.legFollowingErrorM[i] = NAN; }});
    }
    fields.push_back(
        {"non-finite input: tracker age", [](SafetyInputs& in) { in.trackerAgeS = NAN; }});
    fields.push_back({"non-finite input: cable 2 tension",
                      [](SafetyInputs& in) { in.cableTensionN[1] = HUGE_VAL; }});
    ASSERT_EQ(fields.size(), 6u + 36u + 2u);
    for (const Field& f : fields) {
        Rig rig;
        rig.walkTo(S::Tracking);
        SCOPED_TRACE(f.text);
        f.poison(rig.in);
        rig.tick();
        EXPECT_EQ(rig.verdict.state, S::Fault);
        EXPECT_FALSE(rig.verdict.allowLegMotion);
        EXPECT_FALSE(rig.verdict.allowWinchMotion);
        EXPECT_TRUE(rig.sup.conditionActive(AlarmCode::NonFiniteInput));
        EXPECT_EQ(rig.sup.stopReason().view(), "fault: " + f.text);
    }
}

// ----------------------------------------------------------------------------------------------
// Command gates

TEST(Supervisor, LegGatePassesGoodCommandsAndRefusesWhenLegsMayNotMove) {
    Rig rig;
    rig.walkTo(S::Enabled);
    ASSERT_TRUE(rig.cmd(C::Home).accepted);  // the controller homes the legs itself
    rig.tick();
    GateResult g;
    const Vec6 mid = rig.in.legLengthsM;
    EXPECT_FALSE(rig.sup.gateLegLengths(mid, rig.t + kDt, g));
    EXPECT_EQ(g.reason.view(), "leg command refused: legs may not move (state enabled)");
    EXPECT_EQ(rig.sup.state(), S::Enabled);       // refusing for the state is not a fault
    ASSERT_TRUE(rig.ev(E::HomingDone).accepted);  // positioning moves from here on
    rig.tick();
    // A slow ramp (0.1 m/s) from the measured lengths passes.
    Vec6 target = mid;
    for (int k = 1; k <= 50; ++k) {
        target.array() += 0.1 * kDt;
        ASSERT_TRUE(rig.sup.gateLegLengths(target, rig.t + k * kDt, g)) << g.reason.c_str();
        EXPECT_TRUE(g.passed);
        EXPECT_EQ(g.legLengthsM, target);
    }
}

struct GateCase {
    const char* name;
    std::function<Vec6(const Vec6& mid, const StewartGeometry& g)> target;
    int axis;
    std::string reasonStart;
    bool afterAGoodCommand = false;  // judged as the second command (speed), not the first (jump)
};

TEST(Supervisor, LegGateRefusesNanAndOutOfLimitAndFaults) {
    const SafetyLimits limits = testLimits();
    const StewartGeometry& geo = limits.legGeometry;
    const double margin = limits.legCommandMarginM;
    char tooLong[140];
    // 0.5 mm beyond the command margin: still inside the physical stroke, refused anyway.
    std::snprintf(tooLong, sizeof tooLong,
                  "leg command refused: leg 3 length %.5f m above the maximum %.5f m",
                  geo.legMaxM - margin + 0.0005, geo.legMaxM - margin);
    const std::vector<GateCase> cases = {
        {"nan",
         [](const Vec6& mid, const StewartGeometry&) {
             Vec6 t = mid;
             t[1] = NAN;
             return t;
         },
         2, "leg command refused: leg 2 target not finite"},
        {"inf",
         [](const Vec6& mid, const StewartGeometry&) {
             Vec6 t = mid;
             t[5] = -HUGE_VAL;
             return t;
         },
         6, "leg command refused: leg 6 target not finite"},
        {"stroke",
         [margin](const Vec6& mid, const StewartGeometry& g) {
             Vec6 t = mid;
             t[2] = g.legMaxM - margin + 0.0005;
             return t;
         },
         3, tooLong},
        // The first command after a pause: 3 mm from the measured length, limit 1 mm.
        {"jump",
         [](const Vec6& mid, const StewartGeometry&) {
             Vec6 t = mid;
             t[3] += 0.003;
             return t;
         },
         4, "leg command refused: leg 4 jumps 3.000 mm from its measured length (limit 1.000 mm)"},
        // 3 mm in one 1/330 s cycle is 0.99 m/s, above 0.305 m/s.
        {"speed",
         [](const Vec6& mid, const StewartGeometry&) {
             Vec6 t = mid;
             t[0] += 0.003;
             return t;
         },
         1, "leg command refused: leg 1 speed 0.99", true},
    };
    for (const GateCase& c : cases) {
        Rig rig;
        rig.walkTo(S::Tracking);
        SCOPED_TRACE(c.name);
        GateResult g;
        const Vec6 target = c.target(rig.in.legLengthsM, geo);
        double t = rig.t;
        if (c.afterAGoodCommand) {
            ASSERT_TRUE(rig.sup.gateLegLengths(rig.in.legLengthsM, t, g));
        }
        EXPECT_FALSE(rig.sup.gateLegLengths(target, t + kDt, g));
        EXPECT_FALSE(g.passed);
        EXPECT_EQ(std::string(g.reason.view()).substr(0, c.reasonStart.size()), c.reasonStart)
            << g.reason.c_str();
        EXPECT_EQ(rig.sup.state(), S::Fault);
        const Alarm* a = rig.sup.alarms().newest();
        ASSERT_NE(a, nullptr);
        EXPECT_EQ(a->code, AlarmCode::LegCommandRefused);
        EXPECT_EQ(a->axis, c.axis);
        EXPECT_EQ(a->severity, AlarmSeverity::Fault);
        EXPECT_EQ(a->text.view(), g.reason.view());
        // After the refusal nothing passes, not even a good command.
        EXPECT_FALSE(rig.sup.gateLegLengths(rig.in.legLengthsM, t + 2 * kDt, g));
    }
}

TEST(Supervisor, LegGateLimitsAcceleration) {
    const SafetyLimits limits = testLimits();
    // Constant acceleration a from rest: L_k = L0 + a dt^2 k(k+1)/2, so that the speed
    // differences are a*dt exactly. 5 m/s^2 passes, 10 m/s^2 (> 7.7) is refused at the
    // third command, the first one judged for acceleration (the first is judged for its jump
    // from the measured lengths, the second for speed).
    for (double accel : {5.0, 10.0}) {
        Rig rig;
        rig.walkTo(S::Tracking);
        GateResult g;
        const Vec6 start = rig.in.legLengthsM;
        int passed = 0;
        for (int k = 1; k <= 20; ++k) {
            Vec6 target = start;
            target[4] += accel * kDt * kDt * 0.5 * k * (k + 1);
            if (!rig.sup.gateLegLengths(target, rig.t + k * kDt, g)) break;
            ++passed;
        }
        if (accel < limits.legGeometry.legMaxAccelMPerS2) {
            EXPECT_EQ(passed, 20) << g.reason.c_str();
            EXPECT_EQ(rig.sup.state(), S::Tracking);
        } else {
            EXPECT_EQ(passed, 2);
            EXPECT_EQ(std::string(g.reason.view()).substr(0, 40),
                      "leg command refused: leg 5 acceleration ");
            EXPECT_EQ(rig.sup.state(), S::Fault);
        }
    }
}

// In the control loop check() and the gate run at the same time stamp, cycle after cycle.
TEST(Supervisor, LegGateInTheLoopOrderCheckThenCommand) {
    Rig rig;
    rig.walkTo(S::Tracking);
    GateResult g;
    Vec6 target = rig.in.legLengthsM;
    for (int k = 0; k < 100; ++k) {
        rig.tick();
        target.array() += 0.2 * kDt;  // 0.2 m/s ramp, the legs following exactly
        ASSERT_TRUE(rig.sup.gateLegLengths(target, rig.t, g)) << k << ": " << g.reason.c_str();
        rig.in.legLengthsM = target;
    }
    // A cycle without a command (runtime skipped it) reseeds from the measured lengths: the
    // next command is judged for its jump, not against a stale reference.
    rig.tick();
    rig.tick();
    target.array() += 0.0005;
    EXPECT_TRUE(rig.sup.gateLegLengths(target, rig.t, g)) << g.reason.c_str();
}

TEST(Supervisor, LegGateRefusesTimeNotAdvancing) {
    Rig rig;
    rig.walkTo(S::Tracking);
    GateResult g;
    ASSERT_TRUE(rig.sup.gateLegLengths(rig.in.legLengthsM, rig.t + kDt, g));
    EXPECT_FALSE(rig.sup.gateLegLengths(rig.in.legLengthsM, rig.t + kDt, g));
    EXPECT_NE(g.reason.view().find("not after the previous command"), std::string_view::npos);
    EXPECT_EQ(rig.sup.state(), S::Fault);
}

// Random commands, a third of them poisoned or out of range: whatever passes is finite, inside
// the stroke less the margin, and within the speed limit of the previous passed command.
TEST(Supervisor, LegGateNeverPassesNanOrOutOfStroke) {
    const SafetyLimits limits = testLimits();
    const StewartGeometry& geo = limits.legGeometry;
    const double lo = geo.legMinM + limits.legCommandMarginM;
    const double hi = geo.legMaxM - limits.legCommandMarginM;
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> step(-0.5e-3, 0.5e-3);  // up to 0.165 m/s
    std::uniform_int_distribution<int> pick(0, 8);
    int passedTotal = 0;
    int refusedTotal = 0;
    for (int trial = 0; trial < 40; ++trial) {
        Rig rig;
        rig.walkTo(S::Tracking);
        Vec6 last = rig.in.legLengthsM;
        double lastT = rig.t;
        for (int k = 1; k <= 200 && rig.sup.state() == S::Tracking; ++k) {
            Vec6 target = last;
            for (int i = 0; i < 6; ++i) target[i] += step(random);
            switch (pick(random)) {
                case 0:
                    target[k % 6] = NAN;
                    break;
                case 1:
                    target[k % 6] = hi + 0.01;
                    break;
                case 2:
                    target[k % 6] = lo - 0.01;
                    break;
                default:
                    break;
            }
            GateResult g;
            const double t = rig.t + k * kDt;
            if (rig.sup.gateLegLengths(target, t, g)) {
                ++passedTotal;
                ASSERT_TRUE(g.legLengthsM.allFinite());
                for (int i = 0; i < 6; ++i) {
                    ASSERT_GE(g.legLengthsM[i], lo);
                    ASSERT_LE(g.legLengthsM[i], hi);
                    ASSERT_LE(std::abs(g.legLengthsM[i] - last[i]) / (t - lastT),
                              geo.legMaxSpeedMPerS);
                }
                last = g.legLengthsM;
                lastT = t;
            } else {
                ++refusedTotal;
                EXPECT_EQ(rig.sup.state(), S::Fault);
            }
        }
    }
    EXPECT_GT(passedTotal, 50);
    EXPECT_EQ(refusedTotal, 40);  // every trial ends at its first bad command
}

TEST(Supervisor, PlatformPoseGateUsesTheStewartLimits) {
    const SafetyLimits limits = testLimits();
    const StewartGeometry& geo = limits.legGeometry;
    {
        // Home passes and the lengths are the inverse kinematics'.
        Rig rig;
        rig.in.legLengthsM = inverseKinematics(geo, geo.homePose);
        rig.walkTo(S::Tracking);
        GateResult g;
        ASSERT_TRUE(rig.sup.gatePlatformPose(geo.homePose, rig.t + kDt, g)) << g.reason.c_str();
        EXPECT_LT((g.legLengthsM - inverseKinematics(geo, geo.homePose)).cwiseAbs().maxCoeff(),
                  1e-12);
    }
    {
        Rig rig;
        rig.walkTo(S::Tracking);
        Vec6 pose = geo.homePose;
        pose[4] = NAN;
        GateResult g;
        EXPECT_FALSE(rig.sup.gatePlatformPose(pose, rig.t + kDt, g));
        EXPECT_EQ(g.reason.view(), "leg command refused: platform pose not finite");
        EXPECT_EQ(rig.sup.state(), S::Fault);
    }
    {
        // 8 cm sideways: outside the 75 mm task sphere (DESIGN §1).
        Rig rig;
        rig.walkTo(S::Tracking);
        Vec6 pose = geo.homePose;
        pose[0] += 0.08;
        GateResult g;
        EXPECT_FALSE(rig.sup.gatePlatformPose(pose, rig.t + kDt, g));
        EXPECT_EQ(rig.sup.state(), S::Fault);
        EXPECT_EQ(rig.sup.alarms().newest()->code, AlarmCode::LegCommandRefused);
    }
}

TEST(Supervisor, WinchGate) {
    const SafetyLimits limits = testLimits();
    // 2000 rpm x 2500 pulses per motor turn = 83 333 Hz (DESIGN §1), below the card's 500 kHz.
    EXPECT_NEAR(limits.winchMaxPulseHz, 2000.0 / 60.0 * 2500.0, 1e-9);
    {
        Rig rig;
        rig.walkTo(S::Holding);
        devices::PulseCommand cmd;
        cmd.channels[0] = {100, 1000.0};
        SafetyText why;
        EXPECT_FALSE(rig.sup.gateWinchCommand(cmd, rig.t, why));
        EXPECT_EQ(why.view(), "winch command refused: winches may not move (state holding)");
        EXPECT_EQ(rig.sup.state(), S::Holding);
    }
    struct Case {
        devices::PulseOrder order;
        int channel;
        const char* reason;
    };
    const Case bad[] = {
        {{100, NAN}, 2, "winch command refused: winch 3 frequency not finite"},
        {{100, 0.0}, 4, "winch command refused: winch 5 has 100 pulses at 0.0 Hz"},
        {{100, 1e5},
         0,
         "winch command refused: winch 1 frequency 100000 Hz above the maximum 83333 Hz"},
    };
    for (const Case& c : bad) {
        Rig rig;
        rig.walkTo(S::Tracking);
        devices::PulseCommand cmd;
        for (auto& ch : cmd.channels) ch = {10, 500.0};
        SafetyText why;
        ASSERT_TRUE(rig.sup.gateWinchCommand(cmd, rig.t, why));
        cmd.channels[c.channel] = c.order;
        EXPECT_FALSE(rig.sup.gateWinchCommand(cmd, rig.t, why));
        EXPECT_EQ(why.view(), c.reason);
        EXPECT_EQ(rig.sup.state(), S::Fault);
        EXPECT_EQ(rig.sup.alarms().newest()->code, AlarmCode::WinchCommandRefused);
        EXPECT_EQ(rig.sup.alarms().newest()->axis, c.channel + 1);
    }
}

// ----------------------------------------------------------------------------------------------
// Alarm ring, limits, allocation

TEST(AlarmRing, SequenceOverwriteAndCopySince) {
    AlarmRing<4> ring;
    EXPECT_EQ(ring.latestSequence(), 0u);
    EXPECT_EQ(ring.newest(), nullptr);
    for (int i = 1; i <= 6; ++i)
        ring.raise(i * 0.5, AlarmCode::TensionLow, AlarmSeverity::Fault, i, "cable");
    EXPECT_EQ(ring.latestSequence(), 6u);
    EXPECT_EQ(ring.size(), 4u);
    EXPECT_EQ(ring.overwritten(), 2u);
    EXPECT_EQ(ring.find(2), nullptr);  // overwritten
    ASSERT_NE(ring.find(3), nullptr);
    EXPECT_EQ(ring.find(3)->axis, 3);
    EXPECT_EQ(ring.find(7), nullptr);
    Alarm out[8];
    ASSERT_EQ(ring.copySince(0, out, 8), 4u);  // everything still held, oldest first
    EXPECT_EQ(out[0].sequence, 3u);
    EXPECT_EQ(out[3].sequence, 6u);
    ASSERT_EQ(ring.copySince(4, out, 8), 2u);
    EXPECT_EQ(out[0].sequence, 5u);
    EXPECT_DOUBLE_EQ(out[0].timeS, 2.5);
    EXPECT_EQ(ring.copySince(6, out, 8), 0u);
    EXPECT_EQ(ring.copySince(0, out, 1), 1u);
}

TEST(SafetyLimits, FromConfigAndValidation) {
    const Config config = test::fiftyMetreModel();
    const SafetyLimits limits = SafetyLimits::fromConfig(config);
    EXPECT_EQ(limits.minTensionN, config.cable.minTensionN);
    EXPECT_EQ(limits.maxTensionN, config.cable.maxTensionN);
    EXPECT_EQ(limits.legGeometry.legMaxSpeedMPerS, 0.305);
    EXPECT_EQ(limits.legFollowingErrorLimitM, 0.001);
    SafetyText why;
    EXPECT_TRUE(limits.validate(why)) << why.c_str();
    SafetyLimits bad = limits;
    bad.minTensionN = 6000.0;
    EXPECT_FALSE(bad.validate(why));
    EXPECT_NE(why.view().find("tension window"), std::string_view::npos);
    EXPECT_THROW(Supervisor{bad}, std::invalid_argument);
    bad = limits;
    bad.trackerMaxAgeS = NAN;
    EXPECT_FALSE(bad.validate(why));
    bad = limits;
    bad.legCommandMarginM = 0.2;  // eats the 254 mm stroke
    EXPECT_FALSE(bad.validate(why));
}

TEST(Supervisor, ChecksCommandsAndGatesDoNotAllocate) {
    Rig rig;
    rig.walkTo(S::Tracking);
    GateResult g;
    SafetyText why;
    devices::PulseCommand cmd;
    const long before = gAllocations;
    for (int k = 0; k < 1000; ++k) {
        rig.tick();
        rig.sup.gateLegLengths(rig.in.legLengthsM, rig.t + 1e-4, g);
        rig.sup.gateWinchCommand(cmd, rig.t, why);
    }
    rig.in.trackerAgeS = 0.5;  // hold, with alarm texts formatted
    rig.tick();
    rig.cmd(C::Resume);  // refused with a reason
    rig.in.trackerAgeS = 0.004;
    rig.tick();
    rig.cmd(C::Resume);
    rig.in.legLengthsM[0] = NAN;  // fault
    rig.tick();
    rig.cmd(C::Reset);
    rig.cmd(C::EStop);
    EXPECT_EQ(gAllocations - before, 0);
    EXPECT_EQ(rig.sup.state(), S::EStop);
}

}  // namespace
}  // namespace m3
