#pragma once
// What the simulated devices need from the physics plant: the drives' references in, the
// plant's true states out. The plant (drivers/sim/plant) implements it; the simulators of the
// pulse card, the motion controller and the laser tracker use only this, so the plant's own
// parameters stay hidden from everything that the controller talks to.
#include "core/config/Config.hpp"
#include "core/geometry/Pose.hpp"

namespace m3::sim {

class PlantPort {
  public:
    virtual ~PlantPort() = default;

    /// Simulated time of the plant's last completed step (s).
    virtual double timeS() const = 0;

    // --- winches (servo drive in position mode behind the pulse card) ---
    /// Position reference of winch i's motor shaft (rad, drum pay-out positive) and its rate.
    virtual void setWinchReference(int i, double motorAngleRad, double motorSpeedRadPerS) = 0;
    /// True motor shaft angle of winch i (rad) since power-up: what its encoder counts.
    virtual double winchMotorAngleRad(int i) const = 0;
    /// Motor torque winch i needs now (N·m): cable tension on the drum through the reducer.
    virtual double winchMotorTorqueNm(int i) const = 0;
    /// Servo enabled (brake released) or braked in place.
    virtual void setWinchEnabled(int i, bool enabled) = 0;

    // --- Stewart legs (electric cylinders behind the motion controller) ---
    /// Length reference of leg i in its encoder's terms (m; the true joint-to-joint length
    /// is this plus the leg's zero offset) and its rate (m/s).
    virtual void setLegReference(int i, double lengthM, double velocityMPerS) = 0;
    /// True joint-to-joint length of leg i (m).
    virtual double legLengthM(int i) const = 0;
    /// What leg i's own encoder reads (m): the terms of setLegReference. Default: the true
    /// length (a plant without zero offsets).
    virtual double legEncoderLengthM(int i) const { return legLengthM(i); }
    /// Axial force leg i exerts now (N, positive pushing).
    virtual double legForceN(int i) const = 0;
    virtual void setLegsEnabled(bool enabled) = 0;

    // --- what the laser tracker sees ---
    /// True pose of the cabin frame in the global frame.
    virtual Transform cabinPose() const = 0;
    /// True pose of the tracker's 6-DOF target, global (the controller believes it is the
    /// cabin frame). Default: exactly the cabin frame.
    virtual Transform targetPose() const { return cabinPose(); }
    /// True pose of the commissioning 6-DOF target on the feed platform, global (a kinematic
    /// calibration takes it for the feed's frame). Default: the cabin's target.
    virtual Transform feedTargetPose() const { return targetPose(); }
    /// Whether anything of the machine (a cable) passes within clearanceM of the straight
    /// segment fromM-toM (a tracker's beam). Default: nothing does.
    virtual bool beamBlocked(const Vec3& fromM, const Vec3& toM, double clearanceM) const {
        (void)fromM;
        (void)toM;
        (void)clearanceM;
        return false;
    }
};

}  // namespace m3::sim
