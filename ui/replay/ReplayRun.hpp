#pragma once
// A recorded run opened for replay (plain C++, no Qt): the record (run.sqlite, see
// core/records/RunRecorder.hpp) read once into memory, its figures recomputed from the rows
// (never read from summary.json), and the machine at any instant for the 3D view.
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/records/RunReader.hpp"
#include "ui/replay/ReplayFigures.hpp"
#include "ui/replay/ReplaySeries.hpp"
#include "ui/scene/SceneBuilder.hpp"
#include "ui/scene/SceneState.hpp"

namespace m3::ui {

/// A file the replay will not open: what() names the file and says why.
class ReplayRefused : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The machine at one instant of the run, as the record has it.
struct ReplayFrame {
    double timeS = 0.0;          ///< the instant asked for, clamped to the record
    double recordedTimeS = 0.0;  ///< the measurement row shown (the last at or before timeS)
    std::size_t measurementIndex = 0;
    int phase = -1;  ///< SupervisorState value at timeS (-1: before the first)
    std::string phaseName;
    Vec6 cabinPose = Vec6::Zero();  ///< the controller's cabin estimate (m, rad)
    Vec6 legLengthsM = Vec6::Zero();
    /// Cabin and feed error at the last errors row at or before timeS (mm); none outside
    /// the started phases (the record has errors only while preadjusting, tracking, holding).
    std::optional<std::array<double, 3>> cabinErrorMm;
    std::optional<std::array<double, 3>> feedErrorMm;
    SceneState scene;
};

class ReplayRun {
  public:
    /// Reads the whole record; throws ReplayRefused (naming the file) for a file that is not
    /// a run record, a record of another schema version, or one without measurements.
    explicit ReplayRun(const std::filesystem::path& recordPath);
    ~ReplayRun();
    ReplayRun(const ReplayRun&) = delete;
    ReplayRun& operator=(const ReplayRun&) = delete;

    const std::filesystem::path& path() const { return path_; }
    const records::RunInfo& info() const { return info_; }
    const Config& config() const { return builder_->config(); }
    /// Controller time of the record's first and last measurement.
    double startS() const { return startS_; }
    double endS() const { return endS_; }
    double durationS() const { return endS_ - startS_; }
    /// Rows left out of the record (record rate) or dropped: the figures are then computed
    /// from the rows kept and are no longer exactly the summary's.
    bool decimated() const { return decimated_; }

    const std::vector<ReplayFigure>& figures() const { return figures_; }
    /// The figure with this summary.json key; null if there is none.
    const ReplayFigure* figure(const std::string& key) const;

    const ReplaySeries& series() const { return series_; }
    /// The series restricted to fromS <= t <= toS (for a plot's visible window).
    ReplaySeries seriesIn(double fromS, double toS) const;

    /// The machine at timeS (clamped to the record), its scene built from the recorded
    /// configuration. Cable lengths are not in the record: the cables hang as the cabin
    /// statics at the recorded pose give them.
    ReplayFrame frameAt(double timeS) const;

  private:
    void load(const records::RunReader& reader);

    std::filesystem::path path_;
    records::RunInfo info_;
    std::unique_ptr<SceneBuilder> builder_;
    ReplaySeries series_;
    std::vector<ReplayFigure> figures_;
    double startS_ = 0.0;
    double endS_ = 0.0;
    bool decimated_ = false;
};

}  // namespace m3::ui
