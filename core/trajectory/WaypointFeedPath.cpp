#include "core/trajectory/WaypointFeedPath.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace m3 {

WaypointFeedPath::WaypointFeedPath(const ReflectorConfig& reflector, std::vector<Vec3> pointsM)
    : reflector_(reflector), pointsM_(std::move(pointsM)) {
    if (pointsM_.size() < 2)
        throw std::invalid_argument("waypoints: at least 2 points are needed, got " +
                                    std::to_string(pointsM_.size()));
    cumulativeM_.reserve(pointsM_.size());
    cumulativeM_.push_back(0.0);
    for (std::size_t k = 0; k < pointsM_.size(); ++k) {
        const std::string which = "waypoints: point " + std::to_string(k + 1);
        if (!pointsM_[k].allFinite()) throw std::invalid_argument(which + " is not finite");
        if ((reflector_.centreM - pointsM_[k]).norm() == 0.0)
            throw std::invalid_argument(which + " is the reflector centre (no feed axis)");
        if (k == 0) continue;
        const double segment = (pointsM_[k] - pointsM_[k - 1]).norm();
        if (!(segment > 0.0)) throw std::invalid_argument(which + " repeats the point before it");
        cumulativeM_.push_back(cumulativeM_.back() + segment);
    }
}

FeedPathPoint WaypointFeedPath::at(double sM) const {
    const double s = clampS(sM, lengthM());
    // First waypoint beyond s; the segment is [k-1, k].
    const auto beyond = std::upper_bound(cumulativeM_.begin() + 1, cumulativeM_.end() - 1, s);
    const std::size_t k = static_cast<std::size_t>(beyond - cumulativeM_.begin());
    const double s0 = cumulativeM_[k - 1];
    const double t = (s - s0) / (cumulativeM_[k] - s0);
    const Vec3 p = pointsM_[k - 1] + t * (pointsM_[k] - pointsM_[k - 1]);
    const FeedTarget target = feedTargetAt(reflector_, p);
    return {target.positionM, target.axis, s};
}

}  // namespace m3
