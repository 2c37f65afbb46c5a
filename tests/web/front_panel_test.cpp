// front_panel_test.cpp — the web page's front panel (web/front_panel.h) without a
// browser: the host's clock and turns are a fake that moves 1 ms a look, so pacing is
// exact. The page in Chromium is web_browser_test (browser_test.py).
#include <gtest/gtest.h>

#include <functional>

#include "listings/reproduce.h"
#include "web/front_panel.h"

namespace {

using sds::StopReason;
using sds::web::FrontPanel;

// A host clock that moves 1 ms each time it is read (the work between looks) and by the
// time asked at each turn (and `turn_cost`, the page's drawing); `on_turn` is what the user does in the page meanwhile.
struct FakeHost {
  double now = 0, slept = 0, turn_cost = 0;
  int turns = 0;
  std::function<void()> on_turn;
  sds::web::Host host() {
    return {[this] { return now += 1; }, [this](double ms) {
              now += ms + turn_cost, slept += ms, ++turns;
              if (on_turn) on_turn();
            }};
  }
};

struct Panel : ::testing::Test {
  FakeHost h;
  FrontPanel fp{SDS_SOURCE_DIR, h.host()};
  void SetUp() override {
    ASSERT_EQ(fp.build(), "");
    fp.new_machine();
  }
  const std::string& paper() { return fp.machine().typewriter().printed(); }
};

TEST_F(Panel, PlaysTheIdpStartAsReproduceIdp) {
  ASSERT_EQ(fp.play("idp-start.op"), 0) << fp.take_output();
  EXPECT_EQ(fp.ending(), sds::Operator::Ending::Stopped);
  EXPECT_TRUE(fp.standing());  // ended at the RPM line, the program running
  EXPECT_GT(h.turns, 10);      // the page had its turns during the run
  sds::listings::ReproduceOptions o;
  o.root = SDS_SOURCE_DIR;
  const auto r = sds::listings::reproduce(o);
  EXPECT_EQ(paper(), r.transcript);
  EXPECT_EQ(fp.machine().cpu().instructions(), r.instructions);
  EXPECT_NE(paper().find("2/  150.0000  150.0000   60.0000    0.3000    1.3337  337.7682   21.5102"), std::string::npos);
}

// Appendix E step 4 by hand: at PAUSE 7, S SW 3 set types the "1/" block before PAUSE 15.
TEST_F(Panel, BreakpointSwitch3TypesTheParametersAtPause7) {
  for (bool sw3 : {false, true}) {
    fp.new_machine();
    ASSERT_EQ(fp.play("idp-start.op", 1), 0) << fp.take_output();
    ASSERT_EQ(fp.pause(), 7);
    const std::size_t before = paper().size();
    fp.machine().cpu().set_breakpoint_switch(3, sw3);
    ASSERT_TRUE(fp.command("c"));
    EXPECT_EQ(fp.pause(), 15);
    EXPECT_EQ(paper().find("1/", before) != std::string::npos, sw3) << paper().substr(before);
  }
}

// The program asks for a key and waits for the user (the page's turns go on meanwhile);
// the keys typed then are read, and it goes on to the next PAUSE 3.
TEST_F(Panel, TheProgramWaitsForTheKeysTheUserTypes) {
  ASSERT_EQ(fp.play("idp-start.op", 1), 0);
  auto& cpu = fp.machine().cpu();
  cpu.set_breakpoint_switch(3, true);
  ASSERT_TRUE(fp.command("c"));
  ASSERT_EQ(fp.pause(), 15);
  cpu.set_breakpoint_switch(4, false);
  cpu.set_breakpoint_switch(1, true);
  ASSERT_TRUE(fp.command("c"));
  ASSERT_EQ(fp.pause(), 3);
  int waited = 0;
  h.on_turn = [&] {
    if (fp.waiting_for_key() && waited++ == 2) {
      EXPECT_EQ(fp.type("3,150.,\r"), "");
    }
  };
  ASSERT_TRUE(fp.command("c"));
  EXPECT_GT(waited, 2);
  EXPECT_EQ(fp.pause(), 3);
  EXPECT_NE(paper().find("L,C[L]\r\n\r\n3,150.,\r\n"), std::string::npos) << paper();
  EXPECT_EQ(fp.type("\x01"), "no typewriter key for '\x01'");
}

// HALT from the page between slices: the console's run stops as SIMH's ^E, where the
// program was, and RUN goes on from there.
TEST_F(Panel, HaltStopsTheRunWhereItIs) {
  ASSERT_TRUE(fp.command("d 100 BRU 100"));
  h.on_turn = [&] {
    if (h.turns == 3) fp.halt();
  };
  ASSERT_TRUE(fp.command("go 100"));
  EXPECT_EQ(fp.last_stop().reason, StopReason::Interrupted);
  EXPECT_EQ(fp.last_stop().p, 0100u);
  EXPECT_GT(fp.machine().cpu().instructions(), 1000u);
  EXPECT_NE(fp.take_output().find("Simulation stopped, P: 00100 (BRU 100)"), std::string::npos);
  EXPECT_FALSE(fp.running());
  EXPECT_EQ(fp.pause(), -1);
  ASSERT_TRUE(fp.command("step 5"));
  EXPECT_EQ(fp.last_stop().reason, StopReason::StepDone);
  EXPECT_NE(fp.take_output().find("Step expired, P: 00100"), std::string::npos);
}

// HALT while the operator plays: the procedure ends, the machine stops where it was.
TEST_F(Panel, HaltEndsTheProcedure) {
  h.on_turn = [&] {
    if (h.turns == 5) fp.halt();
  };
  fp.play("odp-start.op");
  EXPECT_EQ(fp.ending(), sds::Operator::Ending::Look);
  EXPECT_EQ(fp.last_stop().reason, StopReason::Interrupted);
  EXPECT_FALSE(fp.standing());
  EXPECT_NE(fp.take_output().find("Simulation stopped"), std::string::npos);
}

TEST(Pacer, KeepsTheRatioAgainstTheHostClock) {
  FakeHost h;
  sds::web::Pacer p(h.host());
  p.set_ratio(10);  // 10 s of 920 time take 1 s of the host's
  p.pace(0);
  p.pace(1.0);
  EXPECT_NEAR(h.slept, 100, 3);
  p.set_ratio(1);
  p.pace(1.0);
  p.pace(3.0);
  EXPECT_NEAR(h.slept, 2100, 5);
  // As fast as possible: no sleeping, a turn every 30 ms of work (the fake's turns take
  // 1 ms, well under a quarter of that).
  const double slept = h.slept;
  p.set_ratio(0);
  h.turns = 0;
  for (int i = 0; i < 300; ++i) p.pace(3.0 + i);
  EXPECT_EQ(h.slept, slept);
  EXPECT_NEAR(h.turns, 300 / sds::web::Pacer::kTurnMs, 1);
}

// The busy time is the host's time less its turns, also for a run that ended before
// its first turn (the page's instructions per second).
TEST(Pacer, CountsTheRunsTimeWithoutTheHostsTurns) {
  FakeHost h;
  sds::web::Pacer p(h.host());
  p.set_ratio(10);
  p.restart();
  p.pace(0);
  p.pace(1.0);  // sleeps about 100 ms
  p.stop();
  EXPECT_GT(h.slept, 90);
  EXPECT_NEAR(p.busy_ms(), h.now - h.slept, 3);
  const double busy = p.busy_ms();
  p.set_ratio(0);
  p.restart();
  for (int i = 0; i < 10; ++i) p.pace(i);  // 10 ms of work: no turn
  p.stop();
  EXPECT_NEAR(p.busy_ms() - busy, 11, 2);
}

// A host whose turns take 50 ms (a slow machine drawing the page) gets them after
// about 200 ms of work, not 30: the page's drawing takes a fifth of the time.
TEST(Pacer, GivesASlowHostItsTurnsLessOften) {
  FakeHost h;
  h.turn_cost = 50;
  sds::web::Pacer p(h.host());
  p.pace(0);
  for (int i = 0; i < 2000; ++i) p.pace(i);
  EXPECT_GT(h.turns, 10);
  EXPECT_LT(h.turns, 20);  // 2000 ms of work in turns of 30 ms would be 66
}

}  // namespace
