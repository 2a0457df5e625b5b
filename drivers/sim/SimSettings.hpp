#pragma once
// Everything the simulated world needs beyond the controller's Config: the plant's settings
// (drivers/sim/plant/PlantSettings.hpp) with the seed of its differences, the simulated laser
// tracker's true behaviour and the scheduled faults. Read from the same file as the Config
// (sections plant: and devices.faults) by SimSettingsLoader; the controller never sees it.
#include <cstdint>
#include <vector>

#include "core/config/Config.hpp"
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

    // Added with the tracker as an instrument (SimPoseTracker.hpp); the defaults are the 50 m
    // model's (resources/config/fast50m.yaml gives the sources).
    /// Slow systematic position error: per axis a first-order Gauss-Markov process whose sigma
    /// is half the maximum permissible error U = constant + perM x (station-to-target distance).
    double systematicMpeConstantM = 15e-6;
    double systematicMpePerM = 6e-6;
    double systematicTimeConstantS = 300.0;
    /// Slow systematic orientation error of the 6-DOF target, 1 sigma per axis (Gauss-Markov,
    /// same time constant).
    double orientationSystematicArcsec = 3.0;
    /// Delivery latency: latencyS plus a uniform jitter in [0, latencyJitterS]; order kept.
    double latencyJitterS = 0.001;
    /// The tracker's clock: rate error drawn per tracker (normal, ppm), offset of its time
    /// stamps from true time, and a white jitter of each stamp (1 sigma).
    double clockRateSigmaPpm = 20.0;
    double clockOffsetS = 0.0005;
    double timestampJitterS = 20e-6;
    /// Where the tracker stands (global) and how near a cable may pass its beam to the target
    /// before the beam breaks (rope radius plus a few mm). beamClearanceM 0: no beam check.
    Vec3 stationM = Vec3(0.0, 0.0, 0.0);
    double beamClearanceM = 0.0;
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
