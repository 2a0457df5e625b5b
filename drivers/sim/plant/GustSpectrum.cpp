#include "drivers/sim/plant/GustSpectrum.hpp"

#include <Eigen/QR>
#include <cmath>

namespace m3::sim {

namespace {

constexpr double kPiValue = 3.14159265358979323846;
constexpr double kLongestRatio = 3.0;
constexpr double kShortestRatio = 8e-5;
constexpr int kFitPoints = 240;
constexpr double kLowestFt = 1e-3;
constexpr double kHighestFt = 2000.0;
constexpr double kSumWeight = 100.0;

double lorentzian(double ft, double tau) {
    const double x = 2.0 * kPiValue * ft * tau;
    return 4.0 * tau / (1.0 + x * x);
}

double kaimalUnit(double ft) {
    return 4.0 / std::pow(1.0 + 6.0 * ft, 5.0 / 3.0);
}

GustSpectrumFit fit() {
    constexpr int n = GustSpectrumFit::kTerms;
    GustSpectrumFit result;
    for (int k = 0; k < n; ++k)
        result.timeScaleRatio[k] = kLongestRatio * std::pow(kShortestRatio / kLongestRatio,
                                                            static_cast<double>(k) / (n - 1));
    Eigen::MatrixXd a(kFitPoints + 1, n);
    Eigen::VectorXd b(kFitPoints + 1);
    std::array<double, kFitPoints> ft{};
    for (int j = 0; j < kFitPoints; ++j) {
        ft[j] =
            kLowestFt * std::pow(kHighestFt / kLowestFt, static_cast<double>(j) / (kFitPoints - 1));
        const double target = kaimalUnit(ft[j]);
        for (int k = 0; k < n; ++k) a(j, k) = lorentzian(ft[j], result.timeScaleRatio[k]) / target;
        b[j] = 1.0;
    }
    a.row(kFitPoints).setConstant(kSumWeight);
    b[kFitPoints] = kSumWeight;
    // Active set: drop the terms that come out negative and fit again.
    std::array<bool, n> active{};
    active.fill(true);
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
    for (int pass = 0; pass < n; ++pass) {
        Eigen::MatrixXd reduced = a;
        for (int k = 0; k < n; ++k)
            if (!active[k]) reduced.col(k).setZero();
        v = reduced.colPivHouseholderQr().solve(b);
        bool negative = false;
        for (int k = 0; k < n; ++k) {
            if (!active[k]) v[k] = 0.0;
            if (v[k] < 0.0) {
                active[k] = false;
                negative = true;
            }
        }
        if (!negative) break;
    }
    for (int k = 0; k < n; ++k) v[k] = std::max(0.0, v[k]);
    v /= v.sum();
    for (int k = 0; k < n; ++k) result.varianceFraction[k] = v[k];
    for (int j = 0; j < kFitPoints; ++j) {
        double s = 0.0;
        for (int k = 0; k < n; ++k) s += v[k] * lorentzian(ft[j], result.timeScaleRatio[k]);
        result.maxRelativeError =
            std::max(result.maxRelativeError, std::fabs(s / kaimalUnit(ft[j]) - 1.0));
    }
    return result;
}

}  // namespace

const GustSpectrumFit& kaimalFit() {
    static const GustSpectrumFit f = fit();
    return f;
}

double kaimalSpectrum(double frequencyHz, double sigma, double timeScaleS) {
    return sigma * sigma * timeScaleS * kaimalUnit(frequencyHz * timeScaleS);
}

double fittedGustSpectrum(double frequencyHz, double sigma, double timeScaleS) {
    const GustSpectrumFit& f = kaimalFit();
    double s = 0.0;
    for (int k = 0; k < GustSpectrumFit::kTerms; ++k)
        s += f.varianceFraction[k] * lorentzian(frequencyHz * timeScaleS, f.timeScaleRatio[k]);
    return sigma * sigma * timeScaleS * s;
}

double fittedGustAutocorrelation(double lagS, double timeScaleS) {
    const GustSpectrumFit& f = kaimalFit();
    double r = 0.0;
    for (int k = 0; k < GustSpectrumFit::kTerms; ++k)
        r +=
            f.varianceFraction[k] * std::exp(-std::fabs(lagS) / (f.timeScaleRatio[k] * timeScaleS));
    return r;
}

}  // namespace m3::sim
