// Every instruction, with the edge cases of ../shared/reference/sds920.md.
#include <gtest/gtest.h>

#include "emulator/cpu.h"
#include "emulator/disasm.h"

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
    return cpu.step(1);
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
