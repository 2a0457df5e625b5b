// Kinematic calibration of the Stewart platform (core/stewart/StewartCalibration): a machine
// built off its layout, measured at poses, recovered well enough that the forward kinematics
// predicts the platform at poses the fit never saw.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "core/stewart/StewartCalibration.hpp"
#include "core/stewart/StewartKinematics.hpp"

namespace m3 {
namespace {

StewartConfig layoutConfig() {
    StewartConfig config;
    config.homePose << 0.0, 0.0, -0.630, 0.0, 0.0, 0.0;
    deriveStewartGeometry(config);
    return config;
}

StewartGeometry layout() {
    return StewartGeometry::fromConfig(layoutConfig());
}

/// The geometry the controller builds from a configuration holding the fit's corrections.
StewartGeometry calibrated(const CalibrationResult& r) {
    StewartConfig config = layoutConfig();
    config.setCalibration(r.baseJointCorrectionM, r.platformJointCorrectionM);
    return StewartGeometry::fromConfig(config);
}

struct Machine {
    StewartGeometry built;  ///< the joints as built
    Vec6 encoderOffsetM;    ///< true length minus what the encoder gives
};

Machine drawMachine(std::mt19937& rng, double jointSigmaM, double offsetSigmaM) {
    std::normal_distribution<double> normal(0.0, 1.0);
    Machine m{layout(), Vec6::Zero()};
    for (int i = 0; i < kLegCount; ++i) {
        for (int axis = 0; axis < 3; ++axis) {
            m.built.baseJointsM[i][axis] += jointSigmaM * normal(rng);
            m.built.platformJointsM[i][axis] += jointSigmaM * normal(rng);
        }
        m.encoderOffsetM[i] = offsetSigmaM * normal(rng);
    }
    return m;
}

Vec6 randomPose(std::mt19937& rng, double translationM, double angleDeg) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Vec6 pose = layout().homePose;
    for (int k = 0; k < 3; ++k) pose[k] += translationM * u(rng);
    for (int k = 3; k < 6; ++k) pose[k] += degToRad(angleDeg) * u(rng);
    return pose;
}

struct Noise {
    double lengthM = 0.0;      ///< encoder, per reading
    double positionM = 0.0;    ///< the measured platform position, per axis
    double rotationRad = 0.0;  ///< the measured platform orientation, per axis
};

std::vector<CalibrationPose> measure(const Machine& m, std::mt19937& rng, int count,
                                     const Noise& noise) {
    std::normal_distribution<double> normal(0.0, 1.0);
    std::vector<CalibrationPose> poses;
    for (int k = 0; k < count; ++k) {
        const Vec6 pose = randomPose(rng, 0.03, 4.0);
        CalibrationPose p;
        p.legLengthsM = inverseKinematics(m.built, pose) - m.encoderOffsetM;
        for (int i = 0; i < kLegCount; ++i) p.legLengthsM[i] += noise.lengthM * normal(rng);
        p.platformInBase = poseToTransform(pose);
        const Vec3 shift(normal(rng), normal(rng), normal(rng));
        const Vec3 turn(normal(rng), normal(rng), normal(rng));
        p.platformInBase.translation() += noise.positionM * shift;
        const double angle = noise.rotationRad * turn.norm();
        if (angle > 0.0)
            p.platformInBase.linear() =
                Eigen::AngleAxisd(angle, turn.normalized()).toRotationMatrix() *
                p.platformInBase.linear();
        poses.push_back(p);
    }
    return poses;
}

struct PredictionError {
    double positionRmsM = 0.0;
    double orientationRmsRad = 0.0;
};

/// The platform the forward kinematics of `believed` puts at the encoders' lengths, against
/// where the machine really is, over fresh poses.
PredictionError predictionError(const Machine& m, const StewartGeometry& believed,
                                std::mt19937& rng, int count) {
    double position = 0.0, orientation = 0.0;
    for (int k = 0; k < count; ++k) {
        const Vec6 truth = randomPose(rng, 0.05, 5.0);
        const Vec6 encoders = inverseKinematics(m.built, truth) - m.encoderOffsetM;
        const StewartFkResult fk = forwardKinematics(believed, encoders, truth);
        EXPECT_EQ(fk.status, StewartFkResult::Status::Ok);
        const Transform a = poseToTransform(fk.pose), b = poseToTransform(truth);
        position += (a.translation() - b.translation()).squaredNorm();
        const double angle = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
        orientation += angle * angle;
    }
    return {std::sqrt(position / count), std::sqrt(orientation / count)};
}

constexpr double kArcminRad = kPi / (180.0 * 60.0);

TEST(StewartCalibration, RecoversAnExactMachineExactly) {
    std::mt19937 rng(11);
    const Machine m = drawMachine(rng, 0.1e-3, 0.0);
    const std::vector<CalibrationPose> poses = measure(m, rng, 36, Noise{});
    // Without noise the prior is the only bias: made loose, the fit is exact.
    CalibrationSettings loose;
    loose.lengthSigmaM = 1e-9;
    loose.priorSigmaM = 1.0;
    const CalibrationResult r = calibrateStewartJoints(layout(), poses, loose);
    ASSERT_EQ(r.status, CalibrationResult::Status::Ok) << r.reason;
    EXPECT_GT(r.residualRmsBeforeM, 50e-6);  // the machine is off its layout
    EXPECT_LT(r.residualRmsAfterM, 1e-9);
    const StewartGeometry g = calibrated(r);
    const PredictionError e = predictionError(m, g, rng, 20);
    EXPECT_LT(e.positionRmsM, 1e-9);
    EXPECT_LT(e.orientationRmsRad, 1e-9);
}

TEST(StewartCalibration, AbsorbsEachLegsEncoderOffsetAlongTheLeg) {
    // A homing error of 50 um per leg and no joint error: the fit puts it on the joints along
    // each leg, and the forward kinematics then errs by little more than the leg's direction
    // change over the workspace times it.
    std::mt19937 rng(12);
    const Machine m = drawMachine(rng, 0.0, 50e-6);
    const std::vector<CalibrationPose> poses = measure(m, rng, 36, Noise{});
    const CalibrationResult r = calibrateStewartJoints(layout(), poses);
    ASSERT_EQ(r.status, CalibrationResult::Status::Ok) << r.reason;
    const PredictionError before = predictionError(m, layout(), rng, 20);
    const StewartGeometry g = calibrated(r);
    const PredictionError after = predictionError(m, g, rng, 20);
    // Measured: 0.04 um of residual; 0.5 % of the layout's errors left (0.35 um, 0.007').
    EXPECT_LT(r.residualRmsAfterM, 0.2e-6);
    EXPECT_LT(after.positionRmsM, 0.02 * before.positionRmsM);
    EXPECT_LT(after.orientationRmsRad, 0.02 * before.orientationRmsRad);
}

TEST(StewartCalibration, ImprovesTheFeedOfABuiltMachineWithAMeasuringInstrument) {
    // The plant's magnitudes: joints 0.1 mm, homing 0.05 mm; the instrument: encoders 1 um,
    // the averaged pose 5 um and 1 arcsec.
    std::mt19937 rng(13);
    const Machine m = drawMachine(rng, 0.1e-3, 50e-6);
    const Noise noise{1e-6, 5e-6, 1.0 / 3600.0 * kPi / 180.0};
    const std::vector<CalibrationPose> poses = measure(m, rng, 48, noise);
    const CalibrationResult r = calibrateStewartJoints(layout(), poses);
    ASSERT_EQ(r.status, CalibrationResult::Status::Ok) << r.reason;
    const PredictionError before = predictionError(m, layout(), rng, 30);
    const StewartGeometry g = calibrated(r);
    const PredictionError after = predictionError(m, g, rng, 30);
    // Measured: the layout errs by 0.66 mm and 5.8'; calibrated, by 4.2 um and 0.043'.
    EXPECT_GT(before.orientationRmsRad, 3.0 * kArcminRad);
    EXPECT_LT(after.orientationRmsRad, 0.1 * kArcminRad);
    EXPECT_LT(after.positionRmsM, 10e-6);
    // The residual is the instrument's, and the held-out poses agree with it: no overfit.
    EXPECT_GT(r.residualRmsAfterM, 1e-6);
    EXPECT_LT(r.residualRmsAfterM, 10e-6);
    EXPECT_EQ(r.validationPoses, 12);
    EXPECT_LT(r.validationRmsM, 1.5 * r.residualRmsAfterM);
    // The fit knows each leg's length better than one reading (10 um assumed), by about the
    // square root of the readings per unknown, sqrt(48 / 6).
    for (int i = 0; i < kLegCount; ++i) {
        EXPECT_LT(r.predictedLengthSigmaM[i], 0.6 * CalibrationSettings{}.lengthSigmaM) << i;
        EXPECT_GT(r.predictedLengthSigmaM[i], 0.2 * CalibrationSettings{}.lengthSigmaM) << i;
    }
}

TEST(StewartCalibration, RefusesTooFewOrNonFinitePoses) {
    std::mt19937 rng(14);
    const Machine m = drawMachine(rng, 0.1e-3, 0.0);
    std::vector<CalibrationPose> poses = measure(m, rng, 6, Noise{});
    CalibrationResult r = calibrateStewartJoints(layout(), poses);
    EXPECT_EQ(r.status, CalibrationResult::Status::TooFewPoses);
    EXPECT_NE(r.reason.find("6 poses"), std::string::npos) << r.reason;

    poses = measure(m, rng, 12, Noise{});
    poses[4].legLengthsM[2] = std::nan("");
    r = calibrateStewartJoints(layout(), poses);
    EXPECT_EQ(r.status, CalibrationResult::Status::InvalidInput);
    EXPECT_NE(r.reason.find("pose 4"), std::string::npos) << r.reason;
    EXPECT_TRUE(r.baseJointCorrectionM[0].isZero());

    CalibrationSettings bad;
    bad.lengthSigmaM = 0.0;
    poses[4].legLengthsM[2] = 0.5;
    r = calibrateStewartJoints(layout(), poses, bad);
    EXPECT_EQ(r.status, CalibrationResult::Status::InvalidInput);
}

}  // namespace
}  // namespace m3
