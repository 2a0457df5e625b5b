#pragma once
// A feed path through a list of feed positions, piecewise linear in path length s; the feed
// axis follows eq. (3) at every point. Loaded from a waypoint file (WaypointFile.hpp) or built
// from positions in code.
#include <vector>

#include "core/config/Config.hpp"
#include "core/trajectory/FeedPath.hpp"
#include "core/workspace/ReferencePaths.hpp"

namespace m3 {

class WaypointFeedPath final : public FeedPath {
  public:
    /// Throws std::invalid_argument for fewer than 2 points, a non-finite point, a point that
    /// repeats its predecessor (a segment of no length) or a point at the reflector centre.
    WaypointFeedPath(const ReflectorConfig& reflector, std::vector<Vec3> pointsM);

    double lengthM() const override { return cumulativeM_.back(); }
    /// Binary search over the segments: O(log n), no allocation.
    FeedPathPoint at(double sM) const override;
    const char* kind() const override { return "waypoints"; }

    const std::vector<Vec3>& pointsM() const { return pointsM_; }
    /// Path length at each waypoint (first 0, last lengthM()).
    const std::vector<double>& cumulativeM() const { return cumulativeM_; }

  private:
    ReflectorConfig reflector_;
    std::vector<Vec3> pointsM_;
    std::vector<double> cumulativeM_;
};

}  // namespace m3
