#pragma once
// The embedded controller (issue 4, DESIGN §3.6-3.9): one control cycle per tracker sample.
//
//   tracker sample -> cabin estimator (predicts over the latency, rejects outliers)
//   plans from the macro worker (theta, cable lengths per coarse via point)
//   judge and wait -> desired feed (position, axis) at this instant
//   feed frame (eq. 3-4 as DESIGN 3.5 reads it) -> platform pose in the local frame
//   (preadjustment offset while preadjusting) -> Stewart IK -> supervisor gate -> legs
//   winches: when the feed leaves synchronised point N_k, the pulses that take every cable
//   from N_k's to N_{k+1}'s unstretched length, spread over the step's duration (in the smooth
//   start and stop, the step is ordered in parts, each at the feed's speed there)
//   supervisor: operator commands, limits, alarms; nothing reaches an actuator past its gates
//
// The macro stage is open loop, as in the paper: the winches follow the planned lengths.
//
// cycle() neither allocates nor blocks (the planner runs on its own thread; results arrive
// through a lock-free queue). start() allocates (it builds the plan and the worker).
#include <array>
#include <cstdint>
#include <memory>

#include "core/config/Config.hpp"
#include "core/devices/CableDrives.hpp"
#include "core/devices/DeviceUnits.hpp"
#include "core/devices/PoseTracker.hpp"
#include "core/devices/StewartController.hpp"
#include "core/preadjust/PreadjustProfile.hpp"
#include "core/runtime/CabinEstimator.hpp"
#include "core/runtime/Clock.hpp"
#include "core/runtime/DeviationFilter.hpp"
#include "core/runtime/DeviceMonitor.hpp"
#include "core/runtime/JogLimits.hpp"
#include "core/runtime/JogProfile.hpp"
#include "core/runtime/JogRequest.hpp"
#include "core/runtime/JogStatus.hpp"
#include "core/runtime/JudgeAndWait.hpp"
#include "core/runtime/MacroPlanWorker.hpp"
#include "core/runtime/PositioningMove.hpp"
#include "core/runtime/Supervisor.hpp"
#include "core/runtime/TrackerConsistency.hpp"
#include "core/stewart/StewartGeometry.hpp"
#include "core/trajectory/ViaPointPlan.hpp"

namespace m3 {

struct ControllerOptions {
    ViaPointConfig via;
    MacroPlanWorkerConfig planner;
    bool preadjust = true;                  ///< eqs. 6-10 before tracking (off: the fastest move)
    double preadjustDurationS = 10.0;       ///< t_f
    double lambdaTranslation = 0.5;         ///< lambda1
    double lambdaRotation = 0.5;            ///< lambda2
    double winchArrivalToleranceM = 0.002;  ///< "arrived at N_k" per cable
    /// Beyond the paper (DESIGN 3.10): a slow outer loop that corrects the cable lengths from
    /// the tracker's cabin pose. Off by default, as in the paper's open-loop macro stage.
    bool outerLoop = false;
    double outerLoopGainPerS = 0.05;  ///< fraction of the deviation removed per second
    /// Fastest correction of any cable: slow enough for the deviation low-pass to follow.
    double outerLoopMaxRateMPerS = 0.0005;
    /// Motion time between winch orders in the feed's start and stop ramps (one order per
    /// coarse step at cruise).
    double winchOrderPeriodInRampsS = 0.02;
    /// A winch order goes out this long (motion time) before the feed reaches its start, and at
    /// least two and a half control periods, so the card never runs dry between orders.
    double winchOrderLeadS = 0.01;
    /// After the path's end, keep the platform where the path left it rather than moving it
    /// back to the home pose: paths that follow one another (an observation's segments) then
    /// start where the last one stopped, and the next preadjustment has almost nothing to do.
    bool holdPlatformAfterPath = false;
};

/// What the console, the records and the scenario tests see of one cycle.
struct ControllerSnapshot {
    double timeS = 0.0;
    SupervisorState state = SupervisorState::EStop;
    SyncOutput sync;
    bool haveCabin = false;
    Transform cabinEstimate = Transform::Identity();  ///< predicted cabin frame (global)
    Vec6 cabinTarget = Vec6::Zero();                  ///< planned cabin pose at the feed's progress
    FeedTarget desiredFeed;
    Mat3 desiredFeedRotation = Mat3::Identity();
    Vec6 platformPose = Vec6::Zero();  ///< commanded, local frame
    Vec6 legTargetsM = Vec6::Zero();
    bool legsCommanded = false;
    devices::PulseCommand winchOrder;  ///< the order sent to the winches this cycle
    bool winchesCommanded = false;
    int plannedThroughIndex = -1;
    int arrivedIndex = -1;
    int commandedCoarseIndex = 0;
    /// Wall time of this cycle's computation (on a simulated clock, less the deliberate wait
    /// for planning that is due in simulated time: see cycle()).
    double loopUs = 0.0;
    SafetyText lastRefusal;  ///< the newest refusal (command, gate), for the console
    /// The tracker's cabin against the encoder-predicted one (TrackerConsistency): its size
    /// and its largest change within the window (0 while no window is full).
    double trackerDeviationM = 0.0;
    double trackerDeviationChangeM = 0.0;
    /// The newest tracker sample as received (no prediction; the paper's "measured cabin") and
    /// the legs' lengths from their encoders: what the paper's own feed measure combines.
    bool haveTrackerSample = false;
    devices::PoseSample trackerSample;
    Vec6 measuredLegsM = Vec6::Zero();
    std::uint64_t latestAlarmSequence = 0;
    bool pathFinished = false;
    JogStatus jog;  ///< commissioning jogs (ControllerJog.cpp)
};

class Controller {
  public:
    /// The devices and the clock must outlive the controller.
    Controller(const Config& config, devices::CableDrives& drives, devices::StewartController& legs,
               devices::PoseTracker& tracker, Clock& clock);
    ~Controller();
    Controller(const Controller&) = delete;
    Controller& operator=(const Controller&) = delete;

    /// Configure and activate the devices (Unconfigured -> Active). Refusal carries the reason.
    devices::Result activateDevices();

    /// Operator commands (enable, home, start, hold, resume, abort, e-stop, reset) through the
    /// supervisor; home also homes the devices, start begins the preadjustment.
    CommandResult command(OperatorCommand command);

    /// Loads a path (Homed or Ready): builds the via points, starts the planner worker and
    /// records the cable lengths the winch encoders' zero stands for (the lengths of N_0 as
    /// planned, where the winches were homed). Refused with the reason otherwise.
    CommandResult loadPath(std::shared_ptr<const FeedPath> path, const ControllerOptions& options);

    /// One control cycle at clock time now.
    void cycle();

    /// Commissioning jogs (ControllerJog.cpp), only in Homed: validates the request, checks its
    /// soft limits (planner and statics for cables and the cabin: this call may take
    /// milliseconds; call it between cycles) and starts it; the cycles then move it. Refused
    /// with the reason (also in snapshot().jog.reason). The same continuous request again
    /// (same kind, axis, direction) renews the running jog and sets its speed (the jog-speed
    /// control while held; key auto-repeat is a renewal); another is refused until that one
    /// stops.
    CommandResult jog(const JogRequest& request);
    /// Keeps a continuous jog alive for another jog.deadman_s; false when none runs.
    bool jogRenew();
    /// Ramps the running jog down to rest (released, focus lost) with `reason`.
    void stopJog(const char* reason);

    const ControllerSnapshot& snapshot() const { return snapshot_; }
    /// The plan of coarse point `index` if received and still held (the newest 64).
    const CoarsePlan* planAt(int index) const;
    /// The cabin pose the estimator gives for now (false before the first tracker sample).
    bool measuredCabin(Transform& out) const;
    const Supervisor& supervisor() const { return supervisor_; }
    /// The positioning move to the home pose (after homing, in Homed and Ready) still runs:
    /// jogs are refused until it ends.
    bool movingToHome() const { return positioning_.active(); }
    const ViaPointPlan* plan() const { return plan_.get(); }
    const StewartGeometry& stewart() const { return stewart_; }
    /// Pose of the platform at home in the local frame (the paper's L X0 read as DESIGN 3.4).
    const Vec6& homePose() const { return config_.stewart.homePose; }
    /// L X0 and L X1 of the last preadjustment, and its parameters.
    const PreadjustProfile& preadjustProfile() const { return preadjust_; }
    const Vec6& preadjustFrom() const { return preadjustFrom_; }
    const Vec6& preadjustTo() const { return preadjustTo_; }

  private:
    void readDevices(double nowS);
    /// The tracker's health, its agreement with the encoder-predicted cabin (`measured`: the
    /// estimator's cabin now, nullptr before the first sample), and the winches' arrival at
    /// the synchronised point the feed waits at, as safety inputs.
    void superviseTracker(double nowS, const TrackerHealth& health, const Transform* measured,
                          SafetyInputs& in);
    void superviseArrival(SafetyInputs& in);
    /// The winches stop where they are (the card discards what is pending).
    void stopWinches();
    /// The legs' amplifiers off, brakes on.
    void disableLegs();
    void takePlans();
    void updateArrival();
    /// Winch orders the feed's progress has made due (see commandWinchPart).
    void commandDueWinchOrders(double nowS, double cyclePeriodS);
    /// The pulses a stop discarded, ordered again in slices along the feed's law, to be wound
    /// by the end of the last part ordered.
    void commandOwedPulses(double progress, double nowMotionS, double dueMotionS, double nowS);
    /// One order for the stretch [fineFrom, fineTo] of step `step` (N_step -> N_step+1).
    /// False (nothing sent, nothing counted) when refused.
    bool commandWinchPart(int step, double fineFrom, double fineTo, bool firstPart,
                          double nowMotionS, double nowS);
    /// Sends `pulses` (exactly `idealPulses` before rounding) for a stretch that begins aheadS
    /// of motion from now and lasts spanS, through the supervisor's gate; on success counts
    /// them as issued. Shared by the parts and the owed slices.
    bool sendWinchOrder(const std::array<std::int64_t, kCableCount>& pulses,
                        const std::array<double, kCableCount>& idealPulses, double aheadS,
                        double spanS, double nowS);
    /// Where the next order of step `step`, from `fromProgress` on, ends: the step's end at
    /// cruise (one order per step, the paper's); in a ramp, about winchOrderPeriodInRampsS of
    /// motion on, so that the winches' speed follows the feed's S-curve closely rather than in
    /// 1 s stairs (each stair a velocity step that kicks the cabin's modes).
    double nextPartEnd(int step, double fromProgress) const;
    static constexpr int kMaxPartsPerStep = 1000;
    static constexpr int kMaxWinchOrdersPerCycle = 4;
    bool computePlatformPose(const FeedTarget& feed, Vec6& poseLocal);
    /// The cabin pose the compensation uses: the planned pose plus the measured deviation
    /// from it, low-passed (second order, critically damped).
    Transform compensatedCabin(const Transform& estimate, double dtS);
    void streamLegs(const Vec6& lengthsM, double nowS);
    void holdLegs(double nowS);
    void beginPreadjust(double nowS);
    /// The planned cabin pose at the feed's progress: where the cabin should be now.
    Vec6 interpolatedCabinTarget() const;
    void refuse(const SafetyText& reason);

    // Jogs (ControllerJog.cpp).
    /// Supervises the running jog after the supervisor's check: a state change cancels it at
    /// once, a new alarm or the deadman ramps it down.
    void superviseJog(double nowS, SupervisorState before, const SafetyVerdict& verdict);
    /// Leg and platform jogs: streams this cycle's legs; false when no leg jog runs.
    bool cycleLegJog(double nowS);
    /// Cable and cabin jogs: orders this cycle's pulses.
    void cycleCableJog(double nowS, double cyclePeriodS);
    void fillJogReadout(double nowS);
    void endJog(const char* pattern, const char* detail, bool immediate);
    void setJogReason(const SafetyText& reason);
    CommandResult refuseJog(const SafetyText& reason);
    /// Absolute unstretched lengths the winch encoders' zero stands for (established once
    /// after homing, from the statics at the tracker's cabin); false with the reason.
    bool ensureCableReference(SafetyText& reason);

    Config config_;
    devices::CableDrives& drives_;
    devices::StewartController& legs_;
    devices::PoseTracker& tracker_;
    Clock& clock_;
    StewartGeometry stewart_;
    Vec6 homeLegsM_ = Vec6::Zero();  ///< leg lengths at the home pose
    Transform baseInCabin_ = Transform::Identity();
    devices::CableUnits cableUnits_;
    devices::LegUnits legUnits_;
    Supervisor supervisor_;
    CabinEstimator estimator_;
    DeviceMonitor monitor_;
    TrackerConsistency consistency_;
    ControllerOptions options_;

    std::unique_ptr<ViaPointPlan> plan_;
    std::unique_ptr<JudgeAndWait> sync_;
    std::unique_ptr<MacroPlanWorker> worker_;
    std::array<CoarsePlan, MacroPlanWorker::kQueueCapacity> plans_{};  ///< by index % capacity
    int plannedThrough_ = -1;

    // Winches: pulses issued per cable since homing, and the totals at each commanded point.
    std::array<devices::PulseQuantiser, kCableCount> quantisers_;
    std::array<std::array<std::int64_t, kCableCount>, MacroPlanWorker::kQueueCapacity>
        targetPulses_{};              ///< by coarse index % capacity
    int commandedCoarse_ = 0;         ///< the last point every part of whose step was ordered
    double orderedToProgress_ = 0.0;  ///< fine progress up to which lengths have been ordered
    std::array<std::int64_t, kCableCount> issuedPulses_{};  ///< ordered since homing
    std::array<std::int64_t, kCableCount> owedPulses_{};    ///< discarded by a stop, unsent
    // The stretch along which the owed pulses go out again (see commandOwedPulses).
    bool owedStretchActive_ = false;
    double owedFromProgress_ = 0.0;
    double owedToProgress_ = 0.0;
    double owedSliceStart_ = 0.0;
    std::array<std::int64_t, kCableCount> owedTotal_{};
    std::array<std::int64_t, kCableCount> owedSent_{};
    std::array<double, kCableCount> outerCorrectionM_{};  ///< applied so far, per cable
    std::array<double, kCableCount> stepCorrectionM_{};   ///< of the step being ordered
    /// Signed pulse rate each channel's last order was scheduled at (0 after a stop).
    std::array<double, kCableCount> partRatePulsesPerS_{};
    int arrivedIndex_ = -1;
    /// Farthest any winch is from the point the feed waits for (m), and which (0-based).
    double arrivalGapM_ = 0.0;
    int arrivalGapWinch_ = 0;
    /// Pulses ordered per channel since the cable drives were last read (DeviceMonitor).
    std::array<std::int64_t, kCableCount> orderedSinceRead_{};
    bool legsCommandedLastCycle_ = false;
    /// A point of the loaded path the planner found infeasible: the feed would wait there for
    /// ever, so it is a fault with the planner's reason until another path is loaded.
    bool planFailed_ = false;
    SafetyText planFailure_;

    // Latest device data (the last that passed the monitor's checks).
    devices::PoseSample trackerSample_;
    std::uint64_t lastTrackerSequence_ = 0;
    bool haveTrackerSample_ = false;
    devices::CableDrivesFeedback drivesFeedback_;
    devices::StewartFeedback legsFeedback_;
    devices::HomingState previousHoming_ = devices::HomingState::NotHomed;
    Vec6 measuredLegsM_ = Vec6::Zero();
    Vec6 previousLegsM_ = Vec6::Zero();
    Vec6 legSpeedsMPerS_ = Vec6::Zero();
    Vec6 lastLegTargetsM_ = Vec6::Zero();
    Vec6 lastLegSpeedsMPerS_ = Vec6::Zero();
    bool haveLegTargets_ = false;

    // Preadjustment.
    PreadjustProfile preadjust_;
    Vec6 preadjustFrom_ = Vec6::Zero();
    Vec6 preadjustTo_ = Vec6::Zero();
    double preadjustStartS_ = 0.0;
    bool preadjusting_ = false;

    // The compensation's low-pass on the cabin's deviation from its plan.
    DeviationFilter deviation_;

    // Jogs.
    JogLimits jogLimits_;
    JogProfile jogProfile_;
    JogRequest jogRequest_;
    bool jogActive_ = false;
    double jogRenewS_ = 0.0;
    std::uint64_t jogAlarmSequence_ = 0;
    Vec6 jogStartLegsM_ = Vec6::Zero();
    Vec6 jogStartPose_ = Vec6::Zero();  ///< platform (local) or cabin (global, the model's)
    std::array<std::int64_t, kCableCount> jogOrderedPulses_{};  ///< by this jog
    double jogOrderedToS_ = 0.0;
    double jogLeadS_ = 0.0;
    SafetyText jogLimitReason_;                  ///< what ends a continuous jog's range
    Vec6 jogCommandedPose_ = Vec6::Zero();       ///< cabin or platform, this cycle
    std::vector<JogCabinPoint> jogCabinPoints_;  ///< reserved at construction
    bool legsJogged_ = false;  ///< the legs stay where jogged (no move home) until homing
    bool cableJogOrdered_ = false;
    bool cableReferenceKnown_ = false;
    CableLengths cableZeroM_{};  ///< absolute unstretched lengths at encoder count 0
    std::array<std::int64_t, kCableCount> jogStartEncoder_{};

    PositioningMove positioning_;  ///< to the home pose, in Homed and Ready
    bool homingRequested_ = false;
    double lastCycleS_ = 0.0;
    bool firstCycle_ = true;
    ControllerSnapshot snapshot_;
};

}  // namespace m3
