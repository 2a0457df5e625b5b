#include "core/runtime/Clock.hpp"

#include <cmath>
#include <thread>

namespace m3 {

void SteadyClock::sleepUntilS(double tS) {
    if (!std::isfinite(tS)) return;
    std::this_thread::sleep_until(epoch_ +
                                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(tS)));
}

void VirtualClock::sleepUntilS(double tS) {
    for (;;) {
        // Generation first: an advance after this load changes it, so wait() cannot miss it.
        const std::uint32_t seen = generation_.load(std::memory_order_acquire);
        if (interrupted_.load(std::memory_order_acquire) || !(nowS() < tS)) return;
        generation_.wait(seen, std::memory_order_acquire);
    }
}

void VirtualClock::advanceTo(double tS) {
    if (!(tS > nowS())) return;
    nowS_.store(tS, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_acq_rel);
    generation_.notify_all();
}

void VirtualClock::interrupt() {
    interrupted_.store(true, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_acq_rel);
    generation_.notify_all();
}

}  // namespace m3
