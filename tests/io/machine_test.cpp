// The Machine's console integration: files complete after a halt, an error or SIGINT;
// EXPECT stops silently; show/att/det spellings.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "emulator/host_stop.h"
#include "emulator/machine.h"

using namespace sds;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const char* tag) {
  fs::path d = fs::temp_directory_path() / (std::string(tag) + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
// An endless typing loop: EOM 2641 / MIW 200 / BRU 101.
void typing_loop(Machine& m) {
  m.cpu().memory().write(0100, 000202641);
  m.cpu().memory().write(0101, 001200200);
  m.cpu().memory().write(0102, 000100101);
  m.cpu().memory().write(0200, 021222324);  // ABCD
}
}  // namespace

TEST(Machine, TranscriptIsCompleteAfterSigint) {
  const fs::path d = temp_dir("sds_sigint_");
  std::ostringstream out, err;
  Machine m(out, err);
  m.set_echo_typewriter(false);
  ASSERT_TRUE(m.console().execute("att tty " + (d / "t.txt").string()));
  typing_loop(m);
  m.cpu().regs().p = 0100;
  std::thread t([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    request_host_stop(SIGINT);  // what app/main.cpp's handler does
  });
  Stop s = m.console().run_machine();
  t.join();
  EXPECT_EQ(s.reason, StopReason::Interrupted);
  EXPECT_GT(m.typewriter().printed().size(), 0u);
  EXPECT_EQ(slurp(d / "t.txt"), m.typewriter().printed());
  EXPECT_NE(out.str().find("Simulation stopped"), std::string::npos);
  // At the console a ^C is taken back: the next run runs.
  EXPECT_EQ(host_stop_signal(), 0);
  fs::remove_all(d);
}

// SIGTERM (or any stop request) stops the machine at an instruction boundary, with every
// file complete, and stays: a later run returns at once, so a series of runs ends too.
TEST(Machine, AHostStopRequestStopsEveryLaterRun) {
  const fs::path d = temp_dir("sds_sigterm_");
  std::ostringstream out, err;
  Machine m(out, err);
  m.set_echo_typewriter(false);
  ASSERT_TRUE(m.console().execute("att tty " + (d / "t.txt").string()));
  typing_loop(m);
  m.cpu().regs().p = 0100;
  std::thread t([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    request_host_stop(SIGTERM);
  });
  Stop s = m.run();
  t.join();
  EXPECT_EQ(s.reason, StopReason::Interrupted);
  EXPECT_EQ(s.message, "SIGTERM");
  EXPECT_EQ(slurp(d / "t.txt"), m.typewriter().printed());
  const std::uint64_t n = m.cpu().instructions();
  EXPECT_GT(n, 0u);
  Stop again = m.run();
  EXPECT_EQ(again.reason, StopReason::Interrupted);
  EXPECT_EQ(m.cpu().instructions(), n);
  clear_host_stop();
  fs::remove_all(d);
}

// The machine's limits: a message naming the limit, where and when; sticky.
TEST(Machine, LimitsNameTheLimitAndWhere) {
  std::ostringstream out, err;
  Machine m(out, err);
  m.set_echo_typewriter(false);
  m.cpu().memory().write(0100, 000100100);  // BRU 100
  m.cpu().regs().p = 0100;
  m.set_limits({0, 5000});
  m.set_locator([](Word p) { return p == 0100 ? std::string("MAIN, statement 1") : std::string(); });
  Stop s = m.run();
  EXPECT_EQ(m.cpu().instructions(), 5000u);
  EXPECT_EQ(m.limit_reached(), "max-instructions (5000 instructions)");
  EXPECT_EQ(m.limit_message().rfind("limit max-instructions (5000 instructions) reached at P 00100 (MAIN, statement 1); "
                                    "920 time 0.",
                                    0),
            0u)
      << m.limit_message();
  EXPECT_EQ(m.run().reason, s.reason);
  EXPECT_EQ(m.cpu().instructions(), 5000u);

  Machine t(out, err);
  t.set_echo_typewriter(false);
  t.cpu().memory().write(0100, 000100100);
  t.cpu().regs().p = 0100;
  t.set_limits({0.5, 0});
  t.run();
  EXPECT_EQ(t.limit_reached(), "max-seconds (0.5 s of 920 time)");
  EXPECT_NEAR(t.cpu().seconds(), 0.5, 0.001);
}

TEST(Machine, PunchAndPrinterFilesAreCompleteAfterAnError) {
  const fs::path d = temp_dir("sds_err_");
  std::ostringstream out, err;
  Machine m(out, err);
  ASSERT_TRUE(m.console().execute("att lpt " + (d / "p.txt").string()));
  ASSERT_TRUE(m.console().execute("d 100 EOM 660"));
  ASSERT_TRUE(m.console().execute("d 101 MIW 200"));
  ASSERT_TRUE(m.console().execute("d 102 EOM 14000"));
  ASSERT_TRUE(m.console().execute("d 103 SKS 21000"));
  ASSERT_TRUE(m.console().execute("d 104 BRU 103"));
  ASSERT_TRUE(m.console().execute("d 105 WIM 300"));  // nothing connected: an I/O error
  ASSERT_TRUE(m.console().execute("d 200 30254343"));
  ASSERT_TRUE(m.console().execute("go 100"));
  EXPECT_NE(out.str().find("Invalid I/O operation (WIM: no device is connected to the W buffer), P: 00105"),
            std::string::npos)
      << out.str();
  EXPECT_EQ(slurp(d / "p.txt"), "HELL");  // on disk while the machine is still alive
  fs::remove_all(d);
}

TEST(Machine, ExpectStopsSilentlyAfterTheNthMatch) {
  std::ostringstream out, err;
  Machine m(out, err);
  typing_loop(m);
  ASSERT_TRUE(m.console().execute("expect [3] \"CDA\""));
  ASSERT_TRUE(m.console().execute("go 100"));
  EXPECT_EQ(m.typewriter().printed(), "ABCDABCDABCDA");
  EXPECT_EQ(out.str(), "ABCDABCDABCDA");  // no stop message
  EXPECT_FALSE(m.console().execute("expect [x] \"A\""));
}

TEST(Machine, ShowAndDetach) {
  const fs::path d = temp_dir("sds_show_");
  std::ostringstream out, err;
  Machine m(out, err);
  std::ofstream(d / "a.txt") << "X\n";
  ASSERT_TRUE(m.console().execute("att cr " + (d / "a.txt").string()));
  ASSERT_TRUE(m.console().execute("show cr"));
  EXPECT_NE(out.str().find("1 card in hopper"), std::string::npos) << out.str();
  ASSERT_TRUE(m.console().execute("show chan"));
  EXPECT_NE(out.str().find("W buffer: not connected"), std::string::npos);
  ASSERT_TRUE(m.console().execute("det cr"));
  EXPECT_FALSE(m.card_reader().attached());
  EXPECT_FALSE(m.console().execute("det nosuch"));
  ASSERT_TRUE(m.console().execute("det all"));
  fs::remove_all(d);
}

// `type` (console and operator alike) keeps the blanks as typed and adds the carriage
// return a FORMAT read needs, unless the text ends with one.
TEST(Machine, TypeKeepsBlanksAndAddsACarriageReturn) {
  std::string k;
  ASSERT_TRUE(typed_text("\"    2.50    4.00\"", k));
  EXPECT_EQ(k, "    2.50    4.00\r");
  ASSERT_TRUE(typed_text("  12   34  ", k));
  EXPECT_EQ(k, "12   34\r");
  ASSERT_TRUE(typed_text("\"AB\\r\"", k));
  EXPECT_EQ(k, "AB\r");
  EXPECT_FALSE(typed_text("   ", k));
  std::ostringstream out, err;
  Machine m(out, err);
  ASSERT_TRUE(m.console().execute("type \"  1  2\""));
  EXPECT_EQ(m.typewriter().pending_keys(), 7u);
}
