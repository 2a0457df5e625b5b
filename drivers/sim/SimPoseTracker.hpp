#pragma once
// The laser tracker, simulated on the plant: every 1 / tracker.rate_hz (330 Hz) it measures
// the plant's true cabin pose with Gaussian noise (position per axis, orientation as a small
// rotation vector per axis), and delivers the sample latency_s later through a small ring
// (no allocation). Samples are lost in transit with dropout_probability; the beam can break
// (at random, at beam_break_rate_per_s, or by fault) and then the tracker reports BeamBroken,
// then Searching for reacquire_s, then Locked again. Sequence numbers count every
// measurement cycle, so a lost sample shows as a gap. Faults from the FaultBook act on top.
// Measurement instants fall on plant steps (the first step at or after each cycle time);
// every sample's time stamp is the time of the pose it carries.
#include <array>
#include <cstdint>
#include <random>

#include "core/config/Config.hpp"
#include "core/devices/Lifecycle.hpp"
#include "core/devices/PoseTracker.hpp"
#include "drivers/sim/FaultBook.hpp"
#include "drivers/sim/PlantPort.hpp"
#include "drivers/sim/SimSettings.hpp"

namespace m3::sim {

class SimPoseTracker final : public devices::PoseTracker {
  public:
    /// Samples the delivery ring holds: 0.5 s of latency at 330 Hz with room to spare.
    static constexpr std::size_t kRingCapacity = 512;

    struct Statistics {
        std::uint64_t measured = 0;  ///< measurement cycles (= the last sequence number)
        std::uint64_t delivered = 0;
        std::uint64_t droppedInTransit = 0;  ///< lost with dropout_probability
        std::uint64_t lostToFaults = 0;      ///< lost to intermittent faults
        std::uint64_t beamBreaks = 0;        ///< random beam breaks begun
    };

    SimPoseTracker(PlantPort& plant, const Config& config, const SimTrackerSettings& settings,
                   const FaultBook& faults, std::uint64_t seed);

    devices::Result configure() override;
    devices::Result activate() override;
    devices::Result deactivate() override;
    devices::Result reset() override;
    devices::DeviceStatus status() const override;

    devices::Result latest(devices::PoseSample& out) override;

    /// Once after every plant step: measures when a cycle is due, delivers what is due.
    void update();

    const Statistics& statistics() const { return statistics_; }
    devices::TrackerLock lock() const { return lock_; }

  private:
    struct InTransit {
        devices::PoseSample sample;
        double deliverAtS = 0.0;
    };

    double nowS() const { return plant_.timeS(); }
    bool answering();
    void measure(double now, const EffectiveFaults& faults);
    void updateLock(double now, bool injectedBeamBreak);
    void clearTransit();

    PlantPort& plant_;
    const FaultBook& faults_;
    SimTrackerSettings settings_;
    double periodS_;
    double orientationNoiseRad_;

    devices::Lifecycle lifecycle_;
    std::uint32_t deviceFaults_ = 0;
    devices::TrackerLock lock_ = devices::TrackerLock::Locked;
    double beamBackAtS_ = 0.0;     ///< a random break ends here
    double lockedAgainAtS_ = 0.0;  ///< searching ends here
    std::uint64_t sequence_ = 0;
    double nextMeasureS_ = 0.0;
    bool stuck_ = false;
    Vec3 frozenPositionM_ = Vec3::Zero();
    Mat3 frozenRotation_ = Mat3::Identity();

    std::array<InTransit, kRingCapacity> ring_{};
    std::size_t ringHead_ = 0;
    std::size_t ringSize_ = 0;
    devices::PoseSample latest_{};
    bool hasLatest_ = false;

    std::mt19937_64 random_;
    std::normal_distribution<double> normal_{0.0, 1.0};
    std::uniform_real_distribution<double> uniform_{0.0, 1.0};
    Statistics statistics_;
};

}  // namespace m3::sim
