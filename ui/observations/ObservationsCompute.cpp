#include "ui/observations/ObservationsCompute.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

#include "core/config/NumberText.hpp"
#include "core/observations/ObservationProgram.hpp"

namespace m3::ui {

VisibilityCurve computeVisibility(const sky::SkyModel& sky, const sky::SourceCoordinates& source,
                                  double nowUnixS, double beforeS, double afterS, double stepS) {
    VisibilityCurve c;
    c.source = source;
    c.nowUnixS = nowUnixS;
    c.fromUnixS = nowUnixS - beforeS;
    c.toUnixS = nowUnixS + afterS;
    c.maxZenithDeg = sky.maxZenithDeg();
    c.limitElevationDeg = 90.0 - c.maxZenithDeg;
    c.minSunSeparationDeg = sky.minSunSeparationDeg();
    if (!(stepS > 0.0) || !std::isfinite(nowUnixS) || !(afterS + beforeS > 0.0)) {
        c.error = "no span to compute";
        return c;
    }
    try {
        const auto n = static_cast<std::size_t>(std::ceil((afterS + beforeS) / stepS - 1e-9));
        c.timesUnixS.reserve(n + 1);
        for (std::size_t k = 0; k <= n; ++k) {
            const double t = std::min(c.fromUnixS + static_cast<double>(k) * stepS, c.toUnixS);
            // observe() and the Sun, not check(): a refused check looks ahead for the reason's
            // "visible from" (a scan of its own for every sample).
            const sky::Observed o = sky.observe(source, t);
            const double sun = sky.sunSeparationDeg(source, t);
            c.timesUnixS.push_back(t);
            c.elevationDeg.push_back(o.elDeg);
            c.sunSeparationDeg.push_back(sun);
            c.visible.push_back(o.zenithDeg <= c.maxZenithDeg && sun >= c.minSunSeparationDeg);
        }
        c.windows = sky.visibility(source, c.fromUnixS, c.toUnixS);
    } catch (const std::exception& e) {
        c.error = e.what();
        c.timesUnixS.clear();
        c.elevationDeg.clear();
        c.sunSeparationDeg.clear();
        c.visible.clear();
        c.windows.clear();
    }
    return c;
}

PathPreview computePathPreview(const Config& config, const sky::SkyModel& sky,
                               const obs::Observation& observation, double nowUnixS,
                               double spacingM) {
    PathPreview out;
    try {
        double start = 0.0;
        if (observation.startUnixS) {
            start = *observation.startUnixS;
        } else {
            const std::optional<double> next =
                sky.nextVisible(observation.source, nowUnixS, 86400.0);
            if (!next) {
                out.error = "not visible within a day";
                return out;
            }
            start = *next;
        }
        out.startUnixS = start;
        const obs::ObservationProgram program = obs::planProgram(config, sky, observation, start);
        const double step = spacingM > 0.0 ? spacingM : 0.01;
        for (const obs::Segment& segment : program.segments) {
            if (!segment.path) continue;
            const double length = segment.path->lengthM();
            const int n = std::clamp(static_cast<int>(std::ceil(length / step)), 1, 2000);
            for (int k = 0; k <= n; ++k) {
                const Vec3 p = segment.path->at(length * k / n).positionM;
                if (out.feedPointsM.empty() || (p - out.feedPointsM.back()).norm() > 1e-6)
                    out.feedPointsM.push_back(p);
            }
        }
        if (out.feedPointsM.empty()) out.error = "the program has no path";
    } catch (const std::exception& e) {
        out.feedPointsM.clear();
        out.error = e.what();
    }
    return out;
}

namespace {

bool parseIn(const std::string& field, const std::string& text, double lo, bool hiInclusive,
             double hi, const std::string& allowed, double& value, std::string& error) {
    const std::optional<double> v = parseNumber(text);
    if (!v || !std::isfinite(*v)) {
        error = field + ": '" + text + "' is not a number (allowed: " + allowed + ")";
        return false;
    }
    if (*v < lo || (hiInclusive ? *v > hi : *v >= hi)) {
        error = field + ": " + formatNumber(*v) + " is outside " + allowed;
        return false;
    }
    value = *v;
    return true;
}

std::string trimmed(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}

}  // namespace

bool parseSourceCoordinates(const std::string& name, const std::string& raText,
                            const std::string& decText, sky::SourceCoordinates& out,
                            std::string& error) {
    sky::SourceCoordinates c;
    if (!parseIn("RA", trimmed(raText), 0.0, false, 360.0, "0 <= RA < 360 deg, ICRS J2000", c.raDeg,
                 error))
        return false;
    if (!parseIn("Dec", trimmed(decText), -90.0, true, 90.0, "-90 .. 90 deg, ICRS J2000", c.decDeg,
                 error))
        return false;
    c.name = trimmed(name);
    if (c.name.empty()) c.name = "RA " + formatNumber(c.raDeg) + " Dec " + formatNumber(c.decDeg);
    out = c;
    error.clear();
    return true;
}

}  // namespace m3::ui
