#include "core/feed/FocalSurface.hpp"

#include <cmath>

namespace m3 {

Vec3 sourceDirection(double zenithRad, double azimuthRad) {
    const double s = std::sin(zenithRad);
    return {s * std::cos(azimuthRad), s * std::sin(azimuthRad), std::cos(zenithRad)};
}

Vec3 focalPoint(const ReflectorConfig& reflector, double zenithRad, double azimuthRad) {
    return reflector.centreM - reflector.focalRadiusM() * sourceDirection(zenithRad, azimuthRad);
}

}  // namespace m3
