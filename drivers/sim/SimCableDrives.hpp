#pragma once
// The pulse card and the six winch drives, simulated on the plant: the card integrates each
// channel's pulse train at its frequency into the drive's position reference (one pulse is
// 2 pi / 2500 rad of motor shaft), the encoders read the plant's true motor angles quantised
// to whole counts, and the drives raise their alarms from the plant's torques and following
// errors. Faults from the FaultBook act on top (see FaultSpec).
//
// Encoder model: count = round(angle / (2 pi / 2500)) — the edges lie half a count from the
// positions the pulse train commands, so a shaft at rest on its reference reads it exactly.
// The drives are braked while the card is not Active; activate() turns the servos on with
// their references at the current shaft angles.
#include <array>
#include <cstdint>
#include <random>

#include "core/config/Config.hpp"
#include "core/devices/CableDrives.hpp"
#include "core/devices/Lifecycle.hpp"
#include "drivers/sim/FaultBook.hpp"
#include "drivers/sim/History.hpp"
#include "drivers/sim/PlantPort.hpp"

namespace m3::sim {

class SimCableDrives final : public devices::CableDrives {
  public:
    SimCableDrives(PlantPort& plant, const Config& config, const FaultBook& faults,
                   std::uint64_t seed);

    devices::Result configure() override;
    devices::Result activate() override;
    devices::Result deactivate() override;
    devices::Result reset() override;
    devices::DeviceStatus status() const override;

    devices::Result command(const devices::PulseCommand& command) override;
    devices::Result stop() override;
    devices::Result home() override;
    devices::Result read(devices::CableDrivesFeedback& out) override;

    /// Once after every plant step (SimWorld does it): emits pulses, latches feedback, checks
    /// the drives.
    void update();

    // Simulation-only views (tests, telemetry); not part of the device interface.
    /// Pulses emitted on a channel since the last activate().
    std::int64_t emittedPulses(int channel) const;
    /// Calls lost to intermittent faults.
    std::uint64_t lostMessages() const { return lostMessages_; }

  private:
    using Counts = std::array<std::int64_t, kCableCount>;

    struct Channel {
        double baseAngleRad = 0.0;  ///< reference at activation
        std::int64_t emitted = 0;   ///< pulses emitted since activation
        std::int64_t pending = 0;   ///< signed pulses still to emit
        double frequencyHz = 0.0;
        double phase = 0.0;        ///< fraction of the next pulse accumulated
        std::int64_t homeRaw = 0;  ///< raw count at homing
        double overloadSinceS = -1.0;
        std::uint32_t faults = 0;  ///< latched bits
        bool stuck = false;
        std::int64_t frozenRaw = 0;
    };

    double nowS() const { return plant_.timeS(); }
    /// False (and Error latched) while an off fault holds.
    bool answering();
    /// Drops the call when an intermittent fault says so.
    bool lost();
    std::int64_t rawCount(int channel) const;
    double referenceRad(const Channel& channel) const;
    void discardPending();
    void holdReferences();
    [[gnu::format(printf, 4, 5)]] void trip(int channel, std::uint32_t bits, const char* pattern,
                                            ...);

    PlantPort& plant_;
    const FaultBook& faults_;
    double radPerPulse_;
    double maxFrequencyHz_;
    double followingErrorLimitPulses_;
    double overloadTorqueNm_;
    double overloadTimeS_;

    devices::Lifecycle lifecycle_;
    std::array<Channel, kCableCount> channels_{};
    std::uint32_t deviceFaults_ = 0;
    bool homed_ = false;
    double lastUpdateS_ = 0.0;
    History<Counts, 2048> history_;  ///< raw counts, for delay faults (2 s at a 1 ms step)
    std::mt19937_64 random_;
    std::uniform_real_distribution<double> uniform_{0.0, 1.0};
    std::uint64_t lostMessages_ = 0;
};

}  // namespace m3::sim
