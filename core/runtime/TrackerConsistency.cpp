#include "core/runtime/TrackerConsistency.hpp"

#include <algorithm>
#include <cmath>

namespace m3 {

TrackerConsistency::TrackerConsistency(const SafetyLimits& limits) : limits_(limits) {}

void TrackerConsistency::reset() {
    seeded_ = false;
    historyCount_ = 0;
    historyHead_ = 0;
    deviationM_ = 0.0;
    windowChangeM_ = 0.0;
    latched_ = false;
}

void TrackerConsistency::update(const Transform& measured, const Transform& predicted, double nowS,
                                SafetyInputs& out) {
    if (latched_) {
        out.report(AlarmCode::TrackerDisagreement, 0, text_);
        return;
    }
    const Vec3 deviation = measured.translation() - predicted.translation();
    const Mat3 turn = measured.linear() * predicted.linear().transpose();
    const double angleRad = std::acos(std::clamp(0.5 * (turn.trace() - 1.0), -1.0, 1.0));
    if (!deviation.allFinite() || !std::isfinite(angleRad)) return;  // the estimator's business
    deviationM_ = deviation.norm();
    if (deviationM_ > limits_.supervision.trackerMaxDeviationM) {
        text_.format(
            "tracker's cabin %.1f mm from the encoder-predicted cabin (the model's stated error "
            "%.1f mm)",
            1e3 * deviationM_, 1e3 * limits_.supervision.trackerMaxDeviationM);
        out.report(AlarmCode::TrackerDisagreement, 0, text_);
        latched_ = true;
        return;
    } else if (angleRad > limits_.supervision.trackerMaxDeviationRad) {
        text_.format(
            "tracker's cabin turned %.2f deg from the encoder-predicted cabin (the model's stated "
            "error %.2f deg)",
            radToDeg(angleRad), radToDeg(limits_.supervision.trackerMaxDeviationRad));
        out.report(AlarmCode::TrackerDisagreement, 0, text_);
        latched_ = true;
        return;
    }

    const double dtS = seeded_ ? nowS - lastS_ : 0.0;
    if (!seeded_ || !(dtS >= 0.0) || dtS > 10.0 * kSampleS) {
        seeded_ = true;
        filtered_ = deviation;
        historyCount_ = 0;
        historyHead_ = 0;
        nextSampleS_ = nowS;
    } else {
        filtered_ += std::min(1.0, 2.0 * kPi * kFilterHz * dtS) * (deviation - filtered_);
    }
    lastS_ = nowS;
    if (nowS + 1e-9 < nextSampleS_) return;
    nextSampleS_ += kSampleS;
    history_[static_cast<std::size_t>(historyHead_)] = filtered_;
    historyHead_ = (historyHead_ + 1) % kHistory;
    historyCount_ = std::min(historyCount_ + 1, kHistory);

    // The largest change of the filtered deviation within the window ending now.
    const int span = std::min(
        kHistory - 1,
        static_cast<int>(std::lround(limits_.supervision.trackerDeviationWindowS / kSampleS)));
    if (historyCount_ <= span) {
        windowChangeM_ = 0.0;
        return;
    }
    double change = 0.0;
    for (int back = 1; back <= span; ++back) {
        const int index = ((historyHead_ - 1 - back) % kHistory + kHistory) % kHistory;
        change = std::max(change, (filtered_ - history_[static_cast<std::size_t>(index)]).norm());
    }
    windowChangeM_ = change;
    const double allowedM = limits_.supervision.trackerMaxDeviationRateMPerS *
                            limits_.supervision.trackerDeviationWindowS;
    if (change > allowedM) {
        text_.format(
            "tracker's cabin moved %.2f mm against the encoder-predicted cabin within %.1f s "
            "(at most %.2f mm: %.2f mm/s)",
            1e3 * change, limits_.supervision.trackerDeviationWindowS, 1e3 * allowedM,
            1e3 * limits_.supervision.trackerMaxDeviationRateMPerS);
        out.report(AlarmCode::TrackerDisagreement, 0, text_);
        latched_ = true;
    }
}

}  // namespace m3
