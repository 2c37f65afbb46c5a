// The operator procedure: parse errors with file:line, PAUSEs answered with switches,
// typed lines and RUN, the limits.
#include <gtest/gtest.h>

#include <sstream>

#include "emulator/operator.h"

using namespace sds;

namespace {
struct Rig {
  std::ostringstream out, err, log;
  Machine m{out, err};
  Operator op{m, log};
  void d(const std::string& what) { ASSERT_TRUE(m.console().execute("d " + what)) << what; }
  void program() {
    d("100 HLT");
    d("101 NOP 1");    // PAUSE 1
    d("102 SKS 20400");  // BPT1: skip if switch 1 is off
    d("103 BRU 110");
    d("104 HLT");
    d("105 NOP 2");    // PAUSE 2: reached only with switch 1 off
    d("110 EOM 2601");  // the typewriter keyboard, 4 characters a word
    d("111 WIM 200");
    d("112 HLT");
    d("113 NOP 3");
  }
};
}  // namespace

TEST(Operator, AnswersPausesWithSwitchesTypingAndRun) {
  Rig r;
  r.program();
  ASSERT_EQ(r.op.parse("start go 100\n"
                       "on pause 1   # the first stop\n"
                       "  switch 1 on\n"
                       "  type \"ABC\"\n"
                       "  run\n"
                       "on pause 2\n"
                       "  stop\n"
                       "on pause 3\n"
                       "  stop\n",
                       "t.op"),
            "");
  EXPECT_EQ(r.op.run(), 0);
  EXPECT_EQ(r.op.halts(), 2u);
  EXPECT_TRUE(r.m.cpu().breakpoint_switch(1));
  EXPECT_EQ(r.m.cpu().memory().read(0200), 021222352u);  // A B C CR
  EXPECT_EQ(r.m.cpu().regs().p, 0113u);
  EXPECT_NE(r.log.str().find("HALT instruction, P: 00101 (NOP 1)"), std::string::npos) << r.log.str();
  EXPECT_EQ(r.m.typewriter().printed(), "ABC\r\n");  // the typewriter's own copy
}

TEST(Operator, UnansweredStopEndsWithStatusOne) {
  Rig r;
  r.program();
  ASSERT_EQ(r.op.parse("start go 100\non pause 1\n  run\n", "t.op"), "");
  EXPECT_EQ(r.op.run(), 1);  // PAUSE 2 has no block
  EXPECT_NE(r.log.str().find("no procedure for this stop"), std::string::npos);
}

TEST(Operator, TimeLimit) {
  Rig r;
  r.d("100 BRU 100");
  ASSERT_EQ(r.op.parse("start go 100\nlimit time 0.5\n", "t.op"), "");
  EXPECT_EQ(r.op.run(), 0);
  EXPECT_NEAR(r.m.cpu().seconds(), 0.5, 0.001);
  EXPECT_NE(r.log.str().find("time limit"), std::string::npos);
}

TEST(Operator, BadProceduresSayWhereAndWhy) {
  Rig r;
  EXPECT_EQ(r.op.parse("start go 100\non pause 1\n  swich 1 on\n", "memo.op"),
            "memo.op:3: unknown action 'swich' (switch, set, reset, type, run, stop, do, wait)");
  Operator o2(r.m, r.log);
  EXPECT_EQ(o2.parse("run\n", "x.op"), "x.op:1: 'run' outside an 'on' block");
  Operator o3(r.m, r.log);
  EXPECT_EQ(o3.parse("on halt 9\n", "y.op"), "y.op:1: on halt needs an octal P: '9'");
  Operator o4(r.m, r.log);
  EXPECT_EQ(o4.parse("on pause 1\n  switch 5 on\n", "z.op"), "z.op:2: breakpoint switch must be 1-4");
  Operator o5(r.m, r.log);
  EXPECT_EQ(o5.load("/nonexistent/p.op"), "/nonexistent/p.op: cannot open operator procedure");
}

namespace {
// Types "ABCA" on the printer, reads a line from the keyboard into 200, PAUSE 3, again.
void prompt_program(Rig& r) {
  r.d("100 EOM 2641");  // the typewriter's printer, 4 characters a word
  r.d("101 MIW 300");
  r.d("102 TOPW");
  r.d("103 BRTW");      // skip when W is idle
  r.d("104 BRU 103");
  r.d("105 EOM 2601");  // its keyboard
  r.d("106 WIM 200");
  r.d("107 DSC");
  r.d("110 HLT");
  r.d("111 NOP 3");     // PAUSE 3
  r.d("112 BRU 100");
  r.d("300 21222321");  // A B C A
}
}  // namespace

TEST(Operator, TypedBlocksAnswerPromptsInFileOrderAndOnceBlocksAreUsedUp) {
  Rig r;
  prompt_program(r);
  ASSERT_EQ(r.op.parse("start go 100\n"
                       "on typed \"ABC\" once    # the first prompt\n"
                       "  switch 2 on\n"
                       "  type \"XYZ\"\n"
                       "  wait 0.5             # the program reads the line and pauses meanwhile\n"
                       "  switch 3 on\n"
                       "on pause 3 once\n"
                       "  run\n"
                       "on typed \"ABC\" once    # the second prompt\n"
                       "  type \"QRS\"\n"
                       "on pause 3 once\n"
                       "  stop\n",
                       "t.op"),
            "");
  EXPECT_EQ(r.op.run(), 0) << r.log.str();
  EXPECT_EQ(r.op.halts(), 2u);
  EXPECT_TRUE(r.m.cpu().breakpoint_switch(2));
  EXPECT_TRUE(r.m.cpu().breakpoint_switch(3));
  EXPECT_EQ(r.m.cpu().memory().read(0200), 050516252u);  // Q R S CR: the second block's line
  EXPECT_GE(r.m.cpu().seconds(), 0.5);
  EXPECT_EQ(r.m.typewriter().printed().substr(0, 8), "ABCAXYZ\r");
}

TEST(Operator, TypedBlockFiresAtItsNthOccurrence) {
  Rig r;
  prompt_program(r);
  ASSERT_EQ(r.op.parse("start go 100\n"
                       "on typed \"BC\" 2\n"
                       "  switch 4 on\n"
                       "  type \"Q\"\n"
                       "on typed \"BC\"          # not used up: every later occurrence\n"
                       "  type \"A\"\n"
                       "on pause 3\n"
                       "  run\n"
                       "limit halts 3\n",
                       "t.op"),
            "");
  // The first prompt finds no keys: nothing answers a program that waits for a key.
  EXPECT_EQ(r.op.run(), 1);
  EXPECT_FALSE(r.m.cpu().breakpoint_switch(4));
}

TEST(Operator, BadTypedBlocksSayWhereAndWhy) {
  Rig r;
  EXPECT_EQ(r.op.parse("on typed ABC\n", "t.op"),
            "t.op:1: on typed needs a quoted text: on typed \"TEXT\" [N] [once]");
  Rig r2;
  EXPECT_EQ(r2.op.parse("on pause 3\n  wait 1\n", "t.op"),
            "t.op:2: wait belongs in an 'on typed' block (the machine is halted here)");
  Rig r3;
  EXPECT_EQ(r3.op.parse("on typed \"X\"\n  run\n", "t.op"),
            "t.op:2: run in an 'on typed' block: the machine is already running");
  Rig r4;
  EXPECT_EQ(r4.op.parse("on typed \"X\" 0\n", "t.op"), "t.op:1: on typed: the occurrence counts from 1");
}
