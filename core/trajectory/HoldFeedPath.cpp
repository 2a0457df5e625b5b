#include "core/trajectory/HoldFeedPath.hpp"

#include <cmath>
#include <stdexcept>

namespace m3 {

HoldFeedPath::HoldFeedPath(const ReflectorConfig& reflector, const Vec3& pointM, double durationS)
    : target_(feedTargetAt(reflector, pointM)), durationS_(durationS) {
    if (!pointM.allFinite()) throw std::invalid_argument("hold: point must be finite");
    if (!std::isfinite(durationS) || !(durationS > 0.0))
        throw std::invalid_argument("hold: duration_s must be a finite number > 0");
    if (!target_.axis.allFinite())
        throw std::invalid_argument("hold: point must not be the reflector centre");
}

}  // namespace m3
