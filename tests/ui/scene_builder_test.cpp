// SceneBuilder: the 3D view's cables are the model's catenaries (ends, sag, tensions), and the
// Stewart platform and feed sit where the kinematics put them.
#include <gtest/gtest.h>

#include <cmath>

#include "core/config/ConfigLoader.hpp"
#include "core/statics/CabinStatics.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "core/trajectory/CabinStart.hpp"
#include "core/workspace/ReferencePaths.hpp"
#include "ui/scene/SceneBuilder.hpp"

namespace m3::ui {
namespace {

Config fiftyMetre() {
    return loadConfig(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml");
}

struct SceneBuilderTest : ::testing::Test {
    Config config = fiftyMetre();
    CabinStart zenith =
        planCabinStart(config, feedTargetAt(config.reflector, zenithFocalPoint(config.reflector)));
    // An off-zenith pose as well: the paper's arc at its start.
    CabinStart offset =
        planCabinStart(config, sampleArc(config.reflector, ArcPath{}, 0.05).front());
};

/// Height of the chord from a to b at the horizontal distance of p from a.
double chordHeightAt(const Vec3& a, const Vec3& b, const Vec3& p) {
    const double span = (b - a).head<2>().norm();
    const double along = (p - a).head<2>().norm();
    return a.z() + (b.z() - a.z()) * along / span;
}

void expectCatenaryShape(const SceneState& state, const Config& config, const Vec6& pose) {
    const Transform cabin = poseToTransform(pose);
    for (int i = 0; i < kCableCount; ++i) {
        SCOPED_TRACE("cable " + std::to_string(i));
        const SceneCable& c = state.cables[i];
        ASSERT_TRUE(c.valid);
        ASSERT_EQ(c.points.size(), static_cast<std::size_t>(kCableSamples));
        const Vec3 anchor = cabin * config.cabin.anchorsM[i];
        const Vec3& top = config.towers.topsM[i];
        EXPECT_LT((c.points.front() - anchor).norm(), 1e-6);
        EXPECT_LT((c.points.back() - top).norm(), 1e-6);
        // Every interior point lies in the cable's vertical plane and below its chord; the
        // sag is largest near the middle and of the size the weight implies (w l^2 / 8 H).
        const Vec3 u = Vec3(top.x() - anchor.x(), top.y() - anchor.y(), 0.0).normalized();
        double maxSag = 0.0;
        for (std::size_t k = 1; k + 1 < c.points.size(); ++k) {
            const Vec3 d = c.points[k] - anchor;
            EXPECT_LT(std::abs(d.x() * u.y() - d.y() * u.x()), 1e-9);
            const double sag = chordHeightAt(anchor, top, c.points[k]) - c.points[k].z();
            EXPECT_GT(sag, 0.0) << "point " << k;
            maxSag = std::max(maxSag, sag);
        }
        const double span = (top - anchor).head<2>().norm();
        const double h = c.tensionN * span / (top - anchor).norm();  // about H for a taut cable
        const double parabolicSag = config.cableWeightNPerM() * span * span / (8.0 * h);
        EXPECT_NEAR(maxSag, parabolicSag, 0.1 * parabolicSag);
        // Points progress monotonically from anchor to tower.
        for (std::size_t k = 1; k < c.points.size(); ++k)
            EXPECT_GT((c.points[k] - anchor).head<2>().norm(),
                      (c.points[k - 1] - anchor).head<2>().norm());
    }
}

TEST_F(SceneBuilderTest, CablesFromTheStaticsEndAtAnchorAndTowerAndSagBelowTheChord) {
    ASSERT_TRUE(zenith.ok());
    const SceneBuilder builder(config);
    SceneInput input;
    input.cabinPose = zenith.cabinPose;
    const SceneState state = builder.build(input);
    expectCatenaryShape(state, config, zenith.cabinPose);
    const StaticsResult statics = CabinStatics(config).solve(zenith.cabinPose);
    ASSERT_EQ(statics.status, StaticsStatus::Ok);
    for (int i = 0; i < kCableCount; ++i) {
        EXPECT_NEAR(state.cables[i].tensionN, statics.cables[i].tensionCabinN,
                    1e-9 * statics.cables[i].tensionCabinN);
        EXPECT_NEAR(state.cables[i].towerTensionN, statics.cables[i].tensionTowerN,
                    1e-9 * statics.cables[i].tensionTowerN);
        EXPECT_EQ(state.cables[i].minTensionN, config.cable.minTensionN);
        EXPECT_EQ(state.cables[i].maxTensionN, config.cable.maxTensionN);
    }
    EXPECT_FALSE(state.truthCables.has_value());
}

TEST_F(SceneBuilderTest, CablesFromTheLengthsAreTheForwardCatenariesAndCarryTheStaticsTensions) {
    for (const CabinStart* start : {&zenith, &offset}) {
        ASSERT_TRUE(start->ok());
        const SceneBuilder builder(config);
        SceneInput input;
        input.cabinPose = start->cabinPose;
        input.cableLengthsM = start->lengthsM;
        const SceneState state = builder.build(input);
        expectCatenaryShape(state, config, start->cabinPose);
        // The lengths are the equilibrium lengths of the pose: same tensions as the statics.
        const StaticsResult statics = CabinStatics(config).solve(start->cabinPose);
        for (int i = 0; i < kCableCount; ++i)
            EXPECT_NEAR(state.cables[i].tensionN, statics.cables[i].tensionCabinN,
                        1e-6 * statics.cables[i].tensionCabinN);
    }
}

TEST_F(SceneBuilderTest, LongerCablesSagMoreAndCarryLess) {
    const SceneBuilder builder(config);
    SceneInput input;
    input.cabinPose = zenith.cabinPose;
    input.cableLengthsM = zenith.lengthsM;
    const SceneState nominal = builder.build(input);
    (*input.cableLengthsM)[0] += 0.01;
    const SceneState longer = builder.build(input);
    const std::size_t mid = kCableSamples / 2;
    EXPECT_LT(longer.cables[0].points[mid].z(), nominal.cables[0].points[mid].z() - 1e-3);
    EXPECT_LT(longer.cables[0].tensionN, nominal.cables[0].tensionN);
    EXPECT_LT((longer.cables[0].points.back() - config.towers.topsM[0]).norm(), 1e-6);
}

TEST_F(SceneBuilderTest, SampledCatenaryEndsOnTheSolvedEndpoint) {
    CatenaryCable cable{config.cableWeightNPerM(), config.cable.axialStiffnessN};
    const CatenarySolution sol = solveCatenaryInverse(cable, 20.0, 5.0, 800.0);
    ASSERT_EQ(sol.status, CatenaryStatus::Ok);
    const Vec3 a(1.0, 2.0, 3.0);
    const Vec3 b = a + Vec3(20.0 * std::cos(0.3), 20.0 * std::sin(0.3), 5.0);
    const Polyline p =
        sampleCatenary(cable, a, b, sol.horizontalN, sol.verticalTopN, sol.unstretchedLengthM, 7);
    ASSERT_EQ(p.size(), 7u);
    EXPECT_LT((p.front() - a).norm(), 1e-12);
    EXPECT_LT((p.back() - b).norm(), 1e-8);
}

TEST_F(SceneBuilderTest, StewartAtHomeAndByForwardKinematics) {
    const SceneBuilder builder(config);
    SceneInput input;
    input.cabinPose = offset.cabinPose;
    const SceneState home = builder.build(input);
    const Transform cabin = poseToTransform(offset.cabinPose);
    const StewartGeometry& g = builder.stewartGeometry();
    const Vec3 homeFeed = cabin * (config.stewart.baseOriginInCabinM + g.homePose.head<3>());
    EXPECT_LT((home.feedPositionM - homeFeed).norm(), 1e-9);
    EXPECT_LT((home.feedAxis - cabin.linear().col(2)).norm(), 1e-9);
    for (int i = 0; i < kLegCount; ++i) {
        EXPECT_NEAR((home.stewart.platformJointsM[i] - home.stewart.baseJointsM[i]).norm(),
                    home.stewart.legLengthsM[i], 1e-9);
        EXPECT_NEAR(home.stewart.legLengthsM[i], 0.5 * (g.legMinM + g.legMaxM), 1e-6);
    }
    // Leg lengths of a displaced platform: FK puts the feed there.
    Vec6 moved = g.homePose;
    moved[0] += 0.03;
    moved[2] += 0.02;
    moved[3] += 0.05;
    input.legLengthsM = inverseKinematics(g, moved);
    const SceneState displaced = builder.build(input);
    const Transform platform =
        cabin * Eigen::Translation3d(config.stewart.baseOriginInCabinM) * poseToTransform(moved);
    EXPECT_LT((displaced.feedPositionM - platform.translation()).norm(), 1e-9);
    EXPECT_LT((displaced.feedAxis - platform.linear().col(2)).norm(), 1e-9);
    for (int i = 0; i < kLegCount; ++i)
        EXPECT_NEAR(displaced.stewart.legLengthsM[i], (*input.legLengthsM)[i], 1e-9);
}

TEST_F(SceneBuilderTest, SceneryPathsAndTruthAreCarried) {
    const SceneBuilder builder(config);
    SceneInput input;
    input.cabinPose = zenith.cabinPose;
    input.pathAheadM = {Vec3(0, 0, 14), Vec3(1, 0, 14)};
    input.pathTravelledM = {Vec3(-1, 0, 14)};
    input.desiredFeedPositionM = Vec3(0, 0, 14);
    TruthInput truth{CableRobotModel::fromConfig(config), zenith.cabinPose, zenith.lengthsM,
                     std::nullopt};
    truth.cableLengthsM[2] += 0.02;
    const SceneState state = builder.build(input, &truth);
    for (int i = 0; i < kCableCount; ++i) {
        EXPECT_EQ(state.towerTopsM[i], config.towers.topsM[i]);
        EXPECT_EQ(state.towerFeetM[i].z(), 0.0);
    }
    EXPECT_EQ(state.reflectorRadiusM, config.reflector.radiusM);
    EXPECT_NEAR(state.focalRadiusM, config.reflector.focalRadiusM(), 1e-12);
    EXPECT_EQ(state.pathAheadM.size(), 2u);
    EXPECT_EQ(state.pathTravelledM.size(), 1u);
    ASSERT_TRUE(state.truthCables.has_value());
    EXPECT_TRUE((*state.truthCables)[2].valid);
    EXPECT_LT((*state.truthCables)[2].points[kCableSamples / 2].z(),
              state.cables[2].points[kCableSamples / 2].z() - 1e-3);
}

TEST_F(SceneBuilderTest, ThePlantsOwnCablesShapeItsTruth) {
    // A plant's cable heavier than the model's sags more for the same length and ends.
    const SceneBuilder builder(config);
    SceneInput input;
    input.cabinPose = zenith.cabinPose;
    input.cableLengthsM = zenith.lengthsM;
    const CableRobotModel model = CableRobotModel::fromConfig(config);
    std::array<CatenaryCable, kCableCount> cables;
    cables.fill(model.cable);
    cables[4].weightNPerM *= 1.5;
    const TruthInput same{model, zenith.cabinPose, zenith.lengthsM, std::nullopt};
    const TruthInput own{model, zenith.cabinPose, zenith.lengthsM, cables};
    const SceneState a = builder.build(input, &same);
    const SceneState b = builder.build(input, &own);
    const int mid = kCableSamples / 2;
    EXPECT_NEAR((*a.truthCables)[4].points[mid].z(), a.cables[4].points[mid].z(), 1e-9);
    EXPECT_LT((*b.truthCables)[4].points[mid].z(), (*a.truthCables)[4].points[mid].z() - 1e-3);
    EXPECT_NEAR((*b.truthCables)[1].points[mid].z(), (*a.truthCables)[1].points[mid].z(), 1e-9);
}

TEST_F(SceneBuilderTest, AnUnreachableCableIsDrawnAsAnInvalidChord) {
    const SceneBuilder builder(config);
    SceneInput input;
    input.cabinPose = zenith.cabinPose;
    input.cableLengthsM = zenith.lengthsM;
    (*input.cableLengthsM)[1] = 1.0;  // cannot reach its tower
    const SceneState state = builder.build(input);
    EXPECT_FALSE(state.cables[1].valid);
    ASSERT_EQ(state.cables[1].points.size(), 2u);
    EXPECT_LT((state.cables[1].points.back() - config.towers.topsM[1]).norm(), 1e-12);
    EXPECT_TRUE(state.cables[0].valid);
}

}  // namespace
}  // namespace m3::ui
