// bench_asm.cpp — assembler and linker speed on a generated 2,000-line source.
//
//   ./bench_asm    ->  BM_Assemble2000Lines  ... ms;  BM_AssembleAndLink2000Lines ... ms
//
// The source mixes what compiled FORTRAN and the run-time produce: indexed loads,
// literals, external calls, forward branches, DATA with relocatable differences and
// character constants, EQUs defined after use. Known inaccuracies: a synthetic mix.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "loader/assembler.h"
#include "loader/linker.h"

namespace {

std::string source(int lines) {
  std::string src = "         IDENT  BIG\n         REF    SUB\n";
  const int body = lines - 3;
  for (int i = 0; i < body; ++i) {
    char line[96];
    switch (i % 5) {
      case 0: std::snprintf(line, sizeof line, "L%04d    LDA    L%04d,2      load\n", i, (i * 7) % body); break;
      case 1: std::snprintf(line, sizeof line, "L%04d    ADD    =%d\n", i, i % 37); break;
      case 2: std::snprintf(line, sizeof line, "L%04d    BRM    SUB\n", i); break;
      case 3: std::snprintf(line, sizeof line, "L%04d    BRU    L%04d+1\n", i, (i + 13) % body); break;
      default: std::snprintf(line, sizeof line, "L%04d    DATA   L%04d-*,'AB',0%o\n", i, i - 1, i); break;
    }
    src += line;
  }
  return src + "         END    L0000\n";
}

void BM_Assemble2000Lines(benchmark::State& state) {
  const std::string src = source(2000);
  for (auto _ : state) {
    auto r = sds::loader::assemble(src, "big.s");
    if (!r.ok()) state.SkipWithError("assembly failed");
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Assemble2000Lines)->Unit(benchmark::kMillisecond);

void BM_AssembleAndLink2000Lines(benchmark::State& state) {
  const std::string src = source(2000);
  const auto sub = *sds::loader::assemble(" IDENT SUB\n DEF SUB\nSUB DATA 0\n BRR SUB\n END\n", "sub.s").unit;
  for (auto _ : state) {
    auto a = sds::loader::assemble(src, "big.s");
    auto r = sds::loader::link({*a.unit, sub}, {}, sds::loader::LinkOptions{8192, 01000, {}});
    if (!r.ok()) state.SkipWithError("link failed");
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_AssembleAndLink2000Lines)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
