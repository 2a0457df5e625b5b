// One control cycle of the embedded controller (tracker sample -> leg commands) while it
// tracks the paper's arc on the simulated world; the world's own stepping is not timed.
#include <benchmark/benchmark.h>

#include "app/session/SimSession.hpp"
#include "core/config/ConfigLoader.hpp"
#include "drivers/sim/SimSettingsLoader.hpp"

namespace m3 {
namespace {

void BM_ControlCycleTrackingArc(benchmark::State& state) {
    const std::string path = M3_SOURCE_DIR "/resources/config/fast50m.yaml";
    const Config config = loadConfig(path);
    app::ScenarioOptions options;
    options.scenario = app::Scenario::PaperArc;
    app::SimSession session(config, sim::loadSimSettings(path), options);
    std::string reason;
    if (!session.bringUp(reason) || !session.loadScenarioPath(reason) ||
        !session.controller().command(OperatorCommand::Start).accepted) {
        state.SkipWithError(reason.c_str());
        return;
    }
    session.advance(12.0);  // into tracking
    for (auto _ : state) {
        state.PauseTiming();
        session.advanceWorldOnePeriod();
        state.ResumeTiming();
        session.controller().cycle();
        benchmark::DoNotOptimize(session.controller().snapshot().legTargetsM);
    }
    state.counters["tracking"] =
        session.controller().supervisor().state() == SupervisorState::Tracking ? 1.0 : 0.0;
}
BENCHMARK(BM_ControlCycleTrackingArc)->Unit(benchmark::kMicrosecond)->Iterations(20000);

}  // namespace
}  // namespace m3
