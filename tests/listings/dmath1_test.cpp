// dmath1_test.cpp — listings/dmath1.s on the emulated 920 with the project's run-time.
//
//   CALL DMATH1(PD,AD,PB,AB,PC,AC,PNB,FRICT,Y(2),WK)   with the transcript's first step
//   FMATH1(PD) -> 10472.3, the acceleration typed in both P/ lines of memo App. E
//
// DMATH1/FMATH1 are assembled from listings/ and linked with fortran/runtime's fp.s and
// stmt.s (POPs, 201SYS/202SYS, FSD); the caller is laid out as compiled code does it
// (FFA/FNA, BRM), by the run-time's own test harness.
//
// Known inaccuracies: the expected values are eq. 4.6 in long double; the 920's 39-bit
// truncating arithmetic differs in the last bits, hence the relative tolerance 1e-9.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/fortran/runtime_harness.h"

using sds::fortran::Real39;
using sds::fortran::test::Harness;

namespace {

Harness::Arg R(long double v) { return Harness::real(Real39::from_long_double(v)); }

struct Case {
  long double pd, ad, pb, ab, pc, ac, pnb, frict, y2, wk;
  long double eq46() const {
    long double f = y2 >= 0 ? frict : -frict;  // SIGN(FRICT,Y(2))
    return wk * (pd * ad - pb * ab - pc * ac + pnb * (ac - ad) - f);
  }
};

double run(Harness& h, const Case& c) {
  auto d = h.call("DMATH1", {R(c.pd), R(c.ad), R(c.pb), R(c.ab), R(c.pc), R(c.ac), R(c.pnb),
                             R(c.frict), R(c.y2), R(c.wk)});
  EXPECT_EQ(d.stop, sds::StopReason::Halt);
  auto f = h.call("FMATH1", {R(c.pd)});
  EXPECT_EQ(f.stop, sds::StopReason::Halt);
  return static_cast<double>(f.value);
}

}  // namespace

TEST(Dmath1, TranscriptFirstStep) {
  Harness h({"fp.s", "stmt.s", "../../listings/dmath1.s"});
  // Memo App. E, second attempt: PD = PDMAX = 150, PB = 60, PC = 14.12, PNB = PATM-1,
  // the deck's areas, FRICT = 200, Y(2) = 0 at the inner dead point, W = 23.57.
  Case c{150, 9.621, 60, 7.4315, 14.12, 63.455, 13.7, 200, 0, 386.4L / 23.57L};
  double v = run(h, c);
  EXPECT_NEAR(v, static_cast<double>(c.eq46()), 1e-9 * std::fabs(v));
  EXPECT_EQ(std::round(v * 10) / 10, 10472.3);  // the transcript's F10.1
}

TEST(Dmath1, FrictionOpposesTheMotion) {
  Harness h({"fp.s", "stmt.s", "../../listings/dmath1.s"});
  Case up{150, 9.621, 60, 7.4315, 14.12, 63.455, 13.7, 200, 5, 16.4};
  Case down = up;
  down.y2 = -5;
  double a = run(h, up), b = run(h, down);
  EXPECT_NEAR(a, static_cast<double>(up.eq46()), 1e-9 * std::fabs(a));
  EXPECT_NEAR(b, static_cast<double>(down.eq46()), 1e-9 * std::fabs(b));
  EXPECT_NEAR(b - a, 2 * 200 * 16.4, 1e-6);  // 2*FRICT*WK between the two directions
}

TEST(Dmath1, UsesTheLatestValuesThroughTheSavedAddresses) {
  // DMATH1 keeps addresses, not values: FMATH1 must see a PB changed after DMATH1.
  Harness h({"fp.s", "stmt.s", "../../listings/dmath1.s"});
  Case c{150, 9.621, 60, 7.4315, 14.12, 63.455, 13.7, 200, 0, 16.4};
  run(h, c);
  const sds::Word pb_cell = Harness::kOperand + 2 * 2;  // third actual of DMATH1
  Real39 pb = Real39::from_long_double(100);
  h.cpu().memory().write(pb_cell, pb.lo());
  h.cpu().memory().write(pb_cell + 1, pb.hi());
  auto f = h.call("FMATH1", {R(150)});
  Case c2 = c;
  c2.pb = 100;
  EXPECT_NEAR(static_cast<double>(f.value), static_cast<double>(c2.eq46()), 1e-6);
}
