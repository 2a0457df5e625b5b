#pragma once
// One Stewart leg: an electric cylinder behind the networked motion controller (DESIGN §1:
// 305 mm/s, 7.7 m/s^2, 2670 N, stroke between legMinM and legMaxM joint to joint). Its servo
// (PositionServo, a few tens of Hz, feed-forward of the reference velocity) closes on the
// leg's own encoder, which reads the true length minus the leg's zero offset; speed and
// acceleration are limited to the catalogue figures and the true length stops hard at the
// stroke ends. The actuator is a stiff position source: the platform's inertia does not
// deflect it (2670 N against a few kilograms), but its force is watched: above the limit the
// actuator trips and its brake holds it where it is, until the trip is cleared.
// Disabled: braked in place. Stuck (a fault hook): it stops following its reference without
// reporting anything.
#include "core/config/Config.hpp"
#include "drivers/sim/plant/PlantSettings.hpp"
#include "drivers/sim/plant/PositionServo.hpp"

namespace m3::sim {

class LegActuator {
  public:
    LegActuator() = default;
    LegActuator(const StewartConfig& stewart, const LegServoSettings& settings, double zeroOffsetM,
                double stepS, double extrapolationS);

    /// At rest with the encoder reading `referenceLengthM` (true length = it + offset),
    /// enabled, no trip, not stuck.
    void reset(double referenceLengthM, double timeS);
    /// Reference in the leg's encoder terms (what the motion controller commands).
    void setReference(double lengthM, double velocityMPerS, double timeS);
    void setEnabled(bool enabled, double timeS);
    void setStuck(bool stuck) { stuck_ = stuck; }
    void step(double timeS);
    /// Overload watch: trips when |forceN| > limitN.
    void checkForce(double forceN, double limitN);
    void clearTrip() { tripped_ = false; }

    double trueLengthM() const { return servo_.position() + zeroOffsetM_; }
    double encoderLengthM() const { return servo_.position(); }
    double velocityMPerS() const { return servo_.velocity(); }
    double accelerationMPerS2() const { return servo_.acceleration(); }
    bool enabled() const { return enabled_; }
    bool stuck() const { return stuck_; }
    bool tripped() const { return tripped_; }
    bool atStrokeEnd() const { return atStrokeEnd_; }
    const PositionServo& servo() const { return servo_; }

  private:
    PositionServo servo_;
    double zeroOffsetM_ = 0.0;
    double minTrueM_ = 0.0;
    double maxTrueM_ = 0.0;
    double maxSpeedMPerS_ = 0.0;
    double maxAccelMPerS2_ = 0.0;
    bool enabled_ = true;
    bool stuck_ = false;
    bool tripped_ = false;
    bool atStrokeEnd_ = false;
};

}  // namespace m3::sim
