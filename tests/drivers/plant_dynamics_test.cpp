// The plant's honest dynamics: the cables' string modes (free vibration at the string
// frequency, energy with damping off), the compliant towers (static deflection F / k, rest),
// the Kaimal gusts (sigma, the -5/3 slope, the frozen-turbulence delay) and the wind on the
// cables against the wind on the cabin alone.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "drivers/sim/SimSettingsLoader.hpp"
#include "drivers/sim/plant/GustSpectrum.hpp"
#include "tests/drivers/plant_test_support.hpp"

namespace m3::sim {
namespace {

using test::conservativeSettings;
using test::fiftyMetreConfig;
using test::plannedStart;

Plant settled(const PlantSettings& settings, std::uint64_t seed) {
    static const Config config = fiftyMetreConfig();
    static const test::PlannedStart start = plannedStart(config);
    Plant plant(PlantParameters::draw(config, settings, seed));
    const PlantSettleResult r = plant.settle(start.lengthsM, start.homeLegsM, start.cabinPose);
    EXPECT_TRUE(r.ok) << r.reason;
    return plant;
}

/// Frequency of a signal from its upward zero crossings about its mean.
double zeroCrossingFrequencyHz(const std::vector<double>& x, double dtS) {
    double mean = 0.0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    int first = -1, last = -1, count = 0;
    for (std::size_t k = 1; k < x.size(); ++k) {
        if (x[k - 1] - mean < 0.0 && x[k] - mean >= 0.0) {
            if (first < 0) first = static_cast<int>(k);
            last = static_cast<int>(k);
            ++count;
        }
    }
    return (count - 1) / ((last - first) * dtS);
}

/// Welch estimate of the one-sided spectral density: Hann-windowed segments, half overlap.
std::vector<double> welch(const std::vector<double>& x, double dtS, int segment) {
    Eigen::FFT<double> fft;
    std::vector<double> window(segment), psd(segment / 2 + 1, 0.0);
    double windowPower = 0.0;
    for (int k = 0; k < segment; ++k) {
        window[k] = 0.5 - 0.5 * std::cos(2.0 * kPi * k / segment);
        windowPower += window[k] * window[k];
    }
    std::vector<double> piece(segment);
    std::vector<std::complex<double>> spectrum;
    int count = 0;
    for (std::size_t start = 0; start + segment <= x.size(); start += segment / 2) {
        double mean = 0.0;
        for (int k = 0; k < segment; ++k) mean += x[start + k];
        mean /= segment;
        for (int k = 0; k < segment; ++k) piece[k] = (x[start + k] - mean) * window[k];
        fft.fwd(spectrum, piece);
        for (int k = 0; k <= segment / 2; ++k) psd[k] += std::norm(spectrum[k]);
        ++count;
    }
    for (int k = 0; k <= segment / 2; ++k)
        psd[k] *= (k == 0 || k == segment / 2 ? 1.0 : 2.0) * dtS / (windowPower * count);
    return psd;
}

/// Least-squares slope of log S against log f over [loHz, hiHz].
double logSlope(const std::vector<double>& f, const std::vector<double>& s, double loHz,
                double hiHz) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        if (f[k] < loHz || f[k] > hiHz) continue;
        const double lx = std::log(f[k]), ly = std::log(s[k]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
        ++n;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

/// Horizontal RMS about a running mean of `windowS` (a high-pass near 1 / windowS).
double vibrationRms(const std::vector<Vec3>& x, double dtS, double windowS) {
    const int half = static_cast<int>(0.5 * windowS / dtS);
    double sum = 0.0;
    int n = 0;
    for (int k = half; k + half < static_cast<int>(x.size()); k += 5) {
        Vec3 mean = Vec3::Zero();
        for (int j = k - half; j <= k + half; j += 5) mean += x[j];
        mean /= static_cast<double>(2 * (half / 5) + 1);
        sum += (x[k] - mean).head<2>().squaredNorm();
        ++n;
    }
    return std::sqrt(sum / n);
}

PlantSettings withModes(PlantSettings s, int modes) {
    s.cables.modes = modes;
    s.cables.structuralDampingRatio = 0.0;
    s.cables.dragCoefficient = 0.0;
    return s;
}

TEST(CableModes, FreeVibrationRingsAtTheStringFrequency) {
    // Out of plane, cable 0, first and second mode, cabin and towers free to move with it.
    for (int mode = 0; mode < 2; ++mode) {
        Plant plant = settled(withModes(conservativeSettings(), 2), 0);
        plant.setCableModeAmplitude(0, mode, 1, 0.005);
        const double expectedHz = plant.cableModes().frequencyHz(0, mode);
        // f_m = (m / 2L) sqrt(T / mu) from the cable's own state, by hand.
        const double chordM =
            (plant.cables().towerTopM(0) - plant.cables().sample(0).anchorGlobalM).norm();
        const double tensionN = 0.5 * (plant.cables().solution(0).tensionTopN() +
                                       plant.cables().solution(0).tensionBottomN());
        const double byHandHz = (mode + 1) / (2.0 * chordM) *
                                std::sqrt(tensionN / plant.cableModes().massPerLengthKgPerM(0));
        EXPECT_NEAR(expectedHz, byHandHz, 1e-9 * byHandHz);
        std::vector<double> q;
        while (plant.timeS() < 20.0) {
            plant.step(plant.stepS());
            q.push_back(plant.cableModes().amplitudeM(0, mode, 1));
        }
        const double measuredHz = zeroCrossingFrequencyHz(q, plant.stepS());
        std::printf("  mode %d: string %.4f Hz, rings at %.4f Hz (T %.0f N, L %.2f m)\n", mode + 1,
                    byHandHz, measuredHz, tensionN, chordM);
        // The cabin's reaction (157 kg against a 1.8 kg modal mass) shifts it by well under 0.1 %
        // (measured 0.02 %); Verlet's own error is (omega h)^2 / 24 = 5e-6.
        EXPECT_NEAR(measuredHz, byHandHz, 5e-4 * byHandHz);
    }
}

TEST(CableModes, EnergyStaysBoundedWithDampingOff) {
    PlantSettings settings = withModes(conservativeSettings(), 2);
    settings.towers.naturalFrequencyHz = 3.0;
    settings.towers.modalMassKg = 600.0;
    settings.towers.dampingRatio = 0.0;
    Plant plant = settled(settings, 4);
    const double restJ = plant.energy().totalJ();
    plant.setCabinState(plant.cabinPositionM() + Vec3(0.001, -0.0005, 0.001), plant.cabinRotation(),
                        Vec3(0.0, 0.0, 0.002), Vec3::Zero());
    plant.setCableModeAmplitude(1, 0, 0, 0.01);
    plant.setCableModeAmplitude(2, 1, 1, 0.005);
    plant.setTowerOffset(3, plant.towers().offsetsM()[3] + Vec3(0.002, 0.001, 0.0));
    const double startJ = plant.energy().totalJ();
    const double vibrationJ = startJ - restJ;
    ASSERT_GT(vibrationJ, 0.1);
    double worst = 0.0, firstMean = 0.0, lastMean = 0.0, modesMax = 0.0;
    int firstCount = 0, lastCount = 0;
    while (plant.timeS() < 30.0) {
        plant.step(plant.stepS());
        const PlantEnergy e = plant.energy();
        const double d = e.totalJ() - startJ;
        worst = std::max(worst, std::abs(d));
        modesMax = std::max(modesMax, e.cableModesJ);
        if (plant.timeS() <= 3.0) {
            firstMean += d;
            ++firstCount;
        } else if (plant.timeS() > 27.0) {
            lastMean += d;
            ++lastCount;
        }
    }
    const double drift = (lastMean / lastCount - firstMean / firstCount) / vibrationJ;
    std::printf("  vibration %.4f J, modes up to %.4f J: worst deviation %.3e of it, drift %.3e\n",
                vibrationJ, modesMax, worst / vibrationJ, drift);
    // The energy flows between cabin, modes and towers and comes back: measured worst 4.6e-4
    // of the vibration's energy (Verlet's (omega h)^2 / 4 wobble, the chord directions turning
    // under the modes), drift 1.1e-5.
    EXPECT_GT(modesMax, 0.01);
    EXPECT_LT(worst / vibrationJ, 1e-3);
    EXPECT_LT(std::abs(drift), 1e-4);
}

TEST(TowerCompliance, TowerTopsDeflectStaticallyByForceOverStiffness) {
    PlantSettings settings = conservativeSettings();
    settings.towers.naturalFrequencyHz = 3.0;
    settings.towers.modalMassKg = 600.0;
    Plant rigid = settled(conservativeSettings(), 3);
    Plant plant = settled(settings, 3);
    const double k = 600.0 * std::pow(2.0 * kPi * 3.0, 2.0);
    EXPECT_NEAR(plant.towers().stiffnessNPerM(), k, 1e-9 * k);
    for (int i = 0; i < kCableCount; ++i) {
        const Vec3 f = plant.cables().sample(i).forceOnTowerN;
        const Vec3 fh(f.x(), f.y(), 0.0);
        const Vec3 x = plant.towers().offsetsM()[i];
        // About 1 kN of horizontal pull: about 5 mm towards the cabin.
        EXPECT_GT(x.norm(), 1e-3);
        EXPECT_LT((x - fh / k).norm(), 1e-9);
        // Towards the cabin: against the horizontal direction from the cabin to the tower.
        const Vec3 out = plant.cables().towerTopM(i) - plant.cabinPositionM();
        EXPECT_LT(x.dot(Vec3(out.x(), out.y(), 0.0)), 0.0);
    }
    // The towers lean in, the cables pay out less: the cabin sits elsewhere than on rigid towers.
    EXPECT_GT((plant.cabinPositionM() - rigid.cabinPositionM()).norm(), 1e-4);
}

TEST(PlantDynamics, SettlesAtRestWithAllNewDegreesOfFreedom) {
    PlantSettings settings;
    settings.cables.modes = 2;
    settings.towers.naturalFrequencyHz = 3.0;
    settings.towers.modalMassKg = 600.0;
    settings.wind.gustSpectrum = 1;
    settings.wind.meanSpeedMPerS = 6.0;
    settings.wind.turbulenceIntensity = 0.0;  // steady: rest is defined
    settings.wind.towardsAzimuthDeg = 20.0;
    Plant plant = settled(settings, 5);
    const Vec3 p0 = plant.cabinPositionM();
    const Vec3 t0 = plant.towers().offsetsM()[1];
    const double q0 = plant.cableModes().amplitudeM(1, 0, 1);
    EXPECT_GT(std::abs(q0), 1e-5);  // the wind deflects the cable
    double cabinMoved = 0.0, towerMoved = 0.0, modeMoved = 0.0;
    while (plant.timeS() < 5.0) {
        plant.step(plant.stepS());
        cabinMoved = std::max(cabinMoved, (plant.cabinPositionM() - p0).norm());
        towerMoved = std::max(towerMoved, (plant.towers().offsetsM()[1] - t0).norm());
        modeMoved = std::max(modeMoved, std::abs(plant.cableModes().amplitudeM(1, 0, 1) - q0));
    }
    std::printf(
        "  at rest in 6 m/s: cable 1 deflected %.3f mm; over 5 s cabin %.2e m, tower %.2e m, "
        "mode %.2e m\n",
        1e3 * q0, cabinMoved, towerMoved, modeMoved);
    // Measured: cabin 6e-10 m, tower 3e-10 m, mode 1.6e-9 m (the settle's residual).
    EXPECT_LT(cabinMoved, 1e-8);
    EXPECT_LT(towerMoved, 1e-8);
    EXPECT_LT(modeMoved, 1e-8);
}

TEST(PlantDynamics, ShippedConfigurationsSettleAtRest) {
    // Both machines with their plant sections as shipped (modes, towers, Kaimal gusts, wind).
    for (const char* name : {"fast50m.yaml", "fast-full.yaml"}) {
        const std::string path = std::string(M3_SOURCE_DIR) + "/resources/config/" + name;
        const Config config = loadConfig(path);
        PlantSettings settings = loadSimSettings(path).plant;
        settings.wind.turbulenceIntensity = 0.0;  // steady: rest is defined
        const test::PlannedStart start = plannedStart(config);
        Plant plant(PlantParameters::draw(config, settings, 1));
        const PlantSettleResult r = plant.settle(start.lengthsM, start.homeLegsM, start.cabinPose);
        ASSERT_TRUE(r.ok) << name << ": " << r.reason;
        double leanM = 0.0;
        for (const Vec3& x : plant.towers().offsetsM()) leanM = std::max(leanM, x.norm());
        const Vec3 p0 = plant.cabinPositionM();
        plant.advanceTo(5.0);
        const double movedM = (plant.cabinPositionM() - p0).norm();
        std::printf(
            "  %s: %d tower passes, residual %.2e N, towers lean up to %.1f mm, cable 1's "
            "mode %.2f Hz; cabin moved %.2e m in 5 s\n",
            name, r.towerPasses, r.towerResidualN, 1e3 * leanM,
            plant.cableModes().frequencyHz(1, 0), movedM);
        EXPECT_LT(r.towerResidualN, 1e-3);  // measured 1e-5 N (50 m) and 3e-5 N (full scale)
        EXPECT_GT(leanM, 1e-3);
        // Measured 6e-10 m (50 m) and 8e-11 m (full scale).
        EXPECT_LT(movedM, 1e-8);
    }
}

TEST(GustSpectrum, FitFollowsKaimal) {
    const GustSpectrumFit& fit = kaimalFit();
    double sum = 0.0;
    for (double v : fit.varianceFraction) {
        EXPECT_GE(v, 0.0);
        sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_LT(fit.maxRelativeError, 0.06);  // measured 5.3 %
    // Integral time scale of the sum: S(0) / (4 sigma^2) = sum v_k tau_k T, Kaimal's T.
    EXPECT_NEAR(fittedGustSpectrum(0.0, 1.0, 17.0) / 4.0, 17.0, 0.06 * 17.0);
}

TEST(GustSpectrum, SeriesHasSigmaAndTheMinusFiveThirdsSlope) {
    WindSettings settings;
    settings.meanSpeedMPerS = 5.0;
    settings.turbulenceIntensity = 0.15;
    settings.integralLengthScaleM = 85.0;  // T_u = 17 s
    settings.gustSpectrum = 1;
    WindModel wind(settings, 1.0, 99);
    const double dt = 0.02;
    const int n = 1 << 21;  // 42000 s, 2470 T_u
    std::vector<double> u(n);
    for (int k = 0; k < n; ++k) {
        wind.step(dt);
        u[k] = wind.velocityMPerS().x() - 5.0;
    }
    double var = 0.0;
    for (double v : u) var += v * v;
    const double sigma = std::sqrt(var / n);
    const int segment = 4096;
    const std::vector<double> psd = welch(u, dt, segment);
    std::vector<double> f(psd.size()), kaimal(psd.size());
    for (std::size_t k = 0; k < psd.size(); ++k) {
        f[k] = static_cast<double>(k) / (segment * dt);
        kaimal[k] = kaimalSpectrum(f[k], 0.75, 17.0);
    }
    const double slope = logSlope(f, psd, 0.2, 5.0);
    const double kaimalSlope = logSlope(f, kaimal, 0.2, 5.0);  // -1.63: not yet fully -5/3
    std::printf("  sigma %.4f m/s (0.75); slope 0.2-5 Hz %.3f (Kaimal there %.3f, -5/3 inertial)\n",
                sigma, slope, kaimalSlope);
    EXPECT_NEAR(sigma, 0.75, 0.03 * 0.75);  // the sample sigma over 2470 T: ~2 %
    EXPECT_NEAR(slope, kaimalSlope, 0.04);
    EXPECT_NEAR(slope, -5.0 / 3.0, 0.08);
    // Level against Kaimal at a few frequencies (the Welch bins averaged over 20 % bands).
    for (double fc : {0.05, 0.3, 2.0}) {
        double measured = 0.0, expected = 0.0;
        for (std::size_t k = 1; k < f.size(); ++k) {
            if (std::abs(f[k] - fc) > 0.1 * fc) continue;
            measured += psd[k];
            expected += kaimal[k];
        }
        EXPECT_NEAR(measured / expected, 1.0, 0.1) << fc << " Hz";
    }
}

TEST(WindModel, FrozenTurbulenceDelaysTheGustByTheAlongWindDistance) {
    WindSettings settings;
    settings.meanSpeedMPerS = 5.0;
    settings.towardsAzimuthDeg = 30.0;
    settings.turbulenceIntensity = 0.15;
    settings.gustSpectrum = 1;
    const double dt = 0.01;
    WindModel wind(settings, 1.0, 3, 50.0, dt);
    const Vec3 along(std::cos(degToRad(30.0)), std::sin(degToRad(30.0)), 0.0);
    const Vec3 across(-along.y(), along.x(), 0.0);
    const Vec3 a = -20.0 * along + 7.0 * across + Vec3(0, 0, 10.0);
    const Vec3 b = a + 30.0 * along + 12.0 * across;  // 30 m downwind: 6 s = 600 steps later
    EXPECT_NEAR(wind.delayS(b) - wind.delayS(a), 6.0, 1e-9);
    std::vector<Vec3> atA, atB;
    for (int k = 0; k < 3000; ++k) {
        wind.step(dt);
        atA.push_back(wind.velocityAtMPerS(a));
        atB.push_back(wind.velocityAtMPerS(b));
    }
    double worst = 0.0, differs = 0.0;
    for (int k = 600; k < 3000; ++k) {
        worst = std::max(worst, (atB[k] - atA[k - 600]).norm());
        differs = std::max(differs, (atB[k] - atA[k]).norm());
    }
    EXPECT_LT(worst, 1e-6);   // the same gust, 6 s later (interpolation at whole samples)
    EXPECT_GT(differs, 0.1);  // and not the same gust at the same time
}

/// Cabin position at 10 ms over `seconds` of hold in a gusty wind.
std::vector<Vec3> holdInWind(double cableDrag, double speedMPerS, double seconds) {
    PlantSettings settings;
    settings.cables.modes = 1;
    settings.cables.dragCoefficient = cableDrag;
    settings.wind.gustSpectrum = 1;
    settings.wind.meanSpeedMPerS = speedMPerS;
    settings.wind.towardsAzimuthDeg = 15.0;
    Plant plant = settled(settings, 8);
    std::vector<Vec3> x;
    while (plant.timeS() < seconds) {
        plant.advanceTo(plant.timeS() + 0.01);
        x.push_back(plant.cabinPositionM());
    }
    return x;
}

TEST(PlantDynamics, WindOnTheCablesRaisesTheCabinsVibration) {
    // Same machine, same gusts, 8 m/s: drag on the cabin only against drag on cabin and cables
    // (six 25 m strands of 10 mm present 1.6 m^2 against the cabin's 0.79 m^2; at rest the four
    // cables across the wind add 17 N on the cabin to its own 31 N, the rest goes to the towers).
    // Horizontal: the cables' drag is mostly horizontal (the vertical 3.5 Hz mode, rung by the
    // vertical gusts on the cabin, dominates the vertical either way).
    const std::vector<Vec3> cabinOnly = holdInWind(0.0, 8.0, 120.0);
    const std::vector<Vec3> withCables = holdInWind(1.2, 8.0, 120.0);
    const double rmsCabin = vibrationRms(cabinOnly, 0.01, 20.0);
    const double rmsBoth = vibrationRms(withCables, 0.01, 20.0);
    std::printf(
        "  8 m/s: horizontal cabin vibration (RMS about a 20 s mean) %.2f um cabin-only wind, %.2f "
        "um "
        "with the cables'\n",
        1e6 * rmsCabin, 1e6 * rmsBoth);
    EXPECT_GT(rmsBoth, 1.15 * rmsCabin);  // measured 1.22 (16.7 um against 20.3 um)
}

}  // namespace
}  // namespace m3::sim
