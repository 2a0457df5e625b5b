#include "core/runtime/JogLimits.hpp"

#include <algorithm>
#include <cmath>

#include "core/stewart/StewartKinematics.hpp"
#include "core/stewart/StewartLimits.hpp"

namespace m3 {

namespace {

/// March from 0 towards maxTravel in steps of `stepM` while ok(s) holds, then bisect the first
/// failing step down to toleranceM. Returns the farthest s found ok (0 if even the first step
/// fails); `reason` is what failed, or `rangeReason` when nothing did.
template <class Ok>
double search(Ok&& ok, double maxTravelM, double stepM, double toleranceM, SafetyText& reason,
              const char* rangeReason) {
    SafetyText why;
    double good = 0.0;
    double bad = -1.0;
    while (good < maxTravelM) {
        const double s = std::min(maxTravelM, good + stepM);
        if (ok(s, why)) {
            good = s;
        } else {
            bad = s;
            reason = why;
            break;
        }
    }
    if (bad < 0.0) {
        reason.assign(rangeReason);
        return good;
    }
    while (bad - good > toleranceM) {
        const double mid = 0.5 * (good + bad);
        if (ok(mid, why)) {
            good = mid;
        } else {
            bad = mid;
            reason = why;
        }
    }
    return good;
}

const char* axisName(int axis) {
    static const char* const kAxes[] = {"x", "y", "z"};
    return axis >= 0 && axis < 3 ? kAxes[axis] : "?";
}

}  // namespace

JogLimits::JogLimits(const Config& config, double legCommandMarginM)
    : config_(config),
      soft_(StewartGeometry::fromConfig(config.stewart)),
      statics_(config),
      fk_(config),
      planner_(config, ThetaMethod::Nlopt) {
    const double margin = legCommandMarginM + config.jog.legMarginM;
    soft_.legMinM += margin;
    soft_.legMaxM -= margin;
    soft_.taskSphereRadiusM -= config.jog.platformMarginM;
    minTensionN_ = config.cable.minTensionN + config.jog.tensionMarginN;
    maxTensionN_ = config.cable.maxTensionN - config.jog.tensionMarginN;
}

double JogLimits::legReach(const Vec6& startLegsM, int leg, int direction, double maxTravelM,
                           SafetyText& reason) const {
    // The stroke first (analytic), then the platform the six lengths hold (forward
    // kinematics): one leg alone tilts it, and its joint cones and task sphere bound that.
    const double start = startLegsM[leg];
    const double room = direction > 0 ? soft_.legMaxM - start : start - soft_.legMinM;
    double travel = maxTravelM;
    if (room < travel) {
        reason.format("leg %d soft limit %.5f m (stroke end %.5f m less %.1f mm)", leg + 1,
                      direction > 0 ? soft_.legMaxM : soft_.legMinM,
                      direction > 0 ? config_.stewart.legMaxM : config_.stewart.legMinM,
                      1e3 * std::abs(direction > 0 ? config_.stewart.legMaxM - soft_.legMaxM
                                                   : soft_.legMinM - config_.stewart.legMinM));
        travel = std::max(0.0, room);
    } else {
        reason.format("leg %d: the requested travel", leg + 1);
    }
    const StewartGeometry full = StewartGeometry::fromConfig(config_.stewart);
    // The platform's own limits only: the stroke is the analytic bound above.
    StewartGeometry platform = soft_;
    platform.legMinM = full.legMinM;
    platform.legMaxM = full.legMaxM;
    Vec6 seed = config_.stewart.homePose;
    const auto ok = [&](double s, SafetyText& why) {
        Vec6 legs = startLegsM;
        legs[leg] += direction * s;
        const StewartFkResult fk = forwardKinematics(full, legs, seed);
        if (fk.status != StewartFkResult::Status::Ok) {
            why.format("leg %d at %.5f m: no platform pose holds these lengths", leg + 1,
                       legs[leg]);
            return false;
        }
        if (!platformPoseOk(platform, fk.pose, why)) return false;
        seed = fk.pose;
        return true;
    };
    SafetyText platformWhy;
    const double reach = search(ok, travel, 0.001, 1e-6, platformWhy, "");
    if (reach < travel) reason = platformWhy;
    return reach;
}

bool JogLimits::platformPoseOk(const Vec6& pose, SafetyText& reason) const {
    return platformPoseOk(soft_, pose, reason);
}

bool JogLimits::platformPoseOk(const StewartGeometry& g, const Vec6& pose,
                               SafetyText& reason) const {
    const StewartLimitReport report = checkStewartLimits(g, pose);
    if (report.withinLimits) return true;
    if (report.outsideTaskSphere) {
        reason.format(
            "platform %.2f mm from home, outside the soft task sphere of %.2f mm (%.2f "
            "mm less %.2f mm)",
            1e3 * report.taskOffsetM, 1e3 * g.taskSphereRadiusM,
            1e3 * config_.stewart.taskSphereRadiusM, 1e3 * config_.jog.platformMarginM);
        return false;
    }
    for (int i = 0; i < kLegCount; ++i) {
        const std::uint8_t bits = report.legViolations[i];
        if (bits == 0) continue;
        if (bits & kLegTooShort)
            reason.format("leg %d length %.5f m below the soft limit %.5f m", i + 1,
                          report.legLengthsM[i], g.legMinM);
        else if (bits & kLegTooLong)
            reason.format("leg %d length %.5f m above the soft limit %.5f m", i + 1,
                          report.legLengthsM[i], g.legMaxM);
        else
            reason.format("leg %d joint angle above the limit %.1f deg", i + 1,
                          radToDeg(g.maxJointAngleRad));
        return false;
    }
    reason.assign("platform pose outside its limits");
    return false;
}

double JogLimits::platformReach(const Vec6& startPose, int axis, int direction, double maxTravelM,
                                SafetyText& reason) const {
    const auto ok = [&](double s, SafetyText& why) {
        Vec6 pose = startPose;
        pose[axis] += direction * s;
        return platformPoseOk(pose, why);
    };
    return search(ok, maxTravelM, 0.001, 1e-6, reason, "the requested travel");
}

bool JogLimits::tensionsInside(const std::array<CableState, kCableCount>& cables,
                               SafetyText& reason) const {
    for (int i = 0; i < kCableCount; ++i) {
        const double t = cables[i].tensionCabinN;
        if (t < minTensionN_) {
            reason.format(
                "cable %d tension %.1f N below the soft limit %.1f N (minimum %.1f N + "
                "margin %.1f N)",
                i + 1, t, minTensionN_, config_.cable.minTensionN, config_.jog.tensionMarginN);
            return false;
        }
        if (t > maxTensionN_) {
            reason.format(
                "cable %d tension %.1f N above the soft limit %.1f N (maximum %.1f N - "
                "margin %.1f N)",
                i + 1, t, maxTensionN_, config_.cable.maxTensionN, config_.jog.tensionMarginN);
            return false;
        }
    }
    return true;
}

bool JogLimits::cabinForLengths(const CableLengths& lengthsM, const Vec6& seedPose, Vec6& pose,
                                SafetyText& reason) {
    const MacroFkResult fk = fk_.solve(lengthsM, seedPose);
    if (fk.status != StaticsStatus::Ok) {
        reason.format("no static equilibrium of the cabin on these lengths (%s)",
                      toString(fk.status));
        return false;
    }
    pose = fk.cabinPose;
    return true;
}

bool JogLimits::lengthsForPose(const Vec6& pose, CableLengths& lengthsM, SafetyText& reason) const {
    const StaticsResult r = statics_.solve(pose);
    if (r.status != StaticsStatus::Ok) {
        reason.format("no statics at the cabin's pose (%s)", toString(r.status));
        return false;
    }
    for (int i = 0; i < kCableCount; ++i) lengthsM[i] = r.cables[i].unstretchedLengthM;
    return true;
}

bool JogLimits::cableLengthsOk(const CableLengths& lengthsM, Vec6& seed, SafetyText& reason) {
    const MacroFkResult fk = fk_.solve(lengthsM, seed);
    if (fk.status != StaticsStatus::Ok) {
        reason.format("no static equilibrium of the cabin (%s)", toString(fk.status));
        return false;
    }
    if (!tensionsInside(fk.cables, reason)) return false;
    const StaticsResult parabolic = statics_.solveParabolic(fk.cabinPose);
    if (!(parabolic.conditionNumber <= config_.planner.maxConditionNumber)) {
        reason.format("cond(A) %.3g above the limit %.3g (planner.max_condition_number)",
                      parabolic.conditionNumber, config_.planner.maxConditionNumber);
        return false;
    }
    seed = fk.cabinPose;
    return true;
}

double JogLimits::cableReach(const CableLengths& startLengthsM, const Vec6& seedPose, int cable,
                             int direction, double maxTravelM, double spacingM, SafetyText& reason,
                             Vec6& startPose) {
    Vec6 seed = seedPose;
    if (!cableLengthsOk(startLengthsM, seed, reason)) {
        SafetyText why = reason;
        reason.format("at the start: %s", why.c_str());
        startPose = seed;
        return 0.0;
    }
    startPose = seed;
    const auto ok = [&](double s, SafetyText& why) {
        CableLengths lengths = startLengthsM;
        lengths[cable] += direction * s;
        Vec6 local = startPose;
        return cableLengthsOk(lengths, local, why);
    };
    return search(ok, maxTravelM, spacingM, 1e-4, reason, "the range checked at the press");
}

bool JogLimits::cabinPointOk(const Vec6& startPose, int axis, double travelM, double& thetaSeed,
                             JogCabinPoint& point, SafetyText& reason) {
    ThetaPlanInput input;
    input.positionM = startPose.head<3>();
    input.positionM[axis] += travelM;
    input.psiRad = startPose[3];
    input.phiRad = startPose[4];
    input.hasSeed = true;
    input.seedThetaRad = thetaSeed;
    ThetaPlanOutput output;
    if (planner_.update(input, output) != ThetaPlanStatus::Ok) {
        reason.format("cabin %s %+.1f mm: planner: %s", axisName(axis), 1e3 * travelM,
                      output.reason);
        return false;
    }
    SafetyText tension;
    if (!tensionsInside(output.statics.cables, tension)) {
        reason.format("cabin %s %+.1f mm: %s", axisName(axis), 1e3 * travelM, tension.c_str());
        return false;
    }
    if (!(output.statics.conditionNumber <= config_.planner.maxConditionNumber)) {
        reason.format("cabin %s %+.1f mm: cond(A) %.3g above the limit %.3g", axisName(axis),
                      1e3 * travelM, output.statics.conditionNumber,
                      config_.planner.maxConditionNumber);
        return false;
    }
    point.travelM = travelM;
    point.cabinPose << input.positionM, input.psiRad, input.phiRad, output.thetaRad;
    for (int i = 0; i < kCableCount; ++i)
        point.lengthsM[i] = output.statics.cables[i].unstretchedLengthM;
    thetaSeed = output.thetaRad;
    return true;
}

double JogLimits::cabinReach(const Vec6& startPose, int axis, int direction, double maxTravelM,
                             double spacingM, std::vector<JogCabinPoint>& points,
                             SafetyText& reason) {
    points.clear();
    double theta = startPose[5];
    JogCabinPoint point;
    if (!cabinPointOk(startPose, axis, 0.0, theta, point, reason)) return 0.0;
    points.push_back(point);
    double good = 0.0;
    const double tolerance = std::min(0.0005, 0.25 * spacingM);
    while (good < maxTravelM) {
        const double s = std::min(maxTravelM, good + spacingM);
        double seed = theta;
        if (cabinPointOk(startPose, axis, direction * s, seed, point, reason)) {
            theta = seed;
            good = s;
            if (points.size() < points.capacity()) points.push_back(point);
            continue;
        }
        // Bisect the failing interval.
        double bad = s;
        SafetyText why;
        while (bad - good > tolerance) {
            const double mid = 0.5 * (good + bad);
            double midSeed = theta;
            if (cabinPointOk(startPose, axis, direction * mid, midSeed, point, why)) {
                good = mid;
                theta = midSeed;
                if (points.size() < points.capacity()) points.push_back(point);
            } else {
                bad = mid;
                reason = why;
            }
        }
        return good;
    }
    reason.assign("the range checked at the press");
    return good;
}

}  // namespace m3
