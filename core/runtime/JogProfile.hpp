#pragma once
// The time law of a jog along one axis (metres along it from where the jog began): an
// increment on the minimum-jerk law of PositioningMove (zero speed and acceleration at both
// ends); a continuous jog as a speed ramped at a bounded acceleration towards its set speed,
// braking in time to stop exactly at its soft limits, and ramping down to rest when stopped.
// No velocity step in either: the cabin's lightly damped modes would ring. Allocation-free.
namespace m3 {

class JogProfile {
  public:
    /// An increment of `distanceM` (signed) from rest at startS, peak speed and acceleration
    /// within the limits (both > 0).
    void startIncrement(double distanceM, double maxSpeedMPerS, double maxAccelMPerS2,
                        double startS);
    /// A continuous jog from rest at startS towards `direction` (+1/-1) at `speedMPerS`,
    /// never leaving [loM, hiM] (loM <= 0 <= hiM, travel from the start).
    void startContinuous(int direction, double speedMPerS, double accelMPerS2, double loM,
                         double hiM, double startS);
    /// Advances to timeS (not before the previous update).
    void update(double timeS);
    /// Ramps down to rest at the acceleration limit (an increment too, from its present speed).
    void stop();
    /// A continuous jog's new set speed (> 0), reached at the acceleration limit.
    void setSpeed(double speedMPerS) {
        if (active_ && !incremental_ && !stopping_ && speedMPerS > 0.0) speedMPerS_ = speedMPerS;
    }

    bool active() const { return active_; }
    bool stopping() const { return stopping_; }
    /// Rest reached at a soft limit (continuous).
    bool atLimit() const { return atLimit_; }
    double positionM() const { return positionM_; }
    double velocityMPerS() const { return velocityMPerS_; }
    /// The increment's duration (0 for a continuous jog).
    double durationS() const { return incremental_ ? durationS_ : 0.0; }
    void clear();

  private:
    bool active_ = false;
    bool incremental_ = false;
    bool stopping_ = false;
    bool atLimit_ = false;
    double startS_ = 0.0;
    double timeS_ = 0.0;
    double distanceM_ = 0.0;
    double durationS_ = 0.0;
    int direction_ = 1;
    double speedMPerS_ = 0.0;
    double accelMPerS2_ = 0.0;
    double loM_ = 0.0;
    double hiM_ = 0.0;
    double positionM_ = 0.0;
    double velocityMPerS_ = 0.0;
};

}  // namespace m3
