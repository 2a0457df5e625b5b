#pragma once
// The soft limits of the commissioning jogs, enforced by the core (not the console): how far
// a jog may go from where it starts before it would leave them, and the reason naming the
// limit and its value. Evaluated when a jog is requested (between control cycles): the
// planner and the statics never run inside cycle().
//   leg:      the stroke ends less the supervisor's command margin and jog.leg_margin_mm
//   platform: IK inside those strokes, the joint cones, and the task sphere less
//             jog.platform_margin_mm
//   cable:    the cabin's static equilibrium on the jogged lengths (macro forward kinematics)
//             with every cabin-end tension inside the window narrowed by jog.tension_margin_n
//             and cond(A) within planner.max_condition_number
//   cabin:    the planner (theta) and statics at each pose along the way: feasible, tensions
//             inside the narrowed window
#include <array>
#include <vector>

#include "core/config/Config.hpp"
#include "core/planner/ThetaPlanner.hpp"
#include "core/runtime/Alarm.hpp"
#include "core/statics/CabinStatics.hpp"
#include "core/statics/MacroForwardKinematics.hpp"
#include "core/stewart/StewartGeometry.hpp"

namespace m3 {

using CableLengths = std::array<double, kCableCount>;

/// A checked pose on a cabin jog's way, at `travelM` from its start.
struct JogCabinPoint {
    double travelM = 0.0;
    Vec6 cabinPose = Vec6::Zero();
    CableLengths lengthsM{};  ///< the planner's unstretched lengths there
};

class JogLimits {
  public:
    /// legCommandMarginM: the supervisor's gate margin (SafetyLimits::legCommandMarginM).
    JogLimits(const Config& config, double legCommandMarginM);

    /// How far (>= 0, m) the jog may go from its start towards `direction` (+1/-1), at most
    /// `maxTravelM`; `reason` names what stops it there (the limit and its value), or the
    /// range when nothing does within it.
    double legReach(const Vec6& startLegsM, int leg, int direction, double maxTravelM,
                    SafetyText& reason) const;
    double platformReach(const Vec6& startPose, int axis, int direction, double maxTravelM,
                         SafetyText& reason) const;
    /// `startLengthsM`: the cables' unstretched lengths now; `seedPose`: the cabin near there.
    /// `startPose` receives the equilibrium at the start lengths (the model's cabin).
    double cableReach(const CableLengths& startLengthsM, const Vec6& seedPose, int cable,
                      int direction, double maxTravelM, double spacingM, SafetyText& reason,
                      Vec6& startPose);
    /// Plans the cabin's way from `startPose` along global `axis`: points every spacingM (the
    /// first at 0, the last at the reach), psi and phi kept, theta by the planner warm-started
    /// along the way. Returns the reach; `points` holds the way (reserved by the caller).
    double cabinReach(const Vec6& startPose, int axis, int direction, double maxTravelM,
                      double spacingM, std::vector<JogCabinPoint>& points, SafetyText& reason);

    const StewartGeometry& softGeometry() const { return soft_; }
    /// The model's equilibrium for the lengths (false with the reason when there is none).
    bool cabinForLengths(const CableLengths& lengthsM, const Vec6& seedPose, Vec6& pose,
                         SafetyText& reason);
    /// The statics' unstretched lengths at a full cabin pose (false with the reason).
    bool lengthsForPose(const Vec6& pose, CableLengths& lengthsM, SafetyText& reason) const;

  private:
    bool tensionsInside(const std::array<CableState, kCableCount>& cables,
                        SafetyText& reason) const;
    bool cableLengthsOk(const CableLengths& lengthsM, Vec6& seed, SafetyText& reason);
    bool platformPoseOk(const Vec6& pose, SafetyText& reason) const;
    bool platformPoseOk(const StewartGeometry& geometry, const Vec6& pose,
                        SafetyText& reason) const;
    bool cabinPointOk(const Vec6& startPose, int axis, double travelM, double& thetaSeed,
                      JogCabinPoint& point, SafetyText& reason);

    Config config_;
    StewartGeometry soft_;  ///< strokes and task sphere shrunk by the margins
    CabinStatics statics_;
    MacroForwardKinematics fk_;
    ThetaPlanner planner_;
    double minTensionN_ = 0.0;  ///< the narrowed window
    double maxTensionN_ = 0.0;
};

}  // namespace m3
