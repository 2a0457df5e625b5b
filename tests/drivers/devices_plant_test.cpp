// The simulated devices on the real physics plant (drivers/sim/plant/Plant): pulses move the
// true winch and pay out the true drum's length, the legs home and follow a stream with the
// plant's leg zero offsets left as the controller's invisible homing error, the tracker
// samples the plant's moving cabin with its noise and latency, and a machine at rest raises
// no false alarm.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/devices/DeviceUnits.hpp"
#include "drivers/sim/SimSettingsLoader.hpp"
#include "drivers/sim/SimWorld.hpp"
#include "tests/drivers/PlantWorld.hpp"
#include "tests/drivers/plant_test_support.hpp"

namespace m3::sim::test {
namespace {

using devices::CableDrivesFeedback;
using devices::CableUnits;
using devices::LegSetpoints;
using devices::LegUnits;
using devices::LifecycleState;
using devices::PoseSample;
using devices::PulseCommand;
using devices::StewartFeedback;

constexpr double kRadPerPulse = 2.0 * kPi / 2500.0;

TEST(DevicesOnThePlant, PulsesTurnTheTrueWinchAndPayOutTheTrueDrum) {
    PlantWorld w;
    w.activateAll();
    SimCableDrives& drives = w.world.cableDrives();
    ASSERT_TRUE(drives.home().ok());
    const CableUnits units{w.config.winch};
    // 20 mm of cable 0 at 10 mm/s: 2327 pulses at 1163.4 Hz, 2 s (the rope's pitch diameter,
    // 0.4 + 2 x 0.00521 m: 0.02 x 150000 / (pi x 0.41042) = 2326.7).
    const std::int64_t pulses = units.roundedPulses(0.02);
    EXPECT_EQ(pulses, 2327);
    const double angleBefore = w.plant.winchMotorAngleRad(0);
    const double lengthBefore = w.plant.unstretchedLengthM(0);
    PulseCommand c;
    c.channels[0] = {static_cast<std::int32_t>(pulses), units.frequencyHzFromSpeed(0.01)};
    ASSERT_TRUE(drives.command(c).ok());
    w.world.advance(4.0);
    ASSERT_EQ(drives.status().state, LifecycleState::Active) << drives.status().errorReason.c_str();
    EXPECT_EQ(drives.status().faultBits, 0u);
    EXPECT_EQ(drives.emittedPulses(0), pulses);
    // The drive's position loop puts the true shaft on the reference...
    const double turned = w.plant.winchMotorAngleRad(0) - angleBefore;
    EXPECT_NEAR(turned, static_cast<double>(pulses) * kRadPerPulse, 0.5 * kRadPerPulse);
    CableDrivesFeedback f;
    ASSERT_TRUE(drives.read(f).ok());
    EXPECT_EQ(f.encoderCounts[0], pulses);
    // ...and the true drum pays out its own radius x angle: not quite the nominal 20 mm.
    const double drumRadiusM = w.plant.parameters().drumRadiusM[0];
    const double paidOut = w.plant.unstretchedLengthM(0) - lengthBefore;
    // The unstretched length grows by the pay-out times (1 + the cable's bedding-in strain).
    const double strain = w.plant.parameters().beddingInStrain[0];
    EXPECT_NEAR(paidOut, drumRadiusM * turned / w.config.winch.gearRatio * (1.0 + strain), 1e-9);
    // The rope winds on its centre, 0.2 + 0.00521 m, as the controller's pitch diameter says:
    // the 20 mm to within 3 sigma of what it does not know, the winding bias (0.3 %) and
    // spread (0.1 %), and the strain; the bare drum would pay out 2.5 % less (0.5 mm, beyond
    // this bound).
    EXPECT_NEAR(paidOut, 0.02, 0.02 * 3.0 * std::hypot(0.003, 0.001) + 0.02 * 5e-4);
    // The drive feels the cable: tension x r / 60, a few N·m, far from the alarm.
    EXPECT_GT(w.plant.winchMotorTorqueNm(0), 1.0);
    EXPECT_LT(w.plant.winchMotorTorqueNm(0), 23.8);
}

TEST(DevicesOnThePlant, LegsHomeAndFollowTheStreamWithTheHomingErrorInvisible) {
    PlantWorld w;
    w.activateAll();
    w.homeLegs();
    SimStewartController& legs = w.world.stewartController();
    const LegUnits units{w.config.stewart};
    StewartFeedback f;
    ASSERT_TRUE(legs.read(f).ok());
    for (const std::int64_t c : f.lengthCounts) EXPECT_EQ(c, 0);
    // Homing drove each leg's own encoder to leg_min_m: the true leg is there plus its zero
    // offset, unless the hard stop at the true leg_min_m held it back (negative offsets).
    std::array<double, kLegCount> homeErrorM{};
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        homeErrorM[k] = w.plant.legLengthM(i) - w.config.stewart.legMinM;
        EXPECT_NEAR(homeErrorM[k], std::fmax(w.plant.parameters().legZeroOffsetM[k], 0.0), 2e-6)
            << i;
    }
    // Stream every leg back to the platform's home length at 40 mm/s, 10 ms per setpoint.
    std::array<std::int64_t, kLegCount> target{};
    for (int i = 0; i < kLegCount; ++i)
        target[static_cast<std::size_t>(i)] = units.countsFromLength(w.start.homeLegsM[i]);
    const double speed = units.countsPerSFromVelocity(0.04);
    const double t0 = w.world.timeS();
    double worstLagM = 0.0;
    for (bool done = false; !done;) {
        const double t = w.world.timeS() - t0;
        LegSetpoints s;
        s.timeS = w.world.timeS();
        done = true;
        for (int i = 0; i < kLegCount; ++i) {
            const auto k = static_cast<std::size_t>(i);
            const double goal = static_cast<double>(target[k]);
            const double along = std::fmin(speed * t, goal);
            const bool moving = along + 0.01 * speed < goal;
            s.axes[k] = {std::llround(along), moving ? speed : 0.0};
            done = done && along >= goal;
        }
        ASSERT_TRUE(legs.stream(s).ok());
        w.world.advance(0.01);
        for (int i = 0; i < kLegCount; ++i)
            worstLagM = std::fmax(worstLagM, std::abs(legs.followingErrorM(i)));
        ASSERT_EQ(legs.status().state, LifecycleState::Active) << legs.status().errorReason.c_str();
    }
    w.world.advance(0.04);
    ASSERT_TRUE(legs.read(f).ok());
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        EXPECT_NEAR(static_cast<double>(f.lengthCounts[k]), static_cast<double>(target[k]), 1.0)
            << i;
        // What the controller believes, leg_min + counts / cpm, misses the true leg by the
        // homing error, which no count reveals.
        EXPECT_NEAR(w.plant.legLengthM(i) - units.lengthFromCounts(f.lengthCounts[k]),
                    homeErrorM[k], 1.0 / 1638400.0);
    }
    // Position loop with feed-forward: well inside the 2 mm limit while moving.
    EXPECT_LT(worstLagM, 0.5e-3);
    EXPECT_EQ(legs.status().faultBits & ~devices::axis_fault::kStreamTimeout, 0u);
}

TEST(DevicesOnThePlant, TrackerSamplesTheMovingCabinWithItsNoiseAndLatency) {
    // White noise alone here (the slow errors have their own tests): the samples fall between
    // the plant's steps, at the pose interpolated there.
    SimSettings quiet =
        loadSimSettings(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml");
    quiet.tracker.dropoutProbability = 0.0;
    quiet.tracker.systematicMpeConstantM = quiet.tracker.systematicMpePerM = 0.0;
    quiet.tracker.orientationSystematicArcsec = 0.0;
    quiet.tracker.latencyJitterS = quiet.tracker.clockOffsetS = 0.0;
    quiet.tracker.timestampJitterS = 0.0;
    PlantWorld w(quiet);
    w.activateAll();
    // Pay out 50 mm of cable 1 over the run: the cabin moves by millimetres.
    PulseCommand c;
    c.channels[1] = {5968, 330.0};  // 0.05 m x 375000 / pi pulses in 18 s
    ASSERT_TRUE(w.world.cableDrives().command(c).ok());
    const double dt = w.world.stepS();
    std::vector<Transform> truth;  // the plant's pose after every step
    std::vector<PoseSample> samples;
    std::uint64_t last = 0;
    while (samples.size() < 6000) {
        w.world.step();
        truth.push_back(w.plant.targetPose());
        PoseSample s;
        if (!w.world.poseTracker().latest(s).ok() || s.sequence == last) continue;
        last = s.sequence;
        samples.push_back(s);
    }
    Vec3 sum = Vec3::Zero(), sumSq = Vec3::Zero();
    double travelM = 0.0;
    for (const PoseSample& s : samples) {
        // Delivered at the first plant step at least 4 ms after its instant.
        EXPECT_GE(s.receivedS - s.timestampS, 0.004 - 1e-9);
        EXPECT_LT(s.receivedS - s.timestampS, 0.004 + dt + 1e-9);
        const double steps = s.timestampS / dt;
        const auto after = static_cast<std::size_t>(std::ceil(steps - 1e-9));
        ASSERT_GE(after, 2u);
        const double f = steps - static_cast<double>(after - 1);  // truth[k] is at (k + 1) dt
        Transform at = Transform::Identity();
        at.translation() =
            (1.0 - f) * truth[after - 2].translation() + f * truth[after - 1].translation();
        const Vec3 e = s.positionM - at.translation();
        sum += e;
        sumSq += e.cwiseProduct(e);
        travelM = std::fmax(travelM, (at.translation() - truth.front().translation()).norm());
    }
    const double n = static_cast<double>(samples.size());
    for (int a = 0; a < 3; ++a) {
        const double mean = sum[a] / n;
        EXPECT_NEAR(std::sqrt(sumSq[a] / n - mean * mean), 5e-6, 5e-6 * 0.05) << a;  // sd +- 1 %
    }
    // The cabin moved by far more than the noise: the samples follow it at their time stamps.
    EXPECT_GT(travelM, 1e-3);
}

TEST(DevicesOnThePlant, NoFalseAlarmsOnAMachineAtRest) {
    PlantWorld w;
    w.activateAll();
    w.homeLegs();
    w.world.advance(10.0);
    for (const devices::DeviceStatus& s :
         {w.world.cableDrives().status(), w.world.stewartController().status(),
          w.world.poseTracker().status()}) {
        EXPECT_EQ(s.state, LifecycleState::Active) << s.errorReason.c_str();
        EXPECT_EQ(s.faultBits, 0u);
        EXPECT_TRUE(s.simulated);
    }
}

TEST(DevicesOnThePlant, InjectedWinchFaultBrakesTheTrueWinch) {
    PlantWorld w;
    w.activateAll();
    PulseCommand c;
    c.channels[3] = {20000, 5000.0};
    ASSERT_TRUE(w.world.cableDrives().command(c).ok());
    w.world.advance(0.5);
    FaultSpec spec;
    spec.device = FaultDevice::CableDrives;
    spec.mode = FaultMode::WinchFault;
    spec.channel = 3;
    spec.startS = w.world.timeS();
    FaultId id = 0;
    ASSERT_TRUE(w.world.injectFault(spec, id).ok());
    w.world.step();
    const double angle = w.plant.winchMotorAngleRad(3);
    w.world.advance(1.0);
    EXPECT_EQ(w.plant.winchMotorAngleRad(3), angle);  // the brake holds the true drum
    EXPECT_EQ(w.world.cableDrives().status().state, LifecycleState::Error);
    EXPECT_EQ(w.world.cableDrives().status().faultBits, devices::cable_fault::kDriveAlarm);
}

}  // namespace
}  // namespace m3::sim::test
