// The device monitor and the tracker's consistency with the encoders (issue 8): each check
// trips on what it names, and stays quiet on what a healthy device does.
#include "core/runtime/DeviceMonitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "core/config/ConfigLoader.hpp"
#include "core/runtime/TrackerConsistency.hpp"

namespace m3 {
namespace {

using devices::Result;
using devices::ResultCode;

const Config& fieldModel() {
    static const Config config =
        loadConfig(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml");
    return config;
}

class DeviceMonitorTest : public ::testing::Test {
  protected:
    DeviceMonitorTest()
        : limits(SafetyLimits::fromConfig(fieldModel())),
          settings(DeviceMonitorSettings::fromConfig(fieldModel(), limits)),
          monitor(settings) {
        status.state = devices::LifecycleState::Active;
        legs.homing = devices::HomingState::Homed;
    }

    /// The conditions reported since the last call.
    SafetyInputs conditions() {
        SafetyInputs in;
        monitor.reportInto(in);
        return in;
    }
    static bool has(const SafetyInputs& in, AlarmCode code, const std::string& part = "") {
        for (int k = 0; k < in.reportedCount; ++k) {
            const ReportedCondition& c = in.reported[static_cast<std::size_t>(k)];
            if (c.code == code && c.text.view().find(part) != std::string_view::npos) return true;
        }
        return false;
    }
    bool readDrives(double nowS) {
        drives.timestampS = nowS;
        return monitor.checkDrives(Result::success(), drives, status, ordered, nowS);
    }
    bool readLegs(double nowS, bool streaming) {
        legs.timestampS = nowS;
        return monitor.checkLegs(Result::success(), legs, status, commanded, streaming, nowS);
    }

    static constexpr double kPeriodS = 1.0 / 330.0;
    SafetyLimits limits;
    DeviceMonitorSettings settings;
    DeviceMonitor monitor;
    devices::DeviceStatus status;
    devices::CableDrivesFeedback drives;
    devices::StewartFeedback legs;
    std::array<std::int64_t, kCableCount> ordered{};
    std::array<std::int64_t, kLegCount> commanded{};
};

TEST_F(DeviceMonitorTest, SilenceBeyondTheWatchdogOnlyIsAFaultNamingTheDevice) {
    ASSERT_TRUE(readDrives(0.0));
    const Result lost = Result::failure(ResultCode::NoResponse, "read: no answer (message lost)");
    double t = 0.0;
    // Lost answers within the watchdog (10 ms): ridden through, the last good counts stand.
    for (; t < 0.009; t += kPeriodS)
        EXPECT_FALSE(monitor.checkDrives(lost, drives, status, ordered, t + kPeriodS));
    EXPECT_EQ(conditions().reportedCount, 0);
    EXPECT_FALSE(monitor.checkDrives(lost, drives, status, ordered, 0.012));
    const SafetyInputs in = conditions();
    EXPECT_TRUE(has(in, AlarmCode::DeviceNotResponding, "pulse card not answering for 0.012 s"));
    EXPECT_TRUE(has(in, AlarmCode::DeviceNotResponding, "message lost"));
}

TEST_F(DeviceMonitorTest, CorruptStaleAndImpossibleFramesAreNeverUsed) {
    ASSERT_TRUE(readDrives(0.0));
    drives.timestampS = std::numeric_limits<double>::quiet_NaN();
    drives.encoderCounts[2] = std::numeric_limits<std::int64_t>::min();
    EXPECT_FALSE(monitor.checkDrives(Result::success(), drives, status, ordered, 0.003));
    EXPECT_TRUE(has(conditions(), AlarmCode::DeviceDataInvalid, "corrupt frame"));

    drives.encoderCounts[2] = 0;
    drives.timestampS = 0.006 - 0.5;  // half a second old
    EXPECT_FALSE(monitor.checkDrives(Result::success(), drives, status, ordered, 0.006));
    EXPECT_TRUE(has(conditions(), AlarmCode::DeviceDataStale, "0.500 s old"));

    drives.encoderCounts[4] = std::int64_t{1} << 40;
    EXPECT_FALSE(readDrives(0.009));
    EXPECT_TRUE(has(conditions(), AlarmCode::DeviceDataInvalid, "winch 5 encoder count"));

    devices::StewartFeedback corrupt;
    corrupt.timestampS = 0.0;
    corrupt.lengthCounts[0] = std::numeric_limits<std::int64_t>::min();
    EXPECT_FALSE(monitor.checkLegs(Result::success(), corrupt, status, commanded, false, 0.0));
    EXPECT_TRUE(has(conditions(), AlarmCode::DeviceDataInvalid, "leg 1 encoder count"));
}

TEST_F(DeviceMonitorTest, AJumpFartherThanTheAxisCanMoveContradictsTheCommands) {
    ASSERT_TRUE(readDrives(0.0));
    // The shaft's fastest for one period, nearly: fine.
    const double maxStep = settings.winchMaxPulseHz * kPeriodS;
    drives.encoderCounts[3] = static_cast<std::int64_t>(0.9 * maxStep);
    EXPECT_TRUE(readDrives(kPeriodS));
    EXPECT_EQ(conditions().reportedCount, 0);
    // 10 mm in a period: no winch does that.
    drives.encoderCounts[3] += static_cast<std::int64_t>(0.010 / settings.winchMetresPerPulse);
    EXPECT_FALSE(readDrives(2 * kPeriodS));
    EXPECT_TRUE(has(conditions(), AlarmCode::FeedbackContradicts, "winch 4 encoder jumped"));
    // Homing moves the zero: a jump then is no contradiction.
    monitor.rebaseDrives();
    drives.encoderCounts[3] = -123456;
    EXPECT_TRUE(readDrives(3 * kPeriodS));
    EXPECT_EQ(conditions().reportedCount, 0);
}

TEST_F(DeviceMonitorTest, AWinchEncoderThatStandsWhileTheCardEmitsIsFrozen) {
    ASSERT_TRUE(readDrives(0.0));
    // The card emits 10 pulses a cycle; the count follows: healthy.
    double t = 0.0;
    for (int k = 0; k < 20; ++k) {
        ordered[1] = 10;
        drives.encoderCounts[1] += 10;
        EXPECT_TRUE(readDrives(t += kPeriodS));
    }
    EXPECT_EQ(conditions().reportedCount, 0);
    // The count stops: frozen once the pulses since it last moved exceed 0.5 mm of cable.
    int cycles = 0;
    bool good = true;
    while (good && cycles < 100) {
        ordered[1] = 10;
        good = readDrives(t += kPeriodS);
        ++cycles;
    }
    EXPECT_FALSE(good);
    EXPECT_EQ(cycles, static_cast<int>(std::floor(settings.winchFrozenPulses / 10.0)) + 1);
    EXPECT_TRUE(has(conditions(), AlarmCode::FeedbackContradicts, "winch 2 encoder frozen"));
    // A stop discards pending pulses: not emitted, nothing frozen.
    DeviceMonitor other(settings);
    drives.pendingPulses[1] = 500;
    ASSERT_TRUE(other.checkDrives(Result::success(), drives, status, ordered, t));
    other.drivesStopped();
    drives.pendingPulses[1] = 0;
    ordered.fill(0);
    EXPECT_TRUE(other.checkDrives(Result::success(), drives, status, ordered, t + kPeriodS));
}

TEST_F(DeviceMonitorTest, ALegEncoderThatStandsWhileItsSetpointMovesIsFrozen) {
    ASSERT_TRUE(readLegs(0.0, true));
    const double countsPerM = settings.legCountsPerM;
    double t = 0.0;
    // Not streaming (held): the setpoint may sit anywhere.
    commanded[2] = static_cast<std::int64_t>(1e-3 * countsPerM);
    EXPECT_TRUE(readLegs(t += kPeriodS, false));
    // Streaming, the setpoint creeps two counts (1.2 µm) a cycle and the count stays.
    int cycles = 0;
    bool good = true;
    while (good && cycles < 100) {
        commanded[2] += 2;
        good = readLegs(t += kPeriodS, true);
        ++cycles;
    }
    EXPECT_FALSE(good);
    // Both: the setpoint 50 counts on (25 cycles) and the count standing 0.1 s (33 cycles).
    EXPECT_NEAR(cycles,
                std::max(settings.legFrozenM * countsPerM / 2.0, settings.legFrozenMinS / kPeriodS),
                2.0);
    EXPECT_TRUE(has(conditions(), AlarmCode::FeedbackContradicts, "leg 3 encoder frozen"));
}

TEST_F(DeviceMonitorTest, ALegStandingAtItsTurningPointIsNotFrozen) {
    // The setpoint runs 0.1 mm back in 40 ms (at 2.5 mm/s) while the leg, still turning,
    // reads the same count; then the count moves again.
    const double countsPerM = settings.legCountsPerM;
    double t = 0.0;
    ASSERT_TRUE(readLegs(t, true));
    const int turning = static_cast<int>(std::round(0.04 / kPeriodS));
    const double countsPerCycle = 1e-4 * countsPerM / turning;
    for (int c = 1; c <= turning; ++c) {
        commanded[1] = -static_cast<std::int64_t>(std::llround(c * countsPerCycle));
        ASSERT_TRUE(readLegs(t += kPeriodS, true)) << c;
    }
    EXPECT_FALSE(has(conditions(), AlarmCode::FeedbackContradicts, "leg 2 encoder frozen"));
    legs.lengthCounts[1] = -5;
    EXPECT_TRUE(readLegs(t += kPeriodS, true));
}

TEST_F(DeviceMonitorTest, ARefusedCommandIsAFaultAtOnceALostOneOnlyPastTheWatchdog) {
    monitor.noteLegsCommand(Result::success(), 0.0);
    monitor.noteLegsCommand(Result::failure(ResultCode::NoResponse, "stream: no answer"), 0.003);
    EXPECT_EQ(conditions().reportedCount, 0);
    monitor.noteLegsCommand(Result::failure(ResultCode::NoResponse, "stream: no answer"), 0.011);
    EXPECT_TRUE(has(conditions(), AlarmCode::DeviceNotResponding, "motion controller"));
    monitor.noteDrivesCommand(
        Result::failure(ResultCode::Fault, "command: pulse card in Error: winch 2 tripped"), 0.02);
    EXPECT_TRUE(has(conditions(), AlarmCode::DeviceCommandFailed,
                    "pulse card refused a winch order: command: pulse card in Error"));
    monitor.noteDrivesCommand(Result::failure(ResultCode::Refused, "stop: channel 3 jammed"), 0.02,
                              "the stop");
    EXPECT_TRUE(has(conditions(), AlarmCode::DeviceCommandFailed,
                    "pulse card refused the stop: stop: channel 3 jammed"));
    status.state = devices::LifecycleState::Error;
    status.errorReason.assign("winch 2 tripped");
    readDrives(0.03);
    EXPECT_TRUE(
        has(conditions(), AlarmCode::DeviceInError, "pulse card in error: winch 2 tripped"));
}

// --- The tracker against the encoder-predicted cabin ---------------------------------------

class TrackerConsistencyTest : public ::testing::Test {
  protected:
    TrackerConsistencyTest() : limits(SafetyLimits::fromConfig(fieldModel())), check(limits) {
        predicted.translation() = Vec3(0.3, -0.2, 14.6);
    }
    /// Runs `seconds` with the tracker's cabin at predicted + offset(t); the first time a
    /// disagreement is reported (-1: never).
    double firstAlarmS(double seconds, const std::function<Vec3(double)>& offset) {
        for (double t = 0.0; t < seconds; t += 1.0 / 330.0) {
            Transform measured = predicted;
            measured.translation() += offset(t);
            SafetyInputs in;
            check.update(measured, predicted, t, in);
            if (in.reportedCount > 0) return t;
        }
        return -1.0;
    }
    SafetyLimits limits;
    TrackerConsistency check;
    Transform predicted = Transform::Identity();
};

TEST_F(TrackerConsistencyTest, AConstantModelErrorAndTheCabinsVibrationPass) {
    // 30 mm of model error and 0.3 mm of vibration at the cabin's 3.5 Hz mode.
    EXPECT_LT(
        firstAlarmS(30.0,
                    [](double t) { return Vec3(0.03, 3e-4 * std::sin(2 * kPi * 3.5 * t), 0.0); }),
        0.0);
}

TEST_F(TrackerConsistencyTest, ADriftFasterThanTheBoundIsSeenWithinItsWindow) {
    // 1 mm/s from 6 s on (the window full of a steady tracker): the change within the 4 s
    // window passes 2 mm about 2 s later (plus the filter's lag).
    const double at = firstAlarmS(
        15.0, [](double t) { return Vec3(0.0, t > 6.0 ? 0.001 * (t - 6.0) : 0.0, 0.0); });
    EXPECT_GT(at - 6.0, 1.9);
    EXPECT_LT(at - 6.0, 2.5);
    // Latched: the tracker is not trusted again until reset.
    SafetyInputs in;
    check.update(predicted, predicted, 11.0, in);
    EXPECT_EQ(in.reportedCount, 1);
    check.reset();
    EXPECT_LT(firstAlarmS(10.0, [](double) { return Vec3::Zero(); }), 0.0);
}

TEST_F(TrackerConsistencyTest, ASlowDriftIsSeenOnlyWhenItPassesTheModelsStatedError) {
    // 0.4 mm/s: below the rate bound, seen when the deviation reaches 80 mm (200 s).
    const double at = firstAlarmS(260.0, [](double t) { return Vec3(0.0, 0.0004 * t, 0.0); });
    EXPECT_NEAR(at, limits.supervision.trackerMaxDeviationM / 0.0004, 1.0);
}

}  // namespace
}  // namespace m3
