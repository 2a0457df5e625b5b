#pragma once
// A point-to-point move of the six legs (the positioning move to the home pose after homing):
// every leg on one minimum-jerk time law s(u) = 10 u^3 - 15 u^4 + 6 u^5, so the move starts and
// ends with zero speed and zero acceleration. A move at constant speed that starts and stops
// at once hands the cabin an impulse of (moving mass x speed) at each end, which rings its
// lightly damped modes for seconds (about 1 mm of feed error at the start of the paper's line
// with the 20 mm/s move this replaces). Allocation-free.
#include "core/geometry/Pose.hpp"

namespace m3 {

class PositioningMove {
  public:
    /// The duration follows from the largest leg travel: peak speed 1.875 D / T and peak
    /// acceleration 5.774 D / T^2 within the limits given (both > 0).
    void plan(const Vec6& fromM, const Vec6& toM, double maxSpeedMPerS, double maxAccelMPerS2,
              double startS);
    void clear() { active_ = false; }
    bool active() const { return active_; }
    const Vec6& target() const { return toM_; }
    double durationS() const { return durationS_; }
    bool finished(double nowS) const { return nowS >= startS_ + durationS_; }
    /// Leg lengths at nowS (from before the start, the target after the end).
    Vec6 sample(double nowS) const;

  private:
    Vec6 fromM_ = Vec6::Zero();
    Vec6 toM_ = Vec6::Zero();
    double startS_ = 0.0;
    double durationS_ = 0.0;
    bool active_ = false;
};

}  // namespace m3
