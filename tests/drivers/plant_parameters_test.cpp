// The plant's own parameters: seed 0 is the nominal machine, a seed is reproducible (the same
// machine and the same trajectory), different seeds differ with the configured spread, and
// the settings are validated field by field.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "tests/drivers/plant_test_support.hpp"

namespace m3::sim {
namespace {

class PlantParametersTest : public ::testing::Test {
  protected:
    void SetUp() override { config_ = test::fiftyMetreConfig(); }
    Config config_;
};

TEST_F(PlantParametersTest, SeedZeroIsExactlyTheNominalMachine) {
    const PlantParameters p = PlantParameters::draw(config_, PlantSettings{}, 0);
    for (int k = 0; k < kCableCount; ++k) {
        EXPECT_EQ(p.towerTopsM[k], config_.towers.topsM[k]);
        EXPECT_EQ(p.anchorsM[k], config_.cabin.anchorsM[k]);
        EXPECT_EQ(p.cables[k].weightNPerM, config_.cableWeightNPerM());
        EXPECT_EQ(p.cables[k].axialStiffnessN, config_.cable.axialStiffnessN);
        EXPECT_EQ(p.drumRadiusM[k], 0.5 * config_.winch.drumDiameterM);
        EXPECT_EQ(p.cableZeroOffsetM[k], 0.0);
        EXPECT_EQ(p.legZeroOffsetM[k], 0.0);
    }
    EXPECT_EQ(p.cabinMassKg, config_.cabin.massKg);
    EXPECT_EQ(p.cabinCogM, config_.cabin.cogM);
}

bool sameMachine(const PlantParameters& a, const PlantParameters& b) {
    for (int k = 0; k < kCableCount; ++k) {
        if (a.towerTopsM[k] != b.towerTopsM[k] ||
            a.cables[k].weightNPerM != b.cables[k].weightNPerM ||
            a.cables[k].axialStiffnessN != b.cables[k].axialStiffnessN ||
            a.drumRadiusM[k] != b.drumRadiusM[k] ||
            a.cableZeroOffsetM[k] != b.cableZeroOffsetM[k] ||
            a.legZeroOffsetM[k] != b.legZeroOffsetM[k])
            return false;
    }
    return a.cabinMassKg == b.cabinMassKg && a.cabinCogM == b.cabinCogM;
}

TEST_F(PlantParametersTest, TheSameSeedIsTheSameMachineAndTheSameTrajectory) {
    const PlantParameters a = PlantParameters::draw(config_, PlantSettings{}, 1234);
    const PlantParameters b = PlantParameters::draw(config_, PlantSettings{}, 1234);
    EXPECT_TRUE(sameMachine(a, b));
    EXPECT_FALSE(sameMachine(a, PlantParameters::draw(config_, PlantSettings{}, 1235)));

    // Two plants of one seed, in gusty wind, with a winch ramping and a leg stepping.
    const test::PlannedStart start = test::plannedStart(config_);
    PlantSettings gusty;
    gusty.wind.meanSpeedMPerS = 4.0;
    std::vector<PlantSnapshot> runs[2];
    for (auto& run : runs) {
        Plant plant(PlantParameters::draw(config_, gusty, 77));
        ASSERT_TRUE(plant.settle(start.lengthsM, start.homeLegsM, start.cabinPose).ok);
        plant.setLegReference(2, plant.legEncoderLengthM(2) + 0.01, 0.0);
        while (plant.timeS() < 2.0) {
            plant.setWinchReference(4, 3.0 * plant.timeS(), 3.0);
            plant.step(0.01);
            run.push_back(plant.snapshot());
        }
    }
    ASSERT_EQ(runs[0].size(), runs[1].size());
    for (std::size_t k = 0; k < runs[0].size(); ++k) {
        ASSERT_EQ(runs[0][k].cabinPose, runs[1][k].cabinPose) << "sample " << k;
        ASSERT_EQ(runs[0][k].tensionCabinN, runs[1][k].tensionCabinN);
        ASSERT_EQ(runs[0][k].windVelocityMPerS, runs[1][k].windVelocityMPerS);
        ASSERT_EQ(runs[0][k].legForceN, runs[1][k].legForceN);
    }
    // Another seed blows differently.
    Plant other(PlantParameters::draw(config_, gusty, 78));
    ASSERT_TRUE(other.settle(start.lengthsM, start.homeLegsM, start.cabinPose).ok);
    other.advanceTo(1.0);
    EXPECT_NE(other.snapshot().windVelocityMPerS, runs[0][99].windVelocityMPerS);
}

TEST_F(PlantParametersTest, ErrorsHaveTheConfiguredSpread) {
    // 4000 machines. Pooled per-cable errors have 24000 samples (std good to 0.5 %), the
    // cabin's 4000 (1.1 %); 5 % tolerance on the std, 4 standard errors on the mean.
    // The older draws alone: the shared biases and the rope-centre winding (tested in
    // plant_machine_test) off, so that every ratio is the per-cable or per-winch error.
    PlantSettings settings;
    settings.errors.windingRadiusOffsetM = 0.0;
    settings.errors.windingRadiusBiasSigmaFraction = 0.0;
    settings.errors.ropeModulusBiasSigmaFraction = 0.0;
    const PlantErrorSettings& e = settings.errors;
    const int machines = 4000;
    std::vector<double> weight, stiffness, tower, drum, zero, mass, cog, leg;
    for (int s = 1; s <= machines; ++s) {
        const PlantParameters p =
            PlantParameters::draw(config_, settings, static_cast<std::uint64_t>(s));
        for (int k = 0; k < kCableCount; ++k) {
            weight.push_back(p.cables[k].weightNPerM / config_.cableWeightNPerM() - 1.0);
            stiffness.push_back(p.cables[k].axialStiffnessN / config_.cable.axialStiffnessN - 1.0);
            for (int a = 0; a < 3; ++a)
                tower.push_back(p.towerTopsM[k][a] - config_.towers.topsM[k][a]);
            drum.push_back(p.drumRadiusM[k] / (0.5 * config_.winch.drumDiameterM) - 1.0);
            zero.push_back(p.cableZeroOffsetM[k]);
            leg.push_back(p.legZeroOffsetM[k]);
        }
        mass.push_back(p.cabinMassKg / config_.cabin.massKg - 1.0);
        for (int a = 0; a < 3; ++a) cog.push_back(p.cabinCogM[a] - config_.cabin.cogM[a]);
    }
    const auto check = [](const std::vector<double>& x, double sigma, const char* what) {
        double mean = 0.0;
        for (double v : x) mean += v;
        mean /= static_cast<double>(x.size());
        double var = 0.0;
        for (double v : x) var += (v - mean) * (v - mean);
        const double std = std::sqrt(var / static_cast<double>(x.size() - 1));
        EXPECT_NEAR(std, sigma, 0.05 * sigma) << what;
        EXPECT_NEAR(mean, 0.0, 4.0 * sigma / std::sqrt(static_cast<double>(x.size()))) << what;
    };
    check(weight, e.cableWeightSigmaFraction, "cable weight");
    check(stiffness, e.cableStiffnessSigmaFraction, "EA");
    check(tower, e.towerTopSigmaM, "tower tops");
    check(drum, e.drumRadiusSigmaFraction, "drum radius");
    check(zero, e.winchZeroOffsetSigmaM, "winch zero offsets");
    check(leg, e.legZeroOffsetSigmaM, "leg zero offsets");
    check(mass, e.cabinMassSigmaFraction, "cabin mass");
    check(cog, e.cogOffsetSigmaM, "CoG");
}

TEST_F(PlantParametersTest, ZeroSigmaMeansNoErrorOfThatKind) {
    PlantSettings settings;
    settings.errors.towerTopSigmaM = 0.0;
    settings.errors.cabinMassSigmaFraction = 0.0;
    const PlantParameters p = PlantParameters::draw(config_, settings, 99);
    for (int k = 0; k < kCableCount; ++k) EXPECT_EQ(p.towerTopsM[k], config_.towers.topsM[k]);
    EXPECT_EQ(p.cabinMassKg, config_.cabin.massKg);
    EXPECT_NE(p.cabinCogM, config_.cabin.cogM);
}

TEST(PlantSettings, DefaultsAreValidAndABadFieldIsNamedWithItsRange) {
    EXPECT_EQ(PlantSettings{}.validate(), "");
    const std::vector<std::pair<std::function<void(PlantSettings&)>, std::string>> cases{
        {[](PlantSettings& s) { s.timing.stepS = 0.5; },
         "plant.timing.step_s: 0.5 not in [1e-05, 0.01]"},
        {[](PlantSettings& s) { s.timing.substeps = 0; },
         "plant.timing.substeps: 0 not in [1, 64]"},
        {[](PlantSettings& s) { s.errors.cableWeightSigmaFraction = -0.01; },
         "plant.errors.cable_weight_sigma_fraction: -0.01 not in [0, 0.2]"},
        {[](PlantSettings& s) { s.wind.meanSpeedMPerS = std::nan(""); },
         "plant.wind.mean_speed_m_per_s: nan not in [0, 60]"},
        {[](PlantSettings& s) { s.damping.cableChordNsPerM = -1.0; },
         "plant.damping.cable_chord_Ns_per_m: -1 not in [0, 100000]"},
        {[](PlantSettings& s) { s.legServo.naturalFrequencyHz = 500.0; },
         "plant.leg_servo.natural_frequency_hz: 500 not in [0.1, 200]"},
    };
    for (const auto& [spoil, message] : cases) {
        PlantSettings s;
        spoil(s);
        EXPECT_EQ(s.validate(), message);
    }
    // The first bad field is the one reported.
    PlantSettings two;
    two.errors.towerTopSigmaM = -1.0;
    two.timing.stepS = 1.0;
    EXPECT_EQ(two.validate().rfind("plant.errors.tower_top_sigma_m", 0), 0u);
    // A leg servo too fast for the plant step is refused.
    PlantSettings coarse;
    coarse.timing.stepS = 0.005;
    EXPECT_NE(coarse.validate().find("leg_servo"), std::string::npos);
}

TEST(PlantSettings, DrawAndPlantRefuseInvalidSettings) {
    const Config config = test::fiftyMetreConfig();
    PlantSettings bad;
    bad.wind.turbulenceIntensity = 2.0;
    EXPECT_THROW(PlantParameters::draw(config, bad, 1), std::invalid_argument);
    PlantParameters p = PlantParameters::draw(config, PlantSettings{}, 1);
    p.settings.timing.substeps = 100;
    EXPECT_THROW(Plant{p}, std::invalid_argument);
}

}  // namespace
}  // namespace m3::sim
