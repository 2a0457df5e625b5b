#include "core/records/FigureStatistics.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace m3::records {
namespace {

// In-place radix-2 FFT (size a power of two): the figures need one spectrum per run, not speed.
void fft(std::vector<std::complex<double>>& a) {
    const std::size_t n = a.size();
    for (std::size_t i = 1, j = 0; i < n; ++i) {
        std::size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) std::swap(a[i], a[j]);
    }
    for (std::size_t len = 2; len <= n; len <<= 1) {
        const double angle = -2.0 * std::numbers::pi / static_cast<double>(len);
        const std::complex<double> step(std::cos(angle), std::sin(angle));
        for (std::size_t i = 0; i < n; i += len) {
            std::complex<double> w(1.0, 0.0);
            for (std::size_t k = 0; k < len / 2; ++k) {
                const std::complex<double> u = a[i + k];
                const std::complex<double> v = a[i + k + len / 2] * w;
                a[i + k] = u + v;
                a[i + k + len / 2] = u - v;
                w *= step;
            }
        }
    }
}

}  // namespace

std::optional<double> percentile(std::vector<double> v, double p) {
    if (v.empty()) return std::nullopt;
    const auto k =
        static_cast<std::size_t>(std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
}

Vibration vibrationOf(const std::vector<double>& x, double sampleRateHz) {
    Vibration out;
    const std::size_t n = x.size();
    if (n == 0) return out;
    double sum = 0.0;
    for (double v : x) sum += v;
    out.mean = sum / static_cast<double>(n);
    double sq = 0.0;
    for (double v : x) sq += (v - out.mean) * (v - out.mean);
    out.rmsAboutMean = std::sqrt(sq / static_cast<double>(n));
    if (n < static_cast<std::size_t>(kMinVibrationSamples) || !(sampleRateHz > 0.0)) return out;

    std::size_t segment = 1;
    while (segment * 2 <= std::min<std::size_t>(n, kMaxWelchSegment)) segment *= 2;
    const std::size_t hop = segment / 2;
    std::vector<double> window(segment);
    for (std::size_t k = 0; k < segment; ++k)
        window[k] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(k) /
                                         static_cast<double>(segment));
    std::vector<double> power(segment / 2 + 1, 0.0);
    std::vector<std::complex<double>> buffer(segment);
    // The straight line's fit on k = 0..m-1: slope and intercept from the sums.
    const double m = static_cast<double>(segment);
    const double kMean = 0.5 * (m - 1.0);
    double kVar = 0.0;
    for (std::size_t k = 0; k < segment; ++k)
        kVar += (static_cast<double>(k) - kMean) * (static_cast<double>(k) - kMean);
    for (std::size_t start = 0; start + segment <= n; start += hop) {
        double ySum = 0.0, kySum = 0.0;
        for (std::size_t k = 0; k < segment; ++k) ySum += x[start + k];
        const double yMean = ySum / m;
        for (std::size_t k = 0; k < segment; ++k)
            kySum += (static_cast<double>(k) - kMean) * (x[start + k] - yMean);
        const double slope = kySum / kVar;
        for (std::size_t k = 0; k < segment; ++k) {
            const double line = yMean + slope * (static_cast<double>(k) - kMean);
            buffer[k] = {(x[start + k] - line) * window[k], 0.0};
        }
        fft(buffer);
        for (std::size_t k = 0; k < power.size(); ++k) power[k] += std::norm(buffer[k]);
    }
    out.resolutionHz = sampleRateHz / m;
    out.segmentS = m / sampleRateHz;
    std::size_t best = 1;  // DC (bin 0) excluded
    for (std::size_t k = 2; k < power.size(); ++k)
        if (power[k] > power[best]) best = k;
    if (power[best] > 0.0) out.dominantHz = static_cast<double>(best) * out.resolutionHz;
    return out;
}

}  // namespace m3::records
