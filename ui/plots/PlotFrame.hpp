#pragma once
// One sample of everything the live plots show, one per control cycle (330 Hz). The integrator
// maps the machine service's SeriesSample (and the snapshot's cables and legs) to it; the plots
// know nothing of the machine.
#include <array>

namespace m3::ui {

struct PlotFrame {
    double timeS = 0.0;  ///< the run's time; strictly increasing from one frame to the next
    std::array<float, 3> cabinErrorMm{};  ///< cabin position error, X/Y/Z
    std::array<float, 3> feedErrorMm{};   ///< feed position error, X/Y/Z
    float orientationErrorArcmin = 0.0F;  ///< angle between the feed's axis and the desired one
    std::array<float, 6> tensionsN{};     ///< cable tensions, cables 1-6
    std::array<float, 6> legStrokesM{};   ///< Stewart leg strokes, legs 1-6
    float thetaDeg = 0.0F;                ///< the planner's θ
    float plannerMs = 0.0F;               ///< the planner's computing time for this cycle's plan
};

}  // namespace m3::ui
