#include "core/preadjust/PreadjustProfile.hpp"

#include <cmath>

namespace m3 {
namespace {

TrapezoidPart planPart(const Vec3& from, const Vec3& to, double durationS, double lambda,
                       PreadjustShape shape) {
    TrapezoidPart part;
    const Vec3 delta = to - from;
    part.distance = delta.norm();
    part.minSpeed = part.distance / durationS;                                    // eq. (6)
    part.maxSpeed = 2.0 * part.distance / durationS;                              // eq. (7)
    part.cruiseSpeed = part.minSpeed + lambda * (part.maxSpeed - part.minSpeed);  // eq. (8)
    if (part.distance > 0.0) {
        part.accelTimeS = durationS - part.distance / part.cruiseSpeed;  // eqs. (9), (10)
        part.direction = delta / part.distance;
        const double a0 = part.cruiseSpeed / part.accelTimeS;
        part.acceleration = a0 * part.direction;
        if (shape == PreadjustShape::SCurve) {
            part.peakAcceleration = 2.0 * a0;
            part.jerk = 4.0 * part.cruiseSpeed / (part.accelTimeS * part.accelTimeS);
        } else {
            part.peakAcceleration = a0;
        }
    } else {
        // No motion: keep the timing of the D > 0 profile (its limit), zero speed.
        part.accelTimeS = durationS * lambda / (1.0 + lambda);
    }
    return part;
}

/// Distance travelled along the part at time t (0 <= t <= t_f), its speed and acceleration.
struct Progress {
    double distance;
    double speed;
    double acceleration;
};

/// The acceleration phase alone, 0 <= t <= t_at, starting at rest.
Progress accelerationPhase(const TrapezoidPart& part, PreadjustShape shape, double t) {
    const double ta = part.accelTimeS;
    const double vm = part.cruiseSpeed;
    if (shape == PreadjustShape::Trapezoid) {
        const double a = vm / ta;
        return {0.5 * a * t * t, a * t, a};
    }
    const double j = part.jerk;
    if (t <= 0.5 * ta) return {j * t * t * t / 6.0, 0.5 * j * t * t, j * t};
    const double u = ta - t;  // mirror image about t_at / 2
    return {0.5 * vm * ta - (vm * u - j * u * u * u / 6.0), vm - 0.5 * j * u * u, j * u};
}

Progress progressAt(const TrapezoidPart& part, PreadjustShape shape, double durationS, double t) {
    if (part.distance == 0.0 || t <= 0.0) return {0.0, 0.0, 0.0};
    if (t >= durationS) return {part.distance, 0.0, 0.0};
    const double ta = part.accelTimeS;
    if (t < ta) return accelerationPhase(part, shape, t);
    const double remaining = durationS - t;
    if (remaining < ta) {
        const Progress mirror = accelerationPhase(part, shape, remaining);
        return {part.distance - mirror.distance, mirror.speed, -mirror.acceleration};
    }
    return {0.5 * part.cruiseSpeed * ta + part.cruiseSpeed * (t - ta), part.cruiseSpeed, 0.0};
}

}  // namespace

const char* toString(PreadjustStatus status) {
    switch (status) {
        case PreadjustStatus::Ok:
            return "ok";
        case PreadjustStatus::NonFiniteInput:
            return "a start or end value is not finite";
        case PreadjustStatus::InvalidDuration:
            return "the duration must be positive and finite";
        case PreadjustStatus::InvalidLambda:
            return "lambda1 and lambda2 must lie in (0, 1)";
    }
    return "unknown";
}

PreadjustStatus PreadjustProfile::validate(const PreadjustInput& input) {
    if (!input.from.allFinite() || !input.to.allFinite()) return PreadjustStatus::NonFiniteInput;
    if (!(std::isfinite(input.durationS) && input.durationS > 0.0))
        return PreadjustStatus::InvalidDuration;
    const auto open01 = [](double v) { return v > 0.0 && v < 1.0; };  // false for NaN
    if (!open01(input.lambdaTranslation) || !open01(input.lambdaRotation))
        return PreadjustStatus::InvalidLambda;
    return PreadjustStatus::Ok;
}

PreadjustStatus PreadjustProfile::plan(const PreadjustInput& input) {
    const PreadjustStatus status = validate(input);
    if (status != PreadjustStatus::Ok) return status;
    input_ = input;
    translation_ = planPart(input.from.head<3>(), input.to.head<3>(), input.durationS,
                            input.lambdaTranslation, input.shape);
    rotation_ = planPart(input.from.tail<3>(), input.to.tail<3>(), input.durationS,
                         input.lambdaRotation, input.shape);
    planned_ = true;
    return status;
}

Vec6 PreadjustProfile::sample(double timeS) const {
    if (!planned_) return Vec6::Zero();
    if (timeS >= input_.durationS) return input_.to;  // exactly, not up to rounding
    const Progress p = progressAt(translation_, input_.shape, input_.durationS, timeS);
    const Progress r = progressAt(rotation_, input_.shape, input_.durationS, timeS);
    Vec6 pose;
    pose << input_.from.head<3>() + p.distance * translation_.direction,
        input_.from.tail<3>() + r.distance * rotation_.direction;
    return pose;
}

Vec6 PreadjustProfile::velocity(double timeS) const {
    Vec6 v = Vec6::Zero();
    if (!planned_) return v;
    v << progressAt(translation_, input_.shape, input_.durationS, timeS).speed *
             translation_.direction,
        progressAt(rotation_, input_.shape, input_.durationS, timeS).speed * rotation_.direction;
    return v;
}

Vec6 PreadjustProfile::acceleration(double timeS) const {
    Vec6 a = Vec6::Zero();
    if (!planned_) return a;
    a << progressAt(translation_, input_.shape, input_.durationS, timeS).acceleration *
             translation_.direction,
        progressAt(rotation_, input_.shape, input_.durationS, timeS).acceleration *
            rotation_.direction;
    return a;
}

}  // namespace m3
