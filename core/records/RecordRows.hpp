#pragma once
// The rows of a run record (one SQLite database per run, see RunRecorder.hpp for the schema).
// Fixed-size and heap-free, so that the control loop can hand them to the recorder's queue
// without allocating; text travels in fixed char buffers, cut at their capacity.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <variant>

namespace m3::records {

constexpr int kAxes = 6;  ///< six winches, six legs

/// Copies `text` into `out`, cut to fit, always NUL-terminated.
template <std::size_t N>
void copyText(char (&out)[N], std::string_view text) {
    const std::size_t n = text.size() < N - 1 ? text.size() : N - 1;
    if (n > 0) std::memcpy(out, text.data(), n);
    out[n] = '\0';
}

/// Table `commands`: what was sent to the actuators in one cycle.
struct CommandRow {
    double timeS = 0.0;
    std::array<std::int32_t, kAxes> winchPulses{};  ///< pulses ordered this cycle per winch
    std::array<double, kAxes> winchFrequencyHz{};
    std::array<double, kAxes> legSetpointM{};  ///< joint-to-joint length commanded per leg
};

/// Table `measurements`: what was measured in one cycle (full rate).
struct MeasurementRow {
    double timeS = 0.0;
    /// Measured cabin pose (x, y, z in m; psi, phi, theta in rad), global frame.
    std::array<double, 6> cabinPose{};
    std::array<double, kAxes> legLengthM{};
    std::array<std::int64_t, kAxes> winchEncoderCounts{};
};

/// Table `errors`: cabin and feed errors (actual minus desired), global frame.
struct ErrorRow {
    double timeS = 0.0;
    std::array<double, 3> cabinErrorM{};
    std::array<double, 3> feedErrorM{};
    double feedOrientationErrorRad = 0.0;  ///< angle between actual and desired feed frame
    /// True when measured against the simulated world's true pose, false when against the
    /// controller's measurement (tracker, leg encoders).
    bool trueError = false;
    /// The paper's measure of the feed error (the tracker's raw cabin sample and the legs'
    /// forward kinematics from their encoders, minus the desired feed); NaN (NULL in the
    /// table) in a cycle without it.
    std::array<double, 3> feedErrorPaperM{NAN, NAN, NAN};
};

/// Table `planner`: one coarse via point planned by the macro planner.
struct PlannerRow {
    double timeS = 0.0;  ///< when the plan was finished
    std::int64_t coarseIndex = 0;
    double thetaRad = 0.0;
    double planMs = 0.0;  ///< computing time of this step
    std::int32_t iterations = 0;
    std::int32_t evaluations = 0;
    std::int32_t status = 0;  ///< the planner's status code (0: ok)
};

/// Table `waits`: one judge-and-wait pause of the micro side.
struct WaitRow {
    double startS = 0.0;
    double durationS = 0.0;
    std::int64_t coarseIndex = 0;  ///< the synchronised point it waited at
};

enum class EventKind : std::uint8_t { Event, Alarm };

/// Table `events`: operator commands, state changes, alarms.
struct EventRow {
    double timeS = 0.0;
    EventKind kind = EventKind::Event;
    std::uint64_t sequence = 0;  ///< the alarm's sequence number (0 for plain events)
    std::int32_t code = 0;       ///< e.g. the AlarmCode
    std::int32_t severity = 0;   ///< e.g. the AlarmSeverity (0 for plain events)
    std::int32_t axis = 0;       ///< from 1; 0 when not axis-specific
    char name[32] = {};          ///< short code name, e.g. "tracker_stale"
    char text[160] = {};         ///< the sentence, e.g. "tracker data stale (age 0.12 s > 0.05 s)"

    void setName(std::string_view value) { copyText(name, value); }
    void setText(std::string_view value) { copyText(text, value); }
};

/// Table `loop_timing`: the control loop's own timing (real-time mode).
struct LoopTimingRow {
    double timeS = 0.0;
    double periodS = 0.0;   ///< since the previous cycle started
    double computeS = 0.0;  ///< tracker sample to leg command
    bool overrun = false;   ///< the cycle did not finish within its period
};

using RecordRow = std::variant<CommandRow, MeasurementRow, ErrorRow, PlannerRow, WaitRow, EventRow,
                               LoopTimingRow>;
constexpr std::size_t kRowKinds = std::variant_size_v<RecordRow>;

}  // namespace m3::records
