#include "core/stewart/StewartCalibration.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <vector>

namespace m3 {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Row6 = Eigen::Matrix<double, 1, 6>;

constexpr int kMinPoses = 7;
constexpr double kStepToleranceM = 1e-12;

struct LegFit {
    Vec6 correction = Vec6::Zero();  ///< db (3), dp (3)
    Mat6 covariance = Mat6::Zero();
    int iterations = 0;
    bool converged = false;
};

/// Leg i's length at pose k with corrections x, and its gradient with respect to x.
double legLength(const StewartGeometry& layout, int leg, const Transform& pose, const Vec6& x,
                 Row6* gradient) {
    const Vec3 base = layout.baseJointsM[leg] + x.head<3>();
    const Vec3 platform = layout.platformJointsM[leg] + x.tail<3>();
    const Vec3 span = pose * platform - base;
    const double lengthM = span.norm();
    if (gradient != nullptr) {
        const Vec3 n = span / lengthM;
        gradient->head<3>() = -n.transpose();
        gradient->tail<3>() = n.transpose() * pose.linear();
    }
    return lengthM;
}

/// Gauss-Newton with the prior on the poses `use` admits.
template <class Use>
LegFit fitLeg(const StewartGeometry& layout, int leg, std::span<const CalibrationPose> poses,
              const CalibrationSettings& settings, Use use) {
    const double wl = 1.0 / (settings.lengthSigmaM * settings.lengthSigmaM);
    const double wp = 1.0 / (settings.priorSigmaM * settings.priorSigmaM);
    LegFit fit;
    for (int iteration = 0; iteration < settings.maxIterations; ++iteration) {
        Mat6 normal = wp * Mat6::Identity();
        Vec6 rhs = -wp * fit.correction;
        for (std::size_t k = 0; k < poses.size(); ++k) {
            if (!use(k)) continue;
            Row6 g;
            const double residual =
                legLength(layout, leg, poses[k].platformInBase, fit.correction, &g) -
                poses[k].legLengthsM[leg];
            normal += wl * g.transpose() * g;
            rhs -= wl * g.transpose() * residual;
        }
        const Eigen::LDLT<Mat6> solver(normal);
        const Vec6 step = solver.solve(rhs);
        fit.correction += step;
        fit.iterations = iteration + 1;
        fit.covariance = solver.solve(Mat6::Identity());
        if (!step.allFinite()) return fit;
        if (step.norm() < kStepToleranceM) {
            fit.converged = true;
            return fit;
        }
    }
    return fit;
}

bool finitePose(const CalibrationPose& p) {
    return p.legLengthsM.allFinite() && (p.legLengthsM.array() > 0.0).all() &&
           p.platformInBase.matrix().allFinite();
}

}  // namespace

const char* toString(CalibrationResult::Status status) {
    switch (status) {
        case CalibrationResult::Status::Ok:
            return "ok";
        case CalibrationResult::Status::TooFewPoses:
            return "too few poses";
        case CalibrationResult::Status::InvalidInput:
            return "invalid input";
        case CalibrationResult::Status::NoConvergence:
            return "no convergence";
    }
    return "?";
}

CalibrationResult calibrateStewartJoints(const StewartGeometry& layout,
                                         std::span<const CalibrationPose> poses,
                                         const CalibrationSettings& settings) {
    CalibrationResult result;
    result.poses = static_cast<int>(poses.size());
    result.baseJointCorrectionM.fill(Vec3::Zero());
    result.platformJointCorrectionM.fill(Vec3::Zero());
    result.legResidualRmsAfterM.fill(0.0);
    result.predictedLengthSigmaM.fill(0.0);
    result.validationRmsM = std::numeric_limits<double>::quiet_NaN();
    if (!(settings.lengthSigmaM > 0.0) || !(settings.priorSigmaM > 0.0) ||
        settings.maxIterations < 1 || settings.holdOutEvery < 0) {
        result.reason = "settings: sigmas must be > 0, at least one iteration, hold-out >= 0";
        return result;
    }
    if (result.poses < kMinPoses) {
        result.status = CalibrationResult::Status::TooFewPoses;
        result.reason = std::to_string(result.poses) + " poses, at least " +
                        std::to_string(kMinPoses) + " needed";
        return result;
    }
    for (std::size_t k = 0; k < poses.size(); ++k) {
        if (!finitePose(poses[k])) {
            result.reason = "pose " + std::to_string(k) + ": a length or the pose is not finite";
            return result;
        }
    }

    const auto all = [](std::size_t) { return true; };
    const int every = settings.holdOutEvery;
    const auto fitted = [every](std::size_t k) { return every == 0 || (k + 1) % every != 0; };
    double sumBefore = 0.0, sumAfter = 0.0, sumValidation = 0.0;
    int validationCount = 0;
    for (int leg = 0; leg < kLegCount; ++leg) {
        const LegFit fit = fitLeg(layout, leg, poses, settings, all);
        if (!fit.converged) {
            result.status = CalibrationResult::Status::NoConvergence;
            result.reason = "leg " + std::to_string(leg + 1) + ": no convergence in " +
                            std::to_string(fit.iterations) + " steps";
            return result;
        }
        result.iterations = std::max(result.iterations, fit.iterations);
        result.baseJointCorrectionM[leg] = fit.correction.head<3>();
        result.platformJointCorrectionM[leg] = fit.correction.tail<3>();
        double legSum = 0.0, varianceSum = 0.0;
        for (const CalibrationPose& p : poses) {
            Row6 g;
            (void)legLength(layout, leg, p.platformInBase, fit.correction, &g);
            varianceSum += (g * fit.covariance * g.transpose())(0, 0);
            const double before = legLength(layout, leg, p.platformInBase, Vec6::Zero(), nullptr) -
                                  p.legLengthsM[leg];
            const double after = legLength(layout, leg, p.platformInBase, fit.correction, nullptr) -
                                 p.legLengthsM[leg];
            sumBefore += before * before;
            legSum += after * after;
            result.residualMaxAfterM = std::max(result.residualMaxAfterM, std::abs(after));
        }
        sumAfter += legSum;
        result.legResidualRmsAfterM[leg] = std::sqrt(legSum / static_cast<double>(poses.size()));
        result.predictedLengthSigmaM[leg] =
            std::sqrt(std::max(0.0, varianceSum) / static_cast<double>(poses.size()));

        if (every > 0) {
            const LegFit partial = fitLeg(layout, leg, poses, settings, fitted);
            for (std::size_t k = 0; k < poses.size(); ++k) {
                if (fitted(k)) continue;
                const double held =
                    legLength(layout, leg, poses[k].platformInBase, partial.correction, nullptr) -
                    poses[k].legLengthsM[leg];
                sumValidation += held * held;
                ++validationCount;
            }
        }
    }
    const double n = static_cast<double>(poses.size() * kLegCount);
    result.residualRmsBeforeM = std::sqrt(sumBefore / n);
    result.residualRmsAfterM = std::sqrt(sumAfter / n);
    result.validationPoses = validationCount / kLegCount;
    if (validationCount > 0)
        result.validationRmsM = std::sqrt(sumValidation / static_cast<double>(validationCount));
    result.status = CalibrationResult::Status::Ok;
    return result;
}

}  // namespace m3
