#pragma once
// The error statistics of one window of a run (the tracking, the preadjustment): rms, peak and
// mean per axis of the cabin error, the true feed error and the paper's measure of the feed
// error, the feed's orientation error, and the cabin error's vibration. The replay
// (ui/replay/ReplayFigures.cpp) accumulates the same sums in the same order.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry/Pose.hpp"
#include "core/records/FigureStatistics.hpp"

namespace m3::app {

struct AxisStats {
    double rms = 0.0;
    double peak = 0.0;
    double mean = 0.0;  ///< signed: the offset the rms includes
};

/// Which cycles a figure is taken over: how many, and the controller times of the first and
/// the last (NaN without any).
struct WindowSpan {
    std::int64_t samples = 0;
    double fromS = NAN;
    double toS = NAN;
    void add(double timeS) {
        if (samples++ == 0) fromS = timeS;
        toS = timeS;
    }
};

struct WindowFigures {
    WindowSpan span;
    std::array<AxisStats, 3> cabinErrorMm{};
    std::array<AxisStats, 3> feedErrorMm{};
    AxisStats feedOrientationErrorArcmin;
    /// The paper's measure: cycles with a locked tracker sample and the legs' forward
    /// kinematics solved (may be fewer than span.samples).
    std::int64_t paperSamples = 0;
    std::array<AxisStats, 3> feedErrorPaperMm{};
    /// 1 - feed peak / cabin peak per axis (empty where the cabin never erred).
    std::array<std::optional<double>, 3> reductionPercent{};
    /// The worse of X and Y (the paper's horizontal claim), 100 when neither erred.
    double reductionHorizontalPercent = 100.0;
    /// Filled when the window keeps its series (the tracking).
    std::array<records::Vibration, 3> cabinVibration{};
};

class ErrorWindow {
  public:
    /// keepCabinSeries: keep every cycle's cabin error for the vibration figures.
    explicit ErrorWindow(bool keepCabinSeries = false) : keepSeries_(keepCabinSeries) {}

    void add(double timeS, const Vec3& cabinErrorM, const Vec3& feedErrorM,
             double orientationErrorRad);
    void addPaper(const Vec3& feedErrorPaperM);
    /// sampleRateHz: of the kept series (the control rate).
    WindowFigures figures(double sampleRateHz) const;
    std::int64_t samples() const { return span_.samples; }

  private:
    struct Sums {
        std::array<double, 3> sq{}, sum{}, peak{};
        void add(const Vec3& e) {
            for (int a = 0; a < 3; ++a) {
                sq[a] += e[a] * e[a];
                sum[a] += e[a];
                peak[a] = std::max(peak[a], std::abs(e[a]));
            }
        }
        std::array<AxisStats, 3> mm(std::int64_t samples) const;
    };
    bool keepSeries_;
    WindowSpan span_;
    Sums cabin_, feed_, paper_;
    std::int64_t paperSamples_ = 0;
    double orientationSq_ = 0.0, orientationPeak_ = 0.0;
    std::array<std::vector<double>, 3> cabinSeriesM_;
};

}  // namespace m3::app
