#include "core/planner/ThetaPlanner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace m3 {

namespace {

// Penalty weight per newton of tension outside [T_min, T_max]: steep enough that any
// feasible theta beats an infeasible one nearby, smooth enough for the simplex to walk back.
constexpr double kLimitPenaltyPerN = 10.0;
constexpr double kNoSolution = 1e12;
// The penalty starts this far inside [T_min, T_max]: where the most even tensions lie on a
// limit, the optimiser ends within its x tolerance of the penalty's edge, on either side, and
// the guard band keeps that point feasible.
constexpr double kLimitGuardBandN = 0.5;

bool finite(double v) {
    return std::isfinite(v);
}

}  // namespace

const char* toString(ThetaMethod method) {
    switch (method) {
        case ThetaMethod::Nlopt:
            return "nlopt";
        case ThetaMethod::Enumerate:
            return "enumerate";
    }
    return "?";
}

const char* toString(ThetaPlanStatus status) {
    switch (status) {
        case ThetaPlanStatus::Ok:
            return "ok";
        case ThetaPlanStatus::InvalidInput:
            return "invalid input";
        case ThetaPlanStatus::Infeasible:
            return "infeasible";
    }
    return "?";
}

ThetaPlanner::ThetaPlanner(const Config& config, ThetaMethod method)
    : statics_(config),
      method_(method),
      limits_(config.planner),
      minTensionN_(config.cable.minTensionN),
      maxTensionN_(config.cable.maxTensionN),
      // Nelder-Mead in one dimension: a derivative-free bracketing walk that copes with the
      // kinks of a max-min objective (gradient methods and BOBYQA's quadratic model do not).
      optimiser_(nlopt::LN_NELDERMEAD, 1) {
    optimiser_.set_xtol_abs(degToRad(limits_.toleranceDeg));
    optimiser_.set_ftol_abs(1e-6);
    optimiser_.set_maxeval(200);
}

double ThetaPlanner::penalisedSpread(const ThetaPlanInput& input, double thetaRad,
                                     StaticsResult& result) {
    Vec6 pose;
    pose << input.positionM, input.psiRad, input.phiRad, thetaRad;
    result = statics_.solve(pose, input.load);
    if (result.status != StaticsStatus::Ok ||
        !(result.conditionNumber <= limits_.maxConditionNumber))
        return kNoSolution;
    double penalty = 0.0;
    for (const CableState& cable : result.cables) {
        const double t = cable.tensionCabinN;
        const double lo = minTensionN_ + kLimitGuardBandN;
        const double hi = maxTensionN_ - kLimitGuardBandN;
        if (t < lo) penalty += kLimitPenaltyPerN * (lo - t);
        if (t > hi) penalty += kLimitPenaltyPerN * (t - hi);
    }
    return (result.maxTensionN - result.minTensionN) + penalty;
}

double ThetaPlanner::nloptObjective(unsigned /*n*/, const double* x, double* /*grad*/, void* data) {
    auto* search = static_cast<Search*>(data);
    ++search->evaluations;
    return search->planner->penalisedSpread(*search->input, x[0], search->last);
}

double ThetaPlanner::scan(Search& search, double loRad, double hiRad, double stepRad,
                          double& bestValue) {
    const int points =
        std::max(1, static_cast<int>(std::floor((hiRad - loRad) / stepRad + 1e-9))) + 1;
    double bestTheta = loRad;
    bestValue = std::numeric_limits<double>::infinity();
    for (int k = 0; k < points; ++k) {
        const double theta = std::min(hiRad, loRad + k * stepRad);
        ++search.evaluations;
        const double value = penalisedSpread(*search.input, theta, search.last);
        if (value < bestValue) {
            bestValue = value;
            bestTheta = theta;
        }
    }
    return bestTheta;
}

double ThetaPlanner::localSearch(Search& search, double loRad, double hiRad, double startRad,
                                 int& iterations) {
    optimiser_.set_lower_bounds(loRad);
    optimiser_.set_upper_bounds(hiRad);
    optimiser_.set_initial_step(std::max(degToRad(limits_.toleranceDeg), 0.25 * (hiRad - loRad)));
    optimiser_.set_min_objective(&ThetaPlanner::nloptObjective, &search);
    std::vector<double> x{std::clamp(startRad, loRad, hiRad)};
    double value = 0.0;
    const int before = search.evaluations;
    try {
        optimiser_.optimize(x, value);
    } catch (const std::exception&) {
        // Roundoff-limited or forced stop: x holds the best point NLopt reached.
    }
    iterations += search.evaluations - before;
    return x[0];
}

ThetaPlanStatus ThetaPlanner::update(const ThetaPlanInput& input, ThetaPlanOutput& output) {
    const auto start = std::chrono::steady_clock::now();
    output = ThetaPlanOutput{};
    output.boundsLoRad = degToRad(limits_.thetaMinDeg);
    output.boundsHiRad = degToRad(limits_.thetaMaxDeg);
    const auto finish = [&](ThetaPlanStatus status, const char* reason) {
        output.status = status;
        output.reason = reason;
        output.timeUs =
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                .count();
        return status;
    };

    if (!input.positionM.allFinite() || !finite(input.psiRad) || !finite(input.phiRad) ||
        (input.hasSeed && !finite(input.seedThetaRad)) || !input.load.forceN.allFinite() ||
        !input.load.torqueNm.allFinite())
        return finish(ThetaPlanStatus::InvalidInput, "target contains a non-finite value");
    if (std::abs(input.psiRad) >= kPi / 2 || std::abs(input.phiRad) >= kPi / 2)
        return finish(ThetaPlanStatus::InvalidInput, "cabin tilt must be below 90 degrees");

    Search search{&input, this, {}, 0};
    const double lo = output.boundsLoRad;
    const double hi = output.boundsHiRad;
    double theta = 0.0;

    if (method_ == ThetaMethod::Enumerate) {
        double best = 0.0;
        theta = scan(search, lo, hi, degToRad(limits_.enumerationStepDeg), best);
        output.iterations = search.evaluations;
    } else {
        const double scanStep = degToRad(limits_.scanStepDeg);
        double bracketLo = lo;
        double bracketHi = hi;
        if (input.hasSeed) {
            const double seed = std::clamp(input.seedThetaRad, lo, hi);
            const double maxStep = degToRad(limits_.maxThetaStepDeg);
            bracketLo = std::max(lo, seed - maxStep);
            bracketHi = std::min(hi, seed + maxStep);
        }
        const auto bracketAndRefine = [&](double bLo, double bHi) {
            double best = 0.0;
            const double coarse = scan(search, bLo, bHi, std::min(scanStep, bHi - bLo), best);
            return localSearch(search, std::max(bLo, coarse - scanStep),
                               std::min(bHi, coarse + scanStep), coarse, output.iterations);
        };
        theta = bracketAndRefine(bracketLo, bracketHi);
        StaticsResult probe;
        const double value = penalisedSpread(input, theta, probe);
        ++search.evaluations;
        const bool localFeasible = probe.feasible && value < kNoSolution;
        if (!localFeasible && input.hasSeed && (bracketLo > lo || bracketHi < hi)) {
            // The warm start lost feasibility within the continuity bound: search the whole range.
            output.usedGlobalFallback = true;
            theta = bracketAndRefine(lo, hi);
        }
    }

    ++search.evaluations;
    output.spreadN = penalisedSpread(input, theta, output.statics);
    output.thetaRad = theta;
    output.evaluations = search.evaluations;
    if (output.statics.status != StaticsStatus::Ok)
        return finish(ThetaPlanStatus::Infeasible, toString(output.statics.status));
    output.spreadN = output.statics.maxTensionN - output.statics.minTensionN;
    if (!(output.statics.conditionNumber <= limits_.maxConditionNumber))
        return finish(ThetaPlanStatus::Infeasible,
                      "cable system near force singularity (cond(A) too large)");
    if (output.statics.minTensionN < minTensionN_)
        return finish(ThetaPlanStatus::Infeasible,
                      "a cable tension is below T_min for every theta searched");
    if (output.statics.maxTensionN > maxTensionN_)
        return finish(ThetaPlanStatus::Infeasible,
                      "a cable tension is above T_max for every theta searched");
    return finish(ThetaPlanStatus::Ok, "");
}

}  // namespace m3
