#pragma once
// Shared by the plant's tests: the 50 m model's configuration and a planned start pose with the
// nominal model's cable lengths for it (what the controller would command).
#include <string>

#include "core/config/ConfigLoader.hpp"
#include "core/feed/CabinTarget.hpp"
#include "core/feed/FocalSurface.hpp"
#include "core/planner/ThetaPlanner.hpp"
#include "core/statics/CabinStatics.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "core/workspace/ReferencePaths.hpp"
#include "drivers/sim/plant/Plant.hpp"

namespace m3::sim::test {

inline Config fiftyMetreConfig() {
    return loadConfig(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml");
}

struct PlannedStart {
    Vec6 cabinPose = Vec6::Zero();               ///< planned (nominal model)
    std::array<double, kCableCount> lengthsM{};  ///< nominal L0 for it
    Vec6 homeLegsM = Vec6::Zero();               ///< legs at the platform's home
};

/// Cabin carrying the feed at the focal point of zenith angle/azimuth (deg), theta by the
/// planner, lengths by the nominal statics.
inline PlannedStart plannedStart(const Config& config, double zenithDeg = 0.0,
                                 double azimuthDeg = 0.0) {
    const Vec3 feed = focalPoint(config.reflector, degToRad(zenithDeg), degToRad(azimuthDeg));
    const Vec3 axis = (config.reflector.centreM - feed).normalized();
    const CabinTarget target =
        cabinTargetFromFeed(feed, axis, config.stewart, config.planner.cabinTiltFraction);
    ThetaPlanner planner(config, ThetaMethod::Nlopt);
    ThetaPlanInput input;
    input.positionM = target.positionM;
    input.psiRad = target.psiRad;
    input.phiRad = target.phiRad;
    ThetaPlanOutput output;
    planner.update(input, output);
    PlannedStart start;
    start.cabinPose << target.positionM, target.psiRad, target.phiRad, output.thetaRad;
    const StaticsResult statics = CabinStatics(config).solve(start.cabinPose);
    for (int i = 0; i < kCableCount; ++i) start.lengthsM[i] = statics.cables[i].unstretchedLengthM;
    const StewartGeometry geometry = StewartGeometry::fromConfig(config.stewart);
    start.homeLegsM = inverseKinematics(geometry, geometry.homePose);
    return start;
}

/// Settings with no dissipation: no dashpots, no wind and no air drag on the moving cabin
/// (for energy and frequency checks).
inline PlantSettings conservativeSettings() {
    PlantSettings settings;
    settings.damping.cableChordNsPerM = 0.0;
    settings.damping.angularNmsPerRad = 0.0;
    settings.wind.meanSpeedMPerS = 0.0;
    settings.wind.dragCoefficient = 0.0;
    return settings;
}

/// Displacement of the cabin from a reference placement: translation and rotation vector.
inline Vec6 displacement(const Plant& plant, const Vec3& restPositionM, const Mat3& restRotation) {
    Vec6 d;
    d << plant.cabinPositionM() - restPositionM,
        rotationVector(plant.cabinRotation() * restRotation.transpose());
    return d;
}

}  // namespace m3::sim::test
