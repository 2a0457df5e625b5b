#pragma once
// The via points of one feed path, made once before tracking starts (planning time: vectors
// are fine here). Coarse via points N_0..N_M are stored; fine via points are generated on demand
// from their index (the paper's arc has 1257 steps x 100 fine points; nothing that large is
// stored), and the desired feed between fine points is interpolated along s for a control loop
// at any rate. Everything the control loop calls is allocation-free.
//
// Placement along the path: N_i at s_i = min(i * spacing, L), so every step is exactly one
// spacing long except the last, which carries the remainder (L - (M-1) spacing, in (0, spacing]).
// Every step has finePerCoarse fine points evenly spaced along it. Nominal time is path length
// over the nominal speed (the short last step is passed in proportionally less time); the feed's
// time law (FeedTimeLaw: smooth start and stop over via.rampS) maps it to motion time, which is
// what judge-and-wait runs on. A hold (path without length) is cut into
// ceil(holdDuration / nominal step duration) steps of zero length at its point, without ramps.
#include <memory>
#include <vector>

#include "core/config/Config.hpp"
#include "core/trajectory/FeedPath.hpp"
#include "core/trajectory/FeedTimeLaw.hpp"
#include "core/trajectory/ViaPoints.hpp"

namespace m3 {

class ViaPointPlan {
  public:
    /// Throws std::invalid_argument for a null path or a via-point configuration that is not
    /// finite and positive.
    ViaPointPlan(std::shared_ptr<const FeedPath> path, const Config& config,
                 const ViaPointConfig& via = ViaPointConfig{});

    const FeedPath& path() const { return *path_; }
    const ViaPointConfig& via() const { return via_; }

    /// M: coarse steps. The coarse via points are N_0 .. N_M.
    int stepCount() const { return stepCount_; }
    int coarseCount() const { return stepCount_ + 1; }
    int finePerStep() const { return via_.finePerCoarse; }
    /// Index of the last fine via point, M * finePerCoarse (it is N_M).
    int lastFineIndex() const { return stepCount_ * via_.finePerCoarse; }
    /// Fine index of the synchronised point N_i: i * finePerCoarse.
    int fineIndexOfCoarse(int coarseIndex) const { return coarseIndex * via_.finePerCoarse; }
    /// Fine period of a full-length step at the nominal speed.
    double finePeriodS() const { return finePeriodS_; }
    /// Path length over the nominal speed (a hold: its steps times the step duration).
    double nominalDurationS() const { return coarse_.back().nominalTimeS; }
    /// Time to run the whole plan without a wait: nominal plus the ramps.
    double motionDurationS() const { return timeLaw_.motionDurationS(); }
    const FeedTimeLaw& timeLaw() const { return timeLaw_; }

    /// Nominal time at fractional fine progress (linear within each step), and its inverse;
    /// both clamp to the plan.
    double nominalTimeAt(double fineProgress) const;
    double progressAtNominalTime(double nominalS) const;
    /// Motion time at fractional fine progress on the plan's own law (a run without waits).
    double motionTimeAt(double fineProgress) const {
        return timeLaw_.motionAt(nominalTimeAt(fineProgress));
    }

    const CoarseViaPoint& coarse(int index) const {
        return coarse_[static_cast<std::size_t>(index)];
    }
    const std::vector<CoarseViaPoint>& coarsePoints() const { return coarse_; }

    /// Path length of a fine via point (index clamped to [0, lastFineIndex()]).
    double fineSM(int fineIndex) const;
    FineViaPoint fine(int fineIndex) const;

    /// Desired feed at fractional fine progress (fine index + fraction in [0, 1)): the path at
    /// s interpolated linearly between the neighbouring fine points, clamped to the plan.
    FeedTarget desiredFeedAt(double fineProgress) const;

  private:
    std::shared_ptr<const FeedPath> path_;
    ViaPointConfig via_;
    int stepCount_ = 0;
    double finePeriodS_ = 0.0;
    std::vector<CoarseViaPoint> coarse_;
    FeedTimeLaw timeLaw_;
};

}  // namespace m3
