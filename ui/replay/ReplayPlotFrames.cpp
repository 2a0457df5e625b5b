#include "ui/replay/ReplayPlotFrames.hpp"

#include <limits>

namespace m3::ui {

std::vector<PlotFrame> replayPlotFrames(const ReplaySeries& s) {
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    std::vector<PlotFrame> frames;
    frames.reserve(s.errorTimeS.size());
    std::size_t pose = 0, plan = 0;
    double lastT = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < s.errorTimeS.size(); ++k) {
        const double t = s.errorTimeS[k];
        if (!(t > lastT)) continue;  // the plots take strictly increasing times
        lastT = t;
        PlotFrame f;
        f.timeS = t;
        for (int a = 0; a < 3; ++a) {
            f.cabinErrorMm[a] = static_cast<float>(s.cabinErrorMm[a][k]);
            f.feedErrorMm[a] = static_cast<float>(s.feedErrorMm[a][k]);
        }
        f.orientationErrorArcmin = static_cast<float>(s.feedOrientationErrorArcmin[k]);
        f.tensionsN.fill(kNaN);
        while (pose + 1 < s.poseTimeS.size() && s.poseTimeS[pose + 1] <= t) ++pose;
        for (int i = 0; i < 6; ++i)
            f.legStrokesM[i] = pose < s.poseTimeS.size() && s.poseTimeS[pose] <= t
                                   ? static_cast<float>(s.legLengthsM[i][pose])
                                   : kNaN;
        while (plan + 1 < s.planTimeS.size() && s.planTimeS[plan + 1] <= t) ++plan;
        const bool havePlan = plan < s.planTimeS.size() && s.planTimeS[plan] <= t;
        f.thetaDeg = havePlan ? static_cast<float>(s.planThetaDeg[plan]) : kNaN;
        f.plannerMs = havePlan ? static_cast<float>(s.planMs[plan]) : kNaN;
        frames.push_back(f);
    }
    return frames;
}

}  // namespace m3::ui
