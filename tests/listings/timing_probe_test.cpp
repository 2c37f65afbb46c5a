// timing_probe_test.cpp — `sds920 timing-probe` (listings/timing_probe.h): the 1965
// Digitek compiler, loader, library and run-time run the probe on our 920 beside our own
// system, and the figures hang together; our run-time keeps the 1965 one's speed where
// the reproduction's time goes (README "Timing").
#include "listings/timing_probe.h"

#include <gtest/gtest.h>

#include "tests/common/shared.h"

namespace {

using sds::listings::ProbeOptions;
using sds::listings::ProbeResult;

const sds::listings::ProbeRow& row(const ProbeResult& r, const std::string& s) {
  for (const auto& x : r.rows)
    if (x.statement == s) return x;
  throw std::runtime_error("no row " + s);
}

ProbeResult probe() {
  ProbeOptions o;
  o.root = SDS_SOURCE_DIR;
  o.shared = sds::test::shared_dir().string();
  o.iterations = 20;
  o.statements = {"Z=X",   "Z=X+Y", "Z=X*Y", "Z=X**Y", "Z=EXP(X)", "Z=ALOG(X)", "Z=EXP(Y*ALOG(X))",
                  "Z=X**2"};
  return run_timing_probe(o);
}

TEST(TimingProbe, BothSystemsRunEveryLoop) {
  SDS_REQUIRE_SHARED("sds-software/decks/fortran/fort", "sds-software/decks/fortran/fldr",
                     "sds-software/decks/fortran/flib_corrected");
  const ProbeResult r = probe();
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.rows.size(), 8u);
  // Both compilers give the empty DO loop the same few instructions (MIN, LDA, ADD,
  // SKG, BRU, BRU: 10 cycles).
  EXPECT_NEAR(r.empty_loop_ours_us, 80, 8);
  EXPECT_NEAR(r.empty_loop_digitek_us, 80, 8);
  for (const auto& x : r.rows) {
    EXPECT_GT(x.ours_us, 100) << x.statement;
    EXPECT_GT(x.digitek_us, 100) << x.statement;
  }
}

TEST(TimingProbe, PowerIsExpOfLogInBothRunTimes) {
  SDS_REQUIRE_SHARED("sds-software/decks/fortran/fort", "sds-software/decks/fortran/fldr",
                     "sds-software/decks/fortran/flib_corrected");
  const ProbeResult r = probe();
  ASSERT_TRUE(r.ok) << r.error;
  // X**Y with a REAL exponent is EXP(Y*ALOG(X)) in 230SYS, in 1965 as in ours.
  for (bool ours : {true, false}) {
    auto t = [&](const char* s) { return ours ? row(r, s).ours_us : row(r, s).digitek_us; };
    EXPECT_NEAR(t("Z=X**Y"), t("Z=EXP(Y*ALOG(X))"), 0.12 * t("Z=X**Y"))
        << (ours ? "ours" : "Digitek");
  }
  // X**2 (the compiler passes 2.0) is 230SYS's special case, one FLM: far from EXP and
  // ALOG.
  EXPECT_LT(row(r, "Z=X**2").digitek_us, 0.3 * row(r, "Z=X**Y").digitek_us);
}

TEST(TimingProbe, OurRunTimeKeepsThe1965Pace) {
  SDS_REQUIRE_SHARED("sds-software/decks/fortran/fort", "sds-software/decks/fortran/fldr",
                     "sds-software/decks/fortran/flib_corrected");
  const ProbeResult r = probe();
  ASSERT_TRUE(r.ok) << r.error;
  // The POPs and the library functions are the 1963 run-time's and the 1965-66
  // library's, cycle for cycle (tests/fortran/original_test.cpp); what is left between the
  // two columns is the compiled code around them (now within 1 %: Z=X+Y 928 against 936
  // µs, Z=X**Y 11864 against 11768).
  for (const char* s : {"Z=X", "Z=X+Y", "Z=X*Y", "Z=X**Y", "Z=EXP(X)", "Z=ALOG(X)", "Z=X**2"})
    EXPECT_NEAR(row(r, s).ours_us / row(r, s).digitek_us, 1.0, 0.05) << s;
  // So in ours.
  EXPECT_LT(row(r, "Z=X**2").ours_us, 0.8 * row(r, "Z=X**Y").ours_us);
}

}  // namespace
