#pragma once
// The simulated machine as it "really" is: the nominal machine of the configuration with the
// differences a real one has (DESIGN §3.10), drawn once from a seeded generator. The
// controller never sees these; the simulators reach them only through PlantPort.
#include <array>
#include <cstdint>

#include "core/catenary/ElasticCatenary.hpp"
#include "core/config/Config.hpp"
#include "drivers/sim/plant/PlantSettings.hpp"

namespace m3::sim {

struct PlantParameters {
    /// The nominal machine the draw started from (masses of the platform, joint layout, leg
    /// limits, winch hardware, cabin diameter, gravity). Derived fields must be filled in
    /// (as loadConfig does).
    Config nominal;
    PlantSettings settings;
    std::uint64_t seed = 0;

    std::array<Vec3, kCableCount> towerTopsM{};       ///< true cable exit points, global frame
    std::array<Vec3, kCableCount> anchorsM{};         ///< cabin frame (taken as nominal)
    std::array<CatenaryCable, kCableCount> cables{};  ///< true w and EA of each cable
    std::array<double, kCableCount> drumRadiusM{};    ///< true drum radius of each winch
    /// True unstretched length at encoder zero minus the length the controller believes
    /// there (the winch homing error): L0_true = believed + offset + pay-out.
    std::array<double, kCableCount> cableZeroOffsetM{};
    /// True joint-to-joint length minus what the leg's own encoder reads.
    std::array<double, kLegCount> legZeroOffsetM{};
    double cabinMassKg = 0.0;       ///< the cabin alone (the platform's masses stay nominal)
    Vec3 cabinCogM = Vec3::Zero();  ///< the cabin alone, cabin frame

    /// Copies `nominal` and perturbs it with GaussianSource(seed) (mt19937_64), each error a normal
    /// deviate of the configured sigma, drawn in this fixed order: per cable k = 0..5 the
    /// weight factor, the stiffness factor, the tower top's x, y, z, the drum radius factor and
    /// the zero offset; then the cabin mass factor, the CoG's x, y, z; then per leg its zero
    /// offset. Relative factors are clamped to [0.5, 1.5] (never reached with sane sigmas).
    /// seed 0 means "no errors": the machine is exactly nominal (for tests).
    /// Throws std::invalid_argument when settings.validate() fails.
    static PlantParameters draw(const Config& nominal, const PlantSettings& settings,
                                std::uint64_t seed);
};

}  // namespace m3::sim
