// bench_model.cpp — speed of the native gasifier model.
//
//   build-model/bench/bench_model --benchmark_filter=Model
//   BM_ModelOdpStart400      the §5.1 ODP start, 400 engine cycles (it reaches its limit
//                            cycle in a few hundred), memo's method, H = 5e-5 s
//   BM_ModelLimitCycle       one engine cycle at the limit cycle (items/s = cycles/s)
//   BM_ModelAdaptiveCycle    one cycle with the DP45 integrator at rtol 1e-11
//   BM_ModelFloat39Cycle     one cycle in the SDS 39-bit arithmetic (if built)
//   BM_ModelLimitCycleSolve/W  the limit cycle by Newton shooting (limit_cycle.h), memo's
//                            method, W = 23.57 and 23.7 lb (Arg: W x 100); compare with
//                            BM_ModelOdpStart400, the start it replaces
//   BM_ModelLimitCycleSolveAdaptive  the same with the DP45 integrator (against
//                            BM_ModelOdpStart400Adaptive)
//   BM_ModelSweepPoint       one point of `model sweep` (F1 = 75, PBREF = 65: a point
//                            where the program's map has no fixed point, so the section
//                            map's is finished: the expensive case)
//   BM_ModelSweep15/threads  `model sweep --param F1=60:80:5 --param PBREF=50:70:3`, wall
//                            time on 1 and 2 threads
//
// Known inaccuracies: the machine is shared; figures vary by tens of per cent.
#include <benchmark/benchmark.h>

#include "model/limit_cycle.h"
#include "model/number39.h"
#include "model/run.h"
#include "model/sweep.h"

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

void BM_ModelOdpStart400Adaptive(benchmark::State& st) {
  Deck d = appendix_e_deck();
  RunOptions o;
  o.cycles = 400;
  o.integrator = Integrator::kAdaptive;
  for (auto _ : st) {
    auto r = run_odp_start<double>(d, o);
    const double rpm = r.cycles.back().rpm;
    benchmark::DoNotOptimize(rpm);
  }
  st.SetItemsProcessed(st.iterations() * 400);
}
BENCHMARK(BM_ModelOdpStart400Adaptive)->Unit(benchmark::kMillisecond);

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

void BM_ModelLimitCycleSolve(benchmark::State& st) {
  Deck d = appendix_e_deck();
  d.W = static_cast<double>(st.range(0)) / 100;
  long cycles = 0;
  for (auto _ : st) {
    const LimitCycle lc = find_limit_cycle(d);
    cycles = lc.evaluations;
    const double rpm = lc.cycle.rpm;
    benchmark::DoNotOptimize(rpm);
  }
  st.counters["cycles"] = static_cast<double>(cycles);
}
BENCHMARK(BM_ModelLimitCycleSolve)->Arg(2357)->Arg(2370)->Unit(benchmark::kMillisecond);

void BM_ModelLimitCycleSolveAdaptive(benchmark::State& st) {
  LimitCycleOptions o;
  o.integrator = Integrator::kAdaptive;
  long cycles = 0;
  for (auto _ : st) {
    const LimitCycle lc = find_limit_cycle(appendix_e_deck(), o);
    cycles = lc.evaluations;
    const double rpm = lc.cycle.rpm;
    benchmark::DoNotOptimize(rpm);
  }
  st.counters["cycles"] = static_cast<double>(cycles);
}
BENCHMARK(BM_ModelLimitCycleSolveAdaptive)->Unit(benchmark::kMillisecond);

void BM_ModelSweepPoint(benchmark::State& st) {
  Deck d = appendix_e_deck();
  d.C[27] = 75;  // F1
  d.C[12] = 65;  // PBREF
  SweepOptions o;
  for (auto _ : st) {
    const SweepPoint p = run_point(d, o);
    const double rpm = p.cycle.rpm;
    benchmark::DoNotOptimize(rpm);
  }
}
BENCHMARK(BM_ModelSweepPoint)->Unit(benchmark::kMillisecond);

void BM_ModelSweep15(benchmark::State& st) {
  SweepOptions o;
  o.params = {parse_sweep_param("F1=60:80:5"), parse_sweep_param("PBREF=50:70:3")};
  o.threads = static_cast<int>(st.range(0));
  for (auto _ : st) {
    const SweepResult r = run_sweep(appendix_e_deck(), o);
    const double rpm = r.points.back().cycle.rpm;
    benchmark::DoNotOptimize(rpm);
  }
  st.SetItemsProcessed(st.iterations() * 15);
}
BENCHMARK(BM_ModelSweep15)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
