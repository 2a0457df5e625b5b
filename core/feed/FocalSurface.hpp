#pragma once
// The focal surface (DESIGN §3.6): a sphere of radius R - F about the reflector's centre C.
#include "core/config/Config.hpp"

namespace m3 {

/// Unit vector towards a source at zenith angle Z and azimuth A (from global X towards Y):
/// u = (sin Z cos A, sin Z sin A, cos Z).
Vec3 sourceDirection(double zenithRad, double azimuthRad);

/// Feed position for a source at (Z, A): p = C - (R - F) u. The feed axis there is u.
Vec3 focalPoint(const ReflectorConfig& reflector, double zenithRad, double azimuthRad);

}  // namespace m3
