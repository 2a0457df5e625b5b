// The simulated devices behind the core's device interfaces, on the kinematic stand-in plant:
// pulse trains move the winches by their length at their speed and the encoders read them back
// exactly; the legs home and follow a setpoint stream; the tracker samples at 330 Hz with the
// configured noise, latency and dropouts; every lifecycle refusal names its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "tests/drivers/DeviceTestWorld.hpp"

namespace m3::sim::test {
namespace {

using devices::CableDrivesFeedback;
using devices::CableUnits;
using devices::LegSetpoints;
using devices::LegUnits;
using devices::LifecycleState;
using devices::PoseSample;
using devices::PulseCommand;
using devices::ResultCode;
using devices::StewartFeedback;
using devices::TrackerLock;

constexpr double kRadPerPulse = 2.0 * kPi / 2500.0;  // DESIGN §1: 2500 pulses per motor turn

// ---------------------------------------------------------------- cable drives

TEST(SimCableDrives, PulseCommandMovesTheWinchByItsLength) {
    TestWorld w;
    w.activateAll();
    ASSERT_TRUE(w.drives().home().ok());
    const CableUnits units{w.config.winch};
    // 0.1 m of cable at 0.1 m/s: 11 634 pulses at 11 633.6 Hz, about one second (one turn pays
    // out the rope's pitch diameter, 0.4 + 2 x 0.00521 m: 0.1 x 150000 / (pi x 0.41042)).
    const double lengthM = 0.1;
    const std::int64_t pulses = units.roundedPulses(lengthM);
    EXPECT_EQ(pulses, 11634);
    const double frequencyHz = units.frequencyHzFromSpeed(0.1);
    const double angleBefore = w.plant.winchMotorAngleRad(2);
    PulseCommand c;
    c.channels[2] = {static_cast<std::int32_t>(pulses), frequencyHz};
    ASSERT_TRUE(w.drives().command(c).ok());

    // Halfway through the train about half the pulses are out: the frequency is the speed.
    w.world.advance(0.5);
    EXPECT_NEAR(static_cast<double>(w.drives().emittedPulses(2)), 0.5 * frequencyHz, 1.0);
    EXPECT_NEAR(w.plant.winchReferenceSpeed(2), frequencyHz * kRadPerPulse, 1e-9);

    w.world.advance(1.5);  // done, and settled (tau = 20 ms)
    EXPECT_EQ(w.drives().emittedPulses(2), pulses);
    EXPECT_NEAR(w.plant.winchMotorAngleRad(2) - angleBefore,
                static_cast<double>(pulses) * kRadPerPulse, 1e-9);
    EXPECT_EQ(w.plant.winchReferenceSpeed(2), 0.0);  // nothing pending: no feed-forward
    CableDrivesFeedback f;
    ASSERT_TRUE(w.drives().read(f).ok());
    EXPECT_EQ(f.encoderCounts[2], pulses);  // read back exactly
    EXPECT_EQ(f.pendingPulses[2], 0);
    EXPECT_TRUE(f.homed);
    EXPECT_LE(std::abs(units.metresFromPulses(static_cast<double>(f.encoderCounts[2])) - lengthM),
              0.5 / units.pulsesPerMetre());
    for (int i = 0; i < kCableCount; ++i) {
        if (i != 2) {
            EXPECT_EQ(f.encoderCounts[static_cast<std::size_t>(i)], 0) << i;
        }
    }
}

TEST(SimCableDrives, TrainDurationIsCountOverFrequency) {
    TestWorld w;
    w.activateAll();
    PulseCommand c;
    c.channels[0] = {-5000, 10000.0};  // reel in 5000 pulses at 10 kHz: 0.5 s
    ASSERT_TRUE(w.drives().command(c).ok());
    w.world.advance(0.49);
    EXPECT_GT(-w.drives().emittedPulses(0), 4850);
    EXPECT_LT(-w.drives().emittedPulses(0), 5000);
    w.world.advance(0.02);
    EXPECT_EQ(w.drives().emittedPulses(0), -5000);
    EXPECT_LT(w.plant.winchReferenceRad(0), 0.0);
}

TEST(SimCableDrives, OrdersOnAChannelAddUp) {
    TestWorld w;
    w.activateAll();
    ASSERT_TRUE(w.drives().home().ok());
    PulseCommand c;
    c.channels[4] = {3000, 20000.0};
    ASSERT_TRUE(w.drives().command(c).ok());
    w.world.advance(0.05);  // 1000 out, 2000 pending
    c.channels[4] = {-500, 40000.0};
    ASSERT_TRUE(w.drives().command(c).ok());
    CableDrivesFeedback f;
    ASSERT_TRUE(w.drives().read(f).ok());
    EXPECT_EQ(f.pendingPulses[4] + w.drives().emittedPulses(4), 2500);
    w.world.advance(1.0);
    ASSERT_TRUE(w.drives().read(f).ok());
    EXPECT_EQ(f.encoderCounts[4], 2500);
    // stop() throws the rest away.
    c.channels[4] = {100000, 1000.0};
    ASSERT_TRUE(w.drives().command(c).ok());
    w.world.advance(0.1);
    ASSERT_TRUE(w.drives().stop().ok());
    w.world.advance(0.5);
    ASSERT_TRUE(w.drives().read(f).ok());
    EXPECT_EQ(f.pendingPulses[4], 0);
    EXPECT_NEAR(static_cast<double>(f.encoderCounts[4]), 2600.0, 1.0);
}

TEST(SimCableDrives, EncoderRoundsToTheNearestCount) {
    TestWorld w;
    w.activateAll();
    ASSERT_TRUE(w.drives().deactivate().ok());  // braked: the angle stays where we put it
    w.plant.setWinchAngleRad(1, 0.0);
    ASSERT_TRUE(w.drives().home().ok());
    CableDrivesFeedback f;
    for (const auto& [angleCounts, expected] : std::vector<std::pair<double, std::int64_t>>{
             {10.49, 10}, {10.51, 11}, {-3.4, -3}, {-3.6, -4}}) {
        w.plant.setWinchAngleRad(1, angleCounts * kRadPerPulse);
        w.world.step();
        ASSERT_TRUE(w.drives().read(f).ok());
        EXPECT_EQ(f.encoderCounts[1], expected) << angleCounts;
    }
    EXPECT_EQ(f.timestampS, w.world.timeS());
}

TEST(SimCableDrives, BrakedWhileNotActive) {
    TestWorld w;
    ASSERT_TRUE(w.drives().configure().ok());
    for (int i = 0; i < kCableCount; ++i) EXPECT_FALSE(w.plant.winchEnabled(i));
    ASSERT_TRUE(w.drives().activate().ok());
    for (int i = 0; i < kCableCount; ++i) EXPECT_TRUE(w.plant.winchEnabled(i));
    ASSERT_TRUE(w.drives().deactivate().ok());
    for (int i = 0; i < kCableCount; ++i) EXPECT_FALSE(w.plant.winchEnabled(i));
}

// ---------------------------------------------------------------- Stewart controller

TEST(SimStewartController, HomingSetsTheZeroAtTheRetractedEnd) {
    TestWorld w;
    w.activateAll();
    StewartFeedback f;
    ASSERT_TRUE(w.legs().read(f).ok());
    EXPECT_EQ(f.homing, devices::HomingState::NotHomed);
    EXPECT_TRUE(f.axisFaults[0] & devices::axis_fault::kDisabled);
    EXPECT_TRUE(f.axisFaults[0] & devices::axis_fault::kNotHomed);
    const double start = w.world.timeS();
    w.homeLegs();
    // From mid-stroke (0.5271 m) to 0.4001 m at 20 mm/s: 6.35 s, plus the rest before and
    // the rest at the end (kHomingSettleS each, several leg-servo periods): 7.35 s measured.
    EXPECT_NEAR(w.world.timeS() - start, 0.127 / 0.02 + 2.0 * SimStewartController::kHomingSettleS,
                0.2);
    ASSERT_TRUE(w.legs().read(f).ok());
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        EXPECT_NEAR(w.plant.legLengthM(i), w.config.stewart.legMinM, 1e-5);
        EXPECT_EQ(f.lengthCounts[k], 0);
        EXPECT_TRUE(f.axisFaults[k] & devices::axis_fault::kLimitSwitch);  // on the end switch
        EXPECT_FALSE(f.axisFaults[k] & devices::axis_fault::kNotHomed);
    }
}

TEST(SimStewartController, StreamedSetpointsAreReached) {
    TestWorld w;
    w.activateAll();
    w.homeLegs();
    const LegUnits units{w.config.stewart};
    // Ramp every leg out to mid-stroke (0.5271 m) at 50 mm/s, one setpoint per 10 ms.
    const std::int64_t target = units.countsFromLength(0.5271);
    EXPECT_EQ(target, 208077);
    const auto targetCounts = static_cast<double>(target);  // 0.127 m x 1 638 400 = 208 076.8
    const double speed = units.countsPerSFromVelocity(0.05);
    const double t0 = w.world.timeS();
    double worstLagM = 0.0;
    for (;;) {
        const double t = w.world.timeS() - t0;
        const double along = std::fmin(speed * t, targetCounts);
        LegSetpoints s;
        s.timeS = w.world.timeS();
        for (auto& a : s.axes) a = {std::llround(along), along < targetCounts ? speed : 0.0};
        ASSERT_TRUE(w.legs().stream(s).ok());
        w.world.advance(0.01);
        // While the ramp runs (the last setpoints' extrapolation overshoots the end: not lag).
        if (along + 2.0 * 0.01 * speed < targetCounts) {
            for (int i = 0; i < kLegCount; ++i) {
                worstLagM =
                    std::fmax(worstLagM, std::abs(w.legs().referenceM(i) - w.plant.legLengthM(i)));
            }
        }
        if (along >= targetCounts && t > 3.0) break;
    }
    w.world.advance(0.04);  // within the stream timeout: still streaming, settled
    StewartFeedback f;
    ASSERT_TRUE(w.legs().read(f).ok());
    for (int i = 0; i < kLegCount; ++i) {
        EXPECT_EQ(f.lengthCounts[static_cast<std::size_t>(i)], target) << i;
        EXPECT_NEAR(w.plant.legLengthM(i), 0.5271, 1.0 / 1638400);
        EXPECT_EQ(f.axisFaults[static_cast<std::size_t>(i)], 0u) << i;
    }
    // Feed-forward: a 5 ms lag constant at 50 mm/s would lag 0.25 mm without it.
    EXPECT_LT(worstLagM, 0.05e-3);
    EXPECT_EQ(w.legs().status().state, LifecycleState::Active);
}

TEST(SimStewartController, ExtrapolatesAlongTheVelocityUntilTheStreamTimesOut) {
    TestWorld w;
    w.activateAll();
    w.homeLegs();
    const double zero = w.plant.legLengthM(3);
    LegSetpoints s;
    s.timeS = w.world.timeS();
    for (auto& a : s.axes) a = {1000, 16384.0};  // 10 mm/s
    ASSERT_TRUE(w.legs().stream(s).ok());
    w.world.advance(0.02);
    // Reference at t: zero + (1000 + 16384 (t - t_s)) / cpm.
    EXPECT_NEAR(w.legs().referenceM(3), zero + (1000.0 + 16384.0 * 0.02) / 1638400.0, 1e-9);
    EXPECT_NEAR(w.plant.legReferenceVelocity(3), 0.01, 1e-12);
    w.world.advance(0.1);  // past the 50 ms stream timeout: holds where the extrapolation ended
    EXPECT_NEAR(w.legs().referenceM(3), zero + (1000.0 + 16384.0 * 0.05) / 1638400.0, 1e-9);
    EXPECT_EQ(w.plant.legReferenceVelocity(3), 0.0);
    StewartFeedback f;
    ASSERT_TRUE(w.legs().read(f).ok());
    EXPECT_TRUE(f.axisFaults[3] & devices::axis_fault::kStreamTimeout);
    EXPECT_TRUE(w.legs().status().faultBits & devices::axis_fault::kStreamTimeout);
    EXPECT_EQ(w.legs().status().state, LifecycleState::Active);  // a status, not an error
}

TEST(SimStewartController, LegsAreBrakedUntilEnabled) {
    TestWorld w;
    ASSERT_TRUE(w.legs().configure().ok());
    EXPECT_FALSE(w.plant.legsEnabled());
    ASSERT_TRUE(w.legs().activate().ok());
    EXPECT_FALSE(w.plant.legsEnabled());
    ASSERT_TRUE(w.legs().enable().ok());
    EXPECT_TRUE(w.plant.legsEnabled());
    ASSERT_TRUE(w.legs().disable().ok());
    EXPECT_FALSE(w.plant.legsEnabled());
}

// ---------------------------------------------------------------- tracker

Transform someCabinPose() {
    return poseToTransform(
        (Vec6() << 1.2, -0.8, 13.5, degToRad(2.0), degToRad(-3.0), degToRad(10.0)).finished());
}

TEST(SimPoseTracker, NoiseHasTheConfiguredStatistics) {
    TestWorld w;
    w.plant.setCabinPose(someCabinPose());
    w.activateAll();
    const std::vector<PoseSample> samples = deliveredSamples(w, 20000);
    ASSERT_EQ(samples.size(), 20000u);
    const Transform truth = someCabinPose();
    Vec3 sum = Vec3::Zero(), sumSq = Vec3::Zero(), rotSum = Vec3::Zero(), rotSq = Vec3::Zero();
    for (const PoseSample& s : samples) {
        ASSERT_EQ(s.lock, TrackerLock::Locked);
        const Vec3 e = s.positionM - truth.translation();
        const Vec3 r = rotationVector(s.rotation * truth.linear().transpose());
        sum += e;
        sumSq += e.cwiseProduct(e);
        rotSum += r;
        rotSq += r.cwiseProduct(r);
        EXPECT_LT((s.rotation.transpose() * s.rotation - Mat3::Identity()).norm(), 1e-12);
    }
    const double n = static_cast<double>(samples.size());
    const double sigmaM = 5e-6;                          // DESIGN §1: 5 µm
    const double sigmaRad = 3.0 / 3600.0 * kPi / 180.0;  // DESIGN §1: 3″
    for (int a = 0; a < 3; ++a) {
        const double mean = sum[a] / n;
        const double sd = std::sqrt(sumSq[a] / n - mean * mean);
        // Sample sd of N = 20 000 normals scatters by sigma / sqrt(2N) = 0.5 %.
        EXPECT_NEAR(sd, sigmaM, 0.03 * sigmaM) << "axis " << a;
        EXPECT_LT(std::abs(mean), 4.0 * sigmaM / std::sqrt(n)) << "axis " << a;
        const double rotMean = rotSum[a] / n;
        const double rotSd = std::sqrt(rotSq[a] / n - rotMean * rotMean);
        EXPECT_NEAR(rotSd, sigmaRad, 0.03 * sigmaRad) << "axis " << a;
        EXPECT_LT(std::abs(rotMean), 4.0 * sigmaRad / std::sqrt(n)) << "axis " << a;
    }
    EXPECT_EQ(samples.front().positionSigmaM, sigmaM);
    EXPECT_NEAR(samples.front().orientationSigmaRad, sigmaRad, 1e-18);
}

TEST(SimPoseTracker, SamplesAt330HzWithIncreasingSequenceNumbers) {
    TestWorld w;
    w.activateAll();
    const double start = w.world.timeS();
    const std::vector<PoseSample> samples = deliveredSamples(w, 3300);
    ASSERT_EQ(samples.size(), 3300u);
    for (std::size_t k = 1; k < samples.size(); ++k) {
        ASSERT_EQ(samples[k].sequence, samples[k - 1].sequence + 1);  // no dropouts configured
        const double dt = samples[k].timestampS - samples[k - 1].timestampS;
        EXPECT_GE(dt, 0.003 - 1e-9);  // cycles of 3.03 ms land on 1 ms steps: 3 or 4 ms
        EXPECT_LE(dt, 0.004 + 1e-9);
    }
    const double spanS = samples.back().timestampS - samples.front().timestampS;
    EXPECT_NEAR(3299.0 / spanS, 330.0, 330.0 * 0.001);
    EXPECT_NEAR(samples.back().receivedS - start, 10.0, 0.01);
    EXPECT_EQ(w.tracker().statistics().delivered, 3300u);
}

TEST(SimPoseTracker, DeliversThePoseFromLatencyEarlier) {
    SimSettings settings = quietSettings();
    settings.tracker.positionNoiseM = 0.0;
    settings.tracker.orientationNoiseArcsec = 0.0;
    settings.tracker.latencyS = 0.012;
    TestWorld w(settings);
    w.activateAll();
    const double speed = 0.005;  // the cabin moves along X at 5 mm/s (the paper's speed)
    std::uint64_t last = 0;
    int checked = 0;
    for (int k = 0; k < 3000; ++k) {
        w.plant.setCabinPose(Transform(Eigen::Translation3d(speed * w.world.timeS(), 0.0, 13.0)));
        w.world.step();
        PoseSample s;
        if (!w.tracker().latest(s).ok() || s.sequence == last) continue;
        last = s.sequence;
        // The pose is the one of its time stamp, which is 12 ms before it arrived.
        // Samples fall between plant steps: delivered at the first step 12 ms after.
        EXPECT_GE(s.receivedS - s.timestampS, 0.012 - 1e-9);
        EXPECT_LT(s.receivedS - s.timestampS, 0.013 + 1e-9);
        EXPECT_NEAR(s.positionM.x(), speed * (s.timestampS - 0.001),
                    1e-12);  // pose set a step before
        EXPECT_LT(s.positionM.x(), speed * (w.world.timeS() - 0.012));
        ++checked;
    }
    EXPECT_GT(checked, 900);
}

TEST(SimPoseTracker, DropoutsAreCountedAndShowAsGaps) {
    SimSettings settings = quietSettings();
    settings.tracker.dropoutProbability = 0.02;
    TestWorld w(settings);
    w.activateAll();
    const std::vector<PoseSample> samples = deliveredSamples(w, 20000);
    ASSERT_EQ(samples.size(), 20000u);
    std::uint64_t gaps = samples.front().sequence - 1;
    for (std::size_t k = 1; k < samples.size(); ++k) {
        ASSERT_GT(samples[k].sequence, samples[k - 1].sequence);
        gaps += samples[k].sequence - samples[k - 1].sequence - 1;
    }
    const SimPoseTracker::Statistics& stats = w.tracker().statistics();
    EXPECT_EQ(gaps, stats.droppedInTransit);
    EXPECT_EQ(stats.delivered, 20000u);
    // Binomial: p = 0.02 of about 20 400 cycles, sd = sqrt(N p (1-p)) = 20.
    const double cycles = static_cast<double>(stats.measured);
    EXPECT_NEAR(static_cast<double>(stats.droppedInTransit), 0.02 * cycles,
                4.0 * std::sqrt(cycles * 0.02 * 0.98));
}

TEST(SimPoseTracker, RandomBeamBreaksComeAndGo) {
    SimSettings settings = quietSettings();
    settings.tracker.beamBreakRatePerS = 0.5;
    settings.tracker.beamBreakDurationS = 0.2;
    settings.tracker.reacquireS = 0.3;
    TestWorld w(settings);
    w.activateAll();
    int broken = 0, searching = 0, locked = 0;
    for (const PoseSample& s : deliveredSamples(w, 33000)) {  // 100 s
        if (s.lock == TrackerLock::BeamBroken) ++broken;
        if (s.lock == TrackerLock::Searching) ++searching;
        if (s.lock == TrackerLock::Locked) {
            ++locked;
        } else {
            EXPECT_TRUE(std::isnan(s.positionM.x()));
        }
    }
    const std::uint64_t breaks = w.tracker().statistics().beamBreaks;
    // Poisson, about 0.5 / s x 100 s x (share of locked time 0.8) = 40 breaks.
    EXPECT_GT(breaks, 20u);
    EXPECT_LT(breaks, 65u);
    // Each break: 0.2 s broken (66 samples) then 0.3 s searching (99 samples).
    EXPECT_NEAR(broken, 66.0 * static_cast<double>(breaks), 2.0 * static_cast<double>(breaks));
    EXPECT_NEAR(searching, 99.0 * static_cast<double>(breaks),
                2.0 * static_cast<double>(breaks) + 99.0);
    EXPECT_GT(locked, 0);
}

// ---------------------------------------------------------------- lifecycle and refusals

TEST(DeviceLifecycle, EverySimulatorSaysItIsSimulatedInEveryState) {
    TestWorld w;
    const auto all = [&] {
        EXPECT_TRUE(w.drives().status().simulated);
        EXPECT_TRUE(w.legs().status().simulated);
        EXPECT_TRUE(w.tracker().status().simulated);
    };
    all();
    w.activateAll();
    all();
    EXPECT_EQ(w.drives().status().state, LifecycleState::Active);
    EXPECT_EQ(w.legs().status().state, LifecycleState::Active);
    EXPECT_EQ(w.tracker().status().state, LifecycleState::Active);
}

TEST(DeviceLifecycle, RefusalsCarryTheirReasons) {
    TestWorld w;
    devices::CableDrives& drives = w.drives();
    {
        const devices::Result r = drives.activate();
        EXPECT_EQ(r.code, ResultCode::Refused);
        EXPECT_STREQ(r.reason.c_str(), "activate: pulse card not configured; configure first");
    }
    EXPECT_EQ(drives.deactivate().reason.view(),
              "deactivate: pulse card is not active (state Unconfigured)");
    EXPECT_EQ(drives.reset().reason.view(),
              "reset: pulse card has no error to reset (state Unconfigured)");
    CableDrivesFeedback f;
    EXPECT_EQ(drives.read(f).reason.view(), "read: pulse card not configured");
    ASSERT_TRUE(drives.configure().ok());
    EXPECT_EQ(drives.configure().reason.view(),
              "configure: pulse card already configured (state Inactive)");
    PulseCommand c;
    c.channels[0] = {10, 1000.0};
    {
        const devices::Result r = drives.command(c);
        EXPECT_EQ(r.code, ResultCode::Refused);
        EXPECT_EQ(r.reason.view(), "command: pulse card not active (state Inactive)");
    }
    ASSERT_TRUE(drives.activate().ok());
    EXPECT_EQ(drives.activate().reason.view(), "activate: pulse card already active");
    EXPECT_EQ(drives.configure().reason.view(),
              "configure: pulse card already configured (state Active)");
    c.channels[3] = {10, 6e5};  // above the card's 500 kHz
    {
        const devices::Result r = drives.command(c);
        EXPECT_EQ(r.code, ResultCode::InvalidArgument);
        EXPECT_EQ(r.reason.view(),
                  "command: channel 3: frequency 600000 Hz above the card's 500000 Hz");
    }
    c.channels[3] = {10, 0.0};
    EXPECT_EQ(drives.command(c).reason.view(),
              "command: channel 3: frequency 0 Hz must be > 0 for 10 pulses");
    c.channels[3] = {10, std::nan("")};
    EXPECT_EQ(drives.command(c).code, ResultCode::InvalidArgument);
    w.world.advance(0.1);
    EXPECT_EQ(drives.status().faultBits, 0u);
    EXPECT_EQ(w.drives().emittedPulses(0), 0);  // the refused command emitted nothing at all
    c.channels[3] = {0, 0.0};
    ASSERT_TRUE(drives.command(c).ok());
    EXPECT_EQ(drives.home().reason.view(), "home: channel 0 still has 10 pulses to emit");

    devices::StewartController& legs = w.legs();
    EXPECT_EQ(legs.enable().reason.view(),
              "enable: motion controller not active (state Unconfigured)");
    ASSERT_TRUE(legs.configure().ok());
    ASSERT_TRUE(legs.activate().ok());
    LegSetpoints s;
    EXPECT_EQ(legs.stream(s).reason.view(), "stream: axes disabled; enable first");
    EXPECT_EQ(legs.home().reason.view(), "home: axes disabled; enable first");
    ASSERT_TRUE(legs.enable().ok());
    EXPECT_EQ(legs.stream(s).reason.view(), "stream: not homed (homing NotHomed); home first");
    w.homeLegs();
    s.axes[5].positionCounts = 416154;  // 0.254 m = 416 153.6 counts: one beyond the stroke
    {
        const devices::Result r = legs.stream(s);
        EXPECT_EQ(r.code, ResultCode::InvalidArgument);
        EXPECT_EQ(r.reason.view(), "stream: axis 5: 416154 counts outside the stroke 0..416153");
    }
    s.axes[5] = {100, 600000.0};  // 0.366 m/s, above 0.305 m/s
    EXPECT_EQ(legs.stream(s).reason.view(),
              "stream: axis 5: velocity 600000 counts/s beyond 499712 counts/s");

    devices::PoseTracker& tracker = w.tracker();
    PoseSample p;
    EXPECT_EQ(tracker.latest(p).reason.view(),
              "latest: laser tracker not active (state Unconfigured)");
    ASSERT_TRUE(tracker.configure().ok());
    ASSERT_TRUE(tracker.activate().ok());
    {
        const devices::Result r = tracker.latest(p);
        EXPECT_EQ(r.code, ResultCode::NoData);
        EXPECT_EQ(r.reason.view(), "latest: no sample delivered yet");
    }
    w.world.advance(0.01);
    EXPECT_TRUE(tracker.latest(p).ok());
}

}  // namespace
}  // namespace m3::sim::test
