// The controller's commissioning jogs (Controller::jog, jogRenew, stopJog and their part of
// the control cycle). What a jog may do and where its soft limits lie: JogLimits; its time
// law: JogProfile. Everything heavy (the planner, the statics, forward kinematics of the
// cables) runs in jog(), between cycles; the cycle only samples the profile, interpolates and
// orders (allocation-free).
#include <algorithm>
#include <cmath>

#include "core/runtime/Controller.hpp"
#include "core/stewart/StewartKinematics.hpp"

namespace m3 {

namespace {

bool movesWinches(JogKind kind) {
    return kind == JogKind::Cable || kind == JogKind::CabinCartesian;
}

}  // namespace

void Controller::setJogReason(const SafetyText& reason) {
    snapshot_.jog.reason = reason;
    ++snapshot_.jog.reasonSequence;
}

CommandResult Controller::refuseJog(const SafetyText& reason) {
    CommandResult result;
    result.before = result.after = supervisor_.state();
    result.reason = reason;
    setJogReason(reason);
    refuse(reason);
    return result;
}

bool Controller::ensureCableReference(SafetyText& reason) {
    if (cableReferenceKnown_) return true;
    CabinPrediction prediction;
    if (!estimator_.predict(clock_.nowS(), prediction)) {
        reason.assign(
            "the cabin's pose is not known (no tracker data): the cable lengths' "
            "reference needs it");
        return false;
    }
    CableLengths lengths{};
    SafetyText why;
    if (!jogLimits_.lengthsForPose(transformToPose(prediction.pose), lengths, why)) {
        reason.format("the cable lengths' reference: %s", why.c_str());
        return false;
    }
    for (int i = 0; i < kCableCount; ++i)
        cableZeroM_[i] = lengths[i] - cableUnits_.metresFromPulses(
                                          static_cast<double>(drivesFeedback_.encoderCounts[i]));
    cableReferenceKnown_ = true;
    return true;
}

CommandResult Controller::jog(const JogRequest& request) {
    SafetyText reason;
    if (!validateJogRequest(request, config_.jog, reason)) return refuseJog(reason);
    SafetyText axis;
    describeJogAxis(request.kind, request.axis, axis);
    const SupervisorState state = supervisor_.state();
    if (state != SupervisorState::Homed) {
        reason.format("jog refused: the machine is %s; jogs are allowed only when homed",
                      toString(state));
        return refuseJog(reason);
    }
    const double now = clock_.nowS();
    if (jogActive_) {
        const bool same = request.kind == jogRequest_.kind && request.axis == jogRequest_.axis &&
                          request.mode == JogMode::Continuous &&
                          jogRequest_.mode == JogMode::Continuous &&
                          request.direction == jogRequest_.direction && !jogProfile_.stopping();
        if (!same) {
            SafetyText running;
            describeJogAxis(jogRequest_.kind, jogRequest_.axis, running);
            reason.format("jog refused: the jog of %s is still moving; release it first",
                          running.c_str());
            return refuseJog(reason);
        }
        jogRenewS_ = now;  // the same press again: a renewal, at the speed it now asks
        jogProfile_.setSpeed(request.speedFraction * jogMaxSpeed(config_.jog, request.kind));
        CommandResult result;
        result.accepted = true;
        result.before = result.after = state;
        return result;
    }
    if (positioning_.active()) {
        reason.assign("jog refused: the platform is still moving to its home pose");
        return refuseJog(reason);
    }

    const bool continuous = request.mode == JogMode::Continuous;
    const int direction = continuous ? request.direction : (request.stepM > 0.0 ? 1 : -1);
    const double stepM = std::abs(request.stepM);
    const double speed = request.speedFraction * jogMaxSpeed(config_.jog, request.kind);
    const double accel = jogAccel(config_.jog, request.kind);
    const Vec6 startLegs = haveLegTargets_ ? lastLegTargetsM_ : measuredLegsM_;
    CableLengths startLengths{};
    Vec6 seedCabin = Vec6::Zero();
    if (movesWinches(request.kind)) {
        SafetyText why;
        if (!ensureCableReference(why)) {
            reason.format("jog refused: %s: %s", axis.c_str(), why.c_str());
            return refuseJog(reason);
        }
        for (int i = 0; i < kCableCount; ++i)
            startLengths[i] = cableZeroM_[i] +
                              cableUnits_.metresFromPulses(static_cast<double>(issuedPulses_[i]));
        Transform cabin = Transform::Identity();
        if (!measuredCabin(cabin)) {
            reason.format("jog refused: %s: the cabin's pose is not known (no tracker data)",
                          axis.c_str());
            return refuseJog(reason);
        }
        seedCabin = transformToPose(cabin);
    }

    SafetyText why;
    double reach = 0.0;
    Vec6 startPose = Vec6::Zero();
    switch (request.kind) {
        case JogKind::Leg:
            reach =
                jogLimits_.legReach(startLegs, request.axis, direction,
                                    continuous ? stewart_.legMaxM - stewart_.legMinM : stepM, why);
            break;
        case JogKind::PlatformCartesian: {
            const StewartFkResult fk = forwardKinematics(stewart_, startLegs, homePose());
            if (fk.status != StewartFkResult::Status::Ok) {
                reason.format("jog refused: %s: no forward kinematics of the legs", axis.c_str());
                return refuseJog(reason);
            }
            startPose = fk.pose;
            reach = jogLimits_.platformReach(
                startPose, request.axis, direction,
                continuous ? 2.0 * config_.stewart.taskSphereRadiusM : stepM, why);
            break;
        }
        case JogKind::Cable:
            reach = jogLimits_.cableReach(
                startLengths, seedCabin, request.axis, direction,
                continuous ? config_.jog.continuousRangeM : stepM,
                continuous ? std::min(0.005, config_.jog.continuousRangeM) : stepM, why, startPose);
            break;
        case JogKind::CabinCartesian: {
            SafetyText fkWhy;
            if (!jogLimits_.cabinForLengths(startLengths, seedCabin, startPose, fkWhy)) {
                reason.format("jog refused: %s: %s", axis.c_str(), fkWhy.c_str());
                return refuseJog(reason);
            }
            const double travel = continuous ? config_.jog.continuousRangeM : stepM;
            reach = jogLimits_.cabinReach(startPose, request.axis, direction, travel,
                                          std::min(config_.jog.cabinCheckSpacingM, travel),
                                          jogCabinPoints_, why);
            if (jogCabinPoints_.size() < 2 && reach > 0.0) reach = 0.0;
            break;
        }
    }
    if (!continuous && reach < stepM - 1e-9) {
        reason.format("jog refused: %s %+.3f mm would pass a soft limit at %+.3f mm: %s",
                      axis.c_str(), 1e3 * request.stepM, 1e3 * direction * reach, why.c_str());
        return refuseJog(reason);
    }
    if (continuous && reach <= 1e-9) {
        reason.format("jog refused: %s at its soft limit (%s): %s", axis.c_str(),
                      direction > 0 ? "+" : "-", why.c_str());
        return refuseJog(reason);
    }

    // Accepted. A finished path's plan is given up by a cable or cabin jog: the cabin leaves
    // the path's end, and the next path starts from where the machine stands.
    if (movesWinches(request.kind) && plan_) {
        if (worker_) worker_->stop();
        worker_.reset();
        sync_.reset();
        plan_.reset();
        plannedThrough_ = -1;
        snapshot_.cabinTarget.setZero();
    }
    jogRequest_ = request;
    jogStartLegsM_ = startLegs;
    jogStartPose_ = startPose;
    jogCommandedPose_ = startPose;
    jogLimitReason_ = why;
    jogOrderedPulses_.fill(0);
    jogOrderedToS_ = now;
    jogLeadS_ = std::max(options_.winchOrderLeadS, 2.5 / config_.tracker.rateHz);
    for (int i = 0; i < kCableCount; ++i) jogStartEncoder_[i] = drivesFeedback_.encoderCounts[i];
    if (continuous)
        jogProfile_.startContinuous(direction, speed, accel, direction > 0 ? 0.0 : -reach,
                                    direction > 0 ? reach : 0.0, now);
    else
        jogProfile_.startIncrement(request.stepM, speed, accel, now);
    if (movesWinches(request.kind)) supervisor_.setWinchJog(true);
    if (!movesWinches(request.kind)) {
        legsJogged_ = true;
        positioning_.clear();
    }
    jogActive_ = true;
    jogRenewS_ = now;
    jogAlarmSequence_ = supervisor_.alarms().latestSequence();
    JogStatus& s = snapshot_.jog;
    s.active = true;
    s.kind = request.kind;
    s.axis = request.axis;
    s.mode = request.mode;
    s.travelM = 0.0;
    s.speedMPerS = 0.0;
    s.haveReadout = true;
    ++s.started;
    CommandResult result;
    result.accepted = true;
    result.before = result.after = state;
    return result;
}

bool Controller::jogRenew() {
    if (!jogActive_ || jogRequest_.mode != JogMode::Continuous || jogProfile_.stopping())
        return false;
    jogRenewS_ = clock_.nowS();
    return true;
}

void Controller::stopJog(const char* reason) {
    if (!jogActive_) return;
    SafetyText text;
    text.format("jog stopped: %s", reason != nullptr && *reason ? reason : "by the client");
    setJogReason(text);
    jogProfile_.stop();
}

void Controller::endJog(const char* pattern, const char* detail, bool immediate) {
    if (!jogActive_) return;
    SafetyText text;
    text.format(pattern, detail);
    setJogReason(text);
    if (!immediate) {
        jogProfile_.stop();
        return;
    }
    if (movesWinches(jogRequest_.kind)) stopWinches();
    jogProfile_.clear();
    jogActive_ = false;
    supervisor_.setWinchJog(false);
    snapshot_.jog.active = false;
    ++snapshot_.jog.finished;
}

void Controller::superviseJog(double nowS, SupervisorState before, const SafetyVerdict& verdict) {
    if (!jogActive_) return;
    if (verdict.state != SupervisorState::Homed) {
        SafetyText detail;
        detail.format("%s (from %s)", toString(verdict.state), toString(before));
        if (!supervisor_.stopReason().empty() && verdict.state != SupervisorState::Disabled) {
            detail.append(": ");
            detail.append(supervisor_.stopReason().view());
        }
        endJog("jog cancelled: the machine went to %s", detail.c_str(), true);
        return;
    }
    if (verdict.latestAlarmSequence != jogAlarmSequence_) {
        jogAlarmSequence_ = verdict.latestAlarmSequence;
        const Alarm* alarm = supervisor_.alarms().newest();
        endJog("jog stopped: alarm: %s", alarm != nullptr ? alarm->text.c_str() : "?", false);
        return;
    }
    if (jogRequest_.mode == JogMode::Continuous && !jogProfile_.stopping() &&
        nowS - jogRenewS_ > config_.jog.deadmanS) {
        SafetyText detail;
        detail.format("%.3f s (jog.deadman_s %.3f s)", nowS - jogRenewS_, config_.jog.deadmanS);
        endJog("jog stopped: not renewed for %s", detail.c_str(), false);
    }
}

void Controller::cycleCableJog(double nowS, double /*cyclePeriodS*/) {
    if (!jogActive_ || !movesWinches(jogRequest_.kind)) return;
    const double due = nowS + jogLeadS_;
    jogProfile_.update(due);
    const double p = jogProfile_.positionM();
    std::array<double, kCableCount> deltaM{};
    if (jogRequest_.kind == JogKind::Cable) {
        deltaM[jogRequest_.axis] = p;
    } else if (!jogCabinPoints_.empty()) {
        // The planned way, interpolated by the travel along it.
        const double a = std::abs(p);
        std::size_t k = 0;
        while (k + 2 < jogCabinPoints_.size() && std::abs(jogCabinPoints_[k + 1].travelM) < a) ++k;
        const JogCabinPoint& p0 = jogCabinPoints_[k];
        const JogCabinPoint& p1 = jogCabinPoints_[std::min(k + 1, jogCabinPoints_.size() - 1)];
        const double span = std::abs(p1.travelM) - std::abs(p0.travelM);
        const double f = span > 0.0 ? std::clamp((a - std::abs(p0.travelM)) / span, 0.0, 1.0) : 1.0;
        for (int i = 0; i < kCableCount; ++i)
            deltaM[i] = p0.lengthsM[i] + f * (p1.lengthsM[i] - p0.lengthsM[i]) -
                        jogCabinPoints_.front().lengthsM[i];
        // The commanded cabin: the start pose moved along the way (theta as planned).
        jogCommandedPose_ = jogStartPose_;
        jogCommandedPose_[jogRequest_.axis] += p;
        jogCommandedPose_[5] = jogStartPose_[5] +
                               (p0.cabinPose[5] - jogCabinPoints_.front().cabinPose[5]) +
                               f * (p1.cabinPose[5] - p0.cabinPose[5]);
    }
    std::array<std::int64_t, kCableCount> pulses{};
    std::array<double, kCableCount> ideal{};
    bool any = false;
    for (int i = 0; i < kCableCount; ++i) {
        pulses[i] = std::llround(cableUnits_.pulsesFromMetres(deltaM[i])) - jogOrderedPulses_[i];
        ideal[i] = static_cast<double>(pulses[i]);
        any = any || pulses[i] != 0;
    }
    if (any) {
        const double from = std::max(nowS, jogOrderedToS_);
        if (!sendWinchOrder(pulses, ideal, std::max(0.0, jogOrderedToS_ - nowS),
                            std::max(1e-3, due - from), nowS)) {
            endJog("jog cancelled: %s", snapshot_.lastRefusal.c_str(), true);
            return;
        }
        for (int i = 0; i < kCableCount; ++i) jogOrderedPulses_[i] += pulses[i];
        cableJogOrdered_ = true;
    }
    jogOrderedToS_ = due;
    if (!jogProfile_.active()) {
        if (jogProfile_.atLimit()) {
            SafetyText axis;
            describeJogAxis(jogRequest_.kind, jogRequest_.axis, axis);
            SafetyText text;
            text.format("jog stopped at %+.3f mm: %s: %s", 1e3 * p, axis.c_str(),
                        jogLimitReason_.c_str());
            setJogReason(text);
        }
        jogActive_ = false;
        supervisor_.setWinchJog(false);
        snapshot_.jog.active = false;
        ++snapshot_.jog.finished;
    }
}

bool Controller::cycleLegJog(double nowS) {
    if (!jogActive_ || movesWinches(jogRequest_.kind)) return false;
    jogProfile_.update(nowS);
    const double p = jogProfile_.positionM();
    Vec6 legs = jogStartLegsM_;
    if (jogRequest_.kind == JogKind::Leg) {
        legs[jogRequest_.axis] += p;
    } else {
        jogCommandedPose_ = jogStartPose_;
        jogCommandedPose_[jogRequest_.axis] += p;
        legs = inverseKinematics(stewart_, jogCommandedPose_);
    }
    streamLegs(legs, nowS);
    if (!jogProfile_.active()) {
        if (jogProfile_.atLimit()) {
            SafetyText axis;
            describeJogAxis(jogRequest_.kind, jogRequest_.axis, axis);
            SafetyText text;
            text.format("jog stopped at %+.3f mm: %s: %s", 1e3 * p, axis.c_str(),
                        jogLimitReason_.c_str());
            setJogReason(text);
        }
        jogActive_ = false;
        snapshot_.jog.active = false;
        ++snapshot_.jog.finished;
    }
    return true;
}

void Controller::fillJogReadout(double /*nowS*/) {
    JogStatus& s = snapshot_.jog;
    s.active = jogActive_;
    if (!s.haveReadout) return;
    s.travelM = jogProfile_.positionM();
    s.speedMPerS = jogActive_ ? jogProfile_.velocityMPerS() : 0.0;
    switch (s.kind) {
        case JogKind::Cable:
            s.cableLengthsAbsolute = cableReferenceKnown_;
            for (int i = 0; i < kCableCount; ++i) {
                const double zero = cableReferenceKnown_ ? cableZeroM_[i] : 0.0;
                s.commanded[i] =
                    zero + cableUnits_.metresFromPulses(static_cast<double>(issuedPulses_[i]));
                s.actual[i] = zero + cableUnits_.metresFromPulses(
                                         static_cast<double>(drivesFeedback_.encoderCounts[i]));
            }
            break;
        case JogKind::Leg:
            s.commanded = haveLegTargets_ ? lastLegTargetsM_ : measuredLegsM_;
            s.actual = measuredLegsM_;
            break;
        case JogKind::CabinCartesian: {
            s.commanded = jogCommandedPose_;
            CabinPrediction prediction;
            if (estimator_.predict(clock_.nowS(), prediction))
                s.actual = transformToPose(prediction.pose);
            break;
        }
        case JogKind::PlatformCartesian: {
            s.commanded = jogCommandedPose_;
            const StewartFkResult fk =
                forwardKinematics(stewart_, measuredLegsM_, jogCommandedPose_);
            if (fk.status == StewartFkResult::Status::Ok) s.actual = fk.pose;
            break;
        }
    }
}

}  // namespace m3
