#pragma once
// The simulated world: the plant and the three simulated devices on one clock. Each step
// advances the plant by its fixed time step, then lets every device act on the plant's new
// state (pulse trains, servo updates, tracker measurements), so that the devices always see a
// consistent world. The clock runs as fast as the machine allows (headless runs) or is paced
// to the wall clock (real time). It is also the SimulationControl: faults from the
// configuration are scheduled at construction, more can be injected while it runs.
#include <chrono>
#include <cstdint>
#include <functional>
#include <span>

#include "core/config/Config.hpp"
#include "drivers/sim/FaultBook.hpp"
#include "drivers/sim/PlantPort.hpp"
#include "drivers/sim/SimCableDrives.hpp"
#include "drivers/sim/SimPoseTracker.hpp"
#include "drivers/sim/SimSettings.hpp"
#include "drivers/sim/SimStewartController.hpp"
#include "drivers/sim/SimulationControl.hpp"

namespace m3::sim {

enum class Pacing : std::uint8_t {
    AsFastAsPossible,  ///< virtual time: as fast as the machine computes
    RealTime,          ///< one simulated second per wall-clock second
};

class SimWorld final : public SimulationControl {
  public:
    /// Advances the plant by one step of `stepS` seconds (the plant's own step function; the
    /// plant's PlantPort has none).
    using PlantStep = std::function<void(double stepS)>;

    /// `plant` and everything it refers to must outlive the world. The step is
    /// settings.plant.timing.stepS. Throws std::invalid_argument when a configured fault is
    /// invalid (the loader has checked them already).
    SimWorld(PlantPort& plant, PlantStep stepPlant, const Config& config,
             const SimSettings& settings);

    SimCableDrives& cableDrives() { return drives_; }
    SimStewartController& stewartController() { return legs_; }
    SimPoseTracker& poseTracker() { return tracker_; }
    /// The same instrument on the commissioning target on the feed platform (kinematic
    /// calibration); idle, and free of cost, until configured and activated.
    SimPoseTracker& feedTargetTracker() { return feedTracker_; }
    PlantPort& plant() { return plant_; }

    double stepS() const { return stepS_; }
    void setPacing(Pacing pacing) { pacing_ = pacing; }
    Pacing pacing() const { return pacing_; }

    /// One plant step, then the devices.
    void step();
    /// Whole steps until at least `durationS` more simulated time has passed (paced if
    /// RealTime). Returns the number of steps taken.
    std::int64_t advance(double durationS);

    // SimulationControl
    devices::Result injectFault(const FaultSpec& spec, FaultId& id) override;
    devices::Result clearFault(FaultId id) override;
    void clearAllFaults() override;
    std::size_t listFaults(std::span<FaultRecord> out, bool includeScheduled) const override;
    double timeS() const override { return plant_.timeS(); }

  private:
    PlantPort& plant_;
    PlantStep stepPlant_;
    double stepS_;
    Pacing pacing_ = Pacing::AsFastAsPossible;
    FaultBook faults_;
    SimCableDrives drives_;
    SimStewartController legs_;
    SimPoseTracker tracker_;
    SimPoseTracker feedTracker_;
};

}  // namespace m3::sim
