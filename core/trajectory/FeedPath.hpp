#pragma once
// A feed path: the desired feed positions as a function of path length s, with the feed axis by
// eq. (3) (towards the reflector centre O'). Evaluation is allocation-free, so the control loop
// may call at() every cycle.
#include "core/geometry/Pose.hpp"

namespace m3 {

struct FeedPathPoint {
    Vec3 positionM = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();  ///< unit vector from the feed towards O' (eq. 3)
    double sM = 0.0;            ///< path length from the start, after clamping to [0, lengthM]
};

class FeedPath {
  public:
    virtual ~FeedPath() = default;

    /// Total path length; 0 for a hold.
    virtual double lengthM() const = 0;

    /// Point at path length s; s is clamped to [0, lengthM()] (NaN gives the start).
    virtual FeedPathPoint at(double sM) const = 0;

    /// How long the path asks to be held when it has no length (a hold); 0 for moving paths.
    virtual double holdDurationS() const { return 0.0; }

    /// "arc", "line", "hold", "waypoints": static text for logs and records.
    virtual const char* kind() const = 0;

  protected:
    /// s clamped to [0, length], NaN to 0.
    static double clampS(double sM, double lengthM) {
        if (!(sM > 0.0)) return 0.0;
        return sM < lengthM ? sM : lengthM;
    }
};

}  // namespace m3
