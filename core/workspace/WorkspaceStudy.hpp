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

/// Anchor layout family searched by `m3ctl workspace --search-anchors`: mirror-symmetric about
/// the global XZ plane (towers at azimuth 60k deg from X), anchors on the cabin's hemisphere
/// at two heights alternating cable by cable; cables 1 and 4 (k = 0, 3, on the mirror plane)
/// meet the cabin radially, cables k = 1, 5 and k = 2, 4 are turned by -+offsetA and +-offsetB.
struct AnchorLayout {
    double highZM = 0.3;
    double lowZM = 0.05;
    bool evenCablesHigh = true;
    double offsetADeg = -20.0;  ///< cable k=1 at 60 + offsetA, cable k=5 at 300 - offsetA
    double offsetBDeg = 20.0;   ///< cable k=2 at 120 + offsetB, cable k=4 at 240 - offsetB
    std::array<Vec3, kCableCount> anchors(double cabinDiameterM, double towerFirstAzimuthDeg) const;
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

/// Scores one layout on the given targets (planner without warm start, exact statics).
LayoutScore scoreLayout(const Config& base, const AnchorLayout& layout,
                        const std::vector<FeedTarget>& targets);

}  // namespace m3
