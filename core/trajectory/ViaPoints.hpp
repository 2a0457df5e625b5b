#pragma once
// Via points of DESIGN §3.6 and the paper's Fig. 3: coarse (cabin) via points N_i every
// `coarseSpacingM` of path, each coarse step N_i -> N_{i+1} carrying `finePerCoarse` fine (feed)
// via points n_j evenly spaced along the step. Defaults are the paper's: 5 mm, 100 fine points, 5
// mm/s, hence a nominal coarse step of 1 s and a fine period of 10 ms.
#include "core/feed/CabinTarget.hpp"
#include "core/workspace/ReferencePaths.hpp"

namespace m3 {

struct ViaPointConfig {
    double coarseSpacingM = 0.005;  ///< path length between synchronised points
    int finePerCoarse = 100;        ///< fine via points per coarse step
    double speedMPerS = 0.005;      ///< nominal tracking speed along the path
    /// Smooth start and stop (FeedTimeLaw): motion time over which the feed's speed rises from
    /// zero to the nominal, and falls back at the end. 0: the paper's start at full speed.
    double rampS = 2.0;
    /// Nominal duration of one (full-length) coarse step.
    double stepDurationS() const { return coarseSpacingM / speedMPerS; }
    /// Fixed period of the fine via points (the micro side steps through them at this rate).
    double finePeriodS() const { return stepDurationS() / finePerCoarse; }
};

/// A synchronised point N_index: where the feed and the cabin are to be together.
struct CoarseViaPoint {
    int index = 0;
    double sM = 0.0;            ///< path length of the feed
    double nominalTimeS = 0.0;  ///< path length / nominal speed (a hold: index * step duration)
    FeedTarget feed;
    /// Cabin target carrying the feed, by cabinTargetFromFeed with planner.cabinTiltFraction.
    CabinTarget cabin;
};

/// The desired feed at one fine via point (global fine index = step * finePerCoarse + fineInStep).
struct FineViaPoint {
    int index = 0;
    int coarseStep = 0;  ///< step N_coarseStep -> N_coarseStep+1 (the last point: stepCount)
    int fineInStep = 0;  ///< 0 .. finePerCoarse - 1 (0 at a synchronised point)
    double sM = 0.0;
    double nominalTimeS = 0.0;  ///< path length / nominal speed (a hold: index * fine period)
    FeedTarget feed;
};

}  // namespace m3
