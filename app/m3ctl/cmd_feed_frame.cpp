// m3ctl feed-frame: the feed's orientation (eqs. 3-4) and the platform pose in the local frame.
#include <memory>

#include "app/m3ctl/Command.hpp"
#include "core/feed/FeedOrientation.hpp"

namespace m3::cli {
namespace {

struct FeedFrameArgs {
    std::string cabinPose;
    std::string feedPosition;
};

void addFeedFrameCommand(CLI::App& app, Context& context) {
    auto args = std::make_shared<FeedFrameArgs>();
    CLI::App* cmd =
        app.add_subcommand("feed-frame",
                           "feed orientation (z towards the reflector centre, x = Y2 x z) and the "
                           "platform pose in the local frame for a cabin pose");
    cmd->add_option("--cabin-pose", args->cabinPose, "cabin pose X,Y,Z,psi,phi,theta (m, deg)")
        ->required()
        ->check(numberList(poseRanges(), {"X", "Y", "Z", "psi", "phi", "theta"}));
    cmd->add_option("--feed-position", args->feedPosition, "feed position x,y,z, global (m)")
        ->required()
        ->check(numberList({kPositionM, kPositionM, kPositionM}, {"x", "y", "z"}));
    cmd->callback([args, &context] {
        const Vec6 cabinPose =
            poseFromDeg(parseNumberList(args->cabinPose, 6, "--cabin-pose", poseRanges()));
        const std::vector<double> p = parseNumberList(args->feedPosition, 3, "--feed-position",
                                                      {kPositionM, kPositionM, kPositionM});
        const Vec3 feedPosition(p[0], p[1], p[2]);
        const Config& config = context.config();
        if ((config.reflector.centreM - feedPosition).norm() == 0.0)
            throw UsageError("--feed-position: the feed cannot sit at the reflector's centre");
        const Transform cabin = poseToTransform(cabinPose);
        Transform feed = Transform::Identity();
        feed.linear() = feedRotation(cabin.linear(), feedPosition, config.reflector.centreM);
        if (!feed.linear().allFinite())
            throw UsageError("--feed-position: the feed axis is parallel to the cabin's y axis");
        feed.translation() = feedPosition;
        const Transform baseInCabin(Eigen::Translation3d(config.stewart.baseOriginInCabinM));
        Json rows = Json::array();
        for (int r = 0; r < 3; ++r)
            rows.push_back({feed.linear()(r, 0), feed.linear()(r, 1), feed.linear()(r, 2)});
        printJson(
            {{"feed_rotation", rows},
             {"platform_pose_local", poseToJsonDeg(platformPoseLocal(cabin, baseInCabin, feed))}});
    });
}

}  // namespace
M3_COMMAND(addFeedFrameCommand)
}  // namespace m3::cli
