#include "drivers/sim/SimWorld.hpp"

#include <stdexcept>
#include <string>
#include <thread>

namespace m3::sim {

namespace {
/// Independent streams per device from one seed (splitmix64's increment, so that the
/// generators never start alike).
std::uint64_t deviceSeed(std::uint64_t seed, std::uint64_t device) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (device + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
}  // namespace

SimWorld::SimWorld(PlantPort& plant, PlantStep stepPlant, const Config& config,
                   const SimSettings& settings)
    : plant_(plant),
      stepPlant_(std::move(stepPlant)),
      stepS_(settings.plant.timing.stepS),
      drives_(plant, config, faults_, deviceSeed(settings.seed, 0)),
      legs_(plant, config, faults_, deviceSeed(settings.seed, 1)),
      tracker_(plant, config, settings.tracker, faults_, deviceSeed(settings.seed, 2)),
      feedTracker_(plant, config, settings.tracker, faults_, deviceSeed(settings.seed, 3),
                   TrackedTarget::FeedTarget) {
    for (const FaultSpec& spec : settings.faults) {
        FaultId id = 0;
        const devices::Result r = faults_.add(spec, plant_.timeS(), id);
        if (!r.ok())
            throw std::invalid_argument("configured fault: " + std::string(r.reason.view()));
    }
}

void SimWorld::step() {
    stepPlant_(stepS_);
    drives_.update();
    legs_.update();
    tracker_.update();
    feedTracker_.update();
}

std::int64_t SimWorld::advance(double durationS) {
    const double endS = plant_.timeS() + durationS - 0.5 * stepS_;
    const double startS = plant_.timeS();
    const auto wallStart = std::chrono::steady_clock::now();
    std::int64_t steps = 0;
    while (plant_.timeS() < endS) {
        step();
        ++steps;
        if (pacing_ == Pacing::RealTime) {
            const auto due =
                wallStart + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(plant_.timeS() - startS));
            std::this_thread::sleep_until(due);
        }
    }
    return steps;
}

devices::Result SimWorld::injectFault(const FaultSpec& spec, FaultId& id) {
    return faults_.add(spec, plant_.timeS(), id);
}

devices::Result SimWorld::clearFault(FaultId id) {
    if (faults_.remove(id)) return devices::Result::success();
    return devices::Result::failure(devices::ResultCode::InvalidArgument, "no fault with id %u",
                                    id);
}

void SimWorld::clearAllFaults() {
    faults_.clear();
}

std::size_t SimWorld::listFaults(std::span<FaultRecord> out, bool includeScheduled) const {
    const double now = plant_.timeS();
    std::size_t n = 0;
    for (const FaultRecord& r : faults_.records()) {
        if (n == out.size()) break;
        const bool active = r.spec.activeAt(now);
        const bool scheduled = r.spec.startS > now;
        if (active || (includeScheduled && scheduled)) out[n++] = r;
    }
    return n;
}

}  // namespace m3::sim
