// Wind: the gust model's statistics (intensity, component ratios, time scale) over long runs,
// and the drag on the cabin against 0.5 rho C_d A v^2 worked by hand, with the cabin's
// displacement under a steady wind against the linearised stiffness.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "drivers/sim/plant/PlantModes.hpp"
#include "tests/drivers/plant_test_support.hpp"

namespace m3::sim {
namespace {

struct Moments {
    double mean = 0.0, std = 0.0;
};
Moments moments(const std::vector<double>& x) {
    Moments m;
    for (double v : x) m.mean += v;
    m.mean /= static_cast<double>(x.size());
    for (double v : x) m.std += (v - m.mean) * (v - m.mean);
    m.std = std::sqrt(m.std / static_cast<double>(x.size() - 1));
    return m;
}

WindSettings gusty() {
    WindSettings w;
    w.meanSpeedMPerS = 5.0;
    w.towardsAzimuthDeg = 30.0;
    w.turbulenceIntensity = 0.15;
    w.integralLengthScaleM = 85.0;  // T_u = 17 s
    return w;
}

TEST(WindModel, TurbulenceHasTheConfiguredIntensityAndComponentRatios) {
    // 2e5 s = 11800 along-wind time scales: the sample std is good to about 1 %.
    const WindSettings settings = gusty();
    WindModel wind(settings, kPi * 0.25, 42);
    const double dt = 0.1;
    const Vec3 along(std::cos(degToRad(30.0)), std::sin(degToRad(30.0)), 0.0);
    const Vec3 across(-along.y(), along.x(), 0.0);
    std::vector<double> u, v, w;
    for (int k = 0; k < 2000000; ++k) {
        wind.step(dt);
        const Vec3 velocity = wind.velocityMPerS();
        u.push_back(velocity.dot(along));
        v.push_back(velocity.dot(across));
        w.push_back(velocity.z());
    }
    const Moments mu = moments(u), mv = moments(v), mw = moments(w);
    const double sigmaU = settings.turbulenceIntensity * settings.meanSpeedMPerS;  // 0.75 m/s
    EXPECT_NEAR(mu.mean, 5.0, 0.05);
    EXPECT_NEAR(mu.std / mu.mean, settings.turbulenceIntensity, 0.05 * 0.15);
    EXPECT_NEAR(mv.std, 0.8 * sigmaU, 0.05 * 0.8 * sigmaU);  // IEC 61400-1 Kaimal ratios
    EXPECT_NEAR(mw.std, 0.5 * sigmaU, 0.05 * 0.5 * sigmaU);
    EXPECT_NEAR(mv.mean, 0.0, 0.05);
    EXPECT_NEAR(mw.mean, 0.0, 0.02);

    // Autocorrelation of the along-wind gust at one time scale T = L / U: exp(-1).
    const int lag = static_cast<int>(std::lround(wind.timeScaleS() / dt));
    EXPECT_NEAR(wind.timeScaleS(), 85.0 / 5.0, 1e-12);
    double c0 = 0.0, c1 = 0.0;
    for (std::size_t k = 0; k + lag < u.size(); ++k) {
        c0 += (u[k] - mu.mean) * (u[k] - mu.mean);
        c1 += (u[k] - mu.mean) * (u[k + lag] - mu.mean);
    }
    EXPECT_NEAR(c1 / c0, std::exp(-1.0), 0.03);
}

TEST(WindModel, StatisticsDoNotDependOnTheStep) {
    // The exact OU update keeps the stationary variance for any step, here 5 s (0.3 T_u).
    WindModel wind(gusty(), kPi * 0.25, 7);
    std::vector<double> speeds;
    for (int k = 0; k < 200000; ++k) {
        wind.step(5.0);
        speeds.push_back(wind.velocityMPerS().norm());
    }
    const Moments m = moments(speeds);
    EXPECT_NEAR(m.std / 5.0, 0.15, 0.05 * 0.15);
}

TEST(WindModel, DragIsHalfRhoCdAVSquaredAgainstTheRelativeWind) {
    WindSettings settings;
    settings.meanSpeedMPerS = 8.0;
    settings.towardsAzimuthDeg = 90.0;
    settings.turbulenceIntensity = 0.0;
    const double area = kPi * 0.5 * 0.5;  // 1 m hemisphere seen from the side: pi r^2
    const WindModel wind(settings, area, 1);
    // By hand: 0.5 * 1.225 kg/m^3 * 1.0 * 0.7854 m^2 * (8 m/s)^2 = 30.79 N, towards +Y.
    const Vec3 drag = wind.dragForceN(Vec3::Zero());
    EXPECT_NEAR(drag.y(), 30.7876, 1e-3);
    EXPECT_NEAR(drag.x(), 0.0, 1e-12);
    EXPECT_NEAR(drag.z(), 0.0, 1e-12);
    // DESIGN §3.10: about 0.7 N at 1.2 m/s.
    settings.meanSpeedMPerS = 1.2;
    EXPECT_NEAR(WindModel(settings, area, 1).dragForceN(Vec3::Zero()).norm(), 0.69, 0.01);
    // A body moving with the wind feels nothing; against it, the relative speed counts.
    settings.meanSpeedMPerS = 8.0;
    const WindModel again(settings, area, 1);
    EXPECT_NEAR(again.dragForceN(Vec3(0.0, 8.0, 0.0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(again.dragForceN(Vec3(0.0, -2.0, 0.0)).y(), 30.7876 * 100.0 / 64.0, 1e-3);
    // A configured area overrides the cabin's.
    settings.dragAreaM2 = 2.0 * area;
    EXPECT_NEAR(WindModel(settings, area, 1).dragForceN(Vec3::Zero()).y(), 2.0 * 30.7876, 2e-3);
}

TEST(PlantWind, SteadyWindPushesTheCabinByTheLinearisedCompliance) {
    // A wind comes up at t = 0 towards azimuth 30 deg and the cabin settles in it. The drag is
    // the hand value; the displacement is K^-1 [F; lever x F] while the load is small. The
    // cables stiffen as they are loaded (a sagging cable's axial stiffness grows roughly with
    // H^3 through Irvine's lambda^2; 43 um at 8 m/s already changes the tensions by 2 %), so
    // the linear prediction is held to 0.5 % at 2 m/s and to 3 % at 8 m/s.
    const Config config = test::fiftyMetreConfig();
    const test::PlannedStart start = test::plannedStart(config);
    const struct { double speedMPerS, tolerance; } cases[] = {{2.0, 0.005}, {8.0, 0.03}};
    for (const auto& c : cases) {
        PlantSettings settings;
        settings.damping.cableChordNsPerM = 3000.0;
        Plant plant(PlantParameters::draw(config, settings, 11));
        ASSERT_TRUE(plant.settle(start.lengthsM, start.homeLegsM, start.cabinPose).ok);
        const Vec3 restPosition = plant.cabinPositionM();
        const Mat3 restRotation = plant.cabinRotation();
        const PlantModes modes = linearisePlant(plant);
        ASSERT_TRUE(modes.ok);

        WindSettings wind;
        wind.meanSpeedMPerS = c.speedMPerS;
        wind.towardsAzimuthDeg = 30.0;
        wind.turbulenceIntensity = 0.0;
        plant.setWind(wind);
        plant.advanceTo(15.0);
        const Vec3 direction(std::cos(degToRad(30.0)), std::sin(degToRad(30.0)), 0.0);
        const double handN = 0.5 * 1.225 * 1.0 * kPi * 0.25 * c.speedMPerS * c.speedMPerS;
        EXPECT_LT((plant.windForceN() - handN * direction).norm(), 1e-4 * handN);

        const Vec3 force = handN * direction;
        Vec6 load;
        load << force, (restRotation.col(2) * settings.wind.centreOfPressureHeightM).cross(force);
        const Vec6 predicted = modes.stiffness.partialPivLu().solve(load);
        const Vec6 moved = test::displacement(plant, restPosition, restRotation);
        std::printf(
            "  %.0f m/s: drag %.2f N, moved %.2f um, %.2f urad (linearised %.2f um, %.2f urad)\n",
            c.speedMPerS, plant.windForceN().norm(), 1e6 * moved.head<3>().norm(),
            1e6 * moved.tail<3>().norm(), 1e6 * predicted.head<3>().norm(),
            1e6 * predicted.tail<3>().norm());
        EXPECT_LT((moved.head<3>() - predicted.head<3>()).norm(),
                  c.tolerance * predicted.head<3>().norm());
        EXPECT_LT((moved.tail<3>() - predicted.tail<3>()).norm(),
                  c.tolerance * predicted.tail<3>().norm());

        // Settling directly in that wind finds the same place.
        PlantSettings windy = settings;
        windy.wind = wind;
        Plant second(PlantParameters::draw(config, windy, 11));
        ASSERT_TRUE(second.settle(start.lengthsM, start.homeLegsM, start.cabinPose).ok);
        EXPECT_LT((second.cabinPositionM() - plant.cabinPositionM()).norm(),
                  1e-3 * predicted.head<3>().norm());
    }
}

}  // namespace
}  // namespace m3::sim
