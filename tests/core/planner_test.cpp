// Theta planner (paper eq. 2): NLopt against the paper's enumeration, symmetry, continuity,
// feasibility and input validation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/planner/ThetaPlanner.hpp"
#include "tests/core/TestConfig.hpp"

namespace m3 {
namespace {

ThetaPlanInput target(double x, double y, double z, double psiDeg = 0.0, double phiDeg = 0.0) {
    ThetaPlanInput in;
    in.positionM = Vec3(x, y, z);
    in.psiRad = degToRad(psiDeg);
    in.phiRad = degToRad(phiDeg);
    return in;
}

class ThetaPlannerTest : public ::testing::Test {
  protected:
    Config config = test::fiftyMetreModel();
};

TEST_F(ThetaPlannerTest, NloptMatchesEnumerationOnSeveralTargets) {
    ThetaPlanner nlopt(config, ThetaMethod::Nlopt);
    ThetaPlanner grid(config, ThetaMethod::Enumerate);
    for (const ThetaPlanInput& in : {target(0, 0, 14.6), target(4, 0, 14.6), target(2.8, 2.8, 14.6),
                                     target(-3, 1, 15.0, 3, -4)}) {
        ThetaPlanOutput a;
        ThetaPlanOutput b;
        ASSERT_EQ(nlopt.update(in, a), ThetaPlanStatus::Ok) << a.reason;
        ASSERT_EQ(grid.update(in, b), ThetaPlanStatus::Ok) << b.reason;
        // The grid's best is within 0.01 deg of the optimum; NLopt must be at least as even.
        EXPECT_LE(a.spreadN, b.spreadN + 0.1);
        EXPECT_LT(a.evaluations * 20, b.evaluations);
    }
}

TEST_F(ThetaPlannerTest, ResultIsALocalMinimumOfTheSpread) {
    ThetaPlanner planner(config, ThetaMethod::Nlopt);
    const ThetaPlanInput in = target(3.0, -1.5, 14.8);
    ThetaPlanOutput out;
    ASSERT_EQ(planner.update(in, out), ThetaPlanStatus::Ok);
    StaticsResult probe;
    for (double dDeg : {-0.5, -0.05, 0.05, 0.5}) {
        const double spread = planner.penalisedSpread(in, out.thetaRad + degToRad(dDeg), probe);
        EXPECT_GE(spread, out.spreadN - 1e-3) << "theta offset " << dDeg;
    }
}

TEST_F(ThetaPlannerTest, ThreefoldSymmetryOfTheLayoutCarriesOverToTheta) {
    // Towers and the default anchor layout repeat every 120 deg about the vertical axis (cable
    // k+2 is cable k turned by 120 deg), so a level target turned by 120 deg must get the same
    // theta and the same tensions, relabelled.
    ThetaPlanner planner(config, ThetaMethod::Nlopt);
    const Vec3 p(3.0, 1.2, 14.7);
    const Vec3 turned = Eigen::AngleAxisd(degToRad(120.0), Vec3::UnitZ()) * p;
    ThetaPlanOutput a;
    ThetaPlanOutput b;
    ASSERT_EQ(planner.update(target(p.x(), p.y(), p.z()), a), ThetaPlanStatus::Ok);
    ASSERT_EQ(planner.update(target(turned.x(), turned.y(), turned.z()), b), ThetaPlanStatus::Ok);
    EXPECT_NEAR(a.thetaRad, b.thetaRad, degToRad(0.01));
    EXPECT_NEAR(a.spreadN, b.spreadN, 0.05);
    for (int k = 0; k < kCableCount; ++k)
        EXPECT_NEAR(a.statics.cables[k].tensionCabinN,
                    b.statics.cables[(k + 2) % kCableCount].tensionCabinN, 0.05)
            << "cable " << k;
}

TEST_F(ThetaPlannerTest, EvenTensionsAtTheZenithPose) {
    // At the centre of the threefold layout the optimum makes all six tensions nearly equal:
    // the spread must be a small fraction of the mean tension, far below theta = 0's.
    ThetaPlanner planner(config, ThetaMethod::Nlopt);
    ThetaPlanOutput out;
    ASSERT_EQ(planner.update(target(0, 0, 14.6), out), ThetaPlanStatus::Ok);
    StaticsResult level;
    const double spreadAtZero = planner.penalisedSpread(target(0, 0, 14.6), 0.0, level);
    double mean = 0.0;
    for (const CableState& c : out.statics.cables) mean += c.tensionCabinN / kCableCount;
    EXPECT_LT(out.spreadN, 0.05 * mean);
    EXPECT_LT(out.spreadN, 0.5 * spreadAtZero);
    // Vertical balance: the six upward pulls carry the suspended weight.
    double up = 0.0;
    for (const CableState& c : out.statics.cables) up += c.verticalCabinN;
    EXPECT_NEAR(up, config.suspendedMassKg() * config.gravityMPerS2, 1e-6 * up);
}

TEST_F(ThetaPlannerTest, WarmStartStaysWithinTheContinuityBound) {
    ThetaPlanner planner(config, ThetaMethod::Nlopt);
    ThetaPlanInput in = target(3.5, 1.0, 14.6);
    in.hasSeed = true;
    in.seedThetaRad = degToRad(config.planner.thetaMaxDeg - 1.0);  // far from the optimum
    ThetaPlanOutput out;
    planner.update(in, out);
    if (!out.usedGlobalFallback) {
        EXPECT_LE(std::abs(out.thetaRad - in.seedThetaRad),
                  degToRad(config.planner.maxThetaStepDeg) + 1e-12);
        EXPECT_NEAR(out.boundsLoRad, degToRad(config.planner.thetaMinDeg), 1e-12);
    }
}

TEST_F(ThetaPlannerTest, ReportsTimingAndCounts) {
    ThetaPlanner planner(config, ThetaMethod::Nlopt);
    ThetaPlanOutput out;
    ASSERT_EQ(planner.update(target(1, 1, 14.6), out), ThetaPlanStatus::Ok);
    EXPECT_GT(out.timeUs, 0.0);
    EXPECT_GT(out.evaluations, 0);
    EXPECT_GT(out.iterations, 0);
    EXPECT_LT(out.statics.forceResidualN, 1e-6 * config.suspendedMassKg() * config.gravityMPerS2);
}

TEST_F(ThetaPlannerTest, TargetOutsideTheTowersIsInfeasibleWithAReason) {
    ThetaPlanner planner(config, ThetaMethod::Nlopt);
    ThetaPlanOutput out;
    // Beyond the tower circle the cables on the far side cannot hold the cabin.
    EXPECT_EQ(planner.update(target(30.0, 0.0, 14.0), out), ThetaPlanStatus::Infeasible);
    EXPECT_STRNE(out.reason, "");
}

TEST_F(ThetaPlannerTest, TensionCeilingIsRespected) {
    Config tight = config;
    tight.cable.maxTensionN = 300.0;  // far below what the cabin's weight needs
    ThetaPlanner planner(tight, ThetaMethod::Nlopt);
    ThetaPlanOutput out;
    EXPECT_EQ(planner.update(target(0, 0, 14.6), out), ThetaPlanStatus::Infeasible);
    EXPECT_NE(std::string(out.reason).find("T_max"), std::string::npos);
}

TEST_F(ThetaPlannerTest, NonFiniteInputIsRefused) {
    ThetaPlanner planner(config, ThetaMethod::Nlopt);
    ThetaPlanOutput out;
    EXPECT_EQ(planner.update(target(std::nan(""), 0, 14.6), out), ThetaPlanStatus::InvalidInput);
    ThetaPlanInput seeded = target(0, 0, 14.6);
    seeded.hasSeed = true;
    seeded.seedThetaRad = INFINITY;
    EXPECT_EQ(planner.update(seeded, out), ThetaPlanStatus::InvalidInput);
    EXPECT_EQ(planner.update(target(0, 0, 14.6, 95.0), out), ThetaPlanStatus::InvalidInput);
}

}  // namespace
}  // namespace m3
