// Cabin statics of one pose (DESIGN §3.2): parabolic linear system only, and the exact
// elastic-catenary refinement; and the macro forward kinematics from a nearby seed.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/statics/CabinStatics.hpp"
#include "core/statics/MacroForwardKinematics.hpp"

namespace {

// The 50 m model in code: towers on a 50 m circle, 21 m high, at 60k deg; anchors on the 1 m
// hemisphere at z = 0.30 / 0.05 m alternately, azimuth 60k deg + {0,-20,20,0,-20,20}.
m3::Config benchConfig() {
    m3::Config config;
    const double offsetDeg[m3::kCableCount] = {0.0, -20.0, 20.0, 0.0, -20.0, 20.0};
    for (int k = 0; k < m3::kCableCount; ++k) {
        const double towerAz = m3::degToRad(60.0 * k);
        config.towers.topsM[k] = m3::Vec3(25.0 * std::cos(towerAz), 25.0 * std::sin(towerAz), 21.0);
        const double z = k % 2 == 0 ? 0.30 : 0.05;
        const double r = std::sqrt(0.25 - z * z);
        const double az = m3::degToRad(60.0 * k + offsetDeg[k]);
        config.cabin.anchorsM[k] = m3::Vec3(r * std::cos(az), r * std::sin(az), z);
    }
    return config;
}

// A feasible pose of that layout: zenith height, tilted 4 deg about X, turned 2.5 deg.
m3::Vec6 benchPose() {
    m3::Vec6 p;
    p << 0.0, 0.0, 14.5, m3::degToRad(4.0), 0.0, m3::degToRad(2.5);
    return p;
}

void BM_StaticsParabolic(benchmark::State& state) {
    const m3::CabinStatics statics(benchConfig());
    m3::Vec6 pose = benchPose();
    for (auto _ : state) {
        pose[5] += 1e-9;  // defeat any caching of identical inputs
        benchmark::DoNotOptimize(statics.solveParabolic(pose));
    }
}
BENCHMARK(BM_StaticsParabolic);

void BM_StaticsExact(benchmark::State& state) {
    const m3::CabinStatics statics(benchConfig());
    m3::Vec6 pose = benchPose();
    const m3::StaticsResult check = statics.solve(pose);
    if (check.status != m3::StaticsStatus::Ok) state.SkipWithError("bench pose not in equilibrium");
    for (auto _ : state) {
        pose[5] += 1e-9;
        benchmark::DoNotOptimize(statics.solve(pose));
    }
}
BENCHMARK(BM_StaticsExact);

void BM_MacroForwardKinematics(benchmark::State& state) {
    const m3::Config config = benchConfig();
    const m3::CabinStatics statics(config);
    const m3::MacroForwardKinematics fk(config);
    const m3::Vec6 pose = benchPose();
    const m3::StaticsResult s = statics.solve(pose);
    std::array<double, m3::kCableCount> lengths{};
    for (int i = 0; i < m3::kCableCount; ++i) lengths[i] = s.cables[i].unstretchedLengthM;
    m3::Vec6 seed = pose;
    seed[0] += 0.01;  // a control step's worth of motion away
    seed[5] += m3::degToRad(0.2);
    for (auto _ : state) benchmark::DoNotOptimize(fk.solve(lengths, seed));
}
BENCHMARK(BM_MacroForwardKinematics);

}  // namespace
