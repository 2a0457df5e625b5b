#include "core/feed/CabinTarget.hpp"

#include <algorithm>
#include <cmath>

namespace m3 {

Vec3 cabinAxisForFeed(const Vec3& feedAxis, double cabinTiltFraction) {
    const Vec3 axis = feedAxis.normalized();
    const double horizontal = axis.head<2>().norm();
    const double tilt = std::atan2(horizontal, axis.z());
    if (horizontal == 0.0) return Vec3::UnitZ() * (axis.z() >= 0.0 ? 1.0 : -1.0);
    const double cabinTilt = cabinTiltFraction * tilt;
    const double s = std::sin(cabinTilt) / horizontal;
    return {s * axis.x(), s * axis.y(), std::cos(cabinTilt)};
}

CabinTarget cabinTargetFromFeed(const Vec3& feedPositionM, const Vec3& feedAxis,
                                const StewartConfig& stewart, double cabinTiltFraction) {
    const Vec3 z2 = cabinAxisForFeed(feedAxis, cabinTiltFraction);
    CabinTarget target;
    target.phiRad = std::asin(std::clamp(z2.x(), -1.0, 1.0));
    target.psiRad = std::atan2(-z2.y(), z2.z());
    const Vec3 homePointInCabin = stewart.baseOriginInCabinM + stewart.homePose.head<3>();
    target.positionM =
        feedPositionM - rotationXYZ(target.psiRad, target.phiRad, 0.0) * homePointInCabin;
    return target;
}

}  // namespace m3
