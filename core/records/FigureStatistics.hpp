#pragma once
// The definitions the run's figures share wherever they are computed: the simulated session's
// summary (app/session) and the replay's recomputation from the record (ui/replay) call the
// same code, so that the two agree bit for bit on the same samples.
#include <optional>
#include <vector>

namespace m3::records {

/// The k-th smallest element with k = floor(p (n - 1)) (no interpolation); empty for none.
std::optional<double> percentile(std::vector<double> values, double p);

/// A series' vibration: its spread about its mean and where its power lies.
struct Vibration {
    double mean = 0.0;
    double rmsAboutMean = 0.0;
    /// The frequency of the largest bin of the Welch spectrum, DC excluded; empty when the
    /// series is shorter than kMinVibrationSamples.
    std::optional<double> dominantHz;
    double resolutionHz = 0.0;  ///< the spectrum's bin width (sample rate / segment length)
    double segmentS = 0.0;      ///< the length of one Welch segment
};

/// Welch's segments are the largest power of two up to this many samples (at 330 Hz, 49.6 s:
/// a resolution of 0.02 Hz, below the full-scale cabin's lowest modes of 0.12 Hz).
constexpr int kMaxWelchSegment = 16384;
constexpr int kMinVibrationSamples = 64;

/// Mean, rms about the mean (two-pass), and the dominant frequency of a series sampled at
/// `sampleRateHz`: Welch's method, Hann window, 50 % overlap, each segment's straight line
/// (least squares) removed so that a drift does not leak into every bin.
Vibration vibrationOf(const std::vector<double>& series, double sampleRateHz);

}  // namespace m3::records
