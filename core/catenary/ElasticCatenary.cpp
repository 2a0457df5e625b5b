#include "core/catenary/ElasticCatenary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace m3 {

namespace {

constexpr int kMaxIterations = 60;
constexpr int kMaxHalvings = 40;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kEps = std::numeric_limits<double>::epsilon();

bool finite(double v) {
    return std::isfinite(v);
}

bool validCable(const CatenaryCable& cable) {
    return finite(cable.weightNPerM) && finite(cable.axialStiffnessN) && cable.weightNPerM > 0.0 &&
           cable.axialStiffnessN > 0.0;
}

/// asinh(V/H) - asinh(Vb/H) for V - Vb = wL0 > 0, free of cancellation when V and Vb have
/// the same sign (taut cables): asinh(a) - asinh(b) = log1p((a-b)(1 + (a+b)/(A+B)) / (b+B))
/// for a > b >= 0, A = sqrt(1+a^2), B = sqrt(1+b^2); mirrored for a <= 0.
double asinhDifference(double v, double vb, double h, double tTop, double tBottom, double wL0) {
    if (vb >= 0.0) return std::log1p(wL0 * (1.0 + (v + vb) / (tTop + tBottom)) / (vb + tBottom));
    if (v <= 0.0) return std::log1p(wL0 * (1.0 - (v + vb) / (tTop + tBottom)) / (tTop - v));
    return std::asinh(v / h) - std::asinh(vb / h);  // opposite signs: the two terms add
}

/// Tolerance on the endpoint residual: kCatenaryToleranceM, or the roundoff floor of very long
/// spans (never binding below kilometre scale).
double toleranceFor(double spanM, double riseM) {
    return std::max(kCatenaryToleranceM, 64.0 * kEps * (spanM + std::abs(riseM)));
}

/// One linearisation of a 2x2 system: residual r (model minus target, metres) and Jacobian.
struct Linearisation {
    double r0 = 0.0, r1 = 0.0;
    double j00 = 0.0, j01 = 0.0, j10 = 0.0, j11 = 0.0;
    double norm() const { return std::max(std::abs(r0), std::abs(r1)); }
    double merit() const { return r0 * r0 + r1 * r1; }
};

/// Damped Newton on two unknowns x0, x1, where x[positive] must stay positive: a step may
/// shrink it at most to `minFactor` of its value. Phase 1 takes full (positivity-damped)
/// steps, which converge where a monotone line search stalls in the curved valleys of very
/// slack or nearly vertical cables. Phase 2, only if phase 1 fails, restarts from the start
/// point with a backtracking line search on |r|^2, for which the Newton step is a descent
/// direction. Returns true when max|r| <= tol; x holds the last (finite) iterate.
template <class Evaluate>
bool solveNewton2(const Evaluate& evaluate, double& x0, double& x1, int positive, double minFactor,
                  double tol, int& iterations) {
    const double start0 = x0;
    const double start1 = x1;
    iterations = 0;
    for (int phase = 0; phase < 2; ++phase) {
        const bool lineSearch = phase == 1;
        if (lineSearch) {
            x0 = start0;
            x1 = start1;
        }
        Linearisation lin = evaluate(x0, x1);
        const int maxIterations = lineSearch ? kMaxIterations : kMaxIterations / 2;
        for (int it = 0; it < maxIterations && finite(lin.merit()); ++it) {
            if (lin.norm() <= tol) return true;
            const double det = lin.j00 * lin.j11 - lin.j01 * lin.j10;
            if (!finite(det) || det == 0.0) break;
            const double d0 = -(lin.j11 * lin.r0 - lin.j01 * lin.r1) / det;
            const double d1 = -(-lin.j10 * lin.r0 + lin.j00 * lin.r1) / det;
            const double xp = positive == 0 ? x0 : x1;
            const double dp = positive == 0 ? d0 : d1;
            double alpha = 1.0;
            if (xp + dp < minFactor * xp) alpha = (1.0 - minFactor) * xp / -dp;
            bool accepted = false;
            for (int k = 0; k < (lineSearch ? kMaxHalvings : 1); ++k, alpha *= 0.5) {
                const Linearisation trial = evaluate(x0 + alpha * d0, x1 + alpha * d1);
                const bool usable = finite(trial.merit()) && finite(trial.j00) &&
                                    finite(trial.j11) && finite(trial.j01);
                if (usable && (!lineSearch || trial.merit() < lin.merit() || trial.norm() <= tol)) {
                    x0 += alpha * d0;
                    x1 += alpha * d1;
                    lin = trial;
                    accepted = true;
                    break;
                }
            }
            ++iterations;
            if (!accepted) break;
        }
        if (finite(lin.merit()) && lin.norm() <= tol) return true;
    }
    if (!finite(x0) || !finite(x1)) {
        x0 = start0;
        x1 = start1;
    }
    return false;
}

}  // namespace

const char* toString(CatenaryStatus status) {
    switch (status) {
        case CatenaryStatus::Ok:
            return "ok";
        case CatenaryStatus::InvalidInput:
            return "invalid input";
        case CatenaryStatus::Infeasible:
            return "infeasible";
        case CatenaryStatus::NoConvergence:
            return "no convergence";
    }
    return "?";
}

double CatenarySolution::tensionTopN() const {
    return std::hypot(horizontalN, verticalTopN);
}
double CatenarySolution::tensionBottomN() const {
    return std::hypot(horizontalN, verticalBottomN);
}

CatenaryEndpoint catenaryEndpoint(const CatenaryCable& cable, double horizontalN,
                                  double verticalTopN, double unstretchedLengthM) {
    const double w = cable.weightNPerM;
    const double ea = cable.axialStiffnessN;
    const double h = horizontalN;
    const double v = verticalTopN;
    const double l0 = unstretchedLengthM;
    CatenaryEndpoint e;
    if (!(h > 0.0) || !(w > 0.0) || !(ea > 0.0) || !(l0 > 0.0) || !finite(h) || !finite(v) ||
        !finite(l0) || !finite(w) || !finite(ea)) {
        e.spanM = e.riseM = e.dSpan_dH = e.dSpan_dV = e.dSpan_dL0 = kNaN;
        e.dRise_dH = e.dRise_dV = e.dRise_dL0 = kNaN;
        return e;
    }
    const double wL0 = w * l0;
    const double vb = v - wL0;
    // sqrt rather than hypot: several times faster, and forces never approach 1e150 N.
    const double tTop = std::sqrt(h * h + v * v);
    const double tBottom = std::sqrt(h * h + vb * vb);
    const double tSum = tTop + tBottom;
    const double vSum = v + vb;
    const double asinhDiff = asinhDifference(v, vb, h, tTop, tBottom, wL0);

    e.spanM = h * l0 / ea + (h / w) * asinhDiff;
    // (tTop - tBottom)/w = L0 (V + Vb)/(tTop + tBottom): no division by a small w.
    e.riseM = l0 * vSum / tSum + 0.5 * l0 * vSum / ea;

    // (1/w)(V/tTop - Vb/tBottom), evaluated without cancellation for same-sign V, Vb.
    double q = 0.0;
    if (v * vb <= 0.0) {
        q = (v / tTop - vb / tBottom) / w;
    } else {
        q = h * h * l0 * vSum / ((v * tBottom + vb * tTop) * tTop * tBottom);
    }
    // (H/w)(1/tTop - 1/tBottom) = -H L0 (V + Vb) / (tSum tTop tBottom)
    const double cross = -h * l0 * vSum / (tSum * tTop * tBottom);

    e.dSpan_dH = l0 / ea + asinhDiff / w - q;
    e.dSpan_dV = cross;
    e.dSpan_dL0 = h / ea + h / tBottom;
    e.dRise_dH = cross;
    e.dRise_dV = q + l0 / ea;
    e.dRise_dL0 = vb / tBottom + vb / ea;
    return e;
}

CatenarySolution solveCatenaryForward(const CatenaryCable& cable, double spanM, double riseM,
                                      double unstretchedLengthM,
                                      const CatenarySolution* warmStart) {
    CatenarySolution out;
    if (!validCable(cable) || !finite(spanM) || !finite(riseM) || !finite(unstretchedLengthM) ||
        !(spanM > 0.0) || !(unstretchedLengthM > 0.0)) {
        out.status = CatenaryStatus::InvalidInput;
        return out;
    }
    const double w = cable.weightNPerM;
    const double ea = cable.axialStiffnessN;
    const double l0 = unstretchedLengthM;
    out.unstretchedLengthM = l0;
    const double chord = std::hypot(spanM, riseM);
    if (chord > l0 * (1.0 + kCatenaryMaxStrain)) {
        out.status = CatenaryStatus::Infeasible;
        return out;
    }

    const auto evaluate = [&](double hTry, double vTry) {
        const CatenaryEndpoint e = catenaryEndpoint(cable, hTry, vTry, l0);
        return Linearisation{e.spanM - spanM, e.riseM - riseM, e.dSpan_dH,
                             e.dSpan_dV,      e.dRise_dH,      e.dRise_dV};
    };
    const double tol = toleranceFor(spanM, riseM);
    double hN = 0.0;
    double vN = 0.0;
    bool converged = false;
    int iterations = 0;
    if (warmStart != nullptr && finite(warmStart->horizontalN) && warmStart->horizontalN > 0.0 &&
        finite(warmStart->verticalTopN)) {
        hN = warmStart->horizontalN;
        vN = warmStart->verticalTopN;
        converged = solveNewton2(evaluate, hN, vN, 0, 0.1, tol, iterations);
        out.iterations = iterations;
    }
    if (!converged) {
        // Cold start (or a warm start that led nowhere): Peyrot & Goulois (1979), with the
        // usual guards: lambda = 0.2 for a cable not longer than its chord, 1e6 for a
        // (nearly) vertical one.
        const double slackRatio = (l0 * l0 - riseM * riseM) / (spanM * spanM) - 1.0;
        double lambda = slackRatio <= 0.0 ? 0.2 : std::sqrt(3.0 * slackRatio);
        lambda = std::min(lambda, 1e6);
        hN = std::abs(w * spanM / (2.0 * lambda));
        vN = 0.5 * w * (riseM / std::tanh(lambda) + l0);
        // A taut cable's tension is set by its stretch, which lambda = 0.2 knows nothing of.
        const double strain = chord / l0 - 1.0;
        if (strain > 0.0) {
            const double stretchH = ea * strain * spanM / chord;
            if (stretchH > hN) {
                hN = stretchH;
                vN = hN * riseM / spanM + 0.5 * w * l0;
            }
        }
        converged = solveNewton2(evaluate, hN, vN, 0, 0.1, tol, iterations);
        out.iterations += iterations;
    }
    out.status = converged ? CatenaryStatus::Ok : CatenaryStatus::NoConvergence;
    out.horizontalN = hN;
    out.verticalTopN = vN;
    out.verticalBottomN = vN - w * l0;
    return out;
}

CatenarySolution solveCatenaryInverse(const CatenaryCable& cable, double spanM, double riseM,
                                      double horizontalN) {
    CatenarySolution out;
    if (!validCable(cable) || !finite(spanM) || !finite(riseM) || !finite(horizontalN) ||
        !(spanM > 0.0) || !(horizontalN > 0.0)) {
        out.status = CatenaryStatus::InvalidInput;
        return out;
    }
    const double w = cable.weightNPerM;
    const double ea = cable.axialStiffnessN;
    const double hN = horizontalN;
    out.horizontalN = hN;
    const double catenaryParameterM = hN / w;  // a = H/w
    const double halfSpanRatio = spanM / (2.0 * catenaryParameterM);
    if (hN > kCatenaryMaxStrain * ea || halfSpanRatio > 300.0) {
        out.status = CatenaryStatus::Infeasible;
        return out;
    }

    // Inextensible catenary y = a cosh((x - x0)/a) + c through both ends: the arc length obeys
    // S^2 = h^2 + (2 a sinh(l/2a))^2, and the lowest point sits at x0 = l/2 - a asinh(h/(2a
    // sinh(l/2a))).
    const double arcProjection = 2.0 * catenaryParameterM * std::sinh(halfSpanRatio);
    const double arcLength = std::hypot(riseM, arcProjection);
    const double vertexX = 0.5 * spanM - catenaryParameterM * std::asinh(riseM / arcProjection);
    double vN = hN * std::sinh((spanM - vertexX) / catenaryParameterM);
    // Stretch shortens the unstretched length by roughly the mean strain.
    double l0 = arcLength / (1.0 + hN * arcLength / (spanM * ea));

    const auto evaluate = [&](double vTry, double lTry) {
        const CatenaryEndpoint e = catenaryEndpoint(cable, hN, vTry, lTry);
        return Linearisation{e.spanM - spanM, e.riseM - riseM, e.dSpan_dV,
                             e.dSpan_dL0,     e.dRise_dV,      e.dRise_dL0};
    };
    const bool converged =
        solveNewton2(evaluate, vN, l0, 1, 0.5, toleranceFor(spanM, riseM), out.iterations);
    out.status = converged ? CatenaryStatus::Ok : CatenaryStatus::NoConvergence;
    out.verticalTopN = vN;
    out.verticalBottomN = vN - w * l0;
    out.unstretchedLengthM = l0;
    return out;
}

}  // namespace m3
