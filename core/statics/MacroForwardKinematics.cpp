#include "core/statics/MacroForwardKinematics.hpp"

#include <Eigen/LU>
#include <cmath>

namespace m3 {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat36 = Eigen::Matrix<double, 3, 6>;

constexpr int kMaxIterations = 60;
constexpr int kMaxHalvings = 16;
constexpr double kRelativeTolerance = 1e-10;  // of the suspended weight
/// The catenaries are solved to 1e-10 m, which leaves force noise of about EA/L0 x 1e-10 m
/// (~3e-5 N on the 50 m model): when Newton stalls below this looser bound it has converged
/// as far as the cable model allows.
constexpr double kStallTolerance = 1e-7;
/// Largest pose change per Newton step: keeps the catenaries solvable and the linearisation
/// meaningful when the seed is far off.
constexpr double kMaxTranslationStepM = 0.25;
constexpr double kMaxRotationStepRad = 0.1;

struct Evaluation {
    std::array<CableGeometry, kCableCount> geometry;
    std::array<CatenarySolution, kCableCount> catenary;
    Vec3 cogLeverM = Vec3::Zero();
    Vec6 residual = Vec6::Zero();
    double merit = 0.0;  ///< |force|^2 + |moment / 1 m|^2
};

bool evaluate(const CableRobotModel& model, const Vec3& position, const Mat3& rotation,
              const std::array<double, kCableCount>& lengthsM, const ExternalLoad& load,
              const std::array<CatenarySolution, kCableCount>* warm, Evaluation& out) {
    const Vec3 gravityN(0.0, 0.0, -model.weightN());
    out.cogLeverM = rotation * model.cogM;
    Vec3 force = gravityN + load.forceN;
    Vec3 moment = out.cogLeverM.cross(gravityN) + load.torqueNm;
    for (int i = 0; i < kCableCount; ++i) {
        CableGeometry& g = out.geometry[i];
        if (!cableGeometry(position, rotation, model.anchorsM[i], model.towerTopsM[i], g))
            return false;
        out.catenary[i] = solveCatenaryForward(model.cable, g.spanM, g.riseM, lengthsM[i],
                                               warm != nullptr ? &(*warm)[i] : nullptr);
        if (out.catenary[i].status != CatenaryStatus::Ok) return false;
        const Vec3 f = out.catenary[i].horizontalN * g.horizontalUnit +
                       out.catenary[i].verticalBottomN * Vec3::UnitZ();
        force += f;
        moment += g.leverM.cross(f);
    }
    out.residual << force, moment;
    out.merit = out.residual.squaredNorm();
    return std::isfinite(out.merit);
}

/// d(residual)/d(dP, dRotationVector) at an evaluated pose, with the cable forces following
/// the pose through the catenaries' implicit derivatives.
Mat6 jacobian(const CableRobotModel& model, const Evaluation& ev,
              const std::array<double, kCableCount>& lengthsM) {
    const Vec3 gravityN(0.0, 0.0, -model.weightN());
    Mat6 j = Mat6::Zero();
    // (R c) x G: d(R c) = dRot x (R c) = -skew(R c) dRot.
    j.block<3, 3>(3, 3) += skew(gravityN) * skew(ev.cogLeverM);
    Mat3 horizontalProjector = Mat3::Identity();
    horizontalProjector(2, 2) = 0.0;
    for (int i = 0; i < kCableCount; ++i) {
        const CableGeometry& g = ev.geometry[i];
        const CatenarySolution& c = ev.catenary[i];
        const CatenaryEndpoint e =
            catenaryEndpoint(model.cable, c.horizontalN, c.verticalTopN, lengthsM[i]);
        Mat36 dAnchor;  // d p_i / d(dP, dRot)
        dAnchor.leftCols<3>().setIdentity();
        dAnchor.rightCols<3>() = -skew(g.leverM);
        Mat36 dLever = Mat36::Zero();
        dLever.rightCols<3>() = -skew(g.leverM);
        const Eigen::Matrix<double, 1, 6> dSpan = -g.horizontalUnit.transpose() * dAnchor;
        const Eigen::Matrix<double, 1, 6> dRise = -dAnchor.row(2);
        // span(H, V) = l(q), rise(H, V) = h(q) with L0 fixed: K [dH; dV] = [dl; dh].
        const double det = e.dSpan_dH * e.dRise_dV - e.dSpan_dV * e.dRise_dH;
        const Eigen::Matrix<double, 1, 6> dH = (e.dRise_dV * dSpan - e.dSpan_dV * dRise) / det;
        const Eigen::Matrix<double, 1, 6> dV = (-e.dRise_dH * dSpan + e.dSpan_dH * dRise) / det;
        const Mat3 perpendicular =
            horizontalProjector - g.horizontalUnit * g.horizontalUnit.transpose();
        const Mat36 dUnit = -(perpendicular / g.spanM) * dAnchor;
        const Mat36 dForce = g.horizontalUnit * dH + c.horizontalN * dUnit + Vec3::UnitZ() * dV;
        const Vec3 f = c.horizontalN * g.horizontalUnit + c.verticalBottomN * Vec3::UnitZ();
        j.topRows<3>() += dForce;
        j.bottomRows<3>() += -skew(f) * dLever + skew(g.leverM) * dForce;
    }
    return j;
}

void fillCables(const Evaluation& ev, const std::array<double, kCableCount>& lengthsM,
                std::array<CableState, kCableCount>& cables) {
    for (int i = 0; i < kCableCount; ++i) {
        const CableGeometry& g = ev.geometry[i];
        const CatenarySolution& c = ev.catenary[i];
        CableState& s = cables[i];
        s.horizontalN = c.horizontalN;
        s.verticalCabinN = c.verticalBottomN;
        s.tensionCabinN = c.tensionBottomN();
        s.tensionTowerN = c.tensionTopN();
        s.unstretchedLengthM = lengthsM[i];
        s.spanM = g.spanM;
        s.riseM = g.riseM;
        s.anchorGlobalM = g.anchorGlobalM;
        s.forceOnCabinN = c.horizontalN * g.horizontalUnit + c.verticalBottomN * Vec3::UnitZ();
    }
}

}  // namespace

MacroForwardKinematics::MacroForwardKinematics(const Config& config)
    : model_(CableRobotModel::fromConfig(config)) {}

MacroForwardKinematics::MacroForwardKinematics(const CableRobotModel& model) : model_(model) {}

MacroFkResult MacroForwardKinematics::solve(const std::array<double, kCableCount>& lengthsM,
                                            const Vec6& seedPose, const ExternalLoad& load) const {
    MacroFkResult result;
    result.status = StaticsStatus::InvalidPose;
    bool valid = seedPose.allFinite() && load.forceN.allFinite() && load.torqueNm.allFinite();
    for (double l : lengthsM) valid = valid && std::isfinite(l) && l > 0.0;
    if (!valid) return result;

    Vec3 position = seedPose.head<3>();
    Mat3 rotation = rotationXYZ(seedPose[3], seedPose[4], seedPose[5]);
    Evaluation current;
    if (!evaluate(model_, position, rotation, lengthsM, load, nullptr, current)) {
        result.cabinPose = seedPose;
        return result;
    }
    const double tolerance = kRelativeTolerance * model_.weightN();
    Evaluation trial;
    int iteration = 0;
    bool converged = false;
    for (;; ++iteration) {
        if (std::sqrt(current.merit) <= tolerance) {
            converged = true;
            break;
        }
        if (iteration == kMaxIterations) break;
        const Mat6 j = jacobian(model_, current, lengthsM);
        Vec6 step = -j.partialPivLu().solve(current.residual);
        if (!step.allFinite()) break;
        const double translation = step.head<3>().norm();
        const double rotationAngle = step.tail<3>().norm();
        if (translation < 1e-9 && rotationAngle < 1e-9 &&
            std::sqrt(current.merit) <= kStallTolerance * model_.weightN()) {
            converged = true;  // nothing left to gain above the catenaries' noise
            break;
        }
        double alpha = 1.0;
        if (translation > kMaxTranslationStepM) alpha = kMaxTranslationStepM / translation;
        if (rotationAngle * alpha > kMaxRotationStepRad)
            alpha = kMaxRotationStepRad / rotationAngle;
        bool accepted = false;
        for (int k = 0; k < kMaxHalvings; ++k, alpha *= 0.5) {
            const Vec3 trialPosition = position + alpha * step.head<3>();
            const Vec3 turn = alpha * step.tail<3>();
            const double angle = turn.norm();
            const Mat3 trialRotation =
                angle > 0.0 ? Mat3(Eigen::AngleAxisd(angle, turn / angle) * rotation) : rotation;
            if (evaluate(model_, trialPosition, trialRotation, lengthsM, load, &current.catenary,
                         trial) &&
                (trial.merit < current.merit || std::sqrt(trial.merit) <= tolerance)) {
                position = trialPosition;
                rotation = trialRotation;
                current = trial;
                accepted = true;
                break;
            }
        }
        if (!accepted) {
            converged = std::sqrt(current.merit) <= kStallTolerance * model_.weightN();
            break;
        }
    }

    result.status = converged ? StaticsStatus::Ok : StaticsStatus::NoConvergence;
    result.iterations = iteration;
    result.residual = std::sqrt(current.merit);
    result.cabinPose << position, eulerXYZ(rotation);
    fillCables(current, lengthsM, result.cables);
    return result;
}

}  // namespace m3
