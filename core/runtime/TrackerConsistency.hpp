#pragma once
// The tracker against the encoders (issue 8): with one tracker, the only independent view of
// the cabin is where the winch encoders and the statics put it. The winches follow the plan
// (their following error is supervised to supervision.winch_following_error_limit_m), so that
// cabin is the plan at the feed's progress, and the tracker's cabin minus it is the model's
// error (statics, rope stretch, calibration) plus wind. That deviation is large (the paper's
// cabin erred by 5 cm) but slow: it changes with the cabin's place along the path (50 mm over
// the paper's 1257 s arc, 0.04 mm/s) and with the wind. So two tests:
//   size:   |deviation| above trackerMaxDeviationM (or trackerMaxDeviationRad) is an alarm;
//   change: the deviation, low-passed at kFilterHz, moving by more than
//           trackerMaxDeviationRateMPerS x trackerDeviationWindowS within one window.
// What one tracker can and cannot see, at the field model's defaults (80 mm, 0.5 mm/s over
// 4 s): a step in the tracker's data larger than the estimator's jump limit (2 mm) is
// rejected sample by sample (CabinEstimator) and never followed; a drift faster than 0.5 mm/s
// is seen once it has moved the deviation by 2 mm within the window (a 1 mm/s drift after
// about 2 s); a slower drift, or a step below 2 mm, is indistinguishable from the cabin's own
// deviation until the total passes 80 mm, and the compensation passes it to the feed. Closing
// that gap takes a second, independent measurement of the cabin or the feed.
// A disagreement, once seen, stands until reset(): a tracker that was seen to lie is not
// trusted again because its data look steady (a bias step passes the change test once it has
// left the window), so the machine stays held until the operator aborts or homes.
// Allocation-free; runs in the control loop.
#include <array>

#include "core/geometry/Pose.hpp"
#include "core/runtime/SafetyLimits.hpp"
#include "core/runtime/Supervisor.hpp"

namespace m3 {

class TrackerConsistency {
  public:
    static constexpr double kFilterHz = 1.0;  ///< above the path's changes, below the vibration
    static constexpr double kSampleS = 0.1;   ///< history spacing of the filtered deviation
    static constexpr int kHistory = 256;      ///< up to 25.6 s of window

    explicit TrackerConsistency(const SafetyLimits& limits);

    /// Forgets the history and the verdict (a new path, the operator's abort or homing).
    void reset();
    /// One cycle: the tracker's (estimated) cabin and the encoder-predicted one. Conditions go
    /// to `out`.
    void update(const Transform& measured, const Transform& predicted, double nowS,
                SafetyInputs& out);

    /// The deviation's size and its change over the window (0 until a window is full).
    double deviationM() const { return deviationM_; }
    double windowChangeM() const { return windowChangeM_; }

  private:
    SafetyLimits limits_;
    bool seeded_ = false;
    double lastS_ = 0.0;
    Vec3 filtered_ = Vec3::Zero();
    std::array<Vec3, kHistory> history_{};
    int historyCount_ = 0;
    int historyHead_ = 0;
    double nextSampleS_ = 0.0;
    double deviationM_ = 0.0;
    double windowChangeM_ = 0.0;
    SafetyText text_;
    bool latched_ = false;
};

}  // namespace m3
