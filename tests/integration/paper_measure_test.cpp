// The paper's measure of the feed error (summary feed_error_paper_mm) against its definition:
// the tracker's raw cabin sample combined with the legs' forward kinematics from their
// encoders. On the nominal machine (seed 0) the legs are where the encoders say, so the
// measure is the true feed error plus the tracker's noise carried to the feed: position noise
// as it is, orientation noise through the lever arm from the cabin origin to the feed.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

app::RunSummary holdWithTracker(double positionNoiseM, double orientationNoiseArcsec) {
    const Config config = loadConfig(test::defaultConfigPath());
    sim::SimSettings settings = sim::loadSimSettings(test::defaultConfigPath());
    settings.tracker.positionNoiseM = positionNoiseM;
    settings.tracker.orientationNoiseArcsec = orientationNoiseArcsec;
    // An instrument with white noise only: its slowly varying systematic error moves the
    // cabin the controller compensates and the paper's measure alike, so it would leave the
    // truth and not the measure (the measure's blind spot, not its definition).
    settings.tracker.systematicMpeConstantM = 0.0;
    settings.tracker.systematicMpePerM = 0.0;
    settings.tracker.orientationSystematicArcsec = 0.0;
    app::ScenarioOptions options;
    options.scenario = app::Scenario::Hold;
    options.holdDurationS = 20.0;
    options.seed = 0;  // the nominal machine
    app::SimSession session(config, settings, options);
    return session.run();
}

TEST(PaperMeasure, IsTheTruthPlusTheTrackersPositionNoise) {
    const double sigmaM = 20e-6;
    const app::RunSummary r = holdWithTracker(sigmaM, 0.0);
    ASSERT_TRUE(r.completed) << r.stopReason;
    ASSERT_GT(r.samples, 6000);
    EXPECT_EQ(r.tracking.paperSamples, r.samples);
    for (int a = 0; a < 3; ++a) {
        // Independent errors add in quadrature; 6667 cycles on about 6600 samples give the
        // rms to about 1 % (measured within 1.7 %).
        const double truthMm = r.feedErrorMm[a].rms;
        const double expectedMm = std::hypot(truthMm, 1e3 * sigmaM);
        EXPECT_NEAR(r.tracking.feedErrorPaperMm[a].rms, expectedMm, 0.03 * expectedMm) << a;
    }
}

TEST(PaperMeasure, CarriesTheOrientationNoiseThroughTheLeverArm) {
    const double arcsec = 10.0;
    const app::RunSummary r = holdWithTracker(0.0, arcsec);
    ASSERT_TRUE(r.completed) << r.stopReason;
    const Config config = loadConfig(test::defaultConfigPath());
    // The feed at home sits 0.63 m below the cabin origin: a tilt about X moves it in Y, a
    // tilt about Y in X, neither in Z (to first order).
    const double leverM =
        std::abs(config.stewart.baseOriginInCabinM.z() + config.stewart.homePose[2]);
    const double sigmaM = degToRad(arcsec / 3600.0) * leverM;
    // Measured within 3.2 % in X and Y; Z carries 0.4 of the lever arm's figure (the legs'
    // own response to the noisy compensation, which their encoders see), measured 0.0123 mm
    // against 0.0305 mm.
    for (int a = 0; a < 2; ++a) {
        const double expectedMm = std::hypot(r.feedErrorMm[a].rms, 1e3 * sigmaM);
        EXPECT_NEAR(r.tracking.feedErrorPaperMm[a].rms, expectedMm, 0.05 * expectedMm) << a;
    }
    EXPECT_LT(r.tracking.feedErrorPaperMm[2].rms, 0.6 * 1e3 * sigmaM);
}

}  // namespace
}  // namespace m3
