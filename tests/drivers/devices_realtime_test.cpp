// The device calls a control loop makes — and the simulated world's step — do not touch the
// heap, their results are plain values, and the world's clock runs as fast as it can or at
// the wall clock's pace.
#include <gtest/gtest.h>

#include <chrono>
#include <type_traits>

#include "tests/drivers/DeviceTestWorld.hpp"

#include "tests/core/AllocationCounter.hpp"  // gAllocations: this executable's heap allocations

namespace m3::sim::test {
namespace {

static_assert(std::is_trivially_copyable_v<devices::Result>);
static_assert(std::is_trivially_copyable_v<devices::DeviceStatus>);
static_assert(std::is_trivially_copyable_v<devices::CableDrivesFeedback>);
static_assert(std::is_trivially_copyable_v<devices::StewartFeedback>);
static_assert(std::is_trivially_copyable_v<devices::PulseCommand>);
static_assert(std::is_trivially_copyable_v<devices::LegSetpoints>);

TEST(DevicesRealTime, TheControlLoopsCallsDoNotAllocate) {
    TestWorld w;
    w.activateAll();
    w.homeLegs();
    // One fault of each kind acting, so that their paths run too.
    FaultId id = 0;
    FaultSpec wrong;
    wrong.device = FaultDevice::CableDrives;
    wrong.mode = FaultMode::Wrong;
    wrong.channel = 1;
    wrong.bias = 3.0;
    ASSERT_TRUE(w.world.injectFault(wrong, id).ok());
    FaultSpec delayed;
    delayed.device = FaultDevice::PoseTracker;
    delayed.mode = FaultMode::Delayed;
    delayed.delayS = 0.02;
    ASSERT_TRUE(w.world.injectFault(delayed, id).ok());
    FaultSpec lossy;
    lossy.device = FaultDevice::StewartController;
    lossy.mode = FaultMode::Intermittent;
    lossy.dropFraction = 0.1;
    ASSERT_TRUE(w.world.injectFault(lossy, id).ok());

    const std::size_t before = gAllocations;
    int okCalls = 0;
    for (int k = 0; k < 5000; ++k) {
        devices::PulseCommand c;
        c.channels[k % kCableCount] = {5, 1000.0};
        okCalls += w.drives().command(c).ok();
        devices::CableDrivesFeedback cf;
        okCalls += w.drives().read(cf).ok();
        devices::LegSetpoints s;
        s.timeS = w.world.timeS();
        for (auto& a : s.axes) a = {100, 0.0};
        okCalls += w.legs().stream(s).ok();
        devices::StewartFeedback lf;
        okCalls += w.legs().read(lf).ok();
        devices::PoseSample p;
        okCalls += w.tracker().latest(p).ok();
        const devices::DeviceStatus st = w.legs().status();
        okCalls += st.simulated;
        w.world.step();
    }
    // Refusals with reasons do not allocate either.
    okCalls += w.drives().configure().ok();
    devices::PulseCommand bad;
    bad.channels[0] = {1, -5.0};
    okCalls += w.drives().command(bad).ok();
    EXPECT_EQ(gAllocations - before, 0u);
    EXPECT_GT(okCalls, 25000);
}

TEST(DevicesRealTime, VirtualTimeRunsFastAndRealTimeKeepsPace) {
    TestWorld w;
    w.activateAll();
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(w.world.advance(10.0), 10000);  // 1 ms steps
    const double fastS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(fastS, 2.0);  // far faster than real time
    EXPECT_NEAR(w.world.timeS(), 10.0, 1e-9);

    w.world.setPacing(Pacing::RealTime);
    const auto t1 = std::chrono::steady_clock::now();
    EXPECT_EQ(w.world.advance(0.25), 250);
    const double pacedS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    EXPECT_GE(pacedS, 0.25);
    EXPECT_LT(pacedS, 0.5);
}

}  // namespace
}  // namespace m3::sim::test
