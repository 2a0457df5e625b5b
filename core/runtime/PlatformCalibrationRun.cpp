#include "core/runtime/PlatformCalibrationRun.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/stewart/StewartKinematics.hpp"

namespace m3 {

namespace {

/// Mean of rigid poses: the translations' mean, the rotations' as the normalised sum of their
/// quaternions (sign-aligned to the first), which for rotations within arcseconds of each other
/// is their mean to far below the instrument's noise.
struct PoseMean {
    Vec3 sumM = Vec3::Zero();
    Eigen::Vector4d quaternionSum = Eigen::Vector4d::Zero();
    Eigen::Quaterniond first = Eigen::Quaterniond::Identity();
    int count = 0;
    std::uint64_t lastSequence = 0;

    void take(const devices::PoseSample& s) {
        if (s.lock != devices::TrackerLock::Locked || s.sequence == lastSequence) return;
        if (!s.positionM.allFinite() || !s.rotation.allFinite()) return;
        lastSequence = s.sequence;
        Eigen::Quaterniond q(s.rotation);
        if (count == 0) first = q;
        if (q.dot(first) < 0.0) q.coeffs() = -q.coeffs();
        quaternionSum += q.coeffs();
        sumM += s.positionM;
        ++count;
    }
    Transform mean() const {
        Transform t = Transform::Identity();
        t.translation() = sumM / count;
        Eigen::Quaterniond q;
        q.coeffs() = quaternionSum.normalized();
        t.linear() = q.toRotationMatrix();
        return t;
    }
};

/// The jog sequence's directions: a fixed pattern, so the same machine is measured at the same
/// poses every time (reproducible commissioning), mixing both signs on every leg.
int patternDirection(int pose, int leg) {
    return ((pose * 7 + leg * 3) % 5) < 2 ? -1 : 1;
}

constexpr double kArcminPerRad = 180.0 * 60.0 / kPi;

}  // namespace

PlatformCalibrationRun::PlatformCalibrationRun(Controller& controller,
                                               devices::PoseTracker& cabinTarget,
                                               devices::PoseTracker& feedTarget,
                                               const Config& config, Cycle cycle,
                                               double controlPeriodS)
    : controller_(controller),
      cabinTarget_(cabinTarget),
      feedTarget_(feedTarget),
      config_(config),
      cycle_(std::move(cycle)),
      periodS_(controlPeriodS) {}

void PlatformCalibrationRun::waitS(double durationS) {
    for (double t = 0.0; t < durationS - 0.5 * periodS_; t += periodS_) {
        cycle_();
        elapsedS_ += periodS_;
    }
}

bool PlatformCalibrationRun::jogLeg(int leg, double stepM, double speedFraction, double timeoutS,
                                    std::string& reason) {
    const std::uint64_t finishedBefore = controller_.snapshot().jog.finished;
    const std::uint64_t reasonsBefore = controller_.snapshot().jog.reasonSequence;
    const CommandResult r =
        controller_.jog(JogRequest::increment(JogKind::Leg, leg, stepM, speedFraction));
    if (!r.accepted) {
        reason = r.reason.c_str();
        return false;
    }
    for (double t = 0.0; t < timeoutS; t += periodS_) {
        cycle_();
        elapsedS_ += periodS_;
        const JogStatus& jog = controller_.snapshot().jog;
        if (jog.finished > finishedBefore && !jog.active) {
            // Ended, or stopped or cancelled with its reason.
            if (jog.reasonSequence == reasonsBefore) return true;
            reason = jog.reason.c_str();
            return false;
        }
    }
    char text[96];
    std::snprintf(text, sizeof text, "leg %d jog did not end within %.0f s", leg + 1, timeoutS);
    reason = text;
    return false;
}

bool PlatformCalibrationRun::returnLegs(Vec6& offsetM, const PlatformCalibrationOptions& options,
                                        std::string& reason) {
    for (int leg = 0; leg < kLegCount; ++leg) {
        while (std::abs(offsetM[leg]) > 1e-9) {
            const double stepM =
                std::copysign(std::min(options.legStepM, std::abs(offsetM[leg])), -offsetM[leg]);
            std::string why;
            if (!jogLeg(leg, stepM, options.jogSpeedFraction, options.jogTimeoutS, why)) {
                reason = "returning leg " + std::to_string(leg + 1) + ": " + why;
                return false;
            }
            offsetM[leg] += stepM;
        }
    }
    return true;
}

PlatformCalibrationRun::Averages PlatformCalibrationRun::average(double durationS) {
    Averages out;
    PoseMean cabin, feed;
    Vec6 legSum = Vec6::Zero();
    int legCount = 0;
    for (double t = 0.0; t < durationS - 0.5 * periodS_; t += periodS_) {
        cycle_();
        elapsedS_ += periodS_;
        devices::PoseSample s;
        if (cabinTarget_.latest(s).ok()) cabin.take(s);
        if (feedTarget_.latest(s).ok()) feed.take(s);
        const Vec6& legs = controller_.snapshot().measuredLegsM;
        if (legs.allFinite()) {
            legSum += legs;
            ++legCount;
        }
    }
    // At least half of what the tracker's rate promises: a broken beam is no measurement.
    const int wanted = static_cast<int>(0.5 * durationS * config_.tracker.rateHz);
    if (cabin.count < wanted || feed.count < wanted || legCount == 0) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "too few samples in %.1f s: cabin target %d, feed target %d (want %d), "
                      "leg readings %d",
                      durationS, cabin.count, feed.count, wanted, legCount);
        out.reason = text;
        return out;
    }
    Transform base = Transform::Identity();
    base.translation() = config_.stewart.baseOriginInCabinM;
    out.pose.platformInBase = base.inverse() * cabin.mean().inverse() * feed.mean();
    out.pose.legLengthsM = legSum / legCount;
    out.ok = true;
    return out;
}

PlatformCalibrationReport PlatformCalibrationRun::run(const PlatformCalibrationOptions& options) {
    PlatformCalibrationReport report;
    elapsedS_ = 0.0;
    Vec6 offsetM = Vec6::Zero();  // each leg's jogs so far
    const auto finish = [&](const std::string& why) {
        report.reason = why;
        report.durationS = elapsedS_;
        (void)feedTarget_.deactivate();
        return report;
    };
    const auto fail = [&](const std::string& why) {
        // The legs go back to where they started whatever stopped the run (jogs need no
        // tracker); if that fails too, the reason says so.
        std::string back;
        if (controller_.supervisor().state() == SupervisorState::Homed &&
            !returnLegs(offsetM, options, back))
            return finish(why + "; the legs were not returned: " + back);
        return finish(why);
    };
    if (!(options.poses >= 7) || !(options.legStepM > 0.0) ||
        !(options.legSpanM >= options.legStepM) || !(options.settleS >= 0.0) ||
        !(options.averageS > 0.0) || !(options.jogTimeoutS > 0.0)) {
        report.reason = "options: at least 7 poses, 0 < step <= span, settle >= 0, average > 0";
        return report;
    }
    if (controller_.supervisor().state() != SupervisorState::Homed) {
        report.reason = std::string("the platform calibrates only when Homed (now ") +
                        toString(controller_.supervisor().state()) + ")";
        return report;
    }
    for (devices::Result r : {feedTarget_.configure(), feedTarget_.activate()}) {
        if (!r.ok()) return fail(std::string("feed target: ") + r.reason.c_str());
    }
    // Homing ends with the legs' move to the home pose; the first pose is taken there.
    for (double t = 0.0; controller_.movingToHome(); t += periodS_) {
        if (t > options.jogTimeoutS) return fail("the platform did not reach its home pose");
        cycle_();
        elapsedS_ += periodS_;
    }

    for (int k = 0; k < options.poses; ++k) {
        if (k > 0) {
            const int leg = (k - 1) % kLegCount;
            int direction = patternDirection(k, leg);
            if (std::abs(offsetM[leg] + direction * options.legStepM) > options.legSpanM + 1e-9)
                direction = -direction;
            std::string why;
            if (!jogLeg(leg, direction * options.legStepM, options.jogSpeedFraction,
                        options.jogTimeoutS, why)) {
                ++report.jogsRefused;
                direction = -direction;
                std::string again;
                if (std::abs(offsetM[leg] + direction * options.legStepM) >
                        options.legSpanM + 1e-9 ||
                    !jogLeg(leg, direction * options.legStepM, options.jogSpeedFraction,
                            options.jogTimeoutS, again))
                    return fail("pose " + std::to_string(k) + ": " + why +
                                (again.empty() ? "" : "; the other way: " + again));
            }
            offsetM[leg] += direction * options.legStepM;
        }
        waitS(options.settleS);
        const Averages a = average(options.averageS);
        if (!a.ok) return fail("pose " + std::to_string(k) + ": " + a.reason);
        report.poses.push_back(a.pose);
    }
    std::string back;
    if (!returnLegs(offsetM, options, back)) return finish(back);
    (void)feedTarget_.deactivate();

    StewartConfig stewart = config_.stewart;
    stewart.clearCalibration();
    const StewartGeometry layout = StewartGeometry::fromConfig(stewart);
    report.fit = calibrateStewartJoints(layout, report.poses, options.fit);
    report.durationS = elapsedS_;
    if (report.fit.status != CalibrationResult::Status::Ok) {
        report.reason = std::string("fit: ") + report.fit.reason;
        return report;
    }
    // The configuration takes corrections up to 5 mm (stewart.calibration): more is a target
    // mounted elsewhere than the feed, or a different machine, not a calibration.
    constexpr double kLargestCorrectionM = 0.005;
    for (int i = 0; i < kLegCount; ++i) {
        const double largest =
            std::max(report.fit.baseJointCorrectionM[i].cwiseAbs().maxCoeff(),
                     report.fit.platformJointCorrectionM[i].cwiseAbs().maxCoeff());
        if (largest > kLargestCorrectionM) {
            char text[160];
            std::snprintf(text, sizeof text,
                          "leg %d's joints would move by %.1f mm, more than the 5 mm a "
                          "calibration may correct: is the feed target on the feed?",
                          i + 1, 1e3 * largest);
            report.reason = text;
            return report;
        }
    }
    stewart.setCalibration(report.fit.baseJointCorrectionM, report.fit.platformJointCorrectionM);
    const StewartGeometry corrected = StewartGeometry::fromConfig(stewart);
    const Vec6& start = report.poses.front().legLengthsM;
    const StewartFkResult before = forwardKinematics(layout, start, layout.homePose);
    const StewartFkResult after = forwardKinematics(corrected, start, layout.homePose);
    if (before.status == StewartFkResult::Status::Ok &&
        after.status == StewartFkResult::Status::Ok) {
        const Transform a = poseToTransform(before.pose), b = poseToTransform(after.pose);
        report.startShiftMm = 1e3 * (b.translation() - a.translation()).norm();
        report.startTiltArcmin =
            kArcminPerRad * Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
    }
    report.ok = true;
    return report;
}

}  // namespace m3
