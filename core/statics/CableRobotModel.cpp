#include "core/statics/CableRobotModel.hpp"

#include <cmath>

namespace m3 {

CableRobotModel CableRobotModel::fromConfig(const Config& config) {
    CableRobotModel model;
    model.towerTopsM = config.towers.topsM;
    model.anchorsM = config.cabin.anchorsM;
    model.suspendedMassKg = config.suspendedMassKg();
    model.gravityMPerS2 = config.gravityMPerS2;
    model.cogM = config.suspendedCogM();
    model.cable = CatenaryCable{config.cableWeightNPerM(), config.cable.axialStiffnessN};
    model.minTensionN = config.cable.minTensionN;
    model.maxTensionN = config.cable.maxTensionN;
    model.maxConditionNumber = config.planner.maxConditionNumber;
    return model;
}

bool cableGeometry(const Vec3& positionM, const Mat3& rotation, const Vec3& anchorCabinM,
                   const Vec3& towerTopM, CableGeometry& out) {
    out.leverM = rotation * anchorCabinM;
    out.anchorGlobalM = positionM + out.leverM;
    const Vec3 toTop = towerTopM - out.anchorGlobalM;
    out.spanM = std::sqrt(toTop.x() * toTop.x() + toTop.y() * toTop.y());
    out.riseM = toTop.z();
    out.chordM = toTop.norm();
    if (!std::isfinite(out.chordM) || !(out.spanM >= kMinSpanM)) return false;
    out.horizontalUnit = Vec3(toTop.x() / out.spanM, toTop.y() / out.spanM, 0.0);
    return true;
}

}  // namespace m3
