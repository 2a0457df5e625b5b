// Preadjustment trapezoid, eqs. (6)-(10) of the paper (DESIGN §3.9).
#include <gtest/gtest.h>

#include <cmath>

#include "core/preadjust/PreadjustProfile.hpp"

namespace m3 {
namespace {

// The paper's example, section 4: L X0 = (0, 0, -630.0, 31.0, 0, 0) to
// L X1 = (10.81, 1.753, -630.22, 31.004, -0.93, 0.118), mm and deg.
PreadjustInput paperExample(double durationS = 10.0, double lambda1 = 0.5, double lambda2 = 0.5) {
    PreadjustInput input;
    input.from << 0.0, 0.0, -630.0, 31.0, 0.0, 0.0;
    input.to << 10.81, 1.753, -630.22, 31.004, -0.93, 0.118;
    input.durationS = durationS;
    input.lambdaTranslation = lambda1;
    input.lambdaRotation = lambda2;
    return input;
}

TEST(Preadjust, PaperExampleByHand) {
    // By hand, t_f = 10 s, lambda1 = lambda2 = 0.5:
    //   P1 - P0 = (10.81, 1.753, -0.22) mm, D^2 = 116.8561 + 3.073009 + 0.0484 = 119.977509,
    //   D = 10.9534245 mm; V1 = D/10 = 1.09534245 mm/s; V2 = 2.1906849 mm/s;
    //   Vm = 1.5 D / 10 = 1.64301368 mm/s; t_at = 10 - D / Vm = 10 - 10/1.5 = 3.3333333 s;
    //   a0 = (Vm / t_at)(P1 - P0)/D = (0.15 D / (10/3)) (P1 - P0)/D = 0.045 (P1 - P0)
    //      = (0.48645, 0.078885, -0.0099) mm/s^2.
    //   R1 - R0 = (0.004, -0.93, 0.118) deg, |.|^2 = 0.000016 + 0.8649 + 0.013924 = 0.87884,
    //   Omega1 = 0.093746467 deg/s, Omega2 = 0.18749293, Omegam = 0.1406197, t_ar = 3.3333333 s,
    //   eps0 = 0.045 (R1 - R0) = (0.00018, -0.04185, 0.00531) deg/s^2.
    PreadjustProfile profile;
    ASSERT_EQ(profile.plan(paperExample()), PreadjustStatus::Ok);
    const TrapezoidPart& p = profile.translation();
    EXPECT_NEAR(p.distance, std::sqrt(119.977509), 1e-12);
    EXPECT_NEAR(p.minSpeed, 1.09534245, 1e-8);
    EXPECT_NEAR(p.maxSpeed, 2.1906849, 1e-7);
    EXPECT_NEAR(p.cruiseSpeed, 1.64301368, 1e-8);
    EXPECT_NEAR(p.accelTimeS, 10.0 / 3.0, 1e-12);
    EXPECT_NEAR(p.acceleration.x(), 0.48645, 1e-12);
    EXPECT_NEAR(p.acceleration.y(), 0.078885, 1e-12);
    EXPECT_NEAR(p.acceleration.z(), -0.0099, 1e-12);
    const TrapezoidPart& r = profile.rotation();
    EXPECT_NEAR(r.distance, std::sqrt(0.87884), 1e-12);
    EXPECT_NEAR(r.minSpeed, 0.093746467, 1e-9);
    EXPECT_NEAR(r.maxSpeed, 0.18749293, 1e-8);
    EXPECT_NEAR(r.cruiseSpeed, 0.1406197, 1e-7);
    EXPECT_NEAR(r.accelTimeS, 10.0 / 3.0, 1e-12);
    EXPECT_NEAR(r.acceleration.x(), 0.00018, 1e-12);
    EXPECT_NEAR(r.acceleration.y(), -0.04185, 1e-12);
    EXPECT_NEAR(r.acceleration.z(), 0.00531, 1e-12);
}

TEST(Preadjust, AccelerationTimeFollowsLambda) {
    // t_at = t_f - D / ((1 + lambda) D / t_f) = t_f lambda / (1 + lambda), in (0, t_f / 2).
    PreadjustProfile profile;
    ASSERT_EQ(profile.plan(paperExample(8.0, 0.3, 0.8)), PreadjustStatus::Ok);
    EXPECT_NEAR(profile.translation().accelTimeS, 8.0 * 0.3 / 1.3, 1e-12);
    EXPECT_NEAR(profile.rotation().accelTimeS, 8.0 * 0.8 / 1.8, 1e-12);
    for (double lambda : {1e-6, 0.25, 0.5, 0.999999}) {
        ASSERT_EQ(profile.plan(paperExample(8.0, lambda, lambda)), PreadjustStatus::Ok);
        EXPECT_GT(profile.translation().accelTimeS, 0.0);
        EXPECT_LT(profile.translation().accelTimeS, 4.0);
    }
}

TEST(Preadjust, EndsExactlyAtTheTargetAtRest) {
    PreadjustProfile profile;
    const PreadjustInput input = paperExample(7.5, 0.3, 0.8);
    ASSERT_EQ(profile.plan(input), PreadjustStatus::Ok);
    EXPECT_EQ(profile.sample(input.durationS), input.to);  // bit-exact
    EXPECT_EQ(profile.sample(input.durationS + 1.0), input.to);
    EXPECT_EQ(profile.sample(0.0), input.from);
    EXPECT_EQ(profile.sample(-1.0), input.from);
    EXPECT_EQ(profile.velocity(input.durationS), Vec6::Zero());
    EXPECT_EQ(profile.velocity(0.0), Vec6::Zero());
    // Just before the end the sample is within the last sliver of the deceleration.
    EXPECT_LT((profile.sample(input.durationS - 1e-9) - input.to).norm(), 1e-12);
}

TEST(Preadjust, ContinuousPositionAndVelocityMatchingEachOther) {
    PreadjustProfile profile;
    const PreadjustInput input = paperExample(6.0, 0.3, 0.8);
    ASSERT_EQ(profile.plan(input), PreadjustStatus::Ok);
    const double tf = input.durationS;
    const double ta = profile.translation().accelTimeS;
    const double tr = profile.rotation().accelTimeS;
    // Across every phase boundary position and velocity are continuous.
    for (double boundary : {ta, tf - ta, tr, tf - tr}) {
        const double e = 1e-9;
        EXPECT_LT((profile.sample(boundary + e) - profile.sample(boundary - e)).norm(), 1e-8);
        EXPECT_LT((profile.velocity(boundary + e) - profile.velocity(boundary - e)).norm(), 1e-7);
    }
    // The velocity is the derivative of the position everywhere (central differences).
    for (double t = 0.01; t < tf; t += 0.0537) {
        const double h = 1e-6;
        const Vec6 numeric = (profile.sample(t + h) - profile.sample(t - h)) / (2.0 * h);
        EXPECT_LT((numeric - profile.velocity(t)).norm(), 1e-6) << "t = " << t;
        const Vec6 accel = (profile.velocity(t + h) - profile.velocity(t - h)) / (2.0 * h);
        if (std::abs(t - ta) > 2 * h && std::abs(t - (tf - ta)) > 2 * h &&
            std::abs(t - tr) > 2 * h && std::abs(t - (tf - tr)) > 2 * h) {
            EXPECT_LT((accel - profile.acceleration(t)).norm(), 1e-6) << "t = " << t;
        }
    }
}

TEST(Preadjust, PeakSpeedIsVmAndBothPartsFinishTogether) {
    PreadjustProfile profile;
    const PreadjustInput input = paperExample(6.0, 0.3, 0.8);
    ASSERT_EQ(profile.plan(input), PreadjustStatus::Ok);
    double peakTranslation = 0.0, peakRotation = 0.0;
    for (double t = 0.0; t <= input.durationS; t += 1e-3) {
        const Vec6 v = profile.velocity(t);
        peakTranslation = std::max(peakTranslation, v.head<3>().norm());
        peakRotation = std::max(peakRotation, v.tail<3>().norm());
    }
    EXPECT_NEAR(peakTranslation, profile.translation().cruiseSpeed, 1e-12);
    EXPECT_NEAR(peakRotation, profile.rotation().cruiseSpeed, 1e-12);
    // Both still moving just before t_f, both at rest at t_f.
    const Vec6 late = profile.velocity(input.durationS - 1e-3);
    EXPECT_GT(late.head<3>().norm(), 0.0);
    EXPECT_GT(late.tail<3>().norm(), 0.0);
    // The area under the speed curve is the distance: Vm (t_f - t_at) = D.
    const TrapezoidPart& p = profile.translation();
    EXPECT_NEAR(p.cruiseSpeed * (input.durationS - p.accelTimeS), p.distance, 1e-12);
}

TEST(Preadjust, ProgressIsMonotoneAlongTheStraightLine) {
    PreadjustProfile profile;
    const PreadjustInput input = paperExample(5.0, 0.6, 0.4);
    ASSERT_EQ(profile.plan(input), PreadjustStatus::Ok);
    const Vec3 dirP = (input.to - input.from).head<3>().normalized();
    const Vec3 dirR = (input.to - input.from).tail<3>().normalized();
    double lastP = -1.0, lastR = -1.0;
    for (double t = 0.0; t <= input.durationS + 1e-12; t += 0.01) {
        const Vec6 d = profile.sample(t) - input.from;
        const double alongP = d.head<3>().dot(dirP), alongR = d.tail<3>().dot(dirR);
        EXPECT_GE(alongP, lastP);
        EXPECT_GE(alongR, lastR);
        EXPECT_LT((d.head<3>() - alongP * dirP).norm(), 1e-12);  // on the line
        EXPECT_LT((d.tail<3>() - alongR * dirR).norm(), 1e-12);
        lastP = alongP;
        lastR = alongR;
    }
}

TEST(Preadjust, NoMotionIsHandledWithoutDivisionByZero) {
    PreadjustProfile profile;
    PreadjustInput input = paperExample();
    input.to.head<3>() = input.from.head<3>();  // rotation only
    ASSERT_EQ(profile.plan(input), PreadjustStatus::Ok);
    EXPECT_EQ(profile.translation().distance, 0.0);
    EXPECT_EQ(profile.translation().cruiseSpeed, 0.0);
    EXPECT_EQ(profile.translation().acceleration, Vec3::Zero());
    EXPECT_TRUE(profile.sample(3.0).allFinite());
    EXPECT_EQ(profile.sample(3.0).head<3>(), input.from.head<3>());
    EXPECT_EQ(profile.velocity(3.0).head<3>(), Vec3::Zero());
    EXPECT_GT(profile.velocity(3.0).tail<3>().norm(), 0.0);
    input.to = input.from;  // nothing at all
    ASSERT_EQ(profile.plan(input), PreadjustStatus::Ok);
    EXPECT_EQ(profile.sample(5.0), input.from);
    EXPECT_EQ(profile.velocity(5.0), Vec6::Zero());
}

TEST(Preadjust, InvalidInputIsRefusedAndKeepsThePreviousPlan) {
    PreadjustProfile profile;
    EXPECT_FALSE(profile.planned());
    EXPECT_EQ(profile.plan(paperExample(10.0, 0.0, 0.5)), PreadjustStatus::InvalidLambda);
    EXPECT_EQ(profile.plan(paperExample(10.0, 0.5, 1.0)), PreadjustStatus::InvalidLambda);
    EXPECT_EQ(profile.plan(paperExample(10.0, std::nan(""), 0.5)), PreadjustStatus::InvalidLambda);
    EXPECT_EQ(profile.plan(paperExample(0.0)), PreadjustStatus::InvalidDuration);
    EXPECT_EQ(profile.plan(paperExample(-2.0)), PreadjustStatus::InvalidDuration);
    EXPECT_EQ(profile.plan(paperExample(INFINITY)), PreadjustStatus::InvalidDuration);
    PreadjustInput bad = paperExample();
    bad.to[4] = std::nan("");
    EXPECT_EQ(profile.plan(bad), PreadjustStatus::NonFiniteInput);
    EXPECT_FALSE(profile.planned());

    ASSERT_EQ(profile.plan(paperExample()), PreadjustStatus::Ok);
    EXPECT_EQ(profile.plan(paperExample(-1.0)), PreadjustStatus::InvalidDuration);
    EXPECT_TRUE(profile.planned());
    EXPECT_EQ(profile.input().durationS, 10.0);
    EXPECT_EQ(profile.sample(10.0), paperExample().to);
}

TEST(Preadjust, SCurveKeepsTheTimingAndMakesTheAccelerationContinuous) {
    PreadjustInput input = paperExample(6.0, 0.3, 0.8);
    PreadjustProfile trapezoid, sCurve;
    ASSERT_EQ(trapezoid.plan(input), PreadjustStatus::Ok);
    input.shape = PreadjustShape::SCurve;
    ASSERT_EQ(sCurve.plan(input), PreadjustStatus::Ok);
    const TrapezoidPart& p = sCurve.translation();
    // Same eqs. (6)-(9): a triangular acceleration pulse also averages Vm / 2 over t_at.
    EXPECT_EQ(p.accelTimeS, trapezoid.translation().accelTimeS);
    EXPECT_EQ(p.cruiseSpeed, trapezoid.translation().cruiseSpeed);
    const double a0 = p.cruiseSpeed / p.accelTimeS;
    EXPECT_NEAR(p.peakAcceleration, 2.0 * a0, 1e-12);
    EXPECT_NEAR(p.jerk, 4.0 * p.cruiseSpeed / (p.accelTimeS * p.accelTimeS), 1e-12);
    EXPECT_EQ(sCurve.sample(input.durationS), input.to);
    // Halfway through the acceleration phase: speed Vm / 2 and the peak acceleration.
    EXPECT_NEAR(sCurve.velocity(0.5 * p.accelTimeS).head<3>().norm(), 0.5 * p.cruiseSpeed, 1e-12);
    EXPECT_NEAR(sCurve.acceleration(0.5 * p.accelTimeS).head<3>().norm(), 2.0 * a0, 1e-12);
    // The distance covered during the acceleration phase is the trapezoid's, Vm t_at / 2.
    EXPECT_NEAR((sCurve.sample(p.accelTimeS) - input.from).head<3>().norm(),
                0.5 * p.cruiseSpeed * p.accelTimeS, 1e-12);
    double peakSpeed = 0.0, largestAccelStep = 0.0;
    Vec6 previousAccel = sCurve.acceleration(0.0);
    const double dt = 1e-4;
    for (double t = dt; t <= input.durationS + 1e-12; t += dt) {
        const double h = 1e-6;
        const Vec6 numeric = (sCurve.sample(t + h) - sCurve.sample(t - h)) / (2.0 * h);
        ASSERT_LT((numeric - sCurve.velocity(t)).norm(), 1e-6) << "t = " << t;
        const Vec6 accelNumeric = (sCurve.velocity(t + h) - sCurve.velocity(t - h)) / (2.0 * h);
        ASSERT_LT((accelNumeric - sCurve.acceleration(t)).norm(), 1e-5) << "t = " << t;
        peakSpeed = std::max(peakSpeed, sCurve.velocity(t).head<3>().norm());
        const Vec6 accel = sCurve.acceleration(t);
        largestAccelStep = std::max(largestAccelStep, (accel - previousAccel).head<3>().norm());
        previousAccel = accel;
    }
    EXPECT_NEAR(peakSpeed, p.cruiseSpeed, 1e-12);
    // Continuous acceleration: no step larger than jerk * dt (the trapezoid jumps by a0).
    EXPECT_LE(largestAccelStep, p.jerk * dt * (1.0 + 1e-9));
}

}  // namespace
}  // namespace m3
