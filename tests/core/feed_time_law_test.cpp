// The feed's time law (smooth start and stop): round trips, the speed as the derivative of the
// progress, zero speed and zero acceleration at both ends, the S-curve's peak acceleration, the
// ramps' cost in time, short paths, and the paper's law without ramps.
#include <gtest/gtest.h>

#include <cmath>

#include "core/trajectory/FeedTimeLaw.hpp"

namespace m3 {
namespace {

TEST(FeedTimeLaw, WithoutRampsMotionIsNominal) {
    const FeedTimeLaw law(300.0, 0.0);
    EXPECT_EQ(law.motionDurationS(), 300.0);
    for (double t : {0.0, 0.5, 150.0, 299.99, 300.0}) {
        EXPECT_DOUBLE_EQ(law.nominalAt(t), t);
        EXPECT_DOUBLE_EQ(law.motionAt(t), t);
        EXPECT_EQ(law.rateAt(t), 1.0);
    }
    EXPECT_TRUE(law.atCruise(0.0, 300.0));
}

TEST(FeedTimeLaw, RampsCostHalfTheirDurationAtEachEnd) {
    const FeedTimeLaw law(300.0, 2.0);
    EXPECT_DOUBLE_EQ(law.motionDurationS(), 302.0);
    // Each ramp covers half its duration of nominal time: the mean speed over it is half.
    EXPECT_NEAR(law.nominalAt(2.0), 1.0, 1e-15);
    EXPECT_NEAR(law.nominalAt(300.0), 299.0, 1e-12);
    EXPECT_NEAR(law.nominalAt(151.0), 150.0, 1e-12);  // cruise: half a ramp behind
    EXPECT_EQ(law.nominalAt(302.0), 300.0);
    EXPECT_EQ(law.nominalAt(1e9), 300.0);
    EXPECT_EQ(law.nominalAt(-1.0), 0.0);
    EXPECT_EQ(law.nominalAt(std::nan("")), 0.0);
}

TEST(FeedTimeLaw, MotionAndNominalTimeAreInverses) {
    const FeedTimeLaw law(20.0, 4.0);
    for (double u = 0.0; u <= 20.0; u += 0.013) {
        EXPECT_NEAR(law.nominalAt(law.motionAt(u)), u, 1e-12) << u;
    }
    for (double t = 0.0; t <= law.motionDurationS(); t += 0.017) {
        EXPECT_NEAR(law.motionAt(law.nominalAt(t)), t, 1e-7) << t;  // flat at the ends: ill-posed
    }
}

TEST(FeedTimeLaw, RateIsTheDerivativeAndStartsAndStopsSmoothly) {
    const double ramp = 2.0;
    const FeedTimeLaw law(50.0, ramp);
    const double h = 1e-6;
    double previousRate = 0.0;
    double peakAccel = 0.0;
    for (double t = h; t < law.motionDurationS() - h; t += 0.01) {
        const double numeric = (law.nominalAt(t + h) - law.nominalAt(t - h)) / (2.0 * h);
        ASSERT_NEAR(law.rateAt(t), numeric, 1e-6) << t;
        ASSERT_GE(law.rateAt(t), 0.0);
        ASSERT_LE(law.rateAt(t), 1.0);
        if (t > h) peakAccel = std::max(peakAccel, std::abs(law.rateAt(t) - previousRate) / 0.01);
        previousRate = law.rateAt(t);
    }
    EXPECT_EQ(law.rateAt(0.0), 0.0);
    EXPECT_EQ(law.rateAt(law.motionDurationS()), 0.0);
    EXPECT_EQ(law.rateAt(25.0), 1.0);
    // Zero acceleration at the ends of each ramp: the rate is flat there (second order).
    EXPECT_LT(law.rateAt(1e-3), 1e-5);
    EXPECT_GT(law.rateAt(ramp - 1e-3), 1.0 - 1e-5);
    EXPECT_LT(law.rateAt(law.motionDurationS() - 1e-3), 1e-5);
    // The S-curve 3 w^2 - 2 w^3 peaks in acceleration at 1.5 / ramp, mid-ramp.
    EXPECT_NEAR(peakAccel, 1.5 / ramp, 1e-3);
    EXPECT_NEAR(law.rateAt(0.5 * ramp), 0.5, 1e-15);
}

TEST(FeedTimeLaw, CruiseIsBetweenTheRamps) {
    const FeedTimeLaw law(10.0, 2.0);
    EXPECT_FALSE(law.atCruise(0.0, 3.0));
    EXPECT_FALSE(law.atCruise(1.9, 3.0));
    EXPECT_TRUE(law.atCruise(2.0, 10.0));
    EXPECT_FALSE(law.atCruise(5.0, 10.5));
}

TEST(FeedTimeLaw, APathShorterThanTwoRampsGetsShorterRamps) {
    const FeedTimeLaw law(1.0, 2.0);  // 5 mm at 5 mm/s with a 2 s ramp asked for
    EXPECT_DOUBLE_EQ(law.rampS(), 1.0);
    EXPECT_DOUBLE_EQ(law.motionDurationS(), 2.0);
    EXPECT_NEAR(law.nominalAt(1.0), 0.5, 1e-15);  // the ramps meet in the middle
    EXPECT_EQ(law.nominalAt(2.0), 1.0);
    EXPECT_FALSE(law.atCruise(0.5, 1.5));
}

}  // namespace
}  // namespace m3
