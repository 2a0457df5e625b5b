#include "app/session/ObservationSession.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <set>

#include "core/observations/ObservationRunner.hpp"
#include "core/runtime/BringUpTimes.hpp"
#include "core/stewart/StewartKinematics.hpp"

namespace m3::app {
namespace {

ScenarioOptions observationOptions(ScenarioOptions options) {
    options.scenario = Scenario::Observations;
    return options;
}

/// Running sums of one observation's figures.
struct FigureSums {
    std::array<double, 3> sq{}, peak{};
    double pointingSq = 0.0, pointingPeak = 0.0;
};

}  // namespace

ObservationSession::ObservationSession(const Config& config, const sim::SimSettings& settings,
                                       ScenarioOptions options, const sky::SkyModel& sky,
                                       double utcStartUnixS)
    : config_(config),
      options_(observationOptions(options)),
      sky_(sky),
      session_(config, settings, options_),
      utcStartUnixS_(utcStartUnixS) {}

QueueRunSummary ObservationSession::run(obs::ObservationQueue& queue) {
    const auto wallStart = std::chrono::steady_clock::now();
    const auto wall = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    };
    QueueRunSummary out;
    out.utcStartUnixS = utcStartUnixS_;
    Controller& controller = session_.controller();

    std::string reason;
    if (!session_.bringUp(reason)) {
        out.run = session_.summary(wall());
        out.run.alarms.push_back(reason);
        out.run.stopReason = "bring-up failed: " + reason;
        out.utcEndUnixS = utcStartUnixS_;
        return out;
    }
    // The positioning move to the home pose ends before the first path is loaded.
    const Vec6 homeLegs = inverseKinematics(controller.stewart(), config_.stewart.homePose);
    for (double t = 0.0, boundS = positioningTimeBoundS(config_); t < boundS; t += 0.1) {
        session_.advance(0.1);
        if ((controller.snapshot().legTargetsM - homeLegs).cwiseAbs().maxCoeff() < 1e-6) break;
    }
    const double simStartS = session_.timeS();
    double skippedS = 0.0;
    const auto utcNow = [&] { return utcStartUnixS_ + (session_.timeS() - simStartS) + skippedS; };

    obs::ObservationRunner runner(config_, sky_, controller, queue);
    std::vector<FigureSums> sums;
    const auto figuresOf = [&](std::int64_t id) -> std::size_t {
        for (std::size_t k = 0; k < out.observations.size(); ++k)
            if (out.observations[k].id == id) return k;
        ObservationFigures f;
        f.id = id;
        out.observations.push_back(f);
        sums.emplace_back();
        return out.observations.size() - 1;
    };
    const Vec3& centre = config_.reflector.centreM;
    std::string lastEvent;
    std::set<std::int64_t> touchedIds;
    double heldSinceS = -1.0;
    std::int64_t cycles = 0;
    while (true) {
        const int signal =
            options_.stopSignal ? options_.stopSignal->load(std::memory_order_relaxed) : 0;
        if (signal != 0) {
            const char* name = sigabbrev_np(signal);
            const std::string why = name ? std::string("stopped by SIG") + name
                                         : "stopped by signal " + std::to_string(signal);
            runner.abort(why, utcNow());
            controller.command(OperatorCommand::EStop);
            session_.recordEvent("stop", why);
            session_.advance(0.1);
            out.run.stopReason = why;
            out.run.stopSignal = signal;
            break;
        }
        const double utc = utcNow();
        // The runner plans between cycles, a few times a control period's multiple.
        if (cycles % 10 == 0) {
            runner.tick(utc);
            if (tickHook_) tickHook_(utc, runner, session_);
        }
        if (runner.lastEvent() != lastEvent) {
            lastEvent = runner.lastEvent();
            touchedIds.insert(runner.lastEventId());
            out.events.push_back(lastEvent);
            session_.recordEvent("observation", lastEvent);
        }
        if (runner.finished()) {
            out.run.stopReason = runner.haltReason();
            break;
        }
        // Standing still until a start far ahead: skip the wait.
        if (runner.phase() == obs::RunnerPhase::Waiting && runner.waitUntilUnixS() - utc > 30.0) {
            skippedS += runner.waitUntilUnixS() - utc - 10.0;
            continue;
        }
        const bool observing = runner.observingNow(utc);
        session_.setStatisticsGate(observing);
        session_.cycle();
        ++cycles;
        if (observing) {
            if (const std::optional<Vec3> wanted = runner.desiredFeedAt(utc)) {
                const std::size_t k = figuresOf(runner.activeId());
                ObservationFigures& f = out.observations[k];
                FigureSums& s = sums[k];
                const Vec3 feed = session_.trueFeedPositionM();
                const Vec3 error = feed - *wanted;
                for (int a = 0; a < 3; ++a) {
                    s.sq[a] += error[a] * error[a];
                    s.peak[a] = std::max(s.peak[a], std::abs(error[a]));
                }
                const Vec3 beam = (centre - feed).normalized();
                const Vec3 source = (centre - *wanted).normalized();
                const double angle =
                    std::atan2(beam.cross(source).norm(), beam.dot(source)) * 180.0 / M_PI * 3600.0;
                s.pointingSq += angle * angle;
                s.pointingPeak = std::max(s.pointingPeak, angle);
                if (f.samples == 0) f.firstSampleUnixS = utc;
                f.lastSampleUnixS = utc;
                ++f.samples;
            }
        }
        const SupervisorState state = controller.supervisor().state();
        if (state == SupervisorState::Fault || state == SupervisorState::EStop) {
            runner.tick(utcNow());  // fails the running observation with the alarm
            if (runner.lastEvent() != lastEvent) {
                out.events.push_back(runner.lastEvent());
                session_.recordEvent("observation", runner.lastEvent());
            }
            out.run.stopReason = std::string("machine stopped (") + toString(state) +
                                 "): " + controller.supervisor().stopReason().c_str();
            break;
        }
        if (state != SupervisorState::Holding) {
            heldSinceS = -1.0;
        } else if (heldSinceS < 0.0) {
            heldSinceS = session_.timeS();
        } else if (session_.timeS() - heldSinceS >= options_.heldRunEndS) {
            const std::string why =
                "held for " + std::to_string(int(options_.heldRunEndS)) +
                " s with nobody to resume it: " + controller.supervisor().stopReason().c_str();
            runner.abort(why, utcNow());
            out.events.push_back(runner.lastEvent());
            session_.recordEvent("observation", runner.lastEvent());
            out.run.stopReason = why;
            break;
        }
        if (options_.maxSimTimeS > 0.0 && session_.timeS() - simStartS > options_.maxSimTimeS) {
            runner.abort("the run's time limit was reached", utcNow());
            out.events.push_back(runner.lastEvent());
            out.run.stopReason = "time limit";
            break;
        }
    }
    const std::string stopReason = out.run.stopReason;
    const int stopSignal = out.run.stopSignal;
    out.run = session_.summary(wall());
    out.run.stopReason = stopReason;
    out.run.stopSignal = stopSignal;
    out.run.completed = stopReason.empty();
    out.utcEndUnixS = utcNow();
    out.idleSkippedS = skippedS;

    for (std::size_t k = 0; k < out.observations.size(); ++k) {
        ObservationFigures& f = out.observations[k];
        const FigureSums& s = sums[k];
        const double n = static_cast<double>(std::max<std::int64_t>(1, f.samples));
        for (int a = 0; a < 3; ++a)
            f.feedErrorMm[a] = {1e3 * std::sqrt(s.sq[a] / n), 1e3 * s.peak[a]};
        f.pointingErrorArcsec = {std::sqrt(s.pointingSq / n), s.pointingPeak};
    }
    touchedIds.insert(runner.lastEventId());  // the events the loop's exits added
    for (const ObservationFigures& f : out.observations) touchedIds.insert(f.id);
    // Every observation the run touched (observed, or given an event: a skip included), with
    // its final state and reason from the queue.
    for (const obs::QueueEntry& e : queue.list()) {
        if (touchedIds.count(e.id) == 0) continue;
        ObservationFigures& f = out.observations[figuresOf(e.id)];
        f.source = e.observation.source.name;
        f.mode = obs::toString(e.observation.mode);
        f.finalState = obs::toString(e.state);
        f.reason = e.reason;
    }
    std::sort(out.observations.begin(), out.observations.end(),
              [](const ObservationFigures& a, const ObservationFigures& b) { return a.id < b.id; });
    return out;
}

}  // namespace m3::app
