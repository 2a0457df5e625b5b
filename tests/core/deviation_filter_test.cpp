// The compensation's deviation low-pass (core/runtime/DeviationFilter): its discrete response
// to sinusoids against the continuous H = w^2 / (s + w)^2 it implements, a start without a
// jump, pass-through at corner 0, the reaction-damping figure the design rests on, and the
// compensation: section of the configuration (shipped values, strict ranges).
#include "core/runtime/DeviationFilter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "core/config/ConfigLoader.hpp"

namespace m3 {
namespace {

constexpr double kDt = 1.0 / 330.0;

struct Fit {
    double gain = 0.0;
    double phaseRad = 0.0;
};

/// Runs a unit sinusoid at `frequencyHz` through the filter on axis 0 for `periods` periods
/// and fits a cos + b sin to the output over the last half (after the transient).
Fit respond(double frequencyHz, double cornerHz, int periods) {
    DeviationFilter filter(cornerHz);
    const double w = 2.0 * kPi * frequencyHz;
    const int n = static_cast<int>(periods / frequencyHz / kDt);
    double cc = 0, ss = 0, cs = 0, yc = 0, ys = 0;
    for (int k = 0; k < n; ++k) {
        const double t = k * kDt;
        Vec6 u = Vec6::Zero();
        u[0] = std::sin(w * t);
        const double y = filter.update(u, kDt)[0];
        if (k < n / 2) continue;
        const double c = std::cos(w * t), s = std::sin(w * t);
        cc += c * c;
        ss += s * s;
        cs += c * s;
        yc += y * c;
        ys += y * s;
    }
    // Least squares y = a cos + b sin; the input is sin, so y = g sin(wt + phi):
    // b = g cos(phi), a = g sin(phi).
    const double det = cc * ss - cs * cs;
    const double a = (yc * ss - ys * cs) / det;
    const double b = (ys * cc - yc * cs) / det;
    return {std::hypot(a, b), std::atan2(a, b)};
}

TEST(DeviationFilter, FollowsTheContinuousLowPassAtFrequenciesAroundItsCorner) {
    for (const double f : {0.1, 0.5, 1.1, 3.5}) {
        const Fit fit = respond(f, 0.5, 40);
        const double gain = DeviationFilter::gain(f, 0.5);
        // update() returns the state one step on from the sample it takes (the legs get it
        // this cycle): one sample of lead, w dt, on top of the continuous phase.
        const double phase = DeviationFilter::phaseRad(f, 0.5) + 2.0 * kPi * f * kDt;
        EXPECT_NEAR(fit.gain, gain, 0.01 * gain + 1e-4) << f << " Hz";
        EXPECT_NEAR(fit.phaseRad, phase, 0.01) << f << " Hz";
    }
    // The analytic figures themselves: |H| = 1 / (1 + (f/fc)^2), arg H = -2 atan(f/fc).
    EXPECT_NEAR(DeviationFilter::gain(0.5, 0.5), 0.5, 1e-12);
    EXPECT_NEAR(DeviationFilter::phaseRad(0.5, 0.5), -kPi / 2.0, 1e-12);
    EXPECT_NEAR(DeviationFilter::gain(1.5, 0.5), 0.1, 1e-12);
}

TEST(DeviationFilter, LeavesTwiceFOverFcOfASlowMotionOnTheFeed) {
    // Below the corner the residual 1 - H ~ 2 s / w: what the compensation leaves.
    const double f = 0.05, fc = 0.5;
    const Fit fit = respond(f, fc, 12);
    const double residual =
        std::hypot(1.0 - fit.gain * std::cos(fit.phaseRad), fit.gain * std::sin(fit.phaseRad));
    EXPECT_NEAR(residual, 2.0 * f / fc, 0.02 * 2.0 * f / fc);
}

TEST(DeviationFilter, StartsWhereTheFirstSampleIsAndReseedsAfterANaN) {
    DeviationFilter filter(0.5);
    Vec6 u = Vec6::Constant(0.02);
    EXPECT_EQ(filter.update(u, kDt), u);  // seeded at rest: no step for the legs
    EXPECT_TRUE(filter.seeded());
    const Vec6 jumped = Vec6::Constant(0.03);
    const Vec6 after = filter.update(jumped, kDt);
    EXPECT_LT((after - u).cwiseAbs().maxCoeff(), 1e-5);  // a step is followed slowly
    Vec6 bad = jumped;
    bad[2] = std::numeric_limits<double>::quiet_NaN();
    filter.update(bad, kDt);
    EXPECT_FALSE(filter.seeded());
    EXPECT_EQ(filter.update(jumped, kDt), jumped);
}

TEST(DeviationFilter, CornerZeroPassesTheDeviationUnfiltered) {
    DeviationFilter filter(0.0);
    for (int k = 0; k < 5; ++k) {
        const Vec6 u = Vec6::Constant(0.001 * k * k);
        EXPECT_EQ(filter.update(u, kDt), u);
    }
    EXPECT_DOUBLE_EQ(DeviationFilter::gain(3.0, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(DeviationFilter::reactionDampingNsPerM(19.0, 3.0, 0.0), 0.0);
}

TEST(DeviationFilter, TakesMwOverTwoOfDampingAtItsCornerAndLittleFarAboveIt) {
    const double m = 19.0, fc = 0.5, w = 2.0 * kPi * fc;
    EXPECT_NEAR(DeviationFilter::reactionDampingNsPerM(m, fc, fc), -0.5 * m * w, 1e-9);
    // A lag everywhere: never adds damping.
    for (double f = 0.01; f < 20.0; f *= 1.3)
        EXPECT_LT(DeviationFilter::reactionDampingNsPerM(m, f, fc), 0.0) << f;
    // Far above the corner Im H ~ -2 (fc / f)^3: at 10 fc the loss is 2 m w / 100.
    EXPECT_NEAR(DeviationFilter::reactionDampingNsPerM(m, 10.0 * fc, fc), -0.02 * m * w,
                0.1 * 0.02 * m * w);
}

std::string shipped() {
    std::ifstream in(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml");
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

TEST(CompensationConfig, TheShippedFileGivesItsSectionAndBadValuesAreRefused) {
    const std::string text = shipped();
    const Config c = loadConfigFromString(text, "fast50m.yaml");
    EXPECT_DOUBLE_EQ(c.compensation.estimatorBandwidthHz, 5.0);
    EXPECT_DOUBLE_EQ(c.compensation.deviationFilterHz, 0.5);
    EXPECT_DOUBLE_EQ(c.compensation.predictionLeadS, 0.0074);
    const std::string key = "  deviation_filter_hz: 0.5";
    const std::size_t at = text.find(key);
    ASSERT_NE(at, std::string::npos);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    std::string bad = text;
    bad.replace(at, key.size(), "  deviation_filter_hz: -1");
    try {
        loadConfigFromString(bad, "fast50m.yaml");
        ADD_FAILURE() << "a negative corner was accepted";
    } catch (const ConfigError& e) {
        EXPECT_EQ(e.field(), "compensation.deviation_filter_hz");
        EXPECT_EQ(e.line(), line);
        EXPECT_NE(std::string(e.what()).find("fast50m.yaml:"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace m3
