// Cabin statics, the paper's eq. (1) (DESIGN §3.2): equilibrium, parabolic vs exact catenary,
// mirror symmetry, force singularities, load sharing, external loads, and the lengths.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <vector>

#include "core/catenary/ElasticCatenary.hpp"
#include "core/statics/CabinStatics.hpp"
#include "tests/core/MirrorTestLayout.hpp"

namespace m3 {
namespace {

using test::evenestPose;
using test::pose;
using test::testConfig;

using Mat6 = Eigen::Matrix<double, 6, 6>;

Config coplanarConfig() {
    Config config = testConfig();
    for (int k = 0; k < kCableCount; ++k) {
        const double az = degToRad(60.0 * k);
        config.cabin.anchorsM[k] = Vec3(0.5 * std::cos(az), 0.5 * std::sin(az), 0.0);
    }
    return config;
}

struct Fixture : ::testing::Test {
    Config config = testConfig();
    CabinStatics statics{config};
    double weightN = config.suspendedMassKg() * config.gravityMPerS2;
    double w = config.cableWeightNPerM();
    std::vector<Vec6> poses{evenestPose(statics, 0.0, 0.0, 14.5, 4.0, 0.0),
                            evenestPose(statics, 1.5, -1.0, 14.0, -6.0, 3.0),
                            evenestPose(statics, -2.0, 2.0, 13.5, 8.0, -5.0),
                            evenestPose(statics, 0.0, 3.0, 14.5, 0.0, 0.0)};
};

Vec6 wrenchResidual(const Config& config, const Vec6& cabinPose, const StaticsResult& r,
                    const ExternalLoad& load = {}) {
    // Recomputed from the reported cable states, independently of the solver's bookkeeping.
    const Vec3 gravityN(0.0, 0.0, -config.suspendedMassKg() * config.gravityMPerS2);
    const Mat3 rot = rotationXYZ(cabinPose[3], cabinPose[4], cabinPose[5]);
    const Vec3 origin = cabinPose.head<3>();
    Vec3 force = gravityN + load.forceN;
    Vec3 moment = (rot * config.suspendedCogM()).cross(gravityN) + load.torqueNm;
    for (int i = 0; i < kCableCount; ++i) {
        force += r.cables[i].forceOnCabinN;
        moment += (r.cables[i].anchorGlobalM - origin).cross(r.cables[i].forceOnCabinN);
    }
    Vec6 out;
    out << force, moment;
    return out;
}

TEST_F(Fixture, ExactSolutionIsInEquilibrium) {
    for (const Vec6& p : poses) {
        const StaticsResult r = statics.solve(p);
        ASSERT_EQ(r.status, StaticsStatus::Ok) << p.transpose();
        EXPECT_TRUE(r.feasible);
        EXPECT_LT(r.forceResidualN, 1e-6 * weightN);
        EXPECT_LT(r.momentResidualNm, 1e-6 * weightN * 1.0);
        const Vec6 independent = wrenchResidual(config, p, r);
        EXPECT_LT(independent.head<3>().norm(), 1e-6 * weightN);
        EXPECT_LT(independent.tail<3>().norm(), 1e-6 * weightN);
        EXPECT_LE(r.iterations, 6);
        for (const CableState& c : r.cables) {
            EXPECT_GT(c.horizontalN, 0.0);
            EXPECT_NEAR(c.tensionCabinN, std::hypot(c.horizontalN, c.verticalCabinN), 1e-9);
            // T = w y on a catenary, so T_top - T_bottom = w h, less the stretch (~1e-4 h).
            EXPECT_NEAR(c.tensionTowerN - c.tensionCabinN, w * c.riseM, 1e-3 * w * c.riseM);
            EXPECT_GE(c.tensionCabinN, r.minTensionN);
            EXPECT_LE(c.tensionCabinN, r.maxTensionN);
        }
    }
}

// The parabola's vertical force is off by O(eps^2) relative (eps = w l / H ~ 0.03 here); to
// first order the exact H differs by A^-1 r, r the imbalance the parabolic H leave on the
// exact catenaries, so |dH| <= |r| / sigma_min(A).
TEST_F(Fixture, ParabolicAndExactAgreeForTautCables) {
    for (const Vec6& p : poses) {
        const StaticsResult exact = statics.solve(p);
        const StaticsResult parabolic = statics.solveParabolic(p);
        ASSERT_EQ(exact.status, StaticsStatus::Ok);
        ASSERT_EQ(parabolic.status, StaticsStatus::Ok);
        EXPECT_DOUBLE_EQ(exact.conditionNumber, parabolic.conditionNumber);
        Mat6 a;
        Vec6 b;
        statics.linearSystem(p, a, b);
        const double sigmaMin = Eigen::JacobiSVD<Mat6>(a).singularValues()[5];
        Vec6 dH;
        double epsilon = 0.0;
        for (int i = 0; i < kCableCount; ++i) {
            dH[i] = exact.cables[i].horizontalN - parabolic.cables[i].horizontalN;
            epsilon = std::max(epsilon, w * exact.cables[i].spanM / exact.cables[i].horizontalN);
            EXPECT_NEAR(exact.cables[i].unstretchedLengthM, parabolic.cables[i].unstretchedLengthM,
                        1e-3);
        }
        const double imbalance = std::hypot(parabolic.forceResidualN, parabolic.momentResidualNm);
        EXPECT_GT(imbalance, 0.0);                          // the parabola is an approximation...
        EXPECT_LT(imbalance, epsilon * epsilon * weightN);  // ...of order eps^2
        EXPECT_LE(dH.norm(), imbalance / sigmaMin);
        for (int i = 0; i < kCableCount; ++i)
            EXPECT_NEAR(dH[i], 0.0, 10.0 * epsilon * epsilon * exact.cables[i].horizontalN);
    }
}

TEST_F(Fixture, MirrorPoseGivesMirroredTensions) {
    for (const Vec6& p : poses) {
        Vec6 mirrored = p;
        mirrored[1] = -p[1];
        mirrored[3] = -p[3];
        mirrored[5] = -p[5];
        const StaticsResult r = statics.solve(p);
        const StaticsResult m = statics.solve(mirrored);
        ASSERT_EQ(r.status, StaticsStatus::Ok);
        ASSERT_EQ(m.status, StaticsStatus::Ok);
        EXPECT_NEAR(r.conditionNumber, m.conditionNumber, 1e-9 * r.conditionNumber);
        for (int k = 0; k < kCableCount; ++k) {
            const CableState& a = r.cables[k];
            const CableState& b = m.cables[(kCableCount - k) % kCableCount];
            EXPECT_NEAR(a.horizontalN, b.horizontalN, 1e-6 * a.horizontalN) << k;
            EXPECT_NEAR(a.verticalCabinN, b.verticalCabinN, 1e-6 * a.horizontalN) << k;
            EXPECT_NEAR(a.unstretchedLengthM, b.unstretchedLengthM, 1e-9) << k;
            EXPECT_NEAR(a.anchorGlobalM.y(), -b.anchorGlobalM.y(), 1e-12) << k;
        }
    }
}

// Coplanar anchors with the towers' six-fold symmetry: A is singular at every pose (the force
// singularity of the paper's ref. [11]).
TEST(CabinStaticsSingular, CoplanarSixFoldLayoutIsSingular) {
    const Config config = coplanarConfig();
    const CabinStatics statics(config);
    for (const Vec6& p : {pose(0, 0, 14.5, 0, 0, 0), pose(0, 0, 14.5, 0, 0, 20),
                          pose(1.0, 0.5, 14.0, 3.0, 2.0, 15.0), pose(2, -1, 13, 0, 0, 7)}) {
        for (const StaticsResult& r : {statics.solve(p), statics.solveParabolic(p)}) {
            EXPECT_EQ(r.status, StaticsStatus::Singular);
            EXPECT_GT(r.conditionNumber, kSingularConditionNumber);
            EXPECT_FALSE(r.feasible);
            for (const CableState& c : r.cables) {
                EXPECT_TRUE(std::isfinite(c.horizontalN));
                EXPECT_TRUE(std::isfinite(c.tensionCabinN));
                EXPECT_GT(c.spanM, 20.0);  // the geometry is still reported
            }
        }
    }
}

// Derived by hand: at a pose mirror-symmetric about the XZ plane (y = psi = theta = 0) the
// wrenches split into even (fx, fz, my) and odd (fy, mx, mz) parts. Cables 0 and 3 lie in the
// mirror plane (even only); the pairs (1, 5) and (2, 4) give one even and one odd combination
// each. Three odd equations meet only two odd unknowns, so rank(A) <= 5.
TEST(CabinStaticsSingular, MirrorSymmetricPoseOfTheTwoHeightLayoutIsSingular) {
    const CabinStatics statics(testConfig());
    for (const Vec6& p : {pose(0, 0, 14.5, 0, 0, 0), pose(2.0, 0, 14.0, 0, 5.0, 0)}) {
        const StaticsResult r = statics.solve(p);
        EXPECT_EQ(r.status, StaticsStatus::Singular);
        EXPECT_GT(r.conditionNumber, kSingularConditionNumber);
    }
}

TEST_F(Fixture, TowersCarryTheCabinAndTheCables) {
    for (const Vec6& p : poses) {
        const StaticsResult r = statics.solve(p);
        ASSERT_EQ(r.status, StaticsStatus::Ok);
        double upAtCabin = 0.0;
        double upAtTowers = 0.0;
        double cableWeight = 0.0;
        for (const CableState& c : r.cables) {
            upAtCabin += c.verticalCabinN;
            upAtTowers +=
                std::sqrt(c.tensionTowerN * c.tensionTowerN - c.horizontalN * c.horizontalN);
            cableWeight += w * c.unstretchedLengthM;
        }
        EXPECT_NEAR(upAtCabin, weightN, 1e-6 * weightN);
        EXPECT_NEAR(upAtTowers, weightN + cableWeight, 1e-6 * weightN);
    }
}

TEST_F(Fixture, ExternalLoadChangesHAsTheLinearSystemPredicts) {
    ExternalLoad load;
    load.forceN = Vec3(20.0, -10.0, 5.0);
    load.torqueNm = Vec3(1.0, -2.0, 0.5);
    for (const Vec6& p : poses) {
        Mat6 a;
        Vec6 b;
        Vec6 bLoaded;
        statics.linearSystem(p, a, b);
        statics.linearSystem(p, a, bLoaded, load);
        Vec6 expectedShift;
        expectedShift << -load.forceN, -load.torqueNm;
        EXPECT_LT((bLoaded - b - expectedShift).norm(), 1e-9);  // B = ... - [f_ext; tau_ext]
        const Vec6 predicted = a.partialPivLu().solve(bLoaded - b);

        const StaticsResult parabolic0 = statics.solveParabolic(p);
        const StaticsResult parabolic1 = statics.solveParabolic(p, load);
        const StaticsResult exact0 = statics.solve(p);
        const StaticsResult exact1 = statics.solve(p, load);
        ASSERT_EQ(exact1.status, StaticsStatus::Ok);
        EXPECT_LT(exact1.forceResidualN, 1e-6 * weightN);
        EXPECT_LT(wrenchResidual(config, p, exact1, load).norm(), 1e-6 * weightN);
        Vec6 parabolicShift;
        Vec6 exactShift;
        for (int i = 0; i < kCableCount; ++i) {
            parabolicShift[i] = parabolic1.cables[i].horizontalN - parabolic0.cables[i].horizontalN;
            exactShift[i] = exact1.cables[i].horizontalN - exact0.cables[i].horizontalN;
        }
        EXPECT_LT((parabolicShift - predicted).norm(), 1e-9 * predicted.norm());
        // The exact Jacobian's columns differ from A's by O(eps^2) ~ 1e-3.
        EXPECT_LT((exactShift - predicted).norm(), 1e-2 * predicted.norm());
    }
}

TEST_F(Fixture, LengthsReproduceSpanAndRise) {
    const CatenaryCable cable{w, config.cable.axialStiffnessN};
    for (const Vec6& p : poses) {
        for (const StaticsResult& r : {statics.solve(p), statics.solveParabolic(p)}) {
            ASSERT_EQ(r.status, StaticsStatus::Ok);
            for (const CableState& c : r.cables) {
                const CatenarySolution f =
                    solveCatenaryForward(cable, c.spanM, c.riseM, c.unstretchedLengthM);
                ASSERT_EQ(f.status, CatenaryStatus::Ok);
                EXPECT_NEAR(f.horizontalN, c.horizontalN, 1e-6 * c.horizontalN);
                // The chord is the cable's stretched length less its sag: a few mm here.
                const double chord = std::hypot(c.spanM, c.riseM);
                EXPECT_NEAR(c.unstretchedLengthM, chord, 0.02);
            }
        }
        // Only the exact solution's cabin-end forces come from these very catenaries.
        const StaticsResult r = statics.solve(p);
        for (const CableState& c : r.cables) {
            const CatenarySolution f =
                solveCatenaryForward(cable, c.spanM, c.riseM, c.unstretchedLengthM);
            EXPECT_NEAR(f.verticalBottomN, c.verticalCabinN, 1e-6 * c.horizontalN);
        }
    }
}

// Above the tower tops every cable slopes down from the cabin and pulls it downwards; no set
// of positive tensions can hold the weight up.
TEST_F(Fixture, CabinAboveTheTowersNeedsNegativeTension) {
    for (const Vec6& p : {pose(0, 0, 23.0, 4.0, 0, 2.5), pose(0.5, 1.0, 25.0, -3.0, 2.0, -1.0)}) {
        const StaticsResult r = statics.solve(p);
        EXPECT_EQ(r.status, StaticsStatus::NegativeTension);
        EXPECT_FALSE(r.feasible);
        EXPECT_LT(r.minTensionN, 0.0);
        for (const CableState& c : r.cables) {
            EXPECT_LT(c.riseM, 0.0);
            EXPECT_TRUE(std::isfinite(c.horizontalN));
        }
    }
}

// A pose where one cable hangs very slack: the parabola's V^c = H h/l - w s/2 cannot
// describe it (it asks that cable to push), but on exact catenaries the cable holds with a
// small H and its lowest point inside the span, pulling the cabin down.
TEST_F(Fixture, SlackCableIsSolvedOnExactCatenaries) {
    const Vec6 p = pose(-1.65, -10.16, 18.23, -0.9, -12.2, 8.7);
    EXPECT_EQ(statics.solveParabolic(p).status, StaticsStatus::NegativeTension);
    const StaticsResult r = statics.solve(p);
    ASSERT_EQ(r.status, StaticsStatus::Ok);
    EXPECT_FALSE(r.feasible);  // far below T_min
    EXPECT_LT(r.forceResidualN, 1e-6 * weightN);
    EXPECT_LT(wrenchResidual(config, p, r).norm(), 1e-6 * weightN);
    const CatenaryCable cable{w, config.cable.axialStiffnessN};
    int slack = 0;
    for (const CableState& c : r.cables) {
        EXPECT_GT(c.horizontalN, 0.0);
        if (c.horizontalN < w * c.spanM && c.verticalCabinN < 0.0) ++slack;
        const CatenarySolution f =
            solveCatenaryForward(cable, c.spanM, c.riseM, c.unstretchedLengthM);
        ASSERT_EQ(f.status, CatenaryStatus::Ok);
        EXPECT_NEAR(f.horizontalN, c.horizontalN, 1e-6 * c.horizontalN);
        EXPECT_NEAR(f.verticalBottomN, c.verticalCabinN, 1e-6 * std::abs(c.verticalCabinN));
    }
    EXPECT_GE(slack, 1);
}

TEST_F(Fixture, FeasibilityFollowsTheLimits) {
    const Vec6 p = poses[0];
    const StaticsResult ok = statics.solve(p);
    ASSERT_TRUE(ok.feasible);
    Config strict = config;
    strict.cable.maxTensionN = 0.5 * (ok.minTensionN + ok.maxTensionN);
    EXPECT_FALSE(CabinStatics(strict).solve(p).feasible);
    EXPECT_EQ(CabinStatics(strict).solve(p).status, StaticsStatus::Ok);
    strict = config;
    strict.cable.minTensionN = 0.5 * (ok.minTensionN + ok.maxTensionN);
    EXPECT_FALSE(CabinStatics(strict).solve(p).feasible);
    strict = config;
    strict.planner.maxConditionNumber = 0.5 * ok.conditionNumber;
    EXPECT_FALSE(CabinStatics(strict).solve(p).feasible);
}

TEST_F(Fixture, InvalidPosesAreRefused) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Vec6 bad = poses[0];
    bad[4] = nan;
    EXPECT_EQ(statics.solve(bad).status, StaticsStatus::InvalidPose);
    EXPECT_EQ(statics.solveParabolic(bad).status, StaticsStatus::InvalidPose);
    ExternalLoad badLoad;
    badLoad.torqueNm.x() = std::numeric_limits<double>::infinity();
    EXPECT_EQ(statics.solve(poses[0], badLoad).status, StaticsStatus::InvalidPose);
    // Anchor 0 exactly below tower top 0: its span vanishes.
    const Vec3 anchor = config.cabin.anchorsM[0];
    const StaticsResult under = statics.solve(pose(25.0 - anchor.x(), -anchor.y(), 14.0, 0, 0, 0));
    EXPECT_EQ(under.status, StaticsStatus::InvalidPose);
    EXPECT_FALSE(under.feasible);
    Mat6 a;
    Vec6 b;
    statics.linearSystem(bad, a, b);
    EXPECT_TRUE(a.allFinite() && b.allFinite());
    EXPECT_STREQ(toString(StaticsStatus::Singular), "singular");
}

}  // namespace
}  // namespace m3
