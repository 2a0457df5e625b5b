#pragma once
// What the Stewart platform does to the cabin. From the six true leg lengths and rates:
// the platform's pose by the core's forwardKinematics (warm-started from the last two poses),
// its twist and acceleration by finite differences of the pose and twist over the plant step
// (so they lag by half a step and a step), and then the core's
// inverseDynamics with gravity expressed in the base frame (so a tilted cabin is right):
// the leg forces (for overload watching) and the reaction on the base.
//
// The reaction is split in two so that the plant's substeps keep gravity exact:
// - static: the moving body's weight at its CoG (recomputed by the plant at every substep
//   from the cabin's current attitude), and
// - dynamic: what the relative motion adds (inverse-dynamics reaction minus that weight),
//   base frame, held over the plant step.
// The cabin's own acceleration is not given to inverseDynamics: the plant carries the moving
// body in the cabin's composite inertia instead (as if rigidly attached for the cabin's
// motion), which is exact for the linear and angular accelerations of the cabin; what that
// neglects is the Coriolis coupling 2 m omega_cabin x v_legs (< 0.01 N at 1 mrad/s and
// 0.3 m/s) and the gyroscopic coupling of the two rotations. No allocation.
#include "core/stewart/StewartDynamics.hpp"
#include "drivers/sim/plant/CabinMassModel.hpp"

namespace m3::sim {

class PlatformLoad {
  public:
    PlatformLoad() = default;
    PlatformLoad(const StewartGeometry& geometry, const StewartInertia& moving);

    /// Platform at rest at the true leg lengths; false when forward kinematics fails.
    bool reset(const Vec6& trueLegLengthsM);
    /// One plant step of `dtS`: pose, twist, acceleration, leg forces and the dynamic
    /// reaction for gravity `gravityInBase` (base frame). False (state kept) when forward
    /// kinematics or the dynamics fail.
    bool update(const Vec6& trueLegLengthsM, const Vec6& legRatesMPerS, double dtS,
                const Vec3& gravityInBase);

    const Vec6& pose() const { return motion_.pose; }
    /// Rotation of the platform frame in the base frame (of pose()).
    const Mat3& rotation() const { return rotation_; }
    const StewartMotion& motion() const { return motion_; }
    const Vec6& legForcesN() const { return legForcesN_; }
    /// Reaction of the relative motion alone (weight excluded): force and moment about the
    /// base-frame origin, base frame.
    const Vec3& dynamicForceN() const { return dynamicForceN_; }
    const Vec3& dynamicMomentNm() const { return dynamicMomentNm_; }
    /// True while the legs move or the platform has not yet come to rest.
    bool moving() const { return moving_; }
    int failures() const { return failures_; }

  private:
    StewartGeometry geometry_;
    StewartInertia inertia_;
    StewartMotion motion_;
    Vec6 previousPose_ = Vec6::Zero();
    Mat3 rotation_ = Mat3::Identity();
    Vec6 legLengthsM_ = Vec6::Zero();
    Vec6 legForcesN_ = Vec6::Zero();
    Vec3 dynamicForceN_ = Vec3::Zero();
    Vec3 dynamicMomentNm_ = Vec3::Zero();
    Vec3 lastGravity_ = Vec3::Zero();
    bool moving_ = false;
    int failures_ = 0;
};

}  // namespace m3::sim
