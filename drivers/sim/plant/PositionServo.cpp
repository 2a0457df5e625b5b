#include "drivers/sim/plant/PositionServo.hpp"

#include <algorithm>
#include <cmath>

namespace m3::sim {

namespace {

using Mat2 = std::array<double, 4>;

Mat2 multiply(const Mat2& a, const Mat2& b) {
    return {a[0] * b[0] + a[1] * b[2], a[0] * b[1] + a[1] * b[3], a[2] * b[0] + a[3] * b[2],
            a[2] * b[1] + a[3] * b[3]};
}

/// exp(A t) of A = [0 1; -wn^2 -2 zeta wn] by scaling and squaring with a Taylor series.
Mat2 transition(double wn, double zeta, double t) {
    const Mat2 a{0.0, 1.0, -wn * wn, -2.0 * zeta * wn};
    const double norm = (wn * wn + 2.0 * zeta * wn + 1.0) * t;
    int squarings = 0;
    double scaled = t;
    while (norm * scaled / t > 0.25 && squarings < 60) {
        scaled *= 0.5;
        ++squarings;
    }
    Mat2 term{1.0, 0.0, 0.0, 1.0};
    Mat2 sum = term;
    for (int k = 1; k <= 20; ++k) {
        term = multiply(term, a);
        const double f = scaled / k;
        for (double& x : term) x *= f;
        for (int i = 0; i < 4; ++i) sum[i] += term[i];
    }
    for (int s = 0; s < squarings; ++s) sum = multiply(sum, sum);
    return sum;
}

}  // namespace

PositionServo::PositionServo(double naturalFrequencyHz, double dampingRatio, double stepS,
                             double extrapolationS)
    : wn_(2.0 * 3.14159265358979323846 * naturalFrequencyHz),
      zeta_(dampingRatio),
      dt_(stepS),
      extrapolationS_(extrapolationS),
      phi_(transition(wn_, zeta_, stepS)) {}

void PositionServo::reset(double position, double timeS) {
    x_ = position;
    v_ = 0.0;
    a_ = 0.0;
    refPosition_ = position;
    refRate_ = 0.0;
    refTimeS_ = timeS;
    saturated_ = false;
}

void PositionServo::setReference(double position, double rate, double timeS) {
    refPosition_ = position;
    refRate_ = rate;
    refTimeS_ = timeS;
}

double PositionServo::referenceAt(double timeS) const {
    const double elapsed = std::clamp(timeS - refTimeS_, 0.0, extrapolationS_);
    return refPosition_ + refRate_ * elapsed;
}

double PositionServo::referenceRateAt(double timeS) const {
    const double elapsed = timeS - refTimeS_;
    return elapsed < extrapolationS_ ? refRate_ : 0.0;
}

void PositionServo::step(double timeS, double accelMin, double accelMax, double maxSpeed) {
    // The reference ramp over this step, as seen at its start (a stop of the extrapolation
    // inside the step takes effect at the next step).
    const double rate = referenceRateAt(timeS);
    const double reference = referenceAt(timeS);
    const double e = reference - x_;
    const double eDot = rate - v_;
    const double command = wn_ * wn_ * e + 2.0 * zeta_ * wn_ * eDot;
    // Linear range: the exact solution, provided its end state is within the limits too.
    if (command >= accelMin && command <= accelMax) {
        const double eEnd = phi_[0] * e + phi_[1] * eDot;
        const double eDotEnd = phi_[2] * e + phi_[3] * eDot;
        const double refEnd = reference + rate * dt_;
        const double vEnd = rate - eDotEnd;
        const double commandEnd = wn_ * wn_ * eEnd + 2.0 * zeta_ * wn_ * eDotEnd;
        if (std::abs(vEnd) <= maxSpeed && commandEnd >= accelMin && commandEnd <= accelMax) {
            x_ = refEnd - eEnd;
            a_ = (vEnd - v_) / dt_;
            v_ = vEnd;
            saturated_ = false;
            return;
        }
    }
    saturated_ = true;
    const double accel = std::clamp(command, accelMin, accelMax);
    const double vEnd = std::clamp(v_ + accel * dt_, -maxSpeed, maxSpeed);
    x_ += 0.5 * (v_ + vEnd) * dt_;
    a_ = (vEnd - v_) / dt_;
    v_ = vEnd;
}

void PositionServo::hold() {
    v_ = 0.0;
    a_ = 0.0;
    saturated_ = false;
}

void PositionServo::stopAt(double position) {
    x_ = position;
    v_ = 0.0;
    a_ = 0.0;
}

}  // namespace m3::sim
