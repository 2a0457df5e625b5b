#pragma once
// The simulated machine as it "really" is: the nominal machine of the configuration with the
// differences a real one has (DESIGN §3.10), drawn once from a seeded generator. The
// controller never sees these; the simulators reach them only through PlantPort.
#include <array>
#include <cstdint>

#include "core/catenary/ElasticCatenary.hpp"
#include "core/config/Config.hpp"
#include "core/geometry/Pose.hpp"
#include "core/stewart/StewartGeometry.hpp"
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
    /// True joint positions minus nominal: base joints in the base frame, platform joints in
    /// the platform frame.
    /// (Zero-filled: Eigen leaves a default-constructed vector uninitialised, and seed 0 draws
    /// none.)
    std::array<Vec3, kLegCount> baseJointOffsetM = StewartConfig::zeroVectors();
    std::array<Vec3, kLegCount> platformJointOffsetM = StewartConfig::zeroVectors();
    /// True pose of the Stewart base frame in the cabin frame (nominal: the configured
    /// translation, no rotation).
    Transform baseInCabin = Transform::Identity();
    /// True pose of the tracker target's frame in the cabin frame (nominal: identity).
    Transform targetInCabin = Transform::Identity();
    /// True pose of the commissioning target's frame on the feed platform, in the platform
    /// frame (nominal: identity, the target's frame is the feed's).
    Transform feedTargetInPlatform = Transform::Identity();
    /// Permanent strain of each cable: L0_true = (believed + zero offset + pay-out) (1 + it).
    std::array<double, kCableCount> beddingInStrain{};

    /// The Stewart platform as built: the nominal layout with the joint offsets.
    StewartGeometry stewartGeometry() const;

    /// Copies `nominal` and perturbs it with GaussianSource(seed) (mt19937_64), each error a normal
    /// deviate of the configured sigma, drawn in this fixed order: per cable k = 0..5 the
    /// weight factor, the stiffness factor, the tower top's x, y, z, the drum radius factor and
    /// the zero offset; then the cabin mass factor, the CoG's x, y, z; then per leg its zero
    /// offset; then (added later, so older seeds keep the draws above) per leg the base
    /// joint's x, y, z, per leg the platform joint's x, y, z, the base registration's
    /// translation x, y, z and rotation x, y, z (a rotation vector), the target registration's
    /// likewise, the shared winding radius bias factor, the shared rope modulus bias factor,
    /// and per cable the bedding-in strain, then the feed target's registration (translation,
    /// rotation). The drum radius is the winding radius, bare drum
    /// plus errors.windingRadiusOffsetM, times the winch's own and the shared factor.
    /// Relative factors are clamped to [0.5, 1.5] (never reached with sane sigmas).
    /// seed 0 means "no errors": the machine is exactly nominal (for tests), bare drum included.
    /// Throws std::invalid_argument when settings.validate() fails.
    static PlantParameters draw(const Config& nominal, const PlantSettings& settings,
                                std::uint64_t seed);
};

}  // namespace m3::sim
