#pragma once
// The paper's arc (DESIGN §3.6): a horizontal circle about the focal axis at the height of the
// zenith focal point, by default 4 m radius over azimuths -45..+45 deg from global X. The
// azimuth runs from ArcPath::startAzimuthDeg to endAzimuthDeg (either direction).
#include "core/config/Config.hpp"
#include "core/trajectory/FeedPath.hpp"
#include "core/workspace/ReferencePaths.hpp"

namespace m3 {

class ArcFeedPath final : public FeedPath {
  public:
    /// Throws std::invalid_argument for a non-positive or non-finite radius or a zero sweep.
    explicit ArcFeedPath(const ReflectorConfig& reflector, const ArcPath& arc = ArcPath{});

    double lengthM() const override { return lengthM_; }
    FeedPathPoint at(double sM) const override;
    const char* kind() const override { return "arc"; }

    const ArcPath& arc() const { return arc_; }
    /// Centre of the circle: the zenith focal point.
    const Vec3& centreM() const { return centreM_; }
    /// Azimuth at path length s, radians from global X.
    double azimuthRadAt(double sM) const;

  private:
    ReflectorConfig reflector_;
    ArcPath arc_;
    Vec3 centreM_;
    double startRad_;
    double sweepRad_;  ///< signed
    double lengthM_;
};

}  // namespace m3
