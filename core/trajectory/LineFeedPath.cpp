#include "core/trajectory/LineFeedPath.hpp"

#include <cmath>
#include <stdexcept>

namespace m3 {

LineFeedPath::LineFeedPath(const ReflectorConfig& reflector, const LinePath& line)
    : LineFeedPath(reflector, line, zenithFocalPoint(reflector)) {}

LineFeedPath::LineFeedPath(const ReflectorConfig& reflector, const LinePath& line,
                           const Vec3& startM)
    : reflector_(reflector), line_(line), startM_(startM), direction_(Vec3::UnitX()) {
    if (!std::isfinite(line.lengthM) || !(line.lengthM > 0.0))
        throw std::invalid_argument("line: length_m must be a finite number > 0");
    const double norm = line.direction.norm();
    if (!std::isfinite(norm) || !(norm > 0.0))
        throw std::invalid_argument("line: direction must be a finite, non-zero vector");
    if (!startM.allFinite()) throw std::invalid_argument("line: start must be finite");
    direction_ = line.direction / norm;
}

FeedPathPoint LineFeedPath::at(double sM) const {
    const double s = clampS(sM, line_.lengthM);
    const FeedTarget target = feedTargetAt(reflector_, startM_ + s * direction_);
    return {target.positionM, target.axis, s};
}

}  // namespace m3
