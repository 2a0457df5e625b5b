// The default configuration covers its workspace (issue item 8): every feed target on the
// 1:10 focal surface up to the configured zenith angle at all azimuths, and the paper's arc
// and line, is feasible — tensions within [T_min, T_max] with theta from the planner, cond(A)
// bounded, legs within stroke, feed within the platform's task sphere.
#include <gtest/gtest.h>

#include <cmath>

#include "core/config/ConfigLoader.hpp"
#include "core/stewart/StewartLimits.hpp"
#include "core/workspace/WorkspaceStudy.hpp"

namespace m3 {
namespace {

const std::string kFast50m = std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml";

void expectFeasible(const Config& config, const TargetReport& r, const std::string& where) {
    EXPECT_TRUE(r.feasible) << where << ": " << r.reason;
    EXPECT_GE(r.minTensionN, config.cable.minTensionN - 1e-6) << where;
    EXPECT_LE(r.maxTensionN, config.cable.maxTensionN) << where;
    EXPECT_LE(r.conditionNumber, config.planner.maxConditionNumber) << where;
    EXPECT_GT(r.legMarginM, 0.0) << where;
    EXPECT_LE(r.platformOffsetM, config.stewart.taskSphereRadiusM) << where;
    const StewartGeometry geometry = StewartGeometry::fromConfig(config.stewart);
    EXPECT_TRUE(checkStewartLimits(geometry, r.platformPoseLocal).withinLimits) << where;
}

TEST(DefaultWorkspace, WholeFocalSurfaceIsFeasible) {
    const Config config = loadConfig(kFast50m);
    WorkspaceStudy study(config);
    int count = 0;
    for (const FocalGridPoint& p : focalSurfaceGrid(config.reflector, 5.0, 15.0)) {
        const TargetReport r = study.evaluate(p.target);
        expectFeasible(
            config, r,
            "zenith " + std::to_string(p.zenithDeg) + " azimuth " + std::to_string(p.azimuthDeg));
        ++count;
    }
    EXPECT_EQ(count, 1 + 8 * 24);  // rings at 5..40 deg, 24 azimuths each, plus the zenith
}

TEST(DefaultWorkspace, PaperArcAndLineAreFeasibleWithContinuousTheta) {
    const Config config = loadConfig(kFast50m);
    WorkspaceStudy study(config);
    for (const auto& path : {sampleArc(config.reflector, ArcPath{}, 0.05),
                             sampleLine(config.reflector, LinePath{}, 0.05)}) {
        double theta = 0.0;
        bool seeded = false;
        for (std::size_t i = 0; i < path.size(); ++i) {
            const TargetReport r = study.evaluate(path[i], seeded ? &theta : nullptr);
            expectFeasible(config, r, "path point " + std::to_string(i));
            if (seeded) {
                EXPECT_LE(std::abs(degToRad(r.thetaDeg) - theta),
                          degToRad(config.planner.maxThetaStepDeg) + 1e-12);
            }
            theta = degToRad(r.thetaDeg);
            seeded = true;
        }
    }
}

TEST(DefaultWorkspace, OutsideTheZenithLimitTheStudySaysWhy) {
    // Far beyond the designed workspace (feed 60 deg off zenith, near the towers' height) the
    // study must refuse and say which part of the machine cannot do it.
    Config config = loadConfig(kFast50m);
    WorkspaceStudy study(config);
    const Vec3 u(std::sin(degToRad(75.0)), 0.0, std::cos(degToRad(75.0)));
    const FeedTarget far = feedTargetAt(
        config.reflector, config.reflector.centreM - config.reflector.focalRadiusM() * u);
    const TargetReport r = study.evaluate(far);
    EXPECT_FALSE(r.feasible);
    EXPECT_FALSE(r.reason.empty());
}

TEST(DefaultWorkspace, CoplanarSixfoldAnchorsAreRefusedAsSingular) {
    // DESIGN 3.2: radial anchors in one plane with the towers' six-fold symmetry give a
    // singular A for every theta; the study must not call such a machine feasible.
    Config config = loadConfig(kFast50m);
    for (int k = 0; k < kCableCount; ++k) {
        const double a = degToRad(60.0 * k);
        config.cabin.anchorsM[k] = Vec3(0.5 * std::cos(a), 0.5 * std::sin(a), 0.0);
    }
    WorkspaceStudy study(config);
    const TargetReport r =
        study.evaluate(feedTargetAt(config.reflector, zenithFocalPoint(config.reflector)));
    EXPECT_FALSE(r.feasible);
}

}  // namespace
}  // namespace m3
