#pragma once
// Workspace and actuator limits of the Stewart platform (DESIGN §3.4): stroke, joint cones,
// the task sphere, leg speed and acceleration. The check is allocation-free (hot path); the
// human-readable description is for the command line and logs.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/stewart/StewartGeometry.hpp"

namespace m3 {

/// Bits of StewartLimitReport::legViolations.
enum StewartLegViolation : std::uint8_t {
    kLegTooShort = 1u << 0,         ///< below legMinM (or not a number)
    kLegTooLong = 1u << 1,          ///< above legMaxM
    kBaseJointAngle = 1u << 2,      ///< leg outside the base joint's cone about its home direction
    kPlatformJointAngle = 1u << 3,  ///< same at the platform joint (measured in the platform frame)
    kLegSpeed = 1u << 4,            ///< |dL/dt| above legMaxSpeedMPerS
    kLegAccel = 1u << 5,            ///< |d2L/dt2| above legMaxAccelMPerS2
};

struct StewartLimitReport {
    bool withinLimits = true;
    int violationCount = 0;  ///< one per violated (leg, limit) pair, plus one for the task sphere
    Vec6 legLengthsM = Vec6::Zero();
    std::array<std::uint8_t, kLegCount> legViolations{};  ///< StewartLegViolation bits per leg
    std::array<double, kLegCount> baseJointAngleRad{};    ///< leg vs its home direction
    std::array<double, kLegCount> platformJointAngleRad{};
    double taskOffsetM = 0.0;  ///< distance of the platform origin from its home position
    bool outsideTaskSphere = false;
    bool ratesChecked = false;  ///< velocities and accelerations were given
    Vec6 legSpeedsMPerS = Vec6::Zero();
    Vec6 legAccelsMPerS2 = Vec6::Zero();
};

/// Position limits only (stroke, joint angles, task sphere). A non-finite pose violates them.
StewartLimitReport checkStewartLimits(const StewartGeometry& geometry, const Vec6& pose);

/// Position limits plus the leg speed and acceleration limits for the given leg rates.
StewartLimitReport checkStewartLimits(const StewartGeometry& geometry, const Vec6& pose,
                                      const Vec6& legVelocitiesMPerS,
                                      const Vec6& legAccelerationsMPerS2);

/// One sentence per violation, e.g. "leg 3: length 0.6612 m above the maximum 0.6541 m".
/// Legs are numbered from 1 as on the machine.
std::vector<std::string> describeViolations(const StewartGeometry& geometry,
                                            const StewartLimitReport& report);

}  // namespace m3
