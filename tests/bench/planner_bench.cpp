// Theta planning along the paper's arc: NLopt warm-started from the previous via point against
// the paper's enumeration (0.01 deg grid over the configured theta bounds), in the same run.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/config/ConfigLoader.hpp"
#include "core/feed/FeedOrientation.hpp"
#include "core/planner/ThetaPlanner.hpp"
#include "core/workspace/ReferencePaths.hpp"

namespace m3 {
namespace {

struct ArcTargets {
    Config config = loadConfig(M3_SOURCE_DIR "/resources/config/fast50m.yaml");
    std::vector<ThetaPlanInput> inputs;
    ArcTargets() {
        for (const FeedTarget& t : sampleArc(config.reflector, ArcPath{}, 0.005)) {
            const CabinTarget c = cabinTargetFromFeed(t.positionM, t.axis, config.stewart,
                                                      config.planner.cabinTiltFraction);
            ThetaPlanInput in;
            in.positionM = c.positionM;
            in.psiRad = c.psiRad;
            in.phiRad = c.phiRad;
            inputs.push_back(in);
        }
    }
};

const ArcTargets& arc() {
    static const ArcTargets targets;
    return targets;
}

void BM_ThetaNloptWarmAlongArc(benchmark::State& state) {
    ThetaPlanner planner(arc().config, ThetaMethod::Nlopt);
    ThetaPlanOutput out;
    std::size_t k = 0;
    double theta = 0.0;
    bool seeded = false;
    double evaluations = 0.0;
    for (auto _ : state) {
        ThetaPlanInput in = arc().inputs[k];
        in.hasSeed = seeded;
        in.seedThetaRad = theta;
        planner.update(in, out);
        benchmark::DoNotOptimize(out.thetaRad);
        theta = out.thetaRad;
        seeded = true;
        evaluations += out.evaluations;
        if (++k == arc().inputs.size()) {
            k = 0;
            seeded = false;
        }
    }
    state.counters["evaluations"] =
        benchmark::Counter(evaluations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ThetaNloptWarmAlongArc)->Unit(benchmark::kMicrosecond);

void BM_ThetaEnumerationAlongArc(benchmark::State& state) {
    ThetaPlanner planner(arc().config, ThetaMethod::Enumerate);
    ThetaPlanOutput out;
    std::size_t k = 0;
    const std::size_t stride = arc().inputs.size() / 16;  // spread the few samples along the arc
    for (auto _ : state) {
        planner.update(arc().inputs[k], out);
        benchmark::DoNotOptimize(out.thetaRad);
        k = (k + stride) % arc().inputs.size();
    }
    state.counters["evaluations"] = out.evaluations;
}
BENCHMARK(BM_ThetaEnumerationAlongArc)->Unit(benchmark::kMillisecond)->Iterations(8);

// Quality: the largest excess of NLopt's spread over the enumeration's best along the arc.
void BM_ThetaSpreadExcessOverEnumeration(benchmark::State& state) {
    ThetaPlanner nlopt(arc().config, ThetaMethod::Nlopt);
    ThetaPlanner grid(arc().config, ThetaMethod::Enumerate);
    double worstExcessN = -1e9;
    for (auto _ : state) {
        ThetaPlanOutput a;
        ThetaPlanOutput b;
        double theta = 0.0;
        for (std::size_t k = 0; k < arc().inputs.size(); ++k) {
            ThetaPlanInput in = arc().inputs[k];
            in.hasSeed = k > 0;
            in.seedThetaRad = theta;
            nlopt.update(in, a);
            theta = a.thetaRad;
            if (k % 64 == 0) {
                grid.update(arc().inputs[k], b);
                worstExcessN = std::max(worstExcessN, a.spreadN - b.spreadN);
            }
        }
    }
    state.counters["worst_spread_excess_N"] = worstExcessN;
}
BENCHMARK(BM_ThetaSpreadExcessOverEnumeration)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace m3
