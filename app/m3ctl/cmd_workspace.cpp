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

Json layoutToJson(const LayoutScore& s, const Config& config) {
    Json anchors = Json::array();
    for (const Vec3& a : s.layout.anchors(config.cabin.diameterM)) anchors.push_back(toJson(a));
    return {{"family", s.layout.family == AnchorFamily::Mirror ? "mirror" : "threefold"},
            {"tower_first_azimuth_deg", s.layout.towerFirstAzimuthDeg()},
            {"z0_m", s.layout.z0M},
            {"z1_m", s.layout.z1M},
            {"z2_m", s.layout.z2M},
            {"d2_deg", s.layout.d2Deg},
            {"d3_deg", s.layout.d3Deg},
            {"feasible", s.feasibleCount},
            {"targets", s.total},
            {"worst_tension_margin_N", s.worstTensionMarginN},
            {"worst_cond_A", s.worstCondition},
            {"anchors_m", anchors}};
}

Json anchorSearch(const Config& config, const WorkspaceArgs& args) {
    const std::vector<FeedTarget> targets = defaultWorkspaceTargets(
        config.reflector, args.zenithStepDeg, args.azimuthStepDeg, args.pathSpacingM);
    std::vector<LayoutScore> scores;
    const auto consider = [&](const AnchorLayout& layout) {
        if (layout.valid(config.cabin.diameterM))
            scores.push_back(scoreLayout(config, layout, targets));
    };
    const std::vector<double> z0s{0.1, 0.2, 0.25, 0.3};
    const std::vector<double> z1s{-0.2, -0.15, -0.1, -0.05, 0.05, 0.1, 0.15, 0.2};
    const std::vector<double> d3s{-30.0, -20.0, -10.0, 10.0, 20.0, 30.0};
    for (double z0 : z0s)
        for (double z1 : z1s)
            for (double d3 : d3s) {
                for (double z2 : {-0.1, 0.0, 0.1})
                    for (double d2 : {-20.0, 0.0, 20.0})
                        consider({AnchorFamily::Mirror, z0, z1, z2, d2, d3});
                consider({AnchorFamily::Threefold, z0, z1, 0.0, 0.0, d3});
            }
    // Rank: most feasible targets first, then the best-conditioned worst case.
    std::sort(scores.begin(), scores.end(), [](const LayoutScore& x, const LayoutScore& y) {
        if (x.feasibleCount != y.feasibleCount) return x.feasibleCount > y.feasibleCount;
        return x.worstCondition < y.worstCondition;
    });
    const auto bestOf = [&](AnchorFamily family) {
        for (const LayoutScore& s : scores)
            if (s.layout.family == family) return s;
        return LayoutScore{};
    };
    Json ranking = Json::array();
    for (std::size_t i = 0; i < std::min<std::size_t>(10, scores.size()); ++i) {
        const LayoutScore& s = scores[i];
        ranking.push_back(layoutToJson(s, config));
    }
    return {{"layouts_searched", scores.size()},
            {"targets", targets.size()},
            {"best", ranking},
            {"best_mirror_symmetric", layoutToJson(bestOf(AnchorFamily::Mirror), config)},
            {"best_threefold", layoutToJson(bestOf(AnchorFamily::Threefold), config)}};
}

void addWorkspaceCommand(CLI::App& app, Context& context) {
    auto args = std::make_shared<WorkspaceArgs>();
    CLI::App* cmd = app.add_subcommand(
        "workspace", "feasibility map of the configured workspace (focal surface, paper's paths)");
    cmd->add_option("--zenith-step", args->zenithStepDeg, "focal-surface ring spacing (deg)")
        ->check(finiteIn(closedRange(1.0, 40.0)))
        ->capture_default_str();
    cmd->add_option("--azimuth-step", args->azimuthStepDeg, "azimuth spacing on each ring (deg)")
        ->check(finiteIn(closedRange(5.0, 120.0)))
        ->capture_default_str();
    cmd->add_option("--path-spacing", args->pathSpacingM, "spacing along the paper's paths (m)")
        ->check(finiteIn(closedRange(0.005, 2.0)))
        ->capture_default_str();
    cmd->add_flag("--search-anchors", args->searchAnchors,
                  "search the mirror-symmetric anchor-layout family and rank the layouts");
    cmd->callback([args, &context] {
        const Config& config = context.config();
        printJson(args->searchAnchors ? anchorSearch(config, *args)
                                      : feasibilityMap(config, *args));
    });
}

}  // namespace
M3_COMMAND(addWorkspaceCommand)
}  // namespace m3::cli
