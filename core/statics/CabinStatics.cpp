#include "core/statics/CabinStatics.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

namespace m3 {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

/// The fast Newton on all 18 unknowns converges in 2-4 steps for taut cables; when it has not
/// after this many (very slack cables), the robust Newton on H alone takes over.
constexpr int kMaxFastIterations = 10;
constexpr int kMaxRobustIterations = 60;
/// Equilibrium tolerance relative to the suspended weight (force) and weight x 1 m (moment).
constexpr double kEquilibriumTolerance = 1e-10;

double signedTension(double horizontalN, double verticalN) {
    const double t = std::sqrt(horizontalN * horizontalN + verticalN * verticalN);
    return horizontalN < 0.0 ? -t : t;
}

/// Endpoint tolerance of a span: the catenary solvers' own rule.
double endpointTolerance(double spanM, double riseM) {
    return std::max(kCatenaryToleranceM,
                    64.0 * std::numeric_limits<double>::epsilon() * (spanM + std::abs(riseM)));
}

}  // namespace

const char* toString(StaticsStatus status) {
    switch (status) {
        case StaticsStatus::Ok:
            return "ok";
        case StaticsStatus::InvalidPose:
            return "invalid pose";
        case StaticsStatus::Singular:
            return "singular";
        case StaticsStatus::NegativeTension:
            return "negative tension";
        case StaticsStatus::NoConvergence:
            return "no convergence";
    }
    return "?";
}

CabinStatics::CabinStatics(const Config& config) : model_(CableRobotModel::fromConfig(config)) {}

CabinStatics::CabinStatics(const CableRobotModel& model) : model_(model) {}

bool CabinStatics::geometry(const Vec6& cabinPose, Geometry& out) const {
    if (!cabinPose.allFinite()) return false;
    out.rotation = rotationXYZ(cabinPose[3], cabinPose[4], cabinPose[5]);
    const Vec3 position = cabinPose.head<3>();
    out.cogLeverM = out.rotation * model_.cogM;
    for (int i = 0; i < kCableCount; ++i) {
        if (!cableGeometry(position, out.rotation, model_.anchorsM[i], model_.towerTopsM[i],
                           out.cables[i]))
            return false;
    }
    return true;
}

void CabinStatics::assemble(const Geometry& g, const ExternalLoad& load, Mat6& a, Vec6& b) const {
    const double w = model_.cable.weightNPerM;
    const Vec3 gravityN(0.0, 0.0, -model_.weightN());
    Vec3 forceRhs = -gravityN - load.forceN;
    Vec3 momentRhs = -g.cogLeverM.cross(gravityN) - load.torqueNm;
    for (int i = 0; i < kCableCount; ++i) {
        const CableGeometry& c = g.cables[i];
        // f_i = H_i (u_i + (h_i/l_i) e_z) - (w s_i / 2) e_z: the H-part goes to A, the rest to B.
        const Vec3 d = c.horizontalUnit + (c.riseM / c.spanM) * Vec3::UnitZ();
        a.col(i).head<3>() = d;
        a.col(i).tail<3>() = c.leverM.cross(d);
        const Vec3 halfWeight(0.0, 0.0, 0.5 * w * c.chordM);
        forceRhs += halfWeight;
        momentRhs += c.leverM.cross(halfWeight);
    }
    b.head<3>() = forceRhs;
    b.tail<3>() = momentRhs;
}

void CabinStatics::linearSystem(const Vec6& cabinPose, Mat6& a, Vec6& b,
                                const ExternalLoad& load) const {
    Geometry g;
    if (!geometry(cabinPose, g) || !load.forceN.allFinite() || !load.torqueNm.allFinite()) {
        a.setZero();
        b.setZero();
        return;
    }
    assemble(g, load, a, b);
}

StaticsStatus CabinStatics::parabolicTensions(const Geometry& g, const ExternalLoad& load, Vec6& h,
                                              double& conditionNumber) const {
    Mat6 a;
    Vec6 b;
    assemble(g, load, a, b);
    const Eigen::JacobiSVD<Mat6> svd(a);  // singular values only
    const Vec6& sv = svd.singularValues();
    conditionNumber = sv(5) > 0.0 ? sv(0) / sv(5) : std::numeric_limits<double>::max();
    if (!std::isfinite(conditionNumber)) conditionNumber = std::numeric_limits<double>::max();
    if (conditionNumber > kSingularConditionNumber) return StaticsStatus::Singular;
    h = a.partialPivLu().solve(b);
    if (!h.allFinite()) return StaticsStatus::Singular;
    return h.minCoeff() > 0.0 ? StaticsStatus::Ok : StaticsStatus::NegativeTension;
}

Vec6 CabinStatics::equilibriumResidual(const Geometry& g, const ExternalLoad& load,
                                       const std::array<double, kCableCount>& h,
                                       const std::array<double, kCableCount>& vCabin) const {
    const Vec3 gravityN(0.0, 0.0, -model_.weightN());
    Vec3 force = gravityN + load.forceN;
    Vec3 moment = g.cogLeverM.cross(gravityN) + load.torqueNm;
    for (int i = 0; i < kCableCount; ++i) {
        const Vec3 f = h[i] * g.cables[i].horizontalUnit + vCabin[i] * Vec3::UnitZ();
        force += f;
        moment += g.cables[i].leverM.cross(f);
    }
    Vec6 r;
    r << force, moment;
    return r;
}

void CabinStatics::finish(StaticsResult& result) const {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    for (const CableState& c : result.cables) {
        lo = std::min(lo, c.tensionCabinN);
        hi = std::max(hi, c.tensionCabinN);
    }
    result.minTensionN = lo;
    result.maxTensionN = hi;
    result.feasible = result.status == StaticsStatus::Ok && lo >= model_.minTensionN &&
                      hi <= model_.maxTensionN &&
                      result.conditionNumber <= model_.maxConditionNumber;
}

void CabinStatics::fillGeometry(const Geometry& g, StaticsResult& result) const {
    for (int i = 0; i < kCableCount; ++i) {
        result.cables[i].spanM = g.cables[i].spanM;
        result.cables[i].riseM = g.cables[i].riseM;
        result.cables[i].anchorGlobalM = g.cables[i].anchorGlobalM;
    }
}

void CabinStatics::fillNegativeTension(const Geometry& g, const Vec6& h,
                                       StaticsResult& result) const {
    const double w = model_.cable.weightNPerM;
    for (int i = 0; i < kCableCount; ++i) {
        const CableGeometry& c = g.cables[i];
        CableState& s = result.cables[i];
        const double slope = c.riseM / c.spanM;
        s.horizontalN = h[i];
        s.verticalCabinN = h[i] * slope - 0.5 * w * c.chordM;
        s.tensionCabinN = signedTension(h[i], s.verticalCabinN);
        s.tensionTowerN = signedTension(h[i], h[i] * slope + 0.5 * w * c.chordM);
        s.unstretchedLengthM = 0.0;
        s.spanM = c.spanM;
        s.riseM = c.riseM;
        s.anchorGlobalM = c.anchorGlobalM;
        s.forceOnCabinN = h[i] * c.horizontalUnit + s.verticalCabinN * Vec3::UnitZ();
    }
    finish(result);
}

StaticsResult CabinStatics::solveParabolic(const Vec6& cabinPose, const ExternalLoad& load) const {
    StaticsResult result;
    Geometry g;
    if (!geometry(cabinPose, g) || !load.forceN.allFinite() || !load.torqueNm.allFinite()) {
        result.status = StaticsStatus::InvalidPose;
        return result;
    }
    Vec6 h;
    result.status = parabolicTensions(g, load, h, result.conditionNumber);
    if (result.status == StaticsStatus::Singular) {
        fillGeometry(g, result);
        return result;
    }
    if (result.status == StaticsStatus::NegativeTension) {
        fillNegativeTension(g, h, result);
        return result;
    }
    const double w = model_.cable.weightNPerM;
    std::array<double, kCableCount> hArray{};
    std::array<double, kCableCount> vCabinExact{};
    for (int i = 0; i < kCableCount; ++i) {
        const CableGeometry& c = g.cables[i];
        CableState& s = result.cables[i];
        const double slope = c.riseM / c.spanM;
        const double halfWeight = 0.5 * w * c.chordM;
        const CatenarySolution exact = solveCatenaryInverse(model_.cable, c.spanM, c.riseM, h[i]);
        if (exact.status != CatenaryStatus::Ok) result.status = StaticsStatus::NoConvergence;
        hArray[i] = h[i];
        vCabinExact[i] = exact.verticalBottomN;
        s.horizontalN = h[i];
        s.verticalCabinN = h[i] * slope - halfWeight;
        s.tensionCabinN = signedTension(h[i], s.verticalCabinN);
        s.tensionTowerN = signedTension(h[i], h[i] * slope + halfWeight);
        s.unstretchedLengthM = exact.unstretchedLengthM;
        s.spanM = c.spanM;
        s.riseM = c.riseM;
        s.anchorGlobalM = c.anchorGlobalM;
        s.forceOnCabinN = h[i] * c.horizontalUnit + s.verticalCabinN * Vec3::UnitZ();
    }
    const Vec6 residual = equilibriumResidual(g, load, hArray, vCabinExact);
    result.forceResidualN = residual.head<3>().norm();
    result.momentResidualNm = residual.tail<3>().norm();
    finish(result);
    return result;
}

bool CabinStatics::equilibriumReached(const Vec6& residual) const {
    const double forceTolerance = kEquilibriumTolerance * model_.weightN();
    const double momentTolerance = forceTolerance * 1.0;  // x 1 m
    return residual.head<3>().norm() <= forceTolerance &&
           residual.tail<3>().norm() <= momentTolerance;
}

bool CabinStatics::newtonAllUnknowns(const Geometry& g, const ExternalLoad& load,
                                     const Vec6& startH, CableUnknowns& x, int& iterations,
                                     Vec6& residual) const {
    const double w = model_.cable.weightNPerM;
    const double ea = model_.cable.axialStiffnessN;
    std::array<double, kCableCount> vCabinN{};
    std::array<double, kCableCount> tolerance{};
    for (int i = 0; i < kCableCount; ++i) {
        const CableGeometry& c = g.cables[i];
        x.h[i] = startH[i];
        x.vTop[i] = x.h[i] * c.riseM / c.spanM + 0.5 * w * c.chordM;
        // Parabola's arc length s + w^2 l^4 / (24 H^2 s), less the mean stretch.
        const double sagged =
            c.chordM + w * w * std::pow(c.spanM, 4) / (24.0 * x.h[i] * x.h[i] * c.chordM);
        x.length[i] = sagged / (1.0 + x.h[i] * c.chordM / (c.spanM * ea));
        tolerance[i] = endpointTolerance(c.spanM, c.riseM);
    }
    for (iterations = 0;; ++iterations) {
        std::array<CatenaryEndpoint, kCableCount> e;
        double worstEndpoint = 0.0;  // relative to the tolerance
        for (int i = 0; i < kCableCount; ++i) {
            e[i] = catenaryEndpoint(model_.cable, x.h[i], x.vTop[i], x.length[i]);
            vCabinN[i] = x.vTop[i] - w * x.length[i];
            const double miss = std::max(std::abs(e[i].spanM - g.cables[i].spanM),
                                         std::abs(e[i].riseM - g.cables[i].riseM));
            worstEndpoint = std::max(worstEndpoint, miss / tolerance[i]);
        }
        residual = equilibriumResidual(g, load, x.h, vCabinN);
        if (!std::isfinite(worstEndpoint) || !residual.allFinite()) return false;
        if (worstEndpoint <= 1.0 && equilibriumReached(residual)) return true;
        if (iterations == kMaxFastIterations) return false;

        // Per cable, the endpoint equations give [dV; dL0] = p + q dH; hence the cabin-end
        // vertical force changes by alpha + beta dH, and the linear equilibrium becomes a 6x6
        // system in dH.
        Mat6 jacobian;
        Vec6 rhs = -residual;
        std::array<double, kCableCount> p0{}, p1{}, q0{}, q1{};
        for (int i = 0; i < kCableCount; ++i) {
            const CableGeometry& c = g.cables[i];
            const CatenaryEndpoint& ei = e[i];
            const double det = ei.dSpan_dV * ei.dRise_dL0 - ei.dSpan_dL0 * ei.dRise_dV;
            if (!std::isfinite(det) || det == 0.0) return false;
            const double rSpan = -(ei.spanM - c.spanM);
            const double rRise = -(ei.riseM - c.riseM);
            p0[i] = (ei.dRise_dL0 * rSpan - ei.dSpan_dL0 * rRise) / det;
            p1[i] = (-ei.dRise_dV * rSpan + ei.dSpan_dV * rRise) / det;
            q0[i] = (ei.dRise_dL0 * -ei.dSpan_dH - ei.dSpan_dL0 * -ei.dRise_dH) / det;
            q1[i] = (-ei.dRise_dV * -ei.dSpan_dH + ei.dSpan_dV * -ei.dRise_dH) / det;
            const double alpha = p0[i] - w * p1[i];
            const double beta = q0[i] - w * q1[i];
            const Vec3 d = c.horizontalUnit + beta * Vec3::UnitZ();
            jacobian.col(i).head<3>() = d;
            jacobian.col(i).tail<3>() = c.leverM.cross(d);
            rhs.head<3>() -= alpha * Vec3::UnitZ();
            rhs.tail<3>() -= c.leverM.cross(alpha * Vec3::UnitZ());
        }
        const Vec6 dH = jacobian.partialPivLu().solve(rhs);
        if (!dH.allFinite()) return false;
        // Damping keeps H and L0 positive: H may drop to a tenth, L0 to a half, per step.
        double step = 1.0;
        for (int i = 0; i < kCableCount; ++i) {
            const double dL = p1[i] + q1[i] * dH[i];
            if (x.h[i] + dH[i] < 0.1 * x.h[i]) step = std::min(step, 0.9 * x.h[i] / -dH[i]);
            if (x.length[i] + dL < 0.5 * x.length[i])
                step = std::min(step, 0.5 * x.length[i] / -dL);
        }
        for (int i = 0; i < kCableCount; ++i) {
            x.h[i] += step * dH[i];
            x.vTop[i] += step * (p0[i] + q0[i] * dH[i]);
            x.length[i] += step * (p1[i] + q1[i] * dH[i]);
        }
    }
}

bool CabinStatics::catenariesAt(const Geometry& g, const ExternalLoad& load, CableUnknowns& x,
                                std::array<double, kCableCount>& beta, Vec6& residual) const {
    const double w = model_.cable.weightNPerM;
    std::array<double, kCableCount> vCabinN{};
    for (int i = 0; i < kCableCount; ++i) {
        const CableGeometry& c = g.cables[i];
        const CatenarySolution s = solveCatenaryInverse(model_.cable, c.spanM, c.riseM, x.h[i]);
        if (s.status != CatenaryStatus::Ok) return false;
        x.vTop[i] = s.verticalTopN;
        x.length[i] = s.unstretchedLengthM;
        vCabinN[i] = s.verticalBottomN;
        // dV^c/dH along the family of catenaries through both ends (implicit differentiation).
        const CatenaryEndpoint e = catenaryEndpoint(model_.cable, x.h[i], x.vTop[i], x.length[i]);
        const double det = e.dSpan_dV * e.dRise_dL0 - e.dSpan_dL0 * e.dRise_dV;
        if (!std::isfinite(det) || det == 0.0) return false;
        const double dV = (e.dRise_dL0 * -e.dSpan_dH - e.dSpan_dL0 * -e.dRise_dH) / det;
        const double dL = (-e.dRise_dV * -e.dSpan_dH + e.dSpan_dV * -e.dRise_dH) / det;
        beta[i] = dV - w * dL;
    }
    residual = equilibriumResidual(g, load, x.h, vCabinN);
    return residual.allFinite();
}

bool CabinStatics::newtonOnTensions(const Geometry& g, const ExternalLoad& load, const Vec6& startH,
                                    CableUnknowns& x, int& iterations, Vec6& residual) const {
    // A parabolic H far below w l belongs to no sensible catenary (its sag would be many
    // times the span); start such cables at a sag of about l/8 instead.
    for (int i = 0; i < kCableCount; ++i)
        x.h[i] = std::max(startH[i], 0.5 * model_.cable.weightNPerM * g.cables[i].spanM);
    std::array<double, kCableCount> beta{};
    iterations = 0;
    if (!catenariesAt(g, load, x, beta, residual)) return false;
    CableUnknowns trial;
    std::array<double, kCableCount> trialBeta{};
    Vec6 trialResidual;
    for (;; ++iterations) {
        if (equilibriumReached(residual)) return true;
        if (iterations == kMaxRobustIterations) return false;
        Mat6 jacobian;
        for (int i = 0; i < kCableCount; ++i) {
            const CableGeometry& c = g.cables[i];
            const Vec3 d = c.horizontalUnit + beta[i] * Vec3::UnitZ();
            jacobian.col(i).head<3>() = d;
            jacobian.col(i).tail<3>() = c.leverM.cross(d);
        }
        const Vec6 dH = -jacobian.partialPivLu().solve(residual);
        if (!dH.allFinite()) return false;
        double step = 1.0;
        for (int i = 0; i < kCableCount; ++i)
            if (x.h[i] + dH[i] < 0.1 * x.h[i]) step = std::min(step, 0.9 * x.h[i] / -dH[i]);
        bool accepted = false;
        for (int k = 0; k < 30 && !accepted; ++k, step *= 0.5) {
            for (int i = 0; i < kCableCount; ++i) trial.h[i] = x.h[i] + step * dH[i];
            accepted = catenariesAt(g, load, trial, trialBeta, trialResidual) &&
                       (trialResidual.squaredNorm() < residual.squaredNorm() ||
                        equilibriumReached(trialResidual));
        }
        if (!accepted) return false;
        x = trial;
        beta = trialBeta;
        residual = trialResidual;
        // An H heading for zero means the equilibrium needs a cable to push.
        if (*std::min_element(x.h.begin(), x.h.end()) < 1e-6 * model_.weightN()) return false;
    }
}

StaticsResult CabinStatics::solve(const Vec6& cabinPose, const ExternalLoad& load) const {
    StaticsResult result;
    Geometry g;
    if (!geometry(cabinPose, g) || !load.forceN.allFinite() || !load.torqueNm.allFinite()) {
        result.status = StaticsStatus::InvalidPose;
        return result;
    }
    Vec6 parabolicH;
    result.status = parabolicTensions(g, load, parabolicH, result.conditionNumber);
    if (result.status == StaticsStatus::Singular) {
        fillGeometry(g, result);
        return result;
    }
    const double w = model_.cable.weightNPerM;
    // A parabolic H_i <= 0 is decisive only when it is clearly negative: for a slack cable
    // (|H_i| < w l_i) the parabola is meaningless, and the exact catenary may still hold it.
    bool slackStart = false;
    if (result.status == StaticsStatus::NegativeTension) {
        for (int i = 0; i < kCableCount; ++i) {
            if (parabolicH[i] <= -w * g.cables[i].spanM) {
                fillNegativeTension(g, parabolicH, result);
                return result;
            }
        }
        slackStart = true;
        result.status = StaticsStatus::Ok;
    }

    CableUnknowns x;
    Vec6 residual = Vec6::Zero();
    int fastIterations = 0;
    int robustIterations = 0;
    bool converged =
        !slackStart && newtonAllUnknowns(g, load, parabolicH, x, fastIterations, residual);
    if (!converged)
        converged = newtonOnTensions(g, load, parabolicH, x, robustIterations, residual);
    result.iterations = fastIterations + robustIterations;
    result.forceResidualN = residual.head<3>().norm();
    result.momentResidualNm = residual.tail<3>().norm();
    if (!converged) {
        // No equilibrium found: report NegativeTension when a cable was heading for zero
        // tension or hangs slack (H_i < w l_i: sag beyond l/8), where the parabolic start
        // means nothing and the pose cannot be held with every cable taut.
        bool slack = false;
        for (int i = 0; i < kCableCount; ++i)
            slack = slack || !(x.h[i] >= 1e-6 * model_.weightN()) || x.h[i] < w * g.cables[i].spanM;
        if (slack) {
            fillNegativeTension(g, parabolicH, result);
            result.status = StaticsStatus::NegativeTension;
            finish(result);
            return result;
        }
        result.status = StaticsStatus::NoConvergence;
    }
    const std::array<double, kCableCount>& hN = x.h;
    const std::array<double, kCableCount>& vTopN = x.vTop;
    const std::array<double, kCableCount>& lengthM = x.length;
    for (int i = 0; i < kCableCount; ++i) {
        const CableGeometry& c = g.cables[i];
        CableState& s = result.cables[i];
        const bool ok =
            std::isfinite(hN[i]) && std::isfinite(vTopN[i]) && std::isfinite(lengthM[i]);
        s.horizontalN = ok ? hN[i] : 0.0;
        s.verticalCabinN = ok ? vTopN[i] - w * lengthM[i] : 0.0;
        s.tensionCabinN = signedTension(s.horizontalN, s.verticalCabinN);
        s.tensionTowerN = ok ? signedTension(hN[i], vTopN[i]) : 0.0;
        s.unstretchedLengthM = ok ? lengthM[i] : 0.0;
        s.spanM = c.spanM;
        s.riseM = c.riseM;
        s.anchorGlobalM = c.anchorGlobalM;
        s.forceOnCabinN = s.horizontalN * c.horizontalUnit + s.verticalCabinN * Vec3::UnitZ();
    }
    if (!std::isfinite(result.forceResidualN) || !std::isfinite(result.momentResidualNm)) {
        result.forceResidualN = std::numeric_limits<double>::max();
        result.momentResidualNm = std::numeric_limits<double>::max();
    }
    finish(result);
    return result;
}

}  // namespace m3
