#pragma once
// The whole stack on the simulated world, headless: the plant and its simulated devices, the
// embedded controller, the run record, and the scenarios of issue 4 (the paper's arc and
// line, station keeping). Used by `m3ctl simulate`, the scenario tests and, later, the console.
// This is where concrete drivers are wired to the core (app/ only).
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "app/session/ErrorWindow.hpp"
#include "core/config/Config.hpp"
#include "core/records/RunRecorder.hpp"
#include "core/runtime/Clock.hpp"
#include "core/runtime/Controller.hpp"
#include "core/runtime/PlatformCalibrationRun.hpp"
#include "drivers/sim/SimSettings.hpp"
#include "drivers/sim/SimWorld.hpp"
#include "drivers/sim/plant/Plant.hpp"

namespace m3::app {

/// Observations: the world powers up with the feed at the zenith and no path is loaded; an
/// ObservationSession gives the controller its paths.
enum class Scenario { PaperArc, PaperLine, Hold, Observations };
const char* toString(Scenario scenario);
/// "paper-arc", "paper-line", "hold"; false for anything else.
bool parseScenario(const std::string& name, Scenario& out);

struct ScenarioOptions {
    Scenario scenario = Scenario::PaperArc;
    bool hasWind = false;  ///< override the scenario's wind speed
    double windMPerS = 0.0;
    std::uint64_t seed = 1;  ///< the plant's differences and the devices' noise
    bool preadjust = true;
    double plannerDelayMinS = 0.0;
    double plannerDelayMaxS = 0.0;
    double holdDurationS = 120.0;
    /// The feed's smooth start and stop (ViaPointConfig::rampS); 0: the paper's abrupt start.
    double rampS = ViaPointConfig{}.rampS;
    /// Where run.sqlite goes; empty: no record.
    std::string recordPath;
    /// Rows per second kept of the record's full-rate streams (RunRecorderOptions::
    /// recordRateHz); 0: every cycle.
    double recordRateHz = 0.0;
    /// Set (to the signal's number) by a signal handler: run() looks at it between phases and
    /// every cycle, and stops the machine as the operator's e-stop does. Null: never.
    const std::atomic<int>* stopSignal = nullptr;
    double maxSimTimeS = 0.0;  ///< 0: the path's nominal duration plus margin
    /// From the start command on, pace the world to the wall clock and measure the loop.
    bool realTime = false;
    /// Beyond the paper: close a slow loop from the tracker onto the cable lengths.
    bool outerLoop = false;
    /// A machine held (a tracker condition, an operator hold) this long ends a headless run:
    /// nobody is there to resume it.
    double heldRunEndS = 5.0;
};

/// The control loop's own timing in real-time mode (wall clock); its figures mean nothing
/// when cycles is 0.
struct LoopTiming {
    int cycles = 0;
    double periodMsMedian = 0.0;
    double jitterMsP99 = 0.0;  ///< |period - nominal| at the 99th percentile
    double jitterMsMax = 0.0;
    int overruns = 0;  ///< cycles that started later than one and a half periods
};

/// Time series kept for the plots (decimated to about 10 Hz).
struct RunSeries {
    std::vector<double> timeS;
    std::vector<std::array<double, kCableCount>> unstretchedLengthsM;
    std::vector<double> thetaDeg;
    std::vector<std::array<double, 3>> cabinErrorMm;
    std::vector<std::array<double, 3>> feedErrorMm;
};

struct RunSummary {
    std::string scenario;
    bool outerLoop = false;
    double rampS = 0.0;      ///< the smooth start and stop the run used
    bool completed = false;  ///< the path's end was reached
    std::string finalState;
    /// Why the run ended short of the path's end: "stopped by SIGTERM" (stopSignal), the
    /// supervisor's stop reason (a fault, a hold nobody resumed), the time limit; "" when
    /// completed.
    std::string stopReason;
    int stopSignal = 0;               ///< the signal that stopped the run (0: none)
    std::vector<std::string> alarms;  ///< every alarm's text, in order
    /// Cycles the error figures are taken over (tracking); 0: the figures mean nothing.
    std::int64_t samples = 0;
    /// The windows (WindowSpan: count, first and last controller time). Tracking: the
    /// supervisor tracking (and the statistics gate open); preadjusting: the preadjustment;
    /// started: from the first cycle that preadjusted, tracked or held on (preadjusting,
    /// tracking, holding); first20s: the started cycles within 20 s of the start; the
    /// tracking ones within it and after it.
    WindowFigures tracking;
    WindowFigures preadjusting;
    WindowSpan started, first20s, trackingFirst20s, trackingAfter20s;
    /// The control period the cabin vibration's spectrum is sampled at.
    double sampleRateHz = 0.0;
    std::array<AxisStats, 3> cabinErrorMm{};
    std::array<AxisStats, 3> feedErrorMm{};
    AxisStats feedOrientationErrorArcmin;
    double cabinReductionPercent = 0.0;  ///< 1 - feed peak / cabin peak, worse of X and Y
    int plans = 0;  ///< coarse plans received (the planner figures mean nothing without)
    int waitCount = 0;
    double waitTotalS = 0.0;
    double plannerMsMedian = 0.0, plannerMsP99 = 0.0, plannerMsMax = 0.0;
    double loopUsMedian = 0.0, loopUsP99 = 0.0, loopUsMax = 0.0;
    double simTimeS = 0.0;
    double wallS = 0.0;
    double maxFeedStepMm = 0.0;  ///< largest jump of the desired feed between cycles
    /// Peak-to-peak of the cabin error (worst axis) in the first 20 s after start.
    double cabinPeakToPeakFirst20sMm = 0.0;
    /// Peak feed error (worst axis) in the first 20 s after start, and after it.
    double feedPeakInitialMm = 0.0;
    double feedPeakSteadyMm = 0.0;
    /// The tracker's cabin against the encoder-predicted one while moving (preadjusting,
    /// tracking, holding): the largest deviation, and its largest change within the window.
    double trackerDeviationMaxMm = 0.0;
    double trackerDeviationChangeMaxMm = 0.0;
    Vec6 preadjustFrom = Vec6::Zero();
    Vec6 preadjustTo = Vec6::Zero();
    RunSeries series;
    LoopTiming loopTiming;  ///< filled in real-time mode
};

class SimSession {
  public:
    SimSession(const Config& config, const sim::SimSettings& settings,
               const ScenarioOptions& options);
    ~SimSession();

    /// Bring-up, path, preadjustment, tracking, to the end (or a fault, or the time limit).
    RunSummary run();

    // Finer control for tests and the console.
    /// Reset, enable, home, wait for homing; false with the reason on failure.
    bool bringUp(std::string& reason);
    /// The platform's kinematic calibration (core/runtime/PlatformCalibrationRun) on this
    /// world, with the commissioning target on the feed platform; after bringUp, in Homed.
    PlatformCalibrationReport calibratePlatform(const PlatformCalibrationOptions& options);
    /// Builds the scenario's path from where the machine stands and loads it; waits until the
    /// controller is Ready and the platform at home.
    bool loadScenarioPath(std::string& reason);
    /// Advances the world and the controller by `durationS` of simulated time.
    void advance(double durationS);
    /// One control period of the world alone (the caller runs the controller's cycle).
    void advanceWorldOnePeriod();

    Controller& controller() { return *controller_; }
    sim::SimWorld& world() { return *world_; }
    sim::Plant& plant() { return *plant_; }
    const Config& config() const { return config_; }
    double timeS() const { return clock_.nowS(); }
    /// Alarms raised so far (texts).
    const std::vector<std::string>& alarms() const { return alarms_; }
    /// The plant's true feed position minus the controller's desired feed now (m, global).
    Vec3 trueFeedErrorM() const;
    /// The plant's true feed position (m, global).
    Vec3 trueFeedPositionM() const;
    /// The statistics of the summary (errors, peaks) take only the cycles in which this is
    /// true (and the controller tracks); default true. An observation counts its spans only.
    void setStatisticsGate(bool open) { statisticsGate_ = open; }
    /// The summary of what has run so far.
    RunSummary summary(double wallS) { return summarise(wallS); }
    /// Writes an event to the record (no record: nothing).
    void recordEvent(const char* name, const std::string& text);
    /// One control cycle (world and controller).
    void cycle() { cycleOnce(); }
    double controlPeriodS() const { return controlPeriodS_; }

  private:
    void cycleOnce();
    /// Runs the world until the legs have been commanded to the home pose in `state` for
    /// settleS (false after a minute).
    bool settleAtHome(SupervisorState state, double settleS);
    void collect();
    /// The feed frame of the plant's truth (global).
    Transform trueFeed(const sim::PlantSnapshot& truth) const;
    RunSummary summarise(double wallS);
    std::shared_ptr<const FeedPath> scenarioPath() const;

    Config config_;
    sim::SimSettings settings_;
    ScenarioOptions options_;
    VirtualClock clock_;
    std::unique_ptr<sim::Plant> plant_;
    std::unique_ptr<sim::SimWorld> world_;
    std::unique_ptr<Controller> controller_;
    std::unique_ptr<records::RunRecorder> recorder_;
    std::shared_ptr<const FeedPath> path_;
    double controlPeriodS_ = 1.0 / 330.0;
    std::array<double, kCableCount> startLengthsM_{};
    Vec6 startCabinPose_ = Vec6::Zero();

    // Accumulated statistics.
    std::vector<std::string> alarms_;
    std::uint64_t lastAlarmSequence_ = 0;
    double startS_ = -1.0;
    ErrorWindow tracking_{true};
    ErrorWindow preadjusting_;
    WindowSpan started_, first20s_, trackingFirst20s_, trackingAfter20s_;
    bool haveMeasuredCabin_ = false;
    Transform measuredCabin_ = Transform::Identity();  ///< the newest locked tracker sample
    std::array<double, 3> cabinMin20_{}, cabinMax20_{};
    bool have20_ = false;
    double feedPeakInitial_ = 0.0, feedPeakSteady_ = 0.0;
    double trackerDeviationMax_ = 0.0, trackerDeviationChangeMax_ = 0.0;
    std::vector<double> loopUs_;
    std::vector<double> planMs_;
    std::vector<double> wallPeriodsS_;
    std::chrono::steady_clock::time_point lastWallStart_{};
    bool timingLoop_ = false;
    std::chrono::steady_clock::time_point realTimeEpoch_{};
    double realTimeEpochSimS_ = 0.0;
    int overruns_ = 0;
    bool havePreviousFeed_ = false;
    Vec3 previousFeed_ = Vec3::Zero();
    double maxFeedStepM_ = 0.0;
    double nextSeriesS_ = 0.0;
    RunSeries series_;
    SyncOutput lastSync_;
    SupervisorState lastState_ = SupervisorState::EStop;
    int lastRecordedPlan_ = -1;
    bool statisticsGate_ = true;
};

}  // namespace m3::app
