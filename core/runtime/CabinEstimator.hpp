#pragma once
// Cabin pose estimator (DESIGN §3.8): filters the laser tracker's samples of the cabin pose and
// predicts the pose at the moment the leg command takes effect, so that the compensation
// cancels the cabin's motion over the tracker's latency and the control delay instead of
// chasing where the cabin was. Allocation-free, no exceptions: it runs in the control loop.
//
// Model and filter. Each of the six axes (x, y, z and the three components of a small rotation)
// is a polynomial in time tracked by a fading-memory alpha-beta-gamma filter, i.e. a
// steady-state Kalman filter of a constant-acceleration model whose three closed-loop poles
// sit together at z = exp(-2*pi*bandwidth*dt) (critically damped, Morrison's fading-memory
// polynomial filter). Gains for a sample interval dt, theta = exp(-2*pi*bandwidth*dt):
//     alpha = 1 - theta^3, beta = 1.5 (1 - theta^2)(1 - theta), gamma = 0.5 (1 - theta)^3,
//     x += alpha r, v += beta r / dt, a += 2 gamma r / dt^2    (r: innovation).
// A constant-velocity alpha-beta filter (alpha = 1 - theta^2, beta = (1 - theta)^2) is the
// other choice. Why constant acceleration: the cabin on its cables swings like a slow
// pendulum and vibrates smoothly, so over a few milliseconds its acceleration is what changes
// least. A constant-velocity filter lags a steadily accelerating cabin by about a / w^2
// (w = 2 pi bandwidth): for a 5 cm, 0.2 Hz swing (a = 79 mm/s^2) at 5 Hz bandwidth that is
// 80 µm, as much as the latency error it is meant to remove; the constant-acceleration filter
// follows constant acceleration without lag and errs only by the jerk, about j / w^3 = 3 µm
// there. The tracker's noise (5 µm, 3") is small, so the bandwidth can be high enough to
// follow the cabin's vibration: at the default 5 Hz the filter passes the pendulum modes
// (0.1 to 1 Hz; at 1 Hz the lag is about (1/5)^3 = 1 % of the amplitude) while the noise in
// the prediction stays below the tracker's own. Raise the bandwidth for a stiffer, faster
// cabin; lower it for a noisier tracker. Measured (cabin_estimator_test): on that swing with
// 5 µm / 3" noise and 5 ms latency the prediction errs by 6 µm / 2.5" RMS, the raw latest
// sample by 317 µm / 17".
// Start-up. The first samples after (re)initialisation use the expanding-memory (growing
// least-squares) gains, which fit the first three samples exactly and need no initial state;
// the filter switches to the fading gains once those are larger. Outlier rejection starts
// innovationAveragingS after that switch, when the running innovation RMS has caught up with
// the settled filter (a constant-velocity filter's lag, for one, peaks during the change-over);
// until then every sample is taken.
// Rotation. The orientation is kept as a rotation matrix R (cabin in global); the filter
// works on the small rotation vector of each innovation relative to the predicted
// orientation, r = log(R_measured R_predicted^T), in the global frame, with the angular rate
// and its derivative as the other two states. The reference is re-taken every sample, so the
// small-angle form holds however far the cabin turns (theta moves by tens of degrees along a
// path).
// Outliers. An innovation whose largest position component exceeds k sigma_p, or whose
// largest rotation component exceeds k sigma_r, is rejected and counted; sigma is the running
// RMS of the innovations per axis (time constant innovationAveragingS; a rejected one counts
// as k sigma), never below the tracker's stated accuracy. After maxConsecutiveRejections
// rejections in a row the next outlier is taken as the truth (the cabin really is there, the
// filter did not follow it) only if it is physically possible: within jumpLimit of the
// prediction, plus what maxAccel can add over the streak (counted up to maxHorizonS only).
// Otherwise it is rejected as implausible, and so is every later sample that does not come
// back to the prediction: the filter never re-locks onto data the cabin cannot have produced
// (a bias step, a jump of garbage); it re-acquires only on samples consistent with where it
// was. A gap without data longer than reinitGapS re-initialises on the first sample within
// jumpLimit + maxAccel gap^2 / 2 of the state extrapolated over the gap (the cabin swings on
// while nobody looks); what comes back wrong after a gap is the encoders' to catch
// (TrackerConsistency).
// Plausibility. Whatever the filter's state, a sample outside the workspace box (the towers'
// footprint, ground to tower tops) or whose orientation is not a rotation is rejected as
// implausible; so is a locked sample with a NaN in it (counted as a rejection: the tracker
// claims a measurement it does not have).
// Health. stale: the newest accepted measurement is older than staleAgeS at `now` (or none
// yet); frozen: frozenSamples or more consecutive samples with new sequence numbers but the
// pose identical to the bit (a live tracker with 5 µm noise never repeats itself). The
// supervisor enforces its own limits on the raw figures (ageS, repeatedSamples).
// Time. Sample timestamps are measurement times; the query time of predict() and health() is
// on the same clock.
#include <cmath>
#include <cstdint>

#include "core/config/Config.hpp"
#include "core/devices/PoseTracker.hpp"
#include "core/geometry/Pose.hpp"

namespace m3 {

enum class EstimatorModel : std::uint8_t { ConstantVelocity, ConstantAcceleration };

struct CabinEstimatorSettings {
    EstimatorModel model = EstimatorModel::ConstantAcceleration;
    double bandwidthHz = 5.0;      ///< the closed-loop pole frequency, see above
    double outlierSigmas = 6.0;    ///< k
    double positionSigmaM = 5e-6;  ///< tracker position accuracy: floor of sigma_p
    double orientationSigmaRad =
        1.4544e-5;                       ///< tracker orientation accuracy (3"): floor of sigma_r
    double innovationAveragingS = 0.25;  ///< time constant of the running innovation RMS
    int maxConsecutiveRejections = 5;
    double reinitGapS = 0.1;    ///< longer than this without an accepted sample: start again
    double maxHorizonS = 0.05;  ///< predictions further ahead than this are held there
    double staleAgeS = 0.05;
    int frozenSamples = 10;
    /// Physically possible cabin positions (global frame).
    Vec3 workspaceMinM = Vec3::Constant(-1e4);
    Vec3 workspaceMaxM = Vec3::Constant(1e4);
    /// A sample is taken as the cabin's motion after a run of outliers or a gap only within
    /// this of the prediction (plus maxAccel over the gap, see above).
    double jumpLimitM = 0.002;
    double jumpLimitRad = 0.005;
    double maxAccelMPerS2 = 1.0;

    /// Tracker accuracy, the watchdog (staleAgeS), the workspace box and the plausibility
    /// limits from the configuration, everything else at the defaults.
    static CabinEstimatorSettings fromConfig(const Config& config);
};

/// One tracker sample as the estimator takes it.
struct TrackerSample {
    std::uint64_t sequence = 0;              ///< increases by one per measurement cycle
    double timestampS = 0.0;                 ///< when the pose was measured
    bool locked = false;                     ///< the pose is a measurement (ignored otherwise)
    Transform pose = Transform::Identity();  ///< cabin frame in the global frame

    static TrackerSample fromDevice(const devices::PoseSample& sample);
};

enum class SampleVerdict : std::uint8_t {
    Accepted,
    Initialised,  ///< first sample, or a re-initialisation (gap, persistent outliers)
    RejectedOutlier,
    RejectedImplausible,  ///< outside the workspace, not a rotation, or an impossible jump
    IgnoredUnlocked,      ///< no measurement in it (lock flag false)
    IgnoredDuplicate,     ///< same sequence number as the newest seen: no news
    IgnoredOutOfOrder,    ///< older sequence number or timestamp than the newest accepted
    IgnoredNonFinite,     ///< NaN or infinity in the timestamp or pose of a locked sample
};
const char* toString(SampleVerdict verdict);

struct CabinPrediction {
    Transform pose = Transform::Identity();  ///< predicted cabin frame in the global frame
    Vec3 velocityMPerS = Vec3::Zero();
    Vec3 angularVelocityRadPerS = Vec3::Zero();  ///< global frame
    double horizonS = 0.0;        ///< how far ahead of the newest accepted sample (after clamping)
    bool horizonClamped = false;  ///< the request was beyond maxHorizonS
};

/// Why the newest rejected sample was rejected.
enum class RejectCause : std::uint8_t {
    None,
    Outlier,           ///< beyond k sigma of the innovations (still within what is possible)
    Jump,              ///< farther from the prediction than the cabin can move
    OutsideWorkspace,  ///< a position the cabin cannot reach
    NotARotation,      ///< orientation matrix not orthonormal
    NotFinite,         ///< NaN or infinity in a sample that claims lock
};
const char* toString(RejectCause cause);

struct TrackerHealth {
    bool hasData = false;  ///< a sample has been accepted since construction or reset()
    bool locked = false;   ///< the newest sample seen had lock
    bool stale = true;
    bool frozen = false;
    double ageS = HUGE_VAL;   ///< now - newest accepted measurement; +infinity without data
    int repeatedSamples = 0;  ///< consecutive identical samples (0: the newest differed)
    int consecutiveRejections = 0;
    double rejectingSinceS = 0.0;  ///< measurement time of the streak's first rejected sample
    RejectCause lastRejectCause = RejectCause::None;
    double lastRejectDistanceM = 0.0;  ///< position distance from the prediction (or origin)
};

struct CabinEstimatorStats {
    std::uint64_t accepted = 0;           ///< including initialising samples
    std::uint64_t rejected = 0;           ///< outliers
    std::uint64_t ignored = 0;            ///< unlocked, duplicate, out of order, non-finite
    std::uint64_t lostSamples = 0;        ///< gaps in the sequence numbers
    std::uint64_t reinitialisations = 0;  ///< not counting the first initialisation
    int consecutiveRejections = 0;
    double innovationSigmaM = 0.0;    ///< current sigma_p
    double innovationSigmaRad = 0.0;  ///< current sigma_r
};

class CabinEstimator {
  public:
    explicit CabinEstimator(const CabinEstimatorSettings& settings = {});

    SampleVerdict update(const TrackerSample& sample);

    /// The pose predicted at `timeS`. False (out untouched) before the first sample.
    bool predict(double timeS, CabinPrediction& out) const;

    TrackerHealth health(double nowS) const;
    const CabinEstimatorStats& stats() const { return stats_; }
    const CabinEstimatorSettings& settings() const { return settings_; }

    /// Forgets everything (counters included).
    void reset();

  private:
    struct Gains {
        double alpha = 1.0, beta = 0.0, gamma = 0.0;
    };
    Gains gainsFor(double dtS, bool& fadingChosen) const;
    void initialise(const TrackerSample& sample);

    CabinEstimatorSettings settings_;
    CabinEstimatorStats stats_;

    // Filter state at the time of the newest accepted sample.
    bool initialised_ = false;
    double stateTimeS_ = 0.0;
    Vec3 position_ = Vec3::Zero();
    Vec3 velocity_ = Vec3::Zero();
    Vec3 acceleration_ = Vec3::Zero();
    Mat3 rotation_ = Mat3::Identity();
    Vec3 angularVelocity_ = Vec3::Zero();
    Vec3 angularAcceleration_ = Vec3::Zero();
    /// A sample within the plausibility limits of the prediction at its time; fills
    /// lastRejectDistanceM_ either way. After a run of outliers (overGap false) the data kept
    /// coming, and the prediction is held beyond maxHorizonS: a step in the data never becomes
    /// acceptable by lasting. After a gap without data (overGap true) the cabin went on as it
    /// was moving (a pendulum swing does not stop with the winches): the state is extrapolated
    /// over the whole gap and maxAccel counted over all of it.
    bool consistentWithPrediction(const TrackerSample& sample, bool overGap);
    /// Counts a rejection of `cause` (the streak, its start, the cause).
    SampleVerdict reject(const TrackerSample& sample, SampleVerdict verdict, RejectCause cause);

    std::uint64_t samplesSinceInit_ = 0;     ///< the n of the expanding-memory gains
    bool fading_ = false;                    ///< switched to the fading-memory gains
    double fadingSinceS_ = 0.0;              ///< when it switched
    double meanSquareInnovationM2_ = 0.0;    ///< per axis
    double meanSquareInnovationRad2_ = 0.0;  ///< per axis

    // What the newest samples looked like (health, duplicates, frozen detection).
    bool haveSequence_ = false;
    std::uint64_t lastSequence_ = 0;
    bool lastLocked_ = false;
    bool havePreviousPose_ = false;
    Transform previousPose_ = Transform::Identity();
    int repeatedSamples_ = 0;
    int rejectStreak_ = 0;  ///< every kind of rejection in a row (stats_ counts outliers)
    double rejectingSinceS_ = 0.0;
    double lastRejectedS_ = 0.0;
    RejectCause lastRejectCause_ = RejectCause::None;
    double lastRejectDistanceM_ = 0.0;
};

}  // namespace m3
