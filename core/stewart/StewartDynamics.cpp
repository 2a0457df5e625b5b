#include "core/stewart/StewartDynamics.hpp"

#include <Eigen/LU>

#include "core/stewart/RotationMath.hpp"

namespace m3 {

StewartInertia StewartInertia::fromConfig(const StewartConfig& config,
                                          const StewartGeometry& geometry,
                                          double legMassFractionAtPlatform) {
    StewartInertia inertia;
    const double legTopKg = config.legMassKg * legMassFractionAtPlatform;
    inertia.legMassAtBaseKg = config.legMassKg - legTopKg;
    inertia.massKg = config.movingMassKg + kLegCount * legTopKg;
    Vec3 moment = config.movingMassKg * config.movingCogM;
    for (const Vec3& joint : geometry.platformJointsM) moment += legTopKg * joint;
    inertia.cogM = inertia.massKg > 0.0 ? Vec3(moment / inertia.massKg) : config.movingCogM;

    // Parallel-axis theorem: I_c = I_own + m (|d|^2 I - d d^T), d from the combined CoG.
    const auto shifted = [](double massKg, const Vec3& d) {
        return Mat3(massKg * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
    };
    inertia.inertiaAboutCogKgM2 = Mat3(config.movingInertiaKgM2.asDiagonal()) +
                                  shifted(config.movingMassKg, config.movingCogM - inertia.cogM);
    for (const Vec3& joint : geometry.platformJointsM)
        inertia.inertiaAboutCogKgM2 += shifted(legTopKg, joint - inertia.cogM);
    return inertia;
}

StewartDynamicsResult inverseDynamics(const StewartGeometry& geometry,
                                      const StewartInertia& inertia, const StewartMotion& motion,
                                      const Vec3& gravityInBaseMPerS2,
                                      const Vec3& baseAccelerationMPerS2) {
    StewartDynamicsResult result;
    const bool finite = motion.pose.allFinite() && motion.velocityMPerS.allFinite() &&
                        motion.angularVelocityRadPerS.allFinite() &&
                        motion.accelerationMPerS2.allFinite() &&
                        motion.angularAccelerationRadPerS2.allFinite() &&
                        gravityInBaseMPerS2.allFinite() && baseAccelerationMPerS2.allFinite();
    if (!finite) return result;

    const Mat3 r =
        stewart_detail::rotationFromEuler(motion.pose[3], motion.pose[4], motion.pose[5]);
    const Vec3& omega = motion.angularVelocityRadPerS;
    const Vec3& alpha = motion.angularAccelerationRadPerS2;
    const Vec3 apparentGravity = gravityInBaseMPerS2 - baseAccelerationMPerS2;

    // Newton: the legs supply m (a_c - g); a_c from rigid-body kinematics of the CoG arm rc.
    const Vec3 rc = r * inertia.cogM;
    const Vec3 cogAcceleration =
        motion.accelerationMPerS2 + alpha.cross(rc) + omega.cross(omega.cross(rc));
    const Vec3 force = inertia.massKg * (cogAcceleration - apparentGravity);
    // Euler about the CoG, then moved to the platform origin (where J^T measures moments).
    const Mat3 inertiaInBase = r * inertia.inertiaAboutCogKgM2 * r.transpose();
    const Vec3 momentAboutCog = inertiaInBase * alpha + omega.cross(inertiaInBase * omega);
    result.platformWrench << force, momentAboutCog + rc.cross(force);

    const Mat6 jacobian = legJacobian(geometry, motion.pose);
    const Eigen::FullPivLU<Mat6> lu(jacobian.transpose());
    if (!lu.isInvertible()) {
        result.status = StewartDynamicsResult::Status::Singular;
        return result;
    }
    result.legForcesN = lu.solve(result.platformWrench);

    const Vec3 lumpedWeight = inertia.legMassAtBaseKg * apparentGravity;
    result.reactionForceN.setZero();
    result.reactionMomentNm.setZero();
    for (int i = 0; i < kLegCount; ++i) {
        const Vec3 onBase =
            -result.legForcesN[i] * jacobian.block<1, 3>(i, 0).transpose() + lumpedWeight;
        result.reactionForceN += onBase;
        result.reactionMomentNm += geometry.baseJointsM[i].cross(onBase);
    }
    result.status = StewartDynamicsResult::Status::Ok;
    return result;
}

}  // namespace m3
