#include "drivers/sim/plant/WinchServo.hpp"

namespace m3::sim {

WinchServo::WinchServo(const WinchConfig& hardware, const WinchServoSettings& settings,
                       double drumRadiusM, double stepS, double extrapolationS)
    : servo_(settings.naturalFrequencyHz, settings.dampingRatio, stepS, extrapolationS),
      drumRadiusM_(drumRadiusM),
      gearRatio_(hardware.gearRatio),
      maxSpeedRadPerS_(hardware.maxMotorRpm * 2.0 * kPi / 60.0),
      peakTorqueNm_(settings.peakTorqueFactor * hardware.ratedTorqueNm),
      inertiaKgM2_(settings.inertiaAtMotorKgM2) {}

void WinchServo::reset(double timeS) {
    servo_.reset(0.0, timeS);
    enabled_ = true;
    faulted_ = false;
}

void WinchServo::setReference(double motorAngleRad, double motorSpeedRadPerS, double timeS) {
    servo_.setReference(motorAngleRad, motorSpeedRadPerS, timeS);
}

void WinchServo::setEnabled(bool enabled, double timeS) {
    if (enabled && !enabled_) servo_.setReference(servo_.position(), 0.0, timeS);
    enabled_ = enabled;
}

void WinchServo::setFault(bool faulted) {
    faulted_ = faulted;
}

void WinchServo::step(double timeS, double towerTensionN) {
    if (braked()) {
        servo_.hold();
        return;
    }
    const double cable = cableTorqueNm(towerTensionN);
    servo_.step(timeS, (cable - peakTorqueNm_) / inertiaKgM2_,
                (cable + peakTorqueNm_) / inertiaKgM2_, maxSpeedRadPerS_);
}

}  // namespace m3::sim
