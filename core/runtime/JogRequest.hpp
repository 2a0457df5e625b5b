#pragma once
// A commissioning jog as a client asks for it (issue: jogging in a commissioning mode): which
// axis of which kind, continuous (moves while its client keeps renewing it) or one increment.
// Validated before anything moves; every refusal carries its reason. Allocation-free.
#include <cstdint>

#include "core/config/Config.hpp"
#include "core/runtime/Alarm.hpp"

namespace m3 {

enum class JogKind : std::uint8_t {
    Cable,              ///< one cable's unstretched length (its winch), axis 0..5 = cable 1..6
    Leg,                ///< one Stewart leg's length, axis 0..5 = leg 1..6
    CabinCartesian,     ///< the cabin along global x/y/z (axis 0..2), through planner + statics
    PlatformCartesian,  ///< the feed platform along the local frame's x/y/z, through IK
};
const char* toString(JogKind kind);

enum class JogMode : std::uint8_t {
    Continuous,   ///< moves while renewed (jogRenew) at least every jog.deadman_s
    Incremental,  ///< moves by stepM and stops
};
const char* toString(JogMode mode);

struct JogRequest {
    JogKind kind = JogKind::Leg;
    int axis = 0;  ///< 0..5 for Cable and Leg, 0..2 (x, y, z) for the Cartesian kinds
    JogMode mode = JogMode::Incremental;
    /// Continuous: +1 (lengthen, or towards +axis) or -1.
    int direction = 1;
    /// Continuous: the speed; incremental: the peak speed of the step's time law. A fraction
    /// in (0, 1] of the kind's jog.<kind>_max_speed_m_per_s (any double: fine at the slow end).
    double speedFraction = 1.0;
    /// Incremental: the signed step (m); |step| in (0, the kind's largest configured step].
    double stepM = 0.0;

    static JogRequest continuous(JogKind kind, int axis, int direction, double speedFraction) {
        JogRequest r;
        r.kind = kind;
        r.axis = axis;
        r.mode = JogMode::Continuous;
        r.direction = direction;
        r.speedFraction = speedFraction;
        return r;
    }
    static JogRequest increment(JogKind kind, int axis, double stepM, double speedFraction = 1.0) {
        JogRequest r;
        r.kind = kind;
        r.axis = axis;
        r.mode = JogMode::Incremental;
        r.stepM = stepM;
        r.speedFraction = speedFraction;
        return r;
    }
};

/// Axes of the kind: 6 for Cable and Leg, 3 for the Cartesian kinds.
int jogAxisCount(JogKind kind);
/// "cable 3", "leg 1", "cabin x", "platform z" (axes numbered from 1 as on the machine).
void describeJogAxis(JogKind kind, int axis, SafetyText& out);
/// The configured steps, fastest speed and acceleration of a kind.
const std::vector<double>& jogSteps(const JogConfig& config, JogKind kind);
double jogMaxSpeed(const JogConfig& config, JogKind kind);
double jogAccel(const JogConfig& config, JogKind kind);

/// False with the reason ("jog refused: ...") when the kind or mode is unknown, the axis out of
/// range, the direction not +1/-1, the speed fraction not finite or outside (0, 1], or the
/// step not finite, zero or larger than the kind's largest configured step.
bool validateJogRequest(const JogRequest& request, const JogConfig& config, SafetyText& reason);

}  // namespace m3
