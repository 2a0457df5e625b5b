// The platform's kinematic calibration on the simulated machine (app/session/
// PlatformCommissioning, core/runtime/PlatformCalibrationRun): commissioning through the
// controller's own leg jogs with the tracker on the cabin's and the feed's targets, then a run
// with the corrections. The plant's joints and registrations are its own (PlantParameters);
// the controller learns them only through what it measures.
#include <gtest/gtest.h>

#include "app/session/PlatformCommissioning.hpp"
#include "drivers/sim/plant/PlantParameters.hpp"
#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

app::ScenarioOptions holdAtZenith(std::uint64_t seed, double durationS) {
    app::ScenarioOptions options;
    options.scenario = app::Scenario::Hold;
    options.holdDurationS = durationS;
    options.seed = seed;
    return options;
}

TEST(PlatformCalibration, TheMachineAsBuiltIgnoresTheControllersCalibration) {
    Config config = loadConfig(test::defaultConfigPath());
    const sim::SimSettings settings = sim::loadSimSettings(test::defaultConfigPath());
    const sim::PlantParameters plain = sim::PlantParameters::draw(config, settings.plant, 3);
    std::array<Vec3, kLegCount> base = StewartConfig::zeroVectors();
    std::array<Vec3, kLegCount> platform = StewartConfig::zeroVectors();
    base[2] = Vec3(1e-3, -2e-3, 0.5e-3);
    platform[4] = Vec3(-1e-3, 0.0, 2e-3);
    config.stewart.setCalibration(base, platform);
    const sim::PlantParameters calibrated = sim::PlantParameters::draw(config, settings.plant, 3);
    const StewartGeometry a = plain.stewartGeometry(), b = calibrated.stewartGeometry();
    for (int i = 0; i < kLegCount; ++i) {
        EXPECT_EQ(a.baseJointsM[i], b.baseJointsM[i]) << i;
        EXPECT_EQ(a.platformJointsM[i], b.platformJointsM[i]) << i;
    }
    // ... while the controller's geometry takes the corrections.
    const StewartGeometry believed = StewartGeometry::fromConfig(config.stewart);
    config.stewart.clearCalibration();
    const StewartGeometry layout = StewartGeometry::fromConfig(config.stewart);
    EXPECT_NEAR((believed.baseJointsM[2] - layout.baseJointsM[2]).norm(),
                Vec3(1e-3, -2e-3, 0.5e-3).norm(), 1e-15);
}

TEST(PlatformCalibration, CommissioningBringsTheFeedsOrientationWithinTheGoal) {
    const Config config = loadConfig(test::defaultConfigPath());
    const sim::SimSettings settings = sim::loadSimSettings(test::defaultConfigPath());
    const app::ScenarioOptions options = holdAtZenith(3, 20.0);
    const app::PlatformCommissioning c =
        app::commissionPlatform(config, settings, options, PlatformCalibrationOptions{});
    ASSERT_TRUE(c.report.ok) << c.report.reason;
    EXPECT_EQ(c.report.poses.size(), 48u);
    EXPECT_EQ(c.report.jogsRefused, 0);
    const CalibrationResult& f = c.report.fit;
    // Measured on seed 3: the layout leaves 251 um RMS on the legs, the fit 24.5 um (the two
    // targets' slow systematic errors, drawn independently, drift over the 198 s), 26.2 um on
    // the 12 held-out poses.
    EXPECT_LT(f.residualRmsAfterM, 0.2 * f.residualRmsBeforeM);
    EXPECT_LT(f.residualRmsAfterM, 40e-6);
    EXPECT_LT(f.validationRmsM, 1.3 * f.residualRmsAfterM);

    app::SimSession before(config, settings, options);
    const app::RunSummary plain = before.run();
    app::SimSession after(c.calibrated, settings, options);
    const app::RunSummary calibrated = after.run();
    ASSERT_TRUE(plain.completed) << plain.stopReason;
    ASSERT_TRUE(calibrated.completed) << calibrated.stopReason;
    // Measured: orientation 2.60' -> 0.69' RMS (the goal is 2'; what stays is mostly the
    // feed target's own seat, 0.3' per axis); the worst axis's position 0.48 -> 0.10 mm RMS.
    EXPECT_GT(plain.feedOrientationErrorArcmin.rms, 2.0);
    EXPECT_LT(calibrated.feedOrientationErrorArcmin.rms, 1.0);
    EXPECT_LT(calibrated.feedOrientationErrorArcmin.rms,
              0.4 * plain.feedOrientationErrorArcmin.rms);
    const double plainMm = test::worstAxis(plain.feedErrorMm, false);
    const double calibratedMm = test::worstAxis(calibrated.feedErrorMm, false);
    EXPECT_LT(calibratedMm, 0.15);
    EXPECT_LT(calibratedMm, 0.4 * plainMm);
}

TEST(PlatformCalibration, RefusesUnlessHomedAndFailsWithTheBeamBroken) {
    const Config config = loadConfig(test::defaultConfigPath());
    const sim::SimSettings settings = sim::loadSimSettings(test::defaultConfigPath());
    app::SimSession session(config, settings, holdAtZenith(3, 20.0));
    PlatformCalibrationReport r = session.calibratePlatform(PlatformCalibrationOptions{});
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find("only when Homed"), std::string::npos) << r.reason;

    std::string reason;
    ASSERT_TRUE(session.bringUp(reason)) << reason;
    for (int c = 0; c < 100000 && session.controller().movingToHome(); ++c) session.cycle();
    session.advance(1.0);
    const Vec6 startLegsM = session.controller().snapshot().measuredLegsM;
    // The beam breaks for good two seconds in, while the legs move to the first poses.
    sim::FaultSpec beam;
    beam.device = sim::FaultDevice::PoseTracker;
    beam.mode = sim::FaultMode::BeamBreak;
    beam.startS = session.timeS() + 2.0;
    sim::FaultId id = 0;
    ASSERT_TRUE(session.world().injectFault(beam, id).ok());
    r = session.calibratePlatform(PlatformCalibrationOptions{});
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find("too few samples"), std::string::npos) << r.reason;
    EXPECT_EQ(r.reason.find("not returned"), std::string::npos) << r.reason;
    // The legs are back where they started (the jogs undone without the tracker).
    session.advance(1.0);
    const Vec6 legsM = session.controller().snapshot().measuredLegsM;
    EXPECT_LT((legsM - startLegsM).cwiseAbs().maxCoeff(), 5e-6) << (legsM - startLegsM).transpose();
    EXPECT_EQ(session.controller().supervisor().state(), SupervisorState::Homed);
    EXPECT_FALSE(session.world().feedTargetTracker().status().state ==
                 devices::LifecycleState::Active);
}

}  // namespace
}  // namespace m3
