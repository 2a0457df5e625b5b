#include "ui/scene/SceneBuilder.hpp"

#include <algorithm>
#include <cmath>

#include "core/statics/CabinStatics.hpp"
#include "core/stewart/StewartKinematics.hpp"

namespace m3::ui {

Polyline sampleCatenary(const CatenaryCable& cable, const Vec3& anchorM, const Vec3& towerTopM,
                        double horizontalN, double verticalTopN, double unstretchedLengthM,
                        int samples) {
    Polyline points;
    samples = std::max(samples, 2);
    points.reserve(static_cast<std::size_t>(samples));
    Vec3 horizontal(towerTopM.x() - anchorM.x(), towerTopM.y() - anchorM.y(), 0.0);
    const double span = horizontal.norm();
    if (span > 0.0) horizontal /= span;
    const double w = cable.weightNPerM;
    const double ea = cable.axialStiffnessN;
    const double h = horizontalN;
    const double l0 = unstretchedLengthM;
    const double vBottom = verticalTopN - w * l0;  // vertical tension component at the anchor
    const double asinhBottom = std::asinh(vBottom / h);
    const double rootBottom = std::hypot(h, vBottom);
    for (int k = 0; k < samples; ++k) {
        // Lagrangian coordinate: unstretched arc length from the anchor.
        const double s = (k == samples - 1) ? l0 : l0 * k / (samples - 1);
        const double v = vBottom + w * s;
        const double x = h * s / ea + (h / w) * (std::asinh(v / h) - asinhBottom);
        const double z = (vBottom * s + 0.5 * w * s * s) / ea + (std::hypot(h, v) - rootBottom) / w;
        points.push_back(anchorM + x * horizontal + z * Vec3::UnitZ());
    }
    return points;
}

namespace {

SceneCable chord(const Vec3& anchor, const Vec3& top, const CableRobotModel& model) {
    SceneCable c;
    c.points = {anchor, top};
    c.minTensionN = model.minTensionN;
    c.maxTensionN = model.maxTensionN;
    c.valid = false;
    return c;
}

}  // namespace

std::array<SceneCable, kCableCount> buildCables(
    const CableRobotModel& model, const Vec6& cabinPose,
    const std::optional<std::array<double, kCableCount>>& lengthsM,
    const std::array<CatenaryCable, kCableCount>* perCable) {
    std::array<SceneCable, kCableCount> cables{};
    const Mat3 rotation = rotationXYZ(cabinPose[3], cabinPose[4], cabinPose[5]);
    const Vec3 position = cabinPose.head<3>();
    if (lengthsM) {
        for (int i = 0; i < kCableCount; ++i) {
            CableGeometry g;
            const Vec3& top = model.towerTopsM[i];
            if (!cableGeometry(position, rotation, model.anchorsM[i], top, g)) {
                cables[i] = chord(position + rotation * model.anchorsM[i], top, model);
                continue;
            }
            const double l0 = (*lengthsM)[i];
            const CatenaryCable& cable = perCable ? (*perCable)[i] : model.cable;
            const CatenarySolution sol = solveCatenaryForward(cable, g.spanM, g.riseM, l0);
            if (sol.status != CatenaryStatus::Ok) {
                cables[i] = chord(g.anchorGlobalM, top, model);
                continue;
            }
            SceneCable& c = cables[i];
            c.points =
                sampleCatenary(cable, g.anchorGlobalM, top, sol.horizontalN, sol.verticalTopN, l0);
            c.tensionN = sol.tensionBottomN();
            c.towerTensionN = sol.tensionTopN();
            c.minTensionN = model.minTensionN;
            c.maxTensionN = model.maxTensionN;
            c.valid = true;
        }
        return cables;
    }
    const CabinStatics statics(model);
    const StaticsResult result = statics.solve(cabinPose);
    for (int i = 0; i < kCableCount; ++i) {
        const Vec3 anchor = position + rotation * model.anchorsM[i];
        const Vec3& top = model.towerTopsM[i];
        const CableState& s = result.cables[i];
        if (result.status != StaticsStatus::Ok || s.unstretchedLengthM <= 0.0) {
            cables[i] = chord(anchor, top, model);
            cables[i].tensionN = s.tensionCabinN;
            continue;
        }
        SceneCable& c = cables[i];
        const double vTop = s.verticalCabinN + model.cable.weightNPerM * s.unstretchedLengthM;
        c.points = sampleCatenary(model.cable, s.anchorGlobalM, top, s.horizontalN, vTop,
                                  s.unstretchedLengthM);
        c.tensionN = s.tensionCabinN;
        c.towerTensionN = s.tensionTowerN;
        c.minTensionN = model.minTensionN;
        c.maxTensionN = model.maxTensionN;
        c.valid = true;
    }
    return cables;
}

SceneBuilder::SceneBuilder(const Config& config)
    : config_(config),
      model_(CableRobotModel::fromConfig(config)),
      stewart_(StewartGeometry::fromConfig(config.stewart)) {}

SceneState SceneBuilder::build(const SceneInput& input, const TruthInput* truth) const {
    SceneState state;
    const Config& c = config_;
    for (int i = 0; i < kCableCount; ++i) {
        state.towerTopsM[i] = c.towers.topsM[i];
        state.towerFeetM[i] = Vec3(c.towers.topsM[i].x(), c.towers.topsM[i].y(), 0.0);
    }
    state.reflectorRadiusM = c.reflector.radiusM;
    state.reflectorCentreM = c.reflector.centreM;
    // The dish stays inside the tower circle and below its centre of curvature's equator.
    state.reflectorApertureRadiusM = std::min(0.9 * 0.5 * c.towers.circleDiameterM,
                                              c.reflector.radiusM * std::sin(degToRad(60.0)));
    state.focalRadiusM = c.reflector.focalRadiusM();
    state.maxZenithDeg = c.reflector.maxZenithDeg;
    state.cabinDiameterM = c.cabin.diameterM;

    state.cabinPose = input.cabinPose;
    state.cabin = poseToTransform(input.cabinPose);
    state.cables = buildCables(model_, input.cabinPose, input.cableLengthsM);
    if (truth)
        state.truthCables = buildCables(truth->model, truth->cabinPose, truth->cableLengthsM,
                                        truth->cables ? &*truth->cables : nullptr);

    // The Stewart platform: base frame fixed in the cabin, platform pose by FK (or home).
    Vec6 platformPose = stewart_.homePose;
    if (input.legLengthsM) {
        const StewartFkResult fk =
            forwardKinematics(stewart_, *input.legLengthsM, stewart_.homePose);
        if (fk.status == StewartFkResult::Status::Ok) platformPose = fk.pose;
    }
    Transform base = Transform::Identity();
    base.translation() = c.stewart.baseOriginInCabinM;
    const Transform baseInG = state.cabin * base;
    const Transform platformInBase = poseToTransform(platformPose);
    const Transform platformInG = baseInG * platformInBase;
    const Vec6 legs = inverseKinematics(stewart_, platformPose);
    SceneStewart& st = state.stewart;
    for (int i = 0; i < kLegCount; ++i) {
        st.baseJointsM[i] = baseInG * stewart_.baseJointsM[i];
        st.platformJointsM[i] = platformInG * stewart_.platformJointsM[i];
        st.legLengthsM[i] = legs[i];
    }
    st.legMinM = stewart_.legMinM;
    st.legMaxM = stewart_.legMaxM;
    st.platform = platformInG;
    st.platformRadiusM = 0.5 * c.stewart.platformJointCircleDiameterM;

    state.feedPositionM = platformInG.translation();
    state.feedAxis = platformInG.linear().col(2).normalized();
    state.desiredFeedPositionM = input.desiredFeedPositionM;
    state.desiredFeedAxis = input.desiredFeedAxis;
    state.pathAheadM = input.pathAheadM;
    state.pathTravelledM = input.pathTravelledM;
    return state;
}

}  // namespace m3::ui
