#include "core/trajectory/FeedTimeLaw.hpp"

#include <algorithm>
#include <cmath>

namespace m3 {

FeedTimeLaw::FeedTimeLaw(double nominalDurationS, double rampS)
    : nominalS_(std::max(0.0, nominalDurationS)),
      rampS_(rampS > 0.0 ? std::min(rampS, nominalS_) : 0.0) {}

double FeedTimeLaw::rampNominal(double motionS) const {
    // Integral of 3 w^2 - 2 w^3 over the ramp: rampS (w^3 - w^4 / 2).
    const double w = motionS / rampS_;
    return rampS_ * w * w * w * (1.0 - 0.5 * w);
}

double FeedTimeLaw::rampMotion(double nominalS) const {
    // Inverse of rampNominal on [0, rampS / 2]: g(w) = w^3 - w^4 / 2 is increasing and convex
    // on [0, 1], so Newton converges from any start in it; the cube root (g(w) <= w^3) is close.
    const double target = std::clamp(nominalS / rampS_, 0.0, 0.5);
    if (target == 0.0) return 0.0;
    double w = std::min(1.0, std::cbrt(target));
    for (int i = 0; i < 30; ++i) {
        const double g = w * w * w * (1.0 - 0.5 * w) - target;
        const double slope = w * w * (3.0 - 2.0 * w);
        if (!(slope > 0.0)) break;
        const double next = std::clamp(w - g / slope, 0.0, 1.0);
        if (std::abs(next - w) < 1e-15) {
            w = next;
            break;
        }
        w = next;
    }
    return w * rampS_;
}

double FeedTimeLaw::nominalAt(double motionS) const {
    if (!(motionS > 0.0)) return 0.0;  // NaN and negative: the start
    if (rampS_ == 0.0) return std::min(motionS, nominalS_);
    const double total = motionDurationS();
    if (motionS >= total) return nominalS_;
    if (motionS < rampS_) return rampNominal(motionS);
    if (motionS > total - rampS_) return nominalS_ - rampNominal(total - motionS);
    return motionS - 0.5 * rampS_;
}

double FeedTimeLaw::motionAt(double nominalS) const {
    if (!(nominalS > 0.0)) return 0.0;
    if (rampS_ == 0.0) return std::min(nominalS, nominalS_);
    if (nominalS >= nominalS_) return motionDurationS();
    const double half = 0.5 * rampS_;
    if (nominalS < half) return rampMotion(nominalS);
    if (nominalS > nominalS_ - half) return motionDurationS() - rampMotion(nominalS_ - nominalS);
    return nominalS + half;
}

double FeedTimeLaw::rateAt(double motionS) const {
    const double total = motionDurationS();
    if (!(motionS >= 0.0) || motionS > total) return 0.0;
    if (rampS_ == 0.0) return 1.0;
    const double fromEnd = std::min(motionS, total - motionS);
    if (fromEnd >= rampS_) return 1.0;
    const double w = fromEnd / rampS_;
    return w * w * (3.0 - 2.0 * w);
}

bool FeedTimeLaw::atCruise(double fromMotionS, double toMotionS) const {
    if (rampS_ == 0.0) return true;
    return fromMotionS >= rampS_ && toMotionS <= motionDurationS() - rampS_;
}

}  // namespace m3
