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
    /// Length reference of leg i (m, joint to joint) and its rate (m/s).
    virtual void setLegReference(int i, double lengthM, double velocityMPerS) = 0;
    /// True joint-to-joint length of leg i (m).
    virtual double legLengthM(int i) const = 0;
    /// Axial force leg i exerts now (N, positive pushing).
    virtual double legForceN(int i) const = 0;
    virtual void setLegsEnabled(bool enabled) = 0;

    // --- what the laser tracker sees ---
    /// True pose of the cabin frame in the global frame (the tracker's 6-DOF target is
    /// mounted at the cabin frame origin; the tracker reports in the global frame).
    virtual Transform cabinPose() const = 0;
};

}  // namespace m3::sim
