// Fault injection on the simulated devices: for every failure mode, what the device reports —
// its state, fault bits, reason text and the values it hands out — and that the drives' own
// alarms (following error, overload) trip from the plant's values as a real drive's would.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "drivers/sim/SimSettingsLoader.hpp"
#include "tests/drivers/DeviceTestWorld.hpp"

namespace m3::sim::test {
namespace {

using devices::CableDrivesFeedback;
using devices::LegSetpoints;
using devices::LifecycleState;
using devices::PoseSample;
using devices::PulseCommand;
using devices::ResultCode;
using devices::StewartFeedback;
using devices::TrackerLock;
namespace cable_fault = devices::cable_fault;
namespace axis_fault = devices::axis_fault;
namespace tracker_fault = devices::tracker_fault;

FaultSpec fault(FaultDevice device, FaultMode mode, double startS, double durationS = kUntilCleared,
                int channel = kAllChannels) {
    FaultSpec s;
    s.device = device;
    s.mode = mode;
    s.startS = startS;
    s.durationS = durationS;
    s.channel = channel;
    return s;
}

FaultId inject(TestWorld& w, const FaultSpec& spec) {
    FaultId id = 0;
    const devices::Result r = w.world.injectFault(spec, id);
    EXPECT_TRUE(r.ok()) << r.reason.c_str();
    return id;
}

/// Every winch paying out at 5000 pulses/s for a long while.
void runAllWinches(TestWorld& w) {
    PulseCommand c;
    for (auto& order : c.channels) order = {1000000, 5000.0};
    ASSERT_TRUE(w.drives().command(c).ok());
}

bool contains(const devices::Reason& text, const char* part) {
    return text.contains(part);
}

// ---------------------------------------------------------------- off

TEST(FaultOff, PulseCardStopsAnsweringAndTheDriverGoesToError) {
    TestWorld w;
    w.activateAll();
    runAllWinches(w);
    w.world.advance(0.1);
    const double start = w.world.timeS();
    inject(w, fault(FaultDevice::CableDrives, FaultMode::Off, start, 0.5));
    w.world.step();
    const devices::DeviceStatus s = w.drives().status();
    EXPECT_EQ(s.state, LifecycleState::Error);
    EXPECT_TRUE(s.simulated);
    EXPECT_EQ(s.faultBits, cable_fault::kNotResponding);
    EXPECT_TRUE(contains(s.errorReason, "pulse card not answering (since t = "))
        << s.errorReason.c_str();
    CableDrivesFeedback f;
    const devices::Result r = w.drives().read(f);
    EXPECT_EQ(r.code, ResultCode::NoResponse);
    EXPECT_EQ(r.reason.view(), "read: pulse card not answering");
    EXPECT_EQ(w.drives().command(PulseCommand{}).code, ResultCode::NoResponse);
    EXPECT_EQ(w.drives().reset().reason.view(), "reset: pulse card still not answering");
    // No more pulses: the winches stand at their references.
    const std::int64_t emitted = w.drives().emittedPulses(0);
    w.world.advance(0.2);
    EXPECT_EQ(w.drives().emittedPulses(0), emitted);
    EXPECT_EQ(w.plant.winchReferenceSpeed(0), 0.0);
    w.world.advance(0.4);  // the fault is over; the driver stays in Error until reset
    EXPECT_EQ(w.drives().status().state, LifecycleState::Error);
    ASSERT_TRUE(w.drives().reset().ok());
    EXPECT_EQ(w.drives().status().state, LifecycleState::Inactive);
    EXPECT_EQ(w.drives().status().faultBits, 0u);
    EXPECT_TRUE(contains(w.drives().status().errorReason, "not answering"));  // kept for the record
    ASSERT_TRUE(w.drives().activate().ok());
    ASSERT_TRUE(w.drives().read(f).ok());
    EXPECT_EQ(f.pendingPulses[0], 0);  // the card forgot the old train
}

TEST(FaultOff, MotionControllerOffDisablesTheLegsAndLosesTheZero) {
    TestWorld w;
    w.activateAll();
    w.homeLegs();
    inject(w, fault(FaultDevice::StewartController, FaultMode::Off, w.world.timeS(), 0.1));
    w.world.step();
    EXPECT_EQ(w.legs().status().state, LifecycleState::Error);
    EXPECT_EQ(w.legs().status().faultBits, axis_fault::kNotResponding);
    EXPECT_FALSE(w.plant.legsEnabled());
    StewartFeedback f;
    EXPECT_EQ(w.legs().read(f).code, ResultCode::NoResponse);
    EXPECT_EQ(w.legs().enable().reason.view(), "enable: motion controller not answering");
    w.world.advance(0.2);
    ASSERT_TRUE(w.legs().reset().ok());
    ASSERT_TRUE(w.legs().activate().ok());
    ASSERT_TRUE(w.legs().read(f).ok());
    EXPECT_EQ(f.homing, devices::HomingState::NotHomed);
    EXPECT_TRUE(f.axisFaults[0] & axis_fault::kNotHomed);
}

TEST(FaultOff, TrackerOffDeliversNothing) {
    TestWorld w;
    w.activateAll();
    w.world.advance(0.1);
    inject(w, fault(FaultDevice::PoseTracker, FaultMode::Off, w.world.timeS()));
    w.world.step();
    PoseSample p;
    const devices::Result r = w.tracker().latest(p);
    EXPECT_EQ(r.code, ResultCode::NoResponse);
    EXPECT_EQ(r.reason.view(), "latest: laser tracker not answering");
    EXPECT_EQ(w.tracker().status().state, LifecycleState::Error);
    EXPECT_EQ(w.tracker().status().faultBits, tracker_fault::kNotResponding);
    const std::uint64_t measured = w.tracker().statistics().measured;
    w.world.advance(0.5);
    EXPECT_EQ(w.tracker().statistics().measured, measured);
}

// ---------------------------------------------------------------- stuck

TEST(FaultStuck, OneEncoderFreezesWhileItsWinchMoves) {
    TestWorld w;
    w.activateAll();
    ASSERT_TRUE(w.drives().home().ok());
    runAllWinches(w);
    w.world.advance(0.2);
    inject(w, fault(FaultDevice::CableDrives, FaultMode::Stuck, w.world.timeS(), 0.5, 2));
    w.world.step();
    CableDrivesFeedback before, after;
    ASSERT_TRUE(w.drives().read(before).ok());
    w.world.advance(0.3);
    ASSERT_TRUE(w.drives().read(after).ok());
    EXPECT_EQ(after.encoderCounts[2], before.encoderCounts[2]);  // frozen...
    EXPECT_NEAR(static_cast<double>(after.encoderCounts[1] - before.encoderCounts[1]), 1500.0, 2.0);
    EXPECT_GT(after.timestampS, before.timestampS);                // ...but alive
    EXPECT_EQ(w.drives().status().state, LifecycleState::Active);  // and nothing says so
    EXPECT_EQ(w.drives().status().faultBits, 0u);
    EXPECT_EQ(after.channelFaults[2], 0u);
    w.world.advance(0.3);  // over: the true count again
    ASSERT_TRUE(w.drives().read(after).ok());
    EXPECT_NEAR(static_cast<double>(after.encoderCounts[2]),
                static_cast<double>(after.encoderCounts[1]), 2.0);
}

TEST(FaultStuck, TrackerRepeatsOnePoseWithFreshSequenceNumbers) {
    TestWorld w;
    w.activateAll();
    w.world.advance(0.1);
    inject(w, fault(FaultDevice::PoseTracker, FaultMode::Stuck, w.world.timeS()));
    w.world.advance(0.02);
    PoseSample a, b;
    ASSERT_TRUE(w.tracker().latest(a).ok());
    w.plant.setCabinPose(Transform(Eigen::Translation3d(0.5, 0.0, 13.0)));  // the cabin moves
    w.world.advance(0.1);
    ASSERT_TRUE(w.tracker().latest(b).ok());
    EXPECT_GT(b.sequence, a.sequence + 25);
    EXPECT_GT(b.timestampS, a.timestampS);
    EXPECT_EQ(b.positionM, a.positionM);  // bit for bit, noise included
    EXPECT_EQ(b.rotation, a.rotation);
    EXPECT_EQ(b.lock, TrackerLock::Locked);
    EXPECT_EQ(w.tracker().status().faultBits, 0u);
}

TEST(FaultStuck, LegCountsFreeze) {
    TestWorld w;
    w.activateAll();
    w.homeLegs();
    inject(w, fault(FaultDevice::StewartController, FaultMode::Stuck, w.world.timeS(),
                    kUntilCleared, 1));
    w.world.step();
    LegSetpoints s;
    s.timeS = w.world.timeS();
    for (auto& a : s.axes) a = {2000, 0.0};  // 1.2 mm out
    ASSERT_TRUE(w.legs().stream(s).ok());
    w.world.advance(0.1);  // 20 leg time constants
    StewartFeedback f;
    ASSERT_TRUE(w.legs().read(f).ok());
    EXPECT_EQ(f.lengthCounts[1], 0);
    EXPECT_EQ(f.lengthCounts[0], 2000);
    EXPECT_NEAR(w.plant.legLengthM(1) - w.plant.legLengthM(0), 0.0, 1e-7);  // it did move
}

// ---------------------------------------------------------------- garbage

TEST(FaultGarbage, TrackerNaNPoseClaimingLock) {
    TestWorld w;
    w.activateAll();
    FaultSpec spec = fault(FaultDevice::PoseTracker, FaultMode::Garbage, 0.05);
    spec.garbage = GarbageKind::NotANumber;
    inject(w, spec);
    w.world.advance(0.1);
    PoseSample p;
    ASSERT_TRUE(w.tracker().latest(p).ok());
    EXPECT_EQ(p.lock, TrackerLock::Locked);
    EXPECT_TRUE(std::isnan(p.positionM.x()) && std::isnan(p.positionM.y()) &&
                std::isnan(p.positionM.z()));
    EXPECT_TRUE(std::isnan(p.rotation(0, 0)));
    EXPECT_EQ(w.tracker().status().state, LifecycleState::Active);
}

TEST(FaultGarbage, TrackerOutOfRange) {
    TestWorld w;
    w.activateAll();
    FaultSpec spec = fault(FaultDevice::PoseTracker, FaultMode::Garbage, 0.0);
    spec.garbage = GarbageKind::OutOfRange;
    inject(w, spec);
    w.world.advance(0.1);
    PoseSample p;
    ASSERT_TRUE(w.tracker().latest(p).ok());
    EXPECT_GT(p.positionM.norm(), 1e5);                // a thousand kilometres away
    EXPECT_NEAR(p.rotation.determinant(), 8.0, 1e-6);  // 2 R: not a rotation
}

TEST(FaultGarbage, EncoderCountsOutOfRangeAndCorruptFrames) {
    TestWorld w;
    w.activateAll();
    ASSERT_TRUE(w.drives().home().ok());
    FaultSpec range = fault(FaultDevice::CableDrives, FaultMode::Garbage, w.world.timeS(), 0.1, 4);
    range.garbage = GarbageKind::OutOfRange;
    inject(w, range);
    w.world.step();
    CableDrivesFeedback f;
    ASSERT_TRUE(w.drives().read(f).ok());
    EXPECT_EQ(f.encoderCounts[4], std::int64_t{1} << 40);  // beyond 20 drum turns (3e6 counts)
    EXPECT_EQ(f.encoderCounts[3], 0);
    EXPECT_TRUE(std::isfinite(f.timestampS));
    w.world.advance(0.2);
    FaultSpec nan = fault(FaultDevice::CableDrives, FaultMode::Garbage, w.world.timeS());
    nan.garbage = GarbageKind::NotANumber;
    inject(w, nan);
    w.world.step();
    ASSERT_TRUE(w.drives().read(f).ok());
    EXPECT_TRUE(std::isnan(f.timestampS));
    for (const std::int64_t c : f.encoderCounts)
        EXPECT_EQ(c, std::numeric_limits<std::int64_t>::min());
}

TEST(FaultGarbage, LegCountsOutOfRange) {
    TestWorld w;
    w.activateAll();
    w.homeLegs();
    FaultSpec spec = fault(FaultDevice::StewartController, FaultMode::Garbage, w.world.timeS(),
                           kUntilCleared, 5);
    spec.garbage = GarbageKind::OutOfRange;
    inject(w, spec);
    w.world.step();
    StewartFeedback f;
    ASSERT_TRUE(w.legs().read(f).ok());
    EXPECT_EQ(f.lengthCounts[5], std::int64_t{1} << 40);
    EXPECT_EQ(f.lengthCounts[4], 0);
}

// ---------------------------------------------------------------- wrong

TEST(FaultWrong, EncoderBiasAndDrift) {
    TestWorld w;
    w.activateAll();
    ASSERT_TRUE(w.drives().home().ok());
    FaultSpec spec =
        fault(FaultDevice::CableDrives, FaultMode::Wrong, w.world.timeS(), kUntilCleared, 1);
    spec.bias = 100.0;
    spec.driftPerS = 10.0;
    inject(w, spec);
    w.world.advance(2.0);
    CableDrivesFeedback f;
    ASSERT_TRUE(w.drives().read(f).ok());
    EXPECT_EQ(f.encoderCounts[1], 120);  // the winch stands still: 100 + 10 x 2 s
    EXPECT_EQ(f.encoderCounts[0], 0);
    EXPECT_EQ(w.drives().status().faultBits, 0u);
}

TEST(FaultWrong, TrackerPositionBiasAndDrift) {
    SimSettings settings = quietSettings();
    settings.tracker.positionNoiseM = 0.0;
    settings.tracker.orientationNoiseArcsec = 0.0;
    TestWorld w(settings);
    const Transform cabin(Eigen::Translation3d(1.0, 2.0, 13.0));
    w.plant.setCabinPose(cabin);
    w.activateAll();
    FaultSpec spec = fault(FaultDevice::PoseTracker, FaultMode::Wrong, 1.0);
    spec.bias = 1e-3;
    spec.driftPerS = 1e-4;
    inject(w, spec);
    w.world.advance(0.5);
    PoseSample p;
    ASSERT_TRUE(w.tracker().latest(p).ok());
    EXPECT_LT((p.positionM - cabin.translation()).norm(), 1e-12);  // not yet
    w.world.advance(2.0);
    ASSERT_TRUE(w.tracker().latest(p).ok());
    const double offset = 1e-3 + 1e-4 * (p.timestampS - 1.0);
    EXPECT_LT((p.positionM - cabin.translation() - Vec3::Constant(offset)).norm(), 1e-12);
    EXPECT_EQ(p.lock, TrackerLock::Locked);
}

// ---------------------------------------------------------------- delayed

TEST(FaultDelayed, TrackerSamplesArriveLater) {
    TestWorld w;
    w.activateAll();
    FaultSpec spec = fault(FaultDevice::PoseTracker, FaultMode::Delayed, 0.5);
    spec.delayS = 0.05;
    inject(w, spec);
    w.world.advance(0.4);
    PoseSample p;
    ASSERT_TRUE(w.tracker().latest(p).ok());
    // The configured latency, delivered at the first 1 ms plant step after it.
    EXPECT_GE(p.receivedS - p.timestampS, 0.004 - 1e-9);
    EXPECT_LT(p.receivedS - p.timestampS, 0.005 + 1e-9);
    w.world.advance(0.5);
    ASSERT_TRUE(w.tracker().latest(p).ok());
    EXPECT_GE(p.receivedS - p.timestampS, 0.054 - 1e-9);  // plus the fault's 50 ms
    EXPECT_LT(p.receivedS - p.timestampS, 0.055 + 1e-9);
}

TEST(FaultDelayed, EncoderFeedbackFromDelayEarlier) {
    TestWorld w;
    w.activateAll();
    ASSERT_TRUE(w.drives().home().ok());
    runAllWinches(w);
    w.world.advance(0.5);
    CableDrivesFeedback then;
    ASSERT_TRUE(w.drives().read(then).ok());
    FaultSpec spec = fault(FaultDevice::CableDrives, FaultMode::Delayed, w.world.timeS());
    spec.delayS = 0.2;
    inject(w, spec);
    w.world.advance(0.2);
    CableDrivesFeedback f;
    ASSERT_TRUE(w.drives().read(f).ok());
    EXPECT_NEAR(f.timestampS, then.timestampS, 1e-9);
    EXPECT_EQ(f.encoderCounts, then.encoderCounts);
    EXPECT_NEAR(w.world.timeS() - f.timestampS, 0.2, 1e-9);
}

// ---------------------------------------------------------------- intermittent

TEST(FaultIntermittent, AFractionOfTheCallsIsLost) {
    TestWorld w;
    w.activateAll();
    FaultSpec spec = fault(FaultDevice::CableDrives, FaultMode::Intermittent, 0.0);
    spec.dropFraction = 0.3;
    inject(w, spec);
    int lost = 0;
    constexpr int kCalls = 2000;
    for (int k = 0; k < kCalls; ++k) {
        CableDrivesFeedback f;
        const devices::Result r = w.drives().read(f);
        if (!r.ok()) {
            ++lost;
            EXPECT_EQ(r.code, ResultCode::NoResponse);
            EXPECT_EQ(r.reason.view(), "read: no answer (message lost)");
        }
    }
    // Binomial: 600 +- sqrt(2000 x 0.3 x 0.7) = 20.5.
    EXPECT_NEAR(lost, 600, 4 * 20.5);
    EXPECT_EQ(w.drives().lostMessages(), static_cast<std::uint64_t>(lost));
    EXPECT_EQ(w.drives().status().state, LifecycleState::Active);
    // A lost command moves nothing.
    PulseCommand c;
    c.channels[0] = {100, 10000.0};
    int accepted = 0;
    for (int k = 0; k < 100; ++k) accepted += w.drives().command(c).ok() ? 1 : 0;
    w.world.advance(1.0);
    EXPECT_EQ(w.drives().emittedPulses(0), 100 * accepted);
    EXPECT_LT(accepted, 100);
}

TEST(FaultIntermittent, TrackerLosesSamples) {
    TestWorld w;
    w.activateAll();
    FaultSpec spec = fault(FaultDevice::PoseTracker, FaultMode::Intermittent, 0.0);
    spec.dropFraction = 0.5;
    inject(w, spec);
    w.world.advance(10.0);
    const SimPoseTracker::Statistics& s = w.tracker().statistics();
    EXPECT_NEAR(static_cast<double>(s.lostToFaults), 0.5 * static_cast<double>(s.measured),
                4.0 * std::sqrt(0.25 * static_cast<double>(s.measured)));
    // Every cycle delivered or lost, but for the ones still on their way (4 ms latency).
    EXPECT_LE(s.measured - (s.delivered + s.lostToFaults), 2u);
    EXPECT_EQ(s.droppedInTransit, 0u);
}

// ---------------------------------------------------------------- the machine's own faults

TEST(FaultWinch, DriveTripsBrakesAndLatchesUntilReset) {
    TestWorld w;
    w.activateAll();
    runAllWinches(w);
    w.world.advance(0.1);
    const FaultId id = [&] {
        FaultId i = 0;
        EXPECT_TRUE(w.world
                        .injectFault(fault(FaultDevice::CableDrives, FaultMode::WinchFault,
                                           w.world.timeS(), kUntilCleared, 1),
                                     i)
                        .ok());
        return i;
    }();
    w.world.step();
    const devices::DeviceStatus s = w.drives().status();
    EXPECT_EQ(s.state, LifecycleState::Error);
    EXPECT_EQ(s.faultBits, cable_fault::kDriveAlarm);
    EXPECT_EQ(s.errorReason.view(), "winch 2: drive alarm (servo drive tripped)");
    CableDrivesFeedback f;
    ASSERT_TRUE(w.drives().read(f).ok());  // still readable, for diagnosis
    EXPECT_EQ(f.channelFaults[1], cable_fault::kDriveAlarm);
    EXPECT_EQ(f.channelFaults[0], 0u);
    for (const std::int64_t p : f.pendingPulses) EXPECT_EQ(p, 0);  // the card stopped every train
    EXPECT_FALSE(w.plant.winchEnabled(1));                         // brake on
    EXPECT_TRUE(w.plant.winchEnabled(0));                          // the others hold
    {
        const devices::Result r = w.drives().command(PulseCommand{});
        EXPECT_EQ(r.code, ResultCode::Fault);
        EXPECT_EQ(r.reason.view(),
                  "command: pulse card in Error: winch 2: drive alarm (servo drive tripped)");
    }
    EXPECT_EQ(w.drives().reset().reason.view(), "reset: winch 1 drive alarm still present");
    ASSERT_TRUE(w.world.clearFault(id).ok());
    ASSERT_TRUE(w.drives().reset().ok());
    ASSERT_TRUE(w.drives().read(f).ok());
    EXPECT_EQ(f.channelFaults[1], 0u);
    ASSERT_TRUE(w.drives().activate().ok());
    EXPECT_TRUE(w.plant.winchEnabled(1));
}

TEST(FaultLegOverload, TripsAfterTheOverloadTime) {
    TestWorld w;
    w.activateAll();
    w.homeLegs();
    const double start = w.world.timeS();
    inject(w,
           fault(FaultDevice::StewartController, FaultMode::LegOverload, start, kUntilCleared, 4));
    w.world.advance(0.05);
    EXPECT_EQ(w.legs().status().state, LifecycleState::Active);  // not yet: 0.1 s sustained
    w.world.advance(0.1);
    const devices::DeviceStatus s = w.legs().status();
    EXPECT_EQ(s.state, LifecycleState::Error);
    EXPECT_EQ(s.faultBits, axis_fault::kOverload);
    // force_N 0: twice the 2670 N limit is added to the leg's measured 0 N.
    EXPECT_EQ(s.errorReason.view(), "leg 5: overload, 5340 N above 2670 N for 0.10 s");
    EXPECT_FALSE(w.plant.legsEnabled());
    StewartFeedback f;
    ASSERT_TRUE(w.legs().read(f).ok());
    EXPECT_TRUE(f.axisFaults[4] & axis_fault::kOverload);
    EXPECT_TRUE(f.axisFaults[4] & axis_fault::kDisabled);
    EXPECT_FALSE(f.axisFaults[3] & axis_fault::kOverload);
    EXPECT_EQ(f.homing, devices::HomingState::Homed);  // the zero survives a trip
}

TEST(FaultBeamBreak, LockLostThenSearchingThenLocked) {
    TestWorld w;
    w.activateAll();
    w.world.advance(0.2);
    const double start = w.world.timeS();
    inject(w, fault(FaultDevice::PoseTracker, FaultMode::BeamBreak, start, 0.5));
    PoseSample p;
    w.world.advance(0.1);
    ASSERT_TRUE(w.tracker().latest(p).ok());
    EXPECT_EQ(p.lock, TrackerLock::BeamBroken);
    EXPECT_TRUE(std::isnan(p.positionM.x()));
    EXPECT_EQ(w.tracker().status().faultBits, tracker_fault::kBeamBroken);
    EXPECT_EQ(w.tracker().status().state, LifecycleState::Active);
    w.world.advance(0.5);  // beam back at +0.5 s: searching for reacquire_s = 1 s
    ASSERT_TRUE(w.tracker().latest(p).ok());
    EXPECT_EQ(p.lock, TrackerLock::Searching);
    EXPECT_TRUE(std::isnan(p.positionM.x()));
    w.world.advance(1.0);
    ASSERT_TRUE(w.tracker().latest(p).ok());
    EXPECT_EQ(p.lock, TrackerLock::Locked);
    EXPECT_TRUE(std::isfinite(p.positionM.x()));
    EXPECT_EQ(w.tracker().status().faultBits, 0u);
}

// ---------------------------------------------------------------- the drives' own alarms

TEST(DriveAlarms, WinchFollowingErrorTrips) {
    TestWorld w;
    // The motor tops out at 2000 rpm = 209.4 rad/s = 83.3 kHz of pulses; the card can send
    // 400 kHz, which the shaft cannot follow: the lag grows by ~316 pulses per millisecond.
    w.plant.winchMaxSpeedRadPerS = 2000.0 / 60.0 * 2.0 * kPi;
    w.activateAll();
    PulseCommand c;
    c.channels[5] = {100000, 400000.0};
    ASSERT_TRUE(w.drives().command(c).ok());
    w.world.advance(0.03);
    EXPECT_EQ(w.drives().status().state, LifecycleState::Active);  // 9500 pulses behind
    w.world.advance(0.02);
    const devices::DeviceStatus s = w.drives().status();
    EXPECT_EQ(s.state, LifecycleState::Error);
    EXPECT_EQ(s.faultBits, cable_fault::kDriveAlarm | cable_fault::kFollowingError);
    EXPECT_TRUE(contains(s.errorReason, "winch 6: following error ")) << s.errorReason.c_str();
    EXPECT_TRUE(contains(s.errorReason, " pulses above the limit 12500")) << s.errorReason.c_str();
    EXPECT_FALSE(w.plant.winchEnabled(5));  // tripped: brake on
    EXPECT_TRUE(w.plant.winchEnabled(4));
    CableDrivesFeedback f;
    ASSERT_TRUE(w.drives().read(f).ok());
    EXPECT_EQ(f.channelFaults[5], cable_fault::kDriveAlarm | cable_fault::kFollowingError);
    EXPECT_EQ(f.pendingPulses[5], 0);
}

TEST(DriveAlarms, WinchOverloadNeedsToBeSustained) {
    TestWorld w;
    w.activateAll();
    // 1.5 x 23.8 N·m = 35.7 N·m for 0.5 s trips; a 0.3 s excursion does not.
    w.plant.setWinchTorqueNm(3, 40.0);
    w.world.advance(0.3);
    w.plant.setWinchTorqueNm(3, 10.0);
    w.world.advance(0.5);
    EXPECT_EQ(w.drives().status().state, LifecycleState::Active);
    w.plant.setWinchTorqueNm(3, -40.0);  // either direction
    w.world.advance(0.6);
    const devices::DeviceStatus s = w.drives().status();
    EXPECT_EQ(s.state, LifecycleState::Error);
    EXPECT_EQ(s.faultBits, cable_fault::kDriveAlarm | cable_fault::kOverload);
    EXPECT_EQ(s.errorReason.view(), "winch 4: overload, 40.0 N·m above 35.7 N·m for 0.50 s");
}

TEST(DriveAlarms, LegFollowingErrorAndOverloadFromThePlant) {
    {
        TestWorld w;
        w.activateAll();
        w.homeLegs();
        w.plant.legMaxSpeedMPerS = 0.05;  // a leg that cannot keep up with 0.18 m/s
        LegSetpoints s;
        s.timeS = w.world.timeS();
        for (auto& a : s.axes) a = {0, 300000.0};  // 0.18 m/s: 2 mm behind after 15 ms
        ASSERT_TRUE(w.legs().stream(s).ok());
        w.world.advance(0.01);
        EXPECT_EQ(w.legs().status().state, LifecycleState::Active);
        w.world.advance(0.01);
        EXPECT_EQ(w.legs().status().state, LifecycleState::Error);
        EXPECT_TRUE(w.legs().status().faultBits & axis_fault::kFollowingError);
        EXPECT_TRUE(contains(w.legs().status().errorReason, "following error"))
            << w.legs().status().errorReason.c_str();
        EXPECT_TRUE(contains(w.legs().status().errorReason, "above 2.000 mm"));
        EXPECT_FALSE(w.plant.legsEnabled());
    }
    {
        TestWorld w;
        w.activateAll();
        w.homeLegs();
        w.plant.setLegForceN(2, -3000.0);  // above 2670 N, pulling
        w.world.advance(0.2);
        EXPECT_EQ(w.legs().status().state, LifecycleState::Error);
        EXPECT_EQ(w.legs().status().errorReason.view(),
                  "leg 3: overload, 3000 N above 2670 N for 0.10 s");
    }
}

// ---------------------------------------------------------------- scheduling and control

TEST(FaultControl, FaultsFromTheConfigurationActAtTheirStart) {
    const std::string yaml =
        "devices:\n"
        "  faults:\n"
        "    - {device: pose_tracker, mode: beam_break, start_s: 1.0, duration_s: 0.5}\n"
        "    - device: cable_drives\n"
        "      channel: 2\n"
        "      mode: winch_fault\n"
        "      start_s: 2.0\n";
    SimSettings settings = loadSimSettingsFromString(yaml, "faults.yaml");
    settings.tracker.dropoutProbability = 0.0;
    ASSERT_EQ(settings.faults.size(), 2u);
    TestWorld w(settings);
    w.activateAll();
    std::array<FaultRecord, 4> listed{};
    EXPECT_EQ(w.world.listFaults(listed, false), 0u);
    EXPECT_EQ(w.world.listFaults(listed, true), 2u);
    w.world.advance(1.2);
    PoseSample p;
    ASSERT_TRUE(w.tracker().latest(p).ok());
    EXPECT_EQ(p.lock, TrackerLock::BeamBroken);
    ASSERT_EQ(w.world.listFaults(listed, false), 1u);
    EXPECT_EQ(listed[0].spec.mode, FaultMode::BeamBreak);
    EXPECT_EQ(w.drives().status().state, LifecycleState::Active);
    w.world.advance(1.0);
    EXPECT_EQ(w.drives().status().state, LifecycleState::Error);
    EXPECT_EQ(w.drives().status().errorReason.view(), "winch 3: drive alarm (servo drive tripped)");
}

TEST(FaultControl, InjectClearAndList) {
    TestWorld w;
    FaultId id = 0;
    {
        const devices::Result r =
            w.world.injectFault(fault(FaultDevice::PoseTracker, FaultMode::WinchFault, 0.0), id);
        EXPECT_EQ(r.code, ResultCode::InvalidArgument);
        EXPECT_EQ(r.reason.view(), "mode winch_fault is for cable_drives only, not pose_tracker");
    }
    {
        const devices::Result r =
            w.world.injectFault(fault(FaultDevice::CableDrives, FaultMode::Off, 0.0, 1.0, 3), id);
        EXPECT_EQ(r.reason.view(),
                  "channel 3: off on cable_drives acts on the whole device (leave channel out)");
    }
    {
        FaultSpec spec = fault(FaultDevice::CableDrives, FaultMode::Delayed, 0.0);
        spec.delayS = 2.0;
        EXPECT_EQ(w.world.injectFault(spec, id).reason.view(),
                  "delay_s 2 out of range (> 0 and <= 1)");
    }
    ASSERT_TRUE(
        w.world.injectFault(fault(FaultDevice::CableDrives, FaultMode::Stuck, 0.0), id).ok());
    FaultId later = 0;
    ASSERT_TRUE(
        w.world.injectFault(fault(FaultDevice::PoseTracker, FaultMode::Stuck, 5.0), later).ok());
    EXPECT_NE(id, later);
    std::array<FaultRecord, 8> listed{};
    ASSERT_EQ(w.world.listFaults(listed, false), 1u);
    EXPECT_EQ(listed[0].id, id);
    EXPECT_EQ(w.world.listFaults(listed, true), 2u);
    ASSERT_TRUE(w.world.clearFault(id).ok());
    EXPECT_EQ(w.world.listFaults(listed, false), 0u);
    EXPECT_EQ(w.world.clearFault(id).reason.view(),
              std::string("no fault with id ") + std::to_string(id));
    w.world.clearAllFaults();
    EXPECT_EQ(w.world.listFaults(listed, true), 0u);
    // The table is fixed-size; when full, faults that are over make room.
    for (std::size_t k = 0; k < FaultBook::kCapacity; ++k) {
        ASSERT_TRUE(
            w.world.injectFault(fault(FaultDevice::PoseTracker, FaultMode::Stuck, 0.0, 0.01), id)
                .ok());
    }
    EXPECT_EQ(
        w.world.injectFault(fault(FaultDevice::PoseTracker, FaultMode::Stuck, 0.0, 0.01), id).code,
        ResultCode::Refused);
    w.world.advance(0.02);
    EXPECT_TRUE(
        w.world.injectFault(fault(FaultDevice::PoseTracker, FaultMode::Stuck, 0.0), id).ok());
}

}  // namespace
}  // namespace m3::sim::test
