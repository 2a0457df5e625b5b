#pragma once
// Kinematic calibration of the Stewart platform from measured poses (DESIGN §3.4 geometry).
//
// At each calibration pose the legs rest at lengths the controller reads from their encoders,
// and an instrument (the laser tracker on the cabin's target and on a commissioning target on
// the feed platform) gives the platform's pose in the base frame. Leg i's length is then
// |R (p_i + dp_i) + t - (b_i + db_i)| with the layout's joints b_i, p_i and their unknown
// corrections db_i (base frame) and dp_i (platform frame). Each leg's six unknowns enter only
// its own lengths, so the fit is six independent least-squares problems of six unknowns,
// solved by Gauss-Newton with a prior: minimise
//     sum_k (L_ik(x) - l_ik)^2 / sigma_l^2  +  |x|^2 / sigma_p^2,
// sigma_l the leg length's measurement error, sigma_p the joints' build tolerance. The prior
// matters along one direction only: moving both joints of a leg along the leg changes its
// length as a zero offset of its encoder would, and the leg's direction varies too little over
// the workspace to tell the three apart; the prior splits that share, which changes no
// predicted length by more than the leg's direction change times it (about 1 um). So each
// leg's homing error is absorbed there: the encoder offset needs no parameter of its own.
//
// What is measured is what the feed follows: the base joints as the cabin's target sees them
// (they carry the base's and the target's registration on the cabin), the platform joints in
// the commissioning target's frame (taken as the feed's; its own seat error stays).
#include <array>
#include <span>
#include <string>

#include "core/stewart/StewartGeometry.hpp"

namespace m3 {

struct CalibrationPose {
    Vec6 legLengthsM = Vec6::Zero();                   ///< joint to joint, from the encoders
    Transform platformInBase = Transform::Identity();  ///< measured
};

struct CalibrationSettings {
    /// One sigma of a leg length's measurement (encoder, and the pose measurement projected
    /// on the leg), m.
    double lengthSigmaM = 10e-6;
    /// One sigma of a joint correction before the fit (the joints' build tolerance), m.
    double priorSigmaM = 0.2e-3;
    int maxIterations = 20;
    /// Every how-manyth pose is held out of a second fit whose residual on them is the
    /// validation figure (0: none). The reported corrections come from the fit on all poses.
    int holdOutEvery = 4;
};

struct CalibrationResult {
    enum class Status { Ok, TooFewPoses, InvalidInput, NoConvergence };
    Status status = Status::InvalidInput;
    std::string reason;  ///< why not Ok
    int poses = 0;
    std::array<Vec3, kLegCount> baseJointCorrectionM = StewartConfig::zeroVectors();
    std::array<Vec3, kLegCount> platformJointCorrectionM = StewartConfig::zeroVectors();
    /// RMS over all poses and legs of measured minus predicted length, with the layout
    /// (before) and with the corrections (after), and the largest after.
    double residualRmsBeforeM = 0.0;
    double residualRmsAfterM = 0.0;
    double residualMaxAfterM = 0.0;
    std::array<double, kLegCount> legResidualRmsAfterM{};
    /// RMS on the held-out poses of the fit without them (NaN when none are held out).
    double validationRmsM = 0.0;
    int validationPoses = 0;
    /// How well the fit knows each leg's length over the poses: the RMS over them of the one
    /// sigma the corrections' covariance gives the predicted length, m. (A correction itself is
    /// not known along the leg: see above; its length is.)
    std::array<double, kLegCount> predictedLengthSigmaM{};
    int iterations = 0;  ///< the most Gauss-Newton steps any leg took
};
const char* toString(CalibrationResult::Status status);

/// The corrections to `layout` (a geometry without corrections) from `poses` (at least 7:
/// six unknowns per leg and the prior need no more, but fewer give no validation and little
/// redundancy; 24 or more are meant).
CalibrationResult calibrateStewartJoints(const StewartGeometry& layout,
                                         std::span<const CalibrationPose> poses,
                                         const CalibrationSettings& settings = {});

}  // namespace m3
