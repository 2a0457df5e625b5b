// The plant as a machine of its own (PlantParameters' later draws): the Stewart joints and the
// base and target registrations, the winding radius on the rope's centre with a shared bias,
// the rope modulus bias and the bedding-in strain have their configured statistics; the new
// draws leave the older ones as they were; the plant's feed truth uses its own geometry; a leg
// enabled at rest stays put; homing with a slow (8 Hz) leg servo ends on the end switch
// without reading below it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "core/stewart/StewartKinematics.hpp"
#include "tests/drivers/PlantWorld.hpp"
#include "tests/drivers/plant_test_support.hpp"

namespace m3::sim::test {
namespace {

struct Stats {
    double mean = 0.0;
    double sd = 0.0;
};

Stats stats(const std::vector<double>& x) {
    Stats s;
    for (double v : x) s.mean += v;
    s.mean /= static_cast<double>(x.size());
    for (double v : x) s.sd += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(s.sd / static_cast<double>(x.size() - 1));
    return s;
}

/// sd within 5 % of sigma (N >= 4000: its standard error is <= 1.1 %), mean within 4
/// standard errors of `mean`.
void expectNormal(const std::vector<double>& x, double mean, double sigma, const char* what) {
    const Stats s = stats(x);
    EXPECT_NEAR(s.sd, sigma, 0.05 * sigma) << what;
    EXPECT_NEAR(s.mean, mean, 4.0 * sigma / std::sqrt(static_cast<double>(x.size()))) << what;
}

Vec3 rotationVectorOf(const Mat3& r) {
    const Eigen::AngleAxisd a(r);
    return a.angle() * a.axis();
}

TEST(PlantMachine, NewDrawsHaveTheirConfiguredStatistics) {
    const Config config = fiftyMetreConfig();
    PlantSettings settings;
    // Isolate the shared biases: without the per-winch and per-cable spreads every ratio is
    // the bias itself.
    settings.errors.drumRadiusSigmaFraction = 0.0;
    settings.errors.cableStiffnessSigmaFraction = 0.0;
    const PlantErrorSettings& e = settings.errors;
    const StewartGeometry nominal = StewartGeometry::fromConfig(config.stewart);
    const double bareM = 0.5 * config.winch.drumDiameterM;
    std::vector<double> joints, baseT, baseR, targetT, targetR, winding, modulus, strain;
    for (int seed = 1; seed <= 4000; ++seed) {
        const PlantParameters p =
            PlantParameters::draw(config, settings, static_cast<std::uint64_t>(seed));
        const StewartGeometry g = p.stewartGeometry();
        for (int i = 0; i < kLegCount; ++i)
            for (int a = 0; a < 3; ++a) {
                joints.push_back(g.baseJointsM[i][a] - nominal.baseJointsM[i][a]);
                joints.push_back(g.platformJointsM[i][a] - nominal.platformJointsM[i][a]);
            }
        const Vec3 bt = p.baseInCabin.translation() - config.stewart.baseOriginInCabinM;
        const Vec3 br = rotationVectorOf(p.baseInCabin.linear());
        const Vec3 tt = p.targetInCabin.translation();
        const Vec3 tr = rotationVectorOf(p.targetInCabin.linear());
        for (int a = 0; a < 3; ++a) {
            baseT.push_back(bt[a]);
            baseR.push_back(br[a] * 180.0 / kPi);
            targetT.push_back(tt[a]);
            targetR.push_back(tr[a] * 180.0 / kPi);
        }
        winding.push_back(p.drumRadiusM[0] / (bareM + e.windingRadiusOffsetM) - 1.0);
        modulus.push_back(p.cables[0].axialStiffnessN / config.cable.axialStiffnessN - 1.0);
        for (int k = 0; k < kCableCount; ++k) {
            // Shared: every winch and cable carries the same bias.
            EXPECT_EQ(p.drumRadiusM[k], p.drumRadiusM[0]);
            EXPECT_EQ(p.cables[k].axialStiffnessN, p.cables[0].axialStiffnessN);
            strain.push_back(p.beddingInStrain[k]);
            EXPECT_GE(p.beddingInStrain[k], 0.0);
        }
    }
    expectNormal(joints, 0.0, e.stewartJointSigmaM, "Stewart joints");
    expectNormal(baseT, 0.0, e.baseRegistrationSigmaM, "base registration, translation");
    expectNormal(baseR, 0.0, e.baseRegistrationSigmaDeg, "base registration, rotation");
    expectNormal(targetT, 0.0, e.targetRegistrationSigmaM, "target registration, translation");
    expectNormal(targetR, 0.0, e.targetRegistrationSigmaDeg, "target registration, rotation");
    expectNormal(winding, 0.0, e.windingRadiusBiasSigmaFraction, "winding radius bias");
    expectNormal(modulus, 0.0, e.ropeModulusBiasSigmaFraction, "rope modulus bias");
    // Clamped at zero, 2 sigma below the mean: 2.3 % of the draws, which lifts the mean by
    // 0.008 sigma and narrows the sd by 3 %, inside the tolerances.
    expectNormal(strain, e.beddingInStrainMean, e.beddingInStrainSigma, "bedding-in strain");
}

TEST(PlantMachine, TheRopeWindsOnItsCentre) {
    const Config config = fiftyMetreConfig();
    PlantSettings settings;
    settings.errors.drumRadiusSigmaFraction = 0.0;
    settings.errors.windingRadiusBiasSigmaFraction = 0.0;
    const PlantParameters p = PlantParameters::draw(config, settings, 7);
    for (int k = 0; k < kCableCount; ++k)
        EXPECT_NEAR(p.drumRadiusM[k], 0.2 + 0.00521, 1e-15);  // 2.6 % above the bare drum
    // Seed 0 stays the nominal machine, bare drum included.
    EXPECT_EQ(PlantParameters::draw(config, settings, 0).drumRadiusM[0], 0.2);
}

TEST(PlantMachine, TheNewDrawsLeaveTheOlderOnesAsTheyWere) {
    const Config config = fiftyMetreConfig();
    PlantSettings without;
    PlantErrorSettings& e = without.errors;
    e.stewartJointSigmaM = e.baseRegistrationSigmaM = e.baseRegistrationSigmaDeg = 0.0;
    e.targetRegistrationSigmaM = e.targetRegistrationSigmaDeg = 0.0;
    e.windingRadiusBiasSigmaFraction = e.ropeModulusBiasSigmaFraction = 0.0;
    e.windingRadiusOffsetM = e.beddingInStrainMean = e.beddingInStrainSigma = 0.0;
    for (std::uint64_t seed : {1u, 2u, 99u}) {
        const PlantParameters a = PlantParameters::draw(config, PlantSettings{}, seed);
        const PlantParameters b = PlantParameters::draw(config, without, seed);
        for (int k = 0; k < kCableCount; ++k) {
            EXPECT_EQ(a.towerTopsM[k], b.towerTopsM[k]);
            EXPECT_EQ(a.cables[k].weightNPerM, b.cables[k].weightNPerM);
            EXPECT_EQ(a.cableZeroOffsetM[k], b.cableZeroOffsetM[k]);
            EXPECT_EQ(a.legZeroOffsetM[k], b.legZeroOffsetM[k]);
        }
        EXPECT_EQ(a.cabinMassKg, b.cabinMassKg);
        EXPECT_EQ(a.cabinCogM, b.cabinCogM);
    }
}

TEST(PlantMachine, TheFeedTruthUsesThePlantsOwnStewartGeometry) {
    PlantWorld w;
    const Plant& plant = w.plant;
    const PlantParameters& p = plant.parameters();
    const StewartGeometry nominal = StewartGeometry::fromConfig(w.config.stewart);
    Vec6 legs;
    for (int i = 0; i < kLegCount; ++i) legs[i] = plant.legLengthM(i);
    // Forward kinematics round trip on the plant's geometry: its legs give its platform pose.
    const Vec6 pose = plant.platformPose();
    const Vec6 back = inverseKinematics(plant.stewartGeometry(), pose);
    EXPECT_LT((back - legs).cwiseAbs().maxCoeff(), 1e-9);
    // On the nominal geometry the same pose needs other legs: by about the joint offsets
    // (0.1 mm per axis on two joints: the leg's length moves by ~0.14 mm, 1 sigma).
    const Vec6 nominalLegs = inverseKinematics(nominal, pose);
    const double worstM = (nominalLegs - legs).cwiseAbs().maxCoeff();
    EXPECT_GT(worstM, 0.02e-3);
    EXPECT_LT(worstM, 0.6e-3);
    // The feed truth: cabin x the plant's own base registration x platform.
    const PlantSnapshot s = plant.snapshot();
    const Transform expected =
        plant.cabinPose() * p.baseInCabin * poseToTransform(plant.platformPose());
    EXPECT_LT((s.feedGlobal.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    // Against the nominal registration it differs by the drawn amounts: the translation's
    // offset plus the drawn rotation over the 0.63 m lever arm.
    Transform nominalBase = Transform::Identity();
    nominalBase.translation() = w.config.stewart.baseOriginInCabinM;
    const Transform believed = plant.cabinPose() * nominalBase * poseToTransform(pose);
    const Vec3 offset =
        plant.cabinRotation().transpose() * (s.feedGlobal.translation() - believed.translation());
    const Vec3 predicted =
        (p.baseInCabin.translation() - w.config.stewart.baseOriginInCabinM) +
        (p.baseInCabin.linear() - Mat3::Identity()) * poseToTransform(pose).translation();
    EXPECT_LT((offset - predicted).norm(), 1e-9);
    EXPECT_GT(offset.norm(), 1e-5);
    // The tracker's target is the cabin with its own registration.
    EXPECT_LT(((plant.cabinPose() * p.targetInCabin).matrix() - plant.targetPose().matrix())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-15);
}

TEST(PlantMachine, ALegEnabledAtRestDoesNotMove) {
    // The shipped seed's leg zero offsets are tens of micrometres (sigma 50 um): enabling
    // must not move a leg by them, only within its repeatability (+-0.013 mm, DESIGN §1).
    PlantWorld w;
    w.activateAll();
    double worstOffsetM = 0.0;
    for (int i = 0; i < kLegCount; ++i)
        worstOffsetM = std::max(worstOffsetM, std::abs(w.plant.parameters().legZeroOffsetM[i]));
    ASSERT_GT(worstOffsetM, 0.013e-3);  // else this machine could not show the jump
    Vec6 before;
    for (int i = 0; i < kLegCount; ++i) before[i] = w.plant.legLengthM(i);
    ASSERT_TRUE(w.world.stewartController().enable().ok());
    w.world.advance(1.0);
    for (int i = 0; i < kLegCount; ++i)
        EXPECT_LT(std::abs(w.plant.legLengthM(i) - before[i]), 0.013e-3) << "leg " << i + 1;
}

TEST(PlantMachine, HomingWithASlowLegServoEndsOnTheEndSwitchNotBelowIt) {
    // With the leg servo at 8 Hz homing used to end while a leg still crept onto the end, a
    // count below the zero it had just set ("leg 1 length 0.40010 m below the minimum").
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        SimSettings settings =
            loadSimSettings(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml");
        settings.seed = seed;
        settings.plant.legServo.naturalFrequencyHz = 8.0;
        PlantWorld w(settings);
        w.activateAll();
        w.homeLegs();
        devices::StewartFeedback f;
        for (int k = 0; k < 2000; ++k) {
            w.world.step();
            ASSERT_TRUE(w.world.stewartController().read(f).ok());
            for (int i = 0; i < kLegCount; ++i)
                ASSERT_GE(f.lengthCounts[static_cast<std::size_t>(i)], 0)
                    << "seed " << seed << " leg " << i + 1 << " at step " << k;
        }
    }
}

}  // namespace
}  // namespace m3::sim::test
