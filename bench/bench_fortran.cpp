// bench_fortran.cpp — compile speed of the FORTRAN II compiler on the memo's program.
//
//   build-*/bench/bench_fortran   ->  BM_CompileMemoProgram  ~ms per compile of all
//                                     listings/*.f units (main, INTRKPMC, ACCEL, plotter)
//
// The 1965 compiler read cards at reader speed and typed every statement; this measures
// only our host time for source text to assembly text and listing (no assembler).
// Known inaccuracies: file reading is outside the timed loop.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fortran/compiler.h"

namespace {

std::string memo_program() {
  std::string all;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SDS_SOURCE_DIR) + "/listings")) {
    if (e.path().extension() != ".f") continue;
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    all += ss.str();
  }
  return all;
}

void BM_CompileMemoProgram(benchmark::State& state) {
  const std::string src = memo_program();
  std::size_t cards = 0;
  for (char c : src) cards += c == '\n';
  for (auto _ : state) {
    auto r = sds::fortran::compile(src, "memo.f");
    if (!r.ok()) state.SkipWithError(r.diagnostics.format().c_str());
    benchmark::DoNotOptimize(r.assembly.data());
  }
  state.counters["cards"] = static_cast<double>(cards);
  state.counters["cards/s"] = benchmark::Counter(static_cast<double>(cards), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_CompileMemoProgram)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
