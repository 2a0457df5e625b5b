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
    previousPose_ = fk.pose;
    rotation_ = stewart_detail::rotationFromEuler(fk.pose[3], fk.pose[4], fk.pose[5]);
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
        // At rest the reaction is the platform's weight, which the plant applies exactly at
        // every substep; only the leg forces change with the cabin's attitude, by about the
        // tilt times the platform's weight (3 mN at 1e-4 rad), so they are refreshed only when
        // the attitude has changed by more than that.
        if ((gravityInBase - lastGravity_).norm() <= 1e-4 * gravityInBase.norm()) return true;
    }
    StewartMotion next = motion_;
    if (legsMove) {
        // Seeded by linear extrapolation of the last two poses: one Newton step then suffices.
        const Vec6 seed = wasMoving ? Vec6(2.0 * motion_.pose - previousPose_) : motion_.pose;
        const StewartFkResult fk = forwardKinematics(geometry_, trueLegLengthsM, seed, 1e-12, 20);
        if (fk.status != StewartFkResult::Status::Ok) {
            ++failures_;
            return false;
        }
        next.pose = fk.pose;
    }
    // Twist by finite differences of the pose over the step; the angular velocity from the
    // skew part of R_new R_old^T, (sin a / a) of the rotation vector: exact to a^2/6 ~ 1e-8 at
    // the legs' 0.3 m/s.
    const Mat3 rNew = stewart_detail::rotationFromEuler(next.pose[3], next.pose[4], next.pose[5]);
    Vec3 velocity = Vec3::Zero();
    Vec3 omega = Vec3::Zero();
    if (legsMove) {  // else exactly at rest (R R^T is not exactly symmetric in rounding)
        const Mat3 s = rNew * rotation_.transpose();
        velocity = (next.pose.head<3>() - motion_.pose.head<3>()) / dtS;
        omega = 0.5 * Vec3(s(2, 1) - s(1, 2), s(0, 2) - s(2, 0), s(1, 0) - s(0, 1)) / dtS;
    }
    next.accelerationMPerS2 = (velocity - motion_.velocityMPerS) / dtS;
    next.angularAccelerationRadPerS2 = (omega - motion_.angularVelocityRadPerS) / dtS;
    next.velocityMPerS = velocity;
    next.angularVelocityRadPerS = omega;

    const StewartDynamicsResult dynamics =
        inverseDynamics(geometry_, inertia_, next, gravityInBase);
    if (dynamics.status != StewartDynamicsResult::Status::Ok) {
        ++failures_;
        return false;
    }
    previousPose_ = motion_.pose;
    motion_ = next;
    rotation_ = rNew;
    legLengthsM_ = trueLegLengthsM;
    legForcesN_ = dynamics.legForcesN;
    lastGravity_ = gravityInBase;
    // The weight part, exactly as inverseDynamics has it at rest: m g at the moving CoG.
    const Vec3 cog = next.pose.head<3>() + rNew * inertia_.cogM;
    const Vec3 weight = inertia_.massKg * gravityInBase;
    dynamicForceN_ = dynamics.reactionForceN - weight;
    dynamicMomentNm_ = dynamics.reactionMomentNm - cog.cross(weight);
    // At rest once the legs stand still and the twist has been zero for a step.
    moving_ = legsMove || !velocity.isZero(0.0) || !omega.isZero(0.0) ||
              !next.accelerationMPerS2.isZero(0.0) || !next.angularAccelerationRadPerS2.isZero(0.0);
    if (!moving_) {
        dynamicForceN_.setZero();
        dynamicMomentNm_.setZero();
    }
    return true;
}

}  // namespace m3::sim
