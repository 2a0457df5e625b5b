#pragma once
// The networked motion controller of the six legs, simulated on the plant. Every update
// period (update_rate_hz) it turns the latest setpoint — counts from the homing zero, with
// velocity, valid at its time stamp — into the plant's leg references (metres, with the
// velocity as feed-forward), extrapolating along the velocity until the next setpoint, for at
// most stream_timeout_s. Lengths read back are the plant's true lengths quantised to counts.
// It trips (Error, amplifiers off) on a following error or a sustained overload of any leg.
//
// Homing waits for the legs to rest, drives the references at homing_speed_m_per_s to the
// retracted end (stewart.leg_min_m, where the end switch and the hard stop are) and, once
// every leg has come to rest there, sets the zero where each leg actually stopped: from then
// on a setpoint of c counts is that position + c / cpm, and the encoder counts the leg's true
// displacement from it. The controller's
// LegUnits read length = leg_min_m + counts / cpm; whatever the true length at the switch
// differs from leg_min_m (the plant's leg zero offset) is the homing error the controller
// cannot see. The following error is the commanded minus the measured displacement, as a
// real controller computes it, so it does not depend on how the plant splits a reference into
// true length and offset.
// Limit switches: within kLimitSwitchBandM of either stroke end (from the zero once homed).
#include <array>
#include <cstdint>
#include <random>

#include "core/config/Config.hpp"
#include "core/devices/Lifecycle.hpp"
#include "core/devices/StewartController.hpp"
#include "drivers/sim/FaultBook.hpp"
#include "drivers/sim/History.hpp"
#include "drivers/sim/PlantPort.hpp"

namespace m3::sim {

class SimStewartController final : public devices::StewartController {
  public:
    /// Band at each stroke end in which the limit switch reports (m).
    static constexpr double kLimitSwitchBandM = 0.2e-3;
    /// Homing is done when, with the references at the end, no leg has moved more than this
    /// for kHomingSettleS: a sixth of an encoder count (0.61 um) over several periods of the
    /// legs' servo (8-10 Hz on the full-scale platform). The zero is set there, so a leg
    /// still creeping onto the end would read below it at once (with the servo at 8 Hz, decay
    /// time 28 ms, the former 2 um in 50 ms let a leg go on by one or two counts), and a leg
    /// still ringing could pass at the turn of its swing.
    static constexpr double kHomingToleranceM = 0.1e-6;
    static constexpr double kHomingSettleS = 0.5;

    SimStewartController(PlantPort& plant, const Config& config, const FaultBook& faults,
                         std::uint64_t seed);

    devices::Result configure() override;
    devices::Result activate() override;
    devices::Result deactivate() override;
    devices::Result reset() override;
    devices::DeviceStatus status() const override;

    devices::Result enable() override;
    devices::Result disable() override;
    devices::Result home() override;
    devices::Result stream(const devices::LegSetpoints& setpoints) override;
    devices::Result read(devices::StewartFeedback& out) override;

    /// Once after every plant step; the controller itself acts at its own update rate.
    void update();

    // Simulation-only views.
    /// The reference each leg is given now (m, in the plant's reference terms).
    double referenceM(int leg) const { return referenceM_[static_cast<std::size_t>(leg)]; }
    /// Commanded minus measured displacement of a leg (m): the following error.
    double followingErrorM(int leg) const;
    std::uint64_t lostMessages() const { return lostMessages_; }

  private:
    using Counts = std::array<std::int64_t, kLegCount>;

    double nowS() const { return plant_.timeS(); }
    bool answering();
    bool lost();
    std::int64_t countsOf(int leg, double lengthM) const;
    void tick(double now, double periodS);
    void disableAxes();
    [[gnu::format(printf, 4, 5)]] void trip(int leg, std::uint32_t bits, const char* pattern, ...);

    PlantPort& plant_;
    const FaultBook& faults_;
    double countsPerM_;
    double legMinM_;
    double legMaxM_;
    double maxSpeedMPerS_;
    double periodS_;
    double followingErrorLimitM_;
    double overloadForceN_;
    double overloadTimeS_;
    double streamTimeoutS_;
    double homingSpeedMPerS_;

    devices::Lifecycle lifecycle_;
    bool enabled_ = false;
    devices::HomingState homing_ = devices::HomingState::NotHomed;
    double homingSettledSinceS_ = -1.0;
    bool homingMoving_ = false;                       ///< past the initial rest, driving to the end
    std::array<double, kLegCount> zeroM_{};           ///< true length at count zero
    std::array<double, kLegCount> referenceZeroM_{};  ///< reference at count zero (homed)
    std::array<double, kLegCount> referenceM_{};      ///< reference sent now
    /// Reference and true length at the last enable() or homing: displacements count from here.
    std::array<double, kLegCount> referenceBaseM_{};
    std::array<double, kLegCount> trueBaseM_{};
    std::array<double, kLegCount> settleStartM_{};  ///< true lengths when the homing rest began
    std::array<double, kLegCount> overloadSinceS_{};
    std::array<std::uint32_t, kLegCount> latched_{};
    std::array<bool, kLegCount> stuck_{};
    Counts frozen_{};
    std::uint32_t deviceFaults_ = 0;
    bool streaming_ = false;
    bool streamTimedOut_ = false;
    devices::LegSetpoints setpoints_{};
    double nextTickS_ = 0.0;
    double lastTickS_ = -1.0;  ///< time of the last tick since enable() (-1: none yet)
    double lastUpdateS_ = 0.0;
    History<Counts, 2048> history_;
    std::mt19937_64 random_;
    std::uniform_real_distribution<double> uniform_{0.0, 1.0};
    std::uint64_t lostMessages_ = 0;
};

}  // namespace m3::sim
