// The run loops against each other (cpu.h Cpu::Loop): the plain loop (fetch and decode
// every instruction), the pre-decoded loop, and the plain loop's debug variant (taken when
// history is on) must leave the same registers, memory, clock and instruction count, word
// for word, on self-modifying programs (stores into the next instruction, an EXU target, a
// BRM mark word, a POP handler patching its caller) and on random programs, whole and in
// slices of instructions and of cycles.
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "emulator/cpu.h"
#include "emulator/disasm.h"
#include "emulator/isa.h"

using namespace sds;

namespace {

enum class Variant { Plain, Decoded, Fused, Debug };
constexpr Variant kVariants[] = {Variant::Plain, Variant::Decoded, Variant::Fused, Variant::Debug};
const char* name(Variant v) {
  return v == Variant::Plain ? "plain" : v == Variant::Decoded ? "decoded" : v == Variant::Fused ? "fused" : "debug";
}

void select(Cpu& cpu, Variant v) {
  cpu.set_loop(v == Variant::Plain      ? Cpu::Loop::Plain
               : v == Variant::Decoded ? Cpu::Loop::Decoded
                                        : Cpu::Loop::Fused);
  cpu.set_history(v == Variant::Debug ? 64 : 0);
}

Word word(const char* text, Model m = k920) {
  auto p = assemble_instruction(text, m);
  EXPECT_TRUE(p.word) << text << ": " << p.error;
  return p.word.value_or(0);
}

// Everything a run can change, as text, so that a mismatch shows where.
std::string state(const Cpu& cpu, const Stop& s) {
  std::ostringstream o;
  const Registers& r = cpu.regs();
  o << "stop " << static_cast<int>(s.reason) << " at " << octal(s.p, 5) << " " << s.message << "\nA " << octal(r.a)
    << " B " << octal(r.b) << " X " << octal(r.x) << " P " << octal(r.p, 5) << " OV " << r.ov << "\ncycles "
    << cpu.cycles() << " instructions " << cpu.instructions() << " interrupts " << cpu.interrupts_enabled() << '\n';
  for (Word a = 0; a < cpu.memory().size(); ++a)
    if (Word w = cpu.memory().read(a)) o << octal(a, 5) << ' ' << octal(w) << '\n';
  return o.str();
}

using Program = std::function<void(Cpu&)>;

// Runs `setup`'s program on each variant by `drive` and requires equal states after every
// step of it.
void same_on_every_variant(const Program& setup, const std::function<Stop(Cpu&, int)>& drive, int steps,
                           CpuConfig cfg = CpuConfig::sds920()) {
  std::vector<std::string> reference;
  for (Variant v : kVariants) {
    Cpu cpu(cfg);
    select(cpu, v);
    setup(cpu);
    for (int i = 0; i < steps; ++i) {
      const Stop s = drive(cpu, i);
      const std::string st = state(cpu, s);
      if (v == kVariants[0]) reference.push_back(st);
      else ASSERT_EQ(st, reference[i]) << name(v) << " loop, step " << i;
    }
  }
}

Stop whole(Cpu& cpu, int) { return cpu.run(100000); }
Stop one_at_a_time(Cpu& cpu, int) { return cpu.run(1); }

void put(Cpu& cpu, Word at, std::initializer_list<const char*> code) {
  for (const char* t : code) cpu.memory().write(at++, word(t, cpu.config().model));
}

}  // namespace

// The program stores into the instruction it executes next, and into itself.
TEST(LoopVariants, StoreIntoTheNextInstruction) {
  const Program setup = [](Cpu& cpu) {
    put(cpu, 0100, {"LDX 210", "LDA 200", "STA 103", "NOP", "MIN 211", "LDA 201", "STA 106", "NOP 0", "BRX 101",
                    "HLT"});
    cpu.memory().write(0200, word("LDB 212"));   // replaces the NOP at 103 before it runs
    cpu.memory().write(0201, word("ADD 213"));   // replaces the NOP at 107 on the 1st pass, ...
    cpu.memory().write(0210, from_signed(-3));   // three passes
    cpu.memory().write(0212, 0123);
    cpu.memory().write(0213, 1);
    cpu.regs().p = 0100;
  };
  same_on_every_variant(setup, whole, 1);
  same_on_every_variant(setup, one_at_a_time, 40);
  // And the result is the program's: LDB ran (B = 123), ADD ran three times.
  Cpu cpu;
  setup(cpu);
  EXPECT_EQ(cpu.run(10000).reason, StopReason::Halt);
  EXPECT_EQ(cpu.regs().b, 0123u);
  EXPECT_EQ(cpu.memory().read(0103), word("LDB 212"));
}

// An EXU's target changes between two executions; a word that ran as an instruction is
// overwritten by a BRM mark and then runs as the mark; a subroutine changes its return word.
TEST(LoopVariants, ExuTargetsAndBrmMarkWords) {
  const Program setup = [](Cpu& cpu) {
    put(cpu, 0100, {"EXU 300", "LDA 202", "STA 300", "EXU 300", "BRU 110"});  // LDA 200, then LDB 201
    put(cpu, 0300, {"LDA 200"});
    put(cpu, 0110, {"BRU 400", "HLT", "LDA 205", "BRM 400"});
    // 400 runs as a NOP, then BRM 400 (at 113) puts its mark there: 00000113, a HLT, which
    // the second pass through 400 must execute.
    put(cpu, 0400, {"NOP", "SKE 205", "BRU 112", "BRU 400"});
    cpu.memory().write(0200, 0111);
    cpu.memory().write(0201, 0222);
    cpu.memory().write(0202, word("LDB 201"));
    cpu.memory().write(0205, 7);
    cpu.regs().p = 0100;
  };
  same_on_every_variant(setup, whole, 1);
  same_on_every_variant(setup, one_at_a_time, 20);
  Cpu cpu;
  setup(cpu);
  const Stop s = cpu.run(10000);
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(s.p, 0401u);
  EXPECT_EQ(cpu.regs().b, 0222u);
  EXPECT_EQ(cpu.memory().read(0400), 0113u);

  const Program returns = [](Cpu& cpu) {
    put(cpu, 0120, {"BRM 410", "HLT", "HLT", "HLT", "HLT", "LDB 207", "HLT"});
    put(cpu, 0411, {"LDA 206", "STA 410", "BRR 410"});  // return to 125, not 121
    cpu.memory().write(0206, 0124);
    cpu.memory().write(0207, 0333);
    cpu.regs().p = 0120;
  };
  same_on_every_variant(returns, whole, 1);
  same_on_every_variant(returns, one_at_a_time, 8);
  Cpu c2;
  returns(c2);
  EXPECT_EQ(c2.run(10000).p, 0127u);
  EXPECT_EQ(c2.regs().b, 0333u);
}

// A POP handler patches the word after the POP in its caller (the mark in location 0
// tells it where), and steps the address of one of its own instructions, as SDS run-times
// do.
TEST(LoopVariants, PopHandlerPatchesItsCallerAndItself) {
  const Program setup = [](Cpu& cpu) {
    cpu.memory().write(0125, word("BRU 500"));  // POP 25's vector
    cpu.memory().write(0100, word("LDX 700"));
    cpu.memory().write(0101, 012500600);       // POP 25,600
    cpu.memory().write(0102, word("NOP"));     // patched by the handler into LDB 701
    cpu.memory().write(0103, word("BRX 101"));
    cpu.memory().write(0104, word("HLT"));
    put(cpu, 0500, {"LDA 0", "ETR 702", "ADD 703", "STA 704",  // 704 -> the caller's next word
                    "LDA 705", "STA* 704",                       // patch it
                    "LDA 712", "LDA 506", "ADD 703", "STA 506",  // step the address at 506
                    "BRR 0"});
    cpu.memory().write(0700, from_signed(-4));
    cpu.memory().write(0701, 07);
    cpu.memory().write(0702, kAddrMask);
    cpu.memory().write(0703, 1);
    cpu.memory().write(0705, word("LDB 701"));
    for (Word a = 0712; a < 0720; ++a) cpu.memory().write(a, a * 3);
    cpu.regs().p = 0100;
  };
  for (CpuConfig cfg : {CpuConfig::sds920(), CpuConfig::sds930()}) {
    same_on_every_variant(setup, whole, 1, cfg);
    same_on_every_variant(setup, one_at_a_time, 80, cfg);
  }
  Cpu cpu;
  setup(cpu);
  EXPECT_EQ(cpu.run(10000).reason, StopReason::Halt);
  EXPECT_EQ(cpu.memory().read(0102), word("LDB 701"));
  EXPECT_EQ(cpu.memory().read(0506), word("LDA 716"));  // four steps
  EXPECT_EQ(cpu.regs().b, 07u);
}

// Words written from outside between runs (the console, a loader) are decoded again; P wraps
// from 37777 to 0, also by a skip.
TEST(LoopVariants, OutsideWritesAndWrapAround) {
  const Program setup = [](Cpu& cpu) {
    put(cpu, 037775, {"LDA 200", "SKE 200", "NOP", "MIN 201"});  // 37777 is skipped: on at 0
    put(cpu, 0, {"NOP", "MIN 202", "BRU 37775"});
    cpu.memory().write(0200, 5);
    cpu.regs().p = 037775;
  };
  auto drive = [](Cpu& cpu, int i) {
    if (i == 5) cpu.memory().write(037776, word("SKE 201"));  // no longer skips
    if (i == 9) cpu.memory().write(1, word("MIN 203"));
    return cpu.run(7);
  };
  same_on_every_variant(setup, drive, 20);
}

// System SKS words that test only the CPU's signals run in line in the pre-decoded loops: an
// OVT that skips over 37777, a breakpoint switch the console turns between runs, a word that
// tests several signals under both SKS rules.
TEST(LoopVariants, SystemSkipsOnTheCpusSignals) {
  for (SksRule rule : {SksRule::AllClear, SksRule::Simh}) {
    CpuConfig cfg = CpuConfig::sds920();
    cfg.sks_rule = rule;
    const Program setup = [](Cpu& cpu) {
      put(cpu, 037775, {"LDA 200", "ROV", "OVT"});  // no overflow: skips 0, on at 1
      put(cpu, 0, {"HLT", "MIN 201", "BPT1", "MIN 202", "ADD 203", "SKS 20401", "MIN 204", "BRU 37775"});
      cpu.memory().write(0200, 037777777);
      cpu.memory().write(0203, 037777777);  // ADD overflows: OV set for the combined test
      cpu.regs().p = 037775;
    };
    auto drive = [](Cpu& cpu, int i) {
      cpu.set_breakpoint_switch(1, i % 3 == 1);
      return cpu.run(5 + i % 4);
    };
    same_on_every_variant(setup, drive, 30, cfg);
  }
}

// A bus whose W buffer is busy for 1234 cycles after each EOM, and says so (quiet_until).
struct PollBus final : IoBus {
  Cycle busy_until = 0;
  int asked = 0;  // buffer tests asked
  IoStatus eom(Word, Cycle now) override {
    busy_until = now + 1234;
    return IoStatus::done();
  }
  IoStatus sks(Word inst, Cycle now, bool& skip) override {
    ++asked;
    skip = (inst & kAddrMask) == (isa::code("BRTW") & kAddrMask) ? now >= busy_until : true;
    return IoStatus::done();
  }
  IoStatus to_buffer(Channel, Word, Cycle) override { return IoStatus::error("MIW"); }
  IoStatus from_buffer(Channel, Word&, Cycle) override { return IoStatus::error("WIM"); }
  IoStatus pot(Word, Cycle) override { return IoStatus::error("POT"); }
  IoStatus pin(Word&, Cycle) override { return IoStatus::error("PIN"); }
  Cycle quiet_until(Cycle now) const override { return now < busy_until ? busy_until : ~Cycle{0}; }
};

// Loops that poll the W buffer (`BRTW; BRU *-1`, a word of two buffer tests, and one that
// also tests OV, which the loops must not run at once), in slices of instructions and of
// cycles: every variant the same after every slice, and the pre-decoded ones ask the bus
// less often.
TEST(LoopVariants, PollingLoopsRunAtOnce) {
  std::vector<std::string> reference;
  int asked_plain = 0;
  for (Variant v : kVariants) {
    Cpu cpu;
    PollBus bus;
    cpu.attach(&bus);
    select(cpu, v);
    put(cpu, 0100, {"EOM 1041", "BRTW", "BRU 101", "MIN 201", "EOM 1041", "SKS 21010", "BRU 105", "EOM 1041",
                    "SKS 21001", "BRU 110", "SKR 202", "BRU 100", "HLT"});
    cpu.memory().write(0202, 3);
    cpu.regs().p = 0100;
    for (int i = 0; i < 200; ++i) {
      const Stop s = i % 2 ? cpu.run(1 + (i * 37) % 901) : cpu.run(UINT64_MAX, cpu.cycles() + 1 + (i * 13) % 997);
      const std::string st = state(cpu, s);
      if (v == kVariants[0]) reference.push_back(st);
      else ASSERT_EQ(st, reference[i]) << name(v) << " loop, slice " << i;
    }
    EXPECT_EQ(cpu.memory().read(0201), 4u);  // the program ran to its HLT
    if (v == Variant::Plain) asked_plain = bus.asked;
    if (v == Variant::Decoded || v == Variant::Fused) EXPECT_LT(bus.asked, asked_plain / 2) << name(v);
    else EXPECT_EQ(bus.asked, asked_plain) << name(v);
  }
}

// Random programs of the non-I/O instructions (indexed, indirect, POPs with vectors, EXU,
// shifts, register changes, system SKS/EOM), with stores into the code itself, run in slices
// of instructions and of cycles: every variant the same after every slice.
TEST(LoopVariants, RandomProgramsInSlices) {
  std::mt19937 rng(1965);
  auto any = [&](Word limit) { return static_cast<Word>(rng() % limit); };
  const Word kSks2 = isa::find("SKS")->word | (isa::find("BPT1")->word & 030000);
  for (int program = 0; program < 300; ++program) {
    // Both models, unassigned opcodes as NOPs (no cycles), and the configurable costs.
    CpuConfig cfg = program % 3 == 2 ? CpuConfig::sds930() : CpuConfig::sds920();
    if (program % 5 == 4) cfg.unassigned_stops = false;
    if (program % 7 == 3) cfg.shift_cycles_per_position = 0.5, cfg.mul_cycles = 16, cfg.div_cycles = 3;
    if (program % 11 == 5) cfg.sks_rule = SksRule::Simh, cfg.pop_cycles = 5, cfg.shift_cycles = 7;
    std::vector<std::pair<Word, Word>> words;
    // Code in 1000-1177 and data in 1200-1377 (the code region is also written).
    for (Word a = 01000; a < 01200; ++a) {
      Word w;
      const unsigned pick = any(100);
      if (pick < 6) {
        w = kPopBit | (any(4) << 15) | (01000 + any(0400));  // POP 0-3 with an operand
      } else if (pick < 12) {
        w = (any(2) ? 066 : 067) << 15 | (std::array<Word, 5>{0, 4, 5, 2, 6}[any(5)] << 11) | any(060);
        if (any(4) == 0) w |= kIndexBit;
      } else if (pick < 17) {
        w = (046 << 15) | any(01777);
        if (any(3) == 0) w = std::array<Word, 4>{04600022, 04600501, 24600140, 04600450}[any(4)];  // own entries
      } else if (pick < 19) {
        w = kSks2 | (std::array<Word, 9>{01, 02, 04, 07, 040, 0100, 0200, 0400, 0741}[any(9)]);
      } else if (pick < 21) {
        w = isa::find(any(2) ? "ROV" : "EIR")->word;
      } else if (pick < 23) {
        w = 0;  // HLT
      } else {
        Word op;
        do op = any(64);
        while (!isa::assigned(op, cfg.model) || op == 002 || op == 006 || op == 010 || op == 012 || op == 013 ||
               op == 030 || op == 032 || op == 033 || op == 040 || op == 046 || op == 066 || op == 067 || op == 0);
        w = (op << 15) | (01000 + any(0400));
        if (any(5) == 0) w |= kIndexBit;
        if (any(7) == 0) w |= kIndirectBit;
      }
      words.push_back({a, w});
    }
    for (Word a = 01200; a < 01400; ++a) words.push_back({a, any(2) ? any(1u << 24) : (01000 + any(0400))});
    for (Word v = 0100; v < 0104; ++v) words.push_back({v, word("BRU 1300")});  // POP vectors
    const Word x0 = any(0400), p0 = 01000 + any(0200);
    const Program setup = [&](Cpu& cpu) {
      for (auto [a, w] : words) cpu.memory().write(a, w);
      cpu.regs().x = x0;
      cpu.regs().p = p0;
      cpu.set_breakpoint_switch(1 + program % 4, true);
    };
    auto drive = [&](Cpu& cpu, int i) {
      // Alternate instruction budgets and cycle limits; restart at a halt or stop.
      const Stop s = i % 2 ? cpu.run(1 + (i * 7) % 37) : cpu.run(UINT64_MAX, cpu.cycles() + 1 + (i * 13) % 61);
      if (s.reason != StopReason::StepDone && s.reason != StopReason::CycleLimit)
        cpu.regs().p = 01000 + static_cast<Word>(i * 5) % 0200;
      return s;
    };
    same_on_every_variant(setup, drive, 60, cfg);
    if (testing::Test::HasFatalFailure()) {
      ADD_FAILURE() << "program " << program;
      return;
    }
  }
}
