// The physics plant's speed: one simulated second of the 50 m model at the zenith pose, with
// the six winches ramping their cables at 5 mm/s (references refreshed every plant step, as a
// pulse card streams them), and the six legs following a 10 mm / 0.5 Hz heave of the
// platform plus a 0.5 deg roll (references from inverse kinematics every step), wind 1.2 m/s
// with 15 % turbulence, the default plant step (1 ms). Arguments: legs active or not, and the
// number of Verlet substeps (default 1), and the honest dynamics (issue 11) off or on: the
// cables' two transverse string modes per direction with drag (CableModes), the compliant
// towers (TowerCompliance) and the Kaimal gusts with frozen turbulence, as fast50m.yaml sets
// them. Requirement (issue 11): the 1260 s arc in at most 15 s of wall time with them on.
//
// Requirement (issue 3): the paper's 21-minute arc (1260 s) at least 200x faster than real
// time on one core, i.e. at most 5 ms of wall time per simulated second. Counters:
// `real_time_factor` = simulated seconds per wall second, `arc_wall_s` = the 1260 s arc's
// wall time at this rate, `step_ms`, `substeps`.
// Run: m3_bench --benchmark_filter=Plant --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "core/config/ConfigLoader.hpp"
#include "core/feed/CabinTarget.hpp"
#include "core/planner/ThetaPlanner.hpp"
#include "core/statics/CabinStatics.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "core/workspace/ReferencePaths.hpp"
#include "drivers/sim/plant/Plant.hpp"
#include "tests/drivers/plant_test_support.hpp"

namespace m3::sim {
namespace {

void BM_PlantSimulatedSecond(benchmark::State& state) {
    const bool legsActive = state.range(0) != 0;
    const int substeps = static_cast<int>(state.range(1));
    const bool dynamics = state.range(2) != 0;
    const Config config = loadConfig(std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml");
    PlantSettings settings;
    settings.wind.meanSpeedMPerS = 1.2;
    settings.timing.substeps = substeps;
    if (dynamics) {  // fast50m.yaml's values
        settings.cables.modes = 2;
        settings.towers.naturalFrequencyHz = 3.0;
        settings.towers.modalMassKg = 600.0;
        settings.wind.gustSpectrum = 1;
    }
    Plant plant(PlantParameters::draw(config, settings, 1));
    const test::PlannedStart start = test::plannedStart(config);  // zenith
    const StewartGeometry& geometry = plant.stewartGeometry();
    const Vec6 homeLegs = inverseKinematics(geometry, geometry.homePose);
    if (!plant.settle(start.lengthsM, homeLegs, start.cabinPose).ok) {
        state.SkipWithError("settle failed");
        return;
    }
    const double dt = plant.stepS();
    // 5 mm/s of cable at the drum, as motor angle rate with the nominal drum radius.
    const double motorRate = 0.005 * config.winch.gearRatio / (0.5 * config.winch.drumDiameterM);
    const int stepsPerSecond = static_cast<int>(std::lround(1.0 / dt));
    double simulatedS = 0.0;
    for (auto _ : state) {
        for (int k = 0; k < stepsPerSecond; ++k) {
            const double t = plant.timeS();
            for (int i = 0; i < kCableCount; ++i) {
                const double sign = i % 2 == 0 ? 1.0 : -1.0;
                plant.setWinchReference(i, sign * motorRate * t, sign * motorRate);
            }
            if (legsActive) {
                Vec6 pose = geometry.homePose;
                const double w = 2.0 * kPi * 0.5;
                pose[2] += 0.01 * std::sin(w * t);
                pose[3] += degToRad(0.5) * std::sin(w * t);
                const Vec6 legs = inverseKinematics(geometry, pose);
                Vec6 pose2 = pose;
                pose2[2] += 0.01 * w * std::cos(w * t) * 1e-6;
                pose2[3] += degToRad(0.5) * w * std::cos(w * t) * 1e-6;
                const Vec6 rates = (inverseKinematics(geometry, pose2) - legs) / 1e-6;
                for (int i = 0; i < kLegCount; ++i) plant.setLegReference(i, legs[i], rates[i]);
            }
            plant.step(dt);
        }
        simulatedS += 1.0;
    }
    state.counters["real_time_factor"] =
        benchmark::Counter(simulatedS, benchmark::Counter::kIsRate);
    state.counters["arc_wall_s"] = benchmark::Counter(
        simulatedS / 1260.0, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["step_ms"] = dt * 1e3;
    state.counters["substeps"] = plant.substeps();
    state.counters["dynamics"] = dynamics ? 1.0 : 0.0;
    state.counters["sim_s_total"] = plant.timeS();
}
BENCHMARK(BM_PlantSimulatedSecond)
    ->ArgNames({"legs", "substeps", "dynamics"})
    ->Args({0, 1, 0})
    ->Args({1, 1, 0})
    ->Args({1, 2, 0})
    ->Args({1, 2, 1})
    ->Args({1, 4, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace m3::sim
