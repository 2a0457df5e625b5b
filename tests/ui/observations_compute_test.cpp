// The observations page's computations (no widgets): the visibility curve against the sky
// model, the path preview against the focal sphere and the sky's feed, and the coordinates an
// operator types, against the command line's rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/observations/ObservationProgram.hpp"
#include "core/sky/UtcTime.hpp"
#include "tests/core/ObservationFixtures.hpp"
#include "ui/observations/ObservationsCompute.hpp"

namespace m3::ui {
namespace {

double utc(const char* text) {
    double t = 0.0;
    std::string error;
    EXPECT_TRUE(sky::parseIso8601(text, t, error)) << error;
    return t;
}

TEST(ObservationsVisibility, TheCurveIsTheSkyModelsElevationAndTheLimitIsTheConfigurations) {
    const Config& config = test::shippedFiftyMetreModel();
    const sky::SkyModel sky(config);
    const sky::SourceCoordinates source = test::source3C286();
    const double now = utc("2026-12-18T01:00:00Z");
    const VisibilityCurve c = computeVisibility(sky, source, now, 1800.0, 16.0 * 3600.0, 300.0);
    ASSERT_TRUE(c.error.empty()) << c.error;
    // Every 5 min from half an hour before now to 16 h after, both ends included.
    ASSERT_EQ(c.timesUnixS.size(), 1u + (1800u + 16u * 3600u) / 300u);
    EXPECT_DOUBLE_EQ(c.timesUnixS.front(), now - 1800.0);
    EXPECT_DOUBLE_EQ(c.timesUnixS.back(), now + 16.0 * 3600.0);
    EXPECT_DOUBLE_EQ(c.nowUnixS, now);
    ASSERT_EQ(c.elevationDeg.size(), c.timesUnixS.size());
    ASSERT_EQ(c.sunSeparationDeg.size(), c.timesUnixS.size());
    ASSERT_EQ(c.visible.size(), c.timesUnixS.size());
    for (std::size_t k : {std::size_t{0}, std::size_t{6}, std::size_t{40}, std::size_t{97},
                          c.timesUnixS.size() - 1}) {
        const double t = c.timesUnixS[k];
        const sky::Observed o = sky.observe(source, t);
        EXPECT_NEAR(c.elevationDeg[k], o.elDeg, 1e-9) << sky::formatIso8601(t);
        EXPECT_NEAR(c.sunSeparationDeg[k], sky.sunSeparationDeg(source, t), 1e-9);
        EXPECT_EQ(c.visible[k], o.zenithDeg <= config.reflector.maxZenithDeg &&
                                    sky.sunSeparationDeg(source, t) >= sky.minSunSeparationDeg());
    }
    // The limit drawn is the configuration's (40 deg zenith angle: 50 deg elevation).
    EXPECT_DOUBLE_EQ(c.maxZenithDeg, config.reflector.maxZenithDeg);
    EXPECT_DOUBLE_EQ(c.limitElevationDeg, 90.0 - config.reflector.maxZenithDeg);
    EXPECT_DOUBLE_EQ(c.limitElevationDeg, 50.0);
    EXPECT_DOUBLE_EQ(c.minSunSeparationDeg, config.sky.minSunSeparationDeg);
    // Independently: 3C 286 transits 3.6 deg from the zenith (latitude 34.12, dec 30.51).
    const double highest = *std::max_element(c.elevationDeg.begin(), c.elevationDeg.end());
    EXPECT_NEAR(highest, 90.0 - (config.site.latitudeDeg - source.decDeg), 0.5);
    // The windows are the sky model's over the same span, and within them the curve is above
    // the limit line.
    const auto windows = sky.visibility(source, c.fromUnixS, c.toUnixS);
    ASSERT_EQ(c.windows.size(), windows.size());
    ASSERT_FALSE(c.windows.empty());
    for (std::size_t w = 0; w < windows.size(); ++w) {
        EXPECT_DOUBLE_EQ(c.windows[w].startUnixS, windows[w].startUnixS);
        EXPECT_DOUBLE_EQ(c.windows[w].endUnixS, windows[w].endUnixS);
    }
    for (std::size_t k = 0; k < c.timesUnixS.size(); ++k)
        if (c.timesUnixS[k] > c.windows[0].startUnixS + 1.0 &&
            c.timesUnixS[k] < c.windows[0].endUnixS - 1.0) {
            EXPECT_GT(c.elevationDeg[k], c.limitElevationDeg);
        }
}

TEST(ObservationsVisibility, ASourceThatNeverRisesHasNoWindowAndStaysBelowTheLine) {
    const Config& config = test::shippedFiftyMetreModel();
    const sky::SkyModel sky(config);
    sky::SourceCoordinates south;
    south.name = "far south";
    south.raDeg = 100.0;
    south.decDeg = -70.0;
    const VisibilityCurve c = computeVisibility(sky, south, utc("2026-12-18T01:00:00Z"));
    ASSERT_TRUE(c.error.empty());
    EXPECT_TRUE(c.windows.empty());
    for (std::size_t k = 0; k < c.elevationDeg.size(); ++k) {
        EXPECT_LT(c.elevationDeg[k], c.limitElevationDeg);
        EXPECT_FALSE(c.visible[k]);
    }
}

TEST(ObservationsPreview, ATrackFollowsTheSkysFeedOnTheFocalSphere) {
    const Config& config = test::shippedFiftyMetreModel();
    const sky::SkyModel sky(config);
    obs::Observation o;
    o.source = test::source3C286();
    o.mode = obs::Mode::Track;
    o.durationS = 60.0;
    o.startUnixS = utc("2026-12-18T01:00:00Z");
    const PathPreview p = computePathPreview(config, sky, o, *o.startUnixS - 300.0);
    ASSERT_TRUE(p.error.empty()) << p.error;
    EXPECT_DOUBLE_EQ(p.startUnixS, *o.startUnixS);
    ASSERT_GT(p.feedPointsM.size(), 10u);
    const double focal = config.reflector.focalRadiusM();
    for (const Vec3& q : p.feedPointsM)
        EXPECT_NEAR((q - config.reflector.centreM).norm(), focal, 1e-3);
    // It begins and ends where the sky's feed is at the span's ends (the ramp leads of one
    // second each are under a millimetre of sky motion here).
    const Vec3 first =
        sky::feedForAxis(config.reflector, sky.observe(o.source, *o.startUnixS).axis).positionM;
    const Vec3 last =
        sky::feedForAxis(config.reflector, sky.observe(o.source, *o.startUnixS + 60.0).axis)
            .positionM;
    EXPECT_LT((p.feedPointsM.front() - first).norm(), 3e-3);
    EXPECT_LT((p.feedPointsM.back() - last).norm(), 3e-3);
    EXPECT_GT((last - first).norm(), 0.01);  // the sky moved the feed
}

TEST(ObservationsPreview, AnOnOffGoesToTheOffPositionAndAMapThatCannotFitSaysWhy) {
    const Config& config = test::shippedFiftyMetreModel();
    const sky::SkyModel sky(config);
    obs::Observation o;
    o.source = test::source3C286();
    o.mode = obs::Mode::OnOff;
    o.onOff.offsetDeg = 0.5;
    o.onOff.cycles = 1;
    o.durationS = 60.0;
    o.startUnixS = utc("2026-12-18T01:00:00Z");
    const PathPreview p = computePathPreview(config, sky, o, *o.startUnixS - 300.0);
    ASSERT_TRUE(p.error.empty()) << p.error;
    // It passes through the off position: 0.5 deg in RA from the source, tracked (the feed
    // where obs::offsetAxis puts it at some instant of the observation), and back on source.
    const auto nearest = [&](const Vec3& x) {
        double best = 1e9;
        for (const Vec3& q : p.feedPointsM) best = std::min(best, (q - x).norm());
        return best;
    };
    double offBest = 1e9;
    for (double t = *o.startUnixS; t < *o.startUnixS + 150.0; t += 5.0)
        offBest = std::min(
            offBest,
            nearest(sky::feedForAxis(config.reflector,
                                     obs::offsetAxis(sky, o.source, o.onOff.frame, 0.5, 0.0, t))
                        .positionM));
    EXPECT_LT(offBest, 2e-3);
    // ... and not through an off position on the other side.
    double wrongSide = 1e9;
    for (double t = *o.startUnixS; t < *o.startUnixS + 150.0; t += 5.0)
        wrongSide = std::min(
            wrongSide,
            nearest(sky::feedForAxis(config.reflector,
                                     obs::offsetAxis(sky, o.source, o.onOff.frame, -0.5, 0.0, t))
                        .positionM));
    EXPECT_GT(wrongSide, 0.05);
    const Vec3 on =
        sky::feedForAxis(config.reflector, sky.observe(o.source, *o.startUnixS).axis).positionM;
    EXPECT_LT(nearest(on), 2e-3);

    o.mode = obs::Mode::Otf;
    o.otf.widthDeg = 0.2;
    o.otf.heightDeg = 0.1;
    o.otf.rowSpacingDeg = 0.2;  // wider than the map is high
    const PathPreview refused = computePathPreview(config, sky, o, *o.startUnixS - 300.0);
    EXPECT_NE(refused.error.find("row spacing"), std::string::npos) << refused.error;
    EXPECT_TRUE(refused.feedPointsM.empty());
}

TEST(ObservationsCoordinates, DegreesAsTheCommandLineTakesThemAndEveryRefusalSaysWhy) {
    sky::SourceCoordinates c;
    std::string error;
    ASSERT_TRUE(parseSourceCoordinates("  my source ", "202.78453", " 30.50916", c, error))
        << error;
    EXPECT_EQ(c.name, "my source");
    EXPECT_DOUBLE_EQ(c.raDeg, 202.78453);
    EXPECT_DOUBLE_EQ(c.decDeg, 30.50916);
    ASSERT_TRUE(parseSourceCoordinates("", "0", "-90", c, error));
    EXPECT_EQ(c.name, "RA 0 Dec -90");
    ASSERT_TRUE(parseSourceCoordinates("", "359.999", "9e1", c, error));
    EXPECT_DOUBLE_EQ(c.decDeg, 90.0);

    const sky::SourceCoordinates before = c;
    const auto refused = [&](const char* ra, const char* dec, const char* field, const char* what) {
        std::string why;
        sky::SourceCoordinates out = before;
        EXPECT_FALSE(parseSourceCoordinates("x", ra, dec, out, why)) << ra << " " << dec;
        EXPECT_NE(why.find(field), std::string::npos) << why;
        EXPECT_NE(why.find(what), std::string::npos) << why;
        EXPECT_EQ(out.name, before.name);  // nothing written
    };
    refused("12h30m", "30", "RA", "not a number");
    refused("13:31:08", "30", "RA", "not a number");
    refused("0x10", "30", "RA", "not a number");
    refused("", "30", "RA", "not a number");
    refused("nan", "30", "RA", "not a number");
    refused("360", "30", "RA", "outside");
    refused("-0.5", "30", "RA", "outside");
    refused("10", "90.5", "Dec", "outside");
    refused("10", "30,", "Dec", "not a number");
}

}  // namespace
}  // namespace m3::ui
