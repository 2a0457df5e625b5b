// Device unit conversions (core/devices/DeviceUnits): values derived by hand from DESIGN §1's
// hardware (2500 pulses/rev, reducer 1:60, 0.4 m drum; 8192 counts per 5 mm), round trips,
// the rounding rule, and no length lost over a million small commands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "core/devices/DeviceUnits.hpp"

namespace m3::devices {
namespace {

// By hand: pulses per metre = 2500 * 60 / (pi * 0.4) = 375000 / pi = 119 366.207 318 921 5.
constexpr double kPulsesPerMetre = 375000.0 / kPi;

TEST(CableUnits, PulsesPerMetreFromDrumReducerAndEncoder) {
    const CableUnits units{WinchConfig{}};
    EXPECT_NEAR(units.pulsesPerMetre(), 119366.2073189215, 1e-9);
    EXPECT_DOUBLE_EQ(units.pulsesPerMetre(), kPulsesPerMetre);
    // One drum turn pays out pi * 0.4 m and takes 60 motor turns of 2500 pulses each.
    EXPECT_NEAR(units.pulsesFromMetres(kPi * 0.4), 150000.0, 1e-9);
    EXPECT_EQ(units.roundedPulses(kPi * 0.4), 150000);
    // One pulse turns the motor by 2 pi / 2500 rad.
    EXPECT_DOUBLE_EQ(units.motorRadPerPulse(), 2.0 * kPi / 2500.0);
    // A metre of cable turns the motor 1 / (pi 0.4) drum turns x 60 = 47.746 turns.
    EXPECT_NEAR(units.motorRadFromMetres(1.0), 2.0 * kPi * 60.0 / (kPi * 0.4), 1e-9);
    EXPECT_NEAR(units.metresFromMotorRad(2.0 * kPi * 60.0), kPi * 0.4, 1e-12);
}

TEST(CableUnits, SpeedAndFrequencyAtTheMotorsRatedSpeed) {
    const CableUnits units{WinchConfig{}};
    // 2000 rpm: 2000 / 60 turns/s x 2500 pulses = 83 333.3 Hz; the drum turns 2000 / 60 / 60
    // times a second and pays out pi 0.4 m each time: 0.698 132 m/s.
    const double speedMPerS = 2000.0 / 60.0 / 60.0 * kPi * 0.4;
    EXPECT_NEAR(speedMPerS, 0.6981317, 1e-7);
    EXPECT_NEAR(units.frequencyHzFromSpeed(speedMPerS), 2000.0 / 60.0 * 2500.0, 1e-9);
    EXPECT_NEAR(units.speedFromFrequencyHz(2000.0 / 60.0 * 2500.0), speedMPerS, 1e-15);
    // The direction is in the pulse count's sign, never in the frequency.
    EXPECT_EQ(units.frequencyHzFromSpeed(-speedMPerS), units.frequencyHzFromSpeed(speedMPerS));
    EXPECT_GE(units.speedFromFrequencyHz(-1000.0), 0.0);
}

TEST(CableUnits, RoundTripsWithinHalfAPulse) {
    const CableUnits units{WinchConfig{}};
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> length(-25.0, 25.0);  // 20 drum turns = 25.1 m
    for (int k = 0; k < 10000; ++k) {
        const double l = length(random);
        const std::int64_t n = units.roundedPulses(l);
        EXPECT_LE(std::abs(units.metresFromPulses(static_cast<double>(n)) - l),
                  0.5 / kPulsesPerMetre + 1e-15);
    }
    // Whole pulse counts survive the trip through metres exactly, up to the drum's 20 turns.
    for (std::int64_t n = -3000000; n <= 3000000; n += 12347) {
        EXPECT_EQ(units.roundedPulses(units.metresFromPulses(static_cast<double>(n))), n);
    }
}

TEST(CableUnits, FollowsTheConfiguredHardware) {
    WinchConfig big;  // fast-full.yaml's estimates: 2 m drum, 1:500
    big.drumDiameterM = 2.0;
    big.gearRatio = 500.0;
    const CableUnits units{big};
    EXPECT_NEAR(units.pulsesPerMetre(), 2500.0 * 500.0 / (kPi * 2.0), 1e-9);
}

TEST(LegUnits, EightThousandOneHundredNinetyTwoCountsPerFiveMillimetres) {
    StewartConfig stewart;
    stewart.legMinM = 0.4001;  // basic length 146.1 mm + stroke 254 mm (fast50m.yaml)
    stewart.legMaxM = 0.6541;
    const LegUnits units{stewart};
    EXPECT_EQ(units.countsPerMetre(), 1638400.0);  // 8192 / 0.005
    EXPECT_EQ(units.zeroLengthM(), 0.4001);
    EXPECT_EQ(units.countsFromLength(0.4001), 0);
    EXPECT_EQ(units.countsFromLength(0.4001 + 0.005), 8192);
    EXPECT_NEAR(units.lengthFromCounts(8192), 0.4051, 1e-15);
    // Full stroke 0.254 m = 416 153.6 counts, rounded to 416 154.
    EXPECT_NEAR(units.exactCountsFromLength(0.6541), 416153.6, 1e-6);
    EXPECT_EQ(units.countsFromLength(0.6541), 416154);
    // 305 mm/s = 499 712 counts/s.
    EXPECT_NEAR(units.countsPerSFromVelocity(0.305), 499712.0, 1e-6);
    EXPECT_NEAR(units.velocityFromCountsPerS(499712.0), 0.305, 1e-15);
}

TEST(LegUnits, RoundTripsAndTheRoundingRule) {
    const LegUnits units{1638400.0, 0.4001};
    for (std::int64_t c = 0; c <= 416154; c += 97) {
        EXPECT_EQ(units.countsFromLength(units.lengthFromCounts(c)), c);
    }
    // Nearest count, half away from zero (exact binary values: 2 counts per metre).
    const LegUnits coarse{2.0, 0.0};
    EXPECT_EQ(coarse.countsFromLength(1.25), 3);    // 2.5 -> 3
    EXPECT_EQ(coarse.countsFromLength(-1.25), -3);  // -2.5 -> -3
    EXPECT_EQ(coarse.countsFromLength(1.2), 2);     // 2.4 -> 2
    EXPECT_EQ(coarse.countsFromLength(1.3), 3);     // 2.6 -> 3
}

TEST(PulseQuantiser, NoLengthLostOverAMillionSmallCommands) {
    const CableUnits units{WinchConfig{}};
    PulseQuantiser quantiser(units);
    const double stepM = 10e-6;  // 1.194 pulses per command
    std::int64_t naive = 0;      // rounding each command on its own
    for (int k = 0; k < 1000000; ++k) {
        quantiser.take(stepM);
        naive += units.roundedPulses(stepM);
    }
    // 10 m in all: 1 193 662.07 pulses.
    const double wanted = 1e6 * stepM * kPulsesPerMetre;
    EXPECT_LE(std::abs(static_cast<double>(quantiser.issuedPulses()) - wanted), 0.5 + 1e-6);
    EXPECT_LE(std::abs(quantiser.remainderPulses()), 0.5);
    EXPECT_NEAR(static_cast<double>(quantiser.issuedPulses()) + quantiser.remainderPulses(), wanted,
                1e-6);
    // Without the carried remainder a million 1.19-pulse commands would issue 1 each: 1.6 m short.
    EXPECT_EQ(naive, 1000000);
    EXPECT_GT(units.metresFromPulses(wanted - static_cast<double>(naive)), 1.6);
}

TEST(PulseQuantiser, MixedSignsAndSizesStayWithinHalfAPulse) {
    const CableUnits units{WinchConfig{}};
    PulseQuantiser quantiser(units);
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> step(-30e-6, 50e-6);
    long double exactPulses = 0.0L;  // the sum of the requests, in extended precision
    double worst = 0.0;
    for (int k = 0; k < 1000000; ++k) {
        const double d = step(random);
        exactPulses +=
            static_cast<long double>(d) * static_cast<long double>(units.pulsesPerMetre());
        const std::int64_t n = quantiser.take(d);
        EXPECT_LE(std::abs(static_cast<double>(n)), 7.0);  // |d| <= 50 µm = 6 pulses
        worst =
            std::max(worst, std::abs(static_cast<double>(
                                static_cast<long double>(quantiser.issuedPulses()) - exactPulses)));
    }
    EXPECT_LE(worst, 0.5 + 1e-6);
    quantiser.reset();
    EXPECT_EQ(quantiser.issuedPulses(), 0);
    EXPECT_EQ(quantiser.remainderPulses(), 0.0);
}

}  // namespace
}  // namespace m3::devices
