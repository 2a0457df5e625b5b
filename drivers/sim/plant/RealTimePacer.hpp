#pragma once
// Paces a simulation loop to the wall clock: the plant's clock is virtual and runs as fast as
// it can; a loop that wants real time calls pace(plant time) after each chunk of steps, which
// sleeps until the wall clock has caught up (scaled by `speedFactor`: 2 runs twice as fast as
// real time). It never sleeps to make up for lost time: a loop that falls behind is reported
// (lag), not accelerated.
#include <chrono>

namespace m3::sim {

class RealTimePacer {
  public:
    using Clock = std::chrono::steady_clock;

    explicit RealTimePacer(double speedFactor = 1.0) : speedFactor_(speedFactor) {}

    /// The wall-clock instant that corresponds to simulated time `simTimeS`.
    void start(double simTimeS);
    /// Sleeps until wall time reaches the instant of `simTimeS`; returns how far the wall
    /// clock was already past it (s, >= 0: the loop is behind by that much).
    double pace(double simTimeS);
    double speedFactor() const { return speedFactor_; }

  private:
    double speedFactor_;
    Clock::time_point startWall_{};
    double startSimS_ = 0.0;
    bool started_ = false;
};

}  // namespace m3::sim
