// Stewart platform geometry, kinematics, Jacobian and limits (DESIGN §3.4).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

#include "core/stewart/StewartGeometry.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "core/stewart/StewartLimits.hpp"

#include "tests/core/AllocationCounter.hpp"

namespace m3 {
namespace {

// The 50 m model's platform as the loader derives it (Config.hpp defaults, home 630 mm below).
StewartConfig modelConfig() {
    StewartConfig config;
    config.homePose << 0.0, 0.0, -0.630, 0.0, 0.0, 0.0;
    deriveStewartGeometry(config);
    return config;
}

Vec6 homePose() {
    return modelConfig().homePose;
}

// Hand values for the default layout: every leg spans 60 - 16.5 - 15.5 = 28 deg of azimuth
// between a joint on the 0.36 m circle and one on the 0.14 m circle, so its horizontal span
// squared is 0.36^2 + 0.14^2 - 2 (0.36)(0.14) cos 28 deg (law of cosines).
const double kSpanSquared =
    0.36 * 0.36 + 0.14 * 0.14 - 2.0 * 0.36 * 0.14 * std::cos(degToRad(28.0));
// Mid-stroke: retracted 146.1 + 254 mm, extended + 254 mm, middle 527.1 mm.
constexpr double kMidStrokeM = 0.5271;

double azimuthDeg(const Vec3& v) {
    return radToDeg(std::atan2(v.y(), v.x()));
}

double wrapDeg(double a) {
    return std::remainder(a, 360.0);
}

Vec6 randomPose(std::mt19937& rng, double translationM, double angleDeg) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Vec6 pose = homePose();
    for (int k = 0; k < 3; ++k) pose[k] += translationM * u(rng);
    for (int k = 3; k < 6; ++k) pose[k] += degToRad(angleDeg) * u(rng);
    return pose;
}

TEST(StewartGeometry, DerivedStrokeLimitsAndBaseHeight) {
    const StewartConfig config = modelConfig();
    EXPECT_NEAR(config.legMinM, 0.4001, 1e-12);
    EXPECT_NEAR(config.legMaxM, 0.6541, 1e-12);
    // Base joints above the platform joints by the rise of a mid-stroke leg.
    EXPECT_NEAR(config.baseJointZM, -0.630 + std::sqrt(kMidStrokeM * kMidStrokeM - kSpanSquared),
                1e-12);
}

TEST(StewartGeometry, GivenLegLimitsAreKept) {
    StewartConfig config;
    config.homePose << 0.0, 0.0, -0.630, 0.0, 0.0, 0.0;
    config.legMinM = 0.45;
    config.legMaxM = 0.65;
    deriveStewartGeometry(config);
    EXPECT_DOUBLE_EQ(config.legMinM, 0.45);
    EXPECT_DOUBLE_EQ(config.legMaxM, 0.65);
    const Vec6 legs = inverseKinematics(StewartGeometry::fromConfig(config), config.homePose);
    for (int i = 0; i < kLegCount; ++i) EXPECT_NEAR(legs[i], 0.55, 1e-12);
}

TEST(StewartGeometry, UnreachableMidStrokeIsRefused) {
    StewartConfig config;
    config.homePose << 0.0, 0.0, -0.630, 0.0, 0.0, 0.0;
    config.baseJointCircleDiameterM = 2.0;  // span about 0.87 m > 0.527 m
    EXPECT_THROW(deriveStewartGeometry(config), std::invalid_argument);
    StewartConfig negative;
    negative.strokeM = -0.1;
    EXPECT_THROW(deriveStewartGeometry(negative), std::invalid_argument);
}

TEST(StewartGeometry, JointLayoutIsTheNonRadialReading) {
    const StewartGeometry g = StewartGeometry::fromConfig(modelConfig());
    for (int k = 0; k < 3; ++k) {
        const Vec3& minus = g.baseJointsM[2 * k];
        const Vec3& plus = g.baseJointsM[2 * k + 1];
        EXPECT_NEAR(minus.head<2>().norm(), 0.36, 1e-12);
        EXPECT_NEAR(g.platformJointsM[2 * k].head<2>().norm(), 0.14, 1e-12);
        // 33 deg within a base pair, 87 deg to the next pair.
        EXPECT_NEAR(wrapDeg(azimuthDeg(plus) - azimuthDeg(minus)), 33.0, 1e-9);
        EXPECT_NEAR(wrapDeg(azimuthDeg(g.baseJointsM[(2 * k + 2) % 6]) - azimuthDeg(plus)), 87.0,
                    1e-9);
        // Platform pairs: 31 deg within, centred 60 deg from the base pairs.
        const Vec3& pPlus = g.platformJointsM[2 * k + 1];
        const Vec3& pNext = g.platformJointsM[(2 * k + 2) % 6];
        EXPECT_NEAR(wrapDeg(azimuthDeg(pNext) - azimuthDeg(pPlus)), 31.0, 1e-9);
        EXPECT_NEAR(wrapDeg(azimuthDeg(pPlus + pNext) - (60.0 + 120.0 * k)), 0.0, 1e-9);
    }
    for (int i = 0; i < kLegCount; ++i) {
        // Each leg crosses 28 deg of azimuth: not radial.
        EXPECT_NEAR(
            std::abs(wrapDeg(azimuthDeg(g.platformJointsM[i]) - azimuthDeg(g.baseJointsM[i]))),
            28.0, 1e-9);
        EXPECT_DOUBLE_EQ(g.baseJointsM[i].z(), modelConfig().baseJointZM);
        EXPECT_DOUBLE_EQ(g.platformJointsM[i].z(), 0.0);
    }
}

TEST(StewartKinematics, HomeIsMidStroke) {
    const StewartGeometry g = StewartGeometry::fromConfig(modelConfig());
    const Vec6 legs = inverseKinematics(g, homePose());
    for (int i = 0; i < kLegCount; ++i) EXPECT_NEAR(legs[i], kMidStrokeM, 1e-12);
}

TEST(StewartKinematics, VerticalShiftByHand) {
    const StewartGeometry g = StewartGeometry::fromConfig(modelConfig());
    Vec6 pose = homePose();
    pose[2] += 0.05;  // 50 mm up, towards the base: the rise shrinks by 50 mm
    const double rise = std::sqrt(kMidStrokeM * kMidStrokeM - kSpanSquared) - 0.05;
    const Vec6 legs = inverseKinematics(g, pose);
    for (int i = 0; i < kLegCount; ++i)
        EXPECT_NEAR(legs[i], std::sqrt(kSpanSquared + rise * rise), 1e-12);
}

TEST(StewartKinematics, MatchesIndependentTransform) {
    const StewartGeometry g = StewartGeometry::fromConfig(modelConfig());
    std::mt19937 rng(7);
    for (int n = 0; n < 50; ++n) {
        const Vec6 pose = randomPose(rng, 0.05, 20.0);
        const Transform t = poseToTransform(pose);  // Pose.cpp's AngleAxis product
        const Vec6 legs = inverseKinematics(g, pose);
        for (int i = 0; i < kLegCount; ++i)
            EXPECT_NEAR(legs[i], (t * g.platformJointsM[i] - g.baseJointsM[i]).norm(), 1e-14);
    }
}

TEST(StewartKinematics, ThreeFoldAndMirrorSymmetry) {
    const StewartGeometry g = StewartGeometry::fromConfig(modelConfig());
    Vec6 pose = homePose();
    pose.head<3>() += Vec3(0.02, 0.011, -0.013);
    pose.tail<3>() << degToRad(3.0), degToRad(-2.0), degToRad(5.0);
    const Vec6 legs = inverseKinematics(g, pose);

    // Turning the whole machine by 120 deg about the axis maps leg i to leg i + 2, so the
    // conjugated pose S T S^-1 has leg i + 2 as long as T has leg i.
    Transform turn = Transform::Identity();
    turn.linear() = rotationXYZ(0.0, 0.0, degToRad(120.0));
    const Vec6 turned = transformToPose(turn * poseToTransform(pose) * turn.inverse());
    const Vec6 turnedLegs = inverseKinematics(g, turned);
    for (int i = 0; i < kLegCount; ++i) EXPECT_NEAR(turnedLegs[(i + 2) % 6], legs[i], 1e-13);

    // Mirror y -> -y: (x, -y, z, -psi, phi, -theta); legs 0<->1, 2<->5, 3<->4.
    Vec6 mirrored = pose;
    mirrored[1] = -pose[1];
    mirrored[3] = -pose[3];
    mirrored[5] = -pose[5];
    const Vec6 mirroredLegs = inverseKinematics(g, mirrored);
    const int partner[6] = {1, 0, 5, 4, 3, 2};
    for (int i = 0; i < kLegCount; ++i) EXPECT_NEAR(mirroredLegs[partner[i]], legs[i], 1e-13);
}

double poseDistanceM(const Vec6& a, const Vec6& b) {
    return (a.head<3>() - b.head<3>()).norm();
}

double poseAngleRad(const Vec6& a, const Vec6& b) {
    return rotationAngleBetween(rotationXYZ(a[3], a[4], a[5]), rotationXYZ(b[3], b[4], b[5]));
}

TEST(StewartKinematics, ForwardRoundTripFromHome) {
    const StewartGeometry g = StewartGeometry::fromConfig(modelConfig());
    std::mt19937 rng(11);
    for (int n = 0; n < 200; ++n) {
        const Vec6 pose = randomPose(rng, 0.05, 15.0);
        const StewartFkResult fk = forwardKinematics(g, inverseKinematics(g, pose), homePose());
        ASSERT_EQ(fk.status, StewartFkResult::Status::Ok) << "pose " << pose.transpose();
        EXPECT_LE(fk.residualM, 1e-12);
        EXPECT_LT(poseDistanceM(fk.pose, pose), 1e-9);
        EXPECT_LT(poseAngleRad(fk.pose, pose) * 0.14, 1e-9);  // at the platform joint radius
        EXPECT_LE(fk.iterations, 8);
    }
}

TEST(StewartKinematics, ForwardConvergesQuadraticallyFromNearbySeed) {
    const StewartGeometry g = StewartGeometry::fromConfig(modelConfig());
    std::mt19937 rng(3);
    for (int n = 0; n < 50; ++n) {
        const Vec6 pose = randomPose(rng, 0.05, 15.0);
        Vec6 seed = pose;
        seed.head<3>() += Vec3(1e-3, -0.7e-3, 0.5e-3);
        seed.tail<3>() += Vec3(degToRad(0.1), degToRad(-0.08), degToRad(0.05));
        const Vec6 legs = inverseKinematics(g, pose);
        const StewartFkResult fk = forwardKinematics(g, legs, seed);
        ASSERT_EQ(fk.status, StewartFkResult::Status::Ok);
        EXPECT_LE(fk.iterations, 3);
        // Quadratic: each error is at most a modest multiple of the previous one squared (the
        // constant, about 1.5 per metre here, comes from the curvature of the leg lengths). An
        // Euler-angle increment would contract only linearly, by a factor of order the tilt.
        double previous = forwardKinematics(g, legs, seed, 1e-12, 0).residualM;
        for (int steps = 1; steps <= 2; ++steps) {
            const double current = forwardKinematics(g, legs, seed, 1e-12, steps).residualM;
            EXPECT_LE(current, 10.0 * previous * previous + 1e-15)
                << "step " << steps << " previous " << previous;
            previous = current;
        }
    }
}

TEST(StewartKinematics, ForwardSeedAlreadyExactTakesNoStep) {
    const StewartGeometry g = StewartGeometry::fromConfig(modelConfig());
    const StewartFkResult fk = forwardKinematics(g, inverseKinematics(g, homePose()), homePose());
    EXPECT_EQ(fk.status, StewartFkResult::Status::Ok);
    EXPECT_EQ(fk.iterations, 0);
}

TEST(StewartKinematics, ForwardRefusesBadInput) {
    const StewartGeometry g = StewartGeometry::fromConfig(modelConfig());
    Vec6 legs = Vec6::Constant(kMidStrokeM);
    legs[2] = std::nan("");
    EXPECT_EQ(forwardKinematics(g, legs, homePose()).status, StewartFkResult::Status::InvalidInput);
    legs[2] = -0.5;
    EXPECT_EQ(forwardKinematics(g, legs, homePose()).status, StewartFkResult::Status::InvalidInput);
    legs[2] = kMidStrokeM;
    EXPECT_EQ(forwardKinematics(g, legs, homePose(), 0.0).status,
              StewartFkResult::Status::InvalidInput);
    Vec6 badSeed = homePose();
    badSeed[4] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(forwardKinematics(g, legs, badSeed).status, StewartFkResult::Status::InvalidInput);
}

TEST(StewartKinematics, ForwardReportsNoConvergence) {
    const StewartGeometry g = StewartGeometry::fromConfig(modelConfig());
    // Legs of 10 mm cannot span the 0.25 m between base and platform joints: no solution.
    const StewartFkResult impossible = forwardKinematics(g, Vec6::Constant(0.01), homePose());
    EXPECT_EQ(impossible.status, StewartFkResult::Status::NoConvergence);
    // A reachable pose but too few iterations from far away.
    Vec6 pose = homePose();
    pose[0] += 0.05;
    pose[3] = degToRad(20.0);
    const StewartFkResult tooFew =
        forwardKinematics(g, inverseKinematics(g, pose), homePose(), 1e-12, 1);
    EXPECT_EQ(tooFew.status, StewartFkResult::Status::NoConvergence);
    EXPECT_EQ(tooFew.iterations, 1);
    EXPECT_GT(tooFew.residualM, 1e-12);
}

TEST(StewartKinematics, JacobianMatchesFiniteDifferencesOfTwist) {
    const StewartGeometry g = StewartGeometry::fromConfig(modelConfig());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int n = 0; n < 20; ++n) {
        const Vec6 pose = randomPose(rng, 0.05, 15.0);
        const Vec3 v(u(rng), u(rng), u(rng));
        const Vec3 omega(u(rng), u(rng), u(rng));
        Vec6 twist;
        twist << v, omega;
        // Move along the twist: t + h v, exp(h omega) R (omega in the base frame).
        const auto moved = [&](double h) {
            Transform t = poseToTransform(pose);
            t.translation() += h * v;
            t.linear() =
                Eigen::AngleAxisd(h * omega.norm(), omega.normalized()).toRotationMatrix() *
                t.linear();
            return inverseKinematics(g, transformToPose(t));
        };
        const double h = 1e-6;
        const Vec6 numeric = (moved(h) - moved(-h)) / (2.0 * h);
        const Vec6 analytic = legJacobian(g, pose) * twist;
        EXPECT_LT((numeric - analytic).cwiseAbs().maxCoeff(), 1e-8);
    }
}

double smallestSingularValueAtHome(double basePairSeparationDeg) {
    StewartConfig config;
    config.homePose << 0.0, 0.0, -0.630, 0.0, 0.0, 0.0;
    config.basePairSeparationDeg = basePairSeparationDeg;
    deriveStewartGeometry(config);
    const Mat6 j = legJacobian(StewartGeometry::fromConfig(config), config.homePose);
    const Eigen::JacobiSVD<Mat6> svd(j);
    const Vec6 singularValues = svd.singularValues();
    return singularValues[5];  // sorted in decreasing order
}

TEST(StewartKinematics, LiteralPairAngleReadingIsNearlySingular) {
    // DESIGN §3.4: 87 deg within a base pair makes the legs nearly radial (they cross only
    // 60 - 43.5 - 15.5 = 1 deg of azimuth), so yaw is almost unresisted.
    const double ours = smallestSingularValueAtHome(33.0);
    const double literal = smallestSingularValueAtHome(87.0);
    RecordProperty("sigma_min_33deg", std::to_string(ours));
    RecordProperty("sigma_min_87deg", std::to_string(literal));
    std::printf(
        "smallest singular value of J at home: 33/31 deg %.6g, 87/31 deg %.6g, ratio %.3g\n", ours,
        literal, ours / literal);
    EXPECT_GT(ours / literal, 10.0);
}

// ---- limits ----

StewartGeometry modelGeometry() {
    return StewartGeometry::fromConfig(modelConfig());
}

TEST(StewartLimits, HomeIsWithinAllLimits) {
    const StewartGeometry g = modelGeometry();
    const StewartLimitReport report = checkStewartLimits(g, homePose());
    EXPECT_TRUE(report.withinLimits);
    EXPECT_EQ(report.violationCount, 0);
    EXPECT_NEAR(report.taskOffsetM, 0.0, 1e-15);
    for (int i = 0; i < kLegCount; ++i) {
        EXPECT_NEAR(report.baseJointAngleRad[i], 0.0, 1e-7);
        EXPECT_NEAR(report.platformJointAngleRad[i], 0.0, 1e-7);
    }
    EXPECT_TRUE(describeViolations(g, report).empty());
}

TEST(StewartLimits, StrokeEndsAtTheHandComputedHeights) {
    StewartGeometry g = modelGeometry();
    g.taskSphereRadiusM = 1.0;  // isolate the stroke check
    const double homeRise = std::sqrt(kMidStrokeM * kMidStrokeM - kSpanSquared);
    const double upToMin = homeRise - std::sqrt(0.4001 * 0.4001 - kSpanSquared);
    const double downToMax = std::sqrt(0.6541 * 0.6541 - kSpanSquared) - homeRise;
    Vec6 pose = homePose();
    pose[2] = -0.630 + upToMin - 1e-6;
    EXPECT_TRUE(checkStewartLimits(g, pose).withinLimits);
    pose[2] = -0.630 + upToMin + 1e-6;
    StewartLimitReport report = checkStewartLimits(g, pose);
    EXPECT_FALSE(report.withinLimits);
    EXPECT_EQ(report.violationCount, 6);
    for (int i = 0; i < kLegCount; ++i) EXPECT_EQ(report.legViolations[i], kLegTooShort);
    const std::vector<std::string> lines = describeViolations(g, report);
    ASSERT_EQ(lines.size(), 6u);
    EXPECT_NE(lines[0].find("leg 1"), std::string::npos);
    EXPECT_NE(lines[0].find("below the minimum 0.400100 m"), std::string::npos);

    pose[2] = -0.630 - downToMax + 1e-6;
    EXPECT_TRUE(checkStewartLimits(g, pose).withinLimits);
    pose[2] = -0.630 - downToMax - 1e-6;
    report = checkStewartLimits(g, pose);
    for (int i = 0; i < kLegCount; ++i) EXPECT_EQ(report.legViolations[i], kLegTooLong);
}

TEST(StewartLimits, TaskSphere) {
    const StewartGeometry g = modelGeometry();
    Vec6 pose = homePose();
    pose.head<3>() += Vec3(0.6, 0.0, 0.8) * 0.0749;
    EXPECT_TRUE(checkStewartLimits(g, pose).withinLimits);
    pose = homePose();
    pose.head<3>() += Vec3(0.6, 0.0, 0.8) * 0.0751;
    const StewartLimitReport report = checkStewartLimits(g, pose);
    EXPECT_FALSE(report.withinLimits);
    EXPECT_TRUE(report.outsideTaskSphere);
    EXPECT_EQ(report.violationCount, 1);
    EXPECT_NEAR(report.taskOffsetM, 0.0751, 1e-12);
    const std::vector<std::string> lines = describeViolations(g, report);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_NE(lines[0].find("task sphere"), std::string::npos);
}

TEST(StewartLimits, JointAnglesByConstruction) {
    StewartGeometry g = modelGeometry();
    // Translate along leg 1's home direction: that leg keeps its direction (both joint angles
    // zero) and grows by exactly the translation.
    Vec6 pose = homePose();
    pose.head<3>() += 0.03 * g.homeLegDirectionsInBase[0];
    StewartLimitReport report = checkStewartLimits(g, pose);
    EXPECT_NEAR(report.legLengthsM[0], kMidStrokeM + 0.03, 1e-12);
    EXPECT_NEAR(report.baseJointAngleRad[0], 0.0, 1e-7);
    EXPECT_NEAR(report.platformJointAngleRad[0], 0.0, 1e-7);
    // Without rotation both joints see the same change of direction.
    for (int i = 0; i < kLegCount; ++i)
        EXPECT_NEAR(report.baseJointAngleRad[i], report.platformJointAngleRad[i], 1e-12);

    // Turn the platform by 10 deg about an axis through leg 1's platform joint, perpendicular
    // to that leg: leg 1 keeps its length and direction, its platform joint turns 10 deg.
    const Vec3 n0 = g.homeLegDirectionsInBase[0];
    const Vec3 axis = n0.cross(Vec3::UnitZ()).normalized();
    const Transform home = poseToTransform(homePose());
    const Vec3 joint = home * g.platformJointsM[0];
    Transform turned = Transform::Identity();
    turned.linear() = Eigen::AngleAxisd(degToRad(10.0), axis).toRotationMatrix() * home.linear();
    turned.translation() = joint - turned.linear() * g.platformJointsM[0];
    g.maxJointAngleRad = degToRad(9.0);
    report = checkStewartLimits(g, transformToPose(turned));
    EXPECT_NEAR(report.legLengthsM[0], kMidStrokeM, 1e-12);
    EXPECT_NEAR(report.baseJointAngleRad[0], 0.0, 1e-7);
    EXPECT_NEAR(report.platformJointAngleRad[0], degToRad(10.0), 1e-12);
    EXPECT_TRUE(report.legViolations[0] & kPlatformJointAngle);
    EXPECT_FALSE(report.legViolations[0] & kBaseJointAngle);
}

TEST(StewartLimits, LegRates) {
    const StewartGeometry g = modelGeometry();
    Vec6 speeds = Vec6::Constant(0.1);
    Vec6 accels = Vec6::Constant(1.0);
    EXPECT_TRUE(checkStewartLimits(g, homePose(), speeds, accels).withinLimits);
    speeds[3] = -0.306;  // above 305 mm/s in magnitude
    accels[5] = 7.8;     // above 7.7 m/s^2
    const StewartLimitReport report = checkStewartLimits(g, homePose(), speeds, accels);
    EXPECT_FALSE(report.withinLimits);
    EXPECT_EQ(report.violationCount, 2);
    EXPECT_EQ(report.legViolations[3], kLegSpeed);
    EXPECT_EQ(report.legViolations[5], kLegAccel);
    const std::vector<std::string> lines = describeViolations(g, report);
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_NE(lines[0].find("leg 4: speed 0.3060 m/s"), std::string::npos);
    EXPECT_NE(lines[1].find("leg 6: acceleration"), std::string::npos);
}

TEST(StewartLimits, NotANumberIsNeverWithinLimits) {
    const StewartGeometry g = modelGeometry();
    Vec6 pose = homePose();
    pose[0] = std::nan("");
    EXPECT_FALSE(checkStewartLimits(g, pose).withinLimits);
    Vec6 speeds = Vec6::Zero();
    speeds[0] = std::nan("");
    EXPECT_FALSE(checkStewartLimits(g, homePose(), speeds, Vec6::Zero()).withinLimits);
}

TEST(StewartHotPath, KinematicsAndLimitChecksDoNotAllocate) {
    const StewartGeometry g = modelGeometry();
    Vec6 pose = homePose();
    pose[0] += 0.01;
    pose[4] = degToRad(3.0);
    const std::size_t before = gAllocations;
    const Vec6 legs = inverseKinematics(g, pose);
    const StewartFkResult fk = forwardKinematics(g, legs, homePose());
    const Mat6 j = legJacobian(g, pose);
    const StewartLimitReport report = checkStewartLimits(g, pose, Vec6::Zero(), Vec6::Zero());
    const std::size_t after = gAllocations;
    EXPECT_EQ(after, before);
    EXPECT_EQ(fk.status, StewartFkResult::Status::Ok);
    EXPECT_TRUE(report.withinLimits);
    EXPECT_TRUE(j.allFinite());
    // The counter does count: a std::vector allocates.
    std::vector<double> v(10);
    EXPECT_GT(gAllocations, after);
}

}  // namespace
}  // namespace m3
