#include "core/devices/DeviceUnits.hpp"

#include <cmath>

namespace m3::devices {

CableUnits::CableUnits(const WinchConfig& winch)
    : pulsesPerMetre_(winch.encoderPulsesPerRev * winch.gearRatio /
                      (kPi * winch.payOutDiameterM())),
      motorRadPerPulse_(2.0 * kPi / winch.encoderPulsesPerRev) {}

std::int64_t CableUnits::roundedPulses(double lengthM) const {
    return std::llround(pulsesFromMetres(lengthM));
}

double CableUnits::frequencyHzFromSpeed(double speedMPerS) const {
    return std::abs(speedMPerS) * pulsesPerMetre_;
}

double CableUnits::speedFromFrequencyHz(double frequencyHz) const {
    return std::abs(frequencyHz) / pulsesPerMetre_;
}

double CableUnits::motorRadFromMetres(double lengthM) const {
    return pulsesFromMetres(lengthM) * motorRadPerPulse_;
}

double CableUnits::metresFromMotorRad(double motorRad) const {
    return metresFromPulses(motorRad / motorRadPerPulse_);
}

std::int64_t PulseQuantiser::take(double deltaM) {
    const double wanted = remainderPulses_ + deltaM * pulsesPerMetre_;
    const std::int64_t pulses = std::llround(wanted);
    remainderPulses_ = wanted - static_cast<double>(pulses);
    issuedPulses_ += pulses;
    return pulses;
}

void PulseQuantiser::reset() {
    remainderPulses_ = 0.0;
    issuedPulses_ = 0;
}

LegUnits::LegUnits(const StewartConfig& stewart)
    : LegUnits(stewart.encoderCountsPerM, stewart.legMinM) {}

LegUnits::LegUnits(double countsPerMetre, double zeroLengthM)
    : countsPerMetre_(countsPerMetre), zeroLengthM_(zeroLengthM) {}

double LegUnits::exactCountsFromLength(double lengthM) const {
    return (lengthM - zeroLengthM_) * countsPerMetre_;
}

std::int64_t LegUnits::countsFromLength(double lengthM) const {
    return std::llround(exactCountsFromLength(lengthM));
}

double LegUnits::lengthFromCounts(std::int64_t counts) const {
    return zeroLengthM_ + static_cast<double>(counts) / countsPerMetre_;
}

}  // namespace m3::devices
