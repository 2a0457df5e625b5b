#include "app/m3ctl/RunOutputs.hpp"

#include <cmath>

#include "app/plots/PngPlot.hpp"

namespace m3::cli {
namespace {

std::atomic<int> gStopSignal{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch this");

void onStopSignal(int signal) {
    gStopSignal.store(signal, std::memory_order_relaxed);
}

constexpr int kStopSignals[2] = {SIGINT, SIGTERM};

plots::Series seriesOf(const std::string& name, const std::vector<double>& t,
                       const std::vector<double>& y) {
    return {name, t, y};
}

std::vector<double> column(const std::vector<std::array<double, 3>>& v, int k) {
    std::vector<double> out;
    out.reserve(v.size());
    for (const auto& a : v) out.push_back(a[k]);
    return out;
}

}  // namespace

const std::vector<std::string>& recordNames() {
    static const std::vector<std::string> names = {
        "run.sqlite",       "run.sqlite-wal", "run.sqlite-shm",    "run.sqlite-journal",
        "cables_theta.png", "errors.png",     "preadjustment.png", "summary.json"};
    return names;
}

std::unique_ptr<records::RecordDirectory> openRecordDirectory(
    const std::string& outDir, bool overwrite, const std::vector<std::string>& names) {
    const std::filesystem::path dir(outDir);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw UsageError("--out: cannot create " + outDir + ": " + ec.message());
    try {
        return std::make_unique<records::RecordDirectory>(dir, names, overwrite);
    } catch (const records::OutputRefused& e) {
        if (e.why == records::OutputRefused::Why::HoldsRecord)
            throw RefusedError(std::string("--out: ") + e.what() + " (--overwrite replaces it)");
        throw RefusedError(std::string("--out: ") + e.what());
    }
}

std::atomic<int>& stopSignal() {
    return gStopSignal;
}

StopOnSignals::StopOnSignals() {
    gStopSignal.store(0, std::memory_order_relaxed);
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    for (int k = 0; k < 2; ++k) ::sigaction(kStopSignals[k], &action, &previous_[k]);
}

StopOnSignals::~StopOnSignals() {
    for (int k = 0; k < 2; ++k) ::sigaction(kStopSignals[k], &previous_[k], nullptr);
}

Json axesJson(const std::array<app::AxisStats, 3>& a, bool withMean) {
    Json j;
    const char* names[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        j[names[k]] = {{"rms", a[k].rms}, {"peak", a[k].peak}};
        if (withMean) j[names[k]]["mean"] = a[k].mean;
    }
    return j;
}

namespace {

Json orNull(bool have, Json value) {
    return have ? std::move(value) : Json(nullptr);
}

Json timeOrNull(double t) {
    return std::isfinite(t) ? Json(t) : Json(nullptr);
}

Json spanJson(const app::WindowSpan& span, std::vector<std::string> phases, std::string what) {
    return {{"phases", std::move(phases)},
            {"what", std::move(what)},
            {"samples", span.samples},
            {"from_s", timeOrNull(span.fromS)},
            {"to_s", timeOrNull(span.toS)}};
}

Json windowsJson(const app::RunSummary& r) {
    const std::vector<std::string> started = {"preadjusting", "tracking", "holding"};
    Json loop = spanJson({}, started,
                         "the real-time loop's timed cycles (--real-time only), from start on");
    loop["samples"] = r.loopTiming.cycles;
    Json trackingJson = spanJson(r.tracking.span, {"tracking"},
                                 "every cycle the supervisor tracked (an observation: its "
                                 "observing spans only)");
    trackingJson["paper_samples"] = r.tracking.paperSamples;
    Json preadjustingJson =
        spanJson(r.preadjusting.span, {"preadjusting"}, "every cycle of the preadjustment");
    preadjustingJson["paper_samples"] = r.preadjusting.paperSamples;
    return {
        {"tracking", trackingJson},
        {"preadjusting", preadjustingJson},
        {"started", spanJson(r.started, started,
                             "every cycle from the first that preadjusted, tracked or held on")},
        {"first_20s", spanJson(r.first20s, started, "the started cycles within 20 s of the first")},
        {"tracking_first_20s", spanJson(r.trackingFirst20s, {"tracking"},
                                        "the tracking cycles within 20 s of the start")},
        {"tracking_after_20s",
         spanJson(r.trackingAfter20s, {"tracking"}, "the tracking cycles later than that")},
        {"real_time_loop", loop},
        {"whole_run",
         {{"phases", "all"},
          {"what", "the whole run, bring-up included"},
          {"from_s", 0.0},
          {"to_s", r.simTimeS}}},
    };
}

// Each figure's window (a key of "windows").
Json figureWindowsJson() {
    Json j;
    for (const char* k : {"samples", "cabin_error_mm", "feed_error_mm", "feed_error_paper_mm",
                          "feed_orientation_error_arcmin", "cabin_vibration_mm",
                          "cabin_error_reduction_percent", "cabin_error_reduction_by_axis_percent"})
        j[k] = "tracking";
    j["preadjustment"] = "preadjusting";
    for (const char* k : {"loop_us", "max_feed_step_mm", "tracker_deviation_max_mm",
                          "tracker_deviation_change_max_mm"})
        j[k] = "started";
    j["cabin_peak_to_peak_first_20s_mm"] = "first_20s";
    j["feed_peak_initial_mm"] = "tracking_first_20s";
    j["feed_peak_steady_mm"] = "tracking_after_20s";
    j["loop_timing"] = "real_time_loop";
    for (const char* k : {"waits", "planner_ms", "alarms", "sim_time_s", "wall_s"})
        j[k] = "whole_run";
    return j;
}

Json reductionByAxisJson(const app::WindowFigures& f) {
    const char* names[] = {"x", "y", "z"};
    Json j;
    int worst = -1;
    for (int a = 0; a < 3; ++a) {
        j[names[a]] = f.reductionPercent[a] ? Json(*f.reductionPercent[a]) : Json(nullptr);
        if (f.reductionPercent[a] &&
            (worst < 0 || *f.reductionPercent[a] < *f.reductionPercent[worst]))
            worst = a;
    }
    j["worst"] = worst < 0 ? Json(nullptr) : Json(*f.reductionPercent[worst]);
    j["worst_axis"] = worst < 0 ? Json(nullptr) : Json(names[worst]);
    return j;
}

Json vibrationJson(const app::RunSummary& r) {
    const auto& v = r.tracking.cabinVibration;
    if (r.tracking.span.samples == 0) return nullptr;
    const char* names[] = {"x", "y", "z"};
    Json j;
    for (int a = 0; a < 3; ++a)
        j[names[a]] = {{"rms", 1e3 * v[a].rmsAboutMean},
                       {"dominant_hz", v[a].dominantHz ? Json(*v[a].dominantHz) : Json(nullptr)}};
    j["frequency_resolution_hz"] = v[0].dominantHz ? Json(v[0].resolutionHz) : Json(nullptr);
    j["segment_s"] = v[0].dominantHz ? Json(v[0].segmentS) : Json(nullptr);
    j["method"] =
        "rms about the window's mean; dominant_hz: the largest bin of a Welch spectrum of the "
        "cabin error (Hann window, 50 % overlap, each segment's straight line removed, DC "
        "excluded); segments of up to 16384 cycles";
    return j;
}

Json phaseErrorsJson(const app::WindowFigures& f) {
    const bool have = f.span.samples > 0;
    return {{"samples", f.span.samples},
            {"cabin_error_mm", orNull(have, axesJson(f.cabinErrorMm, true))},
            {"feed_error_mm", orNull(have, axesJson(f.feedErrorMm))},
            {"feed_error_paper_mm", orNull(f.paperSamples > 0, axesJson(f.feedErrorPaperMm))},
            {"feed_orientation_error_arcmin",
             orNull(have, Json{{"rms", f.feedOrientationErrorArcmin.rms},
                               {"peak", f.feedOrientationErrorArcmin.peak}})}};
}

}  // namespace

Json summaryJson(const app::RunSummary& r) {
    const bool tracked = r.samples > 0;
    const bool started = r.started.samples > 0;
    const bool timed = r.loopTiming.cycles > 0;
    const bool planned = r.plans > 0;
    const app::WindowFigures& t = r.tracking;
    return {
        {"scenario", r.scenario},
        {"completed", r.completed},
        {"stop_reason", r.stopReason.empty() ? Json(nullptr) : Json(r.stopReason)},
        {"outer_loop", r.outerLoop},
        {"ramp_s", r.rampS},
        {"final_state", r.finalState},
        {"windows", windowsJson(r)},
        {"figure_windows", figureWindowsJson()},
        {"samples", r.samples},
        {"cabin_error_mm", orNull(tracked, axesJson(r.cabinErrorMm, true))},
        {"cabin_vibration_mm", vibrationJson(r)},
        {"feed_error_mm", orNull(tracked, axesJson(r.feedErrorMm))},
        {"feed_error_paper_mm", orNull(t.paperSamples > 0, axesJson(t.feedErrorPaperMm))},
        {"feed_orientation_error_arcmin",
         orNull(tracked, Json{{"rms", r.feedOrientationErrorArcmin.rms},
                              {"peak", r.feedOrientationErrorArcmin.peak}})},
        {"cabin_error_reduction_percent",
         orNull(tracked && (t.reductionPercent[0] || t.reductionPercent[1]),
                Json(r.cabinReductionPercent))},
        {"cabin_error_reduction_by_axis_percent", orNull(tracked, reductionByAxisJson(t))},
        {"preadjustment", phaseErrorsJson(r.preadjusting)},
        {"waits", {{"count", r.waitCount}, {"total_s", r.waitTotalS}}},
        {"planner_ms", orNull(planned, Json{{"median", r.plannerMsMedian},
                                            {"p99", r.plannerMsP99},
                                            {"max", r.plannerMsMax}})},
        {"loop_us",
         orNull(started,
                Json{{"median", r.loopUsMedian}, {"p99", r.loopUsP99}, {"max", r.loopUsMax}})},
        {"max_feed_step_mm", orNull(r.started.samples > 1, Json(r.maxFeedStepMm))},
        {"cabin_peak_to_peak_first_20s_mm",
         orNull(r.first20s.samples > 0, Json(r.cabinPeakToPeakFirst20sMm))},
        {"feed_peak_initial_mm", orNull(r.trackingFirst20s.samples > 0, Json(r.feedPeakInitialMm))},
        {"feed_peak_steady_mm", orNull(r.trackingAfter20s.samples > 0, Json(r.feedPeakSteadyMm))},
        {"tracker_deviation_max_mm", orNull(started, Json(r.trackerDeviationMaxMm))},
        {"tracker_deviation_change_max_mm", orNull(started, Json(r.trackerDeviationChangeMaxMm))},
        {"preadjust_from", poseToJsonDeg(r.preadjustFrom)},
        {"preadjust_to", poseToJsonDeg(r.preadjustTo)},
        {"alarms", r.alarms},
        {"loop_timing",
         {{"cycles", r.loopTiming.cycles},
          {"period_ms_median", orNull(timed, Json(r.loopTiming.periodMsMedian))},
          {"jitter_ms_p99", orNull(timed, Json(r.loopTiming.jitterMsP99))},
          {"jitter_ms_max", orNull(timed, Json(r.loopTiming.jitterMsMax))},
          {"overruns", orNull(timed, Json(r.loopTiming.overruns))}}},
        {"sim_time_s", r.simTimeS},
        {"wall_s", r.wallS}};
}

void writePlots(const std::filesystem::path& dir, const app::RunSummary& r,
                const app::RunSummary* with, const app::RunSummary* without) {
    const auto& s = r.series;
    std::string error;
    // Fig. 6: cable lengths and theta.
    plots::Chart lengths{"Unstretched cable lengths", "time (s)", "L0 (m)", {}};
    for (int i = 0; i < kCableCount; ++i) {
        std::vector<double> y;
        for (const auto& l : s.unstretchedLengthsM) y.push_back(l[i]);
        lengths.series.push_back(seriesOf("cable " + std::to_string(i + 1), s.timeS, y));
    }
    plots::Chart theta{"Cabin rotation theta (eq. 2)",
                       "time (s)",
                       "theta (deg)",
                       {seriesOf("theta", s.timeS, s.thetaDeg)}};
    if (!plots::writePng((dir / "cables_theta.png").string(), {lengths, theta}, error))
        throw RefusedError(error);
    // Fig. 7: cabin against feed error per axis.
    std::vector<plots::Chart> errors;
    const char* names[] = {"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k)
        errors.push_back({std::string("Position error in ") + names[k],
                          "time (s)",
                          "error (mm)",
                          {seriesOf("cabin", s.timeS, column(s.cabinErrorMm, k)),
                           seriesOf("feed", s.timeS, column(s.feedErrorMm, k))}});
    if (!plots::writePng((dir / "errors.png").string(), errors, error)) throw RefusedError(error);
    // Fig. 8: with and without preadjustment.
    if (with != nullptr && without != nullptr) {
        std::vector<plots::Chart> compare;
        for (int k = 0; k < 2; ++k)
            compare.push_back(
                {std::string("Errors with and without preadjustment, ") + names[k],
                 "time since start (s)",
                 "error (mm)",
                 {seriesOf("cabin, with", with->series.timeS, column(with->series.cabinErrorMm, k)),
                  seriesOf("feed, with", with->series.timeS, column(with->series.feedErrorMm, k)),
                  seriesOf("cabin, without", without->series.timeS,
                           column(without->series.cabinErrorMm, k)),
                  seriesOf("feed, without", without->series.timeS,
                           column(without->series.feedErrorMm, k))}});
        if (!plots::writePng((dir / "preadjustment.png").string(), compare, error))
            throw RefusedError(error);
    }
}

}  // namespace m3::cli

namespace m3::cli {

Json platformCalibrationJson(const PlatformCalibrationReport& report) {
    const CalibrationResult& f = report.fit;
    const bool fitted = f.status == CalibrationResult::Status::Ok;
    const auto um = [fitted](double m) { return fitted ? Json(1e6 * m) : Json(nullptr); };
    const auto corrections = [fitted](const std::array<Vec3, kLegCount>& c) {
        if (!fitted) return Json(nullptr);
        Json legs = Json::array();
        for (const Vec3& v : c) legs.push_back({1e3 * v.x(), 1e3 * v.y(), 1e3 * v.z()});
        return legs;
    };
    Json legRms = Json::array();
    Json legSigma = Json::array();
    for (int i = 0; i < kLegCount; ++i) {
        legRms.push_back(um(f.legResidualRmsAfterM[i]));
        legSigma.push_back(um(f.predictedLengthSigmaM[i]));
    }
    return {
        {"ok", report.ok},
        {"reason", report.ok ? Json(nullptr) : Json(report.reason)},
        {"poses", static_cast<int>(report.poses.size())},
        {"jogs_refused", report.jogsRefused},
        {"duration_s", report.durationS},
        {"window", "Homed, the platform at rest at each pose (settle, then average)"},
        {"residual_um",
         {{"layout_rms", um(f.residualRmsBeforeM)},
          {"calibrated_rms", um(f.residualRmsAfterM)},
          {"calibrated_max", um(f.residualMaxAfterM)},
          {"calibrated_rms_per_leg", legRms},
          {"held_out_rms",
           fitted && f.validationPoses > 0 ? Json(1e6 * f.validationRmsM) : Json(nullptr)},
          {"held_out_poses", f.validationPoses}}},
        {"predicted_length_sigma_um_per_leg", legSigma},
        {"base_joint_corrections_mm", corrections(f.baseJointCorrectionM)},
        {"platform_joint_corrections_mm", corrections(f.platformJointCorrectionM)},
        {"start_pose_change",
         {{"position_mm", report.ok ? Json(report.startShiftMm) : Json(nullptr)},
          {"orientation_arcmin", report.ok ? Json(report.startTiltArcmin) : Json(nullptr)}}},
    };
}

}  // namespace m3::cli
