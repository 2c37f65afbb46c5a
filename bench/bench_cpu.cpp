// bench_cpu.cpp — emulated instructions per host second on the loops of ../shared/simh
// (bench_add.sim, bench_muldiv.sim), cycle accounting on. items_per_second = instructions.
#include <benchmark/benchmark.h>

#include "emulator/cpu.h"
#include "emulator/disasm.h"

namespace {

void load_loop(sds::Cpu& cpu, const char* op1, const char* op2, const char* op3, sds::Word a0,
               sds::Word operand) {
  const char* prog[] = {"LDX 200", op1, op2, op3, "BRX 101", "SKR 203", "BRU 100", "HLT"};
  for (sds::Word i = 0; i < 8; ++i) cpu.memory().write(0100 + i, *sds::assemble_instruction(prog[i]).word);
  cpu.memory().write(0200, 077740000);  // -16384
  cpu.memory().write(0201, a0);
  cpu.memory().write(0202, operand);
  cpu.memory().write(0203, 077);
  cpu.memory().write(0204, 02322);
  cpu.memory().write(0205, 011427);
}

void run(benchmark::State& state, const char* op1, const char* op2, const char* op3) {
  sds::Cpu cpu;
  std::uint64_t total = 0;
  for (auto _ : state) {
    load_loop(cpu, op1, op2, op3, 0, 1);
    cpu.regs().p = 0100;
    const std::uint64_t before = cpu.instructions();
    benchmark::DoNotOptimize(cpu.run());
    total += cpu.instructions() - before;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(total));
}

void BM_AddLoop(benchmark::State& s) { run(s, "LDA 201", "ADD 202", "STA 201"); }
void BM_MulDivLoop(benchmark::State& s) { run(s, "LDA 204", "MUL 205", "DIV 205"); }

}  // namespace

BENCHMARK(BM_AddLoop)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MulDivLoop)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
