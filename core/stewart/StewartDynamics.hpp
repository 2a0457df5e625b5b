#pragma once
// Inverse dynamics of the Stewart platform — the paper's eq. (5), M(q)q'' + C(q,q')q' + G(q) =
// J^T tau, written as the Newton-Euler equations of the moving rigid body (DESIGN §3.4).
//
// Model (what is and is not included):
// - The moving body is the feed platform with the feed (movingMassKg, movingCogM in the
//   platform frame, principal inertia movingInertiaKgM2 about that CoG along the platform axes)
//   plus, per leg, a point mass legMassKg * legMassFractionAtPlatform lumped at the platform
//   joint. The rest of each leg's mass is lumped at its base joint and does not move relative
//   to the base. A leg's own rotational inertia (swinging about its joints) is neglected, so
//   the actuators carry only axial forces; with fraction 0.5 this is the usual "half at each
//   end" lumping.
// - The base frame may be tilted and may accelerate: gravity is given as a vector in the base
//   frame, and the base's linear acceleration enters as apparent gravity g - a_base. The base's
//   own angular velocity and angular acceleration are neglected (the cabin turns slowly).
// - Leg force tau_i > 0 pushes the platform away from the base along n_i (extension).
#include <array>

#include "core/stewart/StewartKinematics.hpp"

namespace m3 {

/// The rigid body that moves with the platform frame, as used by the dynamics.
struct StewartInertia {
    double massKg = 0.0;
    Vec3 cogM = Vec3::Zero();                 ///< platform frame
    Mat3 inertiaAboutCogKgM2 = Mat3::Zero();  ///< platform frame axes, about cogM
    double legMassAtBaseKg = 0.0;             ///< per leg, lumped at its base joint

    /// Platform + feed, plus `legMassFractionAtPlatform` of each leg at its platform joint.
    static StewartInertia fromConfig(const StewartConfig& config, const StewartGeometry& geometry,
                                     double legMassFractionAtPlatform = 0.5);
};

/// Platform motion in the base frame: pose, twist of the platform-frame origin and its
/// derivative (v = dt/dt, a = dv/dt; omega with dR/dt = skew(omega) R, alpha = d omega/dt).
struct StewartMotion {
    Vec6 pose = Vec6::Zero();
    Vec3 velocityMPerS = Vec3::Zero();
    Vec3 angularVelocityRadPerS = Vec3::Zero();
    Vec3 accelerationMPerS2 = Vec3::Zero();
    Vec3 angularAccelerationRadPerS2 = Vec3::Zero();
};

struct StewartDynamicsResult {
    enum class Status { Ok, Singular, InvalidInput };
    Status status = Status::InvalidInput;
    Vec6 legForcesN = Vec6::Zero();  ///< axial, positive pushing
    /// The wrench the platform needs from its legs, J^T tau: force, and moment about the
    /// platform-frame origin, base frame.
    Vec6 platformWrench = Vec6::Zero();
    /// The wrench everything that moves (legs and moving body) puts on the base structure:
    /// the legs' reactions -tau_i n_i at the base joints plus the apparent weight of the leg
    /// mass lumped there. Force (N) and moment about the base-frame origin (N m), base frame.
    /// Excludes the weight of the fixed base structure itself.
    Vec3 reactionForceN = Vec3::Zero();
    Vec3 reactionMomentNm = Vec3::Zero();
};

/// Leg forces and the reaction on the base for the given motion.
/// `gravityInBaseMPerS2`: gravity in the base frame (e.g. R_cabin^T (0, 0, -g)).
/// `baseAccelerationMPerS2`: linear acceleration of the base origin, base frame.
/// Singular when the leg Jacobian is (numerically) singular; InvalidInput for non-finite input.
StewartDynamicsResult inverseDynamics(const StewartGeometry& geometry,
                                      const StewartInertia& inertia, const StewartMotion& motion,
                                      const Vec3& gravityInBaseMPerS2,
                                      const Vec3& baseAccelerationMPerS2 = Vec3::Zero());

}  // namespace m3
