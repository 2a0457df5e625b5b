#pragma once
// Station keeping: the feed held at one point for a given time (the `hold` scenario). The path
// has no length; the via-point plan cuts its duration into coarse steps of the nominal length.
#include "core/config/Config.hpp"
#include "core/trajectory/FeedPath.hpp"
#include "core/workspace/ReferencePaths.hpp"

namespace m3 {

class HoldFeedPath final : public FeedPath {
  public:
    /// Throws std::invalid_argument for a non-finite point or a duration that is not > 0.
    HoldFeedPath(const ReflectorConfig& reflector, const Vec3& pointM, double durationS);

    double lengthM() const override { return 0.0; }
    FeedPathPoint at(double /*sM*/) const override {
        return {target_.positionM, target_.axis, 0.0};
    }
    double holdDurationS() const override { return durationS_; }
    const char* kind() const override { return "hold"; }

  private:
    FeedTarget target_;
    double durationS_;
};

}  // namespace m3
