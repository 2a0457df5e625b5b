// A measuring test, not a timed pass/fail (the build machine is shared and noisy): the whole
// console in a real 1280x800 window under Xvfb with Mesa's software OpenGL, on the Operate page
// (3D view and live plots), while the simulated machine observes a short track at 330 Hz. Over
// the tracking span of the observation it measures
//   * the GUI thread's event-loop latency: a 5 ms precise QTimer whose lateness is recorded
//     (lateness = time since its previous timeout - 5 ms; the event loop is a plain
//     QEventLoop::exec, as the console's own, not QTest::qWait, which sleeps up to 10 ms
//     between its passes);
//   * the 3D view's frames per second (Qt3DSceneView::frameCount, as m3-scene-demo
//     --measure-fps counts them);
//   * the control loop's timing (resetTiming at the span's start: jitter p99/max, overruns of
//     cycles);
//   * where the GUI thread's time goes: every top-level event delivery timed (QApplication::
//     notify) by receiver class and event type;
// then runs the same observation (same seed, same simulated UTC, same source) on a machine
// service alone, no window, and records the same loop timing, so that the two are side by side
// in one run. All figures: one JSON line on stdout and ${M3_TEST_ARTEFACTS}/console-measure.json.
// It asserts only what the figures need in order to mean anything.
#include <gtest/gtest.h>

#include "ui/console/Theme.hpp"

#include <QEventLoop>
#include <QMetaEnum>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <future>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "core/config/ConfigLoader.hpp"
#include "drivers/sim/SimSettingsLoader.hpp"
#include "tests/ui/ConsoleTestSupport.hpp"
#include "ui/console/OperatePage.hpp"
#include "ui/plots/PlotsPage.hpp"
#include "ui/scene/Qt3DSceneView.hpp"

namespace m3::ui {
namespace {

using Clock = std::chrono::steady_clock;
using json = nlohmann::ordered_json;

constexpr const char* kUtc = "2026-12-18T01:00:00Z";
constexpr std::uint64_t kSeed = 3;  // as test::makeConsole
constexpr double kTrackS = 20.0;    // the observation's duration
constexpr int kLatencyTimerMs = 5;  // the GUI latency probe's period
constexpr double kObservationTimeoutS = 180.0;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string configPath() {
    return std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml";
}

double loadAverage1m() {
    double l[3] = {0, 0, 0};
    return ::getloadavg(l, 3) > 0 ? l[0] : -1.0;
}

/// Nearest-rank percentile (p in [0, 100]) of an unsorted copy.
double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t rank =
        static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

double round3(double x) {
    return std::round(x * 1000.0) / 1000.0;
}

// ---- The GUI thread's time by event: a QApplication that times top-level deliveries. ----

struct EventCost {
    std::int64_t count = 0;
    double totalMs = 0.0;
    double maxMs = 0.0;
};

class TimedApplication : public QApplication {
  public:
    TimedApplication(int& argc, char** argv)
        : QApplication(argc, argv), guiThread_(QThread::currentThread()) {}
    bool notify(QObject* receiver, QEvent* event) override {
        // The GUI thread's deliveries only (workers' event loops call notify on their threads).
        if (QThread::currentThread() != guiThread_) return QApplication::notify(receiver, event);
        if (!recording_ || depth_ > 0) {
            ++depth_;
            const bool r = QApplication::notify(receiver, event);
            --depth_;
            return r;
        }
        // Read before delivery: a receiver may delete itself or the event.
        const char* cls = receiver ? receiver->metaObject()->className() : "null";
        const int type = event->type();
        ++depth_;
        const auto t0 = Clock::now();
        const bool r = QApplication::notify(receiver, event);
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        --depth_;
        EventCost& c = costs_[std::string(cls) + " / " + eventName(type)];
        ++c.count;
        c.totalMs += ms;
        c.maxMs = std::max(c.maxMs, ms);
        return r;
    }
    void startRecording() {
        costs_.clear();
        recording_ = true;
    }
    void stopRecording() { recording_ = false; }
    const std::map<std::string, EventCost>& costs() const { return costs_; }

  private:
    static std::string eventName(int type) {
        const char* key = QMetaEnum::fromType<QEvent::Type>().valueToKey(type);
        return key ? key : std::to_string(type);
    }
    QThread* guiThread_;
    bool recording_ = false;  ///< GUI thread only, as the rest
    int depth_ = 0;
    std::map<std::string, EventCost> costs_;
};

TimedApplication* timedApp() {
    return static_cast<TimedApplication*>(QCoreApplication::instance());
}

// ---- What both runs share. ----

/// A source at the zenith of the site a minute after the simulated UTC start (as
/// tests/integration/machine_service_test's zenithTrack: RA = the local sidereal time then,
/// declination = the latitude), tracked for kTrackS.
obs::Observation zenithTrack(const service::ServiceSnapshot& s, const Config& config) {
    obs::Observation o;
    o.source.name = "zenith test source";
    o.source.raDeg = std::fmod(
        s.localSiderealDeg + (test::utcOf(kUtc) + 60.0 - s.utcUnixS) * (360.0 / 86164.0905), 360.0);
    o.source.decDeg = config.site.latitudeDeg;
    o.mode = obs::Mode::Track;
    o.durationS = kTrackS;
    return o;
}

json loopTimingJson(const service::ServiceLoopTiming& t) {
    json j;
    j["cycles"] = t.cycles;
    j["period_ms_mean"] = round3(t.periodMsMean);
    j["jitter_ms_p99"] = round3(t.jitterMsP99);
    j["jitter_ms_max"] = round3(t.jitterMsMax);
    j["overruns"] = t.overruns;
    j["overruns_of_cycles"] = std::to_string(t.overruns) + " of " + std::to_string(t.cycles);
    j["cycle_us_p99"] = round3(t.cycleUsP99);
    j["cycle_us_max"] = round3(t.cycleUsMax);
    j["between_cycles_us_p99"] = round3(t.betweenUsP99);
    j["between_cycles_us_max"] = round3(t.betweenUsMax);
    j["runner_ticks"] = t.runnerTicks;
    j["runner_tick_ms_p99"] = round3(t.runnerTickMsP99);
    j["runner_tick_ms_max"] = round3(t.runnerTickMsMax);
    return j;
}

bool inTrackingSpan(const service::ServiceSnapshot& s, std::int64_t id) {
    return s.activeId == id && s.activeState == obs::State::Observing &&
           s.state == SupervisorState::Tracking;
}

/// What one run of the observation gives.
struct ObservationRun {
    std::int64_t id = 0;
    bool sawObserving = false;
    obs::State finalState = obs::State::Queued;
    std::string finalReason;
    double spanS = 0.0;
    service::ServiceLoopTiming timing;  ///< over the tracking span
    bool schedFifo = false;             ///< the control thread ran under SCHED_FIFO
    std::int64_t seriesDropped = -1;    ///< at the span's end, since start()
    std::int64_t cyclesExpected = 0;
    double loadAtStart = 0.0, loadAtEnd = 0.0;
};

/// Waits for the future with the GUI's event loop running (the console keeps drawing and
/// draining the series meanwhile).
template <typename T>
T awaitOnGui(std::future<T>& f, double timeoutS) {
    test::waitUntil(
        [&] { return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready; }, timeoutS);
    return f.get();
}

// ---- (a) The console. ----

struct ConsoleFigures {
    ObservationRun run;
    bool rendersScene = false;
    QSize windowSize, windowMinimum, sceneSize;  ///< as laid out at the span's end
    std::vector<double> latencyMs;
    long long frames = 0;
    std::int64_t plotSamples = 0;  ///< series samples handed to the live plots in the span
    double guiBusyMs = 0.0;        ///< top-level event deliveries, summed
    std::map<std::string, EventCost> costs;
};

void runConsole(ConsoleFigures& out) {
    auto console = test::makeConsole("measure", kUtc);
    MainWindow& w = console->window();
    ASSERT_TRUE(w.showPage(QStringLiteral("operate")));
    SceneView& sceneView = w.operatePage().sceneView();
    out.rendersScene = sceneView.rendersScene();
    ASSERT_TRUE(out.rendersScene) << sceneView.unavailableReason().toStdString();
    auto* q3d = dynamic_cast<Qt3DSceneView*>(&sceneView);
    ASSERT_NE(q3d, nullptr);
    app::MachineService& machine = console->service();
    ASSERT_TRUE(test::waitUntil([&] { return console->client().haveSnapshot(); }, 5.0));

    // Bring-up off the GUI thread (18 s of homing): the console keeps draining meanwhile.
    std::future<std::string> up = std::async(std::launch::async, [&machine] {
        std::string reason;
        return machine.bringUp(reason) ? std::string() : "bring-up: " + reason;
    });
    const std::string upReason = awaitOnGui(up, 40.0);
    ASSERT_TRUE(upReason.empty()) << upReason;
    service::ServiceSnapshot s;
    ASSERT_TRUE(machine.latest(s));
    const obs::Observation o = zenithTrack(s, console->config());
    std::future<service::CommandReply> added = std::async(std::launch::async, [&machine, o] {
        return machine.submit(service::Command::add(o)).get();
    });
    const service::CommandReply addReply = awaitOnGui(added, 10.0);
    ASSERT_TRUE(addReply.accepted) << addReply.reason;
    out.run.id = addReply.id;
    std::future<service::CommandReply> ran = std::async(std::launch::async, [&machine] {
        return machine.submit(service::Command::queueAction(service::QueueAction::Run)).get();
    });
    ASSERT_TRUE(awaitOnGui(ran, 10.0).accepted);

    // The probes.
    bool inSpan = false, spanDone = false;
    Clock::time_point spanStart, lastProbe;
    bool haveProbe = false;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(kLatencyTimerMs);
    out.latencyMs.reserve(static_cast<std::size_t>(kTrackS * 1000.0 / kLatencyTimerMs * 2));
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const auto now = Clock::now();
        if (haveProbe && inSpan)
            out.latencyMs.push_back(
                std::max(0.0, std::chrono::duration<double, std::milli>(now - lastProbe).count() -
                                  kLatencyTimerMs));
        lastProbe = now;
        haveProbe = true;
    });
    const QMetaObject::Connection plotCount = QObject::connect(
        &console->client(), &MachineClient::seriesArrived, [&](const SeriesBatch& batch) {
            if (inSpan) out.plotSamples += static_cast<std::int64_t>(batch.size());
        });

    // The monitor reads only the snapshot while the span runs (no SQLite read on the GUI
    // thread then); the queue's entry only outside it.
    QEventLoop loop;
    long long framesAtStart = 0;
    int tick = 0;
    const auto t0 = Clock::now();
    QTimer monitor;
    monitor.setInterval(33);
    QObject::connect(&monitor, &QTimer::timeout, [&] {
        ++tick;
        service::ServiceSnapshot now;
        if (machine.latest(now)) {
            if (!spanDone && inTrackingSpan(now, out.run.id)) {
                if (!inSpan) {
                    inSpan = true;
                    out.run.sawObserving = true;
                    machine.resetTiming();
                    spanStart = Clock::now();
                    framesAtStart = q3d->frameCount();
                    out.run.loadAtStart = loadAverage1m();
                    timedApp()->startRecording();
                } else {
                    out.run.timing = now.timing;  // the newest, from the reset on
                    out.run.seriesDropped = now.seriesDropped;
                    out.run.schedFifo = now.realTimePriority;
                    out.run.spanS = secondsSince(spanStart);
                    out.frames = q3d->frameCount() - framesAtStart;
                }
            } else if (inSpan) {
                inSpan = false;
                spanDone = true;
                timedApp()->stopRecording();
                out.run.loadAtEnd = loadAverage1m();
                // The console as it looked at the end of the track (after the span, so that
                // the grab is not in the figures): an artefact for people and the README.
                console->window().grabWindow([](const QImage& image) {
                    if (!image.isNull())
                        image.save(QStringLiteral(M3_ARTEFACT_DIR "/console-observing.png"));
                });
            }
        }
        if ((!inSpan && tick % 15 == 0) || secondsSince(t0) > kObservationTimeoutS) {
            const auto entry = machine.queue().entry(out.run.id);
            if ((entry && obs::isFinal(entry->state)) || secondsSince(t0) > kObservationTimeoutS)
                loop.quit();
        }
    });
    probe.start();
    monitor.start();
    loop.exec();
    probe.stop();
    monitor.stop();
    timedApp()->stopRecording();
    QObject::disconnect(plotCount);
    out.windowSize = w.size();
    out.windowMinimum = w.minimumSizeHint();
    out.sceneSize = q3d->widget()->size();
    out.costs = timedApp()->costs();
    for (const auto& [key, c] : out.costs) out.guiBusyMs += c.totalMs;
    const auto entry = machine.queue().entry(out.run.id);
    ASSERT_TRUE(entry.has_value());
    out.run.finalState = entry->state;
    out.run.finalReason = entry->reason;
    out.run.cyclesExpected = static_cast<std::int64_t>(out.run.spanS / machine.controlPeriodS());
}

// ---- (b) The machine service alone. ----

void runServiceAlone(ObservationRun& out) {
    const std::string path = configPath();
    const Config config = loadConfig(path);
    app::MachineServiceOptions options;  // as app::Console makes it
    options.session.seed = kSeed;
    options.utcStartUnixS = test::utcOf(kUtc);
    options.queuePath = test::scratchDir("measure-alone") + "/queue.sqlite";
    options.realTimePriority = app::ConsoleOptions{}.realTimePriority;
    app::MachineService machine(config, sim::loadSimSettings(path), options);
    machine.start();
    std::size_t drained = 0;
    auto drain = [&] { drained += machine.drainSeries([](const service::SeriesSample&) {}); };
    service::ServiceSnapshot s;
    const auto w0 = Clock::now();
    while (!machine.latest(s) && secondsSince(w0) < 5.0)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    // The series drained at 30 Hz throughout, as the console does.
    std::future<std::string> up = std::async(std::launch::async, [&machine] {
        std::string reason;
        return machine.bringUp(reason) ? std::string() : "bring-up: " + reason;
    });
    while (up.wait_for(std::chrono::milliseconds(33)) != std::future_status::ready) drain();
    const std::string upReason = up.get();
    ASSERT_TRUE(upReason.empty()) << upReason;
    ASSERT_TRUE(machine.latest(s));
    std::future<service::CommandReply> added =
        machine.submit(service::Command::add(zenithTrack(s, config)));
    while (added.wait_for(std::chrono::milliseconds(33)) != std::future_status::ready) drain();
    const service::CommandReply addReply = added.get();
    ASSERT_TRUE(addReply.accepted) << addReply.reason;
    out.id = addReply.id;
    ASSERT_TRUE(
        machine.submit(service::Command::queueAction(service::QueueAction::Run)).get().accepted);

    bool inSpan = false, spanDone = false;
    Clock::time_point spanStart;
    int tick = 0;
    const auto t0 = Clock::now();
    while (secondsSince(t0) < kObservationTimeoutS) {
        std::this_thread::sleep_for(std::chrono::milliseconds(33));
        ++tick;
        drain();
        if (machine.latest(s)) {
            if (!spanDone && inTrackingSpan(s, out.id)) {
                if (!inSpan) {
                    inSpan = true;
                    out.sawObserving = true;
                    machine.resetTiming();
                    spanStart = Clock::now();
                    out.loadAtStart = loadAverage1m();
                } else {
                    out.timing = s.timing;
                    out.seriesDropped = s.seriesDropped;
                    out.schedFifo = s.realTimePriority;
                    out.spanS = secondsSince(spanStart);
                }
            } else if (inSpan) {
                inSpan = false;
                spanDone = true;
                out.loadAtEnd = loadAverage1m();
            }
        }
        if (!inSpan && tick % 15 == 0) {
            const auto entry = machine.queue().entry(out.id);
            if (entry && obs::isFinal(entry->state)) break;
        }
    }
    const auto entry = machine.queue().entry(out.id);
    ASSERT_TRUE(entry.has_value());
    out.finalState = entry->state;
    out.finalReason = entry->reason;
    out.cyclesExpected = static_cast<std::int64_t>(out.spanS / machine.controlPeriodS());
    machine.stop();
}

std::string spanName(const ObservationRun& r) {
    char text[96];
    std::snprintf(text, sizeof text, "tracking span of observation %lld, %.1f s",
                  static_cast<long long>(r.id), r.spanS);
    return text;
}

json runJson(const ObservationRun& r) {
    json j;
    j["window"] = spanName(r);
    j["span_s"] = round3(r.spanS);
    j["observation_final_state"] = obs::toString(r.finalState);
    j["reached_observing"] = r.sawObserving;
    j["series_dropped_since_start"] = r.seriesDropped;
    j["load_average_1m_at_span_start"] = r.loadAtStart;
    j["load_average_1m_at_span_end"] = r.loadAtEnd;
    j["control_thread_sched_fifo"] = r.schedFifo;
    j["cycles_expected_in_span"] = r.cyclesExpected;
    j["control_loop"] = loopTimingJson(r.timing);
    return j;
}

void expectMeaningful(const ObservationRun& r, const char* which) {
    EXPECT_TRUE(r.sawObserving) << which << ": never observed (tracking)";
    EXPECT_EQ(r.finalState, obs::State::Completed) << which << ": " << r.finalReason;
    // Most of the track was inside the span (the ramps at its ends are Tracking too).
    EXPECT_GT(r.spanS, 0.5 * kTrackS) << which;
    EXPECT_GT(r.timing.cycles, static_cast<std::int64_t>(0.5 * kTrackS * 330.0)) << which;
    EXPECT_EQ(r.seriesDropped, 0) << which << ": the series was not drained";
}

TEST(ConsoleMeasure, ObservingAt330HzWithTheConsoleAndWithout) {
    const double loadBefore = loadAverage1m();
    ConsoleFigures console;
    runConsole(console);
    if (HasFatalFailure()) return;
    ObservationRun alone;
    runServiceAlone(alone);
    if (HasFatalFailure()) return;

    const double spanS = std::max(console.run.spanS, 1e-9);
    json j;
    j["measure"] = "console_measure";
    j["utc_simulated_start"] = kUtc;
    j["seed"] = kSeed;
    j["observation"] = "track of a source at the zenith a minute after the simulated UTC start, " +
                       std::to_string(static_cast<int>(kTrackS)) + " s";
    j["control_period_ms"] = round3(1000.0 / 330.0);
    j["load_average_1m_before"] = loadBefore;
    j["nproc"] = std::thread::hardware_concurrency();
    const char* gl = std::getenv("LIBGL_ALWAYS_SOFTWARE");
    const char* qpa = std::getenv("QT_QPA_PLATFORM");
    j["LIBGL_ALWAYS_SOFTWARE"] = gl ? gl : "";
    j["QT_QPA_PLATFORM"] = qpa ? qpa : "";

    json c = runJson(console.run);
    c["window_px"] = std::to_string(console.windowSize.width()) + "x" +
                     std::to_string(console.windowSize.height());
    c["window_minimum_size_hint_px"] = std::to_string(console.windowMinimum.width()) + "x" +
                                       std::to_string(console.windowMinimum.height());
    c["scene_view_px"] = std::to_string(console.sceneSize.width()) + "x" +
                         std::to_string(console.sceneSize.height());
    c["page"] = "operate (3D view + live plots)";
    json lat;
    lat["method"] =
        "5 ms Qt::PreciseTimer on the GUI thread; lateness = interval since its "
        "previous timeout - 5 ms";
    lat["samples"] = console.latencyMs.size();
    lat["p50_ms"] = round3(percentile(console.latencyMs, 50));
    lat["p99_ms"] = round3(percentile(console.latencyMs, 99));
    lat["max_ms"] = round3(percentile(console.latencyMs, 100));
    lat["over_50ms"] = std::count_if(console.latencyMs.begin(), console.latencyMs.end(),
                                     [](double x) { return x > 50.0; });
    c["gui_event_loop_latency"] = lat;
    c["scene_frames"] = console.frames;
    c["scene_frames_per_s"] = round3(static_cast<double>(console.frames) / spanS);
    c["series_samples_to_plots"] = console.plotSamples;
    c["series_samples_to_plots_per_s"] = round3(static_cast<double>(console.plotSamples) / spanS);
    c["gui_thread_busy_in_event_delivery_ms"] = round3(console.guiBusyMs);
    c["gui_thread_busy_fraction"] = round3(console.guiBusyMs / (spanS * 1000.0));
    // The costliest deliveries (receiver class / event type), by total time.
    std::vector<std::pair<std::string, EventCost>> costs(console.costs.begin(),
                                                         console.costs.end());
    std::sort(costs.begin(), costs.end(),
              [](const auto& a, const auto& b) { return a.second.totalMs > b.second.totalMs; });
    json top = json::array();
    for (std::size_t i = 0; i < costs.size() && i < 12; ++i) {
        json e;
        e["event"] = costs[i].first;
        e["count"] = costs[i].second.count;
        e["total_ms"] = round3(costs[i].second.totalMs);
        e["max_ms"] = round3(costs[i].second.maxMs);
        top.push_back(e);
    }
    c["gui_thread_time_by_event"] = top;
    j["with_console"] = c;
    j["service_alone"] = runJson(alone);

    const std::string line = j.dump();
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
    std::ofstream(M3_ARTEFACT_DIR "/console-measure.json") << j.dump(2) << "\n";

    expectMeaningful(console.run, "with the console");
    expectMeaningful(alone, "the service alone");
    EXPECT_GT(console.latencyMs.size(), 100u) << "too few GUI latency samples";
    EXPECT_GT(console.frames, 0) << "the 3D view drew no frame in the span";
    EXPECT_GT(console.plotSamples, static_cast<std::int64_t>(0.5 * kTrackS * 330.0))
        << "the live plots were not fed";
}

}  // namespace
}  // namespace m3::ui

int main(int argc, char** argv) {
    m3::ui::TimedApplication app(argc, argv);
    m3::ui::applyTheme(app, m3::ui::Theme::Dark);  // as m3-console starts
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
