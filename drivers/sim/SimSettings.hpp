#pragma once
// Everything the simulated world needs beyond the controller's Config: the plant's settings
// (drivers/sim/plant/PlantSettings.hpp) with the seed of its differences, the simulated laser
// tracker's true behaviour and the scheduled faults. Read from the same file as the Config
// (sections plant: and devices.faults) by SimSettingsLoader; the controller never sees it.
#include <cstdint>
#include <vector>

#include "drivers/sim/FaultSpec.hpp"
#include "drivers/sim/plant/PlantSettings.hpp"

namespace m3::sim {

/// The simulated tracker as it really behaves (DESIGN §1 figures as the defaults).
struct SimTrackerSettings {
    double positionNoiseM = 5e-6;         ///< 1 sigma per axis
    double orientationNoiseArcsec = 3.0;  ///< 1 sigma per axis of the small rotation
    double latencyS = 0.004;              ///< measurement to delivery
    double dropoutProbability = 0.001;    ///< per sample, lost on the way
    double beamBreakRatePerS = 0.0;       ///< random beam breaks (Poisson); 0: none
    double beamBreakDurationS = 0.5;
    double reacquireS = 1.0;  ///< searching after the beam returns
};

/// Longest tracker latency the simulator's delivery buffer holds, fault delays included.
constexpr double kMaxTrackerLatencyS = 0.5;

struct SimSettings {
    /// Seed of the plant's differences (PlantParameters::draw: 0 = the nominal machine) and,
    /// mixed, of the simulators' noise.
    std::uint64_t seed = 1;
    PlantSettings plant;
    SimTrackerSettings tracker;
    std::vector<FaultSpec> faults;
};

}  // namespace m3::sim
