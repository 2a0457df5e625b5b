#include "app/service/MachineService.hpp"

#include <erfa.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <span>
#include <vector>

#include "core/geometry/Pose.hpp"
#include "core/observations/ObservationCheck.hpp"
#include "core/sky/UtcTime.hpp"
#include "core/stewart/StewartKinematics.hpp"

namespace m3::app {
namespace {

using SteadyClock = std::chrono::steady_clock;
constexpr std::chrono::microseconds kSpin{300};  // as SimSession's real-time mode
constexpr int kRunnerTickEvery = 10;             // cycles, as ObservationSession
constexpr double kRadToDeg = 180.0 / M_PI;

double seconds(SteadyClock::duration d) {
    return std::chrono::duration<double>(d).count();
}

/// Local apparent sidereal time (deg) at a UTC instant.
double localSiderealDeg(const Config& config, double utcUnixS) {
    double utc1 = 0.0, utc2 = 0.0;
    sky::toErfaUtc(utcUnixS, utc1, utc2);
    double ut11 = 0.0, ut12 = 0.0, tai1 = 0.0, tai2 = 0.0, tt1 = 0.0, tt2 = 0.0;
    if (eraUtcut1(utc1, utc2, config.sky.dut1S, &ut11, &ut12) < 0) return 0.0;
    if (eraUtctai(utc1, utc2, &tai1, &tai2) < 0) return 0.0;
    eraTaitt(tai1, tai2, &tt1, &tt2);
    const double gst = eraGst06a(ut11, ut12, tt1, tt2);
    return eraAnp(gst + config.site.longitudeDeg / kRadToDeg) * kRadToDeg;
}

}  // namespace

/// Counts in fixed bins (allocated once); the last bin takes everything beyond.
struct MachineService::Histogram {
    explicit Histogram(double binWidth, std::size_t bins) : width(binWidth), counts(bins, 0) {}
    void add(double v) {
        const double k = std::max(0.0, v / width);
        const std::size_t bin = k >= static_cast<double>(counts.size() - 1)
                                    ? counts.size() - 1
                                    : static_cast<std::size_t>(k);
        ++counts[bin];
        ++n;
        max = std::max(max, v);
    }
    void clear() {
        std::fill(counts.begin(), counts.end(), 0u);
        n = 0;
        max = 0.0;
    }
    /// Upper edge of the bin holding the p-quantile (max when in the last bin).
    double quantile(double p) const {
        if (n == 0) return 0.0;
        const auto want = static_cast<std::int64_t>(std::ceil(p * static_cast<double>(n)));
        std::int64_t seen = 0;
        for (std::size_t k = 0; k < counts.size(); ++k) {
            seen += counts[k];
            if (seen >= want)
                return k + 1 == counts.size() ? max
                                              : std::min(max, width * static_cast<double>(k + 1));
        }
        return max;
    }
    double width;
    std::vector<std::uint32_t> counts;
    std::int64_t n = 0;
    double max = 0.0;
};

MachineService::MachineService(const Config& config, const sim::SimSettings& settings,
                               const MachineServiceOptions& options)
    : config_(config), options_(options), legUnits_(config.stewart) {
    options_.session.scenario = Scenario::Observations;
    options_.session.realTime = false;  // the service paces the loop itself
    sky_ = std::make_unique<sky::SkyModel>(config_);
    session_ = std::make_unique<SimSession>(config_, settings, options_.session);
    queue_ = std::make_unique<obs::ObservationQueue>(options_.queuePath);
    Controller& controller = session_->controller();
    const devices::Result activated = controller.activateDevices();
    if (!activated.ok())
        throw std::runtime_error(std::string("devices: ") + activated.reason.c_str());
    runner_ = std::make_unique<obs::ObservationRunner>(config_, *sky_, controller, *queue_,
                                                       options_.runner);
    periodS_ = session_->controlPeriodS();
    simStartS_ = session_->timeS();
    utcNow_.store(options_.utcStartUnixS);
    simNow_.store(simStartS_);
    homeLegs_ = inverseKinematics(controller.stewart(), config_.stewart.homePose);
    feedBase_.translation() = config_.stewart.baseOriginInCabinM;
    const double rate = std::max(1.0, options_.snapshotRateHz);
    publishEvery_ = std::max(1, static_cast<int>(std::ceil(1.0 / (rate * periodS_) - 1e-9)));
    jitter_ = std::make_unique<Histogram>(1e-6, 50000);   // to 50 ms
    compute_ = std::make_unique<Histogram>(1e-6, 20000);  // to 20 ms
    ticks_ = std::make_unique<Histogram>(1e-5, 20000);    // to 200 ms
    between_ = std::make_unique<Histogram>(1e-6, 50000);  // to 50 ms
    alarmTable_ = std::make_unique<std::array<AlarmEntry, kAlarmKeep>>();
}

MachineService::~MachineService() {
    stop();
}

void MachineService::start() {
    if (running_.load() || controlThread_.joinable()) return;
    stopRequested_.store(false);
    running_.store(true, std::memory_order_release);
    queueThread_ = std::thread([this] { queueLoop(); });
    controlThread_ = std::thread([this] { controlLoop(); });
}

void MachineService::stop() {
    stopRequested_.store(true, std::memory_order_release);
    queueWake_.notify_all();
    if (controlThread_.joinable()) controlThread_.join();
    if (queueThread_.joinable()) queueThread_.join();
    running_.store(false, std::memory_order_release);
    std::deque<Pending> left;
    {
        std::lock_guard lock(mailboxMutex_);
        left.swap(mailbox_);
    }
    refuseAll(left, "the machine service is stopped");
    {
        std::lock_guard lock(queueMutex_);
        left.swap(queueEdits_);
    }
    refuseAll(left, "the machine service is stopped");
}

CommandReply MachineService::refusal(const std::string& reason) const {
    CommandReply r;
    r.reason = reason;
    r.utcUnixS = utcNow();
    return r;
}

void MachineService::refuseAll(std::deque<Pending>& pending, const std::string& why) {
    for (Pending& p : pending) p.reply.set_value(refusal(why));
    pending.clear();
}

std::future<CommandReply> MachineService::submit(Command command) {
    Pending pending;
    pending.command = std::move(command);
    std::future<CommandReply> future = pending.reply.get_future();
    const Command& c = pending.command;
    if (c.kind == Command::Kind::Operator && c.op == OperatorCommand::EStop) eStop();
    const auto notRunning = [&] {
        std::string why = "refused: the machine service is not running";
        if (failed_.load(std::memory_order_acquire)) why += std::string(" (") + failureText_ + ")";
        pending.reply.set_value(refusal(why));
        return std::move(future);
    };
    if (!running_.load(std::memory_order_acquire) || stopRequested_.load()) return notRunning();
    if (c.kind == Command::Kind::Queue &&
        (c.queue == QueueAction::Run || c.queue == QueueAction::Stop)) {
        queueRunning_.store(c.queue == QueueAction::Run, std::memory_order_release);
        CommandReply r;
        r.accepted = true;
        r.utcUnixS = utcNow();
        pending.reply.set_value(std::move(r));
        return future;
    }
    const bool edit = c.kind == Command::Kind::Queue &&
                      (c.queue == QueueAction::Add || c.queue == QueueAction::Remove ||
                       c.queue == QueueAction::MoveUp || c.queue == QueueAction::MoveDown);
    if (edit) {
        {
            std::lock_guard lock(queueMutex_);
            queueEdits_.push_back(std::move(pending));
        }
        queueWake_.notify_one();
    } else {
        // Checked again under the mailbox's lock: the control thread, when it ends, clears
        // running_ under it before it answers what is left.
        std::lock_guard lock(mailboxMutex_);
        if (!running_.load(std::memory_order_acquire)) return notRunning();
        mailbox_.push_back(std::move(pending));
    }
    return future;
}

bool MachineService::bringUp(std::string& reason, double timeoutS) {
    const auto deadline = SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                                   std::chrono::duration<double>(timeoutS));
    ServiceSnapshot s;
    // The tracker's first samples (enable needs them).
    while (!(latest(s) && s.haveCabin)) {
        if (SteadyClock::now() > deadline) {
            reason = "no tracker sample";
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    for (OperatorCommand c :
         {OperatorCommand::Reset, OperatorCommand::Enable, OperatorCommand::Home}) {
        if (c == OperatorCommand::Reset && s.state != SupervisorState::EStop) continue;
        const CommandReply r = submit(Command::operatorCommand(c)).get();
        if (!r.accepted) {
            reason = r.reason;
            return false;
        }
    }
    while (SteadyClock::now() < deadline) {
        if (latest(s) && s.state == SupervisorState::Homed && s.platformAtHome) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    reason = std::string("not homed in time: state ") + toString(s.state);
    return false;
}

void MachineService::setCyclePriority() {
    if (options_.realTimePriority <= 0) return;
    // SCHED_RESET_ON_FORK: a thread created from here (the planner worker, by loadPath in a
    // runner tick or a start) begins at normal priority instead of inheriting SCHED_FIFO.
    sched_param p{};
    p.sched_priority = std::clamp(options_.realTimePriority, 1, 99);
    realTimePriority_ = sched_setscheduler(0, SCHED_FIFO | SCHED_RESET_ON_FORK, &p) == 0;
}

void MachineService::controlLoop() {
    Controller& controller = session_->controller();
    setCyclePriority();
    try {
        const SteadyClock::time_point epoch = SteadyClock::now();
        const double epochSimS = session_->timeS();
        SteadyClock::time_point lastStart{};
        bool haveLast = false;
        std::int64_t cycle = 0;
        while (!stopRequested_.load(std::memory_order_acquire)) {
            const double nextSimS = session_->timeS() + periodS_;
            const SteadyClock::time_point due =
                epoch + std::chrono::duration_cast<SteadyClock::duration>(
                            std::chrono::duration<double>(nextSimS - epochSimS));
            std::this_thread::sleep_until(due - kSpin);
            while (SteadyClock::now() < due) {
            }
            if (eStopRequested_.exchange(false, std::memory_order_acq_rel))
                controller.command(OperatorCommand::EStop);
            if (resetTiming_.exchange(false, std::memory_order_acq_rel)) {
                jitter_->clear();
                compute_->clear();
                ticks_->clear();
                between_->clear();
                snapshotMaxS_ = 0.0;
                periodSumS_ = 0.0;
                overruns_ = 0;
                haveLast = false;
            }
            const SteadyClock::time_point start = SteadyClock::now();
            if (haveLast) {
                const double periodS = seconds(start - lastStart);
                periodSumS_ += periodS;
                jitter_->add(std::abs(periodS - periodS_));
                if (periodS > 1.5 * periodS_) ++overruns_;
            }
            lastStart = start;
            haveLast = true;
            session_->cycle();
            const SteadyClock::time_point computed = SteadyClock::now();
            compute_->add(seconds(computed - start));
            simNow_.store(session_->timeS(), std::memory_order_release);
            utcNow_.store(options_.utcStartUnixS + (session_->timeS() - simStartS_),
                          std::memory_order_release);
            sampleSeries();
            if (injectFailure_.exchange(false, std::memory_order_acq_rel))
                throw std::runtime_error("failure injected by a test");
            betweenCycles(cycle++);
            between_->add(seconds(SteadyClock::now() - computed));
        }
    } catch (const std::exception& e) {
        failure_.format("control thread stopped: %s", e.what());
    } catch (...) {
        failure_.assign("control thread stopped: unknown exception");
    }
    // Leave the machine e-stopped (stop() or a failure).
    try {
        controller.command(OperatorCommand::EStop);
        session_->cycle();
    } catch (...) {
        if (failure_.empty()) failure_.assign("e-stop on leaving the control thread failed");
    }
    if (!failure_.empty()) {
        failureText_ = failure_.c_str();
        failed_.store(true, std::memory_order_release);
    }
    try {
        publishSnapshot();
    } catch (...) {
    }
    std::deque<Pending> left;
    {
        std::lock_guard lock(mailboxMutex_);
        running_.store(false, std::memory_order_release);
        left.swap(mailbox_);
    }
    refuseAll(left, failure_.empty() ? std::string("the machine service is stopped")
                                     : std::string(failure_.c_str()));
}

void MachineService::betweenCycles(std::int64_t cycle) {
    // 1. One command from the mailbox, without waiting for a caller that holds it.
    {
        std::unique_lock lock(mailboxMutex_, std::try_to_lock);
        if (lock.owns_lock() && !mailbox_.empty()) {
            Pending p = std::move(mailbox_.front());
            mailbox_.pop_front();
            lock.unlock();
            executeOnControlThread(p);
        }
    }
    // 2. The runner, every 10 cycles, while it has work.
    if (cycle % kRunnerTickEvery == 0 &&
        (queueRunning_.load(std::memory_order_acquire) || runner_->activeId() != 0))
        tickRunner();
    // 4. The snapshot.
    if (cycle % publishEvery_ == 0) {
        const SteadyClock::time_point t0 = SteadyClock::now();
        publishSnapshot();
        snapshotMaxS_ = std::max(snapshotMaxS_, seconds(SteadyClock::now() - t0));
    }
}

void MachineService::tickRunner() {
    const double now = utcNow();
    const SteadyClock::time_point t0 = SteadyClock::now();
    if (!runner_->wantsPick(now)) {
        runner_->tick(now);
        ticks_->add(seconds(SteadyClock::now() - t0));
        return;
    }
    // Time to take the next observation: its planning is done on the queue thread.
    if (pickReady_.load(std::memory_order_acquire)) {
        std::unique_lock lock(pickMutex_, std::try_to_lock);
        if (!lock.owns_lock()) return;
        std::optional<obs::PreparedPick> pick = std::move(prepared_);
        prepared_.reset();
        pickReady_.store(false, std::memory_order_release);
        lock.unlock();
        pickRequested_ = false;
        if (pick && now - pick->nowUnixS <= 2.0 && now >= pick->nowUnixS) {
            runner_->tick(now, &*pick);
            ticks_->add(seconds(SteadyClock::now() - t0));
            return;
        }
        // Stale (the queue was stopped meanwhile): asked for again below.
    }
    if (pickRequested_) return;
    std::unique_lock lock(queueMutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    pickRequest_ = true;
    pickFromM_ = runner_->feedNow();
    pickNowUnixS_ = now;
    pickRequested_ = true;
    lock.unlock();
    queueWake_.notify_one();
}

void MachineService::executeOnControlThread(Pending& p) {
    const Command& c = p.command;
    Controller& controller = session_->controller();
    const double now = utcNow();
    CommandReply reply;
    reply.utcUnixS = now;
    CommandResult result;
    if (c.kind == Command::Kind::Operator) {
        result = controller.command(c.op);
    } else if (c.kind == Command::Kind::Jog) {
        result = executeJog(controller, c);
    } else if (c.kind == Command::Kind::Simulation) {
        result = executeSimulation(c);
    } else if (c.kind == Command::Kind::Alarm) {
        result = executeAlarm(c);
    } else {
        switch (c.queue) {
            case QueueAction::Hold:
                result = runner_->hold();
                break;
            case QueueAction::Resume:
                result = runner_->resume(now);
                break;
            case QueueAction::Abort:
                result =
                    runner_->abort(c.reason.empty() ? "aborted by the operator" : c.reason, now);
                break;
            default:
                result.reason.format("%s: not a command for the control thread", toString(c.queue));
                break;
        }
    }
    reply.accepted = result.accepted;
    if (!result.accepted) reply.reason = result.reason.c_str();
    if (result.accepted && c.kind == Command::Kind::Simulation &&
        c.simulation == SimulationAction::InjectFault)
        reply.id = injectedFaultId_;
    reply.stateAfter = controller.supervisor().state();
    p.reply.set_value(std::move(reply));
}

CommandResult MachineService::executeJog(Controller& controller, const Command& c) {
    CommandResult result;
    result.before = result.after = controller.supervisor().state();
    switch (c.jogAction) {
        case JogAction::Start:
            return controller.jog(c.jog);
        case JogAction::Renew:
            result.accepted = controller.jogRenew();
            if (!result.accepted) result.reason.assign("jog renew refused: no continuous jog runs");
            return result;
        case JogAction::Stop:
            controller.stopJog(c.reason.empty() ? "released" : c.reason.c_str());
            result.accepted = true;
            return result;
    }
    result.reason.assign("jog refused: unknown action");
    return result;
}

void MachineService::queueLoop() {
    while (true) {
        Pending p;
        bool pick = false;
        Vec3 from = Vec3::Zero();
        double now = 0.0;
        {
            std::unique_lock lock(queueMutex_);
            queueWake_.wait(lock, [&] {
                return stopRequested_.load() || !queueEdits_.empty() || pickRequest_;
            });
            if (stopRequested_.load()) return;  // stop() refuses what is left
            if (pickRequest_) {
                pick = true;
                pickRequest_ = false;
                from = pickFromM_;
                now = pickNowUnixS_;
            } else {
                p = std::move(queueEdits_.front());
                queueEdits_.pop_front();
            }
        }
        if (pick) {
            const SteadyClock::time_point t0 = SteadyClock::now();
            std::optional<obs::PreparedPick> prepared;
            try {
                prepared = runner_->prepareNext(from, now);
            } catch (const std::exception&) {
                // Left to the runner's own tick, which plans again and reports it.
            }
            const double took = seconds(SteadyClock::now() - t0);
            if (took > pickPlanMaxS_.load()) pickPlanMaxS_.store(took);
            if (prepared && prepared->id != 0 && prepared->check.accepted)
                notePlannedPath(*prepared);
            {
                std::lock_guard lock(pickMutex_);
                prepared_ = std::move(prepared);
            }
            pickReady_.store(true, std::memory_order_release);
            continue;
        }
        try {
            p.reply.set_value(executeQueueEdit(p.command));
        } catch (const std::exception& e) {
            p.reply.set_value(refusal(e.what()));
        }
    }
}

CommandReply MachineService::executeQueueEdit(const Command& c) {
    const double now = utcNow();
    obs::Outcome outcome;
    switch (c.queue) {
        case QueueAction::Add:
            outcome = queue_->add(
                c.observation,
                [this, now](const obs::Observation& o) {
                    return obs::checkObservation(config_, *sky_, o, now);
                },
                now);
            break;
        case QueueAction::Remove:
            outcome = queue_->remove(c.id);
            break;
        case QueueAction::MoveUp:
            outcome = queue_->move(c.id, obs::Direction::Up);
            break;
        case QueueAction::MoveDown:
            outcome = queue_->move(c.id, obs::Direction::Down);
            break;
        default:
            outcome.reason = std::string(toString(c.queue)) + ": not a queue edit";
            break;
    }
    CommandReply reply;
    reply.accepted = outcome.ok;
    reply.reason = outcome.reason;
    reply.id = outcome.id;
    reply.utcUnixS = now;
    return reply;
}

void MachineService::sampleSeries() {
    const Controller& controller = session_->controller();
    const ControllerSnapshot& s = controller.snapshot();
    const sim::PlantSnapshot truth = session_->plant().snapshot();
    const Transform feedTrue =
        poseToTransform(truth.cabinPose) * feedBase_ * poseToTransform(truth.platformPose);
    SeriesSample out;
    out.simTimeS = s.timeS;
    out.state = s.state;
    // No target before the controller has a path (both are zero then: the focal surface and
    // the cabin's workspace never pass through the origin, the reflector's vertex): no error
    // to plot, NaN rather than the distance to the origin.
    constexpr float kNone = std::numeric_limits<float>::quiet_NaN();
    const bool haveCabinTarget = s.cabinTarget.head<3>().norm() > 0.0;
    const bool haveFeedTarget = s.desiredFeed.positionM.norm() > 0.0;
    const Vec3 cabinError = truth.cabinPose.head<3>() - s.cabinTarget.head<3>();
    const Vec3 feedError = feedTrue.translation() - s.desiredFeed.positionM;
    for (int a = 0; a < 3; ++a) {
        out.cabinErrorMm[a] = haveCabinTarget ? static_cast<float>(1e3 * cabinError[a]) : kNone;
        out.feedErrorMm[a] = haveFeedTarget ? static_cast<float>(1e3 * feedError[a]) : kNone;
    }
    out.orientationErrorArcmin =
        haveFeedTarget
            ? static_cast<float>(std::acos(std::clamp(
                                     feedTrue.linear().col(2).dot(s.desiredFeed.axis), -1.0, 1.0)) *
                                 kRadToDeg * 60.0)
            : kNone;
    out.thetaDeg = kNone;
    out.plannerMs = kNone;
    if (const CoarsePlan* plan = controller.planAt(s.plannedThroughIndex)) {
        out.thetaDeg = static_cast<float>(plan->thetaRad * kRadToDeg);
        out.plannerMs = static_cast<float>(plan->planMs);
    }
    // The status page's per-cycle figures: the controller's tensions (its plan's; none
    // without a plan), the measured legs.
    const CoarsePlan* current = controller.planAt(std::max(0, s.sync.coarseIndex));
    readStatusDevices();
    const bool legsKnown = legsAnswered_ && legsFeedback_.homing == devices::HomingState::Homed;
    for (int i = 0; i < kCableCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        out.tensionsN[k] =
            current != nullptr ? static_cast<float>(current->tensionCabinN[k]) : kNone;
        out.legStrokesM[k] =
            legsKnown
                ? static_cast<float>(legUnits_.lengthFromCounts(legsFeedback_.lengthCounts[k]))
                : std::numeric_limits<float>::quiet_NaN();
    }
    if (!series_.tryPush(out)) seriesDropped_.fetch_add(1, std::memory_order_relaxed);
}

void MachineService::fillTiming(ServiceLoopTiming& t) const {
    t.cycles = jitter_->n;
    t.periodMsMean = jitter_->n > 0 ? 1e3 * periodSumS_ / static_cast<double>(jitter_->n) : 0.0;
    t.jitterMsP99 = 1e3 * jitter_->quantile(0.99);
    t.jitterMsMax = 1e3 * jitter_->max;
    t.overruns = overruns_;
    t.cycleUsP99 = 1e6 * compute_->quantile(0.99);
    t.cycleUsMax = 1e6 * compute_->max;
    t.betweenUsP99 = 1e6 * between_->quantile(0.99);
    t.betweenUsMax = 1e6 * between_->max;
    t.snapshotUsMax = 1e6 * snapshotMaxS_;
    t.runnerTicks = ticks_->n;
    t.runnerTickMsP99 = 1e3 * ticks_->quantile(0.99);
    t.runnerTickMsMax = 1e3 * ticks_->max;
    t.pickPlanMsMax = 1e3 * pickPlanMaxS_.load(std::memory_order_relaxed);
}

void MachineService::publishSnapshot() {
    const Controller& controller = session_->controller();
    const ControllerSnapshot& c = controller.snapshot();
    const Supervisor& supervisor = controller.supervisor();
    ServiceSnapshot& s = snapshots_.back();
    s.sequence = ++sequence_;
    s.running = !stopRequested_.load(std::memory_order_relaxed) && failure_.empty();
    s.failed = !failure_.empty();
    s.failure = failure_;
    s.simTimeS = session_->timeS();
    s.utcUnixS = utcNow();
    s.localSiderealDeg = localSiderealDeg(config_, s.utcUnixS);
    s.controlPeriodS = periodS_;
    s.realTimePriority = realTimePriority_;
    s.state = supervisor.state();
    s.stopReason = supervisor.stopReason();
    s.lastRefusal = c.lastRefusal;
    s.homingInProgress = supervisor.homingInProgress();
    s.platformAtHome = c.legsCommanded && (c.legTargetsM - homeLegs_).cwiseAbs().maxCoeff() < 1e-6;
    Transform cabin = Transform::Identity();
    s.haveCabin = controller.measuredCabin(cabin);
    s.cabinEstimatePose = s.haveCabin ? transformToPose(cabin) : Vec6::Zero();
    s.desiredFeed = c.desiredFeed;
    s.legTargetsM = c.legTargetsM;
    if (const CoarsePlan* plan = controller.planAt(c.plannedThroughIndex))
        s.plannedCableLengthsM = plan->unstretchedLengthsM;
    const sim::PlantSnapshot truth = session_->plant().snapshot();
    s.plantTrueFeedM =
        (poseToTransform(truth.cabinPose) * feedBase_ * poseToTransform(truth.platformPose))
            .translation();
    s.plantTrueCabinPose = truth.cabinPose;
    s.plantCableLengthsM = truth.unstretchedLengthM;
    s.queueRunning = queueRunning_.load(std::memory_order_relaxed);
    s.runnerPhase = runner_->phase();
    s.activeId = runner_->activeId();
    s.activeState = runner_->activeState();
    s.runnerEvent.assign(runner_->lastEvent());
    s.haltReason.assign(runner_->haltReason());
    s.plannedPathVersion = plannedPathVersion_.load(std::memory_order_acquire);
    const std::vector<std::string>& alarms = session_->alarms();
    s.newAlarmCount = static_cast<int>(alarms.size() - alarmsSeen_);
    for (int k = 0; k < std::min(s.newAlarmCount, kSnapshotAlarms); ++k)
        s.newAlarms[static_cast<std::size_t>(k)].assign(
            alarms[alarmsSeen_ + static_cast<std::size_t>(k)]);
    alarmsSeen_ = alarms.size();
    s.alarmsTotal = static_cast<std::int64_t>(alarms.size());
    fillTiming(s.timing);
    s.seriesDropped = seriesDropped_.load(std::memory_order_relaxed);
    s.jog = c.jog;
    fillStatus(s);
    snapshots_.publish();
}

std::optional<service::PlantDrawing> MachineService::simulatedPlantDrawing() const {
    // The plant's parameters are fixed at construction: read without the control thread.
    const sim::PlantParameters& p = session_->plant().parameters();
    service::PlantDrawing d;
    d.towerTopsM = p.towerTopsM;
    d.anchorsM = p.anchorsM;
    d.cables = p.cables;
    return d;
}

void MachineService::notePlannedPath(const obs::PreparedPick& pick) {
    // The feed the observation wants, from the slew's start to the program's end, every
    // second (the 3D view's path ahead; sampled here on the queue thread, off the loop).
    std::vector<Vec3> points;
    const double from = pick.slewStartUnixS;
    const double to = pick.program.endUnixS;
    if (!(to > from) || to - from > 86400.0) return;
    points.reserve(static_cast<std::size_t>(to - from) + 2);
    const obs::Segment* segment = &pick.slew;
    std::size_t next = 0;
    for (double t = from; t <= to; t += 1.0) {
        while (next < pick.program.segments.size() &&
               t >= pick.program.segments[next].startCommandUnixS) {
            segment = &pick.program.segments[next];
            ++next;
        }
        points.push_back(segment->desiredFeedAt(t));
    }
    std::lock_guard lock(plannedPathMutex_);
    plannedPath_ = std::move(points);
    plannedPathVersion_.fetch_add(1, std::memory_order_acq_rel);
}

std::vector<Vec3> MachineService::plannedFeedPath(std::uint64_t& version) const {
    std::lock_guard lock(plannedPathMutex_);
    version = plannedPathVersion_.load(std::memory_order_acquire);
    return plannedPath_;
}

// --- Status page --------------------------------------------------------------------------

sim::FaultSpec toFaultSpec(const SimFault& f, double nowS) {
    sim::FaultSpec spec;
    spec.device = static_cast<sim::FaultDevice>(f.device);
    spec.mode = static_cast<sim::FaultMode>(f.mode);
    spec.channel = f.channel;
    spec.startS = nowS + f.startAfterS;
    spec.durationS = f.durationS;
    spec.garbage = static_cast<sim::GarbageKind>(f.garbage);
    spec.bias = f.bias;
    spec.driftPerS = f.driftPerS;
    spec.delayS = f.delayS;
    spec.dropFraction = f.dropFraction;
    spec.forceN = f.forceN;
    return spec;
}

SimFault fromFaultSpec(const sim::FaultSpec& spec) {
    SimFault f;
    f.device = static_cast<service::SimFaultDevice>(spec.device);
    f.mode = static_cast<service::SimFaultMode>(spec.mode);
    f.channel = spec.channel;
    f.startAfterS = spec.startS;
    f.durationS = spec.durationS;
    f.garbage = static_cast<service::SimGarbageKind>(spec.garbage);
    f.bias = spec.bias;
    f.driftPerS = spec.driftPerS;
    f.delayS = spec.delayS;
    f.dropFraction = spec.dropFraction;
    f.forceN = spec.forceN;
    return f;
}

// The client's enums mirror the simulators' value for value.
static_assert(static_cast<int>(service::SimFaultMode::BeamBreak) ==
              static_cast<int>(sim::FaultMode::BeamBreak));
static_assert(static_cast<int>(service::SimFaultDevice::PoseTracker) ==
              static_cast<int>(sim::FaultDevice::PoseTracker));
static_assert(static_cast<int>(service::SimGarbageKind::OutOfRange) ==
              static_cast<int>(sim::GarbageKind::OutOfRange));
static_assert(service::kSimAllChannels == sim::kAllChannels);

CommandResult MachineService::executeSimulation(const Command& c) {
    CommandResult result;
    const char* what = service::toString(c.simulation);
    if (!simulated()) {
        result.reason.format("%s refused: simulation only (this link drives hardware)", what);
        return result;
    }
    sim::SimulationControl& control = session_->world();
    switch (c.simulation) {
        case SimulationAction::InjectFault: {
            const SimFault& f = c.fault;
            if (!std::isfinite(f.startAfterS) || f.startAfterS < 0.0) {
                result.reason.format("%s refused: the start must be now or later (got %g s)", what,
                                     f.startAfterS);
                return result;
            }
            if (static_cast<int>(f.device) >
                    static_cast<int>(service::SimFaultDevice::PoseTracker) ||
                static_cast<int>(f.mode) > static_cast<int>(service::SimFaultMode::BeamBreak) ||
                static_cast<int>(f.garbage) >
                    static_cast<int>(service::SimGarbageKind::OutOfRange)) {
                result.reason.format("%s refused: unknown device, mode or garbage kind", what);
                return result;
            }
            sim::FaultId id = 0;
            const devices::Result r = control.injectFault(toFaultSpec(f, control.timeS()), id);
            if (!r.ok()) {
                result.reason.format("%s refused: %s", what, r.reason.c_str());
                return result;
            }
            result.accepted = true;
            injectedFaultId_ = id;
            break;
        }
        case SimulationAction::ClearFault: {
            const devices::Result r = control.clearFault(c.faultId);
            if (!r.ok()) {
                result.reason.format("%s refused: %s", what, r.reason.c_str());
                return result;
            }
            result.accepted = true;
            break;
        }
        case SimulationAction::ClearAllFaults:
            control.clearAllFaults();
            result.accepted = true;
            break;
        case SimulationAction::SetWind: {
            const SimWind& w = c.wind;
            if (!std::isfinite(w.meanSpeedMPerS) || w.meanSpeedMPerS < 0.0 ||
                w.meanSpeedMPerS > 40.0) {
                result.reason.format("%s refused: mean speed %g m/s outside 0 .. 40 m/s", what,
                                     w.meanSpeedMPerS);
                return result;
            }
            if (!std::isfinite(w.towardsAzimuthDeg)) {
                result.reason.format("%s refused: direction not finite", what);
                return result;
            }
            if (!std::isfinite(w.turbulenceIntensity) || w.turbulenceIntensity < 0.0 ||
                w.turbulenceIntensity > 1.0) {
                result.reason.format("%s refused: turbulence intensity %g outside 0 .. 1", what,
                                     w.turbulenceIntensity);
                return result;
            }
            sim::WindSettings settings = session_->plant().wind().settings();
            settings.meanSpeedMPerS = w.meanSpeedMPerS;
            settings.towardsAzimuthDeg = w.towardsAzimuthDeg;
            settings.turbulenceIntensity = w.turbulenceIntensity;
            session_->plant().setWind(settings);
            result.accepted = true;
            break;
        }
    }
    result.after = session_->controller().supervisor().state();
    return result;
}

CommandResult MachineService::executeAlarm(const Command& c) {
    CommandResult result;
    collectAlarms();
    std::array<AlarmEntry, kAlarmKeep>& table = *alarmTable_;
    if (c.alarm == AlarmAction::AcknowledgeAll) {
        for (AlarmEntry& e : table) e.acknowledged = true;
        unackedLost_ = 0;
        result.accepted = true;
        return result;
    }
    const auto sequence = static_cast<std::uint64_t>(c.id);
    if (c.id <= 0 || sequence > alarmNewest_ ||
        (alarmNewest_ > kAlarmKeep && sequence <= alarmNewest_ - kAlarmKeep)) {
        result.reason.format("acknowledge refused: no alarm %lld (newest %llu)",
                             static_cast<long long>(c.id),
                             static_cast<unsigned long long>(alarmNewest_));
        return result;
    }
    table[(sequence - 1) % kAlarmKeep].acknowledged = true;
    result.accepted = true;
    return result;
}

void MachineService::collectAlarms() {
    const AlarmLog& log = session_->controller().supervisor().alarms();
    std::array<AlarmEntry, kAlarmKeep>& table = *alarmTable_;
    while (alarmNewest_ < log.latestSequence()) {
        const std::size_t n =
            log.copySince(alarmNewest_, alarmScratch_.data(), alarmScratch_.size());
        if (n == 0) break;
        for (std::size_t k = 0; k < n; ++k) {
            const Alarm& a = alarmScratch_[k];
            AlarmEntry& e = table[(a.sequence - 1) % kAlarmKeep];
            if (e.sequence != 0 && !e.acknowledged) ++unackedLost_;
            e.sequence = a.sequence;
            e.timeS = a.timeS;
            e.utcUnixS = options_.utcStartUnixS + (a.timeS - simStartS_);
            e.code = a.code;
            e.severity = a.severity;
            e.axis = a.axis;
            e.text = a.text;
            e.acknowledged = false;
            alarmNewest_ = a.sequence;
        }
    }
}

void MachineService::readStatusDevices() {
    // Every cycle: the legs' and the tracker's feedback, read through the core's interfaces as
    // the controller reads them (the series' strokes, the tracker's rate).
    sim::SimWorld& world = session_->world();
    devices::StewartController& legs = world.stewartController();
    devices::PoseTracker& tracker = world.poseTracker();
    legsAnswered_ = legs.read(legsFeedback_).ok();
    trackerAnswered_ = tracker.latest(trackerSample_).ok();
    // The rate counts measurements: samples delivered without lock (beam broken, searching)
    // do not count. Samples that arrived between two reads are taken to share the newest's lock.
    if (trackerAnswered_) {
        if (trackerSample_.sequence > lastTrackerSequence_ && lastTrackerSequence_ != 0 &&
            trackerSample_.lock == devices::TrackerLock::Locked)
            lockedSamples_ += trackerSample_.sequence - lastTrackerSequence_;
        lastTrackerSequence_ = trackerSample_.sequence;
    }
}

void MachineService::fillStatus(ServiceSnapshot& s) {
    const Controller& controller = session_->controller();
    const ControllerSnapshot& c = controller.snapshot();
    const Supervisor& supervisor = controller.supervisor();
    const double now = session_->timeS();

    // Cables and winches (the drives' counters read at the snapshot's rate only).
    drivesAnswered_ = session_->world().cableDrives().read(drivesFeedback_).ok();
    const CoarsePlan* current = controller.planAt(std::max(0, c.sync.coarseIndex));
    s.tensionFromPlan = current != nullptr;
    const double midTension = 0.5 * (config_.cable.minTensionN + config_.cable.maxTensionN);
    const SupervisorState state = supervisor.state();
    const bool drivesOn = state == SupervisorState::Enabled || state == SupervisorState::Homed ||
                          state == SupervisorState::Ready ||
                          state == SupervisorState::Preadjusting ||
                          state == SupervisorState::Tracking || state == SupervisorState::Holding;
    for (int i = 0; i < kCableCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        s.cableTensionN[k] = current != nullptr ? current->tensionCabinN[k] : midTension;
        service::WinchStatus& w = s.winches[k];
        w.enabled = drivesOn;
        w.faultBits = drivesAnswered_ ? drivesFeedback_.channelFaults[k]
                                      : devices::cable_fault::kNotResponding;
        w.fault = w.faultBits != 0;
        w.pendingPulses = drivesAnswered_ ? drivesFeedback_.pendingPulses[k] : 0;
        w.encoderCounts = drivesAnswered_ ? drivesFeedback_.encoderCounts[k] : 0;
        w.moving =
            w.pendingPulses != 0 || (c.winchesCommanded && c.winchOrder.channels[k].pulses != 0);
        w.followingErrorKnown = false;
        w.followingErrorM = 0.0;
    }

    // Legs.
    const bool legsKnown = legsAnswered_ && legsFeedback_.homing == devices::HomingState::Homed;
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        service::LegStatus& l = s.legs[k];
        l.known = legsKnown;
        l.lengthM = legsKnown ? legUnits_.lengthFromCounts(legsFeedback_.lengthCounts[k]) : 0.0;
        l.targetM = c.legTargetsM[i];
        l.followingErrorM = legsKnown && c.legTargetsM[i] != 0.0 ? l.targetM - l.lengthM : 0.0;
        l.faultBits =
            legsAnswered_ ? legsFeedback_.axisFaults[k] : devices::axis_fault::kNotResponding;
    }

    // Tracker: lock, rate over about a second, latency.
    service::TrackerStatus& t = s.tracker;
    t.answering = trackerAnswered_;
    t.configuredRateHz = config_.tracker.rateHz;
    if (trackerAnswered_) {
        t.lock = static_cast<std::uint8_t>(trackerSample_.lock);
        t.sequence = trackerSample_.sequence;
        t.latencyMs = 1e3 * (trackerSample_.receivedS - trackerSample_.timestampS);
        t.ageMs = 1e3 * (now - trackerSample_.timestampS);
    } else {
        t.lock = static_cast<std::uint8_t>(devices::TrackerLock::Searching);
    }
    // Measurements per second over windows of about half a second.
    if (rateWindowS_ < 0.0) {
        rateWindowS_ = now;
        rateSequence_ = lockedSamples_;
    } else if (now - rateWindowS_ >= 0.5) {
        trackerRateHz_ = static_cast<double>(lockedSamples_ - rateSequence_) / (now - rateWindowS_);
        rateWindowS_ = now;
        rateSequence_ = lockedSamples_;
    }
    t.rateHz = trackerRateHz_;

    // Planner and judge-and-wait.
    service::PlannerStatus& p = s.planner;
    const CoarsePlan* plan = controller.planAt(c.plannedThroughIndex);
    p.havePlan = plan != nullptr;
    p.index = c.plannedThroughIndex;
    p.thetaDeg = plan != nullptr ? plan->thetaRad * kRadToDeg : 0.0;
    p.spreadN = plan != nullptr ? plan->spreadN : 0.0;
    p.minTensionN = plan != nullptr ? plan->minTensionN : 0.0;
    p.maxTensionN = plan != nullptr ? plan->maxTensionN : 0.0;
    p.planMs = plan != nullptr ? plan->planMs : 0.0;
    p.usedGlobalFallback = plan != nullptr && plan->usedGlobalFallback;
    p.coarseIndex = c.sync.coarseIndex;
    p.pathFraction = c.sync.pathFraction;
    p.waiting = c.sync.waiting;
    p.waitCause = static_cast<std::uint8_t>(c.sync.waitCause);
    p.currentWaitS = c.sync.currentWaitS;
    p.waitCount = c.sync.waitCount;
    p.totalWaitS = c.sync.totalWaitS;
    p.longestWaitS = c.sync.longestWaitS;

    // Alarms with their acknowledgement, oldest first.
    collectAlarms();
    const std::array<AlarmEntry, kAlarmKeep>& table = *alarmTable_;
    const std::uint64_t listed = std::min<std::uint64_t>(
        alarmNewest_, static_cast<std::uint64_t>(service::kSnapshotAlarmList));
    s.alarmListCount = static_cast<int>(listed);
    for (std::uint64_t k = 0; k < listed; ++k) {
        const std::uint64_t sequence = alarmNewest_ - listed + 1 + k;
        AlarmEntry& out = s.alarmList[static_cast<std::size_t>(k)];
        out = table[(sequence - 1) % kAlarmKeep];
        out.active = supervisor.conditionActive(out.code);
    }
    std::int64_t unacked = unackedLost_;
    for (const AlarmEntry& e : table)
        if (e.sequence != 0 && !e.acknowledged) ++unacked;
    s.unacknowledgedAlarms = static_cast<int>(unacked);

    // SIMULATION ONLY.
    const std::size_t faults =
        session_->world().listFaults(std::span<sim::FaultRecord>(faultScratch_), true);
    s.simFaultCount = static_cast<int>(std::min<std::size_t>(faults, service::kSnapshotSimFaults));
    for (int k = 0; k < s.simFaultCount; ++k) {
        const sim::FaultRecord& r = faultScratch_[static_cast<std::size_t>(k)];
        service::SimFaultEntry& e = s.simFaults[static_cast<std::size_t>(k)];
        e.id = r.id;
        e.fault = fromFaultSpec(r.spec);
        e.acting = r.spec.activeAt(now);
    }
    const sim::WindSettings& wind = session_->plant().wind().settings();
    s.plantWind.meanSpeedMPerS = wind.meanSpeedMPerS;
    s.plantWind.towardsAzimuthDeg = wind.towardsAzimuthDeg;
    s.plantWind.turbulenceIntensity = wind.turbulenceIntensity;
    s.plantWindVelocityMPerS = session_->plant().wind().velocityMPerS();
    s.plantCabinVelocityMPerS = session_->plant().cabinVelocityMPerS();
}

}  // namespace m3::app
