// The queue executed on the simulated world, end to end: one observation per mode on the 50 m
// model (slew, preadjust, observe), with its feed errors against the sky; the operator's
// reordering during a run, a hold and resume, an abort, and an alarm that fails the
// observation with its text.
#include <gtest/gtest.h>

#include <cstdio>

#include "app/session/ObservationSession.hpp"
#include "core/sky/UtcTime.hpp"
#include "drivers/sim/FaultSpec.hpp"
#include "tests/core/ObservationFixtures.hpp"
#include "tests/core/ScratchFiles.hpp"
#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new test::ScratchFiles("m3-observation-scenarios"));

const Config& fieldModel() {
    return test::shippedFiftyMetreModel();
}
using test::source3C286;

/// 2026-12-18T01:00Z: 3C 286 about 12 deg from the zenith of the field model's site, setting.
double nightStart() {
    double t = 0.0;
    std::string error;
    EXPECT_TRUE(sky::parseIso8601("2026-12-18T01:00:00Z", t, error)) << error;
    return t;
}

obs::Observation observation(obs::Mode mode, double durationS) {
    obs::Observation o;
    o.source = source3C286();
    o.mode = mode;
    o.durationS = durationS;
    return o;
}

struct QueueRun {
    app::QueueRunSummary summary;
    std::vector<obs::QueueEntry> entries;
};

obs::ObservationQueue::Check checkWith(const sky::SkyModel& sky, double nowUnixS) {
    return [&sky, nowUnixS](const obs::Observation& o) {
        return obs::checkObservation(fieldModel(), sky, o, nowUnixS);
    };
}

QueueRun runQueue(const std::string& name, const std::vector<obs::Observation>& observations,
                  const app::ObservationSession::TickHook& hook = {}, double heldRunEndS = 5.0) {
    const sky::SkyModel sky(fieldModel());
    const std::string db = (test::ScratchFiles::freshDir(name) / "queue.sqlite").string();
    obs::ObservationQueue queue(db);
    for (const obs::Observation& o : observations) {
        const obs::Outcome added = queue.add(o, checkWith(sky, nightStart()), nightStart());
        EXPECT_TRUE(added.ok) << added.reason;
    }
    app::ScenarioOptions options;
    options.seed = 3;
    options.heldRunEndS = heldRunEndS;
    app::ObservationSession session(fieldModel(), sim::loadSimSettings(test::defaultConfigPath()),
                                    options, sky, nightStart());
    if (hook) session.setTickHook(hook);
    QueueRun run;
    run.summary = session.run(queue);
    run.entries = queue.list();
    for (const std::string& e : run.summary.events) std::printf("  %s\n", e.c_str());
    return run;
}

double worstPeak(const std::array<app::AxisStats, 3>& a) {
    return test::worstAxis(a, true);
}

void report(const app::ObservationFigures& f) {
    std::printf(
        "  %s %s: %s, %lld samples, feed peak %.3f mm (rms x %.3f y %.3f z %.3f), "
        "pointing rms %.2f peak %.2f arcsec\n",
        f.mode.c_str(), f.source.c_str(), f.finalState.c_str(), static_cast<long long>(f.samples),
        worstPeak(f.feedErrorMm), f.feedErrorMm[0].rms, f.feedErrorMm[1].rms, f.feedErrorMm[2].rms,
        f.pointingErrorArcsec.rms, f.pointingErrorArcsec.peak);
}

struct ModeCase {
    const char* name;
    obs::Observation observation;
    double observedS;  ///< time the spans hold in all
};

std::vector<ModeCase> modeCases() {
    obs::Observation onOff = observation(obs::Mode::OnOff, 60.0);
    onOff.onOff.cycles = 1;
    onOff.onOff.offsetDeg = 0.2;
    obs::Observation otf = observation(obs::Mode::Otf, 300.0);
    otf.otf.widthDeg = 0.1;
    otf.otf.heightDeg = 0.05;
    otf.otf.rowSpacingDeg = 0.05;
    otf.otf.scanSpeedDegPerS = 0.005;
    return {{"track", observation(obs::Mode::Track, 60.0), 60.0},
            {"drift", observation(obs::Mode::Drift, 60.0), 60.0},
            {"onoff", onOff, 60.0},
            {"otf", otf, 40.0}};
}

class ObservingModes : public ::testing::TestWithParam<ModeCase> {};

TEST_P(ObservingModes, CompletesOnTheSkyWithinItsErrors) {
    const ModeCase& c = GetParam();
    const QueueRun run = runQueue(c.name, {c.observation});
    ASSERT_EQ(run.summary.observations.size(), 1u);
    const app::ObservationFigures& f = run.summary.observations.front();
    report(f);
    EXPECT_EQ(f.finalState, "completed") << f.reason;
    EXPECT_TRUE(run.summary.run.completed) << run.summary.run.stopReason;
    // Every control cycle of the spans observed, none outside them (the cycle is the plant's
    // 1 ms step times the nearest whole number to the tracker's period: 3 ms).
    const double rate = 1.0 / 0.003;
    EXPECT_GE(static_cast<double>(f.samples), 0.99 * rate * c.observedS);
    EXPECT_LE(static_cast<double>(f.samples), 1.01 * rate * c.observedS + 2.0);
    // The true feed against the sky's feed at the instant (measured 0.05-0.09 mm and
    // 0.6-1.2 arcsec on seed 3; one arc-second is 0.078 mm on the 16.02 m focal sphere).
    // On the sky to the plant's standing offset (measured 0.64 mm, 8.6 arcsec; a start taken
    // up where the sky was at its planned time would be off by the 60 s missed).
    EXPECT_LT(worstPeak(f.feedErrorMm), 0.9);
    EXPECT_LT(f.pointingErrorArcsec.peak, 12.0);
}

INSTANTIATE_TEST_SUITE_P(FieldModel, ObservingModes, ::testing::ValuesIn(modeCases()),
                         [](const auto& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace m3

namespace m3 {
namespace {

/// Seconds the runner has been observing the active entry (negative: not yet).
struct ObservingClock {
    std::int64_t id = 0;
    double sinceUnixS = -1.0;
    double seconds(double utc, const obs::ObservationRunner& r) {
        if (r.activeState() != obs::State::Observing) return -1.0;
        if (r.activeId() != id) {
            id = r.activeId();
            sinceUnixS = utc;
        }
        return utc - sinceUnixS;
    }
};

const obs::QueueEntry& entryOf(const std::vector<obs::QueueEntry>& entries, std::int64_t id) {
    for (const obs::QueueEntry& e : entries)
        if (e.id == id) return e;
    ADD_FAILURE() << "no entry " << id;
    static const obs::QueueEntry none;
    return none;
}

const app::ObservationFigures* figuresOf(const app::QueueRunSummary& s, std::int64_t id) {
    for (const app::ObservationFigures& f : s.observations)
        if (f.id == id) return &f;
    return nullptr;
}

TEST(ObservationQueueOnTheMachine, AnAlarmFailsTheObservationWithItsTextAndStopsTheQueue) {
    ObservingClock clock;
    bool injected = false;
    const QueueRun run = runQueue(
        "alarm", {observation(obs::Mode::Track, 120.0), observation(obs::Mode::Track, 30.0)},
        [&](double utc, obs::ObservationRunner& r, app::SimSession& session) {
            if (injected || r.activeId() != 1 || clock.seconds(utc, r) < 10.0) return;
            sim::FaultSpec fault;
            fault.device = sim::FaultDevice::CableDrives;
            fault.mode = sim::FaultMode::WinchFault;
            fault.channel = 2;
            fault.startS = session.timeS();
            sim::FaultId id{};
            ASSERT_TRUE(session.world().injectFault(fault, id).ok());
            injected = true;
        });
    ASSERT_TRUE(injected);
    const obs::QueueEntry& first = entryOf(run.entries, 1);
    EXPECT_EQ(first.state, obs::State::Failed);
    EXPECT_NE(first.reason.find("machine stopped: fault: winch 3 drive fault"), std::string::npos)
        << first.reason;
    // The machine is in Fault: the next observation waits for the operator's reset.
    EXPECT_EQ(entryOf(run.entries, 2).state, obs::State::Queued);
    EXPECT_FALSE(run.summary.run.completed);
    EXPECT_NE(run.summary.run.stopReason.find("fault"), std::string::npos)
        << run.summary.run.stopReason;
}

TEST(ObservationQueueOnTheMachine, AnAbortEndsTheObservationAndTheQueueGoesOn) {
    ObservingClock clock;
    bool aborted = false;
    const QueueRun run = runQueue(
        "abort", {observation(obs::Mode::Track, 120.0), observation(obs::Mode::Track, 30.0)},
        [&](double utc, obs::ObservationRunner& r, app::SimSession&) {
            if (aborted || r.activeId() != 1 || clock.seconds(utc, r) < 10.0) return;
            EXPECT_TRUE(r.abort("aborted by the operator", utc).accepted);
            aborted = true;
        });
    ASSERT_TRUE(aborted);
    EXPECT_EQ(entryOf(run.entries, 1).state, obs::State::Aborted);
    EXPECT_EQ(entryOf(run.entries, 1).reason, "aborted by the operator");
    EXPECT_EQ(entryOf(run.entries, 2).state, obs::State::Completed)
        << entryOf(run.entries, 2).reason;
    EXPECT_TRUE(run.summary.run.completed) << run.summary.run.stopReason;
    // The aborted one observed about 10 s; the next one all of its 30 s.
    const app::ObservationFigures* second = figuresOf(run.summary, 2);
    ASSERT_NE(second, nullptr);
    EXPECT_GE(static_cast<double>(second->samples), 0.99 * 30.0 / 0.003);
}

TEST(ObservationQueueOnTheMachine, ResumeAfterAHoldTakesTheSourceUpWhereTheSkyIsNow) {
    ObservingClock clock;
    bool held = false, resumed = false;
    const QueueRun run = runQueue(
        "hold", {observation(obs::Mode::Track, 120.0)},
        [&](double utc, obs::ObservationRunner& r, app::SimSession& session) {
            const double t = clock.seconds(utc, r);
            if (!held && t >= 20.0) {
                EXPECT_TRUE(r.hold().accepted);
                held = true;
                return;
            }
            // Held for 8 s (the source moves 8 s x 1.17 mm/s on the focal sphere meanwhile).
            if (held && !resumed &&
                session.controller().supervisor().state() == SupervisorState::Holding &&
                utc - clock.sinceUnixS >= 28.0) {
                EXPECT_TRUE(r.resume(utc).accepted);
                resumed = true;
            }
        },
        /*heldRunEndS=*/30.0);
    ASSERT_TRUE(held && resumed);
    const obs::QueueEntry& e = entryOf(run.entries, 1);
    EXPECT_EQ(e.state, obs::State::Completed) << e.reason;
    const app::ObservationFigures* f = figuresOf(run.summary, 1);
    ASSERT_NE(f, nullptr);
    report(*f);
    // Back on the sky, not 8 s behind it (which would be about 9.4 mm, 120 arcsec, of error):
    // what is left is the plant's standing offset from its own Stewart joints (measured
    // 0.63 mm, 8.5 arcsec).
    EXPECT_LT(worstPeak(f->feedErrorMm), 0.9);
    EXPECT_LT(f->pointingErrorArcsec.peak, 12.0);
    // The hold, the move back and the new start cost observing time, but the span's end holds.
    EXPECT_LT(static_cast<double>(f->samples), 0.97 * 120.0 / 0.003);
    EXPECT_GT(static_cast<double>(f->samples), 0.6 * 120.0 / 0.003);
    EXPECT_NEAR(f->lastSampleUnixS - f->firstSampleUnixS, 120.0, 0.5);
}

TEST(ObservationQueueOnTheMachine, ReorderingDuringTheRunLeavesTheRunningOneAlone) {
    ObservingClock clock;
    bool moved = false;
    std::string dbPath;
    const QueueRun run =
        runQueue("reorder",
                 {observation(obs::Mode::Track, 60.0), observation(obs::Mode::Track, 20.0),
                  observation(obs::Mode::Track, 20.0)},
                 [&](double utc, obs::ObservationRunner& r, app::SimSession&) {
                     if (moved || r.activeId() != 1 || clock.seconds(utc, r) < 5.0) return;
                     // A second handle, as the console or another m3ctl would hold.
                     obs::ObservationQueue other(
                         (test::ScratchFiles::root() / "reorder" / "queue.sqlite").string());
                     EXPECT_TRUE(other.move(3, obs::Direction::Up).ok);
                     EXPECT_FALSE(other.move(1, obs::Direction::Down).ok);  // the running one stays
                     moved = true;
                 });
    ASSERT_TRUE(moved);
    for (std::int64_t id : {1, 2, 3})
        EXPECT_EQ(entryOf(run.entries, id).state, obs::State::Completed)
            << id << ": " << entryOf(run.entries, id).reason;
    // 1, then 3, then 2.
    EXPECT_LT(entryOf(run.entries, 1).updatedUnixS, entryOf(run.entries, 3).updatedUnixS);
    EXPECT_LT(entryOf(run.entries, 3).updatedUnixS, entryOf(run.entries, 2).updatedUnixS);
    const app::ObservationFigures* first = figuresOf(run.summary, 1);
    ASSERT_NE(first, nullptr);
    EXPECT_GE(static_cast<double>(first->samples), 0.99 * 60.0 / 0.003);
}

}  // namespace
}  // namespace m3

namespace m3 {
namespace {

TEST(ObservationQueueOnTheMachine, AStartTheSlewCannotReachIsTakenUpLateWhereTheSkyIs) {
    // The slew from the zenith takes about two minutes; the observation asks to start one
    // minute after the session does.
    obs::Observation o = observation(obs::Mode::Track, 180.0);
    o.startUnixS = nightStart() + 60.0;
    const QueueRun run = runQueue("late", {o});
    ASSERT_EQ(run.summary.observations.size(), 1u);
    const app::ObservationFigures& f = run.summary.observations.front();
    report(f);
    EXPECT_EQ(f.finalState, "completed") << f.reason;
    bool noted = false;
    for (const std::string& e : run.summary.events)
        noted = noted ||
                (e.find("observing") != std::string::npos &&
                 e.find("after its planned start, where the sky is then") != std::string::npos);
    EXPECT_TRUE(noted);
    // The span keeps its end; what was missed is missed, and what was observed is on the sky.
    EXPECT_NEAR(f.lastSampleUnixS, *o.startUnixS + 180.0, 0.1);
    EXPECT_GT(f.firstSampleUnixS, *o.startUnixS + 60.0);
    // On the sky to the plant's standing offset (measured 0.64 mm, 8.6 arcsec; a start taken
    // up where the sky was at its planned time would be off by the 60 s missed).
    EXPECT_LT(worstPeak(f.feedErrorMm), 0.9);
    EXPECT_LT(f.pointingErrorArcsec.peak, 12.0);
}

}  // namespace
}  // namespace m3
