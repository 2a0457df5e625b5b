#pragma once
// How the feed's progress along its path runs against time: a smooth start and stop around
// the nominal speed. The paper starts and stops at full speed; a velocity step of the winches
// and of the platform kicks the cabin's lightly damped modes (3.5-13 Hz on the 50 m model) by
// about v / omega, which the compensation deliberately leaves alone (Controller.cpp). Over
// `rampS` of motion the speed follows the S-curve v = v_nominal (3 w^2 - 2 w^3), w = t / rampS:
// acceleration continuous and zero at both ends, so the ramp excites a mode at omega only
// through its jerk steps, by about 6 v / (rampS^2 omega^3) (micrometres for a 2 s ramp).
//
// Times: "nominal" is path length over the nominal speed (what the via points are laid out
// in); "motion" is the time the feed spends moving (judge-and-wait holds it while waiting).
// The ramps take rampS of motion each and cover rampS / 2 of nominal time each, so the whole
// path takes nominal + rampS of motion. A path shorter than two ramps gets ramps of its own
// nominal duration. Allocation-free; all functions clamp to the path.
namespace m3 {

class FeedTimeLaw {
  public:
    FeedTimeLaw() = default;  ///< no ramps: motion time is nominal time
    /// rampS <= 0 (or a nominal duration of 0): no ramps. Both are taken finite (checked by the
    /// via-point plan).
    FeedTimeLaw(double nominalDurationS, double rampS);

    double nominalDurationS() const { return nominalS_; }
    double rampS() const { return rampS_; }
    double motionDurationS() const { return nominalS_ + rampS_; }

    double nominalAt(double motionS) const;
    double motionAt(double nominalS) const;
    /// d nominal / d motion: the feed's speed as a fraction of the nominal, 0 .. 1.
    double rateAt(double motionS) const;
    /// True when the speed is the nominal one throughout [fromS, toS] of motion time.
    bool atCruise(double fromMotionS, double toMotionS) const;

  private:
    /// Nominal time covered in the first `motionS` of a ramp (0 <= motionS <= rampS).
    double rampNominal(double motionS) const;
    double rampMotion(double nominalS) const;

    double nominalS_ = 0.0;
    double rampS_ = 0.0;
};

}  // namespace m3
