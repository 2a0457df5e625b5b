#pragma once
// The faults scheduled on the simulated devices, in a fixed-capacity table (no allocation
// while the simulation runs), and what they add up to for one device channel at one time.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/sim/FaultSpec.hpp"

namespace m3::sim {

using FaultId = std::uint32_t;

struct FaultRecord {
    FaultId id = 0;
    FaultSpec spec;
};

/// The sum of the faults acting on one channel (whole-device faults included) at one time.
struct EffectiveFaults {
    bool off = false;
    bool stuck = false;
    bool garbage = false;
    GarbageKind garbageKind = GarbageKind::NotANumber;
    bool wrong = false;
    double offset = 0.0;        ///< sum of bias + drift * (t - start) of the wrong faults
    double delayS = 0.0;        ///< longest extra delay
    double dropFraction = 0.0;  ///< chance a call or sample is lost: 1 - prod(1 - f_i)
    bool winchFault = false;
    bool legOverload = false;
    double extraForceN = 0.0;  ///< largest leg_overload force (0: the device's default)
    bool beamBreak = false;
};

class FaultBook {
  public:
    static constexpr std::size_t kCapacity = 32;

    /// Validates and stores; expired faults (end <= nowS) make room when the table is full.
    devices::Result add(const FaultSpec& spec, double nowS, FaultId& id);
    /// False when no fault has that id.
    bool remove(FaultId id);
    void clear();

    std::span<const FaultRecord> records() const { return {records_.data(), count_}; }

    /// Faults on `device` acting at `timeS`: channel kAllChannels asks for whole-device faults
    /// only, a channel 0..5 for those of the whole device and of that channel.
    EffectiveFaults effective(FaultDevice device, int channel, double timeS) const;

  private:
    std::array<FaultRecord, kCapacity> records_{};
    std::size_t count_ = 0;
    FaultId nextId_ = 1;
};

}  // namespace m3::sim
