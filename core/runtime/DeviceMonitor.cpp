#include "core/runtime/DeviceMonitor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/devices/DeviceUnits.hpp"

namespace m3 {
namespace {

constexpr const char* kCard = "pulse card";
constexpr const char* kMotionController = "motion controller";
constexpr const char* kTracker = "laser tracker";
/// Pending pulses beyond this are no count the card can hold (its orders are 32-bit).
constexpr double kPlausiblePending = 4.0e9;
/// Slack on the jump test for the latching of counts between two reads.
constexpr double kJumpSlackS = 0.001;
constexpr double kJumpFactor = 1.5;

bool plausible(std::int64_t count, double limit) {
    return static_cast<double>(count < 0 ? -(count + 1) : count) <= limit;
}

}  // namespace

DeviceMonitorSettings DeviceMonitorSettings::fromConfig(const Config& config,
                                                        const SafetyLimits& limits) {
    DeviceMonitorSettings s;
    const devices::CableUnits units(config.winch);
    s.drivesWatchdogS = limits.drivesWatchdogS;
    s.legsWatchdogS = limits.legsWatchdogS;
    s.trackerWatchdogS = limits.trackerMaxAgeS;
    s.winchMetresPerPulse = 1.0 / units.pulsesPerMetre();
    s.winchMaxPulseHz = config.winch.maxMotorRpm / 60.0 * config.winch.encoderPulsesPerRev;
    // Generous: counts run from wherever the winch powered up until homing; the jump test
    // catches anything smaller that is still impossible.
    s.winchPlausibleCounts = 100.0 * config.winch.maxDrumTurns * config.winch.gearRatio *
                             config.winch.encoderPulsesPerRev;
    s.winchFrozenPulses = std::max(10.0, 5e-4 * units.pulsesPerMetre());
    s.legCountsPerM = config.stewart.encoderCountsPerM;
    s.legMaxSpeedMPerS = config.stewart.legMaxSpeedMPerS;
    s.legPlausibleCounts = 100.0 * config.stewart.strokeM * config.stewart.encoderCountsPerM;
    s.legFrozenM = 3e-5;
    return s;
}

DeviceMonitor::DeviceMonitor(const DeviceMonitorSettings& settings) : settings_(settings) {}

void DeviceMonitor::rebaseDrives() {
    drivesSeeded_ = false;
}

void DeviceMonitor::rebaseLegs() {
    legsSeeded_ = false;
}

void DeviceMonitor::drivesStopped() {
    winchPending_.fill(0);
    emittedSinceMove_.fill(0);
}

void DeviceMonitor::add(AlarmCode code, int axis, const SafetyText& text) {
    if (foundCount_ >= SafetyInputs::kMaxReported) return;
    found_[static_cast<std::size_t>(foundCount_++)] = {code, axis, text};
}

void DeviceMonitor::reportInto(SafetyInputs& out) {
    for (int k = 0; k < foundCount_; ++k) {
        const ReportedCondition& c = found_[static_cast<std::size_t>(k)];
        out.report(c.code, c.axis, c.text);
    }
    foundCount_ = 0;
}

bool DeviceMonitor::silent(Watch& watch, const devices::Result& result, double watchdogS,
                           double nowS, const char* device) {
    if (result.ok()) {
        watch.lastAnswerS = nowS;
        return false;
    }
    watch.lastFailure = result.reason;
    if (watch.lastAnswerS < 0.0) watch.lastAnswerS = nowS;  // the first call starts the clock
    const double silentS = nowS - watch.lastAnswerS;
    if (!(silentS > watchdogS)) return false;
    scratch_.format("%s not answering for %.3f s (watchdog %.3f s): %s", device, silentS, watchdogS,
                    watch.lastFailure.c_str());
    add(AlarmCode::DeviceNotResponding, 0, scratch_);
    return true;
}

void DeviceMonitor::inError(const devices::DeviceStatus& status, const char* device) {
    if (status.state != devices::LifecycleState::Error) return;
    scratch_.format("%s in error: %s", device, status.errorReason.c_str());
    add(AlarmCode::DeviceInError, 0, scratch_);
}

bool DeviceMonitor::frameArrived(Watch& watch, const devices::Result& read,
                                 const devices::DeviceStatus& status, double timestampS,
                                 double watchdogS, double nowS, const char* device,
                                 const char* what) {
    inError(status, device);
    // Unconfigured devices refuse reads: nothing to watch yet.
    if (status.state == devices::LifecycleState::Unconfigured) return false;
    if (!read.ok()) {
        if (read.code != devices::ResultCode::Refused) silent(watch, read, watchdogS, nowS, device);
        return false;
    }
    silent(watch, read, watchdogS, nowS, device);
    if (!std::isfinite(timestampS)) {
        scratch_.format("%s: corrupt frame (time stamp not finite)", device);
        add(AlarmCode::DeviceDataInvalid, 0, scratch_);
        return false;
    }
    const double ageS = nowS - timestampS;
    if (ageS > watchdogS) {
        scratch_.format("%s %s %.3f s old (watchdog %.3f s)", device, what, ageS, watchdogS);
        add(AlarmCode::DeviceDataStale, 0, scratch_);
        return false;
    }
    return true;
}

bool DeviceMonitor::checkDrives(const devices::Result& read,
                                const devices::CableDrivesFeedback& feedback,
                                const devices::DeviceStatus& status,
                                const std::array<std::int64_t, kCableCount>& orderedSinceLastRead,
                                double nowS) {
    if (!frameArrived(drivesWatch_, read, status, feedback.timestampS, settings_.drivesWatchdogS,
                      nowS, kCard, "counters"))
        return false;
    bool good = true;
    for (int i = 0; i < kCableCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (!plausible(feedback.encoderCounts[k], settings_.winchPlausibleCounts)) {
            scratch_.format("winch %d encoder count %.4g outside the possible +-%.4g", i + 1,
                            static_cast<double>(feedback.encoderCounts[k]),
                            settings_.winchPlausibleCounts);
            add(AlarmCode::DeviceDataInvalid, i + 1, scratch_);
            good = false;
        } else if (!plausible(feedback.pendingPulses[k], kPlausiblePending)) {
            scratch_.format("winch %d pending pulses %.4g outside the possible +-%.4g", i + 1,
                            static_cast<double>(feedback.pendingPulses[k]), kPlausiblePending);
            add(AlarmCode::DeviceDataInvalid, i + 1, scratch_);
            good = false;
        }
    }
    if (!good) return false;

    if (drivesSeeded_) {
        const double spanS = std::max(0.0, feedback.timestampS - drivesTimeS_) + kJumpSlackS;
        const double maxStep = kJumpFactor * settings_.winchMaxPulseHz * spanS + 2.0;
        for (int i = 0; i < kCableCount; ++i) {
            const auto k = static_cast<std::size_t>(i);
            const std::int64_t step = feedback.encoderCounts[k] - winchCounts_[k];
            if (static_cast<double>(std::llabs(step)) > maxStep) {
                scratch_.format(
                    "winch %d encoder jumped %.2f mm in %.1f ms (the winch moves at most %.2f mm)",
                    i + 1, 1e3 * static_cast<double>(step) * settings_.winchMetresPerPulse,
                    1e3 * (spanS - kJumpSlackS), 1e3 * maxStep * settings_.winchMetresPerPulse);
                add(AlarmCode::FeedbackContradicts, i + 1, scratch_);
                good = false;
                continue;
            }
            // What the card emitted since the last read: the pending it had, plus the orders
            // since, less what it still holds.
            const std::int64_t emitted =
                winchPending_[k] + orderedSinceLastRead[k] - feedback.pendingPulses[k];
            // A tripped channel's card discards its pulses: they were not emitted.
            if (step != 0 || feedback.channelFaults[k] != 0) {
                emittedSinceMove_[k] = 0;
            } else {
                emittedSinceMove_[k] += emitted;
                if (static_cast<double>(std::llabs(emittedSinceMove_[k])) >
                    settings_.winchFrozenPulses) {
                    scratch_.format(
                        "winch %d encoder frozen: the card emitted %lld pulses (%.2f mm) since "
                        "its count last moved",
                        i + 1, static_cast<long long>(emittedSinceMove_[k]),
                        1e3 * static_cast<double>(emittedSinceMove_[k]) *
                            settings_.winchMetresPerPulse);
                    add(AlarmCode::FeedbackContradicts, i + 1, scratch_);
                    good = false;
                }
            }
        }
        if (!good) return false;
    } else {
        emittedSinceMove_.fill(0);
    }
    drivesSeeded_ = true;
    drivesTimeS_ = feedback.timestampS;
    winchCounts_ = feedback.encoderCounts;
    winchPending_ = feedback.pendingPulses;
    return true;
}

bool DeviceMonitor::checkLegs(const devices::Result& read, const devices::StewartFeedback& feedback,
                              const devices::DeviceStatus& status,
                              const std::array<std::int64_t, kLegCount>& commandedCounts,
                              bool streaming, double nowS) {
    if (!frameArrived(legsWatch_, read, status, feedback.timestampS, settings_.legsWatchdogS, nowS,
                      kMotionController, "feedback"))
        return false;
    bool good = true;
    for (int i = 0; i < kLegCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (!plausible(feedback.lengthCounts[k], settings_.legPlausibleCounts)) {
            scratch_.format("leg %d encoder count %.4g outside the possible +-%.4g", i + 1,
                            static_cast<double>(feedback.lengthCounts[k]),
                            settings_.legPlausibleCounts);
            add(AlarmCode::DeviceDataInvalid, i + 1, scratch_);
            good = false;
        }
    }
    if (!good) return false;

    if (legsSeeded_) {
        const double spanS = std::max(0.0, feedback.timestampS - legsTimeS_) + kJumpSlackS;
        const double maxStep =
            kJumpFactor * settings_.legMaxSpeedMPerS * settings_.legCountsPerM * spanS + 2.0;
        for (int i = 0; i < kLegCount; ++i) {
            const auto k = static_cast<std::size_t>(i);
            const std::int64_t step = feedback.lengthCounts[k] - legCounts_[k];
            if (static_cast<double>(std::llabs(step)) > maxStep) {
                scratch_.format(
                    "leg %d encoder jumped %.3f mm in %.1f ms (the leg moves at most %.3f mm)",
                    i + 1, 1e3 * static_cast<double>(step) / settings_.legCountsPerM,
                    1e3 * (spanS - kJumpSlackS), 1e3 * maxStep / settings_.legCountsPerM);
                add(AlarmCode::FeedbackContradicts, i + 1, scratch_);
                good = false;
                continue;
            }
            if (step != 0 || !streaming || !wasStreaming_) {
                commandAtMove_[k] = commandedCounts[k];
                countMovedAtS_[k] = feedback.timestampS;
                continue;
            }
            const double drivenM = static_cast<double>(commandedCounts[k] - commandAtMove_[k]) /
                                   settings_.legCountsPerM;
            const double standingS = feedback.timestampS - countMovedAtS_[k];
            if (std::abs(drivenM) > settings_.legFrozenM && standingS >= settings_.legFrozenMinS) {
                scratch_.format(
                    "leg %d encoder frozen: its setpoint moved %.3f mm since its count last moved",
                    i + 1, 1e3 * drivenM);
                add(AlarmCode::FeedbackContradicts, i + 1, scratch_);
                good = false;
            }
        }
        if (!good) return false;
    } else {
        commandAtMove_ = commandedCounts;
        countMovedAtS_.fill(feedback.timestampS);
    }
    wasStreaming_ = streaming;
    legsSeeded_ = true;
    legsTimeS_ = feedback.timestampS;
    legCounts_ = feedback.lengthCounts;
    return true;
}

void DeviceMonitor::checkTracker(const devices::Result& latest, const devices::DeviceStatus& status,
                                 double nowS) {
    inError(status, kTracker);
    if (status.state == devices::LifecycleState::Unconfigured) return;
    // No sample delivered yet is an answer (the estimator's health says the rest).
    const bool answered = latest.ok() || latest.code == devices::ResultCode::NoData;
    silent(trackerWatch_, answered ? devices::Result::success() : latest,
           settings_.trackerWatchdogS, nowS, kTracker);
}

void DeviceMonitor::noteDrivesCommand(const devices::Result& result, double nowS,
                                      const char* what) {
    if (result.code == devices::ResultCode::NoResponse) {
        silent(drivesWatch_, result, settings_.drivesWatchdogS, nowS, kCard);
        return;
    }
    if (result.ok()) {
        drivesWatch_.lastAnswerS = nowS;
        return;
    }
    scratch_.format("%s refused %s: %s", kCard, what, result.reason.c_str());
    add(AlarmCode::DeviceCommandFailed, 0, scratch_);
}

void DeviceMonitor::noteLegsCommand(const devices::Result& result, double nowS, const char* what) {
    if (result.code == devices::ResultCode::NoResponse) {
        silent(legsWatch_, result, settings_.legsWatchdogS, nowS, kMotionController);
        return;
    }
    if (result.ok()) {
        legsWatch_.lastAnswerS = nowS;
        return;
    }
    scratch_.format("%s refused %s: %s", kMotionController, what, result.reason.c_str());
    add(AlarmCode::DeviceCommandFailed, 0, scratch_);
}

}  // namespace m3
