// The physics plant (drivers/sim/plant): statics against the core's macro forward kinematics,
// small-motion frequencies of the linearisation against free vibration, energy conservation
// and dissipation, the stiffness against the catenaries' analytic tangent stiffness, the
// platform's weight shifting the cabin, time accounting, the port, and no allocation.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <new>
#include <thread>
#include <vector>

#include "core/statics/MacroForwardKinematics.hpp"
#include "core/stewart/RotationMath.hpp"
#include "drivers/sim/plant/CatenaryEnergy.hpp"
#include "drivers/sim/plant/PlantModes.hpp"
#include "drivers/sim/plant/RealTimePacer.hpp"
#include "tests/core/AllocationCounter.hpp"
#include "tests/drivers/plant_test_support.hpp"

// Counts heap allocations so that step() can be shown not to allocate.

namespace m3::sim {
namespace {

using test::conservativeSettings;
using test::displacement;
using test::fiftyMetreConfig;
using test::plannedStart;
using test::PlannedStart;

double rotationError(const Vec6& a, const Vec6& b) {
    return rotationAngleBetween(rotationXYZ(a[3], a[4], a[5]), rotationXYZ(b[3], b[4], b[5]));
}

class PlantTest : public ::testing::Test {
  protected:
    void SetUp() override {
        config_ = fiftyMetreConfig();
        start_ = plannedStart(config_);
    }
    Plant settledPlant(const PlantSettings& settings, std::uint64_t seed,
                       const PlannedStart* start = nullptr) {
        const PlannedStart& s = start != nullptr ? *start : start_;
        Plant plant(PlantParameters::draw(config_, settings, seed));
        const PlantSettleResult result = plant.settle(s.lengthsM, s.homeLegsM, s.cabinPose);
        EXPECT_TRUE(result.ok) << result.reason;
        return plant;
    }
    Config config_;
    PlannedStart start_;
};

// --- statics -----------------------------------------------------------------------------

TEST_F(PlantTest, SettleIsTheNominalMacroForwardKinematicsPoseWhenThePlantIsNominal) {
    const MacroFkResult expected =
        MacroForwardKinematics(config_).solve(start_.lengthsM, start_.cabinPose);
    ASSERT_EQ(expected.status, StaticsStatus::Ok);
    Plant plant = settledPlant(PlantSettings{}, 0);
    const Vec6 pose = plant.cabinPoseVector();
    EXPECT_LT((pose.head<3>() - expected.cabinPose.head<3>()).norm(), 1e-7);
    EXPECT_LT(rotationError(pose, expected.cabinPose), 1e-7);
    // At rest the tensions are those of the nominal statics at that pose.
    for (int i = 0; i < kCableCount; ++i)
        EXPECT_NEAR(plant.cableTensionCabinN(i), expected.cables[i].tensionCabinN,
                    1e-6 * expected.cables[i].tensionCabinN);
}

TEST_F(PlantTest, ComesBackToTheMacroFkPoseAfterAKnockAndStaysThere) {
    const MacroFkResult expected =
        MacroForwardKinematics(config_).solve(start_.lengthsM, start_.cabinPose);
    PlantSettings settings;
    settings.damping.cableChordNsPerM = 3000.0;  // ~20 % of critical: settles in seconds
    settings.damping.angularNmsPerRad = 20.0;
    Plant plant = settledPlant(settings, 0);
    // Knock it: 5 mm sideways, 3 mm down, 2 mrad about a skew axis, and moving.
    plant.setCabinState(
        plant.cabinPositionM() + Vec3(0.005, 0.0, -0.003),
        Eigen::AngleAxisd(0.002, Vec3(1, 1, 1).normalized()) * plant.cabinRotation(),
        Vec3(0.0, 0.01, 0.0), Vec3(0.0, 0.0, 0.005));
    plant.advanceTo(15.0);
    const Vec6 settledPose = plant.cabinPoseVector();
    EXPECT_LT((settledPose.head<3>() - expected.cabinPose.head<3>()).norm(), 1e-4);
    EXPECT_LT(rotationError(settledPose, expected.cabinPose), 1e-4);
    // And it stays: ten more seconds move it by less than a micrometre.
    plant.advanceTo(25.0);
    const Vec6 later = plant.cabinPoseVector();
    EXPECT_LT((later.head<3>() - settledPose.head<3>()).norm(), 1e-6);
    EXPECT_LT((later.head<3>() - expected.cabinPose.head<3>()).norm(), 1e-4);
}

TEST_F(PlantTest, HoldsStillWithoutDriftOnAPerturbedMachine) {
    // A machine with errors (seed 5) settles where its own physics puts it and stays there.
    Plant plant = settledPlant(PlantSettings{}, 5);
    const Vec6 rest = plant.cabinPoseVector();
    plant.advanceTo(60.0);
    const Vec6 later = plant.cabinPoseVector();
    EXPECT_LT((later.head<3>() - rest.head<3>()).norm(), 1e-8);
    EXPECT_LT(rotationError(later, rest), 1e-8);
    // The errors do move it: by centimetres from the planned pose (DESIGN §3.10).
    const double offsetM = (rest.head<3>() - start_.cabinPose.head<3>()).norm();
    EXPECT_GT(offsetM, 0.003);
    EXPECT_LT(offsetM, 0.2);
}

TEST_F(PlantTest, TranslationalStiffnessIsTheSumOfTheCatenaryTangentStiffnesses) {
    // Independent of the plant's finite differences: each cable's stiffness at its anchor from
    // the core's analytic endpoint derivatives. With C = d(span, rise)/d(H, V) at fixed L0 and
    // the anchor moving by dp: d(span) = -u.dp, d(rise) = -dp_z, and the pull H u + Vb e_z
    // turns with u (dH u + H du, du = -(I - u u^T) dp_h / l), so
    //   k = -df/dp = [u e_z] C^-1 [u e_z]^T + (H / l) (I_h - u u^T).
    Plant plant = settledPlant(PlantSettings{}, 3);
    Mat3 expected = Mat3::Zero();
    for (int i = 0; i < kCableCount; ++i) {
        const CatenarySolution& s = plant.cables().solution(i);
        const CatenaryEndpoint e = catenaryEndpoint(plant.cables().cable(i), s.horizontalN,
                                                    s.verticalTopN, s.unstretchedLengthM);
        Eigen::Matrix2d c;
        c << e.dSpan_dH, e.dSpan_dV, e.dRise_dH, e.dRise_dV;
        const Vec3 toTop = plant.cables().towerTopM(i) - plant.cables().sample(i).anchorGlobalM;
        const Vec3 u = Vec3(toTop.x(), toTop.y(), 0.0).normalized();
        Eigen::Matrix<double, 3, 2> basis;
        basis << u, Vec3::UnitZ();
        Mat3 lateral = Mat3::Zero();
        lateral.topLeftCorner<2, 2>() =
            Eigen::Matrix2d::Identity() - u.head<2>() * u.head<2>().transpose();
        expected += basis * c.inverse() * basis.transpose() +
                    (s.horizontalN / plant.cables().sample(i).spanM) * lateral;
    }
    const PlantModes modes = linearisePlant(plant);
    ASSERT_TRUE(modes.ok);
    const Mat3 measured = modes.stiffness.topLeftCorner<3, 3>();
    EXPECT_LT((measured - expected).norm(), 1e-5 * expected.norm()) << "plant\n"
                                                                    << measured << "\nanalytic\n"
                                                                    << expected;
    EXPECT_LT(modes.asymmetry, 1e-6);  // at rest K is a Hessian
}

TEST_F(PlantTest, ThePlatformsWeightMovesTheCabinAsTheStaticsSay) {
    // Legs move the feed platform 30 mm along the base frame's x. The cabin then hangs as the
    // nominal statics say for a centre of gravity moved by m_moving * 30 mm / m_total, where
    // the moving mass is the feed platform plus the upper half of each leg (config values).
    PlantSettings settings;
    settings.damping.cableChordNsPerM = 3000.0;
    Plant plant = settledPlant(settings, 0);
    const StewartGeometry& geometry = plant.stewartGeometry();
    Vec6 shifted = geometry.homePose;
    shifted[0] += 0.030;
    const Vec6 legs = inverseKinematics(geometry, shifted);
    for (int i = 0; i < kLegCount; ++i) plant.setLegReference(i, legs[i], 0.0);
    plant.advanceTo(15.0);
    EXPECT_LT((plant.platformPose() - shifted).norm(), 1e-9);

    CableRobotModel model = CableRobotModel::fromConfig(config_);
    const double movingKg = config_.stewart.movingMassKg + 3.0 * config_.stewart.legMassKg;
    model.cogM += Vec3(0.030 * movingKg / config_.suspendedMassKg(), 0.0, 0.0);
    const MacroFkResult expected =
        MacroForwardKinematics(model).solve(start_.lengthsM, start_.cabinPose);
    ASSERT_EQ(expected.status, StaticsStatus::Ok);
    const Vec6 pose = plant.cabinPoseVector();
    const double movedM = (pose.head<3>() - start_.cabinPose.head<3>()).norm();
    const double tiltedRad = rotationError(pose, start_.cabinPose);
    std::printf("  platform +30 mm: cabin moved %.3f mm, turned %.4f mrad\n", 1e3 * movedM,
                1e3 * tiltedRad);
    EXPECT_LT((pose.head<3>() - expected.cabinPose.head<3>()).norm(), 0.01 * movedM);
    EXPECT_LT(rotationError(pose, expected.cabinPose), 0.01 * tiltedRad);
    // And it did move (the check is not vacuous).
    EXPECT_GT(movedM, 1e-5);
    EXPECT_GT(tiltedRad, 1e-4);
}

// --- dynamics ----------------------------------------------------------------------------

/// Period of a signal from its zero crossings (linear interpolation), over whole half-periods.
double periodFromZeroCrossings(const std::vector<double>& t, const std::vector<double>& x) {
    std::vector<double> crossings;
    for (std::size_t k = 1; k < x.size(); ++k)
        if ((x[k - 1] < 0.0) != (x[k] < 0.0))
            crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * x[k - 1] / (x[k - 1] - x[k]));
    if (crossings.size() < 3) return 0.0;
    return 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

void expectFrequenciesMatchFreeVibration(Plant& plant) {
    const PlantModes modes = linearisePlant(plant);
    ASSERT_TRUE(modes.ok);
    const Vec3 restPosition = plant.cabinPositionM();
    const Mat3 restRotation = plant.cabinRotation();
    for (int k = 0; k < 6; ++k) {
        // Excite mode k alone (20 um at the anchors' radius), release from rest.
        const Vec6 shape = modes.shapes.col(k);
        const double scale = 2e-5 / std::max(shape.head<3>().norm(), 0.5 * shape.tail<3>().norm());
        plant.setCabinState(restPosition + scale * shape.head<3>(),
                            stewart_detail::expRotation(scale * shape.tail<3>()) * restRotation,
                            Vec3::Zero(), Vec3::Zero());
        const double expectedPeriodS = 1.0 / modes.frequenciesHz[k];
        const double t0 = plant.timeS();
        std::vector<double> t, q;
        while (plant.timeS() < t0 + 8.0 * expectedPeriodS) {
            plant.step(plant.stepS());
            t.push_back(plant.timeS());
            q.push_back(shape.dot(modes.mass * displacement(plant, restPosition, restRotation)));
        }
        const double periodS = periodFromZeroCrossings(t, q);
        EXPECT_NEAR(periodS, expectedPeriodS, 0.05 * expectedPeriodS)
            << "mode " << k << " at " << modes.frequenciesHz[k] << " Hz";
        // Report how close (the requirement is 5 %; expect far better).
        std::printf("  mode %d: linearised %.4f Hz, free vibration %.4f Hz (%+.3f %%)\n", k,
                    modes.frequenciesHz[k], 1.0 / periodS,
                    100.0 * (expectedPeriodS / periodS - 1.0));
    }
}

TEST_F(PlantTest, NaturalFrequenciesOfTheLinearisationAreThoseOfAFreeVibrationAtZenith) {
    Plant plant = settledPlant(conservativeSettings(), 0);
    expectFrequenciesMatchFreeVibration(plant);
}

TEST_F(PlantTest, NaturalFrequenciesOfTheLinearisationAreThoseOfAFreeVibrationTilted) {
    // The most asymmetric pose: zenith 40 deg, on a perturbed machine.
    const PlannedStart tilted = plannedStart(config_, 40.0, 60.0);
    Plant plant = settledPlant(conservativeSettings(), 2, &tilted);
    expectFrequenciesMatchFreeVibration(plant);
}

TEST_F(PlantTest, EnergyIsConservedWithoutDampingOrWind) {
    Plant plant = settledPlant(conservativeSettings(), 4);
    const double restEnergy = plant.energy().totalJ();
    plant.setCabinState(
        plant.cabinPositionM() + Vec3(0.001, -0.0005, 0.001),
        Eigen::AngleAxisd(0.001, Vec3(0.3, 1.0, 0.5).normalized()) * plant.cabinRotation(),
        Vec3(0.0, 0.0, 0.002), Vec3::Zero());
    const double startEnergy = plant.energy().totalJ();
    const double vibrationJ = startEnergy - restEnergy;
    ASSERT_GT(vibrationJ, 0.05);  // a fraction of a joule against ~26 kJ in total
    double worst = 0.0, firstMean = 0.0, lastMean = 0.0;
    int firstCount = 0, lastCount = 0;
    while (plant.timeS() < 20.0) {
        plant.step(plant.stepS());
        const double e = plant.energy().totalJ() - startEnergy;
        worst = std::max(worst, std::abs(e));
        if (plant.timeS() <= 2.0) {
            firstMean += e;
            ++firstCount;
        } else if (plant.timeS() > 18.0) {
            lastMean += e;
            ++lastCount;
        }
    }
    const double drift = (lastMean / lastCount - firstMean / firstCount) / vibrationJ;
    // Velocity Verlet on a harmonic mode: the energy wobbles by (omega h)^2 / 4 of the mode's
    // energy and does not drift. Bound by the stiffest mode.
    const PlantModes modes = linearisePlant(plant);
    const double omegaH = 2.0 * kPi * modes.frequenciesHz.maxCoeff() * plant.stepS();
    const double bound = 1.2 * omegaH * omegaH / 4.0;
    std::printf(
        "  vibration energy %.4f J: worst deviation %.3e of it (bound %.3e), drift over "
        "16 s %.3e\n",
        vibrationJ, worst / vibrationJ, bound, drift);
    EXPECT_LT(worst / vibrationJ, bound);
    EXPECT_LT(std::abs(drift), 1e-4);
}

TEST_F(PlantTest, WhatTheEnergyLosesIsTheWorkOfTheDampers) {
    PlantSettings settings = conservativeSettings();
    settings.damping.cableChordNsPerM = 150.0;
    settings.damping.angularNmsPerRad = 2.0;
    Plant plant = settledPlant(settings, 4);
    plant.setCabinState(plant.cabinPositionM() + Vec3(0.001, 0.001, 0.001), plant.cabinRotation(),
                        Vec3::Zero(), Vec3(0.0, 0.001, 0.0));
    const double startEnergy = plant.energy().totalJ();
    double dissipatedJ = 0.0;
    while (plant.timeS() < 10.0) {
        plant.step(plant.stepS());
        double power =
            settings.damping.angularNmsPerRad * plant.cabinAngularVelocityRadPerS().squaredNorm();
        for (int i = 0; i < kCableCount; ++i)
            power += settings.damping.cableChordNsPerM *
                     std::pow(plant.cables().sample(i).chordRateMPerS, 2);
        dissipatedJ += power * plant.stepS();
    }
    const double lostJ = startEnergy - plant.energy().totalJ();
    ASSERT_GT(lostJ, 0.1);
    EXPECT_NEAR(lostJ, dissipatedJ, 0.02 * lostJ);
}

TEST_F(PlantTest, AFreeVibrationDecaysAsTheModalDampingRatioSays) {
    // The slowest mode at zenith (well separated from the others), excited alone: the
    // logarithmic decrement of its modal coordinate gives zeta = ln(a_k / a_k+1) / (2 pi)
    // (for small zeta), against phi^T C phi / (2 omega) of the dashpots.
    PlantSettings settings = conservativeSettings();
    settings.damping = DampingSettings{};
    Plant plant = settledPlant(settings, 0);
    const PlantModes modes = linearisePlant(plant);
    ASSERT_TRUE(modes.ok);
    const Vec3 restPosition = plant.cabinPositionM();
    const Mat3 restRotation = plant.cabinRotation();
    const Vec6 shape = modes.shapes.col(0);
    const double scale = 2e-5 / std::max(shape.head<3>().norm(), 0.5 * shape.tail<3>().norm());
    plant.setCabinState(restPosition + scale * shape.head<3>(),
                        stewart_detail::expRotation(scale * shape.tail<3>()) * restRotation,
                        Vec3::Zero(), Vec3::Zero());
    std::vector<double> q;
    while (plant.timeS() < 3.0) {
        plant.step(plant.stepS());
        q.push_back(shape.dot(modes.mass * displacement(plant, restPosition, restRotation)));
    }
    std::vector<double> peaks;
    for (std::size_t k = 1; k + 1 < q.size(); ++k)
        if (q[k] > q[k - 1] && q[k] >= q[k + 1] && q[k] > 0.0) peaks.push_back(q[k]);
    ASSERT_GE(peaks.size(), 6u);
    const double cycles = static_cast<double>(peaks.size() - 1);
    const double zeta = std::log(peaks.front() / peaks.back()) / (2.0 * kPi * cycles);
    std::printf("  slowest mode %.3f Hz: damping ratio %.4f (modal %.4f)\n", modes.frequenciesHz[0],
                zeta, modes.dampingRatios[0]);
    EXPECT_GT(modes.dampingRatios[0], 0.003);  // the default dashpots: about 1 % of critical
    EXPECT_NEAR(zeta, modes.dampingRatios[0], 0.1 * modes.dampingRatios[0]);
}

TEST_F(PlantTest, SubstepsConvergeToTheSameMotion) {
    // The same knock integrated with 1 and with 8 substeps per plant step: the difference is
    // Verlet's phase error, (omega h)^2 / 24 per radian, well below a percent over 0.5 s.
    std::vector<Vec3> paths[2];
    const int substeps[2] = {1, 8};
    for (int run = 0; run < 2; ++run) {
        PlantSettings settings;
        settings.timing.substeps = substeps[run];
        Plant plant = settledPlant(settings, 6);
        const Vec3 rest = plant.cabinPositionM();
        plant.setCabinState(rest + Vec3(0.001, 0.0, 0.001), plant.cabinRotation(), Vec3::Zero(),
                            Vec3::Zero());
        while (plant.timeS() < 0.5) {
            plant.step(plant.stepS());
            paths[run].push_back(plant.cabinPositionM() - rest);
        }
    }
    ASSERT_EQ(paths[0].size(), paths[1].size());
    double worst = 0.0;
    for (std::size_t k = 0; k < paths[0].size(); ++k)
        worst = std::max(worst, (paths[0][k] - paths[1][k]).norm());
    EXPECT_LT(worst, 0.01 * std::sqrt(2.0) * 0.001);
}

// --- cables, port, time ------------------------------------------------------------------

TEST_F(PlantTest, WinchTorqueIsTheTowerTensionThroughTheReducer) {
    Plant plant = settledPlant(PlantSettings{}, 8);
    for (int i = 0; i < kCableCount; ++i) {
        const double expected = plant.cableTensionTowerN(i) * plant.parameters().drumRadiusM[i] /
                                config_.winch.gearRatio;
        EXPECT_DOUBLE_EQ(plant.winchMotorTorqueNm(i), expected);
        // About 1.1 kN x 0.2 m / 60 = 3.8 N m: well inside the 23.8 N m rating.
        EXPECT_GT(plant.winchMotorTorqueNm(i), 2.0);
        EXPECT_LT(plant.winchMotorTorqueNm(i), config_.winch.ratedTorqueNm);
        // The tower end carries about w h more than the cabin end.
        EXPECT_GT(plant.cableTensionTowerN(i), plant.cableTensionCabinN(i));
    }
}

TEST_F(PlantTest, CablesFailWithoutForceAndHangSlackWithTheirWeight) {
    Plant plant = settledPlant(PlantSettings{}, 0);
    CableSet cables = plant.cables();
    const Vec3 p = plant.cabinPositionM();
    const Mat3 r = plant.cabinRotation();
    std::array<double, kCableCount> lengths{};
    for (int i = 0; i < kCableCount; ++i) lengths[i] = plant.unstretchedLengthM(i);
    lengths[1] *= 0.8;  // would have to stretch 25 %: no catenary
    lengths[4] *= 1.3;  // hangs well below the anchor
    Vec3 force, moment;
    cables.evaluate(p, r, Vec3::Zero(), Vec3::Zero(), lengths, force, moment);
    EXPECT_TRUE(cables.sample(1).failed);
    EXPECT_EQ(cables.sample(1).forceOnCabinN, Vec3::Zero());
    EXPECT_FALSE(cables.sample(4).failed);
    EXPECT_TRUE(cables.sample(4).slack);
    // A slack cable still hangs its weight below the anchor: it pulls down.
    EXPECT_LT(cables.sample(4).forceOnCabinN.z(), 0.0);
    EXPECT_TRUE(force.allFinite());
    EXPECT_TRUE(moment.allFinite());
    EXPECT_EQ(cables.failedCount(), 1);
    EXPECT_TRUE(std::isnan(cables.potentialEnergyJ()));
}

TEST(CatenaryEnergy, ItsGradientIsMinusThePullOnTheAnchor) {
    // A 50 m model cable from an anchor at (0, 0, 14.6) to a tower top 25 m away, 6.4 m up.
    // Moving the anchor by dp changes the cable's energy by -f . dp, f its pull on the anchor.
    const CatenaryCable cable{0.14 * 9.80665, 8.5e6};
    const Vec3 top(25.0, 0.0, 21.0);
    const double lengthM = 25.55;
    const auto energyAt = [&](const Vec3& anchor, Vec3* pull) {
        const Vec3 d = top - anchor;
        const double span = std::hypot(d.x(), d.y());
        const CatenarySolution s = solveCatenaryForward(cable, span, d.z(), lengthM);
        EXPECT_EQ(s.status, CatenaryStatus::Ok);
        if (pull != nullptr)
            *pull = s.horizontalN * Vec3(d.x() / span, d.y() / span, 0.0) +
                    s.verticalBottomN * Vec3::UnitZ();
        return catenaryPotentialEnergyJ(cable, s, anchor.z());
    };
    for (const Vec3& anchor :
         {Vec3(0.0, 0.0, 14.6), Vec3(0.3, -1.0, 14.0), Vec3(-0.2, 0.5, 15.5)}) {
        Vec3 pull;
        energyAt(anchor, &pull);
        const double h = 1e-5;
        for (int axis = 0; axis < 3; ++axis) {
            Vec3 dp = Vec3::Zero();
            dp[axis] = h;
            const double gradient =
                (energyAt(anchor + dp, nullptr) - energyAt(anchor - dp, nullptr)) / (2.0 * h);
            EXPECT_NEAR(gradient, -pull[axis], 1e-5 * pull.norm()) << "axis " << axis;
        }
    }
}

TEST(CatenaryEnergy, ANearlyWeightlessTautCableIsAStretchedBar) {
    // w -> 0: strain energy T^2 L0 / (2 EA) of a straight bar, weight w L0 at mid-height.
    const CatenaryCable cable{1e-6, 8.5e6};
    const double span = 24.0, rise = 7.0, chord = 25.0, lengthM = 24.99;
    const CatenarySolution s = solveCatenaryForward(cable, span, rise, lengthM);
    ASSERT_EQ(s.status, CatenaryStatus::Ok);
    const double tension = 8.5e6 * (chord / lengthM - 1.0);  // Hooke on the chord
    const double expected =
        tension * tension * lengthM / (2.0 * 8.5e6) + 1e-6 * lengthM * (3.0 + 0.5 * rise);
    EXPECT_NEAR(s.tensionBottomN(), tension, 1e-3 * tension);
    EXPECT_NEAR(catenaryPotentialEnergyJ(cable, s, 3.0), expected, 2e-3 * expected);
}

TEST_F(PlantTest, PortRefusesIndicesOutOfRange) {
    Plant plant = settledPlant(PlantSettings{}, 0);
    PlantPort& port = plant;
    for (int i : {-1, 6}) {
        EXPECT_TRUE(std::isnan(port.winchMotorAngleRad(i)));
        EXPECT_TRUE(std::isnan(port.winchMotorTorqueNm(i)));
        EXPECT_TRUE(std::isnan(port.legLengthM(i)));
        EXPECT_TRUE(std::isnan(port.legForceN(i)));
        port.setWinchReference(i, 1.0, 0.0);  // ignored
        port.setLegReference(i, 0.5, 0.0);
        port.setWinchEnabled(i, false);
    }
    plant.step(0.1);
    for (int i = 0; i < kCableCount; ++i) EXPECT_EQ(port.winchMotorAngleRad(i), 0.0);
    const Transform pose = port.cabinPose();
    EXPECT_LT((pose.translation() - plant.cabinPositionM()).norm(), 1e-15);
    EXPECT_TRUE(pose.linear().isApprox(plant.cabinRotation()));
}

TEST_F(PlantTest, TimeIsStepsTimesTheStepAndShortCallsAccumulate) {
    Plant plant = settledPlant(PlantSettings{}, 0);
    EXPECT_EQ(plant.timeS(), 0.0);
    plant.step(0.0015);
    EXPECT_EQ(plant.stepCount(), 1);
    plant.step(0.0015);
    EXPECT_EQ(plant.stepCount(), 3);
    plant.advanceTo(1.0);
    EXPECT_EQ(plant.stepCount(), 1000);
    EXPECT_DOUBLE_EQ(plant.timeS(), 1.0);
    plant.advanceTo(0.5);  // never backwards
    EXPECT_EQ(plant.stepCount(), 1000);
    // Before settle nothing moves.
    Plant fresh(PlantParameters::draw(config_, PlantSettings{}, 0));
    fresh.step(1.0);
    EXPECT_EQ(fresh.stepCount(), 0);
    EXPECT_FALSE(fresh.settled());
}

TEST_F(PlantTest, SettleRefusesLengthsItCannotHang) {
    Plant plant(PlantParameters::draw(config_, PlantSettings{}, 0));
    std::array<double, kCableCount> lengths = start_.lengthsM;
    lengths[2] = -1.0;
    EXPECT_FALSE(plant.settle(lengths, start_.homeLegsM, start_.cabinPose).ok);
    lengths = start_.lengthsM;
    for (double& l : lengths) l *= 0.5;  // cannot reach the towers
    const PlantSettleResult r = plant.settle(lengths, start_.homeLegsM, start_.cabinPose);
    EXPECT_FALSE(r.ok);
    EXPECT_STRNE(r.reason, "");
    EXPECT_FALSE(plant.settled());
}

TEST(RealTimePacer, SleepsUntilTheWallClockCatchesUpAndReportsLag) {
    using Clock = std::chrono::steady_clock;
    RealTimePacer pacer(10.0);  // ten times real time
    const auto begin = Clock::now();
    pacer.start(100.0);
    for (int k = 1; k <= 10; ++k) EXPECT_EQ(pacer.pace(100.0 + 0.05 * k), 0.0);
    const double wallS = std::chrono::duration<double>(Clock::now() - begin).count();
    EXPECT_GE(wallS, 0.5 / 10.0);  // 0.5 simulated seconds at 10x
    EXPECT_LT(wallS, 0.5);
    // Behind schedule it does not sleep and says by how much.
    RealTimePacer behind(1.0);
    behind.start(0.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_GT(behind.pace(0.001), 0.015);
}

TEST_F(PlantTest, SteppingDoesNotAllocate) {
    PlantSettings settings;
    settings.wind.meanSpeedMPerS = 3.0;
    Plant plant = settledPlant(settings, 9);
    const StewartGeometry& geometry = plant.stewartGeometry();
    const std::size_t before = gAllocations;
    for (int k = 0; k < 2000; ++k) {
        const double t = plant.timeS();
        for (int i = 0; i < kCableCount; ++i) plant.setWinchReference(i, 1.5 * t, 1.5);
        Vec6 pose = geometry.homePose;
        pose[1] += 0.01 * std::sin(3.0 * t);
        const Vec6 legs = inverseKinematics(geometry, pose);
        for (int i = 0; i < kLegCount; ++i) plant.setLegReference(i, legs[i], 0.0);
        plant.step(plant.stepS());
        const PlantSnapshot snapshot = plant.snapshot();
        const PlantEnergy energy = plant.energy();
        EXPECT_TRUE(std::isfinite(snapshot.cabinPose[0] + energy.totalJ()));
    }
    EXPECT_EQ(gAllocations, before);
}

}  // namespace
}  // namespace m3::sim
