// bench_runtime.cpp — emulated 920 time of each floating POP and library function of our
// run-time (fortran/runtime/fp.s, math*.s) beside the 1965 system's (frun.bo repaired,
// flib_corrected, from ../shared/sds-software when it is there), and host speed of the
// float39 twin.
//
//   ./bench_runtime --benchmark_filter=none     prints only the emulated-time table:
//   | FLA | 2000 | 73 | 584 | 73 | 584 | 1.000 |  ...  (median cycles and us, ours, 1965)
//
// Emulated time = memory cycles from the POP word (or the FFA of a call) to the return,
// at the 920's 8.0 us cycle (sds920-timing.md §2), with the ISA table's cycle counts. Both
// systems run on the same emulated CPU; the library functions of both are called with
// their own run-time's FFA. SDS's brochure: programmed 39-bit add 368 us, multiply 600
// us (sds920-timing.md §3.6).
// Known inaccuracies: shift, MUL and DIV costs are the emulator's guesses (flat; see
// isa.h), so the absolute figures inherit them; operands are random normalised numbers
// with exponents in -20..20 (functions: their useful ranges).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "fortran/float39.h"
#include "tests/fortran/original_harness.h"

namespace {

using sds::fortran::Real39;
using sds::fortran::test::Harness;
using sds::fortran::test::OriginalSystem;
using sds::fortran::test::PopDriver;

Real39 random_real(std::mt19937_64& g, int span) {
  const int e = static_cast<int>(g() % static_cast<unsigned>(2 * span + 1)) - span;
  std::uniform_real_distribution<long double> u(0.5L, 1.0L);
  Real39 r = sds::fortran::scale(Real39::from_long_double(u(g)), e);
  return (g() & 1) ? -r : r;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void print_row(const char* name, std::size_t n, double ours, double theirs, double us) {
  if (theirs > 0)
    std::printf("| %-6s | %5zu | %6.0f | %7.0f | %6.0f | %7.0f | %.3f |\n", name, n, ours, ours * us, theirs,
                theirs * us, ours / theirs);
  else
    std::printf("| %-6s | %5zu | %6.0f | %7.0f | - | - | - |\n", name, n, ours, ours * us);
}

void timing_table() {
  Harness h{sds::fortran::test::arithmetic_units()};
  std::string why;
  std::unique_ptr<OriginalSystem> o = OriginalSystem::open(why);
  const double us = h.cpu().config().cycle_us;
  const int n = 2000;
  std::printf("Emulated SDS 920 time per operation, median of %d random operands (%.1f us memory cycle)\n", n, us);
  if (!o) std::printf("(the 1965 system is not here: %s)\n", why.c_str());
  std::printf("| op | n | ours cycles | ours us | 1965 cycles | 1965 us | ratio |\n|---|---|---|---|---|---|---|\n");
  const char* pops[] = {"FLA", "FLS", "FLM", "FLD", "FLN", "LDP", "STD", "FTA", "FTM", "LTX", "XST"};
  for (const char* name : pops) {
    std::mt19937_64 g(920);
    std::vector<double> a, b;
    for (int i = 0; i < n; ++i) {
      const Real39 x = random_real(g, 20), y = random_real(g, 20);
      a.push_back(static_cast<double>(h.pop(name, x, y).cycles));
      if (o) b.push_back(static_cast<double>(o->pop(name, x, y).cycles));
    }
    print_row(name, a.size(), median(a), median(b), us);
  }
  for (const char* name : {"LTF", "FST"}) {
    std::mt19937_64 g(921);
    std::vector<double> a, b;
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<sds::Word>(g() & 077777777);
      a.push_back(static_cast<double>(h.pop(name, Real39(), std::vector<sds::Word>{k, 0}, 0, false, PopDriver::kOperand, k).cycles));
      if (o) b.push_back(static_cast<double>(o->pop(name, Real39(), std::vector<sds::Word>{k, 0}, 0, false, PopDriver::kOperand, k).cycles));
    }
    print_row(name, a.size(), median(a), median(b), us);
  }
  struct F { const char* name; int span; bool positive; };
  const F fs[] = {{"ABS", 20, false}, {"SQRT", 20, true}, {"EXP", 5, false}, {"ALOG", 20, true},
                  {"SIN", 3, false},  {"COS", 3, false},  {"ATAN", 6, false}};
  for (const F& f : fs) {
    std::mt19937_64 g(922);
    std::vector<double> a, b;
    for (int i = 0; i < n / 4; ++i) {
      Real39 x = random_real(g, f.span);
      if (f.positive) x = sds::fortran::abs(x);
      a.push_back(static_cast<double>(h.call(f.name, {PopDriver::real(x)}).cycles));
      if (o) b.push_back(static_cast<double>(o->call(f.name, {PopDriver::real(x)}).cycles));
    }
    print_row(f.name, a.size(), median(a), median(b), us);
  }
  std::mt19937_64 g(923);
  std::vector<double> a, b;
  for (int i = 0; i < n / 4; ++i) {
    const Real39 x = sds::fortran::abs(random_real(g, 5)), y = random_real(g, 2);
    a.push_back(static_cast<double>(h.call("POWER", {PopDriver::real(x), PopDriver::real(y)}).cycles));
    if (o) b.push_back(static_cast<double>(o->call("230SYS", {PopDriver::real(x), PopDriver::real(y)}).cycles));
  }
  print_row("**", a.size(), median(a), median(b), us);
  std::printf("(functions: the call from its FFA to the return, with each system's own FFA)\n");
}

void BM_TwinFlm(benchmark::State& state) {
  std::mt19937_64 g(1);
  std::vector<Real39> v(1024);
  for (auto& x : v) x = random_real(g, 20);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(v[i & 1023] * v[(i + 1) & 1023]);
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_TwinFlm);

void BM_TwinFla(benchmark::State& state) {
  std::mt19937_64 g(2);
  std::vector<Real39> v(1024);
  for (auto& x : v) x = random_real(g, 20);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(v[i & 1023] + v[(i + 1) & 1023]);
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_TwinFla);

void BM_EmulatedFlm(benchmark::State& state) {
  Harness h;
  std::mt19937_64 g(3);
  for (auto _ : state) benchmark::DoNotOptimize(h.pop("FLM", random_real(g, 20), random_real(g, 20)));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_EmulatedFlm);

}  // namespace

int main(int argc, char** argv) {
  timing_table();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
