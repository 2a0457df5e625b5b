// Inverse dynamics of the Stewart platform (eq. 5, DESIGN §3.4): statics by hand, symmetry,
// scaling, and consistency with momentum and energy computed independently along a trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <new>

#include "core/stewart/StewartDynamics.hpp"

#include "tests/core/AllocationCounter.hpp"

namespace m3 {
namespace {

constexpr double kG = 9.80665;
const Vec3 kGravity(0.0, 0.0, -kG);

StewartConfig modelConfig() {
    StewartConfig config;
    config.homePose << 0.0, 0.0, -0.630, 0.0, 0.0, 0.0;
    deriveStewartGeometry(config);
    return config;
}

struct Model {
    StewartConfig config = modelConfig();
    StewartGeometry geometry = StewartGeometry::fromConfig(config);
    StewartInertia inertia = StewartInertia::fromConfig(config, geometry);
};

/// Leg unit vectors and platform joints in the base frame, computed here from the transform.
struct Legs {
    std::array<Vec3, kLegCount> unit;
    std::array<Vec3, kLegCount> platformJoint;
};

Legs legsAt(const StewartGeometry& g, const Vec6& pose) {
    const Transform t = poseToTransform(pose);
    Legs legs;
    for (int i = 0; i < kLegCount; ++i) {
        legs.platformJoint[i] = t * g.platformJointsM[i];
        legs.unit[i] = (legs.platformJoint[i] - g.baseJointsM[i]).normalized();
    }
    return legs;
}

Vec6 tiltedPose() {
    Vec6 pose = modelConfig().homePose;
    pose.head<3>() += Vec3(0.021, -0.013, 0.017);
    pose.tail<3>() << degToRad(6.0), degToRad(-4.0), degToRad(9.0);
    return pose;
}

TEST(StewartDynamics, LumpedInertiaFromConfig) {
    const Model m;
    // 12 kg platform + 6 x 2.75 kg (half of each 5.5 kg leg) at the platform joints.
    EXPECT_NEAR(m.inertia.massKg, 12.0 + 6.0 * 2.75, 1e-12);
    EXPECT_NEAR(m.inertia.legMassAtBaseKg, 2.75, 1e-12);
    // Joints at z = 0 on the axis' circle: CoG on the axis at 12 (-0.05) / 28.5.
    EXPECT_NEAR(m.inertia.cogM.head<2>().norm(), 0.0, 1e-15);
    EXPECT_NEAR(m.inertia.cogM.z(), 12.0 * -0.05 / 28.5, 1e-15);
    // Izz: 0.5 + 16.5 kg at r = 0.14 m (all on the axis' circle, CoG on the axis).
    EXPECT_NEAR(m.inertia.inertiaAboutCogKgM2(2, 2), 0.5 + 16.5 * 0.14 * 0.14, 1e-12);
}

TEST(StewartDynamics, HoverAtHomeCarriesTheMovingWeightByHand) {
    const Model m;
    StewartMotion motion;
    motion.pose = m.config.homePose;
    const StewartDynamicsResult r = inverseDynamics(m.geometry, m.inertia, motion, kGravity);
    ASSERT_EQ(r.status, StewartDynamicsResult::Status::Ok);
    // Six equal legs, each carrying a sixth of the weight along its slope n_z = rise / length.
    const double legM = 0.5271;
    const double rise = m.config.baseJointZM - (-0.630);
    const double expected = m.inertia.massKg * kG / (6.0 * (-rise / legM));  // n_z < 0: down
    for (int i = 0; i < kLegCount; ++i) EXPECT_NEAR(r.legForcesN[i], expected, 1e-9);
    // The platform hangs: the legs pull (negative, tension).
    EXPECT_LT(r.legForcesN[0], 0.0);
}

TEST(StewartDynamics, StaticEquilibriumAtATiltedPose) {
    const Model m;
    StewartMotion motion;
    motion.pose = tiltedPose();
    const StewartDynamicsResult r = inverseDynamics(m.geometry, m.inertia, motion, kGravity);
    ASSERT_EQ(r.status, StewartDynamicsResult::Status::Ok);
    const Legs legs = legsAt(m.geometry, motion.pose);
    const Vec3 cog = poseToTransform(motion.pose) * m.inertia.cogM;
    Vec3 force = Vec3::Zero();
    Vec3 momentAboutCog = Vec3::Zero();
    for (int i = 0; i < kLegCount; ++i) {
        force += r.legForcesN[i] * legs.unit[i];
        momentAboutCog += (legs.platformJoint[i] - cog).cross(r.legForcesN[i] * legs.unit[i]);
    }
    EXPECT_NEAR(force.z(), m.inertia.massKg * kG, 1e-9);
    EXPECT_NEAR(force.head<2>().norm(), 0.0, 1e-9);
    EXPECT_NEAR(momentAboutCog.norm(), 0.0, 1e-9);
}

TEST(StewartDynamics, ReactionAtRestIsTheWeightAtItsCog) {
    Model m;
    m.config.legMassKg = 0.0;  // only the rigid moving part
    m.inertia = StewartInertia::fromConfig(m.config, m.geometry);
    StewartMotion motion;
    motion.pose = tiltedPose();
    // A tilted cabin: gravity seen in the base frame is turned.
    const Vec3 gravity = rotationXYZ(degToRad(12.0), degToRad(-7.0), 0.3).transpose() * kGravity;
    const StewartDynamicsResult r = inverseDynamics(m.geometry, m.inertia, motion, gravity);
    ASSERT_EQ(r.status, StewartDynamicsResult::Status::Ok);
    const Vec3 cog = poseToTransform(motion.pose) * m.config.movingCogM;
    const Vec3 weight = m.config.movingMassKg * gravity;
    EXPECT_LT((r.reactionForceN - weight).norm(), 1e-9);
    EXPECT_LT((r.reactionMomentNm - cog.cross(weight)).norm(), 1e-9);
}

TEST(StewartDynamics, ReactionIncludesTheLegMassLumpedAtTheBase) {
    const Model m;
    StewartMotion motion;
    motion.pose = tiltedPose();
    const StewartDynamicsResult r = inverseDynamics(m.geometry, m.inertia, motion, kGravity);
    // Everything that moves: platform, feed and all six legs (half at each end).
    const double totalKg = 12.0 + 6.0 * 5.5;
    EXPECT_NEAR(r.reactionForceN.z(), -totalKg * kG, 1e-9);
    const Vec3 cog = poseToTransform(motion.pose) * m.inertia.cogM;
    Vec3 moment = cog.cross(m.inertia.massKg * kGravity);
    for (const Vec3& b : m.geometry.baseJointsM) moment += b.cross(2.75 * kGravity);
    EXPECT_LT((r.reactionMomentNm - moment).norm(), 1e-9);
}

TEST(StewartDynamics, PureVerticalAccelerationScalesTheForces) {
    const Model m;
    StewartMotion motion;
    motion.pose = tiltedPose();
    const Vec6 atRest = inverseDynamics(m.geometry, m.inertia, motion, kGravity).legForcesN;
    for (double a : {-3.0, 2.0, 5.5}) {
        motion.accelerationMPerS2 = Vec3(0.0, 0.0, a);
        const Vec6 accelerating =
            inverseDynamics(m.geometry, m.inertia, motion, kGravity).legForcesN;
        EXPECT_LT((accelerating - atRest * (kG + a) / kG).cwiseAbs().maxCoeff(), 1e-9);
    }
}

TEST(StewartDynamics, BaseAccelerationActsAsApparentGravity) {
    const Model m;
    StewartMotion still;
    still.pose = tiltedPose();
    const Vec3 baseAccel(0.4, -0.2, 1.5);
    const StewartDynamicsResult onBase =
        inverseDynamics(m.geometry, m.inertia, still, kGravity, baseAccel);
    StewartMotion moving = still;
    moving.accelerationMPerS2 = baseAccel;  // same absolute motion, base at rest
    const StewartDynamicsResult inPlatform =
        inverseDynamics(m.geometry, m.inertia, moving, kGravity);
    EXPECT_LT((onBase.legForcesN - inPlatform.legForcesN).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(StewartDynamics, ThreeFoldAndMirrorSymmetricMotionGivesSymmetricForces) {
    const Model m;
    // At home the six legs are alike.
    StewartMotion motion;
    motion.pose = m.config.homePose;
    motion.velocityMPerS = Vec3(0.0, 0.0, 0.1);
    motion.angularVelocityRadPerS = Vec3(0.0, 0.0, 0.7);
    motion.accelerationMPerS2 = Vec3(0.0, 0.0, 1.2);
    motion.angularAccelerationRadPerS2 = Vec3(0.0, 0.0, -2.0);
    Vec6 tau = inverseDynamics(m.geometry, m.inertia, motion, kGravity).legForcesN;
    // Turning about the axis keeps the three-fold symmetry (legs 1, 3, 5 and 2, 4, 6).
    EXPECT_NEAR(tau[0], tau[2], 1e-9);
    EXPECT_NEAR(tau[0], tau[4], 1e-9);
    EXPECT_NEAR(tau[1], tau[3], 1e-9);
    EXPECT_NEAR(tau[1], tau[5], 1e-9);
    EXPECT_GT(std::abs(tau[0] - tau[1]), 1e-3);  // yaw acceleration splits the two families

    // A motion symmetric about the XZ plane (y -> -y): translation in x and z, rotation about y.
    motion.pose[0] += 0.02;
    motion.pose[4] = degToRad(5.0);
    motion.velocityMPerS = Vec3(0.1, 0.0, -0.05);
    motion.angularVelocityRadPerS = Vec3(0.0, 0.6, 0.0);
    motion.accelerationMPerS2 = Vec3(1.5, 0.0, 0.7);
    motion.angularAccelerationRadPerS2 = Vec3(0.0, -3.0, 0.0);
    tau = inverseDynamics(m.geometry, m.inertia, motion, kGravity).legForcesN;
    const int partner[6] = {1, 0, 5, 4, 3, 2};
    for (int i = 0; i < kLegCount; ++i) EXPECT_NEAR(tau[partner[i]], tau[i], 1e-9);
}

// A smooth trajectory with analytic twist: t(s) and Euler angles (psi, phi, theta)(s).
struct Trajectory {
    Vec6 home = modelConfig().homePose;
    Vec6 pose(double s) const {
        Vec6 p = home;
        p.head<3>() +=
            Vec3(0.03 * std::sin(2.0 * s), 0.02 * std::cos(3.0 * s), 0.01 * std::sin(5.0 * s));
        p.tail<3>() << 0.1 * std::sin(1.3 * s), 0.08 * std::cos(1.7 * s), 0.12 * std::sin(0.9 * s);
        return p;
    }
    Vec3 velocity(double s) const {
        return {0.06 * std::cos(2.0 * s), -0.06 * std::sin(3.0 * s), 0.05 * std::cos(5.0 * s)};
    }
    Vec3 acceleration(double s) const {
        return {-0.12 * std::sin(2.0 * s), -0.18 * std::cos(3.0 * s), -0.25 * std::sin(5.0 * s)};
    }
    // omega = psi' e_x + phi' Rx(psi) e_y + theta' Rx(psi) Ry(phi) e_z for R = Rx Ry Rz.
    Vec3 omega(double s) const {
        const Vec6 p = pose(s);
        const double psiDot = 0.13 * std::cos(1.3 * s);
        const double phiDot = -0.136 * std::sin(1.7 * s);
        const double thetaDot = 0.108 * std::cos(0.9 * s);
        return psiDot * Vec3::UnitX() + phiDot * rotationXYZ(p[3], 0.0, 0.0).col(1) +
               thetaDot * rotationXYZ(p[3], p[4], 0.0).col(2);
    }
    StewartMotion motion(double s) const {
        const double h = 1e-5;
        StewartMotion m;
        m.pose = pose(s);
        m.velocityMPerS = velocity(s);
        m.accelerationMPerS2 = acceleration(s);
        m.angularVelocityRadPerS = omega(s);
        m.angularAccelerationRadPerS2 = (omega(s + h) - omega(s - h)) / (2.0 * h);
        return m;
    }
};

TEST(StewartDynamics, TrajectoryTwistIsConsistent) {
    // Guards the test's own analytic twist: dR/ds R^T = skew(omega).
    const Trajectory traj;
    const double s = 0.7, h = 1e-6;
    const Vec6 a = traj.pose(s + h), b = traj.pose(s - h);
    const Mat3 rDot = (rotationXYZ(a[3], a[4], a[5]) - rotationXYZ(b[3], b[4], b[5])) / (2.0 * h);
    const Vec6 p = traj.pose(s);
    const Mat3 w = rDot * rotationXYZ(p[3], p[4], p[5]).transpose();
    EXPECT_LT((w - skew(traj.omega(s))).norm(), 1e-8);
}

TEST(StewartDynamics, PowerOfTheLegsEqualsTheRateOfEnergy) {
    // d/dt (kinetic + potential energy of the moving body) = sum tau_i dL_i/dt, with the
    // energy and dL/dt computed here from the trajectory, not from the dynamics' formulas.
    const Model m;
    const Trajectory traj;
    const auto energy = [&](double s) {
        const StewartMotion mo = traj.motion(s);
        const Mat3 r = rotationXYZ(mo.pose[3], mo.pose[4], mo.pose[5]);
        const Vec3 arm = r * m.inertia.cogM;
        const Vec3 cogVelocity = mo.velocityMPerS + mo.angularVelocityRadPerS.cross(arm);
        const Mat3 inertia = r * m.inertia.inertiaAboutCogKgM2 * r.transpose();
        const Vec3& w = mo.angularVelocityRadPerS;
        return 0.5 * m.inertia.massKg * cogVelocity.squaredNorm() + 0.5 * w.dot(inertia * w) -
               m.inertia.massKg * kGravity.dot(mo.pose.head<3>() + arm);
    };
    for (double s : {0.0, 0.4, 1.1, 2.5}) {
        const double h = 1e-5;
        const double energyRate = (energy(s + h) - energy(s - h)) / (2.0 * h);
        const Vec6 legRates = (inverseKinematics(m.geometry, traj.pose(s + h)) -
                               inverseKinematics(m.geometry, traj.pose(s - h))) /
                              (2.0 * h);
        const StewartDynamicsResult r =
            inverseDynamics(m.geometry, m.inertia, traj.motion(s), kGravity);
        ASSERT_EQ(r.status, StewartDynamicsResult::Status::Ok);
        EXPECT_NEAR(r.legForcesN.dot(legRates), energyRate, 1e-6) << "s = " << s;
        // And the twist form of the same balance: tau . dL/dt = F . v + M . omega.
        const StewartMotion mo = traj.motion(s);
        EXPECT_NEAR(r.legForcesN.dot(legRates),
                    r.platformWrench.head<3>().dot(mo.velocityMPerS) +
                        r.platformWrench.tail<3>().dot(mo.angularVelocityRadPerS),
                    1e-6);
    }
}

TEST(StewartDynamics, LegForcesChangeTheMomentaAsNewtonAndEulerSay) {
    // dp/dt = sum of leg forces + m g and dH_c/dt = sum of their moments about the CoG, with
    // p = m v_c and H_c = I omega differentiated numerically along the trajectory.
    const Model m;
    const Trajectory traj;
    const auto momenta = [&](double s) {
        const StewartMotion mo = traj.motion(s);
        const Mat3 r = rotationXYZ(mo.pose[3], mo.pose[4], mo.pose[5]);
        const Vec3 arm = r * m.inertia.cogM;
        Vec6 out;
        out << m.inertia.massKg * (mo.velocityMPerS + mo.angularVelocityRadPerS.cross(arm)),
            r * m.inertia.inertiaAboutCogKgM2 * r.transpose() * mo.angularVelocityRadPerS;
        return out;
    };
    for (double s : {0.2, 1.7}) {
        const double h = 1e-5;
        const Vec6 rate = (momenta(s + h) - momenta(s - h)) / (2.0 * h);
        const StewartMotion mo = traj.motion(s);
        const StewartDynamicsResult r = inverseDynamics(m.geometry, m.inertia, mo, kGravity);
        const Legs legs = legsAt(m.geometry, mo.pose);
        const Vec3 cog = poseToTransform(mo.pose) * m.inertia.cogM;
        Vec3 force = m.inertia.massKg * kGravity;
        Vec3 moment = Vec3::Zero();
        for (int i = 0; i < kLegCount; ++i) {
            force += r.legForcesN[i] * legs.unit[i];
            moment += (legs.platformJoint[i] - cog).cross(r.legForcesN[i] * legs.unit[i]);
        }
        EXPECT_LT((force - rate.head<3>()).norm(), 1e-6);
        EXPECT_LT((moment - rate.tail<3>()).norm(), 1e-6);
        // The reaction on the base is the opposite of the leg forces plus the lumped weight.
        EXPECT_LT((r.reactionForceN - (-(force - m.inertia.massKg * kGravity) +
                                       6.0 * m.inertia.legMassAtBaseKg * kGravity))
                      .norm(),
                  1e-9);
    }
}

TEST(StewartDynamics, RefusesBadInputAndSingularGeometry) {
    const Model m;
    StewartMotion motion;
    motion.pose = m.config.homePose;
    motion.angularVelocityRadPerS.x() = std::nan("");
    EXPECT_EQ(inverseDynamics(m.geometry, m.inertia, motion, kGravity).status,
              StewartDynamicsResult::Status::InvalidInput);
    motion.angularVelocityRadPerS.setZero();
    EXPECT_EQ(inverseDynamics(m.geometry, m.inertia, motion, Vec3::Constant(INFINITY)).status,
              StewartDynamicsResult::Status::InvalidInput);
    // All legs parallel: the platform can move sideways freely.
    StewartGeometry degenerate = m.geometry;
    for (int i = 0; i < kLegCount; ++i) {
        degenerate.platformJointsM[i] = Vec3(0.1 * i, 0.0, 0.0);
        degenerate.baseJointsM[i] = Vec3(0.1 * i, 0.0, 0.5);
    }
    EXPECT_EQ(inverseDynamics(degenerate, m.inertia, motion, kGravity).status,
              StewartDynamicsResult::Status::Singular);
}

TEST(StewartDynamics, DoesNotAllocate) {
    const Model m;
    const Trajectory traj;
    const StewartMotion motion = traj.motion(0.3);
    const std::size_t before = gAllocations;
    const StewartDynamicsResult r = inverseDynamics(m.geometry, m.inertia, motion, kGravity);
    EXPECT_EQ(gAllocations, before);
    EXPECT_EQ(r.status, StewartDynamicsResult::Status::Ok);
}

}  // namespace
}  // namespace m3
