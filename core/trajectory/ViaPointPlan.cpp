#include "core/trajectory/ViaPointPlan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace m3 {

namespace {

/// Steps of length `spacing` that cover `total`, the last one possibly shorter; the 1e-9
/// tolerance keeps a total that is a whole number of spacings from gaining a sliver step.
int stepsCovering(double total, double spacing) {
    return std::max(1, static_cast<int>(std::ceil(total / spacing - 1e-9)));
}

}  // namespace

ViaPointPlan::ViaPointPlan(std::shared_ptr<const FeedPath> path, const Config& config,
                           const ViaPointConfig& via)
    : path_(std::move(path)), via_(via) {
    if (!path_) throw std::invalid_argument("via points: no path");
    if (!std::isfinite(via.coarseSpacingM) || !(via.coarseSpacingM > 0.0))
        throw std::invalid_argument("via points: coarse spacing must be a finite number > 0");
    if (via.finePerCoarse < 1)
        throw std::invalid_argument("via points: fine points per coarse step must be >= 1");
    if (!std::isfinite(via.speedMPerS) || !(via.speedMPerS > 0.0))
        throw std::invalid_argument("via points: speed must be a finite number > 0");
    if (!std::isfinite(via.rampS) || via.rampS < 0.0)
        throw std::invalid_argument("via points: ramp duration must be a finite number >= 0");
    const double lengthM = path_->lengthM();
    if (!std::isfinite(lengthM) || lengthM < 0.0)
        throw std::invalid_argument("via points: the path length is not finite");
    finePeriodS_ = via.finePeriodS();

    const bool hold = lengthM == 0.0;
    if (hold) {
        const double durationS = path_->holdDurationS();
        if (!std::isfinite(durationS) || !(durationS > 0.0))
            throw std::invalid_argument("via points: a path without length needs a hold duration");
        stepCount_ = stepsCovering(durationS, via.stepDurationS());
    } else {
        stepCount_ = stepsCovering(lengthM, via.coarseSpacingM);
    }

    coarse_.reserve(static_cast<std::size_t>(stepCount_) + 1);
    for (int i = 0; i <= stepCount_; ++i) {
        CoarseViaPoint point;
        point.index = i;
        point.sM =
            hold ? 0.0 : (i == stepCount_ ? lengthM : std::min(i * via.coarseSpacingM, lengthM));
        point.nominalTimeS = hold ? i * via.stepDurationS() : point.sM / via.speedMPerS;
        const FeedPathPoint at = path_->at(point.sM);
        point.feed = FeedTarget{at.positionM, at.axis};
        point.cabin = cabinTargetFromFeed(at.positionM, at.axis, config.stewart,
                                          config.planner.cabinTiltFraction);
        coarse_.push_back(point);
    }
    timeLaw_ = FeedTimeLaw(coarse_.back().nominalTimeS, hold ? 0.0 : via.rampS);
}

double ViaPointPlan::nominalTimeAt(double fineProgress) const {
    const double last = lastFineIndex();
    const double p = fineProgress > 0.0 ? std::min(fineProgress, last) : 0.0;  // NaN -> 0
    const int step = std::min(static_cast<int>(p / via_.finePerCoarse), stepCount_ - 1);
    const double t0 = coarse_[static_cast<std::size_t>(step)].nominalTimeS;
    const double t1 = coarse_[static_cast<std::size_t>(step) + 1].nominalTimeS;
    return t0 + (t1 - t0) * (p - fineIndexOfCoarse(step)) / via_.finePerCoarse;
}

double ViaPointPlan::progressAtNominalTime(double nominalS) const {
    const double total = nominalDurationS();
    const double t = nominalS > 0.0 ? std::min(nominalS, total) : 0.0;
    // Every step but the last takes the full step duration.
    const int step =
        std::min(static_cast<int>(t / via_.stepDurationS()), std::max(0, stepCount_ - 1));
    const double t0 = coarse_[static_cast<std::size_t>(step)].nominalTimeS;
    const double t1 = coarse_[static_cast<std::size_t>(step) + 1].nominalTimeS;
    const double within = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
    return fineIndexOfCoarse(step) + within * via_.finePerCoarse;
}

double ViaPointPlan::fineSM(int fineIndex) const {
    const int f = std::clamp(fineIndex, 0, lastFineIndex());
    const int step = f / via_.finePerCoarse;
    if (step >= stepCount_) return coarse_.back().sM;
    const int j = f - step * via_.finePerCoarse;
    const double s0 = coarse_[static_cast<std::size_t>(step)].sM;
    const double s1 = coarse_[static_cast<std::size_t>(step) + 1].sM;
    return s0 + (s1 - s0) * j / via_.finePerCoarse;
}

FineViaPoint ViaPointPlan::fine(int fineIndex) const {
    FineViaPoint point;
    point.index = std::clamp(fineIndex, 0, lastFineIndex());
    point.coarseStep = point.index / via_.finePerCoarse;
    point.fineInStep = point.index - point.coarseStep * via_.finePerCoarse;
    point.sM = fineSM(point.index);
    point.nominalTimeS = nominalTimeAt(point.index);
    const FeedPathPoint at = path_->at(point.sM);
    point.feed = FeedTarget{at.positionM, at.axis};
    return point;
}

FeedTarget ViaPointPlan::desiredFeedAt(double fineProgress) const {
    const double last = lastFineIndex();
    const double progress = fineProgress > 0.0 ? std::min(fineProgress, last) : 0.0;  // NaN -> 0
    const double whole = std::floor(progress);
    const int f = static_cast<int>(whole);
    const double fraction = progress - whole;
    const double s0 = fineSM(f);
    const double s = fraction > 0.0 ? s0 + fraction * (fineSM(f + 1) - s0) : s0;
    const FeedPathPoint at = path_->at(s);
    return FeedTarget{at.positionM, at.axis};
}

}  // namespace m3
