// m3ctl demo: what `./setup.sh run` starts until the operator console exists — plans the
// paper's arc (4 m radius, 90 deg) through coarse via points every 5 mm and summarises cable
// lengths, theta and tensions along it, with the planner's timing.
#include <algorithm>
#include <chrono>
#include <vector>

#include "app/m3ctl/Command.hpp"
#include "core/workspace/WorkspaceStudy.hpp"

namespace m3::cli {
namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

void addDemoCommand(CLI::App& app, Context& context) {
    auto spacingM = std::make_shared<double>(0.005);
    CLI::App* cmd = app.add_subcommand(
        "demo", "plan the paper's arc through 5 mm via points and summarise it (JSON)");
    cmd->add_option("--spacing", *spacingM, "via-point spacing along the path (m)")
        ->check(finiteIn(closedRange(0.001, 1.0)))
        ->capture_default_str();
    cmd->callback([spacingM, &context] {
        const Config& config = context.config();
        WorkspaceStudy study(config);
        const std::vector<FeedTarget> path = sampleArc(config.reflector, ArcPath{}, *spacingM);
        double theta = 0.0;
        bool seeded = false;
        int infeasible = 0;
        double thetaMin = 1e9, thetaMax = -1e9, spreadMax = 0.0, tensionMin = 1e9, tensionMax = 0.0;
        double legMargin = 1e9;
        std::vector<double> timesUs;
        Json samples = Json::array();
        const std::size_t every = std::max<std::size_t>(1, path.size() / 10);
        for (std::size_t i = 0; i < path.size(); ++i) {
            const auto start = std::chrono::steady_clock::now();
            const TargetReport r = study.evaluate(path[i], seeded ? &theta : nullptr);
            timesUs.push_back(
                std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                    .count());
            seeded = true;
            theta = degToRad(r.thetaDeg);
            if (!r.feasible) ++infeasible;
            thetaMin = std::min(thetaMin, r.thetaDeg);
            thetaMax = std::max(thetaMax, r.thetaDeg);
            spreadMax = std::max(spreadMax, r.spreadN);
            tensionMin = std::min(tensionMin, r.minTensionN);
            tensionMax = std::max(tensionMax, r.maxTensionN);
            legMargin = std::min(legMargin, r.legMarginM);
            if (i % every == 0 || i + 1 == path.size())
                samples.push_back({{"feed_m", toJson(path[i].positionM)},
                                   {"cabin_pose", poseToJsonDeg(r.cabinPose)},
                                   {"theta_deg", r.thetaDeg},
                                   {"spread_N", r.spreadN},
                                   {"leg_lengths_m", toJson(r.legLengthsM)}});
        }
        printJson(
            {{"configuration", config.name},
             {"path", "paper arc: 4 m radius, azimuth -45..45 deg at the zenith focal height"},
             {"via_points", path.size()},
             {"infeasible", infeasible},
             {"theta_deg", {{"min", thetaMin}, {"max", thetaMax}}},
             {"tension_N", {{"min", tensionMin}, {"max", tensionMax}}},
             {"spread_N_max", spreadMax},
             {"leg_margin_m_min", legMargin},
             {"plan_time_us_median", median(timesUs)},
             {"samples", samples}});
    });
}

}  // namespace
M3_COMMAND(addDemoCommand)
}  // namespace m3::cli
