#pragma once
// Feed orientation, eqs. (3)-(4) read as in DESIGN §3.5, and the platform pose in the local
// frame, DESIGN §3.8. The focal surface and the cabin target are declared beside them.
#include "core/feed/CabinTarget.hpp"
#include "core/feed/FocalSurface.hpp"
#include "core/geometry/Pose.hpp"

namespace m3 {

/// Feed frame in the global frame, columns (x, y, z):
/// z = normalise(O' - p) (towards the reflector's centre, hence the source), x = normalise(Y2 x z)
/// with Y2 the cabin's y axis (column 1 of `cabinRotation`), y = z x x. Equals the paper's
/// literal x = Y2 x Z2 when z equals the cabin axis Z2, and stays orthonormal otherwise.
/// Undefined (returns NaN) when p = O' or z is parallel to Y2.
Mat3 feedRotation(const Mat3& cabinRotation, const Vec3& feedPositionM,
                  const Vec3& reflectorCentreM);

/// Platform pose in the local (Stewart base) frame: T_L = (T_cabin T_base)^-1 T_feed, as
/// (x, y, z, psi, phi, theta) in m and rad. `baseInCabin` is the base frame in the cabin frame,
/// `feedPose` the desired feed (platform) frame in the global frame.
Vec6 platformPoseLocal(const Transform& cabinPose, const Transform& baseInCabin,
                       const Transform& feedPose);

}  // namespace m3
