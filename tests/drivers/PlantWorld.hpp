#pragma once
// The simulated devices on the real physics plant with the shipped 50 m configuration, for
// the tests that need the plant's own machine (its zero offsets, geometry, cables).
#include <gtest/gtest.h>

#include <string>

#include "drivers/sim/SimSettingsLoader.hpp"
#include "drivers/sim/SimWorld.hpp"
#include "tests/drivers/plant_test_support.hpp"

namespace m3::sim::test {

inline Plant settledPlant(const Config& config, const PlannedStart& start,
                          const SimSettings& settings) {
    Plant plant(PlantParameters::draw(config, settings.plant, settings.seed));
    const PlantSettleResult r = plant.settle(start.lengthsM, start.homeLegsM, start.cabinPose);
    EXPECT_TRUE(r.ok) << r.reason;
    return plant;
}

/// The shipped 50 m world (its plant section: seed 1, 1.2 m/s wind) unless told otherwise.
struct PlantWorld {
    explicit PlantWorld(SimSettings s = loadSimSettings(std::string(M3_SOURCE_DIR) +
                                                        "/resources/config/fast50m.yaml"))
        : config(fiftyMetreConfig()),
          start(plannedStart(config)),
          settings(s),
          plant(settledPlant(config, start, settings)),
          world(
              plant, [this](double dtS) { plant.step(dtS); }, config, settings) {}

    void activateAll() {
        ASSERT_TRUE(world.cableDrives().configure().ok());
        ASSERT_TRUE(world.cableDrives().activate().ok());
        ASSERT_TRUE(world.stewartController().configure().ok());
        ASSERT_TRUE(world.stewartController().activate().ok());
        ASSERT_TRUE(world.poseTracker().configure().ok());
        ASSERT_TRUE(world.poseTracker().activate().ok());
    }

    void homeLegs() {
        SimStewartController& legs = world.stewartController();
        ASSERT_TRUE(legs.enable().ok());
        ASSERT_TRUE(legs.home().ok());
        devices::StewartFeedback f;
        for (int k = 0; k < 20000; ++k) {
            world.step();
            ASSERT_TRUE(legs.read(f).ok());
            ASSERT_EQ(legs.status().state, devices::LifecycleState::Active)
                << legs.status().errorReason.c_str();
            if (f.homing == devices::HomingState::Homed) return;
        }
        FAIL() << "homing did not finish in 20 s";
    }

    Config config;
    PlannedStart start;
    SimSettings settings;
    Plant plant;
    SimWorld world;
};

}  // namespace m3::sim::test
