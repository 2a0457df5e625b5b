#include "core/workspace/WorkspaceStudy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/feed/FeedOrientation.hpp"
#include "core/stewart/StewartKinematics.hpp"

namespace m3 {

WorkspaceStudy::WorkspaceStudy(const Config& config, ThetaMethod method)
    : config_(config), planner_(config, method), stewart_(StewartGeometry::fromConfig(config.stewart)) {}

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
    feedPose.linear() = feedRotation(cabinPose.linear(), target.positionM, config_.reflector.centreM);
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

std::array<Vec3, kCableCount> AnchorLayout::anchors(double cabinDiameterM,
                                                    double towerFirstAzimuthDeg) const {
    const double sphereRadius = 0.5 * cabinDiameterM;
    const std::array<double, kCableCount> offsetsDeg{0.0, offsetADeg, offsetBDeg,
                                                     0.0, -offsetBDeg, -offsetADeg};
    std::array<Vec3, kCableCount> result{};
    for (int k = 0; k < kCableCount; ++k) {
        const bool high = (k % 2 == 0) == evenCablesHigh;
        const double z = high ? highZM : lowZM;
        const double r = std::sqrt(std::max(0.0, sphereRadius * sphereRadius - z * z));
        const double azimuth = degToRad(towerFirstAzimuthDeg + 60.0 * k + offsetsDeg[k]);
        result[k] = Vec3(r * std::cos(azimuth), r * std::sin(azimuth), z);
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
    for (const FeedTarget& t : sampleLine(reflector, LinePath{}, pathSpacingM)) targets.push_back(t);
    return targets;
}

LayoutScore scoreLayout(const Config& base, const AnchorLayout& layout,
                        const std::vector<FeedTarget>& targets) {
    Config config = base;
    config.cabin.anchorsM = layout.anchors(config.cabin.diameterM, config.towers.firstAzimuthDeg);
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
