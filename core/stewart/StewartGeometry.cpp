#include "core/stewart/StewartGeometry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace m3 {
namespace {

struct JointAzimuths {
    std::array<double, kLegCount> baseRad{};
    std::array<double, kLegCount> platformRad{};
};

JointAzimuths jointAzimuths(const StewartConfig& config) {
    const double halfBase = 0.5 * degToRad(config.basePairSeparationDeg);
    const double halfPlatform = 0.5 * degToRad(config.platformPairSeparationDeg);
    const double pairStep = degToRad(120.0);
    const double platformTurn = degToRad(60.0);
    JointAzimuths azimuths;
    for (int k = 0; k < 3; ++k) {
        const double centre = degToRad(config.basePairAzimuthDeg) + pairStep * k;
        // Leg 2k: base joint on the minus side, to the plus-side joint of the platform pair
        // turned -60 deg; leg 2k+1 mirrors it.
        azimuths.baseRad[2 * k] = centre - halfBase;
        azimuths.platformRad[2 * k] = centre - platformTurn + halfPlatform;
        azimuths.baseRad[2 * k + 1] = centre + halfBase;
        azimuths.platformRad[2 * k + 1] = centre + platformTurn - halfPlatform;
    }
    return azimuths;
}

Vec3 onCircle(double radiusM, double azimuthRad, double zM) {
    return {radiusM * std::cos(azimuthRad), radiusM * std::sin(azimuthRad), zM};
}

void requirePositive(double value, const char* field) {
    if (!(std::isfinite(value) && value > 0.0))
        throw std::invalid_argument(std::string("stewart.") + field + ": must be positive, got " +
                                    std::to_string(value));
}

}  // namespace

StewartGeometry StewartGeometry::fromConfig(const StewartConfig& config) {
    const JointAzimuths azimuths = jointAzimuths(config);
    const double baseRadius = 0.5 * config.baseJointCircleDiameterM;
    const double platformRadius = 0.5 * config.platformJointCircleDiameterM;
    StewartGeometry geometry;
    for (int i = 0; i < kLegCount; ++i) {
        geometry.baseJointsM[i] = onCircle(baseRadius, azimuths.baseRad[i], config.baseJointZM);
        geometry.platformJointsM[i] =
            onCircle(platformRadius, azimuths.platformRad[i], config.platformJointZM);
        geometry.baseJointsM[i] += config.baseJointCorrectionM[i];
        geometry.platformJointsM[i] += config.platformJointCorrectionM[i];
    }
    geometry.legMinM = config.legMinM;
    geometry.legMaxM = config.legMaxM;
    geometry.homePose = config.homePose;
    const Transform home = poseToTransform(config.homePose);
    for (int i = 0; i < kLegCount; ++i) {
        const Vec3 leg = home * geometry.platformJointsM[i] - geometry.baseJointsM[i];
        geometry.homeLegDirectionsInBase[i] = leg.normalized();
        geometry.homeLegDirectionsInPlatform[i] =
            home.linear().transpose() * geometry.homeLegDirectionsInBase[i];
    }
    geometry.maxJointAngleRad = degToRad(config.maxJointAngleDeg);
    geometry.taskSphereRadiusM = config.taskSphereRadiusM;
    geometry.legMaxSpeedMPerS = config.legMaxSpeedMPerS;
    geometry.legMaxAccelMPerS2 = config.legMaxAccelMPerS2;
    return geometry;
}

void deriveStewartGeometry(StewartConfig& config) {
    requirePositive(config.actuatorBasicLengthM, "actuator_basic_length");
    requirePositive(config.strokeM, "stroke");
    requirePositive(config.baseJointCircleDiameterM, "base_joint_circle_diameter");
    requirePositive(config.platformJointCircleDiameterM, "platform_joint_circle_diameter");
    if (config.legMinM == 0.0) config.legMinM = config.actuatorBasicLengthM + config.strokeM;
    if (config.legMaxM == 0.0) config.legMaxM = config.legMinM + config.strokeM;
    requirePositive(config.legMinM, "leg_min");
    if (!(config.legMaxM > config.legMinM))
        throw std::invalid_argument("stewart.leg_max: must exceed leg_min");

    const double midStrokeM = 0.5 * (config.legMinM + config.legMaxM);
    const JointAzimuths azimuths = jointAzimuths(config);
    const Transform home = poseToTransform(config.homePose);
    double sumBaseZ = 0.0;
    for (int i = 0; i < kLegCount; ++i) {
        const Vec3 platformJoint = home * onCircle(0.5 * config.platformJointCircleDiameterM,
                                                   azimuths.platformRad[i], config.platformJointZM);
        const Vec3 baseJointXY =
            onCircle(0.5 * config.baseJointCircleDiameterM, azimuths.baseRad[i], 0.0);
        const double spanSquared = (platformJoint - baseJointXY).head<2>().squaredNorm();
        const double riseSquared = midStrokeM * midStrokeM - spanSquared;
        if (!(riseSquared > 0.0))
            throw std::invalid_argument(
                "stewart: mid-stroke leg length " + std::to_string(midStrokeM) +
                " m is shorter than the horizontal span of leg " + std::to_string(i + 1));
        // The platform hangs below the base: the base joint is above the platform joint.
        sumBaseZ += platformJoint.z() + std::sqrt(riseSquared);
    }
    config.baseJointZM = sumBaseZ / kLegCount;
}

}  // namespace m3
