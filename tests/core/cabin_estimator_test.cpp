// The cabin estimator (DESIGN §3.8): exact on polynomials it models, a prediction over the
// tracker's latency at least five times better than the raw latest sample on a swinging cabin,
// outliers rejected without disturbing the estimate, stale and frozen data flagged, and a
// clean restart after a dropout. Truth comes from the analytic motions below.
#include "core/runtime/CabinEstimator.hpp"

#include "core/config/ConfigLoader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <new>
#include <random>

#include "core/stewart/RotationMath.hpp"
#include "tests/core/AllocationCounter.hpp"

namespace m3 {
namespace {

using stewart_detail::expRotation;

constexpr double kRateHz = 330.0;
constexpr double kDt = 1.0 / kRateHz;
constexpr double kArcsec = kPi / (180.0 * 3600.0);

/// The cabin's true pose as a function of time.
using Motion = std::function<Transform(double)>;

TrackerSample sampleAt(std::uint64_t sequence, double t, const Transform& pose) {
    TrackerSample s;
    s.sequence = sequence;
    s.timestampS = t;
    s.locked = true;
    s.pose = pose;
    return s;
}

double angleBetween(const Mat3& a, const Mat3& b) {
    return rotationAngleBetween(a, b);
}

/// The swinging cabin of the acceptance test: 5 cm at 0.2 Hz in x and y (a quarter period
/// apart), 1 cm in z, and a 1 degree wobble about a tilted axis, over a 20 degree yaw.
Transform swingingCabin(double t) {
    const double w = 2.0 * kPi * 0.2;
    Transform pose = Transform::Identity();
    pose.translation() =
        Vec3(0.05 * std::sin(w * t), 0.05 * std::cos(w * t), 13.0 + 0.01 * std::sin(w * t + 0.3));
    const Vec3 axis = Vec3(1.0, 0.5, 0.2).normalized();
    pose.linear() = expRotation(axis * degToRad(1.0) * std::sin(w * t + 1.0)) *
                    rotationXYZ(0.0, 0.0, degToRad(20.0));
    return pose;
}

struct NoisyTracker {
    std::mt19937 random{2024};
    std::normal_distribution<double> unit{0.0, 1.0};
    double positionSigmaM = 5e-6;
    double orientationSigmaRad = 3.0 * kArcsec;

    Transform measure(const Transform& truth) {
        Transform m = truth;
        m.translation() += positionSigmaM * Vec3(unit(random), unit(random), unit(random));
        const Vec3 tilt = orientationSigmaRad * Vec3(unit(random), unit(random), unit(random));
        m.linear() = expRotation(tilt) * truth.linear();
        return m;
    }
};

struct Errors {
    double predictedRmsM = 0.0, rawRmsM = 0.0;
    double predictedRmsRad = 0.0, rawRmsRad = 0.0;
    double predictedMaxM = 0.0;
};

/// Runs the estimator on `motion` sampled at 330 Hz with tracker noise and compares, at
/// now = measurement + latency, the prediction and the raw latest sample with the truth.
Errors runLatencyComparison(const CabinEstimatorSettings& settings, double latencyS,
                            double durationS, unsigned seed = 2024) {
    CabinEstimator estimator(settings);
    NoisyTracker tracker;
    tracker.random.seed(seed);
    Errors e;
    int n = 0;
    for (int k = 0; k * kDt < durationS; ++k) {
        const double t = k * kDt;
        const Transform measured = tracker.measure(swingingCabin(t));
        estimator.update(sampleAt(static_cast<std::uint64_t>(k), t, measured));
        if (t < 1.0) continue;  // settle
        const double now = t + latencyS;
        const Transform truth = swingingCabin(now);
        CabinPrediction p;
        EXPECT_TRUE(estimator.predict(now, p));
        const double ep = (p.pose.translation() - truth.translation()).norm();
        const double er = (measured.translation() - truth.translation()).norm();
        const double ap = angleBetween(p.pose.linear(), truth.linear());
        const double ar = angleBetween(measured.linear(), truth.linear());
        e.predictedRmsM += ep * ep;
        e.rawRmsM += er * er;
        e.predictedRmsRad += ap * ap;
        e.rawRmsRad += ar * ar;
        e.predictedMaxM = std::max(e.predictedMaxM, ep);
        ++n;
    }
    // Clean data: no sample may be mistaken for an outlier.
    EXPECT_EQ(estimator.stats().rejected, 0u);
    EXPECT_EQ(estimator.stats().reinitialisations, 0u);
    e.predictedRmsM = std::sqrt(e.predictedRmsM / n);
    e.rawRmsM = std::sqrt(e.rawRmsM / n);
    e.predictedRmsRad = std::sqrt(e.predictedRmsRad / n);
    e.rawRmsRad = std::sqrt(e.rawRmsRad / n);
    return e;
}

// The acceptance figure: 0.2 Hz / 5 cm motion, 330 Hz, 5 µm noise, 5 ms latency.
TEST(CabinEstimator, PredictionBeatsTheRawSampleFivefold) {
    const Errors e = runLatencyComparison(CabinEstimatorSettings{}, 0.005, 21.0);
    // The raw sample lags by the latency: |v| * 5 ms. The x-y motion is a circle, |v| =
    // 2 pi 0.2 Hz * 5 cm = 62.8 mm/s throughout, and z adds 12.6 mm/s amplitude (8.9 RMS), so
    // sqrt(62.8^2 + 8.9^2) mm/s * 5 ms = 0.317 mm RMS (hand estimate).
    EXPECT_GT(e.rawRmsM, 0.30e-3);
    EXPECT_LT(e.rawRmsM, 0.33e-3);
    EXPECT_LE(5.0 * e.predictedRmsM, e.rawRmsM)
        << "predicted " << e.predictedRmsM * 1e6 << " um, raw " << e.rawRmsM * 1e6 << " um";
    EXPECT_LE(5.0 * e.predictedRmsRad, e.rawRmsRad) << "predicted " << e.predictedRmsRad / kArcsec
                                                    << "\", raw " << e.rawRmsRad / kArcsec << "\"";
    // And never far off: the peak stays within the tracker's own noise scale.
    EXPECT_LT(e.predictedMaxM, 30e-6);
    RecordProperty("predicted_rms_um", std::to_string(e.predictedRmsM * 1e6));
    RecordProperty("raw_rms_um", std::to_string(e.rawRmsM * 1e6));
    std::printf(
        "latency 5 ms: predicted %.2f um / %.2f arcsec RMS, raw sample %.1f um / %.1f arcsec\n",
        e.predictedRmsM * 1e6, e.predictedRmsRad / kArcsec, e.rawRmsM * 1e6, e.rawRmsRad / kArcsec);
}

// The same with other noise draws and a longer delay (latency plus a control cycle): the
// margin is not an accident of one seed, and no clean sample is ever rejected.
TEST(CabinEstimator, PredictionHoldsOverSeedsAndDelays) {
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
        for (double delayS : {0.005, 0.005 + kDt}) {
            const Errors e = runLatencyComparison(CabinEstimatorSettings{}, delayS, 11.0, seed);
            EXPECT_LE(5.0 * e.predictedRmsM, e.rawRmsM) << seed << " " << delayS;
            EXPECT_LE(5.0 * e.predictedRmsRad, e.rawRmsRad) << seed << " " << delayS;
        }
    }
}

// The header's reason for the constant-acceleration model: a constant-velocity filter of the
// same bandwidth lags an accelerating cabin by about a / w^2 (80 µm here), the other not.
TEST(CabinEstimator, ConstantAccelerationModelBeatsConstantVelocityOnASwing) {
    CabinEstimatorSettings cv;
    cv.model = EstimatorModel::ConstantVelocity;
    const Errors ca = runLatencyComparison(CabinEstimatorSettings{}, 0.005, 11.0);
    const Errors cvErrors = runLatencyComparison(cv, 0.005, 11.0);
    EXPECT_LT(3.0 * ca.predictedRmsM, cvErrors.predictedRmsM);
    // a / w^2 with a = (2 pi 0.2)^2 * 5 cm and w = 2 pi 5 Hz: 80 µm at the peak of the swing.
    EXPECT_GT(cvErrors.predictedMaxM, 40e-6);
}

// A quadratic in time (position) and a rotation about a fixed axis with a quadratic angle are
// what the constant-acceleration model describes: from the third sample on, the prediction
// is exact, whatever the (zero) initial rates.
TEST(CabinEstimator, ExactOnTheMotionItModels) {
    const Vec3 p0(1.0, -2.0, 13.0), v0(0.03, -0.01, 0.002), a0(-0.2, 0.1, 0.05);
    const Vec3 axis = Vec3(0.3, -0.2, 0.9).normalized();
    const Mat3 r0 = rotationXYZ(0.01, -0.02, 0.5);
    const auto truth = [&](double t) {
        Transform pose = Transform::Identity();
        pose.translation() = p0 + v0 * t + 0.5 * a0 * t * t;
        pose.linear() = expRotation(axis * (0.02 * t + 0.5 * 0.3 * t * t)) * r0;
        return pose;
    };
    CabinEstimator estimator;
    for (int k = 0; k < 40; ++k) {
        const double t = k * kDt;
        estimator.update(sampleAt(k, t, truth(t)));
        if (k < 2) continue;
        CabinPrediction p;
        ASSERT_TRUE(estimator.predict(t + 0.007, p));
        const Transform expected = truth(t + 0.007);
        EXPECT_LT((p.pose.translation() - expected.translation()).norm(), 1e-10) << k;
        EXPECT_LT(angleBetween(p.pose.linear(), expected.linear()), 1e-10) << k;
        EXPECT_LT((p.velocityMPerS - (v0 + a0 * (t + 0.007))).norm(), 1e-7) << k;
    }
    // The constant-velocity model is exact on straight lines from its second sample.
    CabinEstimatorSettings cvSettings;
    cvSettings.model = EstimatorModel::ConstantVelocity;
    CabinEstimator cvEstimator(cvSettings);
    for (int k = 0; k < 20; ++k) {
        const double t = k * kDt;
        Transform pose = Transform::Identity();
        pose.translation() = p0 + v0 * t;
        pose.linear() = expRotation(axis * 0.02 * t) * r0;
        cvEstimator.update(sampleAt(k, t, pose));
        if (k < 1) continue;
        CabinPrediction p;
        ASSERT_TRUE(cvEstimator.predict(t + 0.01, p));
        EXPECT_LT((p.pose.translation() - (p0 + v0 * (t + 0.01))).norm(), 1e-10) << k;
        EXPECT_LT(angleBetween(p.pose.linear(), expRotation(axis * 0.02 * (t + 0.01)) * r0), 1e-10);
    }
}

/// Feeds the swinging cabin for `seconds`, calling `tamper` on each sample (which may change
/// it), and records the predictions 5 ms ahead.
std::vector<Vec3> predictionsWith(const std::function<void(int, TrackerSample&)>& tamper,
                                  std::vector<SampleVerdict>& verdicts, CabinEstimator& estimator,
                                  double seconds) {
    NoisyTracker tracker;
    std::vector<Vec3> out;
    for (int k = 0; k * kDt < seconds; ++k) {
        const double t = k * kDt;
        TrackerSample s = sampleAt(k, t, tracker.measure(swingingCabin(t)));
        tamper(k, s);
        verdicts.push_back(estimator.update(s));
        CabinPrediction p;
        estimator.predict(t + 0.005, p);
        out.push_back(p.pose.translation());
    }
    return out;
}

TEST(CabinEstimator, SingleOutlierIsRejectedAndDoesNotDisturbTheEstimate) {
    constexpr int kOutlier = 700;  // 2.1 s in: long settled
    std::vector<SampleVerdict> cleanVerdicts, dirtyVerdicts;
    CabinEstimator clean, dirty;
    const auto none = [](int, TrackerSample&) {};
    const auto outlier = [](int k, TrackerSample& s) {
        if (k == kOutlier) s.pose.translation().x() += 0.10;  // 10 cm
    };
    const std::vector<Vec3> a = predictionsWith(none, cleanVerdicts, clean, 4.0);
    const std::vector<Vec3> b = predictionsWith(outlier, dirtyVerdicts, dirty, 4.0);
    EXPECT_EQ(dirtyVerdicts[kOutlier], SampleVerdict::RejectedOutlier);
    EXPECT_EQ(dirty.stats().rejected, 1u);
    EXPECT_EQ(clean.stats().rejected, 0u);
    EXPECT_EQ(dirty.stats().reinitialisations, 0u);
    // Rejecting the sample costs one update: the estimates differ by less than the tracker's
    // noise (5 µm) -- an accepted 10 cm outlier would have moved them by alpha * 10 cm.
    double maxDifference = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k)
        maxDifference = std::max(maxDifference, (a[k] - b[k]).norm());
    EXPECT_LT(maxDifference, 5e-6);
}

TEST(CabinEstimator, OrientationOutlierIsRejected) {
    constexpr int kOutlier = 500;
    std::vector<SampleVerdict> verdicts;
    CabinEstimator estimator;
    const auto tilt = [](int k, TrackerSample& s) {
        if (k == kOutlier)
            s.pose.linear() = expRotation(Vec3(0.0, degToRad(0.5), 0.0)) * s.pose.linear();
    };
    predictionsWith(tilt, verdicts, estimator, 2.0);
    EXPECT_EQ(verdicts[kOutlier], SampleVerdict::RejectedOutlier);
    EXPECT_EQ(estimator.stats().rejected, 1u);
}

// A step that persists is the truth: after maxConsecutiveRejections rejections the filter
// starts again on it.
TEST(CabinEstimator, PersistentStepWithinTheJumpLimitReinitialisesAfterBoundedRejections) {
    constexpr int kStep = 600;
    std::vector<SampleVerdict> verdicts;
    CabinEstimator estimator;
    ASSERT_GT(estimator.settings().jumpLimitM, 0.0015);
    const auto step = [](int k, TrackerSample& s) {
        if (k >= kStep) s.pose.translation().y() += 0.0015;
    };
    const std::vector<Vec3> predictions = predictionsWith(step, verdicts, estimator, 3.0);
    const int maxRejections = estimator.settings().maxConsecutiveRejections;
    for (int k = kStep; k < kStep + maxRejections; ++k)
        EXPECT_EQ(verdicts[k], SampleVerdict::RejectedOutlier) << k;
    EXPECT_EQ(verdicts[kStep + maxRejections], SampleVerdict::Initialised);
    EXPECT_EQ(estimator.stats().rejected, static_cast<std::uint64_t>(maxRejections));
    EXPECT_EQ(estimator.stats().reinitialisations, 1u);
    // Tracking the stepped cabin again half a second later.
    const int later = kStep + 165;
    const Vec3 truth = swingingCabin(later * kDt + 0.005).translation() + Vec3(0.0, 0.0015, 0.0);
    EXPECT_LT((predictions[later] - truth).norm(), 20e-6);
}

TEST(CabinEstimator, AStepBeyondTheJumpLimitIsNeverReLockedOnto) {
    // A 10 mm bias for 2 s on the swinging cabin (a tracker gone wrong while tracking):
    // rejected sample after sample however long it lasts, and the filter never re-initialises.
    constexpr int kFrom = 600, kTo = 1260;
    std::vector<SampleVerdict> verdicts;
    CabinEstimator estimator;
    const auto step = [](int k, TrackerSample& s) {
        if (k >= kFrom && k < kTo) s.pose.translation().y() += 0.010;
    };
    predictionsWith(step, verdicts, estimator, (kTo - 0.5) * kDt);
    ASSERT_EQ(verdicts.size(), static_cast<std::size_t>(kTo));
    for (int k = kFrom; k < kTo; ++k) {
        ASSERT_TRUE(verdicts[k] == SampleVerdict::RejectedOutlier ||
                    verdicts[k] == SampleVerdict::RejectedImplausible)
            << k << " " << toString(verdicts[k]);
    }
    EXPECT_EQ(verdicts[kTo - 1], SampleVerdict::RejectedImplausible);
    EXPECT_EQ(estimator.stats().reinitialisations, 0u);
    const TrackerHealth during = estimator.health((kTo - 1) * kDt);
    EXPECT_TRUE(during.stale);
    EXPECT_EQ(during.consecutiveRejections, kTo - kFrom);
    EXPECT_EQ(during.lastRejectCause, RejectCause::Jump);
    // Far from the prediction held since the bias began (the cabin swung on meanwhile).
    EXPECT_GT(during.lastRejectDistanceM, estimator.settings().jumpLimitM);
}

TEST(CabinEstimator, AfterABurstOfImpossibleDataTheHeldCabinIsReAcquired) {
    // The machine holds the cabin while the tracker is wrong; when its data come back to where
    // the cabin stands, the first sample within the jump limit is taken.
    constexpr int kFrom = 600, kTo = 1260;
    CabinEstimator estimator;
    NoisyTracker tracker;
    const Transform still = swingingCabin(0.0);
    SampleVerdict atReturn = SampleVerdict::Accepted;
    for (int k = 0; k < kTo + 100; ++k) {
        TrackerSample s = sampleAt(k, k * kDt, tracker.measure(still));
        if (k >= kFrom && k < kTo) s.pose.translation().x() += 0.010;
        const SampleVerdict v = estimator.update(s);
        if (k == kTo) atReturn = v;
    }
    EXPECT_EQ(atReturn, SampleVerdict::Initialised);
    EXPECT_EQ(estimator.stats().reinitialisations, 1u);
    CabinPrediction p;
    ASSERT_TRUE(estimator.predict((kTo + 99) * kDt, p));
    EXPECT_LT((p.pose.translation() - still.translation()).norm(), 20e-6);
}

TEST(CabinEstimator, ImpossibleSamplesAreRejectedWhateverTheState) {
    CabinEstimator estimator(CabinEstimatorSettings::fromConfig(
        loadConfig(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml")));
    TrackerSample far = sampleAt(1, 0.0, swingingCabin(0.0));
    far.pose.translation() = Vec3::Constant(1e6);  // a thousand kilometres off
    EXPECT_EQ(estimator.update(far), SampleVerdict::RejectedImplausible);
    TrackerSample scaled = sampleAt(2, kDt, swingingCabin(kDt));
    scaled.pose.linear() *= 2.0;  // no rotation
    EXPECT_EQ(estimator.update(scaled), SampleVerdict::RejectedImplausible);
    EXPECT_FALSE(estimator.health(kDt).hasData);  // nothing taken: never initialised on them
    EXPECT_EQ(estimator.health(kDt).lastRejectCause, RejectCause::NotARotation);
    EXPECT_EQ(estimator.update(sampleAt(3, 2 * kDt, swingingCabin(2 * kDt))),
              SampleVerdict::Initialised);
    far.sequence = 4;
    far.timestampS = 3 * kDt;
    EXPECT_EQ(estimator.update(far), SampleVerdict::RejectedImplausible);
    EXPECT_EQ(estimator.health(3 * kDt).lastRejectCause, RejectCause::OutsideWorkspace);
}

TEST(CabinEstimator, StaleDetection) {
    CabinEstimator estimator;
    TrackerHealth h = estimator.health(0.0);
    EXPECT_FALSE(h.hasData);
    EXPECT_TRUE(h.stale);
    EXPECT_EQ(h.ageS, HUGE_VAL);
    CabinPrediction p;
    EXPECT_FALSE(estimator.predict(0.0, p));
    for (int k = 0; k <= 100; ++k) estimator.update(sampleAt(k, k * kDt, swingingCabin(k * kDt)));
    const double last = 100 * kDt;
    h = estimator.health(last + 0.004);
    EXPECT_TRUE(h.hasData);
    EXPECT_TRUE(h.locked);
    EXPECT_FALSE(h.stale);
    EXPECT_NEAR(h.ageS, 0.004, 1e-12);
    h = estimator.health(last + 0.049);
    EXPECT_FALSE(h.stale);
    h = estimator.health(last + 0.051);  // staleAgeS = 0.05
    EXPECT_TRUE(h.stale);
    EXPECT_NEAR(h.ageS, 0.051, 1e-12);
    // Samples that bring nothing new (same sequence, or no lock) do not refresh the age.
    estimator.update(sampleAt(100, last + 0.02, swingingCabin(last + 0.02)));
    TrackerSample unlocked = sampleAt(101, last + 0.03, swingingCabin(last + 0.03));
    unlocked.locked = false;
    EXPECT_EQ(estimator.update(unlocked), SampleVerdict::IgnoredUnlocked);
    h = estimator.health(last + 0.06);
    EXPECT_TRUE(h.stale);
    EXPECT_FALSE(h.locked);
}

TEST(CabinEstimator, FrozenDetection) {
    CabinEstimator estimator;
    NoisyTracker tracker;
    int k = 0;
    for (; k < 100; ++k)
        estimator.update(sampleAt(k, k * kDt, tracker.measure(swingingCabin(k * kDt))));
    EXPECT_EQ(estimator.health(k * kDt).repeatedSamples, 0);
    // The tracker keeps counting but repeats its last pose, bit for bit.
    const Transform stuck = tracker.measure(swingingCabin(k * kDt));
    const int frozenAfter = estimator.settings().frozenSamples;
    for (int r = 0; r <= frozenAfter; ++r, ++k) {
        estimator.update(sampleAt(k, k * kDt, stuck));
        const TrackerHealth h = estimator.health(k * kDt);
        EXPECT_EQ(h.repeatedSamples, r);
        EXPECT_EQ(h.frozen, r >= frozenAfter) << r;
        EXPECT_FALSE(h.stale);  // fresh time stamps: only the frozen check catches it
    }
    // One live sample clears it.
    estimator.update(sampleAt(k, k * kDt, tracker.measure(swingingCabin(k * kDt))));
    EXPECT_FALSE(estimator.health(k * kDt).frozen);
    EXPECT_EQ(estimator.health(k * kDt).repeatedSamples, 0);
}

// A long dropout (beam broken for a second while the cabin swings on) ends in a fresh start at
// the new position, not in a run of rejected "outliers".
TEST(CabinEstimator, ReinitialisesAfterALongDropout) {
    CabinEstimator estimator;
    NoisyTracker tracker;
    std::vector<SampleVerdict> verdicts;
    const int dropoutStart = 500, dropoutEnd = 830;  // 1 s without lock
    double errorAfter = 0.0;
    for (int k = 0; k < 1300; ++k) {
        const double t = k * kDt;
        TrackerSample s = sampleAt(k, t, tracker.measure(swingingCabin(t)));
        if (k >= dropoutStart && k < dropoutEnd) s.locked = false;
        verdicts.push_back(estimator.update(s));
        if (k == dropoutEnd - 1) {
            EXPECT_TRUE(estimator.health(t).stale);
        }
        if (k > dropoutEnd + 165) {  // half a second after the beam came back
            CabinPrediction p;
            estimator.predict(t + 0.005, p);
            errorAfter = std::max(
                errorAfter, (p.pose.translation() - swingingCabin(t + 0.005).translation()).norm());
        }
    }
    EXPECT_EQ(verdicts[dropoutEnd], SampleVerdict::Initialised);
    EXPECT_EQ(estimator.stats().reinitialisations, 1u);
    EXPECT_EQ(estimator.stats().rejected, 0u);
    EXPECT_LT(errorAfter, 20e-6);
    EXPECT_FALSE(estimator.health(1299 * kDt).stale);
}

TEST(CabinEstimator, IgnoresDuplicatesOutOfOrderUnlockedAndNonFinite) {
    CabinEstimator estimator;
    const Transform pose = swingingCabin(0.0);
    EXPECT_EQ(estimator.update(sampleAt(10, 1.0, pose)), SampleVerdict::Initialised);
    EXPECT_EQ(estimator.update(sampleAt(10, 1.0, pose)), SampleVerdict::IgnoredDuplicate);
    EXPECT_EQ(estimator.update(sampleAt(9, 0.99, pose)), SampleVerdict::IgnoredOutOfOrder);
    EXPECT_EQ(estimator.update(sampleAt(11, 1.0, pose)), SampleVerdict::IgnoredOutOfOrder);  // time
    Transform bad = pose;
    bad.translation().x() = NAN;
    EXPECT_EQ(estimator.update(sampleAt(12, 1.01, bad)), SampleVerdict::IgnoredNonFinite);
    TrackerSample unlocked = sampleAt(13, 1.02, bad);  // the tracker's NaN pose without lock
    unlocked.locked = false;
    EXPECT_EQ(estimator.update(unlocked), SampleVerdict::IgnoredUnlocked);
    EXPECT_EQ(estimator.update(sampleAt(16, 1.03, pose)), SampleVerdict::Accepted);
    EXPECT_EQ(estimator.stats().ignored, 5u);
    EXPECT_EQ(estimator.stats().accepted, 2u);
    EXPECT_EQ(estimator.stats().lostSamples, 2u);  // 14 and 15 never arrived
    CabinPrediction p;
    ASSERT_TRUE(estimator.predict(1.04, p));
    EXPECT_TRUE(p.pose.matrix().allFinite());
}

TEST(CabinEstimator, HorizonIsClamped) {
    CabinEstimator estimator;
    for (int k = 0; k < 10; ++k) {
        Transform pose = Transform::Identity();
        pose.translation() = Vec3(0.01 * k * kDt, 0.0, 13.0);  // 1 cm/s
        estimator.update(sampleAt(k, k * kDt, pose));
    }
    CabinPrediction p;
    ASSERT_TRUE(estimator.predict(9 * kDt + 1.0, p));
    EXPECT_TRUE(p.horizonClamped);
    EXPECT_DOUBLE_EQ(p.horizonS, estimator.settings().maxHorizonS);
    EXPECT_NEAR(p.pose.translation().x(), 0.01 * (9 * kDt + 0.05), 1e-9);
}

TEST(CabinEstimator, ResetForgetsEverything) {
    CabinEstimator estimator;
    for (int k = 0; k < 10; ++k) estimator.update(sampleAt(k, k * kDt, swingingCabin(k * kDt)));
    estimator.reset();
    EXPECT_FALSE(estimator.health(1.0).hasData);
    EXPECT_EQ(estimator.stats().accepted, 0u);
    EXPECT_EQ(estimator.update(sampleAt(0, 0.0, swingingCabin(0.0))), SampleVerdict::Initialised);
}

TEST(CabinEstimator, FromDeviceSample) {
    devices::PoseSample d;
    d.sequence = 7;
    d.timestampS = 2.5;
    d.lock = devices::TrackerLock::Locked;
    d.positionM = Vec3(1.0, 2.0, 3.0);
    d.rotation = rotationXYZ(0.1, 0.2, 0.3);
    const TrackerSample s = TrackerSample::fromDevice(d);
    EXPECT_EQ(s.sequence, 7u);
    EXPECT_EQ(s.timestampS, 2.5);
    EXPECT_TRUE(s.locked);
    EXPECT_EQ(s.pose.translation(), d.positionM);
    EXPECT_EQ(s.pose.linear(), d.rotation);
    d.lock = devices::TrackerLock::BeamBroken;
    EXPECT_FALSE(TrackerSample::fromDevice(d).locked);
    // Tracker accuracy from the configuration: 3 arc seconds.
    const CabinEstimatorSettings settings = CabinEstimatorSettings::fromConfig(Config{});
    EXPECT_NEAR(settings.orientationSigmaRad, 3.0 * kArcsec, 1e-15);
    EXPECT_EQ(settings.positionSigmaM, 5e-6);
}

TEST(CabinEstimator, UpdatePredictAndHealthDoNotAllocate) {
    CabinEstimator estimator;
    NoisyTracker tracker;
    std::vector<TrackerSample> samples;
    for (int k = 0; k < 2000; ++k)
        samples.push_back(sampleAt(k, k * kDt, tracker.measure(swingingCabin(k * kDt))));
    samples[900].pose.translation().x() += 0.1;  // an outlier on the way
    const long before = gAllocations;
    CabinPrediction p;
    double sum = 0.0;
    for (const TrackerSample& s : samples) {
        estimator.update(s);
        estimator.predict(s.timestampS + 0.005, p);
        sum += estimator.health(s.timestampS + 0.005).ageS + p.pose.translation().x();
    }
    EXPECT_EQ(gAllocations - before, 0);
    EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace m3
