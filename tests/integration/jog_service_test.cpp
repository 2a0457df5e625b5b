// Jogs through the machine service in real time: a client thread presses (a continuous jog,
// renewed every 0.1 s as a held button would), releases by going silent (the deadman stops
// it), and steps once; refusals come back with the core's reason.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "app/service/MachineService.hpp"
#include "core/sky/UtcTime.hpp"
#include "tests/core/ObservationFixtures.hpp"
#include "tests/core/ScratchFiles.hpp"
#include "tests/integration/MachineServiceWaits.hpp"
#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new test::ScratchFiles("m3-jog-service"));

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using test::latest;
using test::waitFor;
using test::wallSince;

TEST(JogService, PressRenewSilenceStepAndRefusalThroughTheService) {
    app::MachineServiceOptions options;
    options.session.seed = 3;
    options.queuePath = (test::ScratchFiles::freshDir("jog") / "queue.sqlite").string();
    app::MachineService service(test::shippedFiftyMetreModel(),
                                sim::loadSimSettings(test::defaultConfigPath()), options);
    service.start();
    std::string reason;
    ASSERT_TRUE(service.bringUp(reason, 60.0)) << reason;
    app::ServiceSnapshot s;
    ASSERT_TRUE(waitFor(
        service, 40.0,
        [](const app::ServiceSnapshot& x) {
            return x.state == SupervisorState::Homed && x.platformAtHome;
        },
        &s));
    // The positioning move's last setpoint, then a moment at rest.
    std::this_thread::sleep_for(300ms);

    // Refused outside the limits, with the core's reason.
    const app::CommandReply bad =
        service.submit(app::Command::jogStart(JogRequest::increment(JogKind::Leg, 7, 0.001))).get();
    EXPECT_FALSE(bad.accepted);
    EXPECT_NE(bad.reason.find("axis 7 out of range"), std::string::npos) << bad.reason;

    // Press: a continuous jog renewed every 0.1 s for 1 s of wall time.
    const app::CommandReply press =
        service.submit(app::Command::jogStart(JogRequest::continuous(JogKind::Leg, 0, +1, 1.0)))
            .get();
    ASSERT_TRUE(press.accepted) << press.reason;
    for (int k = 0; k < 10; ++k) {
        std::this_thread::sleep_for(100ms);
        EXPECT_TRUE(service.submit(app::Command::jogRenew()).get().accepted);
    }
    ASSERT_TRUE(service.latest(s));
    EXPECT_TRUE(s.jog.active);
    EXPECT_EQ(s.jog.kind, JogKind::Leg);
    EXPECT_GT(s.jog.travelM, 0.003);
    const double atSilence = s.jog.travelM;
    const auto silent = Clock::now();
    // Silence (a frozen client): the deadman stops it.
    ASSERT_TRUE(waitFor(
        service, 3.0, [](const app::ServiceSnapshot& x) { return !x.jog.active; }, &s));
    const double stopS = std::chrono::duration<double>(Clock::now() - silent).count();
    std::printf("[ measured ] service deadman: stopped %.2f s after the last renewal, %.3f mm on\n",
                stopS, 1e3 * (s.jog.travelM - atSilence));
    EXPECT_NE(std::string(s.jog.reason.c_str()).find("not renewed"), std::string::npos)
        << s.jog.reason.c_str();
    EXPECT_LT(stopS, 1.5);
    EXPECT_LT(s.jog.travelM - atSilence, 0.01 * (0.3 + 0.2) + 0.0025 + 0.001);

    // One step of 0.1 mm: the readout's encoders follow it to a few counts.
    std::this_thread::sleep_for(300ms);
    ASSERT_TRUE(service.latest(s));
    const double before = s.jog.actual[0];
    ASSERT_TRUE(
        service.submit(app::Command::jogStart(JogRequest::increment(JogKind::Leg, 0, 0.0001)))
            .get()
            .accepted);
    ASSERT_TRUE(waitFor(
        service, 3.0, [](const app::ServiceSnapshot& x) { return !x.jog.active; }, &s));
    std::this_thread::sleep_for(500ms);
    ASSERT_TRUE(service.latest(s));
    EXPECT_NEAR(s.jog.actual[0] - before, 0.0001, 3e-6);

    // A mode change cancels: a jog, then disable.
    ASSERT_TRUE(
        service.submit(app::Command::jogStart(JogRequest::continuous(JogKind::Leg, 0, -1, 0.5)))
            .get()
            .accepted);
    const app::CommandReply off =
        service.submit(app::Command::operatorCommand(OperatorCommand::Disable)).get();
    EXPECT_TRUE(off.accepted) << off.reason;
    ASSERT_TRUE(waitFor(
        service, 1.0,
        [](const app::ServiceSnapshot& x) {
            return !x.jog.active && x.state == SupervisorState::Disabled;
        },
        &s));
    EXPECT_NE(std::string(s.jog.reason.c_str()).find("cancelled"), std::string::npos);
    const app::CommandReply refused =
        service.submit(app::Command::jogStart(JogRequest::increment(JogKind::Leg, 0, 0.001))).get();
    EXPECT_FALSE(refused.accepted);
    EXPECT_EQ(refused.reason,
              "jog refused: the machine is disabled; jogs are allowed only when homed");
    service.stop();
}

}  // namespace
}  // namespace m3
