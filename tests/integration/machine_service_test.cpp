// The machine service on the simulated world in real time: real threads, the wall clock. Each
// test runs its own service for a few seconds of wall time (the observation tests about half a
// minute: bring-up, a short slew, the preadjustment and the track take what they take).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "app/service/MachineService.hpp"
#include "core/sky/UtcTime.hpp"
#include "tests/core/ObservationFixtures.hpp"
#include "tests/core/ScratchFiles.hpp"
#include "tests/integration/MachineServiceWaits.hpp"
#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new test::ScratchFiles("m3-machine-service"));

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using test::latest;
using test::waitFor;
using test::wallSince;

const Config& fieldModel() {
    return test::shippedFiftyMetreModel();
}

double nightStart() {
    double t = 0.0;
    std::string error;
    EXPECT_TRUE(sky::parseIso8601("2026-12-18T01:00:00Z", t, error)) << error;
    return t;
}

std::unique_ptr<app::MachineService> makeService(const std::string& name,
                                                 int realTimePriority = 20) {
    app::MachineServiceOptions options;
    options.realTimePriority = realTimePriority;
    options.session.seed = 3;
    options.utcStartUnixS = nightStart();
    options.queuePath = (test::ScratchFiles::freshDir(name) / "queue.sqlite").string();
    return std::make_unique<app::MachineService>(
        fieldModel(), sim::loadSimSettings(test::defaultConfigPath()), options);
}

TEST(MachineService, PublishesSnapshotsAtUpTo30HzAndRunsTheWorldInRealTime) {
    auto service = makeService("snapshots");
    service->start();
    EXPECT_TRUE(service->running());
    ASSERT_TRUE(waitFor(*service, 2.0, [](const app::ServiceSnapshot&) { return true; }));
    std::this_thread::sleep_for(200ms);
    app::ServiceSnapshot first = latest(*service);
    const auto t0 = Clock::now();
    const double sim0 = service->simTimeS();
    std::uint64_t distinct = 0, lastSequence = first.sequence;
    app::ServiceSnapshot s;
    while (wallSince(t0) < 3.0) {
        if (service->latest(s) && s.sequence != lastSequence) {
            ++distinct;
            lastSequence = s.sequence;
        }
        std::this_thread::sleep_for(1ms);
    }
    const double wallS = wallSince(t0);
    const double sim1 = service->simTimeS();
    const app::ServiceSnapshot end = latest(*service);
    const double rateHz = static_cast<double>(end.sequence - first.sequence) / wallS;
    const double simRate = (sim1 - sim0) / wallS;
    std::printf(
        "  snapshots %.1f Hz (%llu seen by a 1 ms poll), simulated/wall %.4f, UTC %s, "
        "LST %.3f deg\n",
        rateHz, static_cast<unsigned long long>(distinct), simRate,
        sky::formatIso8601(end.utcUnixS, 3).c_str(), end.localSiderealDeg);
    EXPECT_LE(rateHz, 30.0);
    EXPECT_GE(rateHz, 20.0);
    EXPECT_GE(static_cast<double>(distinct), 0.95 * rateHz * wallS);
    EXPECT_NEAR(simRate, 1.0, 0.02);
    // The simulated UTC is the start plus the simulated time elapsed.
    EXPECT_NEAR(end.utcUnixS - first.utcUnixS, end.simTimeS - first.simTimeS, 1e-6);
    EXPECT_GT(end.utcUnixS, nightStart());
    EXPECT_LT(end.utcUnixS, nightStart() + 10.0);
    // The local sidereal time: a source at right ascension LST and declination = latitude is
    // at the zenith then (to the precession since J2000, about 0.36 deg in 2026).
    sky::SourceCoordinates overhead;
    overhead.raDeg = end.localSiderealDeg;
    overhead.decDeg = fieldModel().site.latitudeDeg;
    const double zenithDeg = service->sky().observe(overhead, end.utcUnixS).zenithDeg;
    std::printf("  a source at RA = LST, dec = latitude: %.3f deg from the zenith\n", zenithDeg);
    EXPECT_LT(zenithDeg, 0.6);
    EXPECT_TRUE(end.running);
    EXPECT_FALSE(end.failed);
    EXPECT_EQ(end.state, SupervisorState::EStop);  // bring-up is the operator's

    service->stop();
    EXPECT_FALSE(service->running());
    const app::ServiceSnapshot stopped = latest(*service);
    EXPECT_FALSE(stopped.running);
    const double simAtStop = stopped.simTimeS;
    std::this_thread::sleep_for(100ms);
    EXPECT_EQ(latest(*service).simTimeS, simAtStop);  // the loop has ended
    const app::CommandReply late =
        service->submit(app::Command::operatorCommand(OperatorCommand::Reset)).get();
    EXPECT_FALSE(late.accepted);
    EXPECT_NE(late.reason.find("not running"), std::string::npos) << late.reason;
}

/// E-stop submitted from another thread: the series (one sample per cycle) says in which
/// cycle the state changed; it must be within two control cycles of the call.
void expectEStopWithinTwoCycles(app::MachineService& service, SupervisorState from) {
    std::this_thread::sleep_for(50ms);
    SupervisorState before = SupervisorState::EStop;
    service.drainSeries([&](const app::SeriesSample& x) { before = x.state; });
    EXPECT_EQ(before, from);
    double asked = 0.0;
    std::future<app::CommandReply> reply;
    std::thread stopper([&] {
        asked = service.simTimeS();
        reply = service.submit(app::Command::operatorCommand(OperatorCommand::EStop));
    });
    stopper.join();
    const app::CommandReply stopped = reply.get();
    EXPECT_TRUE(stopped.accepted) << stopped.reason;
    EXPECT_EQ(stopped.stateAfter, SupervisorState::EStop);
    std::this_thread::sleep_for(50ms);
    double firstEStopS = -1.0;
    service.drainSeries([&](const app::SeriesSample& x) {
        if (firstEStopS < 0.0 && x.state == SupervisorState::EStop) firstEStopS = x.simTimeS;
    });
    ASSERT_GE(firstEStopS, 0.0);
    std::printf("  e-stop from %s: EStop %.1f ms of simulated time after the call\n",
                toString(from), 1e3 * (firstEStopS - asked));
    EXPECT_LE(firstEStopS - asked, 2.0 * service.controlPeriodS() + 1e-9);
    EXPECT_EQ(latest(service).state, SupervisorState::EStop);
}

TEST(MachineService, CommandsFromAnotherThreadComeBackWithTheCoresReasons) {
    auto service = makeService("commands");
    service->start();
    ASSERT_TRUE(waitFor(*service, 2.0, [](const app::ServiceSnapshot& s) { return s.haveCabin; }));
    std::thread operatorThread([&] {
        const app::CommandReply early =
            service->submit(app::Command::operatorCommand(OperatorCommand::Enable)).get();
        EXPECT_FALSE(early.accepted);
        EXPECT_EQ(early.stateAfter, SupervisorState::EStop);
        EXPECT_EQ(early.reason.rfind("enable refused", 0), 0u) << early.reason;
        std::printf("  enable before reset: %s\n", early.reason.c_str());
        for (OperatorCommand c :
             {OperatorCommand::Reset, OperatorCommand::Enable, OperatorCommand::Home}) {
            const app::CommandReply r = service->submit(app::Command::operatorCommand(c)).get();
            EXPECT_TRUE(r.accepted) << toString(c) << ": " << r.reason;
        }
    });
    operatorThread.join();
    app::ServiceSnapshot s;
    const auto t0 = Clock::now();
    ASSERT_TRUE(waitFor(
        *service, 30.0,
        [](const app::ServiceSnapshot& x) {
            return x.state == SupervisorState::Homed && x.platformAtHome;
        },
        &s))
        << toString(s.state) << " " << s.lastRefusal.c_str();
    std::printf("  homed %.1f s after the home command\n", wallSince(t0));

    // E-stop from another thread, from Homed, Disabled and Enabled.
    expectEStopWithinTwoCycles(*service, SupervisorState::Homed);
    EXPECT_STRNE(latest(*service).stopReason.c_str(), "");
    for (OperatorCommand c : {OperatorCommand::Reset, OperatorCommand::Enable}) {
        const app::CommandReply r = service->submit(app::Command::operatorCommand(c)).get();
        ASSERT_TRUE(r.accepted) << toString(c) << ": " << r.reason;
        expectEStopWithinTwoCycles(*service, r.stateAfter);
        if (c == OperatorCommand::Enable) break;
        ASSERT_TRUE(
            service->submit(app::Command::operatorCommand(OperatorCommand::Reset)).get().accepted);
    }
    // From EStop (accepted always), and by the flag alone.
    EXPECT_TRUE(
        service->submit(app::Command::operatorCommand(OperatorCommand::EStop)).get().accepted);
    ASSERT_TRUE(
        service->submit(app::Command::operatorCommand(OperatorCommand::Reset)).get().accepted);
    service->eStop();
    EXPECT_TRUE(waitFor(*service, 0.2, [](const app::ServiceSnapshot& x) {
        return x.state == SupervisorState::EStop;
    }));
    service->stop();
}

TEST(MachineService, AnExceptionInTheControlThreadIsCaughtEStopsAndIsReported) {
    auto service = makeService("failure");
    service->start();
    ASSERT_TRUE(waitFor(*service, 2.0, [](const app::ServiceSnapshot& s) { return s.haveCabin; }));
    // Out of EStop first, so that the e-stop on failure is seen to happen.
    const app::CommandReply reset =
        service->submit(app::Command::operatorCommand(OperatorCommand::Reset)).get();
    ASSERT_TRUE(reset.accepted) << reset.reason;
    ASSERT_EQ(reset.stateAfter, SupervisorState::Disabled);
    service->injectFailureForTests();
    app::ServiceSnapshot s;
    ASSERT_TRUE(waitFor(
        *service, 2.0, [](const app::ServiceSnapshot& x) { return x.failed; }, &s));
    EXPECT_FALSE(s.running);
    EXPECT_EQ(s.state, SupervisorState::EStop);
    EXPECT_NE(std::string(s.failure.c_str()).find("failure injected by a test"), std::string::npos)
        << s.failure.c_str();
    EXPECT_TRUE(
        waitFor(*service, 1.0, [&](const app::ServiceSnapshot&) { return !service->running(); }));
    const app::CommandReply refused =
        service->submit(app::Command::operatorCommand(OperatorCommand::Reset)).get();
    EXPECT_FALSE(refused.accepted);
    EXPECT_NE(refused.reason.find("failure injected by a test"), std::string::npos)
        << refused.reason;
    service->stop();  // joins the ended thread
}

app::ServiceSnapshot idleTiming(const char* name, int realTimePriority) {
    auto service = makeService(name, realTimePriority);
    service->start();
    EXPECT_TRUE(waitFor(*service, 2.0, [](const app::ServiceSnapshot&) { return true; }));
    std::this_thread::sleep_for(300ms);
    service->resetTiming();
    std::this_thread::sleep_for(3s);
    const app::ServiceSnapshot s = latest(*service);
    const app::ServiceLoopTiming& t = s.timing;
    std::printf(
        "  idle, %s: %lld cycles, period mean %.4f ms (nominal %.4f), jitter p99 %.3f ms "
        "max %.3f ms, overruns %lld, cycle p99 %.0f us max %.0f us, between cycles p99 %.0f us "
        "max %.0f us, snapshot max %.0f us\n",
        s.realTimePriority ? "SCHED_FIFO" : "normal priority", static_cast<long long>(t.cycles),
        t.periodMsMean, 1e3 * s.controlPeriodS, t.jitterMsP99, t.jitterMsMax,
        static_cast<long long>(t.overruns), t.cycleUsP99, t.cycleUsMax, t.betweenUsP99,
        t.betweenUsMax, t.snapshotUsMax);
    service->stop();
    return s;
}

TEST(MachineService, TheLoopsJitterWhileIdle) {
    // At normal priority, for comparison (printed only: it is what the machine's other load
    // makes it), then as the service runs by default (SCHED_FIFO when the system allows).
    const app::ServiceSnapshot normal = idleTiming("idle-normal", 0);
    EXPECT_FALSE(normal.realTimePriority);
    const app::ServiceSnapshot s = idleTiming("idle", 20);
    const app::ServiceLoopTiming& t = s.timing;
    const double expected = 3.0 / s.controlPeriodS;
    EXPECT_NEAR(static_cast<double>(t.cycles), expected, 0.03 * expected);
    EXPECT_NEAR(t.periodMsMean, 1e3 * s.controlPeriodS, 0.02 * 1e3 * s.controlPeriodS);
    // Loose: the cores are shared with whatever else runs (ctest -j, other builds); measured
    // 0-8 of 991 under SCHED_FIFO on the shared build machine.
    EXPECT_LT(static_cast<double>(t.overruns), 0.02 * static_cast<double>(t.cycles));
    EXPECT_LT(t.jitterMsP99, 1e3 * s.controlPeriodS);
    EXPECT_EQ(t.runnerTicks, 0);  // the queue is not running
}

/// A source at the zenith of the field model's site a minute after the service's UTC start
/// (ICRS right ascension = the local sidereal time, declination = the latitude; precession
/// since J2000 puts it about 0.4 deg off): the slew from the zenith, where the machine powers
/// up, is a few seconds instead of 3C 286's two minutes.
obs::Observation zenithTrack(app::MachineService& service, double durationS) {
    const app::ServiceSnapshot s = latest(service);
    obs::Observation o;
    o.source.name = "zenith test source";
    o.source.raDeg = std::fmod(
        s.localSiderealDeg + (nightStart() + 60.0 - s.utcUnixS) * (360.0 / 86164.0905), 360.0);
    o.source.decDeg = fieldModel().site.latitudeDeg;
    o.mode = obs::Mode::Track;
    o.durationS = durationS;
    return o;
}

/// Runs the observation through the service's runner; drains the series at 30 Hz meanwhile.
struct Tracked {
    std::int64_t samplesTracking = 0;
    double firstTrackingS = -1.0, lastTrackingS = -1.0;
    std::int64_t gaps = 0;  ///< consecutive samples more than 1.5 periods apart
    std::int64_t total = 0;
};

TEST(MachineService, AnObservationRunsThroughTheServicesRunnerAndCompletes) {
    // LONG: about 80 s of wall time, all of it the machine's own in real time: homing (18 s),
    // the slew (12 s with its ramps), the 10 s preadjustment, the 20 s track.
    auto service = makeService("observation");
    service->start();
    std::string reason;
    ASSERT_TRUE(waitFor(*service, 2.0, [](const app::ServiceSnapshot&) { return true; }));
    ASSERT_TRUE(service->bringUp(reason)) << reason;
    const app::CommandReply added =
        service->submit(app::Command::add(zenithTrack(*service, 20.0))).get();
    ASSERT_TRUE(added.accepted) << added.reason;
    service->resetTiming();
    ASSERT_TRUE(service->submit(app::Command::queueAction(app::QueueAction::Run)).get().accepted);
    const auto t0 = Clock::now();
    std::vector<std::string> events;
    std::vector<obs::State> states;
    app::ServiceSnapshot s;
    app::ServiceLoopTiming trackingTiming, beforeObserving;
    bool sawTracking = false;
    while (wallSince(t0) < 90.0) {
        if (service->latest(s)) {
            if (events.empty() || events.back() != s.runnerEvent.c_str())
                events.emplace_back(s.runnerEvent.c_str());
            if (s.activeId == added.id && (states.empty() || states.back() != s.activeState))
                states.push_back(s.activeState);
            if (s.activeId == added.id && s.activeState == obs::State::Observing &&
                s.state == SupervisorState::Tracking) {
                if (!sawTracking) {
                    beforeObserving = s.timing;  // the slew, its loads and the preadjustment
                    service->resetTiming();      // from here: the loop while observing
                }
                sawTracking = true;
                trackingTiming = s.timing;
            }
            const auto entry = service->queue().entry(added.id);
            if (entry && obs::isFinal(entry->state)) break;
        }
        std::this_thread::sleep_for(33ms);
    }
    for (const std::string& e : events) std::printf("  %s\n", e.c_str());
    const auto entry = service->queue().entry(added.id);
    ASSERT_TRUE(entry.has_value());
    std::printf("  %s after %.1f s: %s\n", obs::toString(entry->state), wallSince(t0),
                entry->reason.c_str());
    std::printf(
        "  while observing (tracking): jitter p99 %.3f ms max %.3f ms, overruns %lld of %lld, "
        "cycle "
        "p99 %.0f us max %.0f us; runner ticks %lld, p99 %.2f ms max %.2f ms\n",
        trackingTiming.jitterMsP99, trackingTiming.jitterMsMax,
        static_cast<long long>(trackingTiming.overruns),
        static_cast<long long>(trackingTiming.cycles), trackingTiming.cycleUsP99,
        trackingTiming.cycleUsMax, static_cast<long long>(trackingTiming.runnerTicks),
        trackingTiming.runnerTickMsP99, trackingTiming.runnerTickMsMax);
    std::printf(
        "  queue start to observing (slew, loads, preadjustment): jitter p99 %.3f ms "
        "max %.3f ms, overruns %lld of %lld; runner ticks %lld, p99 %.2f ms max %.2f ms\n",
        beforeObserving.jitterMsP99, beforeObserving.jitterMsMax,
        static_cast<long long>(beforeObserving.overruns),
        static_cast<long long>(beforeObserving.cycles),
        static_cast<long long>(beforeObserving.runnerTicks), beforeObserving.runnerTickMsP99,
        beforeObserving.runnerTickMsMax);
    const app::ServiceLoopTiming all = latest(*service).timing;
    const app::ServiceLoopTiming& observing = trackingTiming;
    std::printf(
        "  the pick (check at its turn, program, slew) planned on the queue thread in "
        "%.1f ms, off the loop\n",
        all.pickPlanMsMax);
    EXPECT_GT(all.pickPlanMsMax, 0.0);
    std::printf(
        "  since then to the end: jitter p99 %.3f ms max %.3f ms, overruns %lld of %lld; runner "
        "ticks %lld, p99 %.2f ms max %.2f ms\n",
        all.jitterMsP99, all.jitterMsMax, static_cast<long long>(all.overruns),
        static_cast<long long>(all.cycles), static_cast<long long>(all.runnerTicks),
        all.runnerTickMsP99, all.runnerTickMsMax);
    EXPECT_EQ(entry->state, obs::State::Completed) << entry->reason;
    EXPECT_TRUE(sawTracking);
    // It went through the runner's states in order.
    const std::vector<obs::State> path = {obs::State::Slewing, obs::State::Preadjusting,
                                          obs::State::Observing};
    std::size_t k = 0;
    for (obs::State st : states)
        if (k < path.size() && st == path[k]) ++k;
    EXPECT_EQ(k, path.size());
    // Reported above; bounded only grossly here (the planner worker and the runner's phase
    // changes share two cores with the loop and with whatever else runs).
    EXPECT_LT(static_cast<double>(all.overruns), 0.05 * static_cast<double>(all.cycles));
    EXPECT_LT(static_cast<double>(beforeObserving.overruns),
              0.05 * static_cast<double>(beforeObserving.cycles));
    EXPECT_GT(observing.cycles, static_cast<std::int64_t>(15.0 / service->controlPeriodS()));
    EXPECT_GT(all.runnerTicks, 0);
    service->stop();
}

TEST(MachineService, TheFullRateSeriesWhileTrackingThenAnAbortByCommand) {
    // About 50 s of wall time: homing (18 s), the slew (12 s), the 10 s preadjustment, 4 s of
    // tracking.
    auto service = makeService("series");
    service->start();
    std::string reason;
    ASSERT_TRUE(waitFor(*service, 2.0, [](const app::ServiceSnapshot&) { return true; }));
    ASSERT_TRUE(service->bringUp(reason)) << reason;
    const app::CommandReply added =
        service->submit(app::Command::add(zenithTrack(*service, 120.0))).get();
    ASSERT_TRUE(added.accepted) << added.reason;
    ASSERT_TRUE(service->submit(app::Command::queueAction(app::QueueAction::Run)).get().accepted);

    // The reader drains at 30 Hz from the start; the samples of the tracking cycles are
    // counted against the simulated time they span.
    // What piled up during the bring-up (nobody read it) is dropped; from here on nothing may
    // be lost.
    service->drainSeries([](const app::SeriesSample&) {});
    std::this_thread::sleep_for(100ms);  // a snapshot taken after the drain
    const std::int64_t droppedBefore = latest(*service).seriesDropped;
    const double period = service->controlPeriodS();
    std::int64_t tracking = 0, gaps = 0, total = 0;
    double firstS = -1.0, lastS = -1.0, previousS = -1.0, lastAnyS = -1.0;
    std::int64_t outOfOrder = 0;
    bool slewed = false;
    const auto t0 = Clock::now();
    while (wallSince(t0) < 60.0) {
        total += static_cast<std::int64_t>(service->drainSeries([&](const app::SeriesSample& x) {
            if (lastAnyS >= 0.0 && std::abs(x.simTimeS - lastAnyS - period) > 1e-6) ++outOfOrder;
            lastAnyS = x.simTimeS;
            if (x.state != SupervisorState::Tracking) return;
            if (firstS < 0.0) firstS = x.simTimeS;
            if (previousS >= 0.0 && x.simTimeS - previousS > 1.5 * period) ++gaps;
            previousS = lastS = x.simTimeS;
            ++tracking;
        }));
        const app::ServiceSnapshot s = latest(*service);
        if (s.activeState == obs::State::Slewing) slewed = true;
        if (firstS >= 0.0 && lastS - firstS >= 4.0) break;
        std::this_thread::sleep_for(33ms);
    }
    ASSERT_TRUE(slewed);
    ASSERT_GE(firstS, 0.0) << "never tracked";
    const double spanS = lastS - firstS;
    const double expected = spanS / period + 1.0;
    std::printf(
        "  %lld tracking samples over %.3f s (%.0f expected), %lld in all, gaps %lld, "
        "dropped %lld\n",
        static_cast<long long>(tracking), spanS, expected, static_cast<long long>(total),
        static_cast<long long>(gaps), static_cast<long long>(latest(*service).seriesDropped));
    EXPECT_GE(spanS, 4.0);
    EXPECT_NEAR(static_cast<double>(tracking), expected, 0.02 * expected);
    EXPECT_EQ(gaps, 0);
    EXPECT_EQ(outOfOrder, 0);  // one sample per cycle, every cycle, none lost
    EXPECT_EQ(latest(*service).seriesDropped, droppedBefore);

    // Hold and resume the running observation by command.
    const app::CommandReply held =
        service->submit(app::Command::queueAction(app::QueueAction::Hold)).get();
    EXPECT_TRUE(held.accepted) << held.reason;
    EXPECT_EQ(held.stateAfter, SupervisorState::Holding);
    std::this_thread::sleep_for(300ms);
    const app::CommandReply resumed =
        service->submit(app::Command::queueAction(app::QueueAction::Resume)).get();
    EXPECT_TRUE(resumed.accepted) << resumed.reason;
    EXPECT_NE(resumed.stateAfter, SupervisorState::Holding);

    // Abort by command: the entry ends aborted with the operator's reason, the machine homed.
    app::Command abort = app::Command::queueAction(app::QueueAction::Abort);
    abort.reason = "aborted by the test operator";
    const app::CommandReply aborted = service->submit(abort).get();
    EXPECT_TRUE(aborted.accepted) << aborted.reason;
    ASSERT_TRUE(service->submit(app::Command::queueAction(app::QueueAction::Stop)).get().accepted);
    const auto entry = service->queue().entry(added.id);
    ASSERT_TRUE(entry.has_value());
    EXPECT_EQ(entry->state, obs::State::Aborted);
    EXPECT_NE(entry->reason.find("aborted by the test operator"), std::string::npos)
        << entry->reason;
    EXPECT_TRUE(waitFor(*service, 2.0, [](const app::ServiceSnapshot& x) {
        return x.state == SupervisorState::Homed && x.activeId == 0;
    }));
    // A second abort has nothing to abort: refused with the runner's reason.
    const app::CommandReply again = service->submit(abort).get();
    EXPECT_FALSE(again.accepted);
    EXPECT_FALSE(again.reason.empty());
    std::printf("  abort again: %s\n", again.reason.c_str());
    service->stop();
}

}  // namespace
}  // namespace m3
