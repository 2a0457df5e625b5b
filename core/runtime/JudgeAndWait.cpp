#include "core/runtime/JudgeAndWait.hpp"

#include <algorithm>
#include <cmath>

namespace m3 {

const char* toString(SyncStatus status) {
    switch (status) {
        case SyncStatus::Moving:
            return "moving";
        case SyncStatus::Waiting:
            return "waiting";
        case SyncStatus::Finished:
            return "finished";
        case SyncStatus::InvalidInput:
            return "invalid input";
    }
    return "?";
}

const char* toString(WaitCause cause) {
    switch (cause) {
        case WaitCause::None:
            return "none";
        case WaitCause::PlanNotReady:
            return "plan of the next synchronised point not ready";
        case WaitCause::WinchesNotArrived:
            return "winches not yet at the synchronised point";
    }
    return "?";
}

JudgeAndWait::JudgeAndWait(ViaPointPlan plan) : plan_(std::move(plan)) {
    state_.law = plan_.timeLaw();
}

void JudgeAndWait::reset() {
    state_ = State{};
    state_.law = plan_.timeLaw();
}

void JudgeAndWait::restartFromHere() {
    state_.lawStartNominalS = plan_.nominalTimeAt(state_.fineIndex + state_.fraction);
    state_.lawStartMotionS = state_.motionS;
    state_.law =
        FeedTimeLaw(plan_.nominalDurationS() - state_.lawStartNominalS, plan_.timeLaw().rampS());
}

double JudgeAndWait::motionTimeAt(double fineProgress) const {
    const double nominalS = plan_.nominalTimeAt(fineProgress) - state_.lawStartNominalS;
    // Before the law's start (behind the feed): at the speed it left there, nominal.
    if (nominalS < 0.0) return state_.lawStartMotionS + nominalS;
    return state_.lawStartMotionS + state_.law.motionAt(nominalS);
}

double JudgeAndWait::progressAtMotionTime(double motionS) const {
    const double sinceS = motionS - state_.lawStartMotionS;
    const double nominalS = sinceS < 0.0 ? sinceS : state_.law.nominalAt(sinceS);
    return plan_.progressAtNominalTime(state_.lawStartNominalS + nominalS);
}

bool JudgeAndWait::stepAtCruise(int step) const {
    const int k = std::clamp(step, 0, plan_.stepCount() - 1);
    return state_.law.atCruise(
        motionTimeAt(plan_.fineIndexOfCoarse(k)) - state_.lawStartMotionS,
        motionTimeAt(plan_.fineIndexOfCoarse(k + 1)) - state_.lawStartMotionS);
}

WaitCause JudgeAndWait::causeAt(int coarseIndex, int stepCount, const MacroProgress& macro) {
    if (coarseIndex < stepCount && macro.plannedThroughIndex < coarseIndex + 1)
        return WaitCause::PlanNotReady;
    if (macro.arrivedIndex < coarseIndex) return WaitCause::WinchesNotArrived;
    return WaitCause::None;
}

bool JudgeAndWait::mayLeave(int coarseIndex, int stepCount, const MacroProgress& macro) {
    return causeAt(coarseIndex, stepCount, macro) == WaitCause::None;
}

void JudgeAndWait::beginOrContinueWait(int coarseIndex, WaitCause cause, double heldS) {
    if (!state_.waiting) {
        state_.waiting = true;
        ++state_.waitCount;
        state_.waitCoarseIndex = coarseIndex;
        state_.currentWaitS = 0.0;
    }
    state_.cause = cause;
    state_.currentWaitS += heldS;
    state_.totalWaitS += heldS;
    state_.longestWaitS = std::max(state_.longestWaitS, state_.currentWaitS);
}

void JudgeAndWait::endWait() {
    if (!state_.waiting) return;
    state_.waitEnded = true;
    state_.endedWaitCoarseIndex = state_.waitCoarseIndex;
    state_.endedWaitS = state_.currentWaitS;
    state_.waiting = false;
    state_.cause = WaitCause::None;
    state_.waitCoarseIndex = -1;
    state_.currentWaitS = 0.0;
}

SyncStatus JudgeAndWait::update(const MacroProgress& input, SyncOutput& output) {
    if (!std::isfinite(input.dtS) || input.dtS < 0.0) {
        fill(SyncStatus::InvalidInput, output);
        return SyncStatus::InvalidInput;
    }
    state_.waitEnded = false;
    state_.elapsedS += input.dtS;
    if (input.dtS == 0.0) {
        // The feed's clock is held (an operator hold, a tracker dropout): wherever it stands,
        // it will set off again on a smooth start.
        state_.clockHeld = !state_.finished && !state_.waiting;
    } else if (state_.clockHeld) {
        state_.clockHeld = false;
        restartFromHere();
    }
    const int perStep = plan_.finePerStep();
    const int steps = plan_.stepCount();
    const int last = plan_.lastFineIndex();

    double remainingS = input.dtS;  // motion time this cycle may still cover
    bool held = false;
    while (!state_.finished) {
        if (atSynchronisedPoint()) {
            const int k = state_.fineIndex / perStep;
            const WaitCause cause = causeAt(k, steps, input);
            if (cause != WaitCause::None) {
                beginOrContinueWait(k, cause, remainingS);
                held = true;
                break;
            }
            if (state_.waiting) {
                // Released in this cycle: the macro side was seen ready at the cycle's end, so
                // the whole cycle was held and the feed moves on from the next one.
                beginOrContinueWait(k, state_.cause, remainingS);
                endWait();
                state_.finished = k == steps;
                // The feed stood still: it sets off again on a smooth start from here.
                if (!state_.finished && k > 0) restartFromHere();
                break;
            }
            if (k == steps) {
                state_.finished = true;
                break;
            }
        }
        if (!(remainingS > 0.0)) break;
        const int nextSync = std::min((state_.fineIndex / perStep + 1) * perStep, last);
        const double syncMotionS = motionTimeAt(nextSync);
        const double toNextSyncS = syncMotionS - state_.motionS;
        if (remainingS < toNextSyncS) {
            state_.motionS += remainingS;
            const double progress = progressAtMotionTime(state_.motionS);
            const double whole = std::floor(progress);
            state_.fineIndex = std::max(state_.fineIndex, static_cast<int>(whole));
            state_.fraction = std::max(0.0, progress - state_.fineIndex);
            if (state_.fraction >= 1.0 || state_.fineIndex >= nextSync) {
                // Roundoff at the edge: land on the point.
                state_.fineIndex = nextSync;
                state_.fraction = 0.0;
                state_.motionS = syncMotionS;
            }
            break;
        }
        state_.fineIndex = nextSync;
        state_.fraction = 0.0;
        state_.motionS = syncMotionS;
        remainingS -= std::max(0.0, toNextSyncS);
    }
    fill(state_.finished ? SyncStatus::Finished : (held ? SyncStatus::Waiting : SyncStatus::Moving),
         output);
    return output.status;
}

void JudgeAndWait::fill(SyncStatus status, SyncOutput& output) const {
    const int last = plan_.lastFineIndex();
    output.status = status;
    output.fineIndex = state_.fineIndex;
    output.fineFraction = state_.fraction;
    output.fineProgress = state_.fineIndex + state_.fraction;
    output.coarseIndex = state_.fineIndex / plan_.finePerStep();
    output.pathFraction = last > 0 ? output.fineProgress / last : 1.0;
    output.desiredFeed = plan_.desiredFeedAt(output.fineProgress);
    output.waiting = state_.waiting;
    output.waitCause = state_.cause;
    output.currentWaitS = state_.currentWaitS;
    output.waitCount = state_.waitCount;
    output.totalWaitS = state_.totalWaitS;
    output.longestWaitS = state_.longestWaitS;
    output.waitEnded = state_.waitEnded;
    output.endedWaitCoarseIndex = state_.endedWaitCoarseIndex;
    output.endedWaitS = state_.endedWaitS;
    output.elapsedS = state_.elapsedS;
    output.motionS = state_.motionS;
    output.feedRate = state_.finished || state_.waiting
                          ? 0.0
                          : state_.law.rateAt(state_.motionS - state_.lawStartMotionS);
}

}  // namespace m3
