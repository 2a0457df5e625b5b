#pragma once
// The simulated devices on the kinematic stand-in plant, with the shipped 50 m configuration,
// for the device tests.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/config/ConfigLoader.hpp"
#include "core/devices/DeviceUnits.hpp"
#include "drivers/sim/SimWorld.hpp"
#include "tests/drivers/KinematicPlant.hpp"

namespace m3::sim::test {

inline const std::string kFast50mPath =
    std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml";

inline Config fast50m() {
    static const Config config = loadConfig(kFast50mPath);
    return config;
}

/// Tracker without dropouts, systematic error, jitter or clock errors unless a test asks for
/// them (white noise and latency as configured).
inline SimSettings quietSettings() {
    SimSettings s;
    s.tracker.dropoutProbability = 0.0;
    s.tracker.systematicMpeConstantM = 0.0;
    s.tracker.systematicMpePerM = 0.0;
    s.tracker.orientationSystematicArcsec = 0.0;
    s.tracker.latencyJitterS = 0.0;
    s.tracker.clockRateSigmaPpm = 0.0;
    s.tracker.clockOffsetS = 0.0;
    s.tracker.timestampJitterS = 0.0;
    return s;
}

struct TestWorld {
    explicit TestWorld(const SimSettings& s = quietSettings(), const Config& c = fast50m())
        : config(c),
          settings(s),
          plant((c.stewart.legMinM + c.stewart.legMaxM) / 2),
          world(
              plant, [this](double dtS) { plant.step(dtS); }, config, settings) {}

    SimCableDrives& drives() { return world.cableDrives(); }
    SimStewartController& legs() { return world.stewartController(); }
    SimPoseTracker& tracker() { return world.poseTracker(); }

    void activateAll() {
        ASSERT_TRUE(drives().configure().ok());
        ASSERT_TRUE(drives().activate().ok());
        ASSERT_TRUE(legs().configure().ok());
        ASSERT_TRUE(legs().activate().ok());
        ASSERT_TRUE(tracker().configure().ok());
        ASSERT_TRUE(tracker().activate().ok());
    }

    /// Enables and homes the legs (advancing the world until homed).
    void homeLegs() {
        ASSERT_TRUE(legs().enable().ok());
        ASSERT_TRUE(legs().home().ok());
        devices::StewartFeedback f;
        for (int k = 0; k < 20000; ++k) {
            world.step();
            ASSERT_TRUE(legs().read(f).ok());
            if (f.homing == devices::HomingState::Homed) return;
        }
        FAIL() << "homing did not finish in 20 s";
    }

    Config config;
    SimSettings settings;
    KinematicPlant plant;
    SimWorld world;
};

/// Every sample the tracker delivers, in order, until `samples` or maxS of world time.
inline std::vector<devices::PoseSample> deliveredSamples(TestWorld& w, int samples,
                                                         double maxS = 200.0) {
    std::vector<devices::PoseSample> out;
    out.reserve(static_cast<std::size_t>(samples));
    std::uint64_t last = 0;
    const double end = w.world.timeS() + maxS;
    while (static_cast<int>(out.size()) < samples && w.world.timeS() < end) {
        w.world.step();
        devices::PoseSample s;
        if (!w.tracker().latest(s).ok() || s.sequence == last) continue;
        last = s.sequence;
        out.push_back(s);
    }
    return out;
}

}  // namespace m3::sim::test
