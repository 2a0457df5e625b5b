#include "core/workspace/ReferencePaths.hpp"

#include <algorithm>
#include <cmath>

namespace m3 {

FeedTarget feedTargetAt(const ReflectorConfig& reflector, const Vec3& positionM) {
    return {positionM, (reflector.centreM - positionM).normalized()};
}

Vec3 zenithFocalPoint(const ReflectorConfig& reflector) {
    return reflector.centreM - reflector.focalRadiusM() * Vec3::UnitZ();
}

std::vector<FeedTarget> sampleArc(const ReflectorConfig& reflector, const ArcPath& arc,
                                  double spacingM) {
    const Vec3 centre = zenithFocalPoint(reflector);
    const double sweepRad = degToRad(arc.endAzimuthDeg - arc.startAzimuthDeg);
    const double lengthM = std::abs(sweepRad) * arc.radiusM;
    const int steps = std::max(1, static_cast<int>(std::ceil(lengthM / spacingM - 1e-9)));
    std::vector<FeedTarget> points;
    points.reserve(static_cast<std::size_t>(steps) + 1);
    for (int k = 0; k <= steps; ++k) {
        const double azimuth = degToRad(arc.startAzimuthDeg) + sweepRad * k / steps;
        const Vec3 p = centre + arc.radiusM * Vec3(std::cos(azimuth), std::sin(azimuth), 0.0);
        points.push_back(feedTargetAt(reflector, p));
    }
    return points;
}

std::vector<FeedTarget> sampleLine(const ReflectorConfig& reflector, const LinePath& line,
                                   double spacingM) {
    const Vec3 start = zenithFocalPoint(reflector);
    const int steps = std::max(1, static_cast<int>(std::ceil(line.lengthM / spacingM - 1e-9)));
    std::vector<FeedTarget> points;
    points.reserve(static_cast<std::size_t>(steps) + 1);
    for (int k = 0; k <= steps; ++k)
        points.push_back(feedTargetAt(
            reflector, start + line.direction.normalized() * (line.lengthM * k / steps)));
    return points;
}

std::vector<FocalGridPoint> focalSurfaceGrid(const ReflectorConfig& reflector, double zenithStepDeg,
                                             double azimuthStepDeg) {
    std::vector<FocalGridPoint> grid;
    const int rings =
        std::max(1, static_cast<int>(std::ceil(reflector.maxZenithDeg / zenithStepDeg - 1e-9)));
    const int perRing = std::max(1, static_cast<int>(std::round(360.0 / azimuthStepDeg)));
    for (int ring = 0; ring <= rings; ++ring) {
        const double zenithDeg = reflector.maxZenithDeg * ring / rings;
        const int count = ring == 0 ? 1 : perRing;
        for (int k = 0; k < count; ++k) {
            const double azimuthDeg = 360.0 * k / perRing;
            const double z = degToRad(zenithDeg);
            const double a = degToRad(azimuthDeg);
            const Vec3 u(std::sin(z) * std::cos(a), std::sin(z) * std::sin(a), std::cos(z));
            const Vec3 p = reflector.centreM - reflector.focalRadiusM() * u;
            grid.push_back({feedTargetAt(reflector, p), zenithDeg, azimuthDeg});
        }
    }
    return grid;
}

}  // namespace m3
