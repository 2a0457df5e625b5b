// The control loop does not allocate: while the controller tracks the paper's arc on the
// simulated world, its cycles make no heap allocation on the loop's thread (the planner worker
// allocates on its own thread, which is why the count is per thread). Its speed is measured by
// the benchmarks (tests/bench/controller_bench.cpp), not here.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "tests/core/AllocationCounter.hpp"
#include "tests/integration/SessionFixture.hpp"

// GCC cannot see that the replaced new and delete pair malloc with free.

namespace m3 {
namespace {

TEST(ControlLoop, CyclesWhileTrackingDoNotAllocate) {
    const Config config = loadConfig(test::defaultConfigPath());
    app::ScenarioOptions options;
    options.scenario = app::Scenario::PaperArc;
    app::SimSession session(config, sim::loadSimSettings(test::defaultConfigPath()), options);
    std::string reason;
    ASSERT_TRUE(session.bringUp(reason)) << reason;
    ASSERT_TRUE(session.loadScenarioPath(reason)) << reason;
    ASSERT_TRUE(session.controller().command(OperatorCommand::Start).accepted);
    session.advance(12.0);
    ASSERT_EQ(session.controller().supervisor().state(), SupervisorState::Tracking);
    std::size_t allocations = 0;
    int commanded = 0;
    for (int k = 0; k < 3000; ++k) {  // about 9 s of tracking, several coarse steps
        session.advanceWorldOnePeriod();
        const std::size_t before = gAllocations;
        session.controller().cycle();
        allocations += gAllocations - before;
        if (session.controller().snapshot().legsCommanded) ++commanded;
    }
    EXPECT_EQ(allocations, 0u);
    EXPECT_EQ(commanded, 3000);  // every cycle streamed the legs
    EXPECT_EQ(session.controller().supervisor().state(), SupervisorState::Tracking);
}

}  // namespace
}  // namespace m3
