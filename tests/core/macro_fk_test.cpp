// Macro forward kinematics: the cabin's equilibrium pose on six cables of given unstretched
// lengths, checked against CabinStatics (pose -> lengths -> pose) and physical sense.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/statics/CabinStatics.hpp"
#include "core/statics/MacroForwardKinematics.hpp"
#include "tests/core/MirrorTestLayout.hpp"

namespace m3 {
namespace {

using test::evenestPose;
using test::pose;
using test::testConfig;

std::array<double, kCableCount> lengthsOf(const StaticsResult& r) {
    std::array<double, kCableCount> lengths{};
    for (int i = 0; i < kCableCount; ++i) lengths[i] = r.cables[i].unstretchedLengthM;
    return lengths;
}

double rotationError(const Vec6& a, const Vec6& b) {
    return rotationAngleBetween(rotationXYZ(a[3], a[4], a[5]), rotationXYZ(b[3], b[4], b[5]));
}

struct MacroFk : ::testing::Test {
    Config config = testConfig();
    CabinStatics statics{config};
    MacroForwardKinematics fk{config};
    double weightN = config.suspendedMassKg() * config.gravityMPerS2;
    std::vector<Vec6> poses{evenestPose(statics, 0.0, 0.0, 14.5, 4.0, 0.0),
                            evenestPose(statics, 1.5, -1.0, 14.0, -6.0, 3.0),
                            evenestPose(statics, -2.0, 2.0, 13.5, 8.0, -5.0),
                            evenestPose(statics, 0.0, 3.0, 14.5, 0.0, 0.0),
                            evenestPose(statics, 4.0, -1.0, 14.0, 2.0, -3.0)};
};

TEST_F(MacroFk, PoseToLengthsToPoseRoundTrip) {
    for (const Vec6& p : poses) {
        ASSERT_GT(std::abs(p[5]), degToRad(0.5));  // all of these need a turned cabin
        const StaticsResult s = statics.solve(p);
        ASSERT_EQ(s.status, StaticsStatus::Ok) << p.transpose();
        const MacroFkResult r = fk.solve(lengthsOf(s), p);
        ASSERT_EQ(r.status, StaticsStatus::Ok);
        EXPECT_LT((r.cabinPose.head<3>() - p.head<3>()).norm(), 1e-4);
        EXPECT_LT(rotationError(r.cabinPose, p), 1e-4);
        EXPECT_LT(r.residual, 1e-6 * weightN);
        for (int i = 0; i < kCableCount; ++i) {
            EXPECT_NEAR(r.cables[i].horizontalN, s.cables[i].horizontalN,
                        1e-3 * s.cables[i].horizontalN);
            EXPECT_NEAR(r.cables[i].unstretchedLengthM, s.cables[i].unstretchedLengthM, 0.0);
        }
    }
}

TEST_F(MacroFk, ConvergesFromASeedCentimetresAndDegreesOff) {
    const double offsets[][6] = {{0.05, -0.04, 0.03, 3.0, -2.0, 4.0},
                                 {-0.06, 0.05, -0.05, -3.0, 3.0, -4.0},
                                 {0.10, 0.10, 0.0, 0.0, 0.0, 5.0},
                                 {0.0, 0.0, 0.10, 5.0, 5.0, 0.0}};
    for (const Vec6& p : poses) {
        const StaticsResult s = statics.solve(p);
        ASSERT_EQ(s.status, StaticsStatus::Ok);
        for (const auto& o : offsets) {
            const Vec6 seed = p + pose(o[0], o[1], o[2], o[3], o[4], o[5]);
            const MacroFkResult r = fk.solve(lengthsOf(s), seed);
            ASSERT_EQ(r.status, StaticsStatus::Ok) << p.transpose() << " seed " << seed.transpose();
            EXPECT_LT((r.cabinPose.head<3>() - p.head<3>()).norm(), 1e-4);
            EXPECT_LT(rotationError(r.cabinPose, p), 1e-4);
            EXPECT_LT(r.iterations, 30);
        }
    }
}

TEST_F(MacroFk, ResultIsAnEquilibrium) {
    const Vec3 gravityN(0.0, 0.0, -weightN);
    for (const Vec6& p : poses) {
        const StaticsResult s = statics.solve(p);
        const MacroFkResult r = fk.solve(lengthsOf(s), p + pose(0.02, 0.02, -0.02, 1, 1, 1));
        ASSERT_EQ(r.status, StaticsStatus::Ok);
        const Mat3 rot = rotationXYZ(r.cabinPose[3], r.cabinPose[4], r.cabinPose[5]);
        Vec3 force = gravityN;
        Vec3 moment = (rot * config.suspendedCogM()).cross(gravityN);
        for (const CableState& c : r.cables) {
            EXPECT_GT(c.horizontalN, 0.0);
            force += c.forceOnCabinN;
            moment += (c.anchorGlobalM - r.cabinPose.head<3>()).cross(c.forceOnCabinN);
        }
        EXPECT_LT(force.norm(), 1e-6 * weightN);
        EXPECT_LT(moment.norm(), 1e-6 * weightN);
    }
}

TEST_F(MacroFk, ExternalLoadRoundTrip) {
    ExternalLoad load;
    load.forceN = Vec3(15.0, -8.0, -30.0);
    load.torqueNm = Vec3(0.5, 0.3, -0.2);
    for (const Vec6& p : poses) {
        const StaticsResult s = statics.solve(p, load);
        ASSERT_EQ(s.status, StaticsStatus::Ok);
        const MacroFkResult r = fk.solve(lengthsOf(s), p, load);
        ASSERT_EQ(r.status, StaticsStatus::Ok);
        EXPECT_LT((r.cabinPose.head<3>() - p.head<3>()).norm(), 1e-4);
        EXPECT_LT(rotationError(r.cabinPose, p), 1e-4);
        // The same lengths without the load put the cabin elsewhere (by a fraction of a mm:
        // taut cables hold it stiffly), far beyond the round trip's accuracy.
        const MacroFkResult unloaded = fk.solve(lengthsOf(s), p);
        ASSERT_EQ(unloaded.status, StaticsStatus::Ok);
        EXPECT_GT((unloaded.cabinPose.head<3>() - p.head<3>()).norm() +
                      rotationError(unloaded.cabinPose, p),
                  1e-5);
    }
}

// Paying out one cable lets the cabin sink and swing away from that cable's tower, and the
// cable slackens. Which way the cabin tilts depends on where the anchor sits relative to the
// cable's line of pull: a cable whose chord passes above the cabin frame origin (anchor low,
// z_a < r_h h/l) tilts its side up as it pulls, so paying it out lowers its side. A high
// anchor (here k = 0, 2, 4 at z = 0.30 m) pulls its side down instead and may rise when
// paid out; an independent straight-spring relaxation showed the same.
TEST_F(MacroFk, LengtheningOneCableLowersTheCabinOnThatSide) {
    int lowAnchorsChecked = 0;
    for (const Vec6& p : poses) {
        const StaticsResult s = statics.solve(p);
        for (int k = 0; k < kCableCount; ++k) {
            std::array<double, kCableCount> lengths = lengthsOf(s);
            lengths[k] += 0.02;
            const MacroFkResult r = fk.solve(lengths, p);
            ASSERT_EQ(r.status, StaticsStatus::Ok);
            EXPECT_LT(r.cabinPose[2], p[2]);  // sinks
            const Vec3 towardsTower = config.towers.topsM[k] - p.head<3>();
            const Vec3 shift = r.cabinPose.head<3>() - p.head<3>();
            EXPECT_LT(shift.head<2>().dot(towardsTower.head<2>()), 0.0) << k;  // swings away
            EXPECT_LT(r.cables[k].horizontalN, s.cables[k].horizontalN) << k;  // slackens

            const Mat3 rot = rotationXYZ(p[3], p[4], p[5]);
            const Vec3 lever = rot * config.cabin.anchorsM[k];
            const double radial = lever.head<2>().norm();
            const CableState& c = s.cables[k];
            if (lever.z() < radial * c.riseM / c.spanM) {
                const int opposite = (k + 3) % kCableCount;
                const double drop = r.cables[k].anchorGlobalM.z() - c.anchorGlobalM.z();
                const double dropOpposite =
                    r.cables[opposite].anchorGlobalM.z() - s.cables[opposite].anchorGlobalM.z();
                EXPECT_LT(drop, 0.0) << k;
                EXPECT_LT(drop, dropOpposite) << k;
                ++lowAnchorsChecked;
            }
        }
    }
    EXPECT_GE(lowAnchorsChecked, 10);
}

TEST_F(MacroFk, ImpossibleInputsAreRefused) {
    const StaticsResult s = statics.solve(poses[0]);
    std::array<double, kCableCount> lengths = lengthsOf(s);
    lengths[2] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(fk.solve(lengths, poses[0]).status, StaticsStatus::InvalidPose);
    lengths = lengthsOf(s);
    lengths[4] = -1.0;
    EXPECT_EQ(fk.solve(lengths, poses[0]).status, StaticsStatus::InvalidPose);
    Vec6 seed = poses[0];
    seed[3] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(fk.solve(lengthsOf(s), seed).status, StaticsStatus::InvalidPose);
    // A cable half as long as its chord cannot reach from the seed.
    lengths = lengthsOf(s);
    lengths[1] *= 0.5;
    const MacroFkResult r = fk.solve(lengths, poses[0]);
    EXPECT_EQ(r.status, StaticsStatus::InvalidPose);
    EXPECT_TRUE(r.cabinPose.allFinite());
}

}  // namespace
}  // namespace m3
