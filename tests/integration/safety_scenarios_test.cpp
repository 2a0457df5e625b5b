// Safety reactions driven by the simulators' fault injection, on the whole stack: the state
// reached, the alarm's text, and that no actuator received a command it should not.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/trajectory/HoldFeedPath.hpp"
#include "core/workspace/ReferencePaths.hpp"
#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

bool anyAlarmContains(const std::vector<std::string>& alarms, const std::string& part) {
    return std::any_of(alarms.begin(), alarms.end(),
                       [&](const std::string& a) { return a.find(part) != std::string::npos; });
}

/// The texts of the alarms raised after sequence number `after` (what followed a fault).
std::vector<std::string> alarmsAfter(const Supervisor& supervisor, std::uint64_t after) {
    std::vector<std::string> out;
    const AlarmLog& log = supervisor.alarms();
    for (std::uint64_t s = after + 1; s <= log.latestSequence(); ++s)
        if (const Alarm* a = log.find(s)) out.emplace_back(a->text.c_str());
    return out;
}

class SafetyScenario : public ::testing::Test {
  protected:
    void SetUp() override {
        config = loadConfig(test::defaultConfigPath());
        app::ScenarioOptions options;
        options.scenario = app::Scenario::PaperArc;
        session = std::make_unique<app::SimSession>(
            config, sim::loadSimSettings(test::defaultConfigPath()), options);
        std::string reason;
        ASSERT_TRUE(session->bringUp(reason)) << reason;
        ASSERT_TRUE(session->loadScenarioPath(reason)) << reason;
        ASSERT_TRUE(session->controller().command(OperatorCommand::Start).accepted);
        session->advance(15.0);  // through the preadjustment into tracking
        ASSERT_EQ(session->controller().supervisor().state(), SupervisorState::Tracking);
        // A clean start: no alarm from bring-up to tracking (a tracker not yet acquired at
        // the first cycle is not a lock lost).
        ASSERT_TRUE(session->alarms().empty()) << session->alarms().front();
    }

    /// Alarms raised since the last inject() (or the fixture's start).
    std::vector<std::string> newAlarms() {
        return alarmsAfter(session->controller().supervisor(), faultSequence);
    }

    SupervisorState state() { return session->controller().supervisor().state(); }

    std::int64_t pendingPulses() {
        devices::CableDrivesFeedback f;
        session->world().cableDrives().read(f);
        std::int64_t total = 0;
        for (auto p : f.pendingPulses) total += std::abs(p);
        return total;
    }

    void inject(const sim::FaultSpec& spec) {
        faultSequence = session->controller().supervisor().alarms().latestSequence();
        sim::FaultId id{};
        ASSERT_TRUE(session->world().injectFault(spec, id).ok());
    }

    sim::FaultSpec fault(sim::FaultDevice device, sim::FaultMode mode,
                         int channel = sim::kAllChannels) {
        sim::FaultSpec spec;
        spec.device = device;
        spec.mode = mode;
        spec.channel = channel;
        spec.startS = session->timeS();
        return spec;
    }

    /// Over `durationS`, no leg setpoint is streamed and no pulse left pending.
    void expectActuatorsQuiet(double durationS) {
        const double period = 1.0 / config.tracker.rateHz;
        for (double t = 0.0; t < durationS; t += period) {
            session->advance(period);
            EXPECT_FALSE(session->controller().snapshot().legsCommanded) << "at +" << t << " s";
            EXPECT_EQ(pendingPulses(), 0) << "at +" << t << " s";
        }
    }

    Config config;
    std::unique_ptr<app::SimSession> session;
    std::uint64_t faultSequence = 0;
};

TEST_F(SafetyScenario, EStopStopsEverythingWithinOneCycle) {
    faultSequence = session->controller().supervisor().alarms().latestSequence();
    ASSERT_TRUE(session->controller().command(OperatorCommand::EStop).accepted);
    EXPECT_EQ(state(), SupervisorState::EStop);
    session->advance(1.0 / config.tracker.rateHz);
    devices::StewartFeedback legs;
    session->world().stewartController().read(legs);
    EXPECT_FALSE(legs.enabled);
    expectActuatorsQuiet(1.0);
    EXPECT_TRUE(anyAlarmContains(newAlarms(), "e-stop")) << session->alarms().back();
}

TEST_F(SafetyScenario, TrackerBeamBreakHoldsTheFeedAndStopsTheWinches) {
    auto spec = fault(sim::FaultDevice::PoseTracker, sim::FaultMode::BeamBreak);
    spec.durationS = 1.0;
    inject(spec);
    session->advance(0.2);
    EXPECT_EQ(state(), SupervisorState::Holding);
    EXPECT_TRUE(anyAlarmContains(newAlarms(), "tracker lock lost"));
    const double progress = session->controller().snapshot().sync.fineProgress;
    for (int k = 0; k < 100; ++k) {
        session->advance(0.01);
        EXPECT_EQ(pendingPulses(), 0);
        EXPECT_EQ(session->controller().snapshot().sync.fineProgress, progress);  // feed held
    }
    // The beam is back and the data fresh: holding persists until the operator resumes.
    session->advance(3.0);
    EXPECT_EQ(state(), SupervisorState::Holding);
    ASSERT_TRUE(session->controller().command(OperatorCommand::Resume).accepted)
        << session->controller().snapshot().lastRefusal.c_str();
    session->advance(2.0);
    EXPECT_EQ(state(), SupervisorState::Tracking);
    EXPECT_GT(session->controller().snapshot().sync.fineProgress, progress);
}

TEST_F(SafetyScenario, OneWinchDriveFaultStopsAllAxes) {
    inject(fault(sim::FaultDevice::CableDrives, sim::FaultMode::WinchFault, 2));
    session->advance(0.1);
    EXPECT_EQ(state(), SupervisorState::Fault);
    EXPECT_TRUE(anyAlarmContains(newAlarms(), "winch 3 drive fault"));
    expectActuatorsQuiet(0.5);
}

TEST_F(SafetyScenario, LegOverloadFaultsTheMachine) {
    auto spec = fault(sim::FaultDevice::StewartController, sim::FaultMode::LegOverload, 0);
    spec.forceN = 3000.0;
    inject(spec);
    session->advance(0.5);
    EXPECT_EQ(state(), SupervisorState::Fault);
    EXPECT_TRUE(anyAlarmContains(newAlarms(), "leg 1")) << session->alarms().back();
    expectActuatorsQuiet(0.5);
}

TEST_F(SafetyScenario, TrackerGarbageNeverReachesTheLegs) {
    auto spec = fault(sim::FaultDevice::PoseTracker, sim::FaultMode::Garbage);
    spec.garbage = sim::GarbageKind::NotANumber;
    spec.durationS = 1.0;
    inject(spec);
    for (int k = 0; k < 60; ++k) {
        session->advance(0.01);
        EXPECT_TRUE(session->controller().snapshot().legTargetsM.allFinite());
    }
    EXPECT_EQ(state(), SupervisorState::Holding);
    EXPECT_TRUE(anyAlarmContains(newAlarms(), "tracker samples rejected"))
        << session->alarms().back();
}

TEST_F(SafetyScenario, ResetNeverRestartsMotion) {
    inject(fault(sim::FaultDevice::CableDrives, sim::FaultMode::WinchFault, 0));
    session->advance(0.1);
    ASSERT_EQ(state(), SupervisorState::Fault);
    session->world().clearAllFaults();
    const CommandResult reset = session->controller().command(OperatorCommand::Reset);
    EXPECT_TRUE(reset.accepted) << reset.reason.c_str();
    EXPECT_EQ(state(), SupervisorState::Disabled);
    expectActuatorsQuiet(1.0);
    EXPECT_EQ(state(), SupervisorState::Disabled);
    // And a start from there is refused with the reason.
    const CommandResult start = session->controller().command(OperatorCommand::Start);
    EXPECT_FALSE(start.accepted);
    EXPECT_FALSE(start.reason.empty());
}

}  // namespace
}  // namespace m3

namespace m3 {
namespace {

TEST(PlanSafety, AnInfeasiblePointOfTheLoadedPathFaultsTheMachineWithThePlannersReason) {
    // A hold 60 m beside the focal surface, outside the towers: no cable lengths reach it.
    // Without the fault the feed would wait at N_0 for ever.
    const Config config = loadConfig(test::defaultConfigPath());
    app::ScenarioOptions options;
    options.scenario = app::Scenario::Hold;
    app::SimSession session(config, sim::loadSimSettings(test::defaultConfigPath()), options);
    std::string reason;
    ASSERT_TRUE(session.bringUp(reason)) << reason;
    const std::uint64_t before = session.controller().supervisor().alarms().latestSequence();
    const Vec3 unreachable = zenithFocalPoint(config.reflector) + Vec3(60.0, 0.0, 0.0);
    const CommandResult loaded = session.controller().loadPath(
        std::make_shared<HoldFeedPath>(config.reflector, unreachable, 60.0), ControllerOptions{});
    ASSERT_TRUE(loaded.accepted) << loaded.reason.c_str();
    session.advance(2.0);
    EXPECT_EQ(session.controller().supervisor().state(), SupervisorState::Fault);
    const std::vector<std::string> raised = alarmsAfter(session.controller().supervisor(), before);
    ASSERT_FALSE(raised.empty());
    EXPECT_NE(raised.front().find("planner: coarse point 0 infeasible"), std::string::npos)
        << raised.front();
}

}  // namespace
}  // namespace m3
