#pragma once
// A position servo loop as the drives of the machine run it: PD on the position error with
// feed-forward of the reference rate, so that in its linear range the error obeys
//   e'' + 2 zeta wn e' + wn^2 e = 0,   e = r - x, r(t) = r0 + r_rate (t - t0)
// (zero error while following a ramp), plus limits on speed and acceleration. The reference is
// a ramp from the last setReference call; it advances at its rate for at most
// `extrapolationS` and then holds.
//
// Integration: while the loop is linear (commanded acceleration within its bounds, speed
// within its limit) each step is the exact solution of the error equation over dt (a 2x2
// transition matrix computed once), so a step response matches the continuous second-order
// model for any step size. When a limit binds, the step is a semi-implicit Euler step with
// the acceleration clamped to [accelMin, accelMax] and the speed to +-maxSpeed.
// Used for the winches (motor angle, rad) and the legs (length, m). No allocation.
#include <array>

namespace m3::sim {

class PositionServo {
  public:
    PositionServo() = default;
    PositionServo(double naturalFrequencyHz, double dampingRatio, double stepS,
                  double extrapolationS);

    /// At rest at `position`, reference equal to it.
    void reset(double position, double timeS);
    void setReference(double position, double rate, double timeS);

    /// One step of the configured length from `timeS`, acceleration bounded to
    /// [accelMin, accelMax] (accelMin < 0 < accelMax unless a load exceeds the drive) and
    /// speed to +-maxSpeed.
    void step(double timeS, double accelMin, double accelMax, double maxSpeed);
    /// Braked: stays where it is (velocity and acceleration zero); the reference is kept.
    void hold();
    /// A hard stop at `position` (stroke end): velocity zero.
    void stopAt(double position);

    double position() const { return x_; }
    double velocity() const { return v_; }
    double acceleration() const { return a_; }
    /// Reference (position, rate) at `timeS`, after extrapolation limits.
    double referenceAt(double timeS) const;
    double referenceRateAt(double timeS) const;
    double naturalFrequencyRadPerS() const { return wn_; }
    double dampingRatio() const { return zeta_; }
    double stepS() const { return dt_; }
    bool saturatedLastStep() const { return saturated_; }

  private:
    double wn_ = 0.0;
    double zeta_ = 0.0;
    double dt_ = 0.0;
    double extrapolationS_ = 0.0;
    std::array<double, 4> phi_{};  ///< transition matrix of (e, e') over dt, row-major
    double x_ = 0.0;
    double v_ = 0.0;
    double a_ = 0.0;
    double refPosition_ = 0.0;
    double refRate_ = 0.0;
    double refTimeS_ = 0.0;
    bool saturated_ = false;
};

}  // namespace m3::sim
