#include "drivers/sim/plant/LegActuator.hpp"

#include <cmath>

namespace m3::sim {

LegActuator::LegActuator(const StewartConfig& stewart, const LegServoSettings& settings,
                         double zeroOffsetM, double stepS, double extrapolationS)
    : servo_(settings.naturalFrequencyHz, settings.dampingRatio, stepS, extrapolationS),
      zeroOffsetM_(zeroOffsetM),
      minTrueM_(stewart.legMinM),
      maxTrueM_(stewart.legMaxM),
      maxSpeedMPerS_(stewart.legMaxSpeedMPerS),
      maxAccelMPerS2_(stewart.legMaxAccelMPerS2) {}

void LegActuator::reset(double referenceLengthM, double timeS) {
    servo_.reset(referenceLengthM, timeS);
    enabled_ = true;
    stuck_ = false;
    tripped_ = false;
    atStrokeEnd_ = false;
}

void LegActuator::setReference(double lengthM, double velocityMPerS, double timeS) {
    servo_.setReference(lengthM, velocityMPerS, timeS);
}

void LegActuator::setEnabled(bool enabled, double timeS) {
    if (enabled && !enabled_) servo_.setReference(servo_.position(), 0.0, timeS);
    enabled_ = enabled;
}

void LegActuator::step(double timeS) {
    if (!enabled_ || stuck_ || tripped_) {
        servo_.hold();
        return;
    }
    servo_.step(timeS, -maxAccelMPerS2_, maxAccelMPerS2_, maxSpeedMPerS_);
    const double length = trueLengthM();
    atStrokeEnd_ = false;
    if (length < minTrueM_ || length > maxTrueM_) {
        servo_.stopAt((length < minTrueM_ ? minTrueM_ : maxTrueM_) - zeroOffsetM_);
        atStrokeEnd_ = true;
    }
}

void LegActuator::checkForce(double forceN, double limitN) {
    if (std::abs(forceN) > limitN) tripped_ = true;
}

}  // namespace m3::sim
