// cpu.h — the SDS 920 (and 930) central processor, instruction-level and cycle-counted.
//
//   Cpu cpu(CpuConfig::sds920());        // 8.0 us memory cycle
//   cpu.memory().write(0100, 07600200);  // LDA 200
//   cpu.memory().write(0101, 0);         // HLT
//   cpu.memory().write(0200, 24);
//   cpu.regs().p = 0100;
//   Stop s = cpu.run();                  // s.reason == StopReason::Halt, P == 0102
//   cpu.regs().a == 24; cpu.cycles() == 3; cpu.seconds() == 24e-6
//
// Registers A, B, X (24 bits), P (14 bits), OV; core memory of 4K-16K words; programmed
// operators trap to 0100+op with the mark in location 0; EOM/SKS/MIW/WIM/POT/PIN go out
// through the IoBus (bus.h) and nowhere else. Semantics: ../shared/reference/sds920.md
// §2-§5; every cycle count comes from the ISA table (isa.h), charged in one place,
// Cpu::charge(), so the clock can be audited.
//
// The 920/930 differences are CpuConfig fields, chosen by CpuConfig::sds920()/sds930():
// cycle time, memory-extension bits in BRM/POP marks, EOD and the cyclic NOD. The carry
// into X bit 0 on ADD/SUB is a field too, on in both models (see below).
//
// Known inaccuracies (all documented choices, sds920.md §12):
//  - no priority interrupts (the memo's program uses none);
//  - unassigned opcodes stop by default (real 920 behaviour unknown);
//  - MUL/DIV/shift times are constants from CpuConfig, not operand-dependent;
//  - RCH decodes the full 930 micro-operation set and ignores address bits 9-13, so that
//    SYMBOL's combined 910/930 words (BAC 04610012) work.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "emulator/bus.h"
#include "emulator/isa.h"
#include "emulator/memory.h"
#include "emulator/profile.h"

namespace sds {

namespace ops {
struct Regs;
}

// How an SKS word that tests several signals at once decides. The SDS manuals describe SKS
// one test at a time ("skip if signal not set", sds920.md §7.2) and say nothing of a word
// that selects several; we read the selected test lines as one signal (isa.h, SKS):
//   AllClear  skip only if none of the tested signals is set, i.e. every tested condition
//             calls for a skip; a word that tests nothing skips (default);
//   Simh      as SIMH 3.8-1: with the OV test (bit 01) OV alone decides, otherwise skip if
//             any tested condition calls for it; a word that tests nothing does not skip.
// Single tests give the same answer under both.
enum class SksRule : std::uint8_t { AllClear, Simh };

struct CpuConfig {
  Model model = k920;
  double cycle_us = 8.0;             // 920: 8.0 (derived, sds920-timing.md §2); 930: 1.75
  // ADD/SUB put the carry in X bit 0 (930, SIMH). On for the 920 too: the Digitek
  // 920/930 FORTRAN II compiler (sds-software S1-S4) miscompiles without it ("NUMBER"
  // errors on valid FORMATs), and with it every golden run matches in 920 mode.
  bool carry_into_x0 = true;
  bool em_bits_in_marks = false;     // BRM/POP marks carry isa::kMarkExtension930 (930, SIMH)
  bool unassigned_stops = true;      // false: treat an unassigned opcode as NOP
  int indirect_limit = 32;           // levels before "Nested indirects exceed limit"
  // Timing guesses that users may want to change. 0 = the ISA table's value.
  std::uint8_t mul_cycles = 0;       // table: 4 (BR900: 32 us on the 920)
  std::uint8_t div_cycles = 0;       // table: 10 (no 920 figure; 930 ratio)
  std::uint8_t shift_cycles = 0;     // table: 2, flat
  double shift_cycles_per_position = 0.0;
  std::uint8_t brx_no_branch_extra = 1;  // manual: BRX 1 if branch, 2 if not
  std::uint8_t pop_cycles = 2;       // fetch + store of location 0, as BRM (timing C)
  SksRule sks_rule = SksRule::AllClear;  // `set cpu sks=all|simh`

  static CpuConfig sds920() { return {}; }
  static CpuConfig sds930() {
    CpuConfig c;
    c.model = k930;
    c.cycle_us = 1.75;
    c.carry_into_x0 = true;
    c.em_bits_in_marks = true;
    return c;
  }
};

struct Registers {
  Word a = 0, b = 0, x = 0;
  Word p = 0;  // 14 bits
  bool ov = false;
};

enum class StopReason : std::uint8_t {
  None,
  Halt,          // HLT executed; P is the word after it
  Breakpoint,    // P reached a console breakpoint (before executing it)
  StepDone,      // the requested number of instructions ran
  Unassigned,    // an opcode this model does not have
  IndirectLimit, // indirect chain longer than CpuConfig::indirect_limit
  IoStall,       // an I/O instruction that can never complete
  IoError,       // an I/O instruction the bus refused
  CycleLimit,    // the emulated-time budget ran out
  Interrupted,   // the host asked the run to stop (console ^E, SIGINT)
};

struct Stop {
  StopReason reason = StopReason::None;
  Word p = 0;            // P at the stop
  std::string message;   // for IoStall / IoError
};

// One executed instruction as `show cpu history` prints it: registers before execution.
struct HistoryEntry {
  Word p, ir, a, b, x, ea;
  bool ov;
};

class Cpu {
 public:
  explicit Cpu(CpuConfig cfg = CpuConfig::sds920());
  Cpu(const Cpu&) = delete;  // the bus, the memory's shadow and the profiler point into it
  Cpu& operator=(const Cpu&) = delete;

  const CpuConfig& config() const { return cfg_; }
  void configure(const CpuConfig& cfg);

  Registers& regs() { return r_; }
  const Registers& regs() const { return r_; }
  CoreMemory& memory() { return mem_; }
  const CoreMemory& memory() const { return mem_; }
  void attach(IoBus* bus) {
    bus_ = bus ? bus : &empty_bus_;
    bus_->set_cycle_time(cfg_.cycle_us);
  }
  IoBus& bus() { return *bus_; }

  // The console's four breakpoint switches, tested by SKS 20400 (BPT1) .. 20040 (BPT4).
  bool breakpoint_switch(int n) const { return (switches_ >> (n - 1)) & 1; }
  void set_breakpoint_switch(int n, bool on) {
    switches_ = on ? (switches_ | (1u << (n - 1))) : (switches_ & ~(1u << (n - 1)));
  }
  bool interrupts_enabled() const { return interrupts_enabled_; }

  // Run until something stops the machine, at most `max_instructions` instructions and
  // (if non-zero) until the clock reaches `cycle_limit`: no instruction starts at or after
  // it. run(1) executes one instruction.
  Stop run(std::uint64_t max_instructions = UINT64_MAX, Cycle cycle_limit = 0);
  // Ask a running run() to stop at the next instruction (safe from a signal handler).
  void interrupt() { interrupt_requested_ = true; }

  // Console breakpoints on addresses (SIMH `br`/`nobr`). A run stops before executing
  // the word at a breakpoint; a run that starts where the last one stopped at a
  // breakpoint executes it (SIMH's continue). Counts (SIMH `br addr[n]`) are the console's.
  void set_breakpoint(Word addr, bool on);
  bool breakpoint_at(Word addr) const { return breakpoints_[addr & kAddrMask] != 0; }
  void clear_breakpoints();
  std::vector<Word> breakpoints() const;
  // P was set by hand (`d p`, `go ADDR`): a breakpoint there stops the next run at once.
  void forget_breakpoint_stop() { break_pending_ = kNoBreak; }

  // Instruction history (SIMH `set cpu history=N`); 0 turns it off.
  void set_history(std::size_t n);
  std::size_t history_size() const { return history_.size(); }
  // The last `n` entries, oldest first.
  std::vector<HistoryEntry> history(std::size_t n) const;

  // How run() executes; the same instructions, registers and clock either way, and
  // breakpoints, history and the profiler take the plain loop's debug variant whatever is
  // set (docs/ARCHITECTURE.md):
  //   Plain    fetch and decode every instruction from core: the reference;
  //   Decoded  run pre-decoded instructions, one per core word, decoded when first reached
  //            and again after any write to that word (CoreMemory's shadow), with direct
  //            and indexed addresses resolved in the entry, and a loop that polls a
  //            buffer test (`BRTW; BRU *-1`) run up to the bus's next change at once
  //            (IoBus::quiet_until);
  //   Fused    Decoded, and a POP runs its vector word's BRU in the same step (the
  //            superinstruction of every FORTRAN run-time call): the default.
  enum class Loop : std::uint8_t { Plain, Decoded, Fused };
  void set_loop(Loop l) {
    loop_ = l;
    reset_decoded();  // the POP entries depend on it
  }
  Loop loop() const { return loop_; }

  // A profiler (profile.h) fed every instruction's cycles; nullptr turns it off. Runs
  // take the debug loop while one is set. An EXU's target counts at the EXU.
  void set_profiler(Profiler* p) { profiler_ = p; }
  // Cycles spent standing at interlocked buffer instructions (a share of cycles()).
  Cycle waited_cycles() const { return waited_; }

  Cycle cycles() const { return cycles_; }
  std::uint64_t instructions() const { return instructions_; }
  double seconds() const { return static_cast<double>(cycles_) * cfg_.cycle_us * 1e-6; }
  void reset_clock() { cycles_ = 0, instructions_ = 0, waited_ = 0; }
  // The clock of a saved machine (console `restore`, emulator/snapshot.h).
  void set_clock(Cycle cycles, std::uint64_t instructions, Cycle waited) {
    cycles_ = cycles, instructions_ = instructions, waited_ = waited;
  }
  // Power-on reset: registers cleared, OV off, interrupts off; memory and clock kept.
  void reset();

 private:
  enum class Exec : std::uint8_t { Next, Stopped };
  friend struct ops::Regs;
  // One pre-decoded instruction (run_decoded): the address of its handler in the loop (in
  // handler_), what the loop can know before running it, and its cost where the
  // configuration sets it (in info_).
  struct Info {
    std::uint32_t operand;  // the direct address, the shift count, the POP's opcode
    std::uint32_t cost;     // (cycles << kCountBits) + 1: the clock and the count
  };
  struct Decoded {
    std::uint64_t handler;
    Info info;
  };

  template <bool kDebug>
  Stop run_plain(std::uint64_t max_instructions, Cycle cycle_limit);
  Stop run_decoded(std::uint64_t max_instructions, Cycle cycle_limit);
  ops::Regs run_regs();  // registers, core and configuration for a run (cpu_ops.h)
  Decoded decode(Word inst) const;  // the pre-decoded entry of an instruction word
  void reset_decoded();
  Exec io_wait(const IoStatus& st, Word loc);
  [[gnu::noinline]] void store_state(Word a, Word b, Word x, Word p, bool ov, Cycle clock);
  Exec stop(StopReason why, Word p, std::string message = {});
  // The I/O instructions, out of line on the members (registers stored): `inst` is the
  // instruction word, `ea` its effective address, `loc` where it stands.
  Exec io_EOM(Word inst, Word ea, Word loc);
  Exec io_EOD(Word inst, Word ea, Word loc);
  Exec io_SKS(Word inst, Word ea, Word loc);
  Exec io_MIW(Word inst, Word ea, Word loc);
  Exec io_MIY(Word inst, Word ea, Word loc);
  Exec io_WIM(Word inst, Word ea, Word loc);
  Exec io_YIM(Word inst, Word ea, Word loc);
  Exec io_POT(Word inst, Word ea, Word loc);
  Exec io_PIN(Word inst, Word ea, Word loc);
  Exec buffer_in(Channel ch, Word ea, Word loc);  // WIM/YIM
  void record(Word loc, Word inst, const Registers& before, Word ea, Cycle cycles, Cycle waited);

  // The one place where time is charged: n cycles of work (to the run loop's clock, which
  // it keeps in a local and stores to cycles_), or standing still until a device is
  // ready at cycle `until`.
  static void charge(Cycle& clock, unsigned n) { clock += n; }
  void wait_until(Cycle until) {
    if (until > cycles_) waited_ += until - cycles_, cycles_ = until;
  }

  CpuConfig cfg_;
  Registers r_;
  CoreMemory mem_;
  EmptyBus empty_bus_;
  IoBus* bus_ = &empty_bus_;
  std::array<std::uint8_t, 128> base_cycles_{};  // by bits 2-8: opcode, or POP
  Loop loop_ = Loop::Fused;
  // One per core word, and two that wrap P from 37777 to 0 and 1. handler_ is mem_'s
  // shadow: a write to a word sets its handler back to `decode`.
  std::array<std::uint64_t, CoreMemory::kMaxWords + 2> handler_{};
  std::array<Info, CoreMemory::kMaxWords + 2> info_{};
  const void* const* entry_labels_ = nullptr;  // run_decoded's handlers, by Entry (cpu.cpp)
  std::uint64_t decode_label_ = 0;             // the one that decodes
  unsigned switches_ = 0;
  bool interrupts_enabled_ = false;
  volatile bool interrupt_requested_ = false;

  Cycle cycles_ = 0;
  std::uint64_t instructions_ = 0;
  Stop stop_;

  std::vector<std::uint8_t> breakpoints_ = std::vector<std::uint8_t>(CoreMemory::kMaxWords);
  std::size_t breakpoint_count_ = 0;
  static constexpr Word kNoBreak = ~Word{0};
  Word break_pending_ = kNoBreak;  // the breakpoint the last run stopped at, not yet executed
  std::vector<HistoryEntry> history_;
  std::size_t history_next_ = 0;
  std::size_t history_filled_ = 0;
  Word last_ea_ = 0;
  Profiler* profiler_ = nullptr;
  Cycle waited_ = 0;
};

}  // namespace sds
