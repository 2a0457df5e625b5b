#pragma once
// What the commands that run the simulated world share (simulate, observe, queue run): the
// record directory (its lock, the refusal of a record already there, the move into place at
// the end), the stop on SIGINT and SIGTERM, the summary's JSON and the plots.
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <signal.h>

#include "app/m3ctl/Command.hpp"
#include "app/session/SimSession.hpp"
#include "core/records/OutputFiles.hpp"

namespace m3::cli {

/// What a record directory holds, in the order it is moved into place: summary.json last, as
/// the sign that the record is whole.
const std::vector<std::string>& recordNames();

/// The run's record directory at `outDir` (created if missing): refused with the reason when
/// another run holds it, or when it holds a record and overwrite is false.
std::unique_ptr<records::RecordDirectory> openRecordDirectory(
    const std::string& outDir, bool overwrite,
    const std::vector<std::string>& names = recordNames());

/// The signal that asked the run to stop (0: none). The handler only stores its number; the
/// session looks at it each cycle.
std::atomic<int>& stopSignal();

/// SIGINT and SIGTERM set stopSignal() while the object lives; the earlier handlers come back
/// after. Clears stopSignal() on construction.
class StopOnSignals {
  public:
    StopOnSignals();
    ~StopOnSignals();
    StopOnSignals(const StopOnSignals&) = delete;
    StopOnSignals& operator=(const StopOnSignals&) = delete;

  private:
    struct sigaction previous_[2]{};
};

/// rms and peak per axis (and the signed mean with `withMean`).
Json axesJson(const std::array<app::AxisStats, 3>& a, bool withMean = false);
/// The run's summary: every figure names its window ("figure_windows" into "windows") and is
/// null when its window holds no sample.
Json summaryJson(const app::RunSummary& r);
/// The platform's kinematic calibration: what was measured, the fit's figures (µm) and the
/// corrections (mm); the figures are null when the calibration failed before its fit.
Json platformCalibrationJson(const PlatformCalibrationReport& report);
/// Figs. 6-7 of `r` (cables_theta.png, errors.png); Fig. 8 (preadjustment.png) when both
/// preadjustment variants were run.
void writePlots(const std::filesystem::path& dir, const app::RunSummary& r,
                const app::RunSummary* with, const app::RunSummary* without);

}  // namespace m3::cli
