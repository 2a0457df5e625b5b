// The laser tracker as an instrument (SimPoseTracker): its slow systematic error has the
// configured sigma and time constant, the latency jitters within its bounds and keeps the
// samples in order, the time stamps carry the clock's offset, the samples fall at the
// tracker's own instants (its clock rate, a random phase: not on the plant's 1 ms grid), and a
// cable across the beam breaks the lock.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/drivers/DeviceTestWorld.hpp"
#include "tests/drivers/PlantWorld.hpp"

namespace m3::sim::test {
namespace {

using devices::PoseSample;
using devices::TrackerLock;

SimSettings noiseless() {
    SimSettings s = quietSettings();
    s.tracker.positionNoiseM = 0.0;
    s.tracker.orientationNoiseArcsec = 0.0;
    return s;
}

TEST(TrackerInstrument, SystematicErrorHasItsSigmaAndTimeConstant) {
    // U = 100 um, so sigma = 50 um per axis; tau 1 s so that a lag of 1 s shows exp(-1).
    SimSettings settings = noiseless();
    settings.tracker.systematicMpeConstantM = 100e-6;
    settings.tracker.systematicTimeConstantS = 1.0;
    const Transform truth(Eigen::Translation3d(0.5, -0.3, 13.0));
    std::vector<double> first, later;
    double lagS = 0.0;
    for (std::uint64_t seed = 1; seed <= 300; ++seed) {
        settings.seed = seed;
        TestWorld w(settings);
        w.plant.setCabinPose(truth);
        w.activateAll();
        const std::vector<PoseSample> s = deliveredSamples(w, 331);
        ASSERT_EQ(s.size(), 331u);
        lagS = s[330].timestampS - s[0].timestampS;
        for (int a = 0; a < 3; ++a) {
            first.push_back(s[0].positionM[a] - truth.translation()[a]);
            later.push_back(s[330].positionM[a] - truth.translation()[a]);
        }
    }
    const auto n = static_cast<double>(first.size());
    double m0 = 0.0, m1 = 0.0;
    for (std::size_t k = 0; k < first.size(); ++k) {
        m0 += first[k];
        m1 += later[k];
    }
    m0 /= n;
    m1 /= n;
    double v0 = 0.0, v1 = 0.0, c = 0.0;
    for (std::size_t k = 0; k < first.size(); ++k) {
        v0 += (first[k] - m0) * (first[k] - m0);
        v1 += (later[k] - m1) * (later[k] - m1);
        c += (first[k] - m0) * (later[k] - m1);
    }
    // 900 values: the sd's standard error is 2.4 %, the correlation's (1 - rho^2) / 30 = 0.03.
    EXPECT_NEAR(std::sqrt(v0 / (n - 1)), 50e-6, 0.08 * 50e-6);
    EXPECT_NEAR(std::sqrt(v1 / (n - 1)), 50e-6, 0.08 * 50e-6);
    EXPECT_NEAR(std::abs(m0), 0.0, 4.0 * 50e-6 / std::sqrt(n));
    EXPECT_NEAR(c / std::sqrt(v0 * v1), std::exp(-lagS / 1.0), 0.09);
}

TEST(TrackerInstrument, LatencyJittersWithinItsBoundsAndKeepsTheOrder) {
    SimSettings settings = noiseless();
    settings.tracker.latencyS = 0.004;
    settings.tracker.latencyJitterS = 0.005;  // above the 3 ms period: would overtake
    TestWorld w(settings);
    w.activateAll();
    const std::vector<PoseSample> s = deliveredSamples(w, 3000);
    ASSERT_GT(s.size(), 2000u);  // some are overtaken within one step and never seen
    double lo = 1.0, hi = 0.0;
    for (std::size_t k = 0; k < s.size(); ++k) {
        const double age = s[k].receivedS - s[k].timestampS;
        lo = std::min(lo, age);
        hi = std::max(hi, age);
        if (k > 0) {
            EXPECT_GT(s[k].sequence, s[k - 1].sequence);
            EXPECT_GT(s[k].timestampS, s[k - 1].timestampS);
        }
    }
    // latency + [0, jitter], delivered at the next 1 ms plant step, never before the sample
    // ahead of it (which can only hold it back by less than the jitter).
    EXPECT_GE(lo, 0.004 - 1e-9);
    EXPECT_LT(hi, 0.004 + 0.005 + 0.001 + 1e-9);
    EXPECT_GT(hi - lo, 0.004);  // the jitter is there
}

TEST(TrackerInstrument, TimeStampsCarryTheClocksOffset) {
    SimSettings settings = noiseless();
    settings.tracker.clockOffsetS = 0.0005;
    TestWorld w(settings);
    w.activateAll();
    const double speed = 0.005;
    std::uint64_t last = 0;
    int checked = 0;
    for (int k = 0; k < 2000; ++k) {
        w.plant.setCabinPose(Transform(Eigen::Translation3d(speed * w.world.timeS(), 0.0, 13.0)));
        w.world.step();
        PoseSample s;
        if (!w.tracker().latest(s).ok() || s.sequence == last) continue;
        last = s.sequence;
        // The pose is set a step before the plant reaches it: x = v (t - 1 ms) at true time t.
        const double trueS = s.positionM.x() / speed + 0.001;
        EXPECT_NEAR(s.timestampS - trueS, 0.0005, 1e-9);
        ++checked;
    }
    EXPECT_GT(checked, 600);
}

TEST(TrackerInstrument, SamplesFallAtTheTrackersOwnInstants) {
    SimSettings settings = quietSettings();
    settings.tracker.clockRateSigmaPpm = 20.0;
    std::vector<double> ppm;
    int onGrid = 0, total = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        settings.seed = seed;
        TestWorld w(settings);
        w.activateAll();
        const std::vector<PoseSample> s = deliveredSamples(w, 3301);
        ASSERT_EQ(s.size(), 3301u);
        const double periodS = (s.back().timestampS - s.front().timestampS) / 3300.0;
        ppm.push_back((1.0 / 330.0 / periodS - 1.0) * 1e6);
        for (const PoseSample& p : s) {
            const double steps = p.timestampS / 1e-3;
            if (std::abs(steps - std::round(steps)) < 1e-3) ++onGrid;
            ++total;
        }
    }
    double mean = 0.0, var = 0.0;
    for (double v : ppm) mean += v;
    mean /= static_cast<double>(ppm.size());
    for (double v : ppm) var += (v - mean) * (v - mean);
    const double sd = std::sqrt(var / static_cast<double>(ppm.size() - 1));
    // 20 clocks: the sd's standard error is 16 %, the mean's 4.5 ppm.
    EXPECT_GT(sd, 10.0);
    EXPECT_LT(sd, 32.0);
    EXPECT_LT(std::abs(mean), 18.0);
    // Within 1 us of a 1 ms grid point: 0.2 % by chance; the old tracker had all of them there.
    EXPECT_LT(onGrid, total / 100);
}

TEST(TrackerInstrument, ACableAcrossTheBeamBreaksTheLock) {
    SimSettings settings =
        loadSimSettings(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml");
    settings.tracker.dropoutProbability = 0.0;
    Vec3 targetM, throughM, sidewaysM;
    {
        PlantWorld probe(settings);
        const Plant& plant = probe.plant;
        const CableSample& c = plant.cables().sample(0);
        const Vec3 top = plant.cables().towerTopM(0);
        const double spanM =
            std::hypot(top.x() - c.anchorGlobalM.x(), top.y() - c.anchorGlobalM.y());
        const double horizontalN = std::hypot(c.forceOnCabinN.x(), c.forceOnCabinN.y());
        // Cable 0's lowest sag, at mid-span: w l^2 / (8 H) below the chord.
        throughM = 0.5 * (c.anchorGlobalM + top);
        throughM.z() -=
            plant.parameters().cables[0].weightNPerM * spanM * spanM / (8.0 * horizontalN);
        targetM = plant.targetPose().translation();
        sidewaysM = (throughM - targetM).cross(Vec3::UnitZ()).normalized();
    }
    // A station beyond the cable on the line through its mid-span: the beam crosses it.
    settings.tracker.stationM = targetM + 2.0 * (throughM - targetM);
    {
        PlantWorld w(settings);
        w.activateAll();
        w.world.advance(0.1);
        EXPECT_EQ(w.world.poseTracker().lock(), TrackerLock::BeamBroken);
        EXPECT_GT(w.world.poseTracker().statistics().beamBlocked, 25u);
    }
    // 0.1 m to the side of it (10x the clearance) the beam is clear.
    settings.tracker.stationM = targetM + 2.0 * (throughM - targetM + 0.05 * sidewaysM);
    {
        PlantWorld w(settings);
        w.activateAll();
        w.world.advance(0.1);
        EXPECT_EQ(w.world.poseTracker().lock(), TrackerLock::Locked);
        EXPECT_EQ(w.world.poseTracker().statistics().beamBlocked, 0u);
    }
}

}  // namespace
}  // namespace m3::sim::test
