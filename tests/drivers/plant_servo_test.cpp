// The drives of the plant: the position servo loop (against the textbook second-order step
// response), the winches (2000 rpm, torque limit, brake, trip) and the legs (305 mm/s,
// 7.7 m/s^2, stroke ends, stuck, overload trip), alone and inside the plant.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/drivers/plant_test_support.hpp"

namespace m3::sim {
namespace {

/// Unit step response of x'' + 2 zeta wn x' + wn^2 x = wn^2 (zeta < 1), from rest.
double stepResponse(double wn, double zeta, double t) {
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    return 1.0 - std::exp(-zeta * wn * t) *
                     (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
}
/// Textbook overshoot of that response.
double overshoot(double zeta) {
    return std::exp(-kPi * zeta / std::sqrt(1.0 - zeta * zeta));
}

// --- the servo loop alone ---------------------------------------------------------------

TEST(PositionServo, SmallStepIsTheSecondOrderStepResponse) {
    const double wn = 2.0 * kPi * 8.0, zeta = 0.8, dt = 1e-3;
    PositionServo servo(8.0, zeta, dt, 0.05);
    servo.reset(0.0, 0.0);
    servo.setReference(1.0, 0.0, 0.0);
    double peak = 0.0, peakTime = 0.0;
    for (int k = 0; k < 1000; ++k) {
        servo.step(k * dt, -1e9, 1e9, 1e9);
        const double t = (k + 1) * dt;
        ASSERT_NEAR(servo.position(), stepResponse(wn, zeta, t), 1e-12) << "t = " << t;
        if (servo.position() > peak) {
            peak = servo.position();
            peakTime = t;
        }
    }
    EXPECT_NEAR(peak - 1.0, overshoot(zeta), 1e-6);  // 1.52 %
    EXPECT_NEAR(peakTime, kPi / (wn * std::sqrt(1.0 - zeta * zeta)), dt);
}

TEST(PositionServo, FollowsARampWithoutLagThanksToTheFeedForward) {
    PositionServo servo(8.0, 0.8, 1e-3, 10.0);
    servo.reset(0.0, 0.0);
    servo.setReference(0.0, 2.0, 0.0);  // 2 units/s from t = 0
    for (int k = 0; k < 3000; ++k) servo.step(k * 1e-3, -1e9, 1e9, 1e9);
    // Started from rest against a moving reference, the error decays like the step response.
    EXPECT_NEAR(servo.position(), 2.0 * 3.0, 1e-9);
    EXPECT_NEAR(servo.velocity(), 2.0, 1e-9);
}

TEST(PositionServo, LimitsSpeedAndAccelerationOnALargeStep) {
    PositionServo servo(8.0, 0.8, 1e-3, 0.05);
    servo.reset(0.0, 0.0);
    servo.setReference(100.0, 0.0, 0.0);
    double maxSpeed = 0.0, maxAccel = 0.0;
    for (int k = 0; k < 4000; ++k) {
        servo.step(k * 1e-3, -400.0, 300.0, 50.0);
        maxSpeed = std::max(maxSpeed, servo.velocity());
        maxAccel = std::max(maxAccel, std::abs(servo.acceleration()));
        EXPECT_GE(servo.acceleration(), -400.0 - 1e-9);
        EXPECT_LE(servo.acceleration(), 300.0 + 1e-9);
    }
    EXPECT_DOUBLE_EQ(maxSpeed, 50.0);
    EXPECT_NEAR(maxAccel, 400.0, 1e-9);  // braking hard enough to hit its bound
    EXPECT_NEAR(servo.position(), 100.0, 1e-9);
}

TEST(PositionServo, AReferenceThatStopsComingStopsAdvancing) {
    PositionServo servo(8.0, 0.8, 1e-3, 0.05);
    servo.reset(0.0, 0.0);
    servo.setReference(0.0, 1.0, 0.0);
    EXPECT_DOUBLE_EQ(servo.referenceAt(0.03), 0.03);
    EXPECT_DOUBLE_EQ(servo.referenceAt(10.0), 0.05);  // held after 50 ms
    EXPECT_DOUBLE_EQ(servo.referenceRateAt(10.0), 0.0);
    for (int k = 0; k < 3000; ++k) servo.step(k * 1e-3, -1e9, 1e9, 1e9);
    EXPECT_NEAR(servo.position(), 0.05, 1e-6);
}

// --- winches and legs in the plant ------------------------------------------------------

class PlantDrives : public ::testing::Test {
  protected:
    void SetUp() override {
        config_ = test::fiftyMetreConfig();
        start_ = test::plannedStart(config_);
    }
    Plant settled(std::uint64_t seed = 0, const PlantSettings& settings = PlantSettings{}) {
        Plant plant(PlantParameters::draw(config_, settings, seed));
        EXPECT_TRUE(plant.settle(start_.lengthsM, start_.homeLegsM, start_.cabinPose).ok);
        return plant;
    }
    Config config_;
    test::PlannedStart start_;
};

TEST_F(PlantDrives, WinchSmallStepFollowsItsServoModel) {
    const PlantSettings settings;
    Plant plant = settled(3, settings);
    const double wn = 2.0 * kPi * settings.winchServo.naturalFrequencyHz;
    const double zeta = settings.winchServo.dampingRatio;
    const double lengthBefore = plant.unstretchedLengthM(2);
    plant.advanceTo(0.5);
    const double t0 = plant.timeS();
    plant.setWinchReference(2, 0.5, 0.0);  // half a radian at the motor: 1.7 mm of cable
    double peak = 0.0;
    while (plant.timeS() < t0 + 1.0) {
        plant.step(plant.stepS());
        const double x = plant.winchMotorAngleRad(2) / 0.5;
        ASSERT_NEAR(x, stepResponse(wn, zeta, plant.timeS() - t0), 1e-9);
        peak = std::max(peak, x);
    }
    EXPECT_NEAR(peak - 1.0, overshoot(zeta), 1e-4);
    // The cable pays out by true drum radius x drum angle.
    const double payOut = plant.parameters().drumRadiusM[2] * 0.5 / config_.winch.gearRatio;
    EXPECT_NEAR(plant.unstretchedLengthM(2) - lengthBefore, payOut, 1e-8);
    EXPECT_NE(plant.parameters().drumRadiusM[2], 0.5 * config_.winch.drumDiameterM);
}

TEST_F(PlantDrives, WinchLargeStepRunsAtTheMotorsSpeedLimit) {
    const PlantSettings settings;
    Plant plant = settled(0, settings);
    const double limit = config_.winch.maxMotorRpm * 2.0 * kPi / 60.0;  // 209.4 rad/s
    const double target = 0.1 * config_.winch.gearRatio / (0.5 * config_.winch.drumDiameterM);
    plant.setWinchReference(0, target, 0.0);  // 10 cm of cable: 30 rad
    const double peakTorque = settings.winchServo.peakTorqueFactor * config_.winch.ratedTorqueNm;
    const double inertia = settings.winchServo.inertiaAtMotorKgM2;
    double maxSpeed = 0.0;
    int atLimit = 0, atTorqueLimit = 0;
    while (plant.timeS() < 1.5) {
        // J a = tau_motor + tau_cable with |tau_motor| <= peak: the bounds of this step.
        const double cableTorque = plant.winchMotorTorqueNm(0);
        plant.step(plant.stepS());
        const WinchServo& w = plant.winch(0);
        const double accel = w.motorAccelRadPerS2();
        EXPECT_LE(accel, (cableTorque + peakTorque) / inertia * (1.0 + 1e-12));
        EXPECT_GE(accel, (cableTorque - peakTorque) / inertia * (1.0 + 1e-12));
        if (std::abs(inertia * accel - cableTorque) >= peakTorque * (1.0 - 1e-9)) ++atTorqueLimit;
        maxSpeed = std::max(maxSpeed, std::abs(w.motorSpeedRadPerS()));
        if (std::abs(w.motorSpeedRadPerS()) >= limit * (1.0 - 1e-12)) ++atLimit;
    }
    EXPECT_NEAR(maxSpeed, limit, 1e-9);
    EXPECT_GT(atLimit, 50);        // a plateau, not a touch: ~0.1 s at full speed
    EXPECT_GT(atTorqueLimit, 10);  // speeding up and braking at peak torque
    EXPECT_NEAR(plant.winchMotorAngleRad(0), target, 1e-6);
}

TEST_F(PlantDrives, WinchBrakesWhenDisabledOrTripped) {
    Plant plant = settled();
    plant.setWinchEnabled(1, false);
    plant.setWinchReference(1, 5.0, 10.0);
    plant.advanceTo(0.5);
    EXPECT_EQ(plant.winchMotorAngleRad(1), 0.0);
    // Enabled again it takes its angle as the reference: no jump to the stale 5 rad.
    plant.setWinchEnabled(1, true);
    plant.advanceTo(1.0);
    EXPECT_EQ(plant.winchMotorAngleRad(1), 0.0);
    // A trip mid-motion: the brake holds where it is and the flag is up until cleared.
    plant.setWinchReference(1, 2.0, 0.0);
    plant.advanceTo(1.02);
    const double held = plant.winchMotorAngleRad(1);
    EXPECT_GT(held, 0.01);
    plant.setWinchFault(1, true);
    EXPECT_TRUE(plant.winchFaulted(1));
    EXPECT_TRUE(plant.snapshot().winchFaulted[1]);
    plant.advanceTo(1.5);
    EXPECT_EQ(plant.winchMotorAngleRad(1), held);
    plant.setWinchFault(1, false);
    plant.advanceTo(3.0);
    EXPECT_NEAR(plant.winchMotorAngleRad(1), 2.0, 1e-6);
}

TEST_F(PlantDrives, LegSmallStepFollowsItsServoModel) {
    const PlantSettings settings;
    Plant plant = settled(4, settings);
    const double wn = 2.0 * kPi * settings.legServo.naturalFrequencyHz;
    const double zeta = settings.legServo.dampingRatio;
    const double before = plant.legEncoderLengthM(3);
    const double step = 1e-4;  // 0.1 mm: within the 7.7 m/s^2 limit (wn^2 x = 3.6 m/s^2)
    plant.setLegReference(3, before + step, 0.0);
    double peak = 0.0;
    while (plant.timeS() < 0.3) {
        plant.step(plant.stepS());
        const double x = (plant.legEncoderLengthM(3) - before) / step;
        ASSERT_NEAR(x, stepResponse(wn, zeta, plant.timeS()), 1e-8);
        peak = std::max(peak, x);
    }
    EXPECT_NEAR(peak - 1.0, overshoot(zeta), 2e-3);  // 4.6 %, sampled every 1 ms
    // True length = encoder + the leg's zero offset.
    EXPECT_NEAR(plant.legLengthM(3) - plant.legEncoderLengthM(3),
                plant.parameters().legZeroOffsetM[3], 1e-15);
    EXPECT_NE(plant.parameters().legZeroOffsetM[3], 0.0);
}

TEST_F(PlantDrives, LegLargeStepRespectsTheCatalogueSpeedAndAcceleration) {
    Plant plant = settled();
    const double before = plant.legEncoderLengthM(0);
    plant.setLegReference(0, before + 0.05, 0.0);  // 50 mm
    double maxSpeed = 0.0, maxAccel = 0.0;
    while (plant.timeS() < 1.0) {
        plant.step(plant.stepS());
        maxSpeed = std::max(maxSpeed, std::abs(plant.leg(0).velocityMPerS()));
        maxAccel = std::max(maxAccel, std::abs(plant.leg(0).accelerationMPerS2()));
    }
    EXPECT_NEAR(maxSpeed, config_.stewart.legMaxSpeedMPerS, 1e-12);  // 305 mm/s reached
    EXPECT_NEAR(maxAccel, config_.stewart.legMaxAccelMPerS2, 1e-9);  // 7.7 m/s^2 reached
    EXPECT_NEAR(plant.legEncoderLengthM(0), before + 0.05, 1e-9);
    // The platform went with it: its pose reproduces the legs.
    const Vec6 lengths = inverseKinematics(plant.stewartGeometry(), plant.platformPose());
    EXPECT_NEAR(lengths[0], plant.legLengthM(0), 1e-10);
}

TEST_F(PlantDrives, LegsStopAtTheEndOfTheirStroke) {
    // All six commanded beyond full extension (a heave down): they stop at the stroke end.
    Plant plant = settled();
    for (int i = 0; i < kLegCount; ++i)
        plant.setLegReference(i, config_.stewart.legMaxM + 0.05, 0.0);
    plant.advanceTo(2.0);
    for (int i = 0; i < kLegCount; ++i) {
        EXPECT_DOUBLE_EQ(plant.legLengthM(i), config_.stewart.legMaxM);
        EXPECT_TRUE(plant.leg(i).atStrokeEnd());
        EXPECT_FALSE(plant.legTripped(i));
    }
}

TEST_F(PlantDrives, StuckLegHoldsWhileTheOthersFollow) {
    Plant plant = settled();
    plant.setLegStuck(2, true);
    EXPECT_TRUE(plant.legStuck(2));
    const Vec6 before = plant.snapshot().legLengthM;
    for (int i = 0; i < kLegCount; ++i) plant.setLegReference(i, before[i] + 0.002, 0.0);
    plant.advanceTo(1.0);
    const Vec6 after = plant.snapshot().legLengthM;
    for (int i = 0; i < kLegCount; ++i)
        EXPECT_NEAR(after[i] - before[i], i == 2 ? 0.0 : 0.002, 1e-9) << "leg " << i;
    EXPECT_FALSE(plant.legTripped(2));  // stuck reports nothing by itself
}

TEST_F(PlantDrives, LegOverloadTripsTheActuatorAndItBrakesUntilCleared) {
    Plant plant = settled();
    // At rest each leg carries a sixth of the moving part's weight, roughly.
    const double staticForce = std::abs(plant.legForceN(1));
    const double movingWeight = plant.massModel().moving().massKg * config_.gravityMPerS2;
    EXPECT_GT(staticForce, 0.05 * movingWeight);
    EXPECT_LT(staticForce, movingWeight);
    // A fast jog of leg 1 needs more than a lowered limit allows: it trips and brakes.
    plant.setLegForceLimitN(staticForce * 1.5);
    plant.advanceTo(0.1);
    EXPECT_FALSE(plant.legTripped(1));
    plant.setLegReference(1, plant.legEncoderLengthM(1) + 0.03, 0.0);
    plant.advanceTo(0.3);
    EXPECT_TRUE(plant.legTripped(1));
    EXPECT_TRUE(plant.snapshot().legTripped[1]);
    const double held = plant.legLengthM(1);
    plant.advanceTo(0.6);
    EXPECT_EQ(plant.legLengthM(1), held);
    // Cleared, with the normal limit, it completes the move.
    plant.setLegForceLimitN(config_.stewart.legMaxForceN);
    plant.clearLegTrip(1);
    plant.advanceTo(1.5);
    EXPECT_FALSE(plant.legTripped(1));
    EXPECT_GT(plant.legLengthM(1), held);
}

TEST_F(PlantDrives, LegsDisabledAreBraked) {
    Plant plant = settled();
    plant.setLegsEnabled(false);
    const double before = plant.legLengthM(4);
    plant.setLegReference(4, plant.legEncoderLengthM(4) + 0.01, 0.0);
    plant.advanceTo(0.5);
    EXPECT_EQ(plant.legLengthM(4), before);
    plant.setLegsEnabled(true);  // takes the current length as its reference
    plant.advanceTo(1.0);
    EXPECT_EQ(plant.legLengthM(4), before);
}

}  // namespace
}  // namespace m3::sim
