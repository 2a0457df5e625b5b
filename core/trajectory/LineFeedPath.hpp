#pragma once
// The paper's straight line (DESIGN §3.6): by default 1.5 m from the zenith focal point along +X.
#include "core/config/Config.hpp"
#include "core/trajectory/FeedPath.hpp"
#include "core/workspace/ReferencePaths.hpp"

namespace m3 {

class LineFeedPath final : public FeedPath {
  public:
    /// Starts at the zenith focal point.
    explicit LineFeedPath(const ReflectorConfig& reflector, const LinePath& line = LinePath{});
    /// Starts at `startM`. Throws std::invalid_argument for a non-positive length, a zero or
    /// non-finite direction or a non-finite start.
    LineFeedPath(const ReflectorConfig& reflector, const LinePath& line, const Vec3& startM);

    double lengthM() const override { return line_.lengthM; }
    FeedPathPoint at(double sM) const override;
    const char* kind() const override { return "line"; }

    const Vec3& startM() const { return startM_; }
    const Vec3& unitDirection() const { return direction_; }

  private:
    ReflectorConfig reflector_;
    LinePath line_;
    Vec3 startM_;
    Vec3 direction_;
};

}  // namespace m3
