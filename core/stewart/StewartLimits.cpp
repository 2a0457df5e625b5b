#include "core/stewart/StewartLimits.hpp"

#include <cmath>
#include <cstdio>

#include "core/stewart/RotationMath.hpp"

namespace m3 {
namespace {

double angleBetweenUnit(const Vec3& a, const Vec3& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

void flag(StewartLimitReport& report, int leg, StewartLegViolation violation) {
    report.legViolations[leg] = static_cast<std::uint8_t>(report.legViolations[leg] | violation);
    ++report.violationCount;
    report.withinLimits = false;
}

}  // namespace

StewartLimitReport checkStewartLimits(const StewartGeometry& geometry, const Vec6& pose) {
    StewartLimitReport report;
    const Mat3 r = stewart_detail::rotationFromEuler(pose[3], pose[4], pose[5]);
    const Vec3 t = pose.head<3>();
    for (int i = 0; i < kLegCount; ++i) {
        const Vec3 leg = t + r * geometry.platformJointsM[i] - geometry.baseJointsM[i];
        const double length = leg.norm();
        report.legLengthsM[i] = length;
        const Vec3 unit = leg / length;
        report.baseJointAngleRad[i] = angleBetweenUnit(unit, geometry.homeLegDirectionsInBase[i]);
        report.platformJointAngleRad[i] =
            angleBetweenUnit(r.transpose() * unit, geometry.homeLegDirectionsInPlatform[i]);
        // Written as !(inside) so that a NaN counts as a violation.
        if (!(length >= geometry.legMinM)) flag(report, i, kLegTooShort);
        if (length > geometry.legMaxM) flag(report, i, kLegTooLong);
        if (!(report.baseJointAngleRad[i] <= geometry.maxJointAngleRad))
            flag(report, i, kBaseJointAngle);
        if (!(report.platformJointAngleRad[i] <= geometry.maxJointAngleRad))
            flag(report, i, kPlatformJointAngle);
    }
    report.taskOffsetM = (t - geometry.homePose.head<3>()).norm();
    if (!(report.taskOffsetM <= geometry.taskSphereRadiusM)) {
        report.outsideTaskSphere = true;
        ++report.violationCount;
        report.withinLimits = false;
    }
    return report;
}

StewartLimitReport checkStewartLimits(const StewartGeometry& geometry, const Vec6& pose,
                                      const Vec6& legVelocitiesMPerS,
                                      const Vec6& legAccelerationsMPerS2) {
    StewartLimitReport report = checkStewartLimits(geometry, pose);
    report.ratesChecked = true;
    report.legSpeedsMPerS = legVelocitiesMPerS;
    report.legAccelsMPerS2 = legAccelerationsMPerS2;
    for (int i = 0; i < kLegCount; ++i) {
        if (!(std::abs(legVelocitiesMPerS[i]) <= geometry.legMaxSpeedMPerS))
            flag(report, i, kLegSpeed);
        if (!(std::abs(legAccelerationsMPerS2[i]) <= geometry.legMaxAccelMPerS2))
            flag(report, i, kLegAccel);
    }
    return report;
}

std::vector<std::string> describeViolations(const StewartGeometry& geometry,
                                            const StewartLimitReport& report) {
    std::vector<std::string> lines;
    char buffer[160];
    const auto add = [&](int n) {
        if (n > 0) lines.emplace_back(buffer);  // snprintf terminates, truncating if needed
    };
    const double maxAngleDeg = radToDeg(geometry.maxJointAngleRad);
    for (int i = 0; i < kLegCount; ++i) {
        const int leg = i + 1;
        const std::uint8_t bits = report.legViolations[i];
        if (bits & kLegTooShort)
            add(std::snprintf(buffer, sizeof buffer,
                              "leg %d: length %.6f m below the minimum %.6f m", leg,
                              report.legLengthsM[i], geometry.legMinM));
        if (bits & kLegTooLong)
            add(std::snprintf(buffer, sizeof buffer,
                              "leg %d: length %.6f m above the maximum %.6f m", leg,
                              report.legLengthsM[i], geometry.legMaxM));
        if (bits & kBaseJointAngle)
            add(std::snprintf(buffer, sizeof buffer,
                              "leg %d: base joint angle %.3f deg above the limit %.3f deg", leg,
                              radToDeg(report.baseJointAngleRad[i]), maxAngleDeg));
        if (bits & kPlatformJointAngle)
            add(std::snprintf(buffer, sizeof buffer,
                              "leg %d: platform joint angle %.3f deg above the limit %.3f deg", leg,
                              radToDeg(report.platformJointAngleRad[i]), maxAngleDeg));
        if (bits & kLegSpeed)
            add(std::snprintf(buffer, sizeof buffer,
                              "leg %d: speed %.4f m/s above the limit %.4f m/s", leg,
                              std::abs(report.legSpeedsMPerS[i]), geometry.legMaxSpeedMPerS));
        if (bits & kLegAccel)
            add(std::snprintf(buffer, sizeof buffer,
                              "leg %d: acceleration %.3f m/s^2 above the limit %.3f m/s^2", leg,
                              std::abs(report.legAccelsMPerS2[i]), geometry.legMaxAccelMPerS2));
    }
    if (report.outsideTaskSphere)
        add(std::snprintf(buffer, sizeof buffer,
                          "platform %.6f m from home, outside the task sphere of radius %.6f m",
                          report.taskOffsetM, geometry.taskSphereRadiusM));
    return lines;
}

}  // namespace m3
