#pragma once
// Feasibility of feed targets for the whole machine: cabin target from the feed target (tilt
// split), theta by the planner, cable tensions and cond(A), then the platform pose the
// Stewart platform must take and its leg lengths against stroke and the task sphere.
#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/planner/ThetaPlanner.hpp"
#include "core/stewart/StewartGeometry.hpp"
#include "core/workspace/ReferencePaths.hpp"

namespace m3 {

struct TargetReport {
    bool feasible = false;
    std::string reason;  ///< empty when feasible
    Vec6 cabinPose = Vec6::Zero();
    double thetaDeg = 0.0;
    double minTensionN = 0.0;
    double maxTensionN = 0.0;
    double spreadN = 0.0;
    double conditionNumber = 0.0;
    Vec6 platformPoseLocal = Vec6::Zero();
    Vec6 legLengthsM = Vec6::Zero();
    double legMarginM = 0.0;  ///< smallest distance of any leg to a stroke end (negative: outside)
    double platformOffsetM = 0.0;  ///< distance of the platform from home (task sphere check)
    double platformTiltDeg = 0.0;  ///< rotation of the platform from home
};

class WorkspaceStudy {
  public:
    WorkspaceStudy(const Config& config, ThetaMethod method = ThetaMethod::Nlopt);

    /// Evaluate one target; `seedThetaRad` (if given) warm-starts the planner as along a path.
    TargetReport evaluate(const FeedTarget& target, const double* seedThetaRad = nullptr);

    const Config& config() const { return config_; }

  private:
    Config config_;
    ThetaPlanner planner_;
    StewartGeometry stewart_;
};

/// Anchor layout families searched by `m3ctl workspace --search-anchors`. Anchors lie on the
/// cabin's hemisphere; cable k leaves towards tower k (azimuth phi_k) and meets the cabin at
/// azimuth phi_k + offset_k and height z_k. The six-fold radial coplanar layout is force-singular
/// (DESIGN 3.2): the six rows of A need six independent patterns over k, and a radial layout
/// gives the moment about the cabin axis none of its own.
///  - Mirror: symmetric about the global XZ plane, which needs the towers off that plane
///    (first tower at azimuth 30 deg; with a tower on the plane the mirror-symmetric poses are
///    singular for theta = 0, since 4 symmetric unknowns then face 3 symmetric equations).
///    z_k = z0 + z1 cos(phi_k) + z2 cos(2 phi_k), offset_k = d2 sin(2 phi_k) + d3 sin(3 phi_k).
///  - Threefold: alternating heights z0 +- z1 and alternating offsets +-d3 (neighbouring cables
///    in pairs, one high and one low); 120-degree symmetry, no mirror plane.
enum class AnchorFamily { Mirror, Threefold };

struct AnchorLayout {
    // Defaults: the layout the study chose for fast50m.yaml (see the comment there).
    AnchorFamily family = AnchorFamily::Threefold;
    double z0M = 0.25;
    double z1M = 0.20;
    double z2M = 0.0;
    double d2Deg = 0.0;
    double d3Deg = 30.0;
    /// Tower azimuths the family assumes (first tower): 30 deg for Mirror, 0 for Threefold.
    double towerFirstAzimuthDeg() const { return family == AnchorFamily::Mirror ? 30.0 : 0.0; }
    std::array<Vec3, kCableCount> anchors(double cabinDiameterM) const;
    /// False when an anchor would leave the hemisphere (z outside [0, 0.9 radius]).
    bool valid(double cabinDiameterM) const;
};

struct LayoutScore {
    AnchorLayout layout;
    int feasibleCount = 0;
    int total = 0;
    double worstTensionMarginN = 0.0;  ///< min over targets of (min tension - T_min)
    double worstCondition = 0.0;
};

/// Targets of the default workspace: the focal-surface grid plus the paper's arc and line.
std::vector<FeedTarget> defaultWorkspaceTargets(const ReflectorConfig& reflector,
                                                double zenithStepDeg, double azimuthStepDeg,
                                                double pathSpacingM);

/// The configuration with the layout's tower azimuths and anchors.
Config withLayout(const Config& base, const AnchorLayout& layout);

/// Scores one layout on the given targets (planner without warm start, exact statics).
LayoutScore scoreLayout(const Config& base, const AnchorLayout& layout,
                        const std::vector<FeedTarget>& targets);

}  // namespace m3
