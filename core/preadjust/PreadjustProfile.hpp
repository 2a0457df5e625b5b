#pragma once
// Preadjustment of the micro manipulator — the paper's eqs. (6)-(10), DESIGN §3.9.
// Trapezoidal speed profiles in translation and in rotation that start and end at rest and
// finish together at t_f. The six-vectors are (P, R): translation and orientation (the paper
// interpolates the orientation angles as a 3-vector), in the caller's units (e.g. mm and deg);
// the outputs are in those units per second.
//
//   D = |P1 - P0|,  V1 = D / t_f,  V2 = 2 D / t_f,  Vm = V1 + lambda1 (V2 - V1),
//   t_at = t_f - D / Vm,  a0 = (Vm / t_at) (P1 - P0) / D,
// and the same for rotation with Omega1, Omega2, Omegam, lambda2, t_ar, eps0.
// Substituting, t_at = t_f lambda1 / (1 + lambda1), so lambda1 in (0, 1) keeps t_at in
// (0, t_f / 2): accelerate for t_at, cruise at Vm, decelerate for t_at. lambda -> 1 is the
// triangle profile (peak V2), lambda -> 0 constant speed V1 with infinite acceleration.
// D = 0 (no motion in that part) gives zero speeds and accelerations, t_at as for D > 0.
//
// Optional jerk-limited shape (PreadjustShape::SCurve), beside the paper's, not replacing it:
// each acceleration phase becomes a triangular acceleration pulse (jerk +j for t_at/2, then
// -j), so the speed rises along an S from 0 to Vm over the same t_at. Its mean speed over the
// phase is still Vm/2, so eqs. (6)-(9) and all timings are unchanged; the acceleration is
// continuous, peaking at 2 a0 (at t_at/2), with jerk j = 4 Vm / t_at^2.
#include "core/geometry/Pose.hpp"

namespace m3 {

enum class PreadjustShape { Trapezoid, SCurve };

struct PreadjustInput {
    Vec6 from = Vec6::Zero();        ///< L X0 = (P0, R0)
    Vec6 to = Vec6::Zero();          ///< L X1 = (P1, R1)
    double durationS = 0.0;          ///< t_f > 0
    double lambdaTranslation = 0.5;  ///< lambda1 in (0, 1)
    double lambdaRotation = 0.5;     ///< lambda2 in (0, 1)
    PreadjustShape shape = PreadjustShape::Trapezoid;
};

enum class PreadjustStatus { Ok, NonFiniteInput, InvalidDuration, InvalidLambda };

const char* toString(PreadjustStatus status);

/// One trapezoid (translation or rotation) in the paper's notation.
struct TrapezoidPart {
    double distance = 0.0;             ///< D (or the rotation's |R1 - R0|)
    double minSpeed = 0.0;             ///< V1 (Omega1)
    double maxSpeed = 0.0;             ///< V2 (Omega2)
    double cruiseSpeed = 0.0;          ///< Vm (Omegam)
    double accelTimeS = 0.0;           ///< t_at (t_ar)
    Vec3 acceleration = Vec3::Zero();  ///< a0 (eps0), vector along (P1 - P0)
    double peakAcceleration = 0.0;     ///< |a0| (trapezoid) or 2 |a0| (S-curve)
    double jerk = 0.0;                 ///< S-curve only: 4 Vm / t_at^2 (0 for the trapezoid)
    Vec3 direction = Vec3::Zero();     ///< unit (P1 - P0) / D, zero when D = 0
};

class PreadjustProfile {
  public:
    /// Validates and plans. On any status but Ok nothing changes: the previous plan, if any,
    /// stays in effect (an unplanned profile samples as zero).
    PreadjustStatus plan(const PreadjustInput& input);

    static PreadjustStatus validate(const PreadjustInput& input);

    bool planned() const { return planned_; }
    const PreadjustInput& input() const { return input_; }
    const TrapezoidPart& translation() const { return translation_; }
    const TrapezoidPart& rotation() const { return rotation_; }

    /// Position at time t (clamped to [0, t_f]: `from` before, exactly `to` after).
    Vec6 sample(double timeS) const;
    /// Velocity at time t (zero outside (0, t_f)).
    Vec6 velocity(double timeS) const;
    /// Acceleration at time t (trapezoid: piecewise constant +a0, 0, -a0).
    Vec6 acceleration(double timeS) const;

  private:
    PreadjustInput input_{};
    TrapezoidPart translation_{};
    TrapezoidPart rotation_{};
    bool planned_ = false;
};

}  // namespace m3
