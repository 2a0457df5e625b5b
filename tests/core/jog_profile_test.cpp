// The jogs' time law and request validation: an increment lands exactly on its step with no
// velocity step, a continuous jog ramps, brakes to rest exactly at its soft limit, and ramps
// down within v^2 / 2a when stopped.
#include <gtest/gtest.h>

#include <cmath>

#include "core/runtime/JogProfile.hpp"
#include "core/runtime/JogRequest.hpp"

namespace m3 {
namespace {

constexpr double kDt = 1.0 / 330.0;

TEST(JogProfile, AnIncrementEndsExactlyOnItsStepWithoutAVelocityStep) {
    JogProfile p;
    p.startIncrement(-0.01, 0.01, 0.02, 5.0);
    double previousV = 0.0, maxDv = 0.0, maxV = 0.0;
    double t = 5.0;
    for (; p.active() && t < 20.0; t += kDt) {
        p.update(t);
        maxDv = std::max(maxDv, std::abs(p.velocityMPerS() - previousV));
        maxV = std::max(maxV, std::abs(p.velocityMPerS()));
        previousV = p.velocityMPerS();
    }
    EXPECT_FALSE(p.active());
    EXPECT_EQ(p.positionM(), -0.01);
    EXPECT_LE(maxV, 0.01 + 1e-12);
    EXPECT_LE(maxDv, 0.02 * kDt * 1.01);  // acceleration within its limit
}

TEST(JogProfile, AContinuousJogBrakesToRestExactlyAtItsLimit) {
    JogProfile p;
    p.startContinuous(+1, 0.01, 0.02, -1.0, 0.05, 0.0);
    double previousV = 0.0, maxAccel = 0.0;
    for (double t = kDt; p.active() && t < 30.0; t += kDt) {
        p.update(t);
        maxAccel = std::max(maxAccel, std::abs(p.velocityMPerS() - previousV) / kDt);
        previousV = p.velocityMPerS();
        EXPECT_LE(p.positionM(), 0.05);
    }
    EXPECT_FALSE(p.active());
    EXPECT_TRUE(p.atLimit());
    EXPECT_DOUBLE_EQ(p.positionM(), 0.05);
    EXPECT_LE(maxAccel, 0.02 * 1.05);
}

TEST(JogProfile, AStoppedJogRampsDownWithinItsBrakingDistance) {
    JogProfile p;
    p.startContinuous(-1, 0.01, 0.02, -10.0, 0.0, 0.0);
    double t = 0.0;
    for (; t < 2.0; t += kDt) p.update(t);
    EXPECT_NEAR(p.velocityMPerS(), -0.01, 1e-12);
    const double at = p.positionM();
    p.stop();
    for (; p.active(); t += kDt) p.update(t);
    EXPECT_NEAR(at - p.positionM(), 0.01 * 0.01 / (2 * 0.02), 0.01 * kDt);
    EXPECT_FALSE(p.atLimit());
}

TEST(JogProfile, ANewSetSpeedIsReachedAtTheAccelerationLimit) {
    JogProfile p;
    p.startContinuous(+1, 0.01, 0.02, 0.0, 10.0, 0.0);
    double t = 0.0;
    for (; t < 1.0; t += kDt) p.update(t);
    EXPECT_NEAR(p.velocityMPerS(), 0.01, 1e-12);
    p.setSpeed(0.0001);  // the slow end: 0.1 mm/s
    double previousV = p.velocityMPerS(), maxDv = 0.0;
    for (const double end = t + 1.0; t < end; t += kDt) {
        p.update(t);
        maxDv = std::max(maxDv, std::abs(p.velocityMPerS() - previousV));
        previousV = p.velocityMPerS();
    }
    EXPECT_NEAR(p.velocityMPerS(), 0.0001, 1e-12);
    EXPECT_LE(maxDv, 0.02 * kDt * 1.01);
    EXPECT_TRUE(p.active());
}

TEST(JogRequestValidation, RefusesWithReasons) {
    const JogConfig c;
    SafetyText why;
    EXPECT_TRUE(validateJogRequest(JogRequest::increment(JogKind::Cable, 5, -0.01), c, why));
    EXPECT_FALSE(validateJogRequest(JogRequest::increment(JogKind::Cable, 5, -0.0100001), c, why));
    EXPECT_STREQ(why.c_str(),
                 "jog refused: cable 6 step -10.0001 mm outside 0 < |step| <= 10 mm "
                 "(jog.cable_steps_mm)");
    EXPECT_FALSE(
        validateJogRequest(JogRequest::continuous(JogKind::PlatformCartesian, 1, 1, -0.1), c, why));
    EXPECT_STREQ(why.c_str(),
                 "jog refused: platform y speed fraction -0.1 outside (0, 1] of 0.0100 m/s");
    EXPECT_TRUE(validateJogRequest(JogRequest::continuous(JogKind::Leg, 0, -1, 1e-6), c, why));
}

}  // namespace
}  // namespace m3
