// figures_slow_test.cpp — every figure of memo Appendix E with the defaults of
// listings/figures.h (40 cycles to the steady state; about 25 s of host time, label slow):
// twelve pictures with ink (E2, E4 from the typewriter), E10's acceleration range against
// the native model, E11 one strip wide.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/listings/figures_test_util.h"

using namespace figures_test;
using sds::listings::make_figures;

// Every figure with the defaults (about 25 s of host time).
TEST(FiguresSlow, AllOfAppendixE) {
  FiguresOptions o = options("all");
  auto r = make_figures(o);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.figures.size(), 12u);
  int made = 0;
  for (const auto& f : r.figures) {
    ASSERT_TRUE(f.made) << f.number << ": " << f.why_not;
    ++made;
    EXPECT_GT(ink_pixels(o.out / f.file, f.device == "oscilloscope"), 1000) << f.number;
    const Annotated a = compare_annotated(o.out, f);  // the same pixels, caption and axes around
    EXPECT_EQ(a.differing, 0) << f.number;
    EXPECT_GT(a.margin_ink, 3000) << f.number;
    if (f.device == "typewriter") continue;  // (cycle, value) pairs, not inches
    const Box b = box(f);
    {
      EXPECT_GT(b.n, 100u) << f.number;
      EXPECT_GE(b.x0, 0.0) << f.number;
      EXPECT_LE(b.x1, 10.0) << f.number;
    }
  }
  EXPECT_EQ(made, 12);
  std::ifstream md(o.out / "figures.md");
  std::stringstream ss;
  ss << md.rdbuf();
  for (int i = 1; i <= 12; ++i)
    EXPECT_NE(ss.str().find("**E" + std::to_string(i) + "**"), std::string::npos) << i;

  // E10: acceleration against stroke, 50,000 in/s^2 per inch about the tube's middle.
  const FigureResult& e10 = r.figures[9];
  const auto steps = native(e10.first_cycle, e10.last_cycle);
  const auto [alo, ahi] = range(steps, [](auto& s) { return s.yddot; });
  const Box b = box(e10);
  EXPECT_NEAR((b.y1 - e10.origin_y) * e10.y_per_inch, ahi, 0.01 * (ahi - alo));
  EXPECT_NEAR((b.y0 - e10.origin_y) * e10.y_per_inch, alo, 0.01 * (ahi - alo));
  // E11: one strip of the strip chart, the width of the paper.
  const Box b11 = box(r.figures[10]);
  EXPECT_LT(b11.x0, 0.1);
  EXPECT_GT(b11.x1, 9.9);
}
