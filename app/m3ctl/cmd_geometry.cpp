// m3ctl geometry: the machine's geometry as the controller models it, from the configuration.
// Frames: tower tops global; anchors, CoG and base joints cabin frame; platform joints
// platform frame; home pose (m, deg) of the platform in the base frame.
#include <array>

#include "app/m3ctl/Command.hpp"
#include "core/stewart/StewartGeometry.hpp"

namespace m3::cli {
namespace {

template <std::size_t N>
Json pointsToJson(const std::array<Vec3, N>& points, const Vec3& offset = Vec3::Zero()) {
    Json out = Json::array();
    for (const Vec3& p : points) out.push_back(toJson(Vec3(p + offset)));
    return out;
}

Json geometryToJson(const Config& config) {
    const StewartGeometry stewart = StewartGeometry::fromConfig(config.stewart);
    return Json{
        {"towers_m", pointsToJson(config.towers.topsM)},
        {"anchors_m", pointsToJson(config.cabin.anchorsM)},
        {"suspended_mass_kg", config.suspendedMassKg()},
        {"cog_m", toJson(config.suspendedCogM())},
        {"gravity_m_s2", config.gravityMPerS2},
        {"reflector_centre_m", toJson(config.reflector.centreM)},
        {"focal_radius_m", config.reflector.focalRadiusM()},
        {"cable",
         {{"weight_N_per_m", config.cableWeightNPerM()}, {"EA_N", config.cable.axialStiffnessN}}},
        {"stewart",
         {{"base_joints_m", pointsToJson(stewart.baseJointsM, config.stewart.baseOriginInCabinM)},
          {"platform_joints_m", pointsToJson(stewart.platformJointsM)},
          {"leg_min_m", stewart.legMinM},
          {"leg_max_m", stewart.legMaxM},
          {"home_pose", poseToJsonDeg(config.stewart.homePose)}}},
    };
}

void addGeometryCommand(CLI::App& app, Context& context) {
    CLI::App* cmd = app.add_subcommand(
        "geometry",
        "tower tops (global), cable anchors, suspended mass and CoG (cabin frame), reflector, "
        "cable and Stewart joint layout");
    cmd->callback([&context] { printJson(geometryToJson(context.config())); });
}

}  // namespace
M3_COMMAND(addGeometryCommand)
}  // namespace m3::cli
