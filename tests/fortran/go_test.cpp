// `sds920 go`: compile, link with the run-time, run — through toolchain/go.h.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "toolchain/go.h"

namespace fs = std::filesystem;
using namespace sds::toolchain;

namespace {
fs::path write_temp(const std::string& name, const std::string& text) {
  fs::path p = fs::path(testing::TempDir()) / name;
  std::ofstream(p) << text;
  return p;
}
GoOptions options(std::vector<fs::path> sources) {
  GoOptions o;
  o.sources = std::move(sources);
  o.runtime_dir = fs::path(SDS_SOURCE_DIR) / "fortran" / "runtime";
  o.printer = (fs::path(testing::TempDir()) / "go-printer.txt").string();
  return o;
}
}  // namespace

TEST(Go, CompilesLinksAndRunsWithPauseTypeAndPrint) {
  auto src = write_temp("go_hello.f",
                        "      I = 3\n      X = 2.5*FLOAT(I)\n      TYPE 10, I, X\n"
                        "   10 FORMAT($HELLO I=$I3,F8.3)\n      PAUSE 5\n      PRINT 20, X\n"
                        "   20 FORMAT(5H X = F10.4)\n      STOP\n      END\n");
  std::ostringstream tty, err;
  GoResult r = go(options({src}), tty, err);
  ASSERT_TRUE(r.ok) << r.error << err.str();
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.typed.find("HELLO I=  3   7.500"), std::string::npos) << r.typed;
  EXPECT_NE(r.typed.find("*STOP*"), std::string::npos);
  EXPECT_NE(err.str().find("PAUSE 5"), std::string::npos);
  std::ifstream pf(fs::path(testing::TempDir()) / "go-printer.txt");
  std::stringstream printed;
  printed << pf.rdbuf();
  EXPECT_NE(printed.str().find("X =     7.5000"), std::string::npos) << printed.str();
  EXPECT_NE(r.map.find("$$$$$$$$\t03216\t"), std::string::npos) << r.map;  // named and placed as the original loader does
  EXPECT_GT(r.emulated_s, 0.0);
}

TEST(Go, CardsFeedRead) {
  auto src = write_temp("go_read.f", "      READ 10, N, A\n   10 FORMAT(I5,F10.2)\n      B = A*FLOAT(N)\n"
                                     "      TYPE 20, B\n   20 FORMAT($B => $F8.2)\n      STOP\n      END\n");
  auto deck = write_temp("go_read.txt", "    4     2.25\n");
  GoOptions o = options({src});
  o.cards = deck.string();
  std::ostringstream tty, err;
  GoResult r = go(o, tty, err);
  ASSERT_TRUE(r.ok) << r.error << err.str();
  EXPECT_NE(r.typed.find("B =>     9.00"), std::string::npos) << r.typed;
}

TEST(Go, ASyntaxErrorIsLocatedAndNothingRuns) {
  auto src = write_temp("go_bad.f", "      X = (1.+\n      END\n");
  std::ostringstream tty, err;
  GoResult r = go(options({src}), tty, err);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.error.find("go_bad.f:1:15:"), std::string::npos) << r.error;
  EXPECT_TRUE(r.typed.empty());
}

TEST(Go, AMissingFileIsAnError) {
  std::ostringstream tty, err;
  GoResult r = go(options({fs::path(testing::TempDir()) / "no-such.f"}), tty, err);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("no-such.f: cannot read"), std::string::npos) << r.error;
}

// CALL EXIT ends the run as STOP does (the 1965-66 library's EXIT: *EXIT*, then location 1).
TEST(Go, CallExitEndsTheRun) {
  auto src = write_temp("go_exit.f", "      TYPE 10\n   10 FORMAT (5H EXIT)\n      CALL EXIT\n      TYPE 10\n      END\n");
  std::ostringstream tty, err;
  GoResult r = go(options({src}), tty, err);
  ASSERT_TRUE(r.ok) << r.error << err.str();
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.ended, "CALL EXIT");
  EXPECT_EQ(r.typed.find("EXIT"), 1u) << r.typed;
  EXPECT_NE(r.typed.find("*EXIT*\r\n"), std::string::npos) << r.typed;
  EXPECT_EQ(r.typed.find(" EXIT", 2), std::string::npos) << r.typed;  // the second TYPE never runs
}

// The run-time's error messages (docs/RUNTIME.md): the library's go on, the run-time's
// own halt (and `go` ends there with status 1, the message typed).
TEST(Go, RunTimeErrorCodesAreTyped) {
  struct Case {
    const char* code;
    const char* body;
    bool halts;
    const char* keyboard;
  };
  const Case cases[] = {
      {"ERR SQRT", "      X = SQRTF(-4.0)\n", false, nullptr},
      {"ERR LOG ", "      X = ALOGF(-1.0)\n", false, nullptr},
      {"ERR EXP ", "      X = EXPF(200.0)\n", false, nullptr},
      {"ERR N**F", "      Y = -2.0\n      X = Y**0.5\n", false, nullptr},
      {"ERR CGTO", "      N = 7\n      GO TO (1, 2), N\n    1 CONTINUE\n    2 CONTINUE\n", true, nullptr},
      {"ERR MTAP", "      READ INPUT TAPE 3, 10, X\n   10 FORMAT (F8.2)\n", true, nullptr},
      {"ERR LCRD", "      READ 10, X\n   10 FORMAT (F8.2)\n", true, nullptr},
      {"ERR EIOL", "      X = 1.0\n      TYPE 10, X\n   10 FORMAT (3H NO)\n", true, nullptr},
      {"ERR ICHR", "      ACCEPT 10, I\n   10 FORMAT (I5)\n", true, "  1X2"},
  };
  for (const Case& c : cases) {
    auto src = write_temp("go_err.f", std::string(c.body) + "      STOP\n      END\n");
    GoOptions o = options({src});
    if (c.keyboard) o.keyboard = write_temp("go_err.keys", std::string(c.keyboard) + "\n").string();
    o.max_instructions = 5'000'000;
    std::ostringstream tty, err;
    GoResult r = go(o, tty, err);
    EXPECT_NE(r.typed.find(c.code), std::string::npos) << c.code << ": " << r.typed << r.error;
    if (c.halts) {
      EXPECT_EQ(r.status, 1) << c.code << ": " << r.typed;
      EXPECT_EQ(r.typed.find("*STOP*"), std::string::npos) << c.code << ": " << r.typed;
    } else {
      EXPECT_EQ(r.status, 0) << c.code << ": " << r.error;
      EXPECT_NE(r.typed.find("*STOP*"), std::string::npos) << c.code << ": " << r.typed;
    }
  }
}

// --time-statement N: the profiled time of statement N equals what the statement adds to
// the whole run (the same program with the statement left out), and counts its passes.
TEST(Go, TimeStatementIsWhatTheStatementAddsToTheRun) {
  const std::string head = "      X = 1.5\n      Y = 2.3\n      DO 20 I = 1, 50\n";
  const std::string tail = "   20 CONTINUE\n      STOP\n      END\n";
  for (const char* statement : {"Z = X + Y", "Z = SQRTF(X)", "Z = X**Y"}) {
    auto with = write_temp("go_time.f", head + "   10 " + statement + "\n" + tail);
    GoOptions o = options({with});
    o.time_statement = 10;
    std::ostringstream tty, err;
    GoResult r = go(o, tty, err);
    ASSERT_TRUE(r.ok) << r.error << err.str();
    EXPECT_EQ(r.timed_where, "MAIN, statement 10");
    EXPECT_EQ(r.timed_count, 50u);
    auto without = write_temp("go_time0.f", head + "   10 CONTINUE\n" + tail);
    std::ostringstream tty0, err0;
    GoResult r0 = go(options({without}), tty0, err0);
    ASSERT_TRUE(r0.ok) << r0.error;
    EXPECT_NEAR(r.timed_us, (r.emulated_s - r0.emulated_s) * 1e6, 1.0) << statement;
    EXPECT_GT(r.timed_us / 50, 100.0) << statement;
  }
  GoOptions o = options({write_temp("go_time1.f", head + "   10 CONTINUE\n" + tail)});
  o.time_statement = 77;
  std::ostringstream tty, err;
  GoResult r = go(o, tty, err);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.error.find("no statement labelled 77"), std::string::npos) << r.error;
}

// The SDS library's F-suffixed names reach the same routines (fortran2.md §3.8); an IBM
// 704 name it did not have is refused with the SDS name.
TEST(Go, FSuffixedNamesAndIbmNames) {
  auto src = write_temp("go_fnames.f",
                        "      A = SQRTF(2.0) - SQRT(2.0) + ABSF(-1.0) - ABS(-1.0)\n"
                        "      A = A + EXPF(1.0) - EXP(1.0)\n"
                        "      B = ALOGF(2.0) - ALOG(2.0) + ELOGF(2.0) - ELOG(2.0)\n"
                        "      B = B + SINF(1.0) - SIN(1.0)\n"
                        "      C = COSF(1.0) - COS(1.0) + ATANF(1.0) - ATAN(1.0)\n"
                        "      C = C + FLOATF(3) - FLOAT(3)\n"
                        "      D = SIGNF(1.0,-2.0) - SIGN(1.0,-2.0)\n"
                        "      I = IABSF(-3) - IABS(-3) + IFIXF(2.5) - IFIX(2.5)\n"
                        "      I = I + INTF(2.5) - INT(2.5)\n"
                        "      J = ISIGNF(1,-1) - ISIGN(1,-1) + MODF(7,3) - MOD(7,3)\n"
                        "      E = AINTF(-2.5) - AINT(-2.5) + AMODF(7.5,2.0) - AMOD(7.5,2.0)\n"
                        "      E = E + DIMF(5.0,3.0) - DIM(5.0,3.0)\n"
                        "      K = IDIMF(5,3) - IDIM(5,3) + INTF(2.5) - INT(2.5)\n"
                        "      TYPE 10, A, B, C, D, I, J\n   10 FORMAT (4F6.2, 2I3)\n"
                        "      F = AINT(-2.5)\n      G = AMOD(-7.5,2.0)\n      H = DIM(3.0,5.0)\n"
                        "      O = DIM(5.0,3.0)\n      TYPE 11, E, K, F, G, H, O\n"
                        "      L = LOCF(E) - LOCF(A)\n      M = IDIM(5,3)\n      N = IDIM(3,5)\n"
                        "      NN = MOD(-17,5)\n      TYPE 12, M, N, NN, L\n"
                        "   11 FORMAT (F6.2, I3, 4F6.2)\n   12 FORMAT (4I4)\n      STOP\n      END\n");
  std::ostringstream tty, err;
  GoResult r = go(options({src}), tty, err);
  ASSERT_TRUE(r.ok) << r.error << err.str();
  EXPECT_NE(r.typed.find("  0.00  0.00  0.00  0.00  0  0"), std::string::npos) << r.typed;
  EXPECT_NE(r.typed.find("  0.00  0 -2.00 -1.50  0.00  2.00"), std::string::npos) << r.typed;
  EXPECT_NE(r.typed.find("   2   0  -2"), std::string::npos) << r.typed;
  auto ibm = write_temp("go_ibm.f", "      X = LOGF(2.0)\n      STOP\n      END\n");
  GoResult b = go(options({ibm}), tty, err);
  EXPECT_EQ(b.status, 1);
  EXPECT_NE(b.error.find("undefined external LOGF"), std::string::npos) << b.error;
  EXPECT_NE(b.error.find("the SDS library's is ALOGF"), std::string::npos) << b.error;
}
