#pragma once
// "Judge and wait" (DESIGN §3.7, the paper's Fig. 4): the micro side steps through the fine via
// points at the fixed fine period; at every synchronised point it judges whether the macro side
// is there too, and waits there if not. Allocation-free; update(input, output) once per control
// cycle, input validated first, a status code rather than an exception.
//
// Indexing. Coarse step k runs from N_k to N_{k+1} (k = 0 .. M-1) and holds the fine points
// k F .. (k+1) F - 1; the fine point (k+1) F is N_{k+1}: it closes step k and is where step k+1
// begins. (DESIGN §3.7 counts the step that ends at N_i as "step i"; the rule is the same.)
//
// The rule. The macro side reports two indices (MacroProgress):
//   plannedThroughIndex  the last coarse point whose plan (theta, cable lengths) is ready;
//                        plans are made in order, so every point up to it is planned;
//   arrivedIndex         the last coarse point the winches have reached within tolerance.
// At the synchronised point N_k (k < M) the micro side may enter step k, i.e. move on towards
// N_{k+1}, only when
//     plannedThroughIndex >= k + 1   (the macro side can command the move to N_{k+1})  and
//     arrivedIndex        >= k       (the cabin is at N_k, where the feed is).
// At N_M (the end) it finishes when arrivedIndex >= M. Until then it waits at N_k: the desired
// feed stays exactly at N_k (the compensation keeps running on the cabin's measured motion),
// and the wait is counted and timed. Consequently the micro side is never inside step k unless
// N_{k+1} was planned and the winches had reached N_k when it entered: it cannot run ahead.
//
// Time. Each update advances the feed's motion time by dtS and its fine progress along the plan's
// time law (nominal speed between a smooth start and stop, FeedTimeLaw), crossing as many
// synchronised points as the rule allows within the cycle (the inputs are the macro side's
// state at the end of the cycle). Time held at a synchronised point is wait time: the held part
// of the cycle in which the micro side arrives, every cycle in which the rule says no, and the
// whole cycle in which it first says yes (the macro side is known ready only at that cycle's
// end, so the feed moves on from the next cycle: it never leaves before the macro side was seen
// ready). A wait for a macro side that becomes ready at time T, entered at time t_a, therefore
// lasts T - t_a plus less than one control period.
// The first judgement happens at N_0; a start that has to wait for the first plans is counted
// like any other wait.
#include "core/trajectory/ViaPointPlan.hpp"

namespace m3 {

struct MacroProgress {
    double dtS = 0.0;              ///< time since the previous update (the control period)
    int plannedThroughIndex = -1;  ///< last coarse point whose plan is ready; -1: none
    int arrivedIndex = -1;         ///< last coarse point reached within tolerance; -1: none
};

enum class SyncStatus {
    Moving,        ///< stepping through fine points
    Waiting,       ///< held at a synchronised point for the macro side
    Finished,      ///< at N_M with the winches there
    InvalidInput,  ///< dtS not finite or negative; nothing changed
};
const char* toString(SyncStatus status);

enum class WaitCause {
    None,
    PlanNotReady,       ///< plannedThroughIndex < k + 1 (reported first when both hold)
    WinchesNotArrived,  ///< arrivedIndex < k
};
const char* toString(WaitCause cause);

struct SyncOutput {
    SyncStatus status = SyncStatus::Moving;
    int coarseIndex = 0;        ///< last synchronised point reached: fineIndex / finePerCoarse
    int fineIndex = 0;          ///< last fine via point reached (global index)
    double fineFraction = 0.0;  ///< progress from fineIndex towards fineIndex + 1, in [0, 1)
    double fineProgress = 0.0;  ///< fineIndex + fineFraction
    double pathFraction = 0.0;  ///< fineProgress / lastFineIndex, 0 .. 1
    FeedTarget desiredFeed;     ///< the plan's feed at fineProgress
    bool waiting = false;
    WaitCause waitCause = WaitCause::None;
    double currentWaitS = 0.0;  ///< duration of the wait in progress (0 when moving)
    int waitCount = 0;          ///< waits begun so far (the current one included)
    double totalWaitS = 0.0;
    double longestWaitS = 0.0;
    /// Set in the one update in which a wait ended, for the records: its point and duration.
    bool waitEnded = false;
    int endedWaitCoarseIndex = -1;
    double endedWaitS = 0.0;
    double elapsedS = 0.0;  ///< sum of dtS since the start
    double motionS = 0.0;   ///< time the feed has spent moving (elapsed less the waits)
    double feedRate = 0.0;  ///< the time law's speed now, a fraction of the nominal (0 .. 1)
};

class JudgeAndWait {
  public:
    /// Copies the plan (made once, before tracking).
    explicit JudgeAndWait(ViaPointPlan plan);

    /// Back to N_0, statistics cleared.
    void reset();

    SyncStatus update(const MacroProgress& input, SyncOutput& output);

    /// The rule: may the micro side, standing at N_k, enter step k? (k = M: may it finish?)
    static bool mayLeave(int coarseIndex, int stepCount, const MacroProgress& macro);
    static WaitCause causeAt(int coarseIndex, int stepCount, const MacroProgress& macro);

    const ViaPointPlan& plan() const { return plan_; }

    /// The feed's time law as it now stands: the plan's, and after a wait, or a cycle in which
    /// the clock was held (dtS 0: an operator hold, a tracker dropout), a new smooth start from
    /// where the feed stood (the stop is abrupt, the restart need not be). Motion time at fine
    /// progress (from the law's start on), its inverse, and whether step `step` runs at the nominal
    /// speed throughout.
    double motionTimeAt(double fineProgress) const;
    double progressAtMotionTime(double motionS) const;
    bool stepAtCruise(int step) const;

  private:
    bool atSynchronisedPoint() const {
        return state_.fraction == 0.0 && state_.fineIndex % plan_.finePerStep() == 0;
    }
    void beginOrContinueWait(int coarseIndex, WaitCause cause, double heldS);
    /// A new smooth start (and the plan's stop) from where the feed stands.
    void restartFromHere();
    void endWait();
    void fill(SyncStatus status, SyncOutput& output) const;

    struct State {
        int fineIndex = 0;
        double fraction = 0.0;
        bool finished = false;
        bool waiting = false;
        WaitCause cause = WaitCause::None;
        int waitCoarseIndex = -1;
        double currentWaitS = 0.0;
        int waitCount = 0;
        double totalWaitS = 0.0;
        double longestWaitS = 0.0;
        bool waitEnded = false;
        int endedWaitCoarseIndex = -1;
        double endedWaitS = 0.0;
        double elapsedS = 0.0;
        double motionS = 0.0;  ///< motion time at fineIndex + fraction
        // The time law in force: `law` from nominal time lawStartNominalS and motion time
        // lawStartMotionS on.
        FeedTimeLaw law;
        double lawStartNominalS = 0.0;
        double lawStartMotionS = 0.0;
        bool clockHeld = false;  ///< dtS was 0 while the feed was moving
    };

    ViaPointPlan plan_;
    State state_;
};

}  // namespace m3
