#pragma once
// Conversions between the controller's SI quantities and the devices' counts, from the
// hardware of DESIGN §1 exactly:
//   cable: one motor turn = encoderPulsesPerRev pulses (2500); the drum turns once per
//          gearRatio (60) motor turns and pays out pi * drumDiameter (0.4 m) of cable, so
//          pulses per metre = 2500 * 60 / (pi * 0.4) = 119 366.207...
//   legs:  8192 counts per 5 mm = 1 638 400 counts per metre of stroke, counted from the zero
//          that homing sets at a known length (full retraction): length = zero + counts / cpm.
// Rounding: a command is a whole number of pulses or counts, rounded to the nearest (half
// away from zero, std::llround). A stream of increments goes through PulseQuantiser, which
// carries the rounding remainder forward, so that no length is lost over many commands.
#include <cstdint>

#include "core/config/Config.hpp"

namespace m3::devices {

class CableUnits {
  public:
    explicit CableUnits(const WinchConfig& winch);

    double pulsesPerMetre() const { return pulsesPerMetre_; }
    /// Motor shaft angle of one pulse (rad): 2 pi / encoderPulsesPerRev.
    double motorRadPerPulse() const { return motorRadPerPulse_; }

    /// Pay-out (m, positive out) as pulses, not rounded.
    double pulsesFromMetres(double lengthM) const { return lengthM * pulsesPerMetre_; }
    double metresFromPulses(double pulses) const { return pulses / pulsesPerMetre_; }
    /// Nearest whole pulse count.
    std::int64_t roundedPulses(double lengthM) const;

    /// Pulse frequency for a cable speed (Hz, always >= 0: the direction is the count's sign).
    double frequencyHzFromSpeed(double speedMPerS) const;
    /// Cable speed (m/s, >= 0) of a pulse frequency.
    double speedFromFrequencyHz(double frequencyHz) const;

    /// Motor shaft angle for a pay-out and back (rad, positive pays out).
    double motorRadFromMetres(double lengthM) const;
    double metresFromMotorRad(double motorRad) const;

  private:
    double pulsesPerMetre_;
    double motorRadPerPulse_;
};

/// Turns a stream of real-valued pay-out increments into whole pulse commands, carrying the
/// remainder so that the pulses issued never differ from the sum of the requests by more
/// than half a pulse, however many commands there are.
class PulseQuantiser {
  public:
    explicit PulseQuantiser(const CableUnits& units) : pulsesPerMetre_(units.pulsesPerMetre()) {}

    /// Pulses to command for this increment (m); the rest is kept for the next call.
    std::int64_t take(double deltaM);
    /// Requested but not yet issued, in pulses: in [-0.5, 0.5].
    double remainderPulses() const { return remainderPulses_; }
    /// Sum of everything take() returned.
    std::int64_t issuedPulses() const { return issuedPulses_; }
    void reset();

  private:
    double pulsesPerMetre_;
    double remainderPulses_ = 0.0;
    std::int64_t issuedPulses_ = 0;
};

class LegUnits {
  public:
    /// Zero at full retraction, stewart.legMinM (joint to joint), where homing finds the switch.
    explicit LegUnits(const StewartConfig& stewart);
    LegUnits(double countsPerMetre, double zeroLengthM);

    double countsPerMetre() const { return countsPerMetre_; }
    double zeroLengthM() const { return zeroLengthM_; }

    /// Nearest whole count of the joint-to-joint length.
    std::int64_t countsFromLength(double lengthM) const;
    double lengthFromCounts(std::int64_t counts) const;
    /// Exact (not rounded) counts of a length, for error bookkeeping.
    double exactCountsFromLength(double lengthM) const;

    double countsPerSFromVelocity(double velocityMPerS) const {
        return velocityMPerS * countsPerMetre_;
    }
    double velocityFromCountsPerS(double countsPerS) const { return countsPerS / countsPerMetre_; }

  private:
    double countsPerMetre_;
    double zeroLengthM_;
};

}  // namespace m3::devices
