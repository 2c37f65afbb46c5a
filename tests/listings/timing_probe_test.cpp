// timing_probe_test.cpp — `sds920 timing-probe` (listings/timing_probe.h): the 1965
// Digitek compiler, loader, library and run-time run the probe on our 920 beside our own
// system, and the figures hang together; our run-time is held to the 1965 one's speed
// where the reproduction's time goes (README "Timing").
#include "listings/timing_probe.h"

#include <gtest/gtest.h>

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
  o.shared = SDS_SHARED_DIR;
  o.iterations = 20;
  o.statements = {"Z=X",   "Z=X+Y", "Z=X*Y", "Z=X**Y", "Z=EXP(X)", "Z=ALOG(X)", "Z=EXP(Y*ALOG(X))",
                  "Z=X**2"};
  return run_timing_probe(o);
}

TEST(TimingProbe, BothSystemsRunEveryLoop) {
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
  const ProbeResult r = probe();
  ASSERT_TRUE(r.ok) << r.error;
  // X**Y with a REAL exponent is EXP(Y*ALOG(X)) in 230SYS, in 1965 as in ours.
  for (bool ours : {true, false}) {
    auto t = [&](const char* s) { return ours ? row(r, s).ours_us : row(r, s).digitek_us; };
    EXPECT_NEAR(t("Z=X**Y"), t("Z=EXP(Y*ALOG(X))"), 0.12 * t("Z=X**Y"))
        << (ours ? "ours" : "Digitek");
  }
  // X**2, an INTEGER exponent, is multiplication in the 1965 library: under two FLMs'
  // worth, far from EXP and ALOG.
  EXPECT_LT(row(r, "Z=X**2").digitek_us, 0.3 * row(r, "Z=X**Y").digitek_us);
}

TEST(TimingProbe, OurRunTimeKeepsThe1965Pace) {
  const ProbeResult r = probe();
  ASSERT_TRUE(r.ok) << r.error;
  // The memo's program spends its time in ** and the arithmetic POPs (README "Timing").
  // Load and store: within 25 % of Digitek's; add and multiply: within 70 % (now 40-45 %).
  EXPECT_LT(row(r, "Z=X").ours_us, 1.25 * row(r, "Z=X").digitek_us);
  EXPECT_LT(row(r, "Z=X+Y").ours_us, 1.7 * row(r, "Z=X+Y").digitek_us);
  EXPECT_LT(row(r, "Z=X*Y").ours_us, 1.7 * row(r, "Z=X*Y").digitek_us);
  // ** and its EXP and ALOG, once five times the 1965 library's, now in fixed point.
  for (const char* s : {"Z=X**Y", "Z=EXP(X)", "Z=ALOG(X)"})
    EXPECT_LT(row(r, s).ours_us, 1.1 * row(r, s).digitek_us) << s;
  // An integral exponent is multiplication in both (under the EXP/ALOG path's time).
  EXPECT_LT(row(r, "Z=X**2").ours_us, 0.8 * row(r, "Z=X**Y").ours_us);
}

}  // namespace
