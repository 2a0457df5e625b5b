// Feed orientation (eqs. 3-4, DESIGN §3.5), the local platform pose (§3.8), the focal surface
// and the cabin target with its tilt split (§3.6), including what tilt the platform can take.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/feed/FeedOrientation.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "core/stewart/StewartLimits.hpp"

namespace m3 {
namespace {

ReflectorConfig model50m() {
    ReflectorConfig reflector;  // R = 30 m, F/R = 0.466, O' = (0, 0, 30) m
    reflector.radiusM = 30.0;
    reflector.focalRatio = 0.466;
    reflector.centreM = Vec3(0.0, 0.0, 30.0);
    return reflector;
}

StewartConfig modelStewart() {
    StewartConfig config;
    config.homePose << 0.0, 0.0, -0.630, 0.0, 0.0, 0.0;
    deriveStewartGeometry(config);
    return config;
}

Mat3 randomRotation(std::mt19937& rng, double maxAngleDeg) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double a = degToRad(maxAngleDeg);
    return rotationXYZ(a * u(rng), a * u(rng), degToRad(180.0) * u(rng));
}

TEST(FeedRotation, OrthonormalRightHandedAndPointingAtTheCentre) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Vec3 centre(0.0, 0.0, 30.0);
    for (int n = 0; n < 100; ++n) {
        const Mat3 cabin = randomRotation(rng, 30.0);
        const Vec3 feed(10.0 * u(rng), 10.0 * u(rng), 14.0 + 2.0 * u(rng));
        const Mat3 r = feedRotation(cabin, feed, centre);
        EXPECT_LT((r.transpose() * r - Mat3::Identity()).norm(), 1e-14);
        EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
        EXPECT_LT((r.col(2) - (centre - feed).normalized()).norm(), 1e-14);  // eq. (3)
        EXPECT_NEAR(r.col(0).dot(cabin.col(1)), 0.0, 1e-14);  // x perpendicular to Y2
        // y keeps the cabin's Y2 side: the platform stays near its initial configuration.
        EXPECT_GT(r.col(1).dot(cabin.col(1)), 0.0);
    }
}

TEST(FeedRotation, EqualsTheLiteralEquationWhenTheAxesCoincide) {
    std::mt19937 rng(2);
    const Vec3 centre(0.0, 0.0, 30.0);
    for (int n = 0; n < 20; ++n) {
        const Mat3 cabin = randomRotation(rng, 25.0);
        // Feed on the cabin axis below O': its z is the cabin's Z2.
        const Vec3 feed = centre - 16.0 * cabin.col(2);
        const Mat3 r = feedRotation(cabin, feed, centre);
        const Vec3 literalX = cabin.col(1).cross(cabin.col(2));  // eq. (4): x = Y2 x Z2
        EXPECT_LT((r.col(0) - literalX).norm(), 1e-14);
        EXPECT_LT((r.col(1) - r.col(2).cross(literalX)).norm(), 1e-14);
        EXPECT_LT((r - cabin).norm(), 1e-14);  // then the feed frame is the cabin's
    }
}

TEST(PlatformPoseLocal, RoundTrip) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int n = 0; n < 50; ++n) {
        Vec6 cabinPose, local;
        cabinPose << 5.0 * u(rng), 5.0 * u(rng), 14.0 + u(rng), 0.3 * u(rng), 0.3 * u(rng),
            3.0 * u(rng);
        local << 0.05 * u(rng), 0.05 * u(rng), -0.63 + 0.05 * u(rng), 0.3 * u(rng), 0.3 * u(rng),
            0.3 * u(rng);
        const Transform cabin = poseToTransform(cabinPose);
        const Transform base(Eigen::Translation3d(Vec3(0.01 * u(rng), 0.01 * u(rng), -0.02)));
        const Transform feed = cabin * base * poseToTransform(local);
        const Vec6 back = platformPoseLocal(cabin, base, feed);
        EXPECT_LT((back - local).cwiseAbs().maxCoeff(), 1e-12);
    }
}

TEST(FocalSurface, SphereOfRadiusRMinusF) {
    const ReflectorConfig reflector = model50m();
    // Zenith: straight below O' by R - F = 30 (1 - 0.466) = 16.02 m, at z = 13.98 m.
    const Vec3 zenith = focalPoint(reflector, 0.0, 0.0);
    EXPECT_LT((zenith - Vec3(0.0, 0.0, 13.98)).norm(), 1e-12);
    for (double z : {10.0, 25.0, 40.0})
        for (double a : {0.0, 70.0, 200.0}) {
            const Vec3 p = focalPoint(reflector, degToRad(z), degToRad(a));
            EXPECT_NEAR((p - reflector.centreM).norm(), 16.02, 1e-12);
            // Feed axis (towards O') is the source direction u.
            const Vec3 u = sourceDirection(degToRad(z), degToRad(a));
            EXPECT_LT(((reflector.centreM - p).normalized() - u).norm(), 1e-14);
            EXPECT_NEAR(radToDeg(std::acos(u.z())), z, 1e-9);
            EXPECT_NEAR(radToDeg(std::atan2(u.y(), u.x())), a > 180.0 ? a - 360.0 : a, 1e-9);
        }
}

/// The whole chain for one target: cabin target with its theta, feed frame, local pose.
struct Chain {
    CabinTarget cabin;
    Transform cabinPose;
    Vec6 local;
};

Chain chainFor(const ReflectorConfig& reflector, const StewartConfig& stewart, double zenithDeg,
               double azimuthDeg, double thetaDeg, double fraction) {
    const Vec3 p = focalPoint(reflector, degToRad(zenithDeg), degToRad(azimuthDeg));
    const Vec3 axis = sourceDirection(degToRad(zenithDeg), degToRad(azimuthDeg));
    Chain chain;
    chain.cabin = cabinTargetFromFeed(p, axis, stewart, fraction);
    Vec6 pose;
    pose << chain.cabin.positionM, chain.cabin.psiRad, chain.cabin.phiRad, degToRad(thetaDeg);
    chain.cabinPose = poseToTransform(pose);
    Transform feed = Transform::Identity();
    feed.linear() = feedRotation(chain.cabinPose.linear(), p, reflector.centreM);
    feed.translation() = p;
    const Transform base(Eigen::Translation3d(stewart.baseOriginInCabinM));
    chain.local = platformPoseLocal(chain.cabinPose, base, feed);
    return chain;
}

double tiltDeg(const Vec6& local) {
    return radToDeg(
        std::acos(std::clamp(rotationXYZ(local[3], local[4], local[5])(2, 2), -1.0, 1.0)));
}

TEST(CabinTarget, FullFractionPutsTheCabinAxisOnTheFeedAxisAndThePlatformAtHome) {
    const ReflectorConfig reflector = model50m();
    const StewartConfig stewart = modelStewart();
    for (double z : {0.0, 15.0, 40.0})
        for (double a : {0.0, 130.0, 250.0})
            for (double theta : {-30.0, 0.0, 17.0}) {
                const Chain c = chainFor(reflector, stewart, z, a, theta, 1.0);
                const Vec3 axis = sourceDirection(degToRad(z), degToRad(a));
                EXPECT_LT((c.cabinPose.linear().col(2) - axis).norm(), 1e-14);
                EXPECT_LT((c.local - stewart.homePose).cwiseAbs().maxCoeff(), 1e-12);
            }
}

TEST(CabinTarget, ZeroFractionKeepsTheCabinLevel) {
    const ReflectorConfig reflector = model50m();
    const StewartConfig stewart = modelStewart();
    const Chain c = chainFor(reflector, stewart, 35.0, 60.0, 10.0, 0.0);
    EXPECT_NEAR(c.cabin.psiRad, 0.0, 1e-15);
    EXPECT_NEAR(c.cabin.phiRad, 0.0, 1e-15);
    EXPECT_NEAR(tiltDeg(c.local), 35.0, 1e-9);  // the platform takes it all
}

TEST(CabinTarget, HalfFractionSplitsTheTiltInTheSamePlane) {
    const Vec3 axis = sourceDirection(degToRad(30.0), degToRad(40.0));
    const Vec3 cabinAxis = cabinAxisForFeed(axis, 0.5);
    EXPECT_NEAR(radToDeg(std::acos(cabinAxis.z())), 15.0, 1e-9);
    EXPECT_NEAR(radToDeg(std::atan2(cabinAxis.y(), cabinAxis.x())), 40.0, 1e-9);
    EXPECT_LT((cabinAxisForFeed(Vec3::UnitZ(), 0.5) - Vec3::UnitZ()).norm(), 1e-15);
}

TEST(CabinTarget, PositionDoesNotDependOnTheta) {
    const ReflectorConfig reflector = model50m();
    StewartConfig stewart = modelStewart();
    stewart.baseOriginInCabinM = Vec3(0.0, 0.0, -0.05);  // on the axis
    for (double theta : {-90.0, 0.0, 45.0, 170.0}) {
        const Chain c = chainFor(reflector, stewart, 30.0, 75.0, theta, 0.4);
        // The home point of the platform (on the cabin axis) lands on the feed.
        const Vec3 homePoint =
            c.cabinPose * (stewart.baseOriginInCabinM + stewart.homePose.head<3>());
        EXPECT_LT((homePoint - focalPoint(reflector, degToRad(30.0), degToRad(75.0))).norm(),
                  1e-12);
        EXPECT_LT((c.local.head<3>() - stewart.homePose.head<3>()).norm(), 1e-12);
    }
}

TEST(CabinTarget, DesignedWorkspaceWithHalfTiltIsWithinThePlatformsLimits) {
    // Feed over the 50 m model's focal surface up to 40 deg zenith angle, cabin taking half
    // the tilt, every theta: the platform stays at its home point (task sphere) and its legs
    // within stroke and joint cones.
    const ReflectorConfig reflector = model50m();
    const StewartConfig stewart = modelStewart();
    const StewartGeometry geometry = StewartGeometry::fromConfig(stewart);
    double worstTilt = 0.0, worstStrokeMargin = 1.0, worstJointDeg = 0.0;
    for (double z = 0.0; z <= 40.0; z += 5.0)
        for (double a = 0.0; a < 360.0; a += 15.0)
            for (double theta = -180.0; theta < 180.0; theta += 15.0) {
                const Chain c = chainFor(reflector, stewart, z, a, theta, 0.5);
                const StewartLimitReport report = checkStewartLimits(geometry, c.local);
                EXPECT_TRUE(report.withinLimits) << "Z " << z << " A " << a << " theta " << theta;
                EXPECT_LT(report.taskOffsetM, 1e-12);
                EXPECT_NEAR(tiltDeg(c.local), 0.5 * z, 1e-9);
                worstTilt = std::max(worstTilt, tiltDeg(c.local));
                for (int i = 0; i < kLegCount; ++i) {
                    worstStrokeMargin =
                        std::min({worstStrokeMargin, report.legLengthsM[i] - geometry.legMinM,
                                  geometry.legMaxM - report.legLengthsM[i]});
                    worstJointDeg = std::max({worstJointDeg, radToDeg(report.baseJointAngleRad[i]),
                                              radToDeg(report.platformJointAngleRad[i])});
                }
            }
    std::printf(
        "fraction 0.5 over Z <= 40 deg: platform tilt up to %.2f deg, smallest stroke "
        "margin %.4f m, largest joint angle %.2f deg\n",
        worstTilt, worstStrokeMargin, worstJointDeg);
    EXPECT_NEAR(worstTilt, 20.0, 1e-9);
}

/// Platform pose at home position with the feed axis tilted by beta towards azimuth gamma in
/// the cabin frame and x = normalise(Y2 x z): what the chain produces for a residual tilt beta.
Vec6 residualTiltPose(const StewartConfig& stewart, double betaDeg, double gammaDeg) {
    const Vec3 z = sourceDirection(degToRad(betaDeg), degToRad(gammaDeg));
    const Vec3 x = Vec3::UnitY().cross(z).normalized();
    Mat3 r;
    r << x, z.cross(x), z;
    Vec6 pose;
    pose << stewart.homePose.head<3>(), eulerXYZ(r);
    return pose;
}

TEST(CabinTarget, LargestResidualTiltThePlatformCanTake) {
    const StewartConfig stewart = modelStewart();
    const StewartGeometry geometry = StewartGeometry::fromConfig(stewart);
    // The chain's local pose is residualTiltPose for the matching beta and gamma.
    const Chain c = chainFor(model50m(), stewart, 40.0, 100.0, 25.0, 0.5);
    const Mat3 local = rotationXYZ(c.local[3], c.local[4], c.local[5]);
    const double gamma = radToDeg(std::atan2(local(1, 2), local(0, 2)));
    const Vec6 rebuilt = residualTiltPose(stewart, 20.0, gamma);
    EXPECT_LT((rebuilt - c.local).cwiseAbs().maxCoeff(), 1e-9);

    const auto worksForAllDirections = [&](double betaDeg, std::uint8_t& failedBits) {
        failedBits = 0;
        for (double g = 0.0; g < 360.0; g += 2.0) {
            const StewartLimitReport report =
                checkStewartLimits(geometry, residualTiltPose(stewart, betaDeg, g));
            for (std::uint8_t bits : report.legViolations) failedBits |= bits;
        }
        return failedBits == 0;
    };
    std::uint8_t bits = 0;
    EXPECT_TRUE(worksForAllDirections(20.0, bits));
    double largest = 0.0;
    for (double beta = 0.0; beta <= 90.0; beta += 0.1) {
        if (!worksForAllDirections(beta, bits)) break;
        largest = beta;
    }
    worksForAllDirections(largest + 0.1, bits);
    std::printf(
        "largest residual tilt within stroke and joint cones for every direction: %.1f "
        "deg; first limit beyond it: %s%s%s%s\n",
        largest, (bits & kLegTooShort) ? "leg too short " : "",
        (bits & kLegTooLong) ? "leg too long " : "",
        (bits & kBaseJointAngle) ? "base joint cone " : "",
        (bits & kPlatformJointAngle) ? "platform joint cone" : "");
    RecordProperty("largest_residual_tilt_deg", std::to_string(largest));
    EXPECT_GE(largest, 20.0);
}

}  // namespace
}  // namespace m3
