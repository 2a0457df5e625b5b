#pragma once
// The limits the supervisor enforces (issue 4: "limits are enforced here, not in the UI").
// Machine limits come from the configuration (cable tension window, Stewart stroke, speed,
// acceleration, joint cones and task sphere, winch pulse rate); the supervision thresholds
// (following errors, tracker staleness) are the supervisor's own and have defaults here.
#include "core/config/Config.hpp"
#include "core/runtime/Alarm.hpp"
#include "core/stewart/StewartGeometry.hpp"

namespace m3 {

struct SafetyLimits {
    double minTensionN = 0.0;  ///< T_min: below it a cable goes slack
    double maxTensionN = 0.0;  ///< T_max: winch torque / rope working load
    /// Stroke ends, leg speed and acceleration, joint cones, task sphere.
    StewartGeometry legGeometry;
    /// Leg commands must stay this far inside the stroke ends (the gate's margin); measured
    /// lengths trip only beyond the ends themselves.
    double legCommandMarginM = 0.001;
    /// The first leg command after a pause may differ from the measured lengths by this much
    /// (one 330 Hz cycle at the 0.305 m/s limit is 0.92 mm).
    double legCommandMaxJumpM = 0.001;
    /// Measured leg speed and acceleration trip above the limit times this factor: the servo
    /// overshoots the commanded (gated) profile a little while following, and differentiated
    /// encoder counts are noisy. Commands are gated at the limits themselves.
    double measuredRateFactor = 1.25;
    /// The configuration's supervision thresholds (winch following error, tracker plausibility
    /// and agreement with the encoders). The winch following error: the drive's own alarm sits
    /// much further out (followingErrorLimitPulses, about 0.1 m of cable); this catches a winch
    /// that stops following, or an encoder that lies, long before that.
    SupervisionConfig supervision;
    /// Commanded minus measured leg length, per leg; half of the controller's own trip.
    double legFollowingErrorLimitM = 0.001;
    /// Tracker data older than this (measurement time to now) is stale: about 16 samples at
    /// 330 Hz, far beyond the tracker's few milliseconds of latency (devices.pose_tracker.
    /// watchdog_s). Shorter gaps (lost samples, a lock lost for a moment, a few rejected
    /// samples) are ridden through on the estimator's prediction.
    double trackerMaxAgeS = 0.05;
    /// The controller's watchdogs of the pulse card and the motion controller.
    double drivesWatchdogS = 0.01;
    double legsWatchdogS = 0.01;
    /// This many consecutive identical samples (new sequence number, same pose to the bit)
    /// mean the tracker's output is frozen: with 5 µm of noise two real samples never agree.
    int trackerFrozenSamples = 10;
    /// Highest pulse frequency a winch command may ask for: the motor's maximum speed in
    /// encoder pulses, or the card's channel limit if that is lower.
    double winchMaxPulseHz = 0.0;

    /// Machine limits from a configuration whose derived Stewart fields are filled in (as the
    /// loader leaves it); supervision thresholds at their defaults, except the leg following
    /// error: half of the motion controller's trip.
    static SafetyLimits fromConfig(const Config& config);

    /// False with the reason when a limit is not finite, not positive where it must be, or
    /// an interval is empty (T_min >= T_max, margin eating the stroke).
    bool validate(SafetyText& reason) const;
};

}  // namespace m3
