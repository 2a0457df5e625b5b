#pragma once
// One winch: AC servo in position mode (DESIGN §1: 23.8 N m rated, 2000 rpm, 1:60 reducer,
// 0.4 m drum) behind the pulse card. The drive's position loop (PositionServo) follows the
// motor-angle reference with feed-forward of its rate; the speed is limited to the motor's
// maximum and the acceleration to what the peak torque leaves after the cable's pull:
//   J a = tau_motor + tau_cable,  |tau_motor| <= peakTorqueFactor * ratedTorque,
//   tau_cable = T_tower * r_drum / gear ratio (the cable pulls towards pay-out, +angle).
// The drive is otherwise stiff: the cable's pull does not deflect the motor (its integral
// action holds the load), so the winch is a position source for the cable's length. Encoder
// quantisation belongs to whoever reads the angle (the simulators), not to the physics.
// Disabled or tripped: the brake holds the drum at once (speed zero). On enabling, the drive
// takes its current angle as the reference (the following error is cleared at servo-on).
#include "core/config/Config.hpp"
#include "drivers/sim/plant/PlantSettings.hpp"
#include "drivers/sim/plant/PositionServo.hpp"

namespace m3::sim {

class WinchServo {
  public:
    WinchServo() = default;
    WinchServo(const WinchConfig& hardware, const WinchServoSettings& settings, double drumRadiusM,
               double stepS, double extrapolationS);

    /// Power-up: motor angle zero, at rest, reference zero, enabled, no fault.
    void reset(double timeS);
    void setReference(double motorAngleRad, double motorSpeedRadPerS, double timeS);
    void setEnabled(bool enabled, double timeS);
    /// The drive trips (or recovers): the brake holds while faulted.
    void setFault(bool faulted);

    /// One plant step from `timeS` with the cable's tension at the tower end as the load.
    void step(double timeS, double towerTensionN);

    double motorAngleRad() const { return servo_.position(); }
    double motorSpeedRadPerS() const { return servo_.velocity(); }
    double motorAccelRadPerS2() const { return servo_.acceleration(); }
    /// Cable paid out since power-up (m): true drum radius x drum angle.
    double payOutM() const { return drumRadiusM_ * servo_.position() / gearRatio_; }
    double payOutRateMPerS() const { return drumRadiusM_ * servo_.velocity() / gearRatio_; }
    /// The torque the cable puts on the motor shaft through the reducer (N m).
    double cableTorqueNm(double towerTensionN) const {
        return towerTensionN * drumRadiusM_ / gearRatio_;
    }
    double maxSpeedRadPerS() const { return maxSpeedRadPerS_; }
    double peakTorqueNm() const { return peakTorqueNm_; }
    double inertiaKgM2() const { return inertiaKgM2_; }
    bool enabled() const { return enabled_; }
    bool faulted() const { return faulted_; }
    bool braked() const { return !enabled_ || faulted_; }
    const PositionServo& servo() const { return servo_; }

  private:
    PositionServo servo_;
    double drumRadiusM_ = 0.2;
    double gearRatio_ = 60.0;
    double maxSpeedRadPerS_ = 0.0;
    double peakTorqueNm_ = 0.0;
    double inertiaKgM2_ = 0.0;
    bool enabled_ = true;
    bool faulted_ = false;
};

}  // namespace m3::sim
