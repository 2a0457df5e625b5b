#include "core/trajectory/ArcFeedPath.hpp"

#include <cmath>
#include <stdexcept>

namespace m3 {

ArcFeedPath::ArcFeedPath(const ReflectorConfig& reflector, const ArcPath& arc)
    : reflector_(reflector),
      arc_(arc),
      centreM_(zenithFocalPoint(reflector)),
      startRad_(degToRad(arc.startAzimuthDeg)),
      sweepRad_(degToRad(arc.endAzimuthDeg - arc.startAzimuthDeg)),
      lengthM_(std::abs(sweepRad_) * arc.radiusM) {
    if (!std::isfinite(arc.radiusM) || !(arc.radiusM > 0.0))
        throw std::invalid_argument("arc: radius_m must be a finite number > 0");
    if (!std::isfinite(sweepRad_) || sweepRad_ == 0.0)
        throw std::invalid_argument("arc: start and end azimuth must be finite and differ");
}

double ArcFeedPath::azimuthRadAt(double sM) const {
    const double s = clampS(sM, lengthM_);
    return startRad_ + std::copysign(s / arc_.radiusM, sweepRad_);
}

FeedPathPoint ArcFeedPath::at(double sM) const {
    const double s = clampS(sM, lengthM_);
    const double azimuth = azimuthRadAt(s);
    const Vec3 p = centreM_ + arc_.radiusM * Vec3(std::cos(azimuth), std::sin(azimuth), 0.0);
    const FeedTarget target = feedTargetAt(reflector_, p);
    return {target.positionM, target.axis, s};
}

}  // namespace m3
