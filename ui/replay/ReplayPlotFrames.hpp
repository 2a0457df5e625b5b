#pragma once
// A recorded run's series as the live plots take them (ui/plots PlotFrame), so that the replay
// shows a run in the same charts the operator watched it in. One frame per error row; the legs
// and the plan's theta and time are taken at that instant (the newest row at or before it);
// tensions are not in the record (NaN: drawn as a gap).
#include <vector>

#include "ui/plots/PlotFrame.hpp"
#include "ui/replay/ReplaySeries.hpp"

namespace m3::ui {

std::vector<PlotFrame> replayPlotFrames(const ReplaySeries& series);

}  // namespace m3::ui
