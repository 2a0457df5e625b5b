#pragma once
// What the observations page computes, as plain functions (no widgets): the visibility of a
// source over the night, the feed path an observation would follow (for the 3D view's
// preview), and the source coordinates an operator types. The page runs the first two on a
// worker thread (ObservationsWorker) and receives their results as queued signals.
#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/geometry/Pose.hpp"
#include "core/observations/Observation.hpp"
#include "core/sky/Sky.hpp"

namespace m3::ui {

/// A source's elevation sampled over a span of UTC, with the limits the sky model applies.
struct VisibilityCurve {
    sky::SourceCoordinates source;
    double nowUnixS = 0.0;   ///< the present (marked on the plot)
    double fromUnixS = 0.0;  ///< first sample
    double toUnixS = 0.0;    ///< last sample
    std::vector<double> timesUnixS;
    std::vector<double> elevationDeg;      ///< observed elevation at each time
    std::vector<double> sunSeparationDeg;  ///< angle from the Sun at each time
    std::vector<bool> visible;       ///< within the zenith-angle limit and far enough from the Sun
    double maxZenithDeg = 0.0;       ///< the configuration's zenith-angle limit
    double limitElevationDeg = 0.0;  ///< 90 - maxZenithDeg: the line drawn
    double minSunSeparationDeg = 0.0;
    /// The windows the sky model finds in [fromUnixS, toUnixS], edges to 0.1 s.
    std::vector<sky::VisibilityWindow> windows;
    std::string error;  ///< non-empty when the source could not be computed
};

/// Samples every stepS from nowUnixS - beforeS to nowUnixS + afterS (both ends included).
VisibilityCurve computeVisibility(const sky::SkyModel& sky, const sky::SourceCoordinates& source,
                                  double nowUnixS, double beforeS = 1800.0,
                                  double afterS = 16.0 * 3600.0, double stepS = 300.0);

/// The feed positions along an observation's program (every segment's path, slews and
/// turnarounds included, about every spacingM), for the 3D view.
struct PathPreview {
    std::vector<Vec3> feedPointsM;
    double startUnixS = 0.0;  ///< the first span's start the program was made for
    std::string error;        ///< why no path could be made ("" when feedPointsM is filled)
};

/// The observation's own start, or (nullopt) the first instant from nowUnixS at which the
/// source is visible (within a day).
PathPreview computePathPreview(const Config& config, const sky::SkyModel& sky,
                               const obs::Observation& observation, double nowUnixS,
                               double spacingM = 0.002);

/// Source coordinates as the command line takes them (m3ctl --ra/--dec): ICRS (J2000)
/// degrees, plain decimal numbers, 0 <= RA < 360, -90 <= Dec <= 90. False with the reason
/// (naming the field and the allowed range) otherwise. An empty name becomes "RA .. Dec ..".
bool parseSourceCoordinates(const std::string& name, const std::string& raText,
                            const std::string& decText, sky::SourceCoordinates& out,
                            std::string& error);

}  // namespace m3::ui
