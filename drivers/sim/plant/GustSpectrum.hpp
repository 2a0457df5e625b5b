#pragma once
// The gusts' spectrum: the Kaimal spectrum of IEC 61400-1 (Ed. 3, Annex B; also EN 1991-1-4
// Annex B uses the same f^(-5/3) inertial range), one-sided, for a component of standard
// deviation sigma and integral time scale T = L / U:
//   S(f) = 4 sigma^2 T / (1 + 6 f T)^(5/3),   int_0^inf S df = sigma^2,   S(0) = 4 sigma^2 T,
// so the integral time scale of the process is exactly T and it falls as f^(-5/3) above
// f ~ 1 / (6 T).
// It is realised as a sum of kTerms independent Ornstein-Uhlenbeck processes (each exactly
// stepped, allocation-free), unit variance x_k with time scales tau_k T, weighted by
// sqrt(v_k): a Lorentzian 4 v_k tau_k T / (1 + (2 pi f tau_k T)^2) each. The time scales are
// log-spaced from 3 T down to 8e-5 T (f T up to 2000: 20 Hz at T = 100 s, far above the cabin's
// and cables' modes), and the variance fractions v_k >= 0 are a least-squares fit of the
// relative spectral error at 240 log-spaced f T in [1e-3, 2000] (non-negative: active set),
// with sum v_k = 1 held as a heavily weighted row and then normalised exactly. Fit quality:
// max relative error about 5 % over that range (GustSpectrumFit::maxRelativeError); above it the
// sum falls as f^(-2).
#include <array>

namespace m3::sim {

struct GustSpectrumFit {
    static constexpr int kTerms = 14;
    std::array<double, kTerms> timeScaleRatio{};    ///< tau_k: T_k / T
    std::array<double, kTerms> varianceFraction{};  ///< v_k, summing to 1
    double maxRelativeError = 0.0;                  ///< |fit / Kaimal - 1| over the fitted range
};

/// The fit, computed once (thread-safe static), never in a control loop.
const GustSpectrumFit& kaimalFit();

/// Kaimal one-sided spectral density (units^2 / Hz).
double kaimalSpectrum(double frequencyHz, double sigma, double timeScaleS);
/// The fitted sum's spectral density.
double fittedGustSpectrum(double frequencyHz, double sigma, double timeScaleS);
/// The fitted sum's autocorrelation coefficient at lag tau: sum v_k exp(-|tau| / (tau_k T)).
double fittedGustAutocorrelation(double lagS, double timeScaleS);

}  // namespace m3::sim
