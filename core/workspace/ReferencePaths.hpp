#pragma once
// The feed paths the workspace must cover and the paper's test paths, placed as DESIGN §3.6
// reads them: the arc is a horizontal circle of 4 m radius about the focal axis at the height
// of the zenith focal point, azimuth -45..+45 deg from global X; the line runs 1.5 m from the
// zenith focal point along +X. The feed axis follows eq. (3): it points at the reflector centre.
#include <vector>

#include "core/config/Config.hpp"

namespace m3 {

struct FeedTarget {
    Vec3 positionM = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();  ///< unit vector from the feed towards O' (towards the source)
};

/// Feed target at a point, axis by eq. (3).
FeedTarget feedTargetAt(const ReflectorConfig& reflector, const Vec3& positionM);

/// Zenith focal point: O' - (R - F) e_z.
Vec3 zenithFocalPoint(const ReflectorConfig& reflector);

struct ArcPath {
    double radiusM = 4.0;
    double startAzimuthDeg = -45.0;
    double endAzimuthDeg = 45.0;
};
struct LinePath {
    double lengthM = 1.5;
    Vec3 direction = Vec3::UnitX();
};

/// Points along the path every `spacingM` of path length, both ends included.
std::vector<FeedTarget> sampleArc(const ReflectorConfig& reflector, const ArcPath& arc,
                                  double spacingM);
std::vector<FeedTarget> sampleLine(const ReflectorConfig& reflector, const LinePath& line,
                                   double spacingM);

/// Focal-surface grid: zenith 0..maxZenith in `zenithStepDeg` (the last ring exactly at the
/// limit), each ring at azimuths every `azimuthStepDeg` (the zenith point once).
struct FocalGridPoint {
    FeedTarget target;
    double zenithDeg = 0.0;
    double azimuthDeg = 0.0;
};
std::vector<FocalGridPoint> focalSurfaceGrid(const ReflectorConfig& reflector, double zenithStepDeg,
                                             double azimuthStepDeg);

}  // namespace m3
