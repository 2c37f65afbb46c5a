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
  // A PAUSE is logged as the memo numbers it (decimal), with P and the 920 time.
  EXPECT_NE(r.log.str().find("PAUSE 1, P: 00101, 920 time "), std::string::npos) << r.log.str();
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
  EXPECT_NE(r.log.str().find("[operator: limit time 0.5 s]"), std::string::npos) << r.log.str();
}

// The same block answering the same stop again and again is a runaway: `limit repeats`
// (100 unless the procedure says) ends it with status 1, naming the block and the stop.
TEST(Operator, RepeatedIdenticalAnswersMeetTheRepeatLimit) {
  Rig r;
  r.d("100 HLT");  // PAUSE 3
  r.d("101 NOP 3");
  r.d("102 BRU 100");
  ASSERT_EQ(r.op.parse("start go 100\nlimit repeats 5\non pause 3\n  run\n", "t.op"), "");
  EXPECT_EQ(r.op.run(), 1);
  EXPECT_EQ(r.op.ending(), Operator::Ending::RunLimit);
  EXPECT_EQ(r.op.halts(), 5u);
  EXPECT_NE(r.op.why_ended().find("limit repeats 5: t.op:3 answered the same stop at P 00101 5 times in a row"),
            std::string::npos)
      << r.op.why_ended();
}

TEST(Operator, BadProceduresSayWhereAndWhy) {
  Rig r;
  EXPECT_EQ(r.op.parse("start go 100\non pause 1\n  swich 1 on\n", "memo.op"),
            "memo.op:3: unknown action 'swich' (switch, set, reset, type, run, stop, do, wait, mark)");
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
            "t.op:2: wait belongs in an 'on typed' block or after run (the machine is halted here)");
  Rig r3;
  EXPECT_EQ(r3.op.parse("on typed \"X\"\n  run\n", "t.op"),
            "t.op:2: run in an 'on typed' block: the machine is already running");
  Rig r4;
  EXPECT_EQ(r4.op.parse("on typed \"X\" 0\n", "t.op"), "t.op:1: on typed: the occurrence counts from 1");
}

// ---- parameters, PAUSE ranges, marks, waits while running, lines, looks

TEST(Operator, ParametersTakeTheirDefaultOrTheCallersValue) {
  const std::string proc = "param P 2\nstart go 100\non pause ${P}\n  mark at-${P}\n  stop\n";
  Rig r;
  r.program();
  ASSERT_EQ(r.op.parse(proc, "t.op"), "");
  EXPECT_EQ(r.op.run(), 1);  // PAUSE 1 comes first: no block for it
  Rig r2;
  r2.program();
  r2.op.set("P", "1");
  ASSERT_EQ(r2.op.parse(proc, "t.op"), "");
  EXPECT_EQ(r2.op.run(), 0);
  ASSERT_EQ(r2.op.marks().size(), 1u);
  EXPECT_EQ(r2.op.marks()[0].name, "at-1");
  EXPECT_EQ(r2.op.marks()[0].pause, 1);
  EXPECT_EQ(r2.op.ending(), Operator::Ending::Stopped);
  Rig r3;
  EXPECT_EQ(r3.op.parse("on pause ${N}\n", "t.op"), "t.op:1: unknown parameter ${N} (declare it first: param N DEFAULT)");
  Rig r4;
  r4.op.set("Q", "1");
  EXPECT_EQ(r4.op.parse("param P 2\n", "t.op"), "t.op: no parameter Q in the procedure");
  Rig r5;  // ${DIR}: the procedure's folder
  EXPECT_EQ(r5.op.load("/nonexistent/dir/p.op"), "/nonexistent/dir/p.op: cannot open operator procedure");
  ASSERT_EQ(r5.op.parse("console att ptr ${DIR}/tape.ptp\n", "t.op", "/data/procedures"), "");
}

TEST(Operator, PauseRangesAndHaltBlocksThatLeavePausesAlone) {
  Rig r;
  r.program();
  ASSERT_EQ(r.op.parse("start go 100\n"
                       "on halt          # not a PAUSE: never this one\n"
                       "  stop\n"
                       "on pause 1-2 once\n"
                       "  mark first\n"
                       "  run\n"
                       "on pause\n"
                       "  mark any\n"
                       "  stop\n",
                       "t.op"),
            "");
  EXPECT_EQ(r.op.run(), 0);
  ASSERT_EQ(r.op.marks().size(), 2u);
  EXPECT_EQ(r.op.marks()[0].pause, 1);
  EXPECT_EQ(r.op.marks()[1].name, "any");
  EXPECT_EQ(r.op.marks()[1].pause, 2);  // switch 1 off: PAUSE 2
  EXPECT_EQ(r.op.halts(), 2u);
  EXPECT_EQ(r.op.pauses(), 2u);
  EXPECT_NE(r.log.str().find("PAUSE 2, P: "), std::string::npos) << r.log.str();
  Rig bad;
  EXPECT_EQ(bad.op.parse("on pause 4-2\n", "t.op"), "t.op:1: on pause needs a number or a range N-M: '4-2'");
}

namespace {
// Types "ABCA" and a carriage return over and over.
void typing_program(Rig& r) {
  r.d("100 EOM 2641");
  r.d("101 MIW 300");
  r.d("102 MIW 301");
  r.d("103 TOPW");
  r.d("104 BRTW");
  r.d("105 BRU 104");
  r.d("106 BRU 100");
  r.d("300 21222321");  // A B C A
  r.d("301 52525252");  // carriage returns
}
}  // namespace

TEST(Operator, WaitAfterRunLetsTheMachineRunThenActs) {
  Rig r;
  r.d("100 HLT");
  r.d("101 NOP 1");
  r.d("102 BRU 102");
  ASSERT_EQ(r.op.parse("start go 100\nlimit time 2\n"
                       "on pause 1\n  mark halted\n  run\n  wait 0.5\n  switch 2 on\n  mark later\n",
                       "t.op"),
            "");
  EXPECT_EQ(r.op.run(), 0);
  EXPECT_EQ(r.op.ending(), Operator::Ending::Limit);
  ASSERT_EQ(r.op.marks().size(), 2u);
  // At the first look (every 0.05 s) after 0.5 s of emulated time.
  const double waited = r.op.marks()[1].seconds - r.op.marks()[0].seconds;
  EXPECT_GT(waited, 0.5);
  EXPECT_LE(waited, 0.55 + 1e-9);
  EXPECT_TRUE(r.m.cpu().breakpoint_switch(2));
  EXPECT_NEAR(r.m.cpu().seconds(), 2.0, 1e-3);
  Rig bad;
  EXPECT_EQ(bad.op.parse("on pause 1\n  run\n  run\n", "t.op"), "t.op:3: run twice in a block");
}

TEST(Operator, WaitKeysGoesOnWhenTheProgramHasReadThem) {
  Rig r;
  prompt_program(r);
  ASSERT_EQ(r.op.parse("start go 100\n"
                       "on typed \"ABC\" once\n"
                       "  type \"XYZ\"\n"
                       "  mark typed\n"
                       "  wait keys\n"
                       "  mark read\n"
                       "on pause 3\n"
                       "  stop\n",
                       "t.op"),
            "");
  EXPECT_EQ(r.op.run(), 0) << r.log.str();
  ASSERT_EQ(r.op.marks().size(), 2u);
  // Four keys (X Y Z CR) at 5 a second: the last is read 0.8 s after they were typed.
  EXPECT_GE(r.op.marks()[1].seconds - r.op.marks()[0].seconds, 0.8 - 1e-9);
  EXPECT_EQ(r.m.typewriter().pending_keys(), 0u);
}

TEST(Operator, LineBlocksFireOnceTheLineIsTypedToItsEnd) {
  Rig r;
  typing_program(r);
  ASSERT_EQ(r.op.parse("start go 100\nlimit time 3\n"
                       "on typed \"BC\" once\n  mark text\n"
                       "on line \"BC\" 2 once\n  mark line\n  stop\n",
                       "t.op"),
            "");
  EXPECT_EQ(r.op.run(), 0);
  EXPECT_EQ(r.op.ending(), Operator::Ending::Stopped);
  ASSERT_EQ(r.op.marks().size(), 2u);
  const std::string& paper = r.m.typewriter().printed();
  // The text fires as soon as it is there; the line block at the second line's end.
  EXPECT_EQ(paper.substr(0, 4), "ABCA");
  EXPECT_LT(r.op.marks()[0].paper, paper.find('\n'));
  const std::size_t second_end = paper.find('\n', paper.find('\n') + 1);
  ASSERT_NE(second_end, std::string::npos);
  EXPECT_GT(r.op.marks()[1].paper, second_end);
}

TEST(Operator, AfterTextGatesAStopBlock) {
  auto run = [](const std::string& after) {
    Rig r;
    prompt_program(r);
    EXPECT_EQ(r.op.parse("start go 100\non typed \"ABC\" once\n  type \"XYZ\"\n"
                         "on pause after \"" + after + "\"\n  stop\n",
                         "t.op"),
              "");
    return r.op.run();
  };
  EXPECT_EQ(run("ABCA"), 0);
  EXPECT_EQ(run("NEVER"), 1);  // PAUSE 3 answered by no block
  Rig bad;
  EXPECT_EQ(bad.op.parse("on pause after \"X\" once\n", "t.op"),
            "t.op:1: after needs a quoted text, last: on STOP [once] after \"TEXT\"");
}

TEST(Operator, TheCallersLookEndsTheProcedure) {
  Rig r;
  r.d("100 BRU 100");
  int looks = 0;
  r.op.on_look([&] { return ++looks < 10; });
  ASSERT_EQ(r.op.parse("start go 100\n", "t.op"), "");
  EXPECT_EQ(r.op.run(), 0);
  EXPECT_EQ(r.op.ending(), Operator::Ending::Look);
  EXPECT_EQ(looks, 10);
  EXPECT_EQ(r.m.cpu().cycles(), 10u * 6250u);  // a look every 0.05 s of emulated time
}

TEST(Operator, InstructionLimit) {
  Rig r;
  r.d("100 BRU 100");
  ASSERT_EQ(r.op.parse("start go 100\nlimit instructions 1000\n", "t.op"), "");
  EXPECT_EQ(r.op.run(), 0);
  EXPECT_EQ(r.op.ending(), Operator::Ending::Limit);
  EXPECT_EQ(r.m.cpu().instructions(), 1000u);
}

// Looking at the running machine is not a stop: the same clock, the same paper.
TEST(Operator, LookingDoesNotChangeTheRun) {
  auto run = [](bool look) {
    Rig r;
    typing_program(r);
    if (look) r.op.on_look([] { return true; });
    EXPECT_EQ(r.op.parse("start go 100\nlimit time 3.01\n", "t.op"), "");
    EXPECT_EQ(r.op.run(), 0);
    return std::make_pair(r.m.cpu().cycles(), r.m.typewriter().printed());
  };
  const auto with = run(true), without = run(false);
  EXPECT_EQ(with.first, without.first);
  EXPECT_EQ(with.second, without.second);
  EXPECT_GT(with.second.size(), 30u);
}

// The runaways of a card deck's operator (digitek-compile.op): `limit no-halt S` and
// `limit reader-empty S` end with status 1, naming the limit, P and the 920 time.
TEST(Operator, NoHaltLimitNamesPAndTheClock) {
  Rig r;
  r.d("100 BRU 100");
  ASSERT_EQ(r.op.parse("start go 100\nlimit no-halt 1\n", "t.op"), "");
  EXPECT_EQ(r.op.run(), 1);
  EXPECT_EQ(r.op.ending(), Operator::Ending::RunLimit);
  EXPECT_NEAR(r.m.cpu().seconds(), 1.0, 1e-4);
  EXPECT_NE(r.op.why_ended().find("limit no-halt 1: no halt within 1 s of 920 time, at P 00100, 920 time 1"),
            std::string::npos)
      << r.op.why_ended();
}

// Counted from each RUN after a halt: halts every 0.3 s or so go on past the limit's 1 s.
TEST(Operator, NoHaltLimitCountsFromEachRun) {
  Rig r;
  r.d("100 SKR 200");  // about 0.3 s of counting down, then HLT
  r.d("101 BRU 100");
  r.d("102 HLT");
  r.d("103 LDA 201");
  r.d("104 STA 200");
  r.d("105 BRU 100");
  r.d("200 30000");
  r.d("201 30000");
  ASSERT_EQ(r.op.parse("start go 100\nlimit no-halt 1\nlimit halts 6\non halt\n  run\n", "t.op"), "");
  EXPECT_EQ(r.op.run(), 0) << r.log.str();
  EXPECT_EQ(r.op.ending(), Operator::Ending::Limit);
  EXPECT_EQ(r.op.halts(), 6u);
  EXPECT_GT(r.m.cpu().seconds(), 1.2);
}

TEST(Operator, ReaderEmptyLimitAndTheReaderCondition) {
  Rig r;
  r.d("100 BRU 100");  // no deck in the reader
  ASSERT_EQ(r.op.parse("start go 100\nlimit reader-empty 2\n", "t.op"), "");
  EXPECT_EQ(r.op.run(), 1);
  EXPECT_EQ(r.op.ending(), Operator::Ending::RunLimit);
  EXPECT_NEAR(r.m.cpu().seconds(), 2.0, 0.2);
  EXPECT_NE(r.op.why_ended().find("limit reader-empty 2: the card reader has been empty for 2 s of 920 time and the "
                                  "machine has not halted, at P 00100, 920 time "),
            std::string::npos)
      << r.op.why_ended();
  EXPECT_NE(r.op.why_ended().find("waiting for cards that are not there"), std::string::npos);

  // `on halt if reader empty` answers a halt only when the hopper is empty.
  const char* proc = "start go 100\non halt if reader empty\n  mark empty\n  stop\non halt\n  mark cards\n  stop\n";
  for (const bool cards : {false, true}) {
    Rig h;
    h.d("100 HLT");
    if (cards) h.m.card_reader().attach_cards(io::text_to_cards("      END\n", "a.f"), {"a.f"});
    ASSERT_EQ(h.op.parse(proc, "t.op"), "");
    EXPECT_EQ(h.op.run(), 0);
    ASSERT_EQ(h.op.marks().size(), 1u);
    EXPECT_EQ(h.op.marks()[0].name, cards ? "cards" : "empty");
  }
  Rig bad;
  EXPECT_EQ(bad.op.parse("on halt if reader full\n", "t.op"),
            "t.op:1: a condition is 'if reader empty', after the stop: on STOP if reader empty [once]");
}
