// The console speaks SIMH: deposit/examine formats, stop messages, scripts, errors.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "emulator/console.h"
#include "emulator/snapshot.h"

using namespace sds;

namespace {
struct ConsoleFixture : ::testing::Test {
  Cpu cpu;
  std::ostringstream out, err;
  Console con{cpu, out, err};
  std::string run(const std::string& lines) {
    out.str("");
    std::istringstream in(lines);
    for (std::string l; std::getline(in, l);) con.execute(l);
    return out.str();
  }
};
}  // namespace

TEST_F(ConsoleFixture, TinyLoopFromTheReference) {  // sds920.md §11.1, observed on SIMH
  std::string o = run(
      "set cpu 16K\nd 100 LDA 200\nd 101 ADD 201\nd 102 SKR 202\nd 103 BRU 101\nd 104 STA 200\n"
      "d 105 HLT\nd 200 0\nd 201 5\nd 202 3\nd p 100\ngo\nex a\nex 200-202\n");
  EXPECT_EQ(o, "\nHALT instruction, P: 00106 (HLT)\nA:\t00000024\n200:\t00000024\n201:\t00000005\n202:\t77777777\n");
  EXPECT_EQ(err.str(), "");
}

TEST_F(ConsoleFixture, BreakpointStepAndSymbolicExamine) {
  std::string o = run(
      "d 100 LDA 200\nd 101 ADD 201\nd 102 SKR 202\nd 103 BRU 101\nd 104 STA 200\nd 200 0\nd 201 5\n"
      "d 202 3\nd p 100\nbr 103\ngo\nex a\nex -m 100-101\nnobr 103\nstep\nstep 2\nex p,ov\n");
  EXPECT_EQ(o,
            "\nBreakpoint, P: 00103 (BRU 101)\nA:\t00000005\n100:\tLDA 200\n101:\tADD 201\n"
            "\nStep expired, P: 00101 (ADD 201)\n\nStep expired, P: 00103 (BRU 101)\nP:\t00103\nOV:\t0\n");
}

TEST_F(ConsoleFixture, RegistersAndSwitches) {
  std::string o = run("d a 12345670\nd x 77777777\nd ov 1\nd bpt1 1\nex a\nex x\nex ov\nex bpt1\nex bpt2\nex -d a\n");
  // -d pads to the width of the largest value, as SIMH 3.8-1 prints it.
  EXPECT_EQ(o, "A:\t12345670\nX:\t77777777\nOV:\t1\nBPT1:\t1\nBPT2:\t0\nA:\t02739128\n");
  EXPECT_TRUE(cpu.breakpoint_switch(1));
}

TEST_F(ConsoleFixture, BadLinesAreReportedAndTheScriptGoesOn) {
  const std::string path = testing::TempDir() + "bad.sim";
  std::ofstream(path) << "d 100 LDA 200\nex foo\nfrobnicate\nd 100 FOO 1\nd 77777 1\nex 100\n";
  EXPECT_EQ(con.run_script(path), 1);
  EXPECT_EQ(out.str(), "100:\t07600200\n");
  EXPECT_NE(err.str().find(path + ":2: "), std::string::npos) << err.str();
  EXPECT_NE(err.str().find(path + ":3: Unknown command"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find(path + ":4: "), std::string::npos) << err.str();
  EXPECT_NE(err.str().find(path + ":5: "), std::string::npos) << err.str();
  EXPECT_EQ(con.run_script(testing::TempDir() + "does-not-exist.sim"), 2);
}

TEST_F(ConsoleFixture, MemorySizeAndModel) {
  run("set cpu 4k\n");
  EXPECT_EQ(cpu.memory().size(), 4096u);
  EXPECT_FALSE(con.execute("d 10000 1"));
  run("set cpu 930\n");
  EXPECT_EQ(cpu.config().model, k930);
  EXPECT_DOUBLE_EQ(cpu.config().cycle_us, 1.75);
  EXPECT_FALSE(con.execute("set cpu 32k"));
}

TEST_F(ConsoleFixture, History) {
  std::string o = run("set cpu history=4\nd 100 LDA 200\nd 101 ADD 200\nd 102 HLT\nd 200 3\ngo 100\nshow cpu history=2\n");
  EXPECT_EQ(o,
            "\nHALT instruction, P: 00103 (HLT)\nPC    OV A        B        X        EA    IR\n\n"
            "00101 0  00000003 00000000 00000000 00200 ADD 200\n"
            "00102 0  00000006 00000000 00000000 00200 HLT\n");
}

// save_state/restore_state (the console's save and restore): the configuration,
// registers, switches, clock and core come back; a bad file changes nothing and says
// where it is bad.
TEST(Snapshot, RestoresWhatWasSaved) {
  Cpu a(CpuConfig::sds930());
  a.memory().resize(8192);
  a.memory().write(0100, 012345670);
  a.memory().write(0101, 1);
  a.memory().write(017777, 077777777);
  a.regs().a = 5, a.regs().x = 077, a.regs().p = 0123, a.regs().ov = true;
  a.set_breakpoint_switch(2, true);
  a.set_clock(1234, 567, 89);
  const std::string text = save_state(a);
  Cpu b;
  ASSERT_EQ(restore_state(text, "s.sav", b), "");
  EXPECT_EQ(b.config().model, k930);
  EXPECT_EQ(b.memory().size(), 8192u);
  EXPECT_EQ(b.memory().read(0100), 012345670u);
  EXPECT_EQ(b.memory().read(017777), 077777777u);
  EXPECT_EQ(b.regs().a, 5u);
  EXPECT_EQ(b.regs().x, 077u);
  EXPECT_EQ(b.regs().p, 0123u);
  EXPECT_TRUE(b.regs().ov);
  EXPECT_TRUE(b.breakpoint_switch(2));
  EXPECT_EQ(b.cycles(), 1234u);
  EXPECT_EQ(b.instructions(), 567u);
  EXPECT_EQ(save_state(b), text);

  Cpu c;
  std::string bad = text;
  bad.replace(bad.find("REGISTERS"), 9, "REGISTRES");
  const std::string e = restore_state(bad, "s.sav", c);
  EXPECT_EQ(e.rfind("s.sav:", 0), 0u) << e;
  EXPECT_EQ(c.regs().a, 0u);
  EXPECT_EQ(c.memory().read(0100), 0u);
}

// A line of form feeds or vertical tabs is blank, as in SIMH (found by fuzz_console: it
// reached the command lookup with no words).
TEST_F(ConsoleFixture, ALineOfOtherWhiteSpaceIsBlank) {
  EXPECT_TRUE(con.execute("\f\f\f"));
  EXPECT_TRUE(con.execute(" \v\t\f "));
  EXPECT_EQ(run("\f\nd 100 5\nex 100\n"), "100:\t00000005\n");
  EXPECT_EQ(err.str(), "");
}
