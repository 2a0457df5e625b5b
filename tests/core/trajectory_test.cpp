// Feed paths and via points (DESIGN §3.6): the paper's arc and line as placed by the design
// notes, the hold, waypoint files (good and every malformed kind, with its line), fine-point
// continuity and the arc's mirror symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "core/config/ConfigLoader.hpp"
#include "core/statics/CabinStatics.hpp"
#include "core/trajectory/ArcFeedPath.hpp"
#include "core/trajectory/CabinStart.hpp"
#include "core/trajectory/HoldFeedPath.hpp"
#include "core/trajectory/LineFeedPath.hpp"
#include "core/trajectory/ViaPointPlan.hpp"
#include "core/trajectory/WaypointFile.hpp"
#include "tests/core/TestConfig.hpp"

namespace m3 {
namespace {

// Hand values for the default reflector (R = 30 m, F/R = 0.466, O' = (0, 0, 30)):
// focal radius R - F = 30 * 0.534 = 16.02 m, zenith focal point at z = 30 - 16.02 = 13.98 m.
constexpr double kFocalRadiusM = 16.02;
constexpr double kZenithFocalZM = 13.98;
// The paper's arc: 4 m radius, 90 deg: length 2 pi m; 2 pi / 0.005 = 1256.6 -> 1257 steps, the
// last one 2 pi - 1256 * 0.005 = 0.0031853... m long.
constexpr double kArcLengthM = 2.0 * kPi;
constexpr int kArcSteps = 1257;

class TrajectoryTest : public ::testing::Test {
  protected:
    Config config = test::fiftyMetreModel();
    std::shared_ptr<const ArcFeedPath> arc = std::make_shared<ArcFeedPath>(config.reflector);
};

TEST_F(TrajectoryTest, ArcPointsLieOnTheFourMetreCircleAtTheZenithFocalHeight) {
    const ViaPointPlan plan(arc, config);
    ASSERT_EQ(plan.stepCount(), kArcSteps);
    EXPECT_NEAR(arc->lengthM(), kArcLengthM, 1e-12);
    for (const CoarseViaPoint& n : plan.coarsePoints()) {
        EXPECT_NEAR(std::hypot(n.feed.positionM.x(), n.feed.positionM.y()), 4.0, 1e-12);
        EXPECT_NEAR(n.feed.positionM.z(), kZenithFocalZM, 1e-12);
    }
}

TEST_F(TrajectoryTest, ArcEndsAtMinusAndPlusFortyFiveDegrees) {
    const ViaPointPlan plan(arc, config);
    const double c = 4.0 * std::sqrt(0.5);
    const Vec3 first = plan.coarse(0).feed.positionM;
    const Vec3 last = plan.coarse(plan.stepCount()).feed.positionM;
    EXPECT_NEAR((first - Vec3(c, -c, kZenithFocalZM)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((last - Vec3(c, c, kZenithFocalZM)).norm(), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(plan.coarse(plan.stepCount()).sM, arc->lengthM());
}

TEST_F(TrajectoryTest, ArcCoarsePointsAreFiveMillimetresApart) {
    // Chord of a 5 mm arc on r = 4 m: 2 r sin(s / 2r) = s - s^3 / (24 r^2) = s - 3.3e-10 m.
    const ViaPointPlan plan(arc, config);
    for (int i = 0; i + 1 < plan.stepCount(); ++i) {
        const double d = (plan.coarse(i + 1).feed.positionM - plan.coarse(i).feed.positionM).norm();
        ASSERT_NEAR(d, 0.005, 1e-9) << "step " << i;
        ASSERT_NEAR(plan.coarse(i + 1).sM - plan.coarse(i).sM, 0.005, 1e-12);
    }
    const int m = plan.stepCount();
    EXPECT_NEAR(plan.coarse(m).sM - plan.coarse(m - 1).sM, kArcLengthM - 1256 * 0.005, 1e-12);
}

TEST_F(TrajectoryTest, FeedAxisPointsAtTheReflectorCentre) {
    const ViaPointPlan plan(arc, config);
    const Vec3 centre = config.reflector.centreM;
    // On the arc the axis leans 4 m sideways over 16.02 m of height.
    const double axisZ = kFocalRadiusM / std::hypot(kFocalRadiusM, 4.0);
    for (int f = 0; f <= plan.lastFineIndex(); f += 37) {
        const FineViaPoint n = plan.fine(f);
        const Vec3 toCentre = centre - n.feed.positionM;
        EXPECT_NEAR(n.feed.axis.norm(), 1.0, 1e-12);
        EXPECT_NEAR(n.feed.axis.cross(toCentre).norm(), 0.0, 1e-12);
        EXPECT_GT(n.feed.axis.dot(toCentre), 0.0);
        EXPECT_NEAR(n.feed.axis.z(), axisZ, 1e-12);
    }
}

TEST_F(TrajectoryTest, ArcIsMirrorSymmetricAboutTheXzPlane) {
    // Azimuths -45..+45 deg: the point at s mirrors the point at L - s in y.
    for (double s : {0.0, 0.0125, 1.0, 2.5, 3.1}) {
        const FeedPathPoint a = arc->at(s);
        const FeedPathPoint b = arc->at(arc->lengthM() - s);
        EXPECT_NEAR(a.positionM.x(), b.positionM.x(), 1e-12);
        EXPECT_NEAR(a.positionM.y(), -b.positionM.y(), 1e-12);
        EXPECT_NEAR(a.positionM.z(), b.positionM.z(), 1e-12);
        EXPECT_NEAR(a.axis.x(), b.axis.x(), 1e-12);
        EXPECT_NEAR(a.axis.y(), -b.axis.y(), 1e-12);
        EXPECT_NEAR(a.axis.z(), b.axis.z(), 1e-12);
    }
    EXPECT_NEAR(arc->at(arc->lengthM() / 2).positionM.y(), 0.0, 1e-12);  // crosses at +X
    EXPECT_NEAR(arc->at(arc->lengthM() / 2).positionM.x(), 4.0, 1e-12);
}

TEST_F(TrajectoryTest, CabinTargetCarriesTheFeedAtTheHomeOffsetWithTheConfiguredTiltShare) {
    // The cabin axis takes cabinTiltFraction of the feed axis' tilt in the same vertical plane,
    // and the feed hangs 0.630 m below the cabin origin along that axis (home pose, on axis).
    const ViaPointPlan plan(arc, config);
    const double feedTilt = std::atan2(4.0, kFocalRadiusM);
    for (int i : {0, 400, kArcSteps}) {
        const CoarseViaPoint& n = plan.coarse(i);
        const Mat3 r = rotationXYZ(n.cabin.psiRad, n.cabin.phiRad, 0.0);
        const Vec3 z2 = r.col(2);
        EXPECT_NEAR(std::acos(z2.z()), config.planner.cabinTiltFraction * feedTilt, 1e-12);
        EXPECT_NEAR(z2.head<2>().normalized().dot(n.feed.axis.head<2>().normalized()), 1.0, 1e-12);
        const Vec3 cabinToFeed = n.feed.positionM - n.cabin.positionM;
        EXPECT_NEAR((cabinToFeed - (-0.630) * z2).norm(), 0.0, 1e-12);
    }
}

TEST_F(TrajectoryTest, LineRunsOneAndAHalfMetresAlongXFromTheZenithFocalPoint) {
    auto line = std::make_shared<LineFeedPath>(config.reflector);
    const ViaPointPlan plan(line, config);
    ASSERT_EQ(plan.stepCount(), 300);  // 1.5 m / 5 mm
    for (const CoarseViaPoint& n : plan.coarsePoints()) {
        EXPECT_NEAR((n.feed.positionM - Vec3(0.005 * n.index, 0.0, kZenithFocalZM)).norm(), 0.0,
                    1e-12);
    }
    const Vec3 endAxis = plan.coarse(300).feed.axis;
    EXPECT_NEAR((endAxis - Vec3(-1.5, 0.0, kFocalRadiusM).normalized()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((plan.coarse(0).feed.axis - Vec3::UnitZ()).norm(), 0.0, 1e-12);
}

TEST_F(TrajectoryTest, LineIsConfigurable) {
    LinePath spec;
    spec.lengthM = 0.8;
    spec.direction = Vec3(0.0, -2.0, 0.0);  // normalised by the path
    const Vec3 start(1.0, 2.0, 14.0);
    const LineFeedPath line(config.reflector, spec, start);
    EXPECT_NEAR((line.at(0.8).positionM - Vec3(1.0, 1.2, 14.0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((line.at(99.0).positionM - Vec3(1.0, 1.2, 14.0)).norm(), 0.0, 1e-12);  // clamped
    EXPECT_NEAR((line.at(-1.0).positionM - start).norm(), 0.0, 1e-12);
}

TEST_F(TrajectoryTest, CabinStartIsAnEquilibriumForItsLengths) {
    // The arc's first point: the cabin carries the feed there, and its lengths are those of the
    // nominal statics at the planned pose (what the winch encoders' zero is calibrated to).
    const FeedTarget feed{arc->at(0.0).positionM, arc->at(0.0).axis};
    const CabinStart start = planCabinStart(config, feed);
    ASSERT_TRUE(start.ok()) << start.reason;
    const CabinTarget target = cabinTargetFromFeed(feed.positionM, feed.axis, config.stewart,
                                                   config.planner.cabinTiltFraction);
    EXPECT_LT((start.cabinPose.head<3>() - target.positionM).norm(), 1e-12);
    const StaticsResult statics = CabinStatics(config).solve(start.cabinPose);
    ASSERT_EQ(statics.status, StaticsStatus::Ok);
    for (int i = 0; i < kCableCount; ++i)
        EXPECT_NEAR(start.lengthsM[static_cast<std::size_t>(i)],
                    statics.cables[i].unstretchedLengthM, 1e-9)
            << i;
    // Outside the towers there is no start.
    const CabinStart outside =
        planCabinStart(config, FeedTarget{Vec3(60.0, 0.0, 14.0), Vec3::UnitZ()});
    EXPECT_FALSE(outside.ok());
    EXPECT_GT(std::string(outside.reason).size(), 0u);
}

TEST_F(TrajectoryTest, HoldStaysAtItsPointForItsDuration) {
    const Vec3 point(0.5, -0.2, kZenithFocalZM);
    auto hold = std::make_shared<HoldFeedPath>(config.reflector, point, 12.5);
    const ViaPointPlan plan(hold, config);
    EXPECT_EQ(hold->lengthM(), 0.0);
    EXPECT_EQ(plan.stepCount(), 13);  // 12.5 s in steps of 1 s, rounded up
    EXPECT_NEAR(plan.finePeriodS(), 0.010, 1e-15);
    for (int f = 0; f <= plan.lastFineIndex(); f += 7) {
        EXPECT_EQ(plan.fine(f).feed.positionM, point);
    }
    EXPECT_EQ(plan.desiredFeedAt(333.3).positionM, point);
    EXPECT_NEAR((plan.coarse(5).feed.axis - (config.reflector.centreM - point).normalized()).norm(),
                0.0, 1e-12);
    EXPECT_THROW(HoldFeedPath(config.reflector, point, 0.0), std::invalid_argument);
}

TEST_F(TrajectoryTest, NominalTimingIsThePapers) {
    const ViaPointPlan plan(arc, config);
    EXPECT_NEAR(plan.via().stepDurationS(), 1.0, 1e-15);  // 5 mm at 5 mm/s
    EXPECT_NEAR(plan.finePeriodS(), 0.010, 1e-15);        // 100 fine points per step
    EXPECT_EQ(plan.lastFineIndex(), kArcSteps * 100);
    // 21 min: the arc's length at 5 mm/s (its short last step in proportionally less time),
    // and the smooth start and stop add one ramp duration of motion.
    EXPECT_NEAR(plan.nominalDurationS(), arc->lengthM() / 0.005, 1e-9);
    const double lastStepM = plan.coarse(kArcSteps).sM - plan.coarse(kArcSteps - 1).sM;
    EXPECT_LT(lastStepM, 0.005);
    EXPECT_NEAR(plan.coarse(kArcSteps).nominalTimeS - plan.coarse(kArcSteps - 1).nominalTimeS,
                lastStepM / 0.005, 1e-9);
    EXPECT_NEAR(plan.motionDurationS(), plan.nominalDurationS() + plan.via().rampS, 1e-9);
    EXPECT_EQ(plan.fine(12345).coarseStep, 123);
    EXPECT_EQ(plan.fine(12345).fineInStep, 45);
}

TEST_F(TrajectoryTest, FinePointsAreContinuousAndEndOnTheCoarsePoints) {
    const ViaPointPlan plan(arc, config);
    const double fineSpacing = plan.via().coarseSpacingM / plan.finePerStep();
    Vec3 previous = plan.fine(0).feed.positionM;
    for (int f = 1; f <= plan.lastFineIndex(); ++f) {
        const FineViaPoint n = plan.fine(f);
        ASSERT_LE((n.feed.positionM - previous).norm(), fineSpacing + 1e-12) << "fine point " << f;
        previous = n.feed.positionM;
        if (n.fineInStep == 0) {
            ASSERT_EQ(n.feed.positionM, plan.coarse(n.coarseStep).feed.positionM);
        }
    }
}

TEST_F(TrajectoryTest, DesiredFeedBetweenFinePointsIsContinuousAtTheTrackerRate) {
    // A 330 Hz loop advances 10 ms / (1/330 s) = 0.303 fine intervals per cycle.
    const ViaPointPlan plan(arc, config);
    const double perCycle = (1.0 / 330.0) / plan.finePeriodS();
    const double fineSpacing = plan.via().coarseSpacingM / plan.finePerStep();
    FeedTarget previous = plan.desiredFeedAt(0.0);
    for (double progress = perCycle; progress < 3000.0; progress += perCycle) {
        const FeedTarget now = plan.desiredFeedAt(progress);
        ASSERT_LE((now.positionM - previous.positionM).norm(), perCycle * fineSpacing + 1e-12);
        previous = now;
    }
    EXPECT_EQ(plan.desiredFeedAt(250.0).positionM, plan.fine(250).feed.positionM);
    EXPECT_EQ(plan.desiredFeedAt(1e9).positionM, plan.coarse(kArcSteps).feed.positionM);
    EXPECT_EQ(plan.desiredFeedAt(std::nan("")).positionM, plan.coarse(0).feed.positionM);
}

TEST_F(TrajectoryTest, RefusesBadViaPointSettingsAndPaths) {
    ViaPointConfig via;
    via.coarseSpacingM = 0.0;
    EXPECT_THROW(ViaPointPlan(arc, config, via), std::invalid_argument);
    via = ViaPointConfig{};
    via.finePerCoarse = 0;
    EXPECT_THROW(ViaPointPlan(arc, config, via), std::invalid_argument);
    via = ViaPointConfig{};
    via.speedMPerS = std::nan("");
    EXPECT_THROW(ViaPointPlan(arc, config, via), std::invalid_argument);
    EXPECT_THROW(ViaPointPlan(nullptr, config), std::invalid_argument);
    ArcPath flat;
    flat.endAzimuthDeg = flat.startAzimuthDeg;
    EXPECT_THROW(ArcFeedPath(config.reflector, flat), std::invalid_argument);
    ArcPath noRadius;
    noRadius.radiusM = -1.0;
    EXPECT_THROW(ArcFeedPath(config.reflector, noRadius), std::invalid_argument);
}

TEST_F(TrajectoryTest, ConfigurableSpacingAndSweep) {
    ArcPath half;
    half.radiusM = 2.0;
    half.startAzimuthDeg = 30.0;
    half.endAzimuthDeg = -60.0;  // clockwise
    ViaPointConfig via;
    via.coarseSpacingM = 0.01;
    via.finePerCoarse = 20;
    via.speedMPerS = 0.02;
    const ViaPointPlan plan(std::make_shared<ArcFeedPath>(config.reflector, half), config, via);
    EXPECT_EQ(plan.stepCount(), 315);  // pi m / 1 cm = 314.16 -> 315
    EXPECT_NEAR(plan.finePeriodS(), 0.025, 1e-15);
    const Vec3 end = plan.coarse(315).feed.positionM;
    EXPECT_NEAR(std::atan2(end.y(), end.x()), degToRad(-60.0), 1e-12);
    const Vec3 second = plan.coarse(1).feed.positionM;
    EXPECT_LT(std::atan2(second.y(), second.x()), degToRad(30.0));
}

// ---- waypoint files ----

class WaypointFileTest : public TrajectoryTest {
  protected:
    std::string write(const std::string& name, const std::string& text) {
        const auto dir = std::filesystem::temp_directory_path() / "m3_traj_waypoints";
        std::filesystem::create_directories(dir);
        const auto file = dir / name;
        std::ofstream(file) << text;
        return file.string();
    }
    /// The ConfigError's line and message of parsing `text`.
    static std::pair<int, std::string> csvError(const std::string& text) {
        try {
            parseWaypointCsv(text, "w.csv");
        } catch (const ConfigError& e) {
            return {e.line(), e.what()};
        }
        return {-1, "no error"};
    }
    static std::pair<int, std::string> yamlError(const std::string& text) {
        try {
            parseWaypointYaml(text, "w.yaml");
        } catch (const ConfigError& e) {
            return {e.line(), e.what()};
        }
        return {-1, "no error"};
    }
};

TEST_F(WaypointFileTest, GoodCsvAndYamlGiveTheSamePiecewiseLinearPath) {
    const std::string csv = write("l.csv",
                                  "# an L-shaped path\n"
                                  "x_m, y_m, z_m\n"
                                  "\n"
                                  "0, 0, 13.98\n"
                                  " 1.0 ,0,13.98\r\n"
                                  "1, 1e0, 13.98\n");
    const std::string yaml = write("l.yaml",
                                   "# the same\n"
                                   "points_m:\n"
                                   "  - [0, 0, 13.98]\n"
                                   "  - [1.0, 0, 13.98]\n"
                                   "  - [1, 1, 13.98]\n");
    for (const std::string& file : {csv, yaml}) {
        const WaypointFeedPath path = loadWaypointFeedPath(config.reflector, file);
        ASSERT_EQ(path.pointsM().size(), 3u) << file;
        EXPECT_NEAR(path.lengthM(), 2.0, 1e-15);
        EXPECT_NEAR((path.at(1.5).positionM - Vec3(1.0, 0.5, 13.98)).norm(), 0.0, 1e-12);
        EXPECT_NEAR((path.at(0.25).positionM - Vec3(0.25, 0.0, 13.98)).norm(), 0.0, 1e-12);
        EXPECT_NEAR((path.at(1.0).positionM - Vec3(1.0, 0.0, 13.98)).norm(), 0.0, 1e-12);
        EXPECT_NEAR((path.at(5.0).positionM - Vec3(1.0, 1.0, 13.98)).norm(), 0.0, 1e-12);
        const FeedPathPoint p = path.at(1.5);
        EXPECT_NEAR(p.axis.cross(config.reflector.centreM - p.positionM).norm(), 0.0, 1e-12);
    }
    // A plan on it: 2 m / 5 mm = 400 steps, continuous through the corner.
    const ViaPointPlan plan(
        std::make_shared<WaypointFeedPath>(loadWaypointFeedPath(config.reflector, csv)), config);
    EXPECT_EQ(plan.stepCount(), 400);
    for (int f = 1; f <= plan.lastFineIndex(); ++f)
        ASSERT_LE((plan.fine(f).feed.positionM - plan.fine(f - 1).feed.positionM).norm(),
                  0.005 / 100 + 1e-12);
}

TEST_F(WaypointFileTest, MalformedCsvNamesTheLine) {
    struct Case {
        const char* text;
        int line;
        const char* words;
    };
    const Case cases[] = {
        {"0,0,13\n1,0\n", 2, "expected 3 comma-separated values"},
        {"0,0,13\n1,0,13,4\n", 2, "found 4"},
        {"# c\n0,0,13\n1,abc,13\n", 3, "'abc' is not a number"},
        {"0,0,13\n1,0,inf\n", 2, "not a finite number"},
        {"0,0,13\n\n1,nan,13\n", 3, "not a finite number"},
        {"0,0,13\n1,,13\n", 2, "value is missing"},
        {"0,0,13\n0x1,0,13\n", 2, "is not a number"},
        {"x,y,z\n0,0,13\n", 2, "at least 2 points, found 1"},
        {"", 0, "at least 2 points, found 0"},
        {"0,0,13\n1,0,13\n1,0,13\n", 3, "repeats the point before it"},
        {"0,0,13\nx,y,z\n1,0,13\n", 2, "'x' is not a number"},  // header only first
    };
    for (const Case& c : cases) {
        const auto [line, message] = csvError(c.text);
        EXPECT_EQ(line, c.line) << c.text << " -> " << message;
        EXPECT_NE(message.find(c.words), std::string::npos) << c.text << " -> " << message;
        if (c.line > 0) {
            EXPECT_EQ(message.rfind("w.csv:" + std::to_string(c.line) + ":", 0), 0u) << message;
        }
    }
}

TEST_F(WaypointFileTest, MalformedYamlNamesTheLine) {
    struct Case {
        const char* text;
        int line;
        const char* words;
    };
    const Case cases[] = {
        {"points_m:\n  - [0, 0, 13]\n  - [1, 0]\n", 3, "expected [x, y, z]"},
        {"points_m:\n  - [0, 0, 13]\n  - [1, \"0\", 13]\n", 3, "quoted text"},
        {"points_m:\n  - [0, 0, 13]\n  - [1, .inf, 13]\n", 3, "not a finite number"},
        {"points_m:\n  - [0, 0, 13]\n  - [1, zero, 13]\n", 3, "is not a number"},
        {"points_m:\n  - [0, 0, 13]\n", 2, "at least 2 points, found 1"},
        {"points_m:\n  - [0, 0, 13]\n  - [0, 0, 13]\n", 3, "repeats the point before it"},
        {"points_m: 3\n", 1, "expected a list"},
        {"pionts_m:\n  - [0, 0, 13]\n", 1, "points_m"},  // unknown key, with a hint
        {"- [0, 0, 13]\n- [1, 0, 13]\n", 1, "a map with the key points_m"},
        {"points_m:\n  - [0, 0, 13]\n  - [1, 0, 13\n", 4, "YAML syntax error"},
    };
    for (const Case& c : cases) {
        const auto [line, message] = yamlError(c.text);
        EXPECT_EQ(line, c.line) << c.text << " -> " << message;
        EXPECT_NE(message.find(c.words), std::string::npos) << c.text << " -> " << message;
    }
}

TEST_F(WaypointFileTest, RefusesUnknownTypesAndMissingFiles) {
    EXPECT_THROW(loadWaypointFile(write("p.txt", "0,0,13\n1,0,13\n")), ConfigError);
    EXPECT_THROW(loadWaypointFile("/nonexistent/path.csv"), ConfigError);
    // Built in code: the same rules as the files.
    EXPECT_THROW(WaypointFeedPath(config.reflector, {Vec3(0, 0, 13)}), std::invalid_argument);
    EXPECT_THROW(WaypointFeedPath(config.reflector, {Vec3(0, 0, 13), Vec3(0, 0, 13)}),
                 std::invalid_argument);
    EXPECT_THROW(WaypointFeedPath(config.reflector, {Vec3(0, 0, 13), Vec3(0, 0, 30)}),
                 std::invalid_argument);  // the reflector centre: no feed axis
}

}  // namespace
}  // namespace m3
