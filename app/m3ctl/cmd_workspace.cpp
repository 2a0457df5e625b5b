// m3ctl workspace: the feasibility map of the configured workspace, and the anchor-layout
// study that produced the default configuration's cable anchors (--search-anchors).
#include <algorithm>
#include <iostream>

#include "app/m3ctl/Command.hpp"
#include "core/workspace/WorkspaceStudy.hpp"

namespace m3::cli {
namespace {

struct WorkspaceArgs {
    double zenithStepDeg = 10.0;
    double azimuthStepDeg = 30.0;
    double pathSpacingM = 0.25;
    bool searchAnchors = false;
    bool details = true;
};

Json reportToJson(const TargetReport& r, const FeedTarget& t) {
    Json j{{"feed_m", toJson(t.positionM)},
           {"cabin_pose", poseToJsonDeg(r.cabinPose)},
           {"theta_deg", r.thetaDeg},
           {"min_tension_N", r.minTensionN},
           {"max_tension_N", r.maxTensionN},
           {"spread_N", r.spreadN},
           {"cond_A", r.conditionNumber},
           {"platform_pose_local", poseToJsonDeg(r.platformPoseLocal)},
           {"platform_tilt_deg", r.platformTiltDeg},
           {"leg_margin_m", r.legMarginM},
           {"feasible", r.feasible}};
    if (!r.feasible) j["reason"] = r.reason;
    return j;
}

Json feasibilityMap(const Config& config, const WorkspaceArgs& args) {
    WorkspaceStudy study(config);
    Json grid = Json::array();
    int feasible = 0;
    int total = 0;
    double worstMargin = 1e300;
    double worstCond = 0.0;
    double worstLegMargin = 1e300;
    const auto account = [&](const TargetReport& r) {
        ++total;
        if (r.feasible) ++feasible;
        worstMargin = std::min(worstMargin, r.minTensionN - config.cable.minTensionN);
        worstCond = std::max(worstCond, r.conditionNumber);
        worstLegMargin = std::min(worstLegMargin, r.legMarginM);
    };
    for (const FocalGridPoint& p :
         focalSurfaceGrid(config.reflector, args.zenithStepDeg, args.azimuthStepDeg)) {
        const TargetReport r = study.evaluate(p.target);
        account(r);
        Json j = reportToJson(r, p.target);
        j["zenith_deg"] = p.zenithDeg;
        j["azimuth_deg"] = p.azimuthDeg;
        grid.push_back(j);
    }
    const auto path = [&](const std::vector<FeedTarget>& targets) {
        Json points = Json::array();
        double theta = 0.0;
        bool seeded = false;
        for (const FeedTarget& t : targets) {
            const TargetReport r = study.evaluate(t, seeded ? &theta : nullptr);
            theta = degToRad(r.thetaDeg);
            seeded = true;
            account(r);
            points.push_back(reportToJson(r, t));
        }
        return points;
    };
    Json arc = path(sampleArc(config.reflector, ArcPath{}, args.pathSpacingM));
    Json line = path(sampleLine(config.reflector, LinePath{}, args.pathSpacingM));
    return {{"focal_surface", grid},
            {"paper_arc", arc},
            {"paper_line", line},
            {"summary",
             {{"targets", total},
              {"feasible", feasible},
              {"all_feasible", feasible == total},
              {"worst_tension_margin_N", worstMargin},
              {"worst_cond_A", worstCond},
              {"worst_leg_margin_m", worstLegMargin},
              {"cabin_tilt_fraction", config.planner.cabinTiltFraction}}}};
}

Json anchorSearch(const Config& config, const WorkspaceArgs& args) {
    const std::vector<FeedTarget> targets = defaultWorkspaceTargets(
        config.reflector, args.zenithStepDeg, args.azimuthStepDeg, args.pathSpacingM);
    std::vector<LayoutScore> scores;
    const double heights[][2] = {{0.30, 0.00}, {0.35, 0.05}, {0.40, 0.10}, {0.25, 0.00},
                                 {0.40, 0.00}, {0.45, 0.15}};
    for (const auto& h : heights)
        for (bool evenHigh : {true, false})
            for (double a = -40.0; a <= 40.0; a += 10.0)
                for (double b = -40.0; b <= 40.0; b += 10.0) {
                    if (a == 0.0 && b == 0.0) continue;  // radial six-fold layout: singular
                    AnchorLayout layout{h[0], h[1], evenHigh, a, b};
                    scores.push_back(scoreLayout(config, layout, targets));
                }
    // Rank: most feasible targets first, then the largest worst-case tension margin.
    std::sort(scores.begin(), scores.end(), [](const LayoutScore& x, const LayoutScore& y) {
        if (x.feasibleCount != y.feasibleCount) return x.feasibleCount > y.feasibleCount;
        return x.worstTensionMarginN > y.worstTensionMarginN;
    });
    Json ranking = Json::array();
    for (std::size_t i = 0; i < std::min<std::size_t>(10, scores.size()); ++i) {
        const LayoutScore& s = scores[i];
        Json anchors = Json::array();
        for (const Vec3& a : s.layout.anchors(config.cabin.diameterM, config.towers.firstAzimuthDeg))
            anchors.push_back(toJson(a));
        ranking.push_back({{"high_z_m", s.layout.highZM},
                           {"low_z_m", s.layout.lowZM},
                           {"even_cables_high", s.layout.evenCablesHigh},
                           {"offset_a_deg", s.layout.offsetADeg},
                           {"offset_b_deg", s.layout.offsetBDeg},
                           {"feasible", s.feasibleCount},
                           {"targets", s.total},
                           {"worst_tension_margin_N", s.worstTensionMarginN},
                           {"worst_cond_A", s.worstCondition},
                           {"anchors_m", anchors}});
    }
    return {{"layouts_searched", scores.size()}, {"targets", targets.size()}, {"best", ranking}};
}

void addWorkspaceCommand(CLI::App& app, Context& context) {
    auto args = std::make_shared<WorkspaceArgs>();
    CLI::App* cmd = app.add_subcommand(
        "workspace", "feasibility map of the configured workspace (focal surface, paper's paths)");
    cmd->add_option("--zenith-step", args->zenithStepDeg, "focal-surface ring spacing (deg)")
        ->check(CLI::Range(1.0, 40.0))
        ->capture_default_str();
    cmd->add_option("--azimuth-step", args->azimuthStepDeg, "azimuth spacing on each ring (deg)")
        ->check(CLI::Range(5.0, 120.0))
        ->capture_default_str();
    cmd->add_option("--path-spacing", args->pathSpacingM, "spacing along the paper's paths (m)")
        ->check(CLI::Range(0.005, 2.0))
        ->capture_default_str();
    cmd->add_flag("--search-anchors", args->searchAnchors,
                  "search the mirror-symmetric anchor-layout family and rank the layouts");
    cmd->callback([args, &context] {
        const Config& config = context.config();
        printJson(args->searchAnchors ? anchorSearch(config, *args) : feasibilityMap(config, *args));
    });
}

}  // namespace
M3_COMMAND(addWorkspaceCommand)
}  // namespace m3::cli
