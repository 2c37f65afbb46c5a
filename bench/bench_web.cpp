// bench_web.cpp — the web page's front panel (web/front_panel.h) natively: emulated
// instructions per host second for the procedures the page's menu plays, through the
// same FrontPanel, Operator and Machine::run the WebAssembly build runs. The browser
// test (tests/web/browser_test.py --bench) runs it beside the page and prints both.
//
//   ./bench_web --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//   BM_FrontPanel/idp-start.op_median ... instructions_per_s=170M
//
// The host's clock is the steady clock and its turns cost nothing: as fast as possible,
// the panel never sleeps. The memo's program is built once, outside the timing.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "web/front_panel.h"

namespace {

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// idp-start.op to its RPM line (9 665 169 instructions); odp-start.op to its time limit
// (6000 s of 920 time, about 34 engine cycles).
void BM_FrontPanel(benchmark::State& state, const std::string& procedure) {
  sds::web::FrontPanel fp(SDS_SOURCE_DIR, {now_ms, [](double) {}});
  if (std::string e = fp.build(); !e.empty()) {
    state.SkipWithError(e.c_str());
    return;
  }
  double instructions = 0, busy_ms = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fp.new_machine();
    const double busy0 = fp.busy_ms();
    state.ResumeTiming();
    fp.play(procedure);
    busy_ms += fp.busy_ms() - busy0;
    instructions += static_cast<double>(fp.machine().cpu().instructions());
  }
  state.counters["instructions_per_s"] = instructions / (busy_ms / 1e3);
  state.counters["instructions"] = instructions / static_cast<double>(state.iterations());
}

BENCHMARK_CAPTURE(BM_FrontPanel, idp, std::string("idp-start.op"))->Unit(benchmark::kMillisecond)->MinTime(1);
BENCHMARK_CAPTURE(BM_FrontPanel, odp, std::string("odp-start.op"))->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
