#pragma once
// What the console shows of the commissioning jogs (ControllerSnapshot::jog): whether one
// moves, what it moves, the position readout of the jogged kind, commanded beside actual, and
// the core's last refusal or stop reason.
#include <cstdint>

#include "core/geometry/Pose.hpp"
#include "core/runtime/Alarm.hpp"
#include "core/runtime/JogRequest.hpp"

namespace m3 {

struct JogStatus {
    bool active = false;  ///< a jog is moving (or ramping down)
    JogKind kind = JogKind::Leg;
    int axis = 0;
    JogMode mode = JogMode::Incremental;
    /// Commanded travel along the axis from where this jog began (m), and its speed (m/s).
    double travelM = 0.0;
    double speedMPerS = 0.0;
    /// The readout holds values of `kind` (false before the first jog since homing).
    bool haveReadout = false;
    /// Per kind: Cable: unstretched lengths (m), commanded (from the pulses ordered) and from
    /// the winch encoders; absolute when cableLengthsAbsolute (the encoders' zero referred to
    /// the statics at the tracker's cabin when the first cable or cabin jog began), else the
    /// pay-out since homing. Leg: lengths (m) commanded and from the encoders. CabinCartesian:
    /// pose (x y z psi phi theta; m, rad) commanded (the model's) and estimated from the
    /// tracker. PlatformCartesian: pose in the local frame commanded and from the legs'
    /// encoders through forward kinematics.
    Vec6 commanded = Vec6::Zero();
    Vec6 actual = Vec6::Zero();
    bool cableLengthsAbsolute = false;
    /// The last refusal or stop reason of a jog ("jog refused: ...", "jog stopped: ...",
    /// "jog cancelled: ..."); empty before any. reasonSequence counts them.
    SafetyText reason;
    std::uint64_t reasonSequence = 0;
    /// Jogs accepted since start-up, and finished (ended, stopped or cancelled).
    std::uint64_t started = 0;
    std::uint64_t finished = 0;
};

}  // namespace m3
