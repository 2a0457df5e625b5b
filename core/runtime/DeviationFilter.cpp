#include "core/runtime/DeviationFilter.hpp"

#include <cmath>
#include <complex>

// Why a low-pass, and where its corner goes.
// The platform's moving mass m (the feed platform and the legs' moving halves) rides on the
// cabin. Compensating the cabin's motion x_c through a transfer H moves it by -H x_c relative
// to the cabin, so its absolute motion is (1 - H) x_c and the cabin feels the reaction
// -m s^2 (1 - H) x_c: against the uncompensated machine, a change of m s^2 H x_c. With
// H(j w) = a + j b that is -m w^2 a x_c (a stiffness: the mass the cabin no longer carries)
// and -j m w^2 b x_c, a damping force c (j w x_c) with c = m w b: a compensation that lags
// (b < 0) takes damping away from every cabin mode it acts on, one that leads adds it.
//  - Full compensation at the estimator's bandwidth (H -> 1 slowly, H ~ 3 w_b / s fast, with
//    the legs' servo lag and the tracker's latency on top) lags by tenths of a radian at the
//    50 m model's cabin modes (1.1 to 12.7 Hz): c of several hundred N s/m against modal
//    damping of tens. Measured on the simulated 50 m model with no deviation filter: the
//    cabin and legs ring up at 6.7 Hz within 0.8 s of the compensation's start, at estimator
//    bandwidths from 5 to 50 Hz and prediction leads from 3 to 9 ms.
//  - This low-pass: H = w^2 / (s + w)^2 lags most at its corner (H = -j / 2 there, c = -m w / 2)
//    and rolls off as (w / s)^2 above it (b ~ -2 (w / s)^3: little damping taken from modes
//    well above the corner). Below the corner H ~ 1 - 2 s / w: the compensation leaves
//    2 f / f_c of a motion at frequency f on the feed.
// So the corner is a trade: below it the feed keeps 2 f / f_c of the cabin's motion, above it
// the compensation leaves the cabin's vibration on the feed, and near it the cabin's modes
// lose m w_c / 2 of damping. The corner belongs below the cabin's lowest lightly damped mode
// and where m w_c / 2 stays below that mode's damping: on the 50 m model (m about 19 kg, modal
// damping of tens of N s/m, lowest mode 1.1 Hz) 0.5 Hz (c = -30 N s/m at the corner, -17 at
// 1.1 Hz); on full-scale FAST (modes 0.12 to 0.2 Hz) it must sit well above them, where the
// legs' bandwidth is still far away.
namespace m3 {

const Vec6& DeviationFilter::update(const Vec6& measured, double dtS) {
    if (!seeded_ || !measured.allFinite() || !(cornerHz_ > 0.0)) {
        value_ = measured;
        output_ = measured;
        rate_.setZero();
        seeded_ = measured.allFinite();
        return output_;
    }
    const double w = 2.0 * kPi * cornerHz_;
    if (dtS > 0.0) {
        // Semi-implicit Euler of x'' = w^2 (u - x) - 2 w x' (stable for w dt < 2).
        rate_ += dtS * (w * w * (measured - value_) - 2.0 * w * rate_);
        value_ += dtS * rate_;
    }
    output_ = value_;
    if (kind_ == DeviationFilterKind::RampFollowing) output_ += (2.0 / w) * rate_;
    return output_;
}

namespace {
std::complex<double> response(double frequencyHz, double cornerHz, DeviationFilterKind kind) {
    if (!(cornerHz > 0.0)) return {1.0, 0.0};
    const std::complex<double> s(0.0, frequencyHz / cornerHz);
    const std::complex<double> numerator =
        kind == DeviationFilterKind::RampFollowing ? 1.0 + 2.0 * s : std::complex<double>(1.0);
    return numerator / ((s + 1.0) * (s + 1.0));
}
}  // namespace

double DeviationFilter::gain(double frequencyHz, double cornerHz, DeviationFilterKind kind) {
    return std::abs(response(frequencyHz, cornerHz, kind));
}

double DeviationFilter::phaseRad(double frequencyHz, double cornerHz, DeviationFilterKind kind) {
    return std::arg(response(frequencyHz, cornerHz, kind));
}

double DeviationFilter::reactionDampingNsPerM(double movingMassKg, double frequencyHz,
                                              double cornerHz, DeviationFilterKind kind) {
    return movingMassKg * 2.0 * kPi * frequencyHz * response(frequencyHz, cornerHz, kind).imag();
}

}  // namespace m3
