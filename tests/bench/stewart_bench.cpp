// Stewart platform kinematics: inverse kinematics, warm-started forward kinematics along a
// smooth path, and — on the same geometry, path and tolerance — a re-implementation of the
// forward-kinematics iteration of LinuxCNC's genhexkins for comparison.
//
// Run with e.g. `m3_bench --benchmark_filter='Stewart|Genhex' --benchmark_repetitions=10
// --benchmark_report_aggregates_only=true` for medians. Counters: `iterations` = Newton steps
// per call as each method counts them (genhexkins counts every pass through its loop, and its
// last pass only confirms convergence but still builds, inverts and applies the Jacobian; ours
// stops after the residual check, so ours costs `iterations` solves + 1 residual evaluation).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/stewart/StewartKinematics.hpp"

namespace m3 {
namespace {

StewartGeometry benchGeometry() {
    StewartConfig config;
    config.homePose << 0.0, 0.0, -0.630, 0.0, 0.0, 0.0;
    deriveStewartGeometry(config);
    return StewartGeometry::fromConfig(config);
}

/// A smooth closed path: a 30 mm circle about home with 10 mm of heave, tilts of 5 deg and a
/// 3 deg yaw oscillation; `samples` poses per revolution (1000 ~ 3 s at the tracker's 330 Hz).
std::vector<Vec6> circlePath(int samples) {
    std::vector<Vec6> path;
    path.reserve(static_cast<std::size_t>(samples));
    for (int k = 0; k < samples; ++k) {
        const double s = 2.0 * kPi * k / samples;
        Vec6 pose;
        pose << 0.03 * std::cos(s), 0.03 * std::sin(s), -0.630 + 0.01 * std::sin(2.0 * s),
            degToRad(5.0) * std::sin(s), degToRad(5.0) * std::cos(s),
            degToRad(3.0) * std::sin(2.0 * s);
        path.push_back(pose);
    }
    return path;
}

void BM_StewartInverseKinematics(benchmark::State& state) {
    const StewartGeometry g = benchGeometry();
    const std::vector<Vec6> path = circlePath(1000);
    std::size_t k = 0;
    for (auto _ : state) {
        Vec6 legs = inverseKinematics(g, path[k]);
        benchmark::DoNotOptimize(legs);
        k = (k + 1) % path.size();
    }
}
BENCHMARK(BM_StewartInverseKinematics);

/// Args: samples per revolution, -log10(tolerance).
void BM_StewartForwardWarm(benchmark::State& state) {
    const StewartGeometry g = benchGeometry();
    const std::vector<Vec6> path = circlePath(static_cast<int>(state.range(0)));
    const double tolerance = std::pow(10.0, -static_cast<double>(state.range(1)));
    std::vector<Vec6> legs;
    for (const Vec6& pose : path) legs.push_back(inverseKinematics(g, pose));
    std::vector<Vec6> solutions(path.size(), Vec6::Zero());
    Vec6 seed = path.back();
    std::size_t k = 0;
    double iterations = 0.0, failures = 0.0;
    for (auto _ : state) {
        const StewartFkResult fk = forwardKinematics(g, legs[k], seed, tolerance, 20);
        benchmark::DoNotOptimize(fk);
        iterations += fk.iterations;
        if (fk.status != StewartFkResult::Status::Ok) failures += 1.0;
        solutions[k] = fk.pose;
        seed = fk.pose;  // warm start from the previous solution
        k = (k + 1) % path.size();
    }
    // Accuracy outside the timed loop (over the samples visited).
    double worstErrorM = 0.0, worstAngleRad = 0.0;
    const std::size_t visited =
        std::min<std::size_t>(path.size(), static_cast<std::size_t>(state.iterations()));
    for (std::size_t j = 0; j < visited; ++j) {
        worstErrorM = std::max(worstErrorM, (solutions[j].head<3>() - path[j].head<3>()).norm());
        worstAngleRad = std::max(
            worstAngleRad,
            rotationAngleBetween(rotationXYZ(solutions[j][3], solutions[j][4], solutions[j][5]),
                                 rotationXYZ(path[j][3], path[j][4], path[j][5])));
    }
    state.counters["iterations"] =
        benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
    state.counters["failures"] = failures;
    state.counters["worst_error_m"] = worstErrorM;
    state.counters["worst_angle_rad"] = worstAngleRad;
}
BENCHMARK(BM_StewartForwardWarm)->Args({1000, 12})->Args({1000, 9})->Args({100, 12});

// ---- genhexkins-style forward kinematics ---------------------------------------------------
// The algorithm of LinuxCNC's genhexkins (written here from its description, not its code):
// Newton-Raphson on the strut lengths with the pose held as translation + roll/pitch/yaw
// (R = Rz(yaw) Ry(pitch) Rx(roll)); each pass rebuilds the "inverse Jacobian" rows
// [n_i, (R a_i) x n_i], inverts it by Gauss-Jordan elimination (pivot rows swapped only when
// the pivot is below 0.01 in magnitude, entries below 1e-6 flushed to zero during the forward
// elimination), multiplies by the length errors and subtracts the result from the translation
// AND from the three angles — treating the angular-velocity increment as an increment of the
// roll/pitch/yaw angles, which is exact only at zero angles, so away from them convergence is
// only linear. It stops when every strut error measured at the start of a pass is within the
// criterion (the step of that pass is still applied), fails beyond 120 passes or when the sum
// of the errors exceeds 500.

struct GenhexPose {
    Vec3 translation = Vec3::Zero();
    double roll = 0.0, pitch = 0.0, yaw = 0.0;
};

Mat3 rollPitchYaw(double roll, double pitch, double yaw) {
    const double sr = std::sin(roll), cr = std::cos(roll);
    const double sp = std::sin(pitch), cp = std::cos(pitch);
    const double sy = std::sin(yaw), cy = std::cos(yaw);
    Mat3 r;
    r << cp * cy, sr * sp * cy - cr * sy, cr * sp * cy + sr * sy,  //
        cp * sy, sr * sp * sy + cr * cy, cr * sp * sy - sr * cy,   //
        -sp, sr * cp, cr * cp;
    return r;
}

using Rows6 = std::array<std::array<double, 6>, 6>;

/// Gauss-Jordan inverse with genhexkins' pivot and flush-to-zero rules.
void gaussJordanInverse(const Rows6& a, Rows6& inverse) {
    std::array<std::array<double, 12>, 6> aug{};
    for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) aug[r][c] = a[r][c];
        for (int c = 0; c < 6; ++c) aug[r][6 + c] = (r == c) ? 1.0 : 0.0;
    }
    for (int k = 0; k < 5; ++k) {
        if (std::abs(aug[k][k]) < 0.01) {
            for (int r = k + 1; r < 6; ++r)
                if (std::abs(aug[r][k]) > 0.01) {
                    std::swap(aug[k], aug[r]);
                    break;
                }
        }
        for (int r = k + 1; r < 6; ++r) {
            const double factor = -aug[r][k] / aug[k][k];
            for (int c = 0; c < 12; ++c) {
                aug[r][c] += factor * aug[k][c];
                if (std::abs(aug[r][c]) < 1e-6) aug[r][c] = 0.0;
            }
        }
    }
    for (int r = 0; r < 6; ++r) {
        const double scale = 1.0 / aug[r][r];
        for (int c = 0; c < 12; ++c) aug[r][c] *= scale;
    }
    for (int k = 5; k >= 0; --k)
        for (int r = k - 1; r >= 0; --r) {
            const double factor = -aug[r][k] / aug[k][k];
            for (int c = 0; c < 12; ++c) aug[r][c] += factor * aug[k][c];
        }
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) inverse[r][c] = aug[r][6 + c];
}

/// 0 on convergence, -2 on divergence, -5 when out of iterations; `passes` as genhexkins counts.
int genhexForward(const StewartGeometry& g, const Vec6& legs, GenhexPose& pose, double criterion,
                  int& passes) {
    constexpr int kIterationLimit = 120;
    constexpr double kMaxError = 500.0;
    double convergenceError = 1.0;
    passes = 0;
    for (;;) {
        if (std::abs(convergenceError) > kMaxError) return -2;
        if (++passes > kIterationLimit) return -5;
        const Mat3 r = rollPitchYaw(pose.roll, pose.pitch, pose.yaw);
        Rows6 inverseJacobian{};
        std::array<double, 6> lengthError{};
        for (int i = 0; i < kLegCount; ++i) {
            const Vec3 arm = r * g.platformJointsM[i];
            const Vec3 strut = pose.translation + arm - g.baseJointsM[i];
            const double length = strut.norm();
            const Vec3 unit = strut / length;
            lengthError[i] = length - legs[i];
            const Vec3 moment = arm.cross(unit);
            inverseJacobian[i] = {unit.x(), unit.y(), unit.z(), moment.x(), moment.y(), moment.z()};
        }
        Rows6 jacobian{};
        gaussJordanInverse(inverseJacobian, jacobian);
        std::array<double, 6> delta{};
        for (int row = 0; row < 6; ++row)
            for (int c = 0; c < 6; ++c) delta[row] += jacobian[row][c] * lengthError[c];
        pose.translation -= Vec3(delta[0], delta[1], delta[2]);
        pose.roll -= delta[3];
        pose.pitch -= delta[4];
        pose.yaw -= delta[5];
        convergenceError = 0.0;
        bool converged = true;
        for (double e : lengthError) {
            convergenceError += std::abs(e);
            if (std::abs(e) > criterion) converged = false;
        }
        if (converged) return 0;
    }
}

/// Roll/pitch/yaw of a rotation R = Rz(yaw) Ry(pitch) Rx(roll).
GenhexPose toGenhex(const Vec6& pose) {
    const Mat3 r = rotationXYZ(pose[3], pose[4], pose[5]);
    GenhexPose out;
    out.translation = pose.head<3>();
    out.pitch = std::asin(-r(2, 0));
    out.roll = std::atan2(r(2, 1), r(2, 2));
    out.yaw = std::atan2(r(1, 0), r(0, 0));
    return out;
}

void BM_GenhexkinsForwardWarm(benchmark::State& state) {
    const StewartGeometry g = benchGeometry();
    const std::vector<Vec6> path = circlePath(static_cast<int>(state.range(0)));
    const double criterion = std::pow(10.0, -static_cast<double>(state.range(1)));
    std::vector<Vec6> legs;
    for (const Vec6& pose : path) legs.push_back(inverseKinematics(g, pose));
    std::vector<GenhexPose> solutions(path.size());
    GenhexPose seed = toGenhex(path.back());
    std::size_t k = 0;
    double passes = 0.0, failures = 0.0;
    for (auto _ : state) {
        GenhexPose pose = seed;
        int count = 0;
        const int status = genhexForward(g, legs[k], pose, criterion, count);
        benchmark::DoNotOptimize(pose);
        passes += count;
        if (status != 0) failures += 1.0;
        solutions[k] = pose;
        seed = pose;
        k = (k + 1) % path.size();
    }
    double worstErrorM = 0.0, worstAngleRad = 0.0;
    const std::size_t visited =
        std::min<std::size_t>(path.size(), static_cast<std::size_t>(state.iterations()));
    for (std::size_t j = 0; j < visited; ++j) {
        const GenhexPose& pose = solutions[j];
        worstErrorM = std::max(worstErrorM, (pose.translation - path[j].head<3>()).norm());
        worstAngleRad = std::max(
            worstAngleRad, rotationAngleBetween(rollPitchYaw(pose.roll, pose.pitch, pose.yaw),
                                                rotationXYZ(path[j][3], path[j][4], path[j][5])));
    }
    state.counters["iterations"] = benchmark::Counter(passes, benchmark::Counter::kAvgIterations);
    state.counters["failures"] = failures;
    state.counters["worst_error_m"] = worstErrorM;
    state.counters["worst_angle_rad"] = worstAngleRad;
}
BENCHMARK(BM_GenhexkinsForwardWarm)->Args({1000, 12})->Args({1000, 9})->Args({100, 12});

}  // namespace
}  // namespace m3
