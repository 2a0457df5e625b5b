// The fault matrix (issue 8): every simulated device in every fault mode, permanent and
// transient, injected while the machine tracks the paper's line (30 s into tracking, the feed
// at 5 mm/s; not in `hold`, where nothing moves and cable and leg faults hide). For each case:
// the expected outcome (a controlled stop naming the device and the channel, or a fault the
// machine rides through), the detection time (fault to the first alarm after it), and the
// largest true feed error from the fault to the machine standing still (3 s after the stop),
// each against a stated bound. Only alarms raised after the fault count. One line per case
// goes to stdout (the table of the closing note).
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <string>

#include "core/devices/DeviceUnits.hpp"
#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

enum class Outcome { Stop, Hold, RideThrough };

const char* toString(Outcome o) {
    switch (o) {
        case Outcome::Stop:
            return "fault stop";
        case Outcome::Hold:
            return "hold";
        case Outcome::RideThrough:
            return "ridden through";
    }
    return "?";
}

// Units for the faults' parameters (encoder counts per millimetre).
const Config& fieldModel() {
    static const Config config = loadConfig(test::defaultConfigPath());
    return config;
}
double winchCountsPerMm() {
    return devices::CableUnits(fieldModel().winch).pulsesPerMetre() * 1e-3;
}
double legCountsPerMm() {
    return fieldModel().stewart.encoderCountsPerM * 1e-3;
}

struct FaultCase {
    const char* name;
    sim::FaultSpec spec;
    Outcome expected;
    AlarmCode code;        ///< of the first alarm after the fault (stop and hold)
    const char* names;     ///< what that alarm's text must say (device, channel)
    double maxDetectionS;  ///< fault to that alarm
    double maxFeedErrorMm;
};

sim::FaultSpec spec(sim::FaultDevice device, sim::FaultMode mode,
                    double durationS = sim::kUntilCleared, int channel = sim::kAllChannels) {
    sim::FaultSpec s;
    s.device = device;
    s.mode = mode;
    s.channel = channel;
    s.durationS = durationS;
    return s;
}

sim::FaultSpec garbage(sim::FaultDevice device, sim::GarbageKind kind, double durationS) {
    sim::FaultSpec s = spec(device, sim::FaultMode::Garbage, durationS);
    s.garbage = kind;
    return s;
}

sim::FaultSpec wrong(sim::FaultDevice device, double bias, double driftPerS, int channel = -1) {
    sim::FaultSpec s = spec(device, sim::FaultMode::Wrong, sim::kUntilCleared, channel);
    s.bias = bias;
    s.driftPerS = driftPerS;
    return s;
}

sim::FaultSpec delayed(sim::FaultDevice device, double delayS) {
    sim::FaultSpec s = spec(device, sim::FaultMode::Delayed);
    s.delayS = delayS;
    return s;
}

sim::FaultSpec intermittent(sim::FaultDevice device, double fraction, double durationS) {
    sim::FaultSpec s = spec(device, sim::FaultMode::Intermittent, durationS);
    s.dropFraction = fraction;
    return s;
}

constexpr auto kCable = sim::FaultDevice::CableDrives;
constexpr auto kLegs = sim::FaultDevice::StewartController;
constexpr auto kTracker = sim::FaultDevice::PoseTracker;
constexpr auto kNaN = sim::GarbageKind::NotANumber;
constexpr auto kFar = sim::GarbageKind::OutOfRange;
constexpr double kForever = sim::kUntilCleared;
// The bounds: from a single fault to standstill the feed leaves its path by at most
// 5 mm; a fault the machine rides through keeps it within 2 mm. Measured far inside them
// (0.23-0.25 mm to a stop, 0.06 mm ridden through), so the cases hold to about twice what they
// measure: a regression shows long before the bounds are crossed.
constexpr double kStopMm = 0.5;
constexpr double kRideMm = 0.2;

std::vector<FaultCase> cases() {
    using M = sim::FaultMode;
    using A = AlarmCode;
    const double w = winchCountsPerMm();
    const double l = legCountsPerMm();
    sim::FaultSpec overload = spec(kLegs, M::LegOverload, kForever, 3);
    overload.forceN = 3000.0;
    return {
        // Cable drives (pulse card and winch servo drives).
        {"cable_off", spec(kCable, M::Off), Outcome::Stop, A::DeviceInError,
         "pulse card in error: pulse card not answering", 0.01, kStopMm},
        {"cable_off_2s", spec(kCable, M::Off, 2.0), Outcome::Stop, A::DeviceInError,
         "pulse card in error: pulse card not answering", 0.01, kStopMm},
        {"cable_stuck_all", spec(kCable, M::Stuck), Outcome::Stop, A::FeedbackContradicts,
         "encoder frozen", 0.25, kStopMm},
        {"cable_stuck_2s", spec(kCable, M::Stuck, 2.0), Outcome::Stop, A::FeedbackContradicts,
         "encoder frozen", 0.25, kStopMm},
        {"cable_stuck_winch1", spec(kCable, M::Stuck, kForever, 0), Outcome::Stop,
         A::FeedbackContradicts, "winch 1 encoder frozen", 0.25, kStopMm},
        {"cable_garbage_nan", garbage(kCable, kNaN, kForever), Outcome::Stop, A::DeviceDataInvalid,
         "pulse card: corrupt frame", 0.01, kStopMm},
        {"cable_garbage_far_2s", garbage(kCable, kFar, 2.0), Outcome::Stop, A::DeviceDataInvalid,
         "winch 1 encoder count", 0.01, kStopMm},
        {"cable_wrong_10mm", wrong(kCable, 10.0 * w, 0.0), Outcome::Stop, A::FeedbackContradicts,
         "winch 1 encoder jumped", 0.01, kStopMm},
        {"cable_wrong_10mm_winch4", wrong(kCable, 10.0 * w, 0.0, 3), Outcome::Stop,
         A::FeedbackContradicts, "winch 4 encoder jumped", 0.01, kStopMm},
        {"cable_drift_1mm_per_s", wrong(kCable, 0.0, 1.0 * w), Outcome::Stop,
         A::WinchArrivalTimeout, "winches not at synchronised point", 4.0, kStopMm},
        {"cable_delayed_0.5s", delayed(kCable, 0.5), Outcome::Stop, A::DeviceDataStale,
         "pulse card counters", 0.01, kStopMm},
        {"cable_intermittent_60pct", intermittent(kCable, 0.6, kForever), Outcome::Stop,
         A::DeviceNotResponding, "pulse card not answering", 0.1, kStopMm},
        {"cable_intermittent_5pct_10s", intermittent(kCable, 0.05, 10.0), Outcome::RideThrough,
         A::DeviceNotResponding, "", 0.0, kRideMm},
        {"cable_winch_fault", spec(kCable, M::WinchFault, kForever, 2), Outcome::Stop,
         A::WinchDriveFault, "winch 3 drive fault", 0.01, kStopMm},

        // The legs' motion controller.
        {"legs_off", spec(kLegs, M::Off), Outcome::Stop, A::DeviceInError,
         "motion controller in error: motion controller not answering", 0.01, kStopMm},
        {"legs_off_2s", spec(kLegs, M::Off, 2.0), Outcome::Stop, A::DeviceInError,
         "motion controller in error: motion controller not answering", 0.01, kStopMm},
        // All six stand: whichever setpoint moves farthest first is named.
        {"legs_stuck_all", spec(kLegs, M::Stuck), Outcome::Stop, A::FeedbackContradicts,
         "encoder frozen", 1.5, kStopMm},
        {"legs_stuck_leg1_2s", spec(kLegs, M::Stuck, 2.0, 0), Outcome::Stop, A::FeedbackContradicts,
         "leg 1 encoder frozen", 1.5, kStopMm},
        {"legs_stuck_leg2_2s", spec(kLegs, M::Stuck, 2.0, 1), Outcome::Stop, A::FeedbackContradicts,
         "leg 2 encoder frozen", 2.0, kStopMm},
        {"legs_garbage_nan", garbage(kLegs, kNaN, kForever), Outcome::Stop, A::DeviceDataInvalid,
         "motion controller: corrupt frame", 0.01, kStopMm},
        {"legs_garbage_far_2s", garbage(kLegs, kFar, 2.0), Outcome::Stop, A::DeviceDataInvalid,
         "leg 1 encoder count", 0.01, kStopMm},
        {"legs_wrong_10mm", wrong(kLegs, 10.0 * l, 0.0), Outcome::Stop, A::FeedbackContradicts,
         "leg 1 encoder jumped", 0.01, kStopMm},
        {"legs_drift_1mm_per_s", wrong(kLegs, 0.0, 1.0 * l), Outcome::Stop, A::LegFollowingError,
         "following error", 1.5, kStopMm},
        {"legs_delayed_0.5s", delayed(kLegs, 0.5), Outcome::Stop, A::DeviceDataStale,
         "motion controller feedback", 0.01, kStopMm},
        {"legs_intermittent_60pct", intermittent(kLegs, 0.6, kForever), Outcome::Stop,
         A::DeviceNotResponding, "motion controller not answering", 0.1, kStopMm},
        {"legs_intermittent_5pct_10s", intermittent(kLegs, 0.05, 10.0), Outcome::RideThrough,
         A::DeviceNotResponding, "", 0.0, kRideMm},
        {"legs_overload", overload, Outcome::Stop, A::LegDriveFault, "leg 4 drive fault", 0.2,
         kStopMm},

        // The laser tracker.
        {"tracker_off", spec(kTracker, M::Off), Outcome::Stop, A::DeviceInError,
         "laser tracker in error: laser tracker not answering", 0.01, kStopMm},
        {"tracker_off_2s", spec(kTracker, M::Off, 2.0), Outcome::Stop, A::DeviceInError,
         "laser tracker in error: laser tracker not answering", 0.01, kStopMm},
        {"tracker_stuck", spec(kTracker, M::Stuck), Outcome::Hold, A::TrackerFrozen, "frozen", 0.07,
         kStopMm},
        {"tracker_garbage_nan_2s", garbage(kTracker, kNaN, 2.0), Outcome::Hold, A::TrackerRejected,
         "not finite", 0.06, kStopMm},
        {"tracker_garbage_far", garbage(kTracker, kFar, kForever), Outcome::Hold,
         A::TrackerRejected, "outside the workspace", 0.06, kStopMm},
        {"tracker_garbage_far_2s", garbage(kTracker, kFar, 2.0), Outcome::Hold, A::TrackerRejected,
         "outside the workspace", 0.06, kStopMm},
        {"tracker_wrong_10mm", wrong(kTracker, 0.010, 0.0), Outcome::Hold, A::TrackerRejected,
         "farther from the predicted cabin", 0.06, kStopMm},
        // Below the jump limit a step is taken as the cabin's motion: it passes to the feed.
        {"tracker_wrong_1mm", wrong(kTracker, 0.001, 0.0), Outcome::RideThrough, A::TrackerRejected,
         "", 0.0, 1.3},
        {"tracker_drift_1mm_per_s", wrong(kTracker, 0.0, 0.001), Outcome::Hold,
         A::TrackerDisagreement, "against the encoder-predicted cabin", 2.0, 1.5},
        {"tracker_delayed_0.5s", delayed(kTracker, 0.5), Outcome::Hold, A::TrackerStale, "stale",
         0.06, kStopMm},
        {"tracker_intermittent_30pct_10s", intermittent(kTracker, 0.3, 10.0), Outcome::RideThrough,
         A::TrackerStale, "", 0.0, kRideMm},
        {"tracker_beam_break_1s", spec(kTracker, M::BeamBreak, 1.0), Outcome::Hold, A::TrackerLost,
         "lock lost", 0.06, kStopMm},
    };
}

// GoogleTest names a failing case by its name, not by its bytes.
void PrintTo(const FaultCase& c, std::ostream* out) {
    *out << c.name;
}

class FaultMatrix : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FaultMatrix, EndsAsStatedWithinItsBounds) {
    const FaultCase& c = GetParam();
    app::ScenarioOptions options;
    options.scenario = app::Scenario::PaperLine;
    app::SimSession session(fieldModel(), sim::loadSimSettings(test::defaultConfigPath()), options);
    std::string reason;
    ASSERT_TRUE(session.bringUp(reason)) << reason;
    ASSERT_TRUE(session.loadScenarioPath(reason)) << reason;
    Controller& controller = session.controller();
    ASSERT_TRUE(controller.command(OperatorCommand::Start).accepted);
    session.advance(40.0);  // 10 s of preadjustment, 30 s of tracking: past the smooth start
    ASSERT_EQ(controller.supervisor().state(), SupervisorState::Tracking);
    const std::uint64_t before = controller.supervisor().alarms().latestSequence();

    sim::FaultSpec fault = c.spec;
    fault.startS = session.timeS();
    sim::FaultId id{};
    ASSERT_TRUE(session.world().injectFault(fault, id).ok());
    const double faultS = session.timeS();

    // Until 3 s after the first alarm (the machine at a standstill), or 10 s without one.
    const double period = 1.0 / fieldModel().tracker.rateHz;
    double detectedS = -1.0;
    double worstFeedMm = 0.0;
    // What the fault costs the feed: its true error's change from the moment the fault begins
    // (the plant's own Stewart geometry leaves a standing offset of about 0.5 mm, which no
    // fault causes and no detection removes).
    const Vec3 feedErrorAtFaultM = session.trueFeedErrorM();
    for (double t = 0.0; t < (detectedS < 0.0 ? 10.0 : detectedS - faultS + 3.0); t += period) {
        session.advance(period);
        worstFeedMm =
            std::max(worstFeedMm,
                     1e3 * (session.trueFeedErrorM() - feedErrorAtFaultM).cwiseAbs().maxCoeff());
        ASSERT_TRUE(controller.snapshot().legTargetsM.allFinite());
        if (detectedS < 0.0 && controller.supervisor().alarms().latestSequence() > before)
            detectedS = session.timeS();
    }
    const Alarm* first = controller.supervisor().alarms().find(before + 1);
    const SupervisorState end = controller.supervisor().state();
    std::printf(
        "| %-30s | %-14s | %-22s | %8s | %6.2f | %s\n", c.name, toString(c.expected),
        first ? toString(first->code) : "-",
        detectedS < 0.0 ? "-" : std::to_string(1e3 * (detectedS - faultS)).substr(0, 6).c_str(),
        worstFeedMm, first ? first->text.c_str() : toString(end));

    EXPECT_LE(worstFeedMm, c.maxFeedErrorMm);
    if (c.expected == Outcome::RideThrough) {
        EXPECT_EQ(first, nullptr) << first->text.c_str();
        EXPECT_EQ(end, SupervisorState::Tracking);
        return;
    }
    ASSERT_NE(first, nullptr) << "no alarm after the fault; state " << toString(end);
    EXPECT_EQ(first->code, c.code) << first->text.c_str();
    EXPECT_NE(first->text.view().find(c.names), std::string_view::npos) << first->text.c_str();
    EXPECT_LE(detectedS - faultS, c.maxDetectionS) << first->text.c_str();
    EXPECT_EQ(end, c.expected == Outcome::Stop ? SupervisorState::Fault : SupervisorState::Holding)
        << controller.supervisor().stopReason().c_str();
    // Standing still: no leg setpoint and no pulse pending.
    EXPECT_FALSE(controller.snapshot().legsCommanded && end == SupervisorState::Fault);
    devices::CableDrivesFeedback drives;
    if (session.world().cableDrives().read(drives).ok()) {
        for (std::int64_t p : drives.pendingPulses) EXPECT_EQ(p, 0);
    }
}

INSTANTIATE_TEST_SUITE_P(EveryDeviceEveryMode, FaultMatrix, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<FaultCase>& param) {
                             std::string name = param.param.name;
                             for (char& ch : name)
                                 if (ch == '.') ch = '_';
                             return name;
                         });

}  // namespace
}  // namespace m3
