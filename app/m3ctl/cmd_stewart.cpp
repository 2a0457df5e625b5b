// m3ctl stewart-ik / stewart-fk: the Stewart platform's position kinematics in the local frame.
#include <memory>
#include <stdexcept>

#include "app/m3ctl/Command.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "core/stewart/StewartLimits.hpp"

namespace m3::cli {
namespace {

void addStewartIkCommand(CLI::App& app, Context& context) {
    auto poseText = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "stewart-ik", "leg lengths (joint to joint) for a platform pose, with the limit checks");
    cmd->add_option("--pose", *poseText, "platform pose x,y,z,a,b,c in the local frame (m, deg)")
        ->required()
        ->check(numberList(poseRanges(), poseNames()));
    cmd->callback([poseText, &context] {
        const Vec6 pose = poseFromDeg(parseNumberList(*poseText, 6, "--pose", poseRanges()));
        const StewartGeometry geometry = StewartGeometry::fromConfig(context.config().stewart);
        const StewartLimitReport report = checkStewartLimits(geometry, pose);
        Json violations = Json::array();
        for (const std::string& line : describeViolations(geometry, report))
            violations.push_back(line);
        printJson({{"legs_m", toJson(inverseKinematics(geometry, pose))},
                   {"within_limits", report.withinLimits},
                   {"violations", violations}});
        if (!report.withinLimits)
            throw RefusedError("pose outside the platform's limits" +
                               (violations.empty() ? std::string()
                                                   : ": " + violations.front().get<std::string>()));
    });
}

void addStewartFkCommand(CLI::App& app, Context& context) {
    auto legsText = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "stewart-fk", "platform pose from six leg lengths (Newton from the home pose)");
    // As long as the configuration lets a leg be (stewart.leg_max_m ≤ 300 m).
    const std::vector<NumberRange> legRanges(kLegCount, positiveUpTo(300.0));
    cmd->add_option("--legs", *legsText, "leg lengths l1,...,l6, joint to joint (m)")
        ->required()
        ->check(numberList(legRanges, {"l1", "l2", "l3", "l4", "l5", "l6"}));
    cmd->callback([legsText, legRanges, &context] {
        const std::vector<double> values = parseNumberList(*legsText, 6, "--legs", legRanges);
        Vec6 legs;
        for (int i = 0; i < kLegCount; ++i) legs[i] = values[static_cast<std::size_t>(i)];
        if ((legs.array() <= 0.0).any()) throw UsageError("--legs: lengths must be positive");
        const StewartConfig& config = context.config().stewart;
        const StewartGeometry geometry = StewartGeometry::fromConfig(config);
        const StewartFkResult fk = forwardKinematics(geometry, legs, config.homePose);
        if (fk.status == StewartFkResult::Status::InvalidInput)
            throw UsageError("--legs: not a valid set of leg lengths");
        if (fk.status != StewartFkResult::Status::Ok)
            throw RefusedError("stewart-fk: no convergence from the home pose after " +
                               std::to_string(fk.iterations) + " iterations (residual " +
                               std::to_string(fk.residualM) +
                               " m); the lengths may be unreachable");
        printJson({{"pose", poseToJsonDeg(fk.pose)},
                   {"iterations", fk.iterations},
                   {"residual_m", fk.residualM}});
    });
}

}  // namespace
M3_COMMAND(addStewartIkCommand)
M3_COMMAND(addStewartFkCommand)
}  // namespace m3::cli
