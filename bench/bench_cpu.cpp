// bench_cpu.cpp — emulated instructions per host second on the loops of ../shared/simh
// (bench_add.sim, bench_muldiv.sim), cycle accounting on. items_per_second = instructions.
// BM_PopLoop is shaped like the FORTRAN run-time's floating-point POPs that dominate
// `sds920 reproduce` (fortran/runtime/fp.s: LDP, STD, an add): POP, vector BRU, EAX* 0
// through the mark, indexed operands, RCH, shifts and BRR 0 back. BM_TypewriterWait is the
// run-time's wait for the typewriter (`BRTW; BRU *-1`) on a bus busy for 1000 cycles after
// each EOM, as W is while the typewriter types a character: the pre-decoded loops run its
// iterations up to the bus's next change at once (IoBus::quiet_until).
//
// Each loop runs on each technique of cpu.h (Cpu::Loop), side by side in one run:
//   loop:0  plain    the threaded plain loop: fetch and decode every instruction;
//   loop:1  decoded  pre-decoded instructions per core word (direct and indexed addresses
//                    resolved), direct-threaded, the clock counting instructions too;
//   loop:2  fused    decoded, with POP + vector BRU as one superinstruction (the default);
//   loop:3  debug    the plain loop with history on (breakpoints, history, profiler).
#include <benchmark/benchmark.h>

#include "emulator/bus.h"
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

// The technique of the benchmark's argument: 0 plain, 1 decoded, 2 fused, 3 debug.
void choose_loop(sds::Cpu& cpu, const benchmark::State& state) {
  using L = sds::Cpu::Loop;
  const auto t = state.range(0);
  cpu.set_loop(t == 1 ? L::Decoded : t == 2 ? L::Fused : L::Plain);
  cpu.set_history(t == 3 ? 64 : 0);
}

void run(benchmark::State& state, const char* op1, const char* op2, const char* op3) {
  sds::Cpu cpu;
  choose_loop(cpu, state);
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

// X counts the inner loop (BRX), so each handler saves and restores it as fp.s does. The
// second POP reaches its operand through a pointer word stepping over 8192 random words,
// and branches and normalises (NOD) on it, so the host's branches are as unpredictable as
// in the real run-time.
void load_pop_loop(sds::Cpu& cpu) {
  auto put = [&](sds::Word at, std::initializer_list<const char*> code) {
    for (const char* text : code) cpu.memory().write(at++, *sds::assemble_instruction(text).word);
  };
  put(01000, {"LDX 1100", "LDA 1601", "STA 1600", "POP 25,1200", "NOP", "POP 27,1204",
              "MIN 1600", "BRX 1003", "SKR 1101", "BRU 1000", "HLT"});
  cpu.memory().write(01004, 012641600);  // POP 26,*1600
  put(0125, {"BRU 1400"});
  put(0126, {"BRU 1420"});
  put(0127, {"BRU 1410"});
  put(01400, {"STX 1500", "EAX* 0", "LDA 1,2", "LDB 0,2", "LDX 1500", "BRR 0"});  // LDP
  put(01410, {"STX 1500", "EAX* 0", "STA 1,2", "STB 0,2", "LDX 1500", "BRR 0"});  // STD
  put(01420, {"STX 1500", "EAX* 0", "LDA 0,2", "SKG 1501", "BRU 1430", "LDB 0,2", "NOD 27",
              "BRU 1432", "CNA", "RSH 3", "LDX 1500", "BRR 0"});
  cpu.memory().write(01100, 077760000);  // -8192
  cpu.memory().write(01101, 07);
  cpu.memory().write(01200, 0);
  cpu.memory().write(01201, 01234567);
  cpu.memory().write(01501, 0);
  cpu.memory().write(01601, 020000);
  std::uint32_t r = 12345;
  for (sds::Word a = 020000; a < 040000; ++a) {
    r = r * 1103515245u + 12345u;
    cpu.memory().write(a, (r >> 8) >> (r & 017));  // random magnitudes, so NOD's count varies
  }
}

void BM_PopLoop(benchmark::State& state) {
  sds::Cpu cpu;
  choose_loop(cpu, state);
  std::uint64_t total = 0;
  for (auto _ : state) {
    load_pop_loop(cpu);
    cpu.regs().p = 01000;
    const std::uint64_t before = cpu.instructions();
    benchmark::DoNotOptimize(cpu.run());
    total += cpu.instructions() - before;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(total));
}

// W busy for 1000 cycles (80 characters a second on the 920) after each EOM.
struct BusyBus final : sds::IoBus {
  sds::Cycle busy_until = 0;
  sds::IoStatus eom(sds::Word, sds::Cycle now) override {
    busy_until = now + 1000;
    return sds::IoStatus::done();
  }
  sds::IoStatus sks(sds::Word, sds::Cycle now, bool& skip) override {
    skip = now >= busy_until;
    return sds::IoStatus::done();
  }
  sds::IoStatus to_buffer(sds::Channel, sds::Word, sds::Cycle) override { return sds::IoStatus::error("MIW"); }
  sds::IoStatus from_buffer(sds::Channel, sds::Word&, sds::Cycle) override { return sds::IoStatus::error("WIM"); }
  sds::IoStatus pot(sds::Word, sds::Cycle) override { return sds::IoStatus::error("POT"); }
  sds::IoStatus pin(sds::Word&, sds::Cycle) override { return sds::IoStatus::error("PIN"); }
  sds::Cycle quiet_until(sds::Cycle now) const override { return now < busy_until ? busy_until : ~sds::Cycle{0}; }
};

void BM_TypewriterWait(benchmark::State& state) {
  sds::Cpu cpu;
  BusyBus bus;
  cpu.attach(&bus);
  choose_loop(cpu, state);
  const char* prog[] = {"LDX 200", "EOM 1041", "BRTW", "BRU 102", "BRX 101", "HLT"};
  for (sds::Word i = 0; i < 6; ++i) cpu.memory().write(0100 + i, *sds::assemble_instruction(prog[i]).word);
  cpu.memory().write(0200, 077777000);  // -512 characters
  std::uint64_t total = 0;
  for (auto _ : state) {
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

BENCHMARK(BM_AddLoop)->ArgName("loop")->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MulDivLoop)->ArgName("loop")->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PopLoop)->ArgName("loop")->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TypewriterWait)->ArgName("loop")->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
