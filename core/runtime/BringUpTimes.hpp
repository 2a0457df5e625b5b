#pragma once
// How long the bring-up's two leg moves may take on a given machine, from its configuration:
// the homing (the legs driven to the retracted end at the motion controller's homing speed)
// and the positioning move from there to the home pose. Both grow with the stroke: the 50 m
// model's 0.254 m is 12.7 s of homing at 20 mm/s, full-scale FAST's 3.3 m is minutes. Callers
// that wait for the bring-up wait this long, not a figure that suits one machine.
#include "core/config/Config.hpp"

namespace m3 {

/// Peak speed and acceleration of the positioning move to the home pose after homing (a
/// minimum-jerk move, core/runtime/PositioningMove): gentle, so that the platform's reaction
/// does not ring the cabin's modes.
inline constexpr double kPositioningSpeedMPerS = 0.02;
inline constexpr double kPositioningAccelMPerS2 = 0.02;

/// Allowance beyond the legs' travel for the rests homing waits for, enabling and the
/// supervisor's transitions (the 60 s the bring-up allowed the 50 m model in all).
inline constexpr double kBringUpAllowanceS = 60.0;

/// Longest homing: a leg that starts at the extended end travels the whole stroke at the
/// homing speed, plus the allowance (s).
double homingTimeBoundS(const Config& config);

/// Longest positioning move to the home pose: the whole stroke on the minimum-jerk law at
/// kPositioningSpeedMPerS and kPositioningAccelMPerS2, plus the allowance (s).
double positioningTimeBoundS(const Config& config);

}  // namespace m3
