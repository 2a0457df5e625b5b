#include "drivers/sim/plant/PlatformLoad.hpp"

#include <Eigen/LU>
#include <limits>

#include "core/stewart/RotationMath.hpp"

namespace m3::sim {

PlatformLoad::PlatformLoad(const StewartGeometry& geometry, const StewartInertia& moving)
    : geometry_(geometry), inertia_(moving) {
    motion_.pose = geometry.homePose;
}

bool PlatformLoad::reset(const Vec6& trueLegLengthsM) {
    const StewartFkResult fk = forwardKinematics(geometry_, trueLegLengthsM, geometry_.homePose);
    if (fk.status != StewartFkResult::Status::Ok) return false;
    motion_ = StewartMotion{};
    motion_.pose = fk.pose;
    legLengthsM_ = trueLegLengthsM;
    legForcesN_.setZero();
    dynamicForceN_.setZero();
    dynamicMomentNm_.setZero();
    lastGravity_.setConstant(std::numeric_limits<double>::quiet_NaN());
    moving_ = false;
    return true;
}

bool PlatformLoad::update(const Vec6& trueLegLengthsM, const Vec6& legRatesMPerS, double dtS,
                          const Vec3& gravityInBase) {
    const bool legsMove = trueLegLengthsM != legLengthsM_ || legRatesMPerS.any();
    const bool wasMoving = moving_;
    moving_ = legsMove || wasMoving;
    if (!moving_) {
        // At rest: only the leg forces change, with the cabin's attitude; a tilt of 1e-6 rad
        // changes them by 1e-6 of the weight, so they are refreshed only beyond that.
        if ((gravityInBase - lastGravity_).norm() <= 1e-6 * gravityInBase.norm()) return true;
    }
    StewartMotion next = motion_;
    if (legsMove) {
        const StewartFkResult fk =
            forwardKinematics(geometry_, trueLegLengthsM, motion_.pose, 1e-12, 20);
        if (fk.status != StewartFkResult::Status::Ok) {
            ++failures_;
            return false;
        }
        next.pose = fk.pose;
    }
    Vec6 twist = Vec6::Zero();
    if (legRatesMPerS.any()) {
        const Mat6 jacobian = legJacobian(geometry_, next.pose);
        twist = jacobian.partialPivLu().solve(legRatesMPerS);
    }
    const Vec3 velocity = twist.head<3>();
    const Vec3 omega = twist.tail<3>();
    next.accelerationMPerS2 = (velocity - motion_.velocityMPerS) / dtS;
    next.angularAccelerationRadPerS2 = (omega - motion_.angularVelocityRadPerS) / dtS;
    next.velocityMPerS = velocity;
    next.angularVelocityRadPerS = omega;

    const StewartDynamicsResult dynamics = inverseDynamics(geometry_, inertia_, next, gravityInBase);
    if (dynamics.status != StewartDynamicsResult::Status::Ok) {
        ++failures_;
        return false;
    }
    motion_ = next;
    legLengthsM_ = trueLegLengthsM;
    legForcesN_ = dynamics.legForcesN;
    lastGravity_ = gravityInBase;
    // The weight part, exactly as inverseDynamics has it at rest: m g at the moving CoG.
    const Mat3 r = stewart_detail::rotationFromEuler(next.pose[3], next.pose[4], next.pose[5]);
    const Vec3 cog = next.pose.head<3>() + r * inertia_.cogM;
    const Vec3 weight = inertia_.massKg * gravityInBase;
    dynamicForceN_ = dynamics.reactionForceN - weight;
    dynamicMomentNm_ = dynamics.reactionMomentNm - cog.cross(weight);
    // At rest once the legs stand still and the twist has been zero for a step.
    moving_ = legsMove || !twist.isZero(0.0) || !next.accelerationMPerS2.isZero(0.0) ||
              !next.angularAccelerationRadPerS2.isZero(0.0);
    if (!moving_) {
        dynamicForceN_.setZero();
        dynamicMomentNm_.setZero();
    }
    return true;
}

}  // namespace m3::sim
