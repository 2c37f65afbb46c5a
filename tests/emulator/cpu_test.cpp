// Every instruction, with the edge cases of ../shared/reference/sds920.md.
#include <gtest/gtest.h>

#include <random>

#include "emulator/cpu.h"
#include "emulator/disasm.h"
#include "emulator/isa.h"

using namespace sds;

namespace {
struct CpuFixture : ::testing::Test {
  Cpu cpu{CpuConfig::sds930()};
  Registers& r = cpu.regs();
  Word& at(Word) = delete;
  void put(Word addr, Word w) { cpu.memory().write(addr, w); }
  void put(Word addr, const char* text) {
    auto p = assemble_instruction(text, cpu.config().model);
    ASSERT_TRUE(p.word) << text;
    put(addr, *p.word);
  }
  Word mem(Word addr) { return cpu.memory().read(addr); }
  // Execute the one instruction `text` at 100.
  Stop one(const char* text) {
    put(0100, text);
    r.p = 0100;
    return cpu.run(1);
  }
};
}  // namespace

TEST_F(CpuFixture, LoadStoreExchange) {
  put(0200, 012345670);
  one("LDA 200");
  EXPECT_EQ(r.a, 012345670u);
  one("LDB 200");
  EXPECT_EQ(r.b, 012345670u);
  one("LDX 200");
  EXPECT_EQ(r.x, 012345670u);
  r.a = 5;
  one("STA 201");
  EXPECT_EQ(mem(0201), 5u);
  r.b = 6;
  one("STB 202");
  EXPECT_EQ(mem(0202), 6u);
  r.x = 7;
  one("STX 203");
  EXPECT_EQ(mem(0203), 7u);
  r.a = 1;
  one("XMA 200");
  EXPECT_EQ(r.a, 012345670u);
  EXPECT_EQ(mem(0200), 1u);
}

TEST_F(CpuFixture, TinyLoopTimesOnThe920) {
  Cpu c920;
  c920.memory().write(0100, 07600200);  // LDA 200
  c920.memory().write(0101, 0);         // HLT
  c920.memory().write(0200, 24);
  c920.regs().p = 0100;
  Stop s = c920.run();
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(s.p, 0102u);
  EXPECT_EQ(c920.regs().a, 24u);
  EXPECT_EQ(c920.cycles(), 3u);
  EXPECT_DOUBLE_EQ(c920.seconds(), 24e-6);
}

TEST_F(CpuFixture, AddSubtractOverflowAndCarryIntoX0) {
  put(0200, 037777777);
  r.a = 037777777;
  r.x = 0;
  one("ADD 200");
  EXPECT_EQ(r.a, 077777776u);
  EXPECT_TRUE(r.ov);
  EXPECT_EQ(r.x, 0u);  // no carry out of bit 0
  r.ov = false;
  r.a = 077777777;
  put(0200, 1);
  one("ADD 200");
  EXPECT_EQ(r.a, 0u);
  EXPECT_FALSE(r.ov);
  EXPECT_EQ(r.x, 040000000u);  // 930: carry into X bit 0
  r.a = 5;
  put(0200, 7);
  one("SUB 200");
  EXPECT_EQ(r.a, from_signed(-2));
  EXPECT_FALSE(r.ov);
  r.a = 040000000;  // -1 - 1 overflows
  put(0200, 1);
  one("SUB 200");
  EXPECT_TRUE(r.ov);
  // ADC/SUC use X bit 0 as carry-in and clear OV first.
  r.ov = true;
  r.x = 040000000;
  r.a = 1;
  put(0200, 1);
  one("ADC 200");
  EXPECT_EQ(r.a, 3u);
  EXPECT_FALSE(r.ov);
  r.x = 0;
  r.a = 5;
  one("SUC 200");  // 5 + ~1 + 0 = 3
  EXPECT_EQ(r.a, 3u);
}

// The 920 carries into X bit 0 as the 930 does: the Digitek 920/930 FORTRAN II
// compiler depends on it (sds-software golden runs S1-S4 give "NUMBER" errors on valid
// source without it, and match SIMH byte for byte with it; tests/io/golden_test.cpp).
TEST_F(CpuFixture, The920CarriesIntoXBit0LikeThe930) {
  Cpu c;  // 920
  c.regs().a = 077777777;
  c.memory().write(0200, 1);
  c.memory().write(0100, 05500200);
  c.regs().p = 0100;
  c.run(1);
  EXPECT_EQ(c.regs().a, 0u);
  EXPECT_EQ(c.regs().x, 040000000u);
  CpuConfig keep = CpuConfig::sds920();
  keep.carry_into_x0 = false;  // the other reading of sds920.md §4.2, still selectable
  Cpu d(keep);
  d.regs().a = 077777777;
  d.memory().write(0200, 1);
  d.memory().write(0100, 05500200);
  d.regs().p = 0100;
  d.run(1);
  EXPECT_EQ(d.regs().x, 0u);
}

TEST_F(CpuFixture, MemoryIncrementAddAndReduce) {
  put(0200, 037777777);
  one("MIN 200");
  EXPECT_EQ(mem(0200), 040000000u);
  EXPECT_TRUE(r.ov);
  r.ov = false;
  r.a = 3;
  put(0200, 4);
  one("ADM 200");
  EXPECT_EQ(mem(0200), 7u);
  EXPECT_EQ(r.a, 3u);
  // SKR: decrement, skip if the result is negative.
  put(0200, 1);
  one("SKR 200");
  EXPECT_EQ(mem(0200), 0u);
  EXPECT_EQ(r.p, 0101u);
  one("SKR 200");
  EXPECT_EQ(mem(0200), 077777777u);
  EXPECT_EQ(r.p, 0102u);
}

TEST_F(CpuFixture, Logical) {
  put(0200, 0707070);
  r.a = 0770077;
  one("ETR 200");
  EXPECT_EQ(r.a, 0700070u);
  r.a = 0770077;
  one("MRG 200");
  EXPECT_EQ(r.a, 0777077u);
  r.a = 0770077;
  one("EOR 200");
  EXPECT_EQ(r.a, 0077007u);
}

TEST_F(CpuFixture, Skips) {
  auto skipped = [&](const char* text) {
    one(text);
    return r.p == 0102;
  };
  put(0200, 5);
  r.a = 5;
  EXPECT_TRUE(skipped("SKE 200"));
  r.a = 6;
  EXPECT_FALSE(skipped("SKE 200"));
  EXPECT_TRUE(skipped("SKG 200"));
  r.a = 077777777;  // -1 is not greater than 5
  EXPECT_FALSE(skipped("SKG 200"));
  r.a = 2;
  EXPECT_TRUE(skipped("SKA 200"));  // 2 & 5 == 0
  r.a = 4;
  EXPECT_FALSE(skipped("SKA 200"));
  r.b = 2;
  EXPECT_TRUE(skipped("SKB 200"));
  r.b = 1;
  EXPECT_FALSE(skipped("SKB 200"));
  put(0200, 040000000);
  EXPECT_TRUE(skipped("SKN 200"));
  put(0200, 037777777);
  EXPECT_FALSE(skipped("SKN 200"));
  r.a = 0123, r.b = 0707;  // SKM: equal on the B mask
  put(0200, 0173);
  EXPECT_TRUE(skipped("SKM 200"));
  r.b = 0777;
  EXPECT_FALSE(skipped("SKM 200"));
}

TEST_F(CpuFixture, SkdDifferencesExponents) {  // sds920.md §4.7
  r.b = 5;
  put(0200, 3);
  one("SKD 200");
  EXPECT_EQ(r.x, 2u);
  EXPECT_EQ(r.p, 0101u);
  r.b = 3;
  put(0200, 5);
  one("SKD 200");
  EXPECT_EQ(r.x, 2u);
  EXPECT_EQ(r.p, 0102u);
}

TEST_F(CpuFixture, BranchesMarkAndReturn) {
  one("BRU 300");
  EXPECT_EQ(r.p, 0300u);
  // BRM at 01517 with OV set, manual example: M[522] = 40001517, P = 523 (920 mark).
  Cpu c;
  c.regs().ov = true;
  c.memory().write(01517, *assemble_instruction("BRM 522").word);
  c.regs().p = 01517;
  c.run(1);
  EXPECT_EQ(c.memory().read(0522), 040001517u);
  EXPECT_EQ(c.regs().p, 0523u);
  // The 930 mode stores SIMH's memory-extension bits too.
  r.ov = true;
  one("BRM 400");
  EXPECT_EQ(mem(0400), 043200100u);
  // BRR: P <- M+1, OV <- OV or M bit 0 (manual example: 3220 -> 3221).
  r.ov = false;
  put(02000, 03220);
  one("BRR 2000");
  EXPECT_EQ(r.p, 03221u);
  EXPECT_FALSE(r.ov);
  put(02000, 040003220);
  one("BRR 2000");
  EXPECT_TRUE(r.ov);
}

TEST_F(CpuFixture, BrxTestsBit9AndCountsPasses) {
  // LDX =-3; loop: MIN 300; BRX loop -> three passes (EXP t5).
  put(0200, from_signed(-3));
  put(0100, "LDX 200");
  put(0101, "MIN 300");
  put(0102, "BRX 101");
  put(0103, "HLT");
  r.p = 0100;
  EXPECT_EQ(cpu.run().reason, StopReason::Halt);
  EXPECT_EQ(mem(0300), 3u);
  EXPECT_EQ(r.x, 0u);
  // Only bit 9 of the new X decides: 000037777 + 1 = 000040000 branches although X is
  // positive; 077737777 + 1 = 077740000 branches; 077677777 + 1 = 077700000 does not.
  for (auto [x, branch] : {std::pair{000037777u, true}, {077737777u, true}, {077677777u, false}}) {
    r.x = x;
    put(0100, "BRX 300");
    r.p = 0100;
    cpu.run(1);
    EXPECT_EQ(r.p, branch ? 0300u : 0101u) << std::oct << x;
  }
}

TEST_F(CpuFixture, ExuExecutesInPlaceAndChains) {
  put(0200, 07600300);  // LDA 300
  put(0300, 42);
  one("EXU 200");
  EXPECT_EQ(r.a, 42u);
  EXPECT_EQ(r.p, 0101u);
  // EXU of EXU of a skip: the skip returns to EXU+2.
  put(0201, *assemble_instruction("EXU 202").word);
  put(0202, *assemble_instruction("SKE 300").word);
  one("EXU 201");
  EXPECT_EQ(r.p, 0102u);
  // A BRM reached through EXU marks the EXU's own location.
  put(0203, *assemble_instruction("BRM 400").word);
  r.ov = false;
  one("EXU 203");
  EXPECT_EQ(mem(0400) & kAddrMask, 0100u);
  EXPECT_EQ(r.p, 0401u);
  // An EXU loop stops at the indirect limit instead of hanging.
  put(0204, *assemble_instruction("EXU 204").word);
  EXPECT_EQ(one("EXU 204").reason, StopReason::IndirectLimit);
}

TEST_F(CpuFixture, IndexingAtEveryIndirectLevel) {
  r.x = 10;
  put(0200, Word{0});
  put(0212, 011);
  one("LDA 200,2");  // 200 + X
  EXPECT_EQ(r.a, 011u);
  // LDA* 300,2: level 1 at 300+X = 312 holds 020000400 (indexed pointer 400): 400+X = 412.
  put(0312, 020000400);
  put(0412, 0777);
  one("LDA* 300,2");
  EXPECT_EQ(r.a, 0777u);
  // Two levels: 500 -> *600 -> 700
  put(0500, 040600);
  put(0600, 0700);
  put(0700, 5);
  r.x = 0;
  const Cycle before = cpu.cycles();
  one("LDA* 500");
  EXPECT_EQ(r.a, 5u);
  EXPECT_EQ(cpu.cycles() - before, 2u + 2u);  // LDA 2 + one cycle per indirect level
  // A pointer to itself stops with the SIMH message.
  put(0210, 040210);
  Stop s = one("LDA* 210");
  EXPECT_EQ(s.reason, StopReason::IndirectLimit);
  EXPECT_EQ(r.p, 0100u);
}

TEST_F(CpuFixture, ShiftCountIndexingUsesNineBits) {  // sds920.md §2.3
  r.a = 040000000, r.b = 0;
  r.x = 2;
  one("RSH 2,2");  // count 2 + 2 = 4
  EXPECT_EQ(r.a, 076000000u);
  // X = 0776 + count 2 = 01000: only the low 9 bits count -> 0 positions.
  r.a = 040000000;
  r.x = 0776;
  one("RSH 2,2");
  EXPECT_EQ(r.a, 040000000u);
}

TEST_F(CpuFixture, Shifts) {  // examples of sds920.md §4.8 (EXP t4, t8)
  r.a = 040000000, r.b = 0;
  one("RSH 4");
  EXPECT_EQ(r.a, 076000000u);
  r.a = 040000000, r.b = 0;
  one("RSH 60");  // 48 or more: all sign
  EXPECT_EQ(r.a, 077777777u);
  EXPECT_EQ(r.b, 077777777u);
  r.a = 012345670, r.b = 076543210;
  one("LCY 14");
  EXPECT_EQ(r.a, 056707654u);
  EXPECT_EQ(r.b, 032101234u);
  r.a = 012345670, r.b = 076543210;
  one("RCY 60");  // 48 = full turn; 060 = 48 decimal
  EXPECT_EQ(r.a, 012345670u);
  EXPECT_EQ(r.b, 076543210u);
  r.a = 040000000, r.b = 0;
  one("LRSH 4");
  EXPECT_EQ(r.a, 02000000u);
  r.ov = false;
  r.a = 020000000;
  one("LSH 1");
  EXPECT_EQ(r.a, 040000000u);
  EXPECT_TRUE(r.ov);
  r.ov = false;
  r.a = 0, r.b = 1;
  one("LSH 27");  // 23 decimal: B's bit 23 moves to B bit 0, no overflow
  EXPECT_EQ(r.b, 040000000u);
  EXPECT_FALSE(r.ov);
  // NOD 60 of A=1: normalizes in 22 shifts, X counts down by 22.
  r.a = 1, r.b = 0, r.x = 0;
  one("NOD 60");
  EXPECT_EQ(r.a, 020000000u);
  EXPECT_EQ(r.x, 077777752u);
}

// NOD against the manual's rule done one shift at a time: shift AB left while its bits 0 and
// 1 agree, at most the count, X down by the shifts (zero, -1, one bit anywhere, counts 0-777,
// random words; every loop of the CPU).
TEST_F(CpuFixture, NormalizeAsShiftByShift) {
  std::mt19937 rng(920);
  for (int i = 0; i < 3000; ++i) {
    std::uint64_t v = i < 96 ? (i % 2 ? std::uint64_t{1} << (i / 2) : ~(std::uint64_t{1} << (i / 2))) : rng();
    v = i % 97 == 0 ? 0 : i % 89 == 0 ? ~std::uint64_t{0} : (v << 24 ^ rng());
    v &= (std::uint64_t{1} << 48) - 1;
    const unsigned n = i % 7 == 0 ? rng() % 01000 : rng() % 060;
    std::uint64_t want = v;
    unsigned done = 0;
    while (done < n && !(((want >> 47) ^ (want >> 46)) & 1)) want = (want << 1) & ((std::uint64_t{1} << 48) - 1), ++done;
    for (Cpu::Loop loop : {Cpu::Loop::Plain, Cpu::Loop::Fused}) {
      cpu.set_loop(loop);
      r.a = static_cast<Word>(v >> 24), r.b = static_cast<Word>(v & kWordMask), r.x = 0100;
      put(0100, isa::find("NOD")->word | n);
      r.p = 0100;
      cpu.run(1);
      ASSERT_EQ(r.a, static_cast<Word>(want >> 24)) << octal(v >> 24) << ' ' << octal(v & kWordMask) << " NOD " << n;
      ASSERT_EQ(r.b, static_cast<Word>(want & kWordMask)) << octal(v >> 24) << ' ' << octal(v & kWordMask) << " NOD " << n;
      ASSERT_EQ(r.x, (0100 - done) & kWordMask) << octal(v >> 24) << ' ' << octal(v & kWordMask) << " NOD " << n;
    }
  }
}

TEST_F(CpuFixture, MultiplyAndDivide) {
  r.a = 040000000;
  r.ov = false;
  put(0200, 040000000);
  one("MUL 200");  // (-1) x (-1)
  EXPECT_TRUE(r.ov);
  r.a = 0, r.b = 0200, r.ov = false;
  put(0200, 7);
  one("DIV 200");
  EXPECT_EQ(r.a, 011u);
  EXPECT_EQ(r.b, 1u);
  EXPECT_FALSE(r.ov);
  r.a = 1, r.b = 0;
  put(0200, Word{0});
  one("DIV 200");  // divide by zero
  EXPECT_TRUE(r.ov);
}

TEST_F(CpuFixture, RegisterChange) {  // EXP t4: XAB, CNA, CAX on A=12345670 B=76543210
  r.a = 012345670, r.b = 076543210;
  one("XAB");
  one("CNA");
  one("CAX");
  EXPECT_EQ(r.a, 01234570u + 0u);
  EXPECT_EQ(r.b, 012345670u);
  EXPECT_EQ(r.x, 01234570u);
  // SYMBOL's combined 910/930 words: BAC 04610012, ABC 04620005, CLR 04630003.
  r.a = 1, r.b = 2;
  one("BAC");
  EXPECT_EQ(r.a, 2u);
  EXPECT_EQ(r.b, 0u);
  r.a = 3, r.b = 4;
  one("ABC");
  EXPECT_EQ(r.a, 0u);
  EXPECT_EQ(r.b, 3u);
  one("CLR");
  EXPECT_EQ(r.a | r.b, 0u);
  // Exponent field: STE puts B's 9-bit exponent, sign-extended, into X.
  r.b = 012345777, r.x = 0;
  one("STE");
  EXPECT_EQ(r.x, 077777777u);
  EXPECT_EQ(r.b, 012345000u);
  r.x = 5;
  one("LDE");
  EXPECT_EQ(r.b, 012345005u);
  one("CLX");
  EXPECT_EQ(r.x, 0u);
}

TEST_F(CpuFixture, EaxKeepsHighBitsOfX) {
  r.x = 010;
  one("EAX 1000,2");
  EXPECT_EQ(r.x, 01010u);
  put(0304, 02000);
  r.x = 077700000;
  one("EAX* 304");
  EXPECT_EQ(r.x, 077702000u);
}

TEST_F(CpuFixture, ProgrammedOperatorTrapAndReturn) {  // sds920.md §5, EXP t3
  put(0153, "BRU 700");
  put(0700, "LDA* 0");
  put(0701, "BRR 0");
  put(0600, 04321);
  put(0500, 015300600);  // POP 53,600
  put(0501, "HLT");
  r.ov = true;
  r.p = 0500;
  cpu.run(1);
  EXPECT_EQ(mem(0), 043240500u);  // OV, EM bits (930), indirect bit, address of the POP
  EXPECT_EQ(r.p, 0153u);
  EXPECT_FALSE(r.ov);  // cleared on entry
  EXPECT_EQ(cpu.run().reason, StopReason::Halt);
  EXPECT_EQ(r.a, 04321u);
  EXPECT_EQ(r.p, 0502u);
  EXPECT_TRUE(r.ov);  // restored by BRR 0
}

TEST_F(CpuFixture, SystemCodes) {
  r.ov = true;
  one("OVT");  // overflow on: no skip, reset
  EXPECT_EQ(r.p, 0101u);
  EXPECT_FALSE(r.ov);
  one("OVT");
  EXPECT_EQ(r.p, 0102u);
  r.ov = true;
  one("ROV");
  EXPECT_FALSE(r.ov);
  one("BPT1");  // switch off: skip
  EXPECT_EQ(r.p, 0102u);
  cpu.set_breakpoint_switch(1, true);
  one("BPT1");
  EXPECT_EQ(r.p, 0101u);
  one("BPT4");
  EXPECT_EQ(r.p, 0102u);
  one("EIR");
  EXPECT_TRUE(cpu.interrupts_enabled());
  one("IET");
  EXPECT_EQ(r.p, 0102u);
  // Anything else reaches the bus; the bare CPU's bus has no devices.
  Stop s = one("EOM 2641");
  EXPECT_EQ(s.reason, StopReason::IoError);
  EXPECT_NE(s.message.find("no such device"), std::string::npos);
  EXPECT_EQ(r.p, 0100u);
}

namespace {
// The breakpoint-switch and overflow tests of one SKS word on a CPU: skip or not, by the
// rule of CpuConfig::sks_rule (cpu.h), as the tested conditions call for.
bool expected_skip(SksRule rule, Word word, unsigned switches, bool ov) {
  bool any = false, all = true;
  for (int n = 1; n <= 4; ++n)
    if (word & isa::find("BPT" + std::to_string(n))->word & 07777) {
      const bool skip = !((switches >> (n - 1)) & 1);
      any = any || skip, all = all && skip;
    }
  const bool ovt = word & isa::find("OVT")->word & 07777;
  if (ovt) any = any || !ov, all = all && !ov;
  return rule == SksRule::Simh ? (ovt ? !ov : any) : all;
}
}  // namespace

// SKS for each breakpoint switch alone, on a bare CPU (no bus): switch off skips, on does
// not, and none of them reaches the bus (BPT3, 20100, once stopped "no such device").
TEST(SystemCodes, EachBreakpointSwitchAloneOnABareCpu) {
  for (SksRule rule : {SksRule::AllClear, SksRule::Simh}) {
    for (int n = 1; n <= 4; ++n) {
      for (bool on : {false, true}) {
        CpuConfig cfg;
        cfg.sks_rule = rule;
        Cpu cpu(cfg);
        cpu.set_breakpoint_switch(n, on);
        cpu.memory().write(0100, isa::find("BPT" + std::to_string(n))->word);
        cpu.regs().p = 0100;
        const Stop s = cpu.run(1);
        EXPECT_EQ(s.reason, StopReason::StepDone) << "BPT" << n << ": " << s.message;
        EXPECT_EQ(cpu.regs().p, on ? 0101u : 0102u) << "BPT" << n << (on ? " on" : " off");
        EXPECT_EQ(cpu.cycles(), isa::find("SKS")->cycles);
      }
    }
  }
}

// Every combination of the four switch tests, with and without OVT, under every switch
// setting and OV, by both rules; OVT resets OV in any case.
TEST(SystemCodes, BreakpointSwitchesCombinedOnABareCpu) {
  const Word sks = isa::find("SKS")->word | (isa::find("BPT1")->word & 030000);
  for (SksRule rule : {SksRule::AllClear, SksRule::Simh}) {
    CpuConfig cfg;
    cfg.sks_rule = rule;
    Cpu cpu(cfg);
    int cases = 0;
    for (unsigned switches = 0; switches < 16; ++switches)
      for (unsigned tests = 1; tests < 16; ++tests)
        for (bool with_ovt : {false, true})
          for (bool ov : {false, true}) {
            Word word = sks | (with_ovt ? isa::find("OVT")->word & 07777 : 0);
            for (int n = 1; n <= 4; ++n)
              if (tests & (1u << (n - 1))) word |= isa::find("BPT" + std::to_string(n))->word & 07777;
            for (int n = 1; n <= 4; ++n) cpu.set_breakpoint_switch(n, (switches >> (n - 1)) & 1);
            cpu.memory().write(0100, word);
            cpu.regs().p = 0100;
            cpu.regs().ov = ov;
            ASSERT_EQ(cpu.run(1).reason, StopReason::StepDone) << octal(word);
            EXPECT_EQ(cpu.regs().p == 0102u, expected_skip(rule, word, switches, ov))
                << octal(word) << " switches " << switches << " OV " << ov
                << (rule == SksRule::Simh ? " (simh)" : " (all clear)");
            EXPECT_EQ(cpu.regs().ov, ov && !with_ovt) << octal(word);
            ++cases;
          }
    EXPECT_EQ(cases, 16 * 15 * 4);
  }
}

// A system word that tests nothing: no signal is set, so it skips; SIMH does not. The W
// buffer tests are the bus's: a bare CPU has none, also when a switch test rides along.
TEST(SystemCodes, EmptyWordAndBufferTestsOnABareCpu) {
  const Word sks20000 = isa::find("SKS")->word | (isa::find("BPT1")->word & 030000);
  for (SksRule rule : {SksRule::AllClear, SksRule::Simh}) {
    CpuConfig cfg;
    cfg.sks_rule = rule;
    Cpu cpu(cfg);
    cpu.memory().write(0100, sks20000);
    cpu.regs().p = 0100;
    EXPECT_EQ(cpu.run(1).reason, StopReason::StepDone);
    EXPECT_EQ(cpu.regs().p, rule == SksRule::AllClear ? 0102u : 0101u);
  }
  Cpu cpu;
  for (Word w : {isa::find("BRTW")->word, isa::find("BRTW")->word | isa::find("BPT1")->word}) {
    cpu.memory().write(0100, w);
    cpu.regs().p = 0100;
    const Stop s = cpu.run(1);
    EXPECT_EQ(s.reason, StopReason::IoError) << octal(w);
    EXPECT_NE(s.message.find("no such device: SKS 21000"), std::string::npos) << s.message;
    EXPECT_EQ(cpu.regs().p, 0100u);
  }
}

// System EOMs: ROV, EIR, DIR, REO are the CPU's, also combined; the clock's bits go to the bus.
TEST(SystemCodes, SystemEomCodesCombine) {
  Cpu cpu;
  cpu.regs().ov = true;
  cpu.memory().write(0100, isa::find("ROV")->word | isa::find("EIR")->word);
  cpu.regs().p = 0100;
  EXPECT_EQ(cpu.run(1).reason, StopReason::StepDone);
  EXPECT_FALSE(cpu.regs().ov);
  EXPECT_TRUE(cpu.interrupts_enabled());
  cpu.regs().x = 01000;  // X bits 14, 15 differ: REO sets OV
  cpu.memory().write(0101, isa::find("REO")->word | isa::find("DIR")->word);
  EXPECT_EQ(cpu.run(1).reason, StopReason::StepDone);
  EXPECT_TRUE(cpu.regs().ov);
  EXPECT_FALSE(cpu.interrupts_enabled());
  cpu.memory().write(0102, isa::find("ROV")->word | 0100);  // + arm clock: a device's
  const Stop s = cpu.run(1);
  EXPECT_EQ(s.reason, StopReason::IoError);
  EXPECT_NE(s.message.find("EOM 20100"), std::string::npos) << s.message;
  EXPECT_FALSE(cpu.regs().ov);  // the CPU's part was done
}

TEST_F(CpuFixture, UnassignedOpcodes) {
  put(0100, 00300000);
  r.p = 0100;
  Stop s = cpu.run(1);
  EXPECT_EQ(s.reason, StopReason::Unassigned);
  EXPECT_EQ(r.p, 0100u);
  CpuConfig c = cpu.config();
  c.unassigned_stops = false;
  cpu.configure(c);
  EXPECT_EQ(cpu.run(1).reason, StopReason::StepDone);
  EXPECT_EQ(r.p, 0101u);
  // EOD exists only on the 930.
  Cpu c920;
  c920.memory().write(0100, 00600000);
  c920.regs().p = 0100;
  EXPECT_EQ(c920.run(1).reason, StopReason::Unassigned);
}

// The run loop's handler table against the one ISA table: every primary opcode (and shift)
// the table gives a model executes on that model (it may halt, wait or stall, but is not
// unassigned), and every other primary opcode stops as unassigned, in both loops.
TEST(CpuDecode, HandlersCoverExactlyTheIsaTablesPrimaryOpcodes) {
  for (const CpuConfig& cfg : {CpuConfig::sds920(), CpuConfig::sds930()}) {
    for (Word op = 0; op < 0100; ++op) {
      bool listed = false;
      Word word = op << 15;
      // A primary row, or (066/067) the first shift row: the opcode with a valid sub-op.
      for (const Instruction& in : isa::kTable)
        if (!listed && in.opcode() == op && (in.models & cfg.model) &&
            (in.primary() || in.form == Form::Shift))
          listed = true, word = in.word;
      for (bool debug : {false, true}) {
        Cpu cpu(cfg);
        cpu.memory().write(0100, word);
        cpu.regs().p = 0100;
        if (debug) cpu.set_breakpoint(07777, true);  // a breakpoint anywhere selects the debug loop
        const Stop s = cpu.run(1);
        EXPECT_EQ(s.reason == StopReason::Unassigned, !listed)
            << "opcode " << std::oct << op << (cfg.model == k920 ? " on the 920" : " on the 930")
            << (debug ? ", debug loop" : "");
      }
    }
  }
}

TEST_F(CpuFixture, HaltAndMemorySize) {
  Stop s = one("HLT");
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(r.p, 0101u);
  cpu.memory().resize(4096);
  put(010000, 5);  // beyond 4K: ignored
  EXPECT_EQ(mem(010000), 0u);
  r.a = 7;
  one("STA 10000");
  EXPECT_EQ(mem(010000), 0u);
}

// The CPU reads core without a size test (CoreMemory::fetch): words beyond the installed
// size must read 0 however they got there, also as operands, indirect words and fetches.
TEST_F(CpuFixture, NotInstalledWordsReadZero) {
  put(010000, 05);
  put(010001, 07600200);  // LDA 200, then out of reach
  put(0200, 7);
  cpu.memory().resize(4096);
  r.a = 1;
  one("LDA 10000");
  EXPECT_EQ(r.a, 0u);
  r.a = 1;
  put(0201, 050000);  // LDA* 201 -> *10000, which reads 0: the operand is M[0]
  put(0, 3);
  one("LDA* 201");
  EXPECT_EQ(r.a, 3u);
  r.p = 010001;           // fetch beyond 4K: the word reads 0, HLT
  EXPECT_EQ(cpu.run(1).reason, StopReason::Halt);
  cpu.memory().resize(CoreMemory::kMaxWords);
  EXPECT_EQ(mem(010000), 0u);
  EXPECT_EQ(mem(010001), 0u);
}

TEST_F(CpuFixture, BreakpointsStopBeforeAndHistoryRecords) {
  put(0100, "LDA 200");
  put(0101, "ADD 200");
  put(0102, "HLT");
  put(0200, 2);
  cpu.set_breakpoint(0101, true);
  cpu.set_history(8);
  r.p = 0100;
  Stop s = cpu.run();
  EXPECT_EQ(s.reason, StopReason::Breakpoint);
  EXPECT_EQ(r.p, 0101u);
  EXPECT_EQ(r.a, 2u);
  s = cpu.run();  // continuing from a breakpoint executes it
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(r.a, 4u);
  auto h = cpu.history(8);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[1].p, 0101u);
  EXPECT_EQ(h[1].a, 2u);  // before execution
  EXPECT_EQ(h[1].ea, 0200u);
}

TEST_F(CpuFixture, ClockChargesTheTableAndTheConfiguration) {
  Cpu c;  // 920, 8 us
  auto load = [&](const char* text) {
    c.memory().write(0100, *assemble_instruction(text).word);
    c.regs().p = 0100;
    const Cycle t0 = c.cycles();
    c.run(1);
    return c.cycles() - t0;
  };
  EXPECT_EQ(load("ADD 200"), 2u);
  EXPECT_EQ(load("MUL 200"), 4u);
  EXPECT_EQ(load("DIV 200"), 10u);
  EXPECT_EQ(load("RSH 4"), 2u);
  EXPECT_EQ(load("MIN 200"), 3u);
  c.regs().x = 077777777;
  EXPECT_EQ(load("BRX 300"), 2u);  // X -> 0: no branch costs 2
  c.regs().x = 077777770;
  EXPECT_EQ(load("BRX 300"), 1u);
  CpuConfig cfg = c.config();
  cfg.mul_cycles = 16;  // Wikipedia's 128 us instead of the brochure's 32 us
  cfg.shift_cycles_per_position = 0.5;
  c.configure(cfg);
  EXPECT_EQ(load("MUL 200"), 16u);
  EXPECT_EQ(load("RSH 10"), 2u + 4u);
  EXPECT_DOUBLE_EQ(c.config().cycle_us, 8.0);
}
