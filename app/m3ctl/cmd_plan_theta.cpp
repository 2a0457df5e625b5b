// m3ctl plan-theta: the paper's eq. (2) for one cabin target.
#include "app/m3ctl/Command.hpp"
#include "app/m3ctl/StaticsJson.hpp"
#include "core/planner/ThetaPlanner.hpp"

namespace m3::cli {
namespace {

struct PlanThetaArgs {
    std::string target;
    std::string method = "nlopt";
    double seedThetaDeg = 0.0;
};

void addPlanThetaCommand(CLI::App& app, Context& context) {
    auto args = std::make_shared<PlanThetaArgs>();
    CLI::App* cmd = app.add_subcommand(
        "plan-theta", "choose the cabin rotation theta that evens the cable tensions (eq. 2)");
    const std::vector<NumberRange> targetRanges{kPositionM, kPositionM, kPositionM, kAngleDeg,
                                                kAngleDeg};
    cmd->add_option("--target", args->target, "cabin target X,Y,Z,psi,phi (m, deg)")
        ->required()
        ->check(numberList(targetRanges, {"X", "Y", "Z", "psi", "phi"}));
    cmd->add_option("--method", args->method, "nlopt (default) or enumerate (the paper's grid)")
        ->check(CLI::IsMember({"nlopt", "enumerate"}));
    CLI::Option* seed =
        cmd->add_option("--seed-theta", args->seedThetaDeg,
                        "warm start: previous theta (deg), inside the planner's bracket "
                        "planner.theta_min_deg ... theta_max_deg")
            ->check(finiteIn(kAngleDeg));
    cmd->callback([args, seed, targetRanges, &context] {
        const std::vector<double> t = parseNumberList(args->target, 5, "--target", targetRanges);
        const Config& config = context.config();
        ThetaPlanInput input;
        input.positionM = Vec3(t[0], t[1], t[2]);
        input.psiRad = degToRad(t[3]);
        input.phiRad = degToRad(t[4]);
        if (seed->count() > 0) {
            input.hasSeed = true;
            // Refused, not clamped: a seed outside the bracket is a mistake to report.
            const NumberRange bracket =
                closedRange(config.planner.thetaMinDeg, config.planner.thetaMaxDeg);
            input.seedThetaRad =
                degToRad(requireInRange(args->seedThetaDeg, "--seed-theta", bracket,
                                        "the planner's theta bracket planner.theta_min_deg ... "
                                        "theta_max_deg of " +
                                            context.configPath));
        }
        const ThetaMethod method =
            args->method == "enumerate" ? ThetaMethod::Enumerate : ThetaMethod::Nlopt;
        ThetaPlanner planner(config, method);
        ThetaPlanOutput out;
        const ThetaPlanStatus status = planner.update(input, out);
        if (status == ThetaPlanStatus::InvalidInput)
            throw UsageError(std::string("--target: ") + out.reason);
        Json json{{"theta_deg", radToDeg(out.thetaRad)},
                  {"theta_bounds_deg", {radToDeg(out.boundsLoRad), radToDeg(out.boundsHiRad)}},
                  {"spread_N", out.spreadN},
                  {"cables", cablesToJson(out.statics)},
                  {"cond_A", out.statics.conditionNumber},
                  {"method", toString(method)},
                  {"iterations", out.iterations},
                  {"evaluations", out.evaluations},
                  {"time_us", out.timeUs},
                  {"global_fallback", out.usedGlobalFallback},
                  {"feasible", status == ThetaPlanStatus::Ok}};
        if (status != ThetaPlanStatus::Ok) json["reason"] = out.reason;
        printJson(json);
        if (status != ThetaPlanStatus::Ok)
            throw RefusedError(std::string("target infeasible: ") + out.reason);
    });
}

}  // namespace
M3_COMMAND(addPlanThetaCommand)
}  // namespace m3::cli
