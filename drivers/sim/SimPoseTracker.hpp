#pragma once
// The laser tracker as an instrument, simulated on the plant. It measures the plant's true
// target pose (PlantPort::targetPose: the 6-DOF target with its own registration on the cabin)
// at its own instants: every nominal 1 / tracker.rate_hz of its own clock, whose rate differs
// from nominal by a drawn error (clock_rate_sigma_ppm) and whose phase is random, so the
// samples fall between plant steps; the pose there is interpolated between the previous and
// the current plant state (linear in position, slerp in rotation), so no 1 ms grid beats
// against the controller's cycle. Errors: white noise (position per axis, orientation as a
// small rotation vector per axis) plus a slowly varying systematic error, a first-order
// Gauss-Markov process per axis, in position of sigma = half the maximum permissible error
// U = constant + perM x distance from the station, in orientation of its own sigma. Delivery
// latency_s later plus a uniform jitter, never overtaking an earlier sample, through a small
// ring (no allocation). Time stamps are the tracker's: true time plus a constant offset and a
// white jitter. Samples are lost in transit with dropout_probability; the beam breaks at random
// (beam_break_rate_per_s), by fault, or while any cable passes within beam_clearance_m of the
// line from the station to the target (PlantPort::beamBlocked); the tracker then reports
// BeamBroken, then Searching for reacquire_s, then Locked again. Sequence numbers count every
// measurement cycle, so a lost sample shows as a gap. Faults from the FaultBook act on top.
// The same instrument measures the commissioning target on the feed platform
// (PlantPort::feedTargetPose) for the platform's kinematic calibration: a second tracker of
// this class on TrackedTarget::FeedTarget, with its own noise and systematic error (taken as
// independent of the cabin target's: conservative, as the two share station and direction).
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

enum class TrackedTarget : std::uint8_t {
    CabinTarget,  ///< PlantPort::targetPose, what the controller tracks
    FeedTarget,   ///< PlantPort::feedTargetPose, the commissioning target
};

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
        std::uint64_t beamBlocked = 0;       ///< cycles with a cable across the beam
    };

    SimPoseTracker(PlantPort& plant, const Config& config, const SimTrackerSettings& settings,
                   const FaultBook& faults, std::uint64_t seed,
                   TrackedTarget target = TrackedTarget::CabinTarget);

    devices::Result configure() override;
    devices::Result activate() override;
    devices::Result deactivate() override;
    devices::Result reset() override;
    devices::DeviceStatus status() const override;

    devices::Result latest(devices::PoseSample& out) override;

    /// Once after every plant step: measures when a cycle is due, delivers what is due.
    void update();

    const Statistics& statistics() const { return statistics_; }
    /// The tracker's measurement period in true time (nominal period / clock rate).
    double truePeriodS() const { return periodS_; }
    /// The systematic position error now (m, global axes).
    Vec3 systematicErrorM() const;
    devices::TrackerLock lock() const { return lock_; }

  private:
    struct InTransit {
        devices::PoseSample sample;
        double deliverAtS = 0.0;
    };

    double nowS() const { return plant_.timeS(); }
    Transform trueTarget() const;
    bool answering();
    void measure(double now, const Transform& truth, const EffectiveFaults& faults);
    Transform interpolatedTarget(double timeS) const;
    void updateLock(double now, bool injectedBeamBreak);
    void clearTransit();

    PlantPort& plant_;
    const FaultBook& faults_;
    TrackedTarget target_;
    SimTrackerSettings settings_;
    double periodS_;  ///< in true time
    double orientationNoiseRad_;
    double orientationSystematicRad_;
    double lastDeliverAtS_ = 0.0;
    double lastStampS_ = -1e300;
    double lastMeasureS_ = 0.0;
    // The plant's target at the previous update(), for samples between plant steps.
    double previousTimeS_ = 0.0;
    Transform previousTarget_ = Transform::Identity();
    Transform currentTarget_ = Transform::Identity();
    // Gauss-Markov states, unit variance: position x, y, z, then rotation x, y, z.
    Vec6 systematic_ = Vec6::Zero();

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
