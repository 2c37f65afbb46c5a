// bench_model.cpp — speed of the native gasifier model.
//
//   build-model/bench/bench_model --benchmark_filter=Model
//   BM_ModelOdpStart400      the §5.1 ODP start, 400 engine cycles (it reaches its limit
//                            cycle in a few hundred), memo's method, H = 5e-5 s
//   BM_ModelLimitCycle       one engine cycle at the limit cycle (items/s = cycles/s)
//   BM_ModelAdaptiveCycle    one cycle with the DP45 integrator at rtol 1e-11
//   BM_ModelFloat39Cycle     one cycle in the SDS 39-bit arithmetic (if built)
//
// Known inaccuracies: the machine is shared; figures vary by tens of per cent.
#include <benchmark/benchmark.h>

#include "model/number39.h"
#include "model/run.h"

namespace {
using namespace sds::model;

void BM_ModelOdpStart400(benchmark::State& st) {
  Deck d = appendix_e_deck();
  RunOptions o;
  o.cycles = 400;
  for (auto _ : st) {
    auto r = run_odp_start<double>(d, o);
    const double rpm = r.cycles.back().rpm;
    benchmark::DoNotOptimize(rpm);
  }
  st.SetItemsProcessed(st.iterations() * 400);
}
BENCHMARK(BM_ModelOdpStart400)->Unit(benchmark::kMillisecond);

template <class T>
Program<T> at_limit_cycle() {
  Program<T> p(appendix_e_deck());
  p.initialize();
  p.start_at_odp();
  for (int i = 0; i < 300; ++i) p.run_cycle();
  return p;
}

void BM_ModelLimitCycle(benchmark::State& st) {
  Program<double> p = at_limit_cycle<double>();
  for (auto _ : st) {
    p.run_cycle();
    const double y = p.Y1();  // a const copy: DoNotOptimize on a non-const lvalue may write it (g++ "+m,r")
    benchmark::DoNotOptimize(y);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_ModelLimitCycle)->Unit(benchmark::kMicrosecond);

void BM_ModelAdaptiveCycle(benchmark::State& st) {
  Program<double> p = at_limit_cycle<double>();
  AdaptiveIntegrator a(1e-11);
  for (auto _ : st) {
    a.compression_stroke(p);
    p.inner_dead_point();
    a.power_stroke(p);
    p.outer_dead_point();
    const double y = p.Y1();  // a const copy: DoNotOptimize on a non-const lvalue may write it (g++ "+m,r")
    benchmark::DoNotOptimize(y);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_ModelAdaptiveCycle)->Unit(benchmark::kMicrosecond);

void BM_ModelFloat39Cycle(benchmark::State& st) {
  Program<sds::fortran::Real39> p(appendix_e_deck());
  p.initialize();
  p.start_at_odp();
  for (int i = 0; i < 5; ++i) p.run_cycle();
  for (auto _ : st) {
    p.run_cycle();
    const double y = static_cast<double>(p.Y1());  // a const copy: DoNotOptimize on a non-const lvalue may write it (g++ "+m,r")
    benchmark::DoNotOptimize(y);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_ModelFloat39Cycle)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
