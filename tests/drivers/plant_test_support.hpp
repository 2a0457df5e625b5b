#pragma once
// Shared by the plant's tests: the 50 m model's configuration and a planned start pose with the
// nominal model's cable lengths for it (what the controller would command).
#include <string>

#include "core/config/ConfigLoader.hpp"
#include "core/feed/CabinTarget.hpp"
#include "core/feed/FocalSurface.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "core/trajectory/CabinStart.hpp"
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
    const CabinStart planned =
        planCabinStart(config, FeedTarget{feed, (config.reflector.centreM - feed).normalized()});
    PlannedStart start;
    start.cabinPose = planned.cabinPose;
    start.lengthsM = planned.lengthsM;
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
