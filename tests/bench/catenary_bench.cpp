// Elastic catenary solves (DESIGN §3.1) on cables of the 50 m model: forward from a cold
// (Peyrot-Goulois) and a warm start, and inverse.
#include <benchmark/benchmark.h>

#include <array>

#include "core/catenary/ElasticCatenary.hpp"

namespace {

using m3::CatenaryCable;
using m3::CatenarySolution;

const CatenaryCable kCable{0.14 * 9.80665, 8.5e6};

struct Case {
    double spanM, riseM, lengthM;
};
// Spans and rises of the cabin's cables over the workspace, a little slack to fairly taut.
const std::array<Case, 4> kCases{
    {{24.6, 6.2, 25.37}, {27.6, 7.0, 28.45}, {21.4, 6.9, 22.48}, {30.2, 9.1, 31.56}}};

void BM_CatenaryForwardCold(benchmark::State& state) {
    std::size_t k = 0;
    for (auto _ : state) {
        const Case& c = kCases[k++ % kCases.size()];
        benchmark::DoNotOptimize(m3::solveCatenaryForward(kCable, c.spanM, c.riseM, c.lengthM));
    }
}
BENCHMARK(BM_CatenaryForwardCold);

// Warm start from the previous control step: the same cable 1 mm shorter.
void BM_CatenaryForwardWarm(benchmark::State& state) {
    std::array<CatenarySolution, kCases.size()> previous{};
    for (std::size_t i = 0; i < kCases.size(); ++i)
        previous[i] = m3::solveCatenaryForward(kCable, kCases[i].spanM, kCases[i].riseM,
                                               kCases[i].lengthM - 0.001);
    std::size_t k = 0;
    for (auto _ : state) {
        const std::size_t i = k++ % kCases.size();
        const Case& c = kCases[i];
        benchmark::DoNotOptimize(
            m3::solveCatenaryForward(kCable, c.spanM, c.riseM, c.lengthM, &previous[i]));
    }
}
BENCHMARK(BM_CatenaryForwardWarm);

void BM_CatenaryInverse(benchmark::State& state) {
    const std::array<double, 4> horizontalN{900.0, 1100.0, 1400.0, 700.0};
    std::size_t k = 0;
    for (auto _ : state) {
        const std::size_t i = k++ % kCases.size();
        benchmark::DoNotOptimize(
            m3::solveCatenaryInverse(kCable, kCases[i].spanM, kCases[i].riseM, horizontalN[i]));
    }
}
BENCHMARK(BM_CatenaryInverse);

}  // namespace
