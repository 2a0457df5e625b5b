#pragma once
// The time series of one recorded run, as the replay reads them from its record (plain data,
// no Qt): one entry per recorded row, times in controller seconds, in row order. Vectors of
// plain doubles so that a plot widget can take them as they are.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace m3::ui {

/// One change of the supervisor's state (the record's `state` events).
struct ReplayPhaseChange {
    double timeS = 0.0;
    int state = 0;     ///< SupervisorState value
    std::string name;  ///< e.g. "tracking"
};

struct ReplaySeries {
    // Table `measurements`: the controller's cabin estimate and the legs as measured.
    std::vector<double> poseTimeS;
    std::array<std::vector<double>, 6> cabinPose;  ///< x, y, z (m), psi, phi, theta (rad)
    std::array<std::vector<double>, 6> legLengthsM;

    // Table `errors`: actual minus desired, global frame (the record's metres, here in mm).
    std::vector<double> errorTimeS;
    std::array<std::vector<double>, 3> cabinErrorMm;
    std::array<std::vector<double>, 3> feedErrorMm;
    std::vector<double> feedOrientationErrorArcmin;
    /// Raw values as recorded (m, rad): the figures are computed from these, bit for bit the
    /// numbers the run's summary was accumulated from.
    std::array<std::vector<double>, 3> cabinErrorM;
    std::array<std::vector<double>, 3> feedErrorM;
    std::vector<double> feedOrientationErrorRad;
    /// The paper's measure of the feed error (m); NaN where a cycle had none, or all NaN in
    /// a record written before the record held it.
    std::array<std::vector<double>, 3> feedErrorPaperM;

    // Table `planner`: one row per coarse via point planned.
    std::vector<double> planTimeS;
    std::vector<double> planThetaDeg;
    std::vector<double> planMs;

    // Table `waits`: judge-and-wait pauses.
    std::vector<double> waitStartS;
    std::vector<double> waitDurationS;

    std::vector<ReplayPhaseChange> phases;
    std::vector<std::string> alarmTexts;
    std::vector<double> alarmTimeS;

    // Table `loop_timing` (real-time runs only).
    std::vector<double> loopPeriodS;
    std::vector<std::int64_t> loopOverrun;
};

}  // namespace m3::ui
