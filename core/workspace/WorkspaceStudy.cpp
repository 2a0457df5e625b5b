#include "core/workspace/WorkspaceStudy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/feed/FeedOrientation.hpp"
#include "core/stewart/StewartKinematics.hpp"

namespace m3 {

WorkspaceStudy::WorkspaceStudy(const Config& config, ThetaMethod method)
    : config_(config),
      planner_(config, method),
      stewart_(StewartGeometry::fromConfig(config.stewart)) {}

TargetReport WorkspaceStudy::evaluate(const FeedTarget& target, const double* seedThetaRad) {
    TargetReport report;
    const CabinTarget cabin = cabinTargetFromFeed(target.positionM, target.axis, config_.stewart,
                                                  config_.planner.cabinTiltFraction);
    ThetaPlanInput input;
    input.positionM = cabin.positionM;
    input.psiRad = cabin.psiRad;
    input.phiRad = cabin.phiRad;
    if (seedThetaRad != nullptr) {
        input.hasSeed = true;
        input.seedThetaRad = *seedThetaRad;
    }
    ThetaPlanOutput plan;
    planner_.update(input, plan);
    report.cabinPose << cabin.positionM, cabin.psiRad, cabin.phiRad, plan.thetaRad;
    report.thetaDeg = radToDeg(plan.thetaRad);
    report.minTensionN = plan.statics.minTensionN;
    report.maxTensionN = plan.statics.maxTensionN;
    report.spreadN = plan.spreadN;
    report.conditionNumber = plan.statics.conditionNumber;

    const Transform cabinPose = poseToTransform(report.cabinPose);
    const Transform baseInCabin(Eigen::Translation3d(config_.stewart.baseOriginInCabinM));
    Transform feedPose = Transform::Identity();
    feedPose.translation() = target.positionM;
    feedPose.linear() =
        feedRotation(cabinPose.linear(), target.positionM, config_.reflector.centreM);
    report.platformPoseLocal = platformPoseLocal(cabinPose, baseInCabin, feedPose);
    report.legLengthsM = inverseKinematics(stewart_, report.platformPoseLocal);
    report.legMarginM = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kLegCount; ++i)
        report.legMarginM = std::min({report.legMarginM, report.legLengthsM[i] - stewart_.legMinM,
                                      stewart_.legMaxM - report.legLengthsM[i]});
    const Transform home = poseToTransform(config_.stewart.homePose);
    const Transform platform = poseToTransform(report.platformPoseLocal);
    report.platformOffsetM = (platform.translation() - home.translation()).norm();
    report.platformTiltDeg = radToDeg(rotationAngleBetween(home.linear(), platform.linear()));

    if (plan.status != ThetaPlanStatus::Ok) {
        report.reason = std::string("cable robot: ") + plan.reason;
    } else if (report.legMarginM < 0.0) {
        report.reason = "Stewart platform: a leg is outside its stroke";
    } else if (report.platformOffsetM > config_.stewart.taskSphereRadiusM) {
        report.reason = "Stewart platform: feed outside the task sphere";
    }
    report.feasible = report.reason.empty();
    return report;
}

namespace {

struct AnchorPoint {
    double azimuthRad;
    double zM;
};

std::array<AnchorPoint, kCableCount> anchorPoints(const AnchorLayout& layout) {
    std::array<AnchorPoint, kCableCount> points{};
    for (int k = 0; k < kCableCount; ++k) {
        const double phi = degToRad(layout.towerFirstAzimuthDeg() + 60.0 * k);
        const double sign = (k % 2 == 0) ? 1.0 : -1.0;
        if (layout.family == AnchorFamily::Mirror) {
            const double offset = degToRad(layout.d2Deg) * std::sin(2 * phi) +
                                  degToRad(layout.d3Deg) * std::sin(3 * phi);
            points[k] = {phi + offset,
                         layout.z0M + layout.z1M * std::cos(phi) + layout.z2M * std::cos(2 * phi)};
        } else {
            points[k] = {phi + sign * degToRad(layout.d3Deg), layout.z0M + sign * layout.z1M};
        }
    }
    return points;
}

}  // namespace

bool AnchorLayout::valid(double cabinDiameterM) const {
    for (const AnchorPoint& p : anchorPoints(*this))
        if (p.zM < 0.0 || p.zM > 0.45 * cabinDiameterM) return false;
    return true;
}

std::array<Vec3, kCableCount> AnchorLayout::anchors(double cabinDiameterM) const {
    const double sphereRadius = 0.5 * cabinDiameterM;
    std::array<Vec3, kCableCount> result{};
    const auto points = anchorPoints(*this);
    for (int k = 0; k < kCableCount; ++k) {
        const double z = points[k].zM;
        const double r = std::sqrt(std::max(0.0, sphereRadius * sphereRadius - z * z));
        result[k] = Vec3(r * std::cos(points[k].azimuthRad), r * std::sin(points[k].azimuthRad), z);
    }
    return result;
}

std::vector<FeedTarget> defaultWorkspaceTargets(const ReflectorConfig& reflector,
                                                double zenithStepDeg, double azimuthStepDeg,
                                                double pathSpacingM) {
    std::vector<FeedTarget> targets;
    for (const FocalGridPoint& point : focalSurfaceGrid(reflector, zenithStepDeg, azimuthStepDeg))
        targets.push_back(point.target);
    for (const FeedTarget& t : sampleArc(reflector, ArcPath{}, pathSpacingM)) targets.push_back(t);
    for (const FeedTarget& t : sampleLine(reflector, LinePath{}, pathSpacingM))
        targets.push_back(t);
    return targets;
}

Config withLayout(const Config& base, const AnchorLayout& layout) {
    Config config = base;
    config.towers.firstAzimuthDeg = layout.towerFirstAzimuthDeg();
    const double radius = 0.5 * config.towers.circleDiameterM;
    for (int i = 0; i < kCableCount; ++i) {
        const double a = degToRad(config.towers.firstAzimuthDeg + 60.0 * i);
        config.towers.topsM[i] =
            Vec3(radius * std::cos(a), radius * std::sin(a), config.towers.heightM);
    }
    config.cabin.anchorsM = layout.anchors(config.cabin.diameterM);
    return config;
}

LayoutScore scoreLayout(const Config& base, const AnchorLayout& layout,
                        const std::vector<FeedTarget>& targets) {
    Config config = withLayout(base, layout);
    WorkspaceStudy study(config);
    LayoutScore score;
    score.layout = layout;
    score.total = static_cast<int>(targets.size());
    score.worstTensionMarginN = std::numeric_limits<double>::infinity();
    for (const FeedTarget& target : targets) {
        const TargetReport report = study.evaluate(target);
        if (report.feasible) ++score.feasibleCount;
        const double margin = report.conditionNumber > 0.0
                                  ? report.minTensionN - config.cable.minTensionN
                                  : -config.cable.minTensionN;
        score.worstTensionMarginN = std::min(score.worstTensionMarginN, margin);
        score.worstCondition = std::max(score.worstCondition, report.conditionNumber);
    }
    return score;
}

}  // namespace m3
