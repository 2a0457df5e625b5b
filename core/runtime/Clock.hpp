#pragma once
// The time base of the runtime: a real steady clock for real-time runs, and a virtual clock that
// a headless simulation advances as fast as it can. Components that need time (the macro plan
// worker's readiness stamps, loop pacing) ask a Clock instead of std::chrono, so the same code
// runs in both.
#include <atomic>
#include <chrono>
#include <cstdint>

namespace m3 {

class Clock {
  public:
    virtual ~Clock() = default;
    /// Seconds since the clock's epoch; monotone; callable from any thread, never blocks.
    virtual double nowS() const = 0;
    /// Blocks the calling thread until nowS() >= tS (or the clock is interrupted).
    virtual void sleepUntilS(double tS) = 0;
    /// True for a clock that only moves when a simulation advances it. On such a clock work
    /// costs no time: a computation done between two readings took zero clock time, however
    /// long it took on the wall (see MacroPlanWorker for what that means for planning).
    virtual bool simulated() const = 0;
};

/// std::chrono::steady_clock, epoch at construction.
class SteadyClock final : public Clock {
  public:
    SteadyClock() : epoch_(std::chrono::steady_clock::now()) {}
    double nowS() const override {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
    }
    void sleepUntilS(double tS) override;
    bool simulated() const override { return false; }

  private:
    std::chrono::steady_clock::time_point epoch_;
};

/// Simulated time. The simulation (one thread) calls advanceTo/advanceBy; any thread may read
/// it or sleep on it. advanceTo never blocks (a store and a notify, which is a no-op without
/// sleepers).
class VirtualClock final : public Clock {
  public:
    explicit VirtualClock(double startS = 0.0) : nowS_(startS) {}
    double nowS() const override { return nowS_.load(std::memory_order_acquire); }
    void sleepUntilS(double tS) override;
    bool simulated() const override { return true; }

    /// Moves time forward to tS (earlier values are ignored: time never runs back).
    void advanceTo(double tS);
    void advanceBy(double dtS) { advanceTo(nowS() + dtS); }
    /// Wakes every sleeper for good (shutdown): sleepUntilS then returns at once.
    void interrupt();

  private:
    std::atomic<double> nowS_;
    std::atomic<std::uint32_t> generation_{0};
    std::atomic<bool> interrupted_{false};
};

}  // namespace m3
