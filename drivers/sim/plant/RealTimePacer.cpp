#include "drivers/sim/plant/RealTimePacer.hpp"

#include <thread>

namespace m3::sim {

void RealTimePacer::start(double simTimeS) {
    startWall_ = Clock::now();
    startSimS_ = simTimeS;
    started_ = true;
}

double RealTimePacer::pace(double simTimeS) {
    if (!started_) start(simTimeS);
    const auto due =
        startWall_ + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>((simTimeS - startSimS_) / speedFactor_));
    const auto now = Clock::now();
    if (now >= due) return std::chrono::duration<double>(now - due).count();
    std::this_thread::sleep_until(due);
    return 0.0;
}

}  // namespace m3::sim
