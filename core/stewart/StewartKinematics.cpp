#include "core/stewart/StewartKinematics.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "core/stewart/RotationMath.hpp"

namespace m3 {

using stewart_detail::expRotation;
using stewart_detail::rotationFromEuler;

Vec6 inverseKinematics(const StewartGeometry& geometry, const Vec6& pose) {
    const Mat3 r = rotationFromEuler(pose[3], pose[4], pose[5]);
    const Vec3 t = pose.head<3>();
    Vec6 lengths;
    for (int i = 0; i < kLegCount; ++i)
        lengths[i] = (t + r * geometry.platformJointsM[i] - geometry.baseJointsM[i]).norm();
    return lengths;
}

namespace {

/// Lengths minus targets, and the Jacobian, at (t, R).
void residualAndJacobian(const StewartGeometry& geometry, const Vec3& t, const Mat3& r,
                         const Vec6& targetsM, Vec6& residual, Mat6& jacobian) {
    for (int i = 0; i < kLegCount; ++i) {
        const Vec3 arm = r * geometry.platformJointsM[i];
        const Vec3 leg = t + arm - geometry.baseJointsM[i];
        const double length = leg.norm();
        const Vec3 unit = leg / length;
        residual[i] = length - targetsM[i];
        jacobian.block<1, 3>(i, 0) = unit.transpose();
        jacobian.block<1, 3>(i, 3) = arm.cross(unit).transpose();
    }
}

}  // namespace

Mat6 legJacobian(const StewartGeometry& geometry, const Vec6& pose) {
    Vec6 unusedResidual;
    Mat6 jacobian;
    residualAndJacobian(geometry, pose.head<3>(), rotationFromEuler(pose[3], pose[4], pose[5]),
                        Vec6::Zero(), unusedResidual, jacobian);
    return jacobian;
}

StewartFkResult forwardKinematics(const StewartGeometry& geometry, const Vec6& legLengthsM,
                                  const Vec6& seedPose, double toleranceM, int maxIterations) {
    StewartFkResult result;
    result.pose = seedPose;
    const bool lengthsValid = legLengthsM.allFinite() && (legLengthsM.array() > 0.0).all();
    if (!lengthsValid || !seedPose.allFinite() || !(toleranceM > 0.0) || maxIterations < 0) {
        result.status = StewartFkResult::Status::InvalidInput;
        return result;
    }

    Vec3 t = seedPose.head<3>();
    Mat3 r = rotationFromEuler(seedPose[3], seedPose[4], seedPose[5]);
    Vec6 residual;
    Mat6 jacobian;
    result.status = StewartFkResult::Status::NoConvergence;
    for (int iteration = 0;; ++iteration) {
        residualAndJacobian(geometry, t, r, legLengthsM, residual, jacobian);
        result.iterations = iteration;
        if (!residual.allFinite()) {
            result.residualM = std::numeric_limits<double>::infinity();
            break;
        }
        result.residualM = residual.cwiseAbs().maxCoeff();
        if (result.residualM <= toleranceM) {
            result.status = StewartFkResult::Status::Ok;
            break;
        }
        if (iteration == maxIterations) break;
        const Eigen::PartialPivLU<Mat6> lu(jacobian);
        const Vec6 step = -lu.solve(residual);
        if (!step.allFinite()) break;  // singular Jacobian
        t += step.head<3>();
        r = expRotation(step.tail<3>()) * r;
    }
    result.pose.head<3>() = t;
    result.pose.tail<3>() = eulerXYZ(r);
    return result;
}

}  // namespace m3
