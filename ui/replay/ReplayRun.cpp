#include "ui/replay/ReplayRun.hpp"

#include <algorithm>
#include <cmath>

#include "core/config/ConfigLoader.hpp"
#include "core/records/RecordRows.hpp"
#include "core/records/RunSchema.hpp"
#include "core/runtime/Supervisor.hpp"

namespace m3::ui {
namespace {

// The run name SimSession gives an observation run (app/session: toString(Scenario)).
constexpr const char* kObservationRunName = "observations";
constexpr int kLastSupervisorState = static_cast<int>(SupervisorState::Fault);

std::string quotedPath(const std::filesystem::path& path) {
    std::string quoted = path.string();  // built in place: GCC 12 misreads "'" + s (-Wrestrict)
    quoted.insert(quoted.begin(), '\'');
    quoted.push_back('\'');
    return quoted;
}

std::string axisColumn(const char* prefix, int axis, const char* suffix) {
    return prefix + std::to_string(axis + 1) + suffix;
}

/// Index range [first, last) of a sorted time vector within fromS <= t <= toS.
std::pair<std::size_t, std::size_t> span(const std::vector<double>& timeS, double fromS,
                                         double toS) {
    const auto first = std::lower_bound(timeS.begin(), timeS.end(), fromS);
    const auto last = std::upper_bound(first, timeS.end(), toS);
    return {static_cast<std::size_t>(first - timeS.begin()),
            static_cast<std::size_t>(last - timeS.begin())};
}

template <typename T>
std::vector<T> slice(const std::vector<T>& v, std::pair<std::size_t, std::size_t> range) {
    const std::size_t last = std::min(range.second, v.size());
    const std::size_t first = std::min(range.first, last);
    return std::vector<T>(v.begin() + static_cast<long>(first),
                          v.begin() + static_cast<long>(last));
}

/// Last index with timeS[i] <= t (0 when t is before the first).
std::size_t lastAtOrBefore(const std::vector<double>& timeS, double t) {
    const auto after = std::upper_bound(timeS.begin(), timeS.end(), t);
    return after == timeS.begin() ? 0 : static_cast<std::size_t>(after - timeS.begin()) - 1;
}

std::string phaseName(int state) {
    if (state < 0 || state > kLastSupervisorState) return "";
    return toString(static_cast<SupervisorState>(state));
}

}  // namespace

ReplayRun::ReplayRun(const std::filesystem::path& recordPath) : path_(recordPath) {
    const std::string file = quotedPath(recordPath);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(recordPath, ec))
        throw ReplayRefused("no run record at " + file + " (no such file)");
    std::unique_ptr<records::RunReader> reader;
    std::vector<std::string> tables;
    try {
        reader = std::make_unique<records::RunReader>(recordPath);
        tables = reader->tables();
    } catch (const std::exception& e) {
        throw ReplayRefused(file + " is not a run record (" + e.what() + ")");
    }
    const auto has = [&](const std::string& table) {
        return std::find(tables.begin(), tables.end(), table) != tables.end();
    };
    if (!has(records::runTable().name))
        throw ReplayRefused(file + " is not a run record (an SQLite database without the " +
                            "'run' table a run record begins with)");
    try {
        info_ = reader->run();
    } catch (const std::exception& e) {
        throw ReplayRefused(file + " is not a readable run record (" + e.what() + ")");
    }
    if (info_.schemaVersion != records::kSchemaVersion)
        throw ReplayRefused(
            file + " is a run record of schema version " + std::to_string(info_.schemaVersion) +
            ", " + (info_.schemaVersion > records::kSchemaVersion ? "newer" : "older") +
            " than the version " + std::to_string(records::kSchemaVersion) + " this console reads");
    for (const records::TableSchema& table : records::rowTables()) {
        if (!has(table.name))
            throw ReplayRefused(file + " is not a complete run record (no table '" + table.name +
                                "')");
        const std::vector<std::string> columns = reader->columns(table.name);
        for (const records::ColumnSchema& column : table.columns)
            if (std::find(columns.begin(), columns.end(), column.name) == columns.end())
                throw ReplayRefused(file + " is not a complete run record (table '" + table.name +
                                    "' has no column '" + column.name + "')");
    }
    try {
        builder_ = std::make_unique<SceneBuilder>(
            loadConfigFromString(info_.configYaml, recordPath.string() + " (run.config_yaml)"));
    } catch (const std::exception& e) {
        throw ReplayRefused(file + ": the configuration stored in the record cannot be read (" +
                            e.what() + ")");
    }
    try {
        load(*reader);
    } catch (const std::exception& e) {
        throw ReplayRefused(file + ": reading the record failed (" + e.what() + ")");
    }
    if (series_.poseTimeS.empty())
        throw ReplayRefused(file + " holds no measurements: there is nothing to replay");
    startS_ = series_.poseTimeS.front();
    endS_ = series_.poseTimeS.back();
    // The record rate leaves rows out by design (RunRecorder writes it in the notes); a full
    // queue drops rows. Either way the figures come from fewer cycles than the summary's.
    decimated_ = info_.rowsDropped > 0 || info_.notes.find("recorded at") != std::string::npos;
    figures_ = computeReplayFigures(series_);
    // An observation run's summary counts only the cycles spent observing a source (the
    // session's statistics gate), which the record does not mark: figures over the tracking
    // would differ from it, so they are not shown.
    if (info_.name == kObservationRunName)
        for (ReplayFigure& f : figures_)
            if (f.window == FigureWindow::Tracking || f.window == FigureWindow::TrackingFirst20s ||
                f.window == FigureWindow::TrackingAfter20s) {
                f.value.reset();
                f.unavailableReason =
                    "an observation run counts only its observing spans, which the record does "
                    "not mark";
            }
}

ReplayRun::~ReplayRun() = default;

void ReplayRun::load(const records::RunReader& reader) {
    ReplaySeries& s = series_;
    s.poseTimeS = reader.series("measurements", "t_s");
    const char* poseColumns[6] = {"cabin_x_m",     "cabin_y_m",     "cabin_z_m",
                                  "cabin_psi_rad", "cabin_phi_rad", "cabin_theta_rad"};
    for (int k = 0; k < 6; ++k) s.cabinPose[k] = reader.series("measurements", poseColumns[k]);
    for (int i = 0; i < records::kAxes; ++i)
        s.legLengthsM[i] = reader.series("measurements", axisColumn("leg", i, "_m"));

    s.errorTimeS = reader.series("errors", "t_s");
    const char* cabinColumns[3] = {"cabin_ex_m", "cabin_ey_m", "cabin_ez_m"};
    const char* feedColumns[3] = {"feed_ex_m", "feed_ey_m", "feed_ez_m"};
    const auto inMm = [](const std::vector<double>& m) {
        std::vector<double> mm(m.size());
        std::transform(m.begin(), m.end(), mm.begin(), [](double v) { return 1e3 * v; });
        return mm;
    };
    for (int a = 0; a < 3; ++a) {
        s.cabinErrorM[a] = reader.series("errors", cabinColumns[a]);
        s.feedErrorM[a] = reader.series("errors", feedColumns[a]);
        s.cabinErrorMm[a] = inMm(s.cabinErrorM[a]);
        s.feedErrorMm[a] = inMm(s.feedErrorM[a]);
    }
    s.feedOrientationErrorRad = reader.series("errors", "feed_orientation_rad");
    // The paper's measure: in records written since it was added (NaN before).
    const std::vector<std::string> errorColumns = reader.columns("errors");
    const char* paperColumns[3] = {"feed_paper_ex_m", "feed_paper_ey_m", "feed_paper_ez_m"};
    for (int a = 0; a < 3; ++a)
        s.feedErrorPaperM[a] = std::find(errorColumns.begin(), errorColumns.end(),
                                         paperColumns[a]) != errorColumns.end()
                                   ? reader.series("errors", paperColumns[a])
                                   : std::vector<double>(s.errorTimeS.size(), NAN);
    const double arcmin = radToDeg(1.0) * 60.0;
    for (double rad : s.feedOrientationErrorRad)
        s.feedOrientationErrorArcmin.push_back(arcmin * rad);

    s.planTimeS = reader.series("planner", "t_s");
    for (double rad : reader.series("planner", "theta_rad"))
        s.planThetaDeg.push_back(radToDeg(rad));
    s.planMs = reader.series("planner", "plan_ms");

    s.waitStartS = reader.series("waits", "start_s");
    s.waitDurationS = reader.series("waits", "duration_s");

    const std::vector<double> eventTimeS = reader.series("events", "t_s");
    const std::vector<std::string> kinds = reader.texts("events", "kind");
    const std::vector<std::string> names = reader.texts("events", "name");
    const std::vector<std::string> texts = reader.texts("events", "text");
    const std::vector<std::int64_t> codes = reader.integers("events", "code");
    for (std::size_t i = 0; i < eventTimeS.size(); ++i) {
        if (kinds[i] == "alarm") {
            s.alarmTimeS.push_back(eventTimeS[i]);
            s.alarmTexts.push_back(texts[i]);
        } else if (names[i] == "state") {
            const int state = static_cast<int>(codes[i]);
            s.phases.push_back({eventTimeS[i], state, phaseName(state)});
        }
    }
    s.loopPeriodS = reader.series("loop_timing", "period_s");
    s.loopOverrun = reader.integers("loop_timing", "overrun");
}

const ReplayFigure* ReplayRun::figure(const std::string& key) const {
    const auto it = std::find_if(figures_.begin(), figures_.end(),
                                 [&](const ReplayFigure& f) { return f.key == key; });
    return it == figures_.end() ? nullptr : &*it;
}

ReplaySeries ReplayRun::seriesIn(double fromS, double toS) const {
    const ReplaySeries& s = series_;
    ReplaySeries out;
    const auto poses = span(s.poseTimeS, fromS, toS);
    out.poseTimeS = slice(s.poseTimeS, poses);
    for (int k = 0; k < 6; ++k) {
        out.cabinPose[k] = slice(s.cabinPose[k], poses);
        out.legLengthsM[k] = slice(s.legLengthsM[k], poses);
    }
    const auto errors = span(s.errorTimeS, fromS, toS);
    out.errorTimeS = slice(s.errorTimeS, errors);
    for (int a = 0; a < 3; ++a) {
        out.cabinErrorMm[a] = slice(s.cabinErrorMm[a], errors);
        out.feedErrorMm[a] = slice(s.feedErrorMm[a], errors);
        out.cabinErrorM[a] = slice(s.cabinErrorM[a], errors);
        out.feedErrorM[a] = slice(s.feedErrorM[a], errors);
        out.feedErrorPaperM[a] = slice(s.feedErrorPaperM[a], errors);
    }
    out.feedOrientationErrorArcmin = slice(s.feedOrientationErrorArcmin, errors);
    out.feedOrientationErrorRad = slice(s.feedOrientationErrorRad, errors);
    const auto plans = span(s.planTimeS, fromS, toS);
    out.planTimeS = slice(s.planTimeS, plans);
    out.planThetaDeg = slice(s.planThetaDeg, plans);
    out.planMs = slice(s.planMs, plans);
    for (std::size_t i = 0; i < s.waitStartS.size(); ++i)
        if (s.waitStartS[i] >= fromS && s.waitStartS[i] <= toS) {
            out.waitStartS.push_back(s.waitStartS[i]);
            out.waitDurationS.push_back(s.waitDurationS[i]);
        }
    // The phase in force at fromS comes along, so that the window knows its first phase.
    for (const ReplayPhaseChange& change : s.phases)
        if (change.timeS <= toS) {
            if (change.timeS < fromS && !out.phases.empty() && out.phases.back().timeS < fromS)
                out.phases.back() = change;
            else
                out.phases.push_back(change);
        }
    for (std::size_t i = 0; i < s.alarmTimeS.size(); ++i)
        if (s.alarmTimeS[i] >= fromS && s.alarmTimeS[i] <= toS) {
            out.alarmTimeS.push_back(s.alarmTimeS[i]);
            out.alarmTexts.push_back(s.alarmTexts[i]);
        }
    return out;
}

ReplayFrame ReplayRun::frameAt(double timeS) const {
    const ReplaySeries& s = series_;
    ReplayFrame frame;
    frame.timeS = std::clamp(std::isfinite(timeS) ? timeS : startS_, startS_, endS_);
    const std::size_t i = lastAtOrBefore(s.poseTimeS, frame.timeS);
    frame.measurementIndex = i;
    frame.recordedTimeS = s.poseTimeS[i];
    for (int k = 0; k < 6; ++k) {
        frame.cabinPose[k] = s.cabinPose[k][i];
        frame.legLengthsM[k] = s.legLengthsM[k][i];
    }
    frame.phase = phaseAt(s.phases, frame.timeS);
    frame.phaseName = phaseName(frame.phase);
    if (!s.errorTimeS.empty() && s.errorTimeS.front() <= frame.timeS) {
        const int state = frame.phase;
        const bool started = state == static_cast<int>(SupervisorState::Preadjusting) ||
                             state == static_cast<int>(SupervisorState::Tracking) ||
                             state == static_cast<int>(SupervisorState::Holding);
        if (started) {
            const std::size_t e = lastAtOrBefore(s.errorTimeS, frame.timeS);
            frame.cabinErrorMm = {s.cabinErrorMm[0][e], s.cabinErrorMm[1][e], s.cabinErrorMm[2][e]};
            frame.feedErrorMm = {s.feedErrorMm[0][e], s.feedErrorMm[1][e], s.feedErrorMm[2][e]};
        }
    }
    SceneInput input;
    input.cabinPose = frame.cabinPose;
    input.legLengthsM = frame.legLengthsM;
    frame.scene = builder_->build(input);
    return frame;
}

}  // namespace m3::ui
