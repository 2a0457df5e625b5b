#include "core/trajectory/CabinStart.hpp"

#include "core/feed/CabinTarget.hpp"

namespace m3 {

CabinStart planCabinStart(const Config& config, const FeedTarget& feed) {
    const CabinTarget target = cabinTargetFromFeed(feed.positionM, feed.axis, config.stewart,
                                                   config.planner.cabinTiltFraction);
    ThetaPlanner planner(config, ThetaMethod::Nlopt);
    ThetaPlanInput input;
    input.positionM = target.positionM;
    input.psiRad = target.psiRad;
    input.phiRad = target.phiRad;
    ThetaPlanOutput output;
    CabinStart start;
    start.status = planner.update(input, output);
    start.reason = output.reason;
    start.cabinPose << target.positionM, target.psiRad, target.phiRad, output.thetaRad;
    // The planner's statics are those of its final theta.
    for (int i = 0; i < kCableCount; ++i)
        start.lengthsM[i] = output.statics.cables[i].unstretchedLengthM;
    return start;
}

}  // namespace m3
