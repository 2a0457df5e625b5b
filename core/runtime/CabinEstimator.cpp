#include "core/runtime/CabinEstimator.hpp"

#include <algorithm>
#include <cmath>

#include "core/stewart/RotationMath.hpp"

namespace m3 {
namespace {

using stewart_detail::expRotation;

/// Rotation vector of a rotation well away from pi (here: innovations and small steps),
/// accurate down to the smallest angles: sin(angle) * axis from the skew part, then scaled.
Vec3 logRotation(const Mat3& r) {
    const Vec3 sinAxis(0.5 * (r(2, 1) - r(1, 2)), 0.5 * (r(0, 2) - r(2, 0)),
                       0.5 * (r(1, 0) - r(0, 1)));
    const double s = sinAxis.norm();
    const double c = 0.5 * (r.trace() - 1.0);
    const double angle = std::atan2(s, c);
    if (s < 1e-12) return sinAxis;  // angle == s to within 1e-24
    return sinAxis * (angle / s);
}

double maxAbs(const Vec3& v) {
    return v.cwiseAbs().maxCoeff();
}

}  // namespace

CabinEstimatorSettings CabinEstimatorSettings::fromConfig(const Config& config) {
    CabinEstimatorSettings s;
    s.bandwidthHz = config.compensation.estimatorBandwidthHz;
    s.positionSigmaM = config.tracker.positionAccuracyM;
    s.orientationSigmaRad = degToRad(config.tracker.orientationAccuracyArcsec / 3600.0);
    s.staleAgeS = config.devices.poseTracker.watchdogS;
    // The cabin hangs inside the towers' circle, between the ground and the tower tops.
    const double radiusM = 0.5 * config.towers.circleDiameterM;
    s.workspaceMinM = Vec3(-radiusM, -radiusM, -radiusM);
    s.workspaceMaxM = Vec3(radiusM, radiusM, config.towers.heightM);
    s.jumpLimitM = config.supervision.trackerJumpLimitM;
    // The same jump at the cabin's rim (its radius as the lever arm).
    s.jumpLimitRad = config.supervision.trackerJumpLimitM / (0.5 * config.cabin.diameterM);
    s.maxAccelMPerS2 = config.supervision.cabinMaxAccelMPerS2;
    return s;
}

const char* toString(RejectCause cause) {
    switch (cause) {
        case RejectCause::None:
            return "none";
        case RejectCause::Outlier:
            return "outlier";
        case RejectCause::Jump:
            return "farther from the predicted cabin than it can move";
        case RejectCause::OutsideWorkspace:
            return "outside the workspace";
        case RejectCause::NotARotation:
            return "orientation not a rotation";
        case RejectCause::NotFinite:
            return "not finite";
    }
    return "unknown";
}

TrackerSample TrackerSample::fromDevice(const devices::PoseSample& sample) {
    TrackerSample out;
    out.sequence = sample.sequence;
    out.timestampS = sample.timestampS;
    out.locked = sample.lock == devices::TrackerLock::Locked;
    out.pose.linear() = sample.rotation;
    out.pose.translation() = sample.positionM;
    return out;
}

const char* toString(SampleVerdict verdict) {
    switch (verdict) {
        case SampleVerdict::Accepted:
            return "accepted";
        case SampleVerdict::Initialised:
            return "initialised";
        case SampleVerdict::RejectedOutlier:
            return "rejected outlier";
        case SampleVerdict::RejectedImplausible:
            return "rejected: physically impossible";
        case SampleVerdict::IgnoredUnlocked:
            return "ignored: not locked";
        case SampleVerdict::IgnoredDuplicate:
            return "ignored: duplicate";
        case SampleVerdict::IgnoredOutOfOrder:
            return "ignored: out of order";
        case SampleVerdict::IgnoredNonFinite:
            return "ignored: not finite";
    }
    return "unknown";
}

CabinEstimator::CabinEstimator(const CabinEstimatorSettings& settings) : settings_(settings) {}

void CabinEstimator::reset() {
    const CabinEstimator fresh(settings_);
    *this = fresh;
}

CabinEstimator::Gains CabinEstimator::gainsFor(double dtS, bool& fadingChosen) const {
    const double theta = std::exp(-2.0 * kPi * settings_.bandwidthHz * dtS);
    const double n = static_cast<double>(samplesSinceInit_);
    Gains fadingGains;
    Gains expandingGains;
    if (settings_.model == EstimatorModel::ConstantAcceleration) {
        fadingGains.alpha = 1.0 - theta * theta * theta;
        fadingGains.beta = 1.5 * (1.0 - theta * theta) * (1.0 - theta);
        fadingGains.gamma = 0.5 * (1.0 - theta) * (1.0 - theta) * (1.0 - theta);
        const double d = (n + 1.0) * (n + 2.0) * (n + 3.0);
        expandingGains.alpha = 3.0 * (3.0 * n * n + 3.0 * n + 2.0) / d;
        expandingGains.beta = 18.0 * (2.0 * n + 1.0) / d;
        expandingGains.gamma = 30.0 / d;
    } else {
        fadingGains.alpha = 1.0 - theta * theta;
        fadingGains.beta = (1.0 - theta) * (1.0 - theta);
        const double d = (n + 1.0) * (n + 2.0);
        expandingGains.alpha = 2.0 * (2.0 * n + 1.0) / d;
        expandingGains.beta = 6.0 / d;
    }
    fadingChosen = fading_ || fadingGains.alpha >= expandingGains.alpha;
    return fadingChosen ? fadingGains : expandingGains;
}

bool CabinEstimator::consistentWithPrediction(const TrackerSample& sample, bool overGap) {
    double gapS = sample.timestampS - stateTimeS_;
    if (!overGap) gapS = std::min(gapS, settings_.maxHorizonS);
    const Vec3 position = position_ + velocity_ * gapS + 0.5 * acceleration_ * gapS * gapS;
    const Mat3 rotation =
        expRotation(angularVelocity_ * gapS + 0.5 * angularAcceleration_ * gapS * gapS) * rotation_;
    const double slack = 0.5 * settings_.maxAccelMPerS2 * gapS * gapS;
    const double distanceM = (sample.pose.translation() - position).norm();
    const double angleRad = logRotation(sample.pose.linear() * rotation.transpose()).norm();
    lastRejectDistanceM_ = distanceM;
    // The same slack at the cabin's rim for the orientation (jumpLimitRad is set that way).
    const double rimM = settings_.jumpLimitM / settings_.jumpLimitRad;
    return distanceM <= settings_.jumpLimitM + slack &&
           angleRad <= settings_.jumpLimitRad + slack / rimM;
}

SampleVerdict CabinEstimator::reject(const TrackerSample& sample, SampleVerdict verdict,
                                     RejectCause cause) {
    const double t = std::isfinite(sample.timestampS) ? sample.timestampS : stateTimeS_;
    if (rejectStreak_ == 0) rejectingSinceS_ = t;
    lastRejectedS_ = t;
    ++rejectStreak_;
    lastRejectCause_ = cause;
    if (verdict == SampleVerdict::RejectedImplausible) ++stats_.rejected;
    repeatedSamples_ = 0;
    return verdict;
}

void CabinEstimator::initialise(const TrackerSample& sample) {
    rejectStreak_ = 0;
    initialised_ = true;
    stateTimeS_ = sample.timestampS;
    position_ = sample.pose.translation();
    velocity_.setZero();
    acceleration_.setZero();
    rotation_ = sample.pose.linear();
    angularVelocity_.setZero();
    angularAcceleration_.setZero();
    samplesSinceInit_ = 1;  // the expanding-memory filter's n = 0 was this sample
    fading_ = false;
    meanSquareInnovationM2_ = settings_.positionSigmaM * settings_.positionSigmaM;
    meanSquareInnovationRad2_ = settings_.orientationSigmaRad * settings_.orientationSigmaRad;
    stats_.consecutiveRejections = 0;
    stats_.accepted += 1;
}

SampleVerdict CabinEstimator::update(const TrackerSample& sample) {
    if (haveSequence_ && sample.sequence == lastSequence_) {
        ++stats_.ignored;
        return SampleVerdict::IgnoredDuplicate;
    }
    if (haveSequence_ && sample.sequence < lastSequence_) {
        ++stats_.ignored;
        return SampleVerdict::IgnoredOutOfOrder;
    }
    if (haveSequence_) stats_.lostSamples += sample.sequence - lastSequence_ - 1;
    haveSequence_ = true;
    lastSequence_ = sample.sequence;
    lastLocked_ = sample.locked;
    if (!sample.locked) {
        ++stats_.ignored;
        repeatedSamples_ = 0;
        havePreviousPose_ = false;
        return SampleVerdict::IgnoredUnlocked;
    }
    if (!std::isfinite(sample.timestampS) || !sample.pose.matrix().allFinite()) {
        ++stats_.ignored;
        lastRejectDistanceM_ = 0.0;
        reject(sample, SampleVerdict::IgnoredNonFinite, RejectCause::NotFinite);
        return SampleVerdict::IgnoredNonFinite;
    }
    if (initialised_ && !(sample.timestampS > stateTimeS_)) {
        ++stats_.ignored;
        return SampleVerdict::IgnoredOutOfOrder;
    }
    // Physically possible at all, whatever the filter's state.
    const Vec3 position = sample.pose.translation();
    if ((position.array() < settings_.workspaceMinM.array()).any() ||
        (position.array() > settings_.workspaceMaxM.array()).any()) {
        lastRejectDistanceM_ = position.norm();
        return reject(sample, SampleVerdict::RejectedImplausible, RejectCause::OutsideWorkspace);
    }
    const Mat3& r = sample.pose.linear();
    if ((r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
        r.determinant() < 0) {
        lastRejectDistanceM_ = 0.0;
        return reject(sample, SampleVerdict::RejectedImplausible, RejectCause::NotARotation);
    }

    // Frozen output: the same pose, to the bit, under a new sequence number.
    if (havePreviousPose_ && sample.pose.matrix() == previousPose_.matrix())
        ++repeatedSamples_;
    else
        repeatedSamples_ = 0;
    previousPose_ = sample.pose;
    havePreviousPose_ = true;

    if (!initialised_) {
        initialise(sample);
        return SampleVerdict::Initialised;
    }
    if (sample.timestampS - stateTimeS_ > settings_.reinitGapS) {
        // Long since the last accepted sample. After a gap without data the cabin went on
        // moving unseen; after a streak of rejected data nothing is known to have moved it.
        const bool dataGap =
            rejectStreak_ == 0 || sample.timestampS - lastRejectedS_ > settings_.reinitGapS;
        if (!consistentWithPrediction(sample, dataGap))
            return reject(sample, SampleVerdict::RejectedImplausible, RejectCause::Jump);
        ++stats_.reinitialisations;
        initialise(sample);
        return SampleVerdict::Initialised;
    }

    const double dt = sample.timestampS - stateTimeS_;
    const bool accelerationModel = settings_.model == EstimatorModel::ConstantAcceleration;
    // Prediction to the sample's time.
    const Vec3 predictedPosition = position_ + velocity_ * dt + 0.5 * acceleration_ * dt * dt;
    const Vec3 predictedVelocity = velocity_ + acceleration_ * dt;
    const Mat3 predictedRotation =
        expRotation(angularVelocity_ * dt + 0.5 * angularAcceleration_ * dt * dt) * rotation_;
    const Vec3 predictedAngularVelocity = angularVelocity_ + angularAcceleration_ * dt;
    // Innovations.
    const Vec3 rp = sample.pose.translation() - predictedPosition;
    const Vec3 rr = logRotation(sample.pose.linear() * predictedRotation.transpose());

    const double sigmaP = std::max(settings_.positionSigmaM, std::sqrt(meanSquareInnovationM2_));
    const double sigmaR =
        std::max(settings_.orientationSigmaRad, std::sqrt(meanSquareInnovationRad2_));
    const double k = settings_.outlierSigmas;
    stats_.innovationSigmaM = sigmaP;
    stats_.innovationSigmaRad = sigmaR;
    // Running innovation RMS, once the predictions mean something (three samples fit the
    // quadratic). A rejected innovation counts as k sigma (Huber's clipping): a lone outlier
    // widens the gate a little for a moment, a growing model error (a cabin accelerating
    // harder than the filter follows) widens it quickly enough not to be taken for outliers.
    const auto updateInnovationRms = [&](double clipM, double clipRad) {
        if (samplesSinceInit_ < 3) return;
        const double w = 1.0 - std::exp(-dt / settings_.innovationAveragingS);
        meanSquareInnovationM2_ +=
            w * (std::min(rp.squaredNorm() / 3.0, clipM * clipM) - meanSquareInnovationM2_);
        meanSquareInnovationRad2_ +=
            w * (std::min(rr.squaredNorm() / 3.0, clipRad * clipRad) - meanSquareInnovationRad2_);
    };
    const bool gating =
        fading_ && sample.timestampS - fadingSinceS_ >= settings_.innovationAveragingS;
    if (gating && (maxAbs(rp) > k * sigmaP || maxAbs(rr) > k * sigmaR)) {
        if (stats_.consecutiveRejections >= settings_.maxConsecutiveRejections) {
            // The cabin really is elsewhere than the filter thinks, if it can be there.
            if (!consistentWithPrediction(sample, false))
                return reject(sample, SampleVerdict::RejectedImplausible, RejectCause::Jump);
            ++stats_.reinitialisations;
            initialise(sample);
            return SampleVerdict::Initialised;
        }
        updateInnovationRms(k * sigmaP, k * sigmaR);
        ++stats_.consecutiveRejections;
        ++stats_.rejected;
        lastRejectDistanceM_ = rp.norm();
        return reject(sample, SampleVerdict::RejectedOutlier, RejectCause::Outlier);
    }
    updateInnovationRms(HUGE_VAL, HUGE_VAL);
    stats_.consecutiveRejections = 0;
    rejectStreak_ = 0;

    bool fadingChosen = false;
    const Gains g = gainsFor(dt, fadingChosen);
    if (fadingChosen && !fading_) {  // for good: the expanding gains only fall further
        fading_ = true;
        fadingSinceS_ = sample.timestampS;
    }
    const double bOverDt = g.beta / dt;
    const double cOverDt2 = 2.0 * g.gamma / (dt * dt);
    position_ = predictedPosition + g.alpha * rp;
    velocity_ = predictedVelocity + bOverDt * rp;
    rotation_ = expRotation(g.alpha * rr) * predictedRotation;
    angularVelocity_ = predictedAngularVelocity + bOverDt * rr;
    if (accelerationModel) {
        acceleration_ += cOverDt2 * rp;
        angularAcceleration_ += cOverDt2 * rr;
    }
    stateTimeS_ = sample.timestampS;
    ++samplesSinceInit_;

    ++stats_.accepted;
    return SampleVerdict::Accepted;
}

bool CabinEstimator::predict(double timeS, CabinPrediction& out) const {
    if (!initialised_) return false;
    double tau = timeS - stateTimeS_;
    out.horizonClamped = std::abs(tau) > settings_.maxHorizonS || !std::isfinite(tau);
    if (out.horizonClamped) tau = tau < 0.0 ? -settings_.maxHorizonS : settings_.maxHorizonS;
    out.horizonS = tau;
    out.pose.translation() = position_ + velocity_ * tau + 0.5 * acceleration_ * tau * tau;
    out.pose.linear() =
        expRotation(angularVelocity_ * tau + 0.5 * angularAcceleration_ * tau * tau) * rotation_;
    out.velocityMPerS = velocity_ + acceleration_ * tau;
    out.angularVelocityRadPerS = angularVelocity_ + angularAcceleration_ * tau;
    return true;
}

TrackerHealth CabinEstimator::health(double nowS) const {
    TrackerHealth h;
    h.hasData = initialised_;
    h.locked = lastLocked_;
    h.ageS = initialised_ ? nowS - stateTimeS_ : HUGE_VAL;
    h.stale = !initialised_ || !(h.ageS <= settings_.staleAgeS);
    h.repeatedSamples = repeatedSamples_;
    h.frozen = repeatedSamples_ >= settings_.frozenSamples;
    h.consecutiveRejections = rejectStreak_;
    h.rejectingSinceS = rejectingSinceS_;
    h.lastRejectCause = lastRejectCause_;
    h.lastRejectDistanceM = lastRejectDistanceM_;
    return h;
}

}  // namespace m3
