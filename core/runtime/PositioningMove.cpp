#include "core/runtime/PositioningMove.hpp"

#include <algorithm>
#include <cmath>

namespace m3 {

namespace {
// Peak speed and acceleration of the quintic over unit distance and unit time.
constexpr double kPeakSpeed = 1.875;              // s'(1/2)
constexpr double kPeakAccel = 5.773502691896258;  // s''(1/2 - sqrt(3)/6) = 10 / sqrt(3)
}  // namespace

void PositioningMove::plan(const Vec6& fromM, const Vec6& toM, double maxSpeedMPerS,
                           double maxAccelMPerS2, double startS) {
    fromM_ = fromM;
    toM_ = toM;
    startS_ = startS;
    const double distance = (toM - fromM).cwiseAbs().maxCoeff();
    const double bySpeed = maxSpeedMPerS > 0.0 ? kPeakSpeed * distance / maxSpeedMPerS : 0.0;
    const double byAccel =
        maxAccelMPerS2 > 0.0 ? std::sqrt(kPeakAccel * distance / maxAccelMPerS2) : 0.0;
    durationS_ = std::max({bySpeed, byAccel, 1e-3});
    active_ = std::isfinite(durationS_) && fromM.allFinite() && toM.allFinite();
}

Vec6 PositioningMove::sample(double nowS) const {
    const double u = std::clamp((nowS - startS_) / durationS_, 0.0, 1.0);
    const double s = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    return fromM_ + s * (toM_ - fromM_);
}

}  // namespace m3
