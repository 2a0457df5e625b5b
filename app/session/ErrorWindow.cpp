#include "app/session/ErrorWindow.hpp"

#include <algorithm>

namespace m3::app {

std::array<AxisStats, 3> ErrorWindow::Sums::mm(std::int64_t samples) const {
    const double n = static_cast<double>(std::max<std::int64_t>(1, samples));
    std::array<AxisStats, 3> out{};
    for (int a = 0; a < 3; ++a)
        out[a] = {1e3 * std::sqrt(sq[a] / n), 1e3 * peak[a], 1e3 * (sum[a] / n)};
    return out;
}

void ErrorWindow::add(double timeS, const Vec3& cabinErrorM, const Vec3& feedErrorM,
                      double orientationErrorRad) {
    span_.add(timeS);
    cabin_.add(cabinErrorM);
    feed_.add(feedErrorM);
    orientationSq_ += orientationErrorRad * orientationErrorRad;
    orientationPeak_ = std::max(orientationPeak_, orientationErrorRad);
    if (keepSeries_)
        for (int a = 0; a < 3; ++a) cabinSeriesM_[a].push_back(cabinErrorM[a]);
}

void ErrorWindow::addPaper(const Vec3& feedErrorPaperM) {
    ++paperSamples_;
    paper_.add(feedErrorPaperM);
}

WindowFigures ErrorWindow::figures(double sampleRateHz) const {
    WindowFigures f;
    f.span = span_;
    f.cabinErrorMm = cabin_.mm(span_.samples);
    f.feedErrorMm = feed_.mm(span_.samples);
    f.paperSamples = paperSamples_;
    f.feedErrorPaperMm = paper_.mm(paperSamples_);
    const double n = static_cast<double>(std::max<std::int64_t>(1, span_.samples));
    const double arcmin = radToDeg(1.0) * 60.0;
    f.feedOrientationErrorArcmin = {arcmin * std::sqrt(orientationSq_ / n),
                                    arcmin * orientationPeak_, 0.0};
    for (int a = 0; a < 3; ++a)
        if (cabin_.peak[a] > 0.0) {
            f.reductionPercent[a] = 100.0 * (1.0 - feed_.peak[a] / cabin_.peak[a]);
            if (a < 2)
                f.reductionHorizontalPercent =
                    std::min(f.reductionHorizontalPercent, *f.reductionPercent[a]);
        }
    if (keepSeries_)
        for (int a = 0; a < 3; ++a)
            f.cabinVibration[a] = records::vibrationOf(cabinSeriesM_[a], sampleRateHz);
    return f;
}

}  // namespace m3::app
