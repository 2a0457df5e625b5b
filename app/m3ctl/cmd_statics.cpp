// m3ctl statics: cable tensions and lengths that hold the cabin at one pose (the paper's eq. 1,
// DESIGN §3.2): parabolic start refined on the exact elastic catenaries. Cables are numbered
// 0..5 as in the configuration; tensions are at the cabin end unless the key says tower.
#include <limits>
#include <memory>
#include <sstream>

#include "app/m3ctl/Command.hpp"
#include "app/m3ctl/StaticsJson.hpp"
#include "core/statics/CabinStatics.hpp"

namespace m3::cli {
namespace {

std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

/// Why a result is not feasible, in words an operator can act on.
std::string infeasibility(const StaticsResult& r, const Config& config) {
    switch (r.status) {
        case StaticsStatus::Singular:
            return "force singularity: cond(A) = " + number(r.conditionNumber) +
                   " (the cable tensions are not determined at this pose; turn theta or tilt)";
        case StaticsStatus::NegativeTension: {
            std::string cables;
            for (int i = 0; i < kCableCount; ++i) {
                if (r.cables[i].horizontalN > 0.0) continue;
                cables += (cables.empty() ? "" : ", ") + std::to_string(i) +
                          " (H = " + number(r.cables[i].horizontalN) + " N)";
            }
            return "negative tension: equilibrium needs cable " + cables + " to push";
        }
        case StaticsStatus::NoConvergence:
            return "the exact catenary equilibrium did not converge";
        case StaticsStatus::InvalidPose:
            return "invalid pose";
        case StaticsStatus::Ok:
            break;
    }
    for (int i = 0; i < kCableCount; ++i) {
        const double t = r.cables[i].tensionCabinN;
        if (t < config.cable.minTensionN)
            return "cable " + std::to_string(i) + " tension " + number(t) + " N below T_min " +
                   number(config.cable.minTensionN) + " N";
        if (t > config.cable.maxTensionN)
            return "cable " + std::to_string(i) + " tension " + number(t) + " N above T_max " +
                   number(config.cable.maxTensionN) + " N";
    }
    if (r.conditionNumber > config.planner.maxConditionNumber)
        return "near force singularity: cond(A) = " + number(r.conditionNumber) + " above " +
               number(config.planner.maxConditionNumber);
    return "infeasible";
}

void addStaticsCommand(CLI::App& app, Context& context) {
    auto poseText = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "statics",
        "cable tensions, cabin-end vertical forces and unstretched lengths that hold the cabin "
        "at a pose (exact elastic catenaries), with cond(A) and feasibility");
    cmd->add_option("--pose", *poseText, "cabin pose X,Y,Z,psi,phi,theta (m, deg)")
        ->required()
        ->check(numberList(poseRanges(), {"X", "Y", "Z", "psi", "phi", "theta"}));
    cmd->callback([poseText, &context] {
        const Vec6 pose = poseFromDeg(parseNumberList(*poseText, 6, "--pose", poseRanges()));
        const Config& config = context.config();
        const CabinStatics statics(config);
        const StaticsResult r = statics.solve(pose);
        if (r.status == StaticsStatus::InvalidPose)
            throw UsageError("--pose: a cable anchor lies directly below its tower top");
        Json json{{"status", toString(r.status)},
                  {"cables", cablesToJson(r)},
                  {"cond_A", r.conditionNumber},
                  {"force_residual_N", r.forceResidualN},
                  {"moment_residual_Nm", r.momentResidualNm},
                  {"feasible", r.feasible}};
        if (!r.feasible) json["reason"] = infeasibility(r, config);
        printJson(json);
        if (!r.feasible)
            throw RefusedError("pose infeasible: " + json["reason"].get<std::string>());
    });
}

}  // namespace
M3_COMMAND(addStaticsCommand)
}  // namespace m3::cli
