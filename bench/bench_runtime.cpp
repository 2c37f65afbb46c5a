// bench_runtime.cpp — emulated 920 time of each floating POP and library function of the
// run-time (fortran/runtime/fp.s, math.s), and host speed of the float39 twin.
//
//   ./bench_runtime --benchmark_filter=none     prints only the emulated-time table:
//   | FLA | 2000 | 314 | 408 |  ...             (median and worst microseconds at 8 us/cycle)
//
// Emulated time = memory cycles from the POP word (or the FFA of a call) to the return,
// times the 920's 8.0 us cycle (sds920-timing.md §2), with the ISA table's cycle counts.
// Compared with SDS's brochure figures for the 920's programmed 39-bit floating point:
// add 368 us, multiply 600 us (sds920-timing.md §3.6).
// Known inaccuracies: shift, MUL and DIV costs are the emulator's guesses (flat; see
// isa.h), so the absolute figures inherit them; operands are random normalised numbers
// with exponents in -20..20.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "fortran/float39.h"
#include "tests/fortran/runtime_harness.h"

namespace {

using sds::fortran::Real39;
using sds::fortran::test::Harness;

Real39 random_real(std::mt19937_64& g, int span) {
  const int e = static_cast<int>(g() % static_cast<unsigned>(2 * span + 1)) - span;
  std::uniform_real_distribution<long double> u(0.5L, 1.0L);
  Real39 r = sds::fortran::scale(Real39::from_long_double(u(g)), e);
  return (g() & 1) ? -r : r;
}

struct Row {
  const char* name;
  std::vector<double> us;
};

void print_row(Row& r, const char* brochure) {
  std::sort(r.us.begin(), r.us.end());
  std::printf("| %-6s | %5zu | %7.0f | %7.0f | %s |\n", r.name, r.us.size(), r.us[r.us.size() / 2], r.us.back(),
              brochure);
}

void timing_table() {
  Harness h{sds::fortran::test::arithmetic_units()};
  const double us = h.cpu().config().cycle_us;
  std::mt19937_64 g(920);
  const int n = 2000;
  std::printf("Emulated SDS 920 time per operation (us, %.1f us memory cycle), %d random operands\n", us, n);
  std::printf("| op | n | median | worst | brochure (BR900 via sds920-timing.md 3.6) |\n|---|---|---|---|---|\n");
  const std::pair<const char*, const char*> pops[] = {
      {"FLA", "368 (add)"}, {"FLS", ""}, {"FLM", "600 (multiply)"}, {"FLD", ""}, {"FLN", ""},
      {"LDP", ""}, {"STD", ""}, {"FTA", ""}, {"LTX", ""}};
  for (const auto& [name, ref] : pops) {
    Row r{name, {}};
    for (int i = 0; i < n; ++i) {
      const auto res = h.pop(name, random_real(g, 20), random_real(g, 20));
      r.us.push_back(static_cast<double>(res.cycles) * us);
    }
    print_row(r, ref);
  }
  {
    Row r{"LTF", {}};
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<sds::Word>(g() & 077777777);
      r.us.push_back(static_cast<double>(h.pop("LTF", Real39(), std::vector<sds::Word>{k}).cycles) * us);
    }
    print_row(r, "");
  }
  struct F { const char* name; int span; };
  const F fs[] = {{"ABS", 20}, {"SQRT", 20}, {"EXP", 5}, {"ALOG", 20}, {"SIN", 3}, {"COS", 3}, {"ATAN", 6}};
  for (const F& f : fs) {
    Row r{f.name, {}};
    for (int i = 0; i < n / 4; ++i) {
      Real39 x = random_real(g, f.span);
      if (f.name[0] == 'S' && f.name[1] == 'Q') x = sds::fortran::abs(x);
      if (f.name[0] == 'A' && f.name[1] == 'L') x = sds::fortran::abs(x);
      r.us.push_back(static_cast<double>(h.call(f.name, {Harness::real(x)}).cycles) * us);
    }
    print_row(r, "call incl. FFA, BRM, 201/202SYS");
  }
  Row r{"**", {}};
  for (int i = 0; i < n / 4; ++i) {
    const Real39 x = sds::fortran::abs(random_real(g, 5)), y = random_real(g, 2);
    r.us.push_back(static_cast<double>(h.call("POWER", {Harness::real(x), Harness::real(y)}).cycles) * us);
  }
  print_row(r, "230SYS incl. FFA, FNA, BRM");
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
