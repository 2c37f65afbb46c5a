// appendix_f_test.cpp — the memo's Appendix F test case against its analytic solution,
// the per-cycle error of the memo's method, and the pictures.
//
// Example: with H = 2.5e-5 s the typed IDP is within 5e-5 in of (F2) for three cycles.
//
// Known inaccuracies: none.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "model/analysis.h"
#include "model/appendix_f.h"
#include "model/plots.h"
#include "model/run.h"

namespace sds::model {
namespace {

TEST(AppendixF, AnalyticIdpAndInitialSpeed) {
  AppendixF f;
  // (F2): P1 at y_IDP is Pdmax
  EXPECT_NEAR(f.P0 * std::pow(f.y0() / f.y_idp(), f.gamma), f.Pdmax, 1e-9);
  // (F3): the energy integral — kinetic energy at y0 equals the work to y_IDP, checked
  // by a Simpson quadrature of the acceleration
  int n = 20000;
  double a = f.y_idp(), b = f.y0(), h = (b - a) / n, s = f.accel(a) + f.accel(b);
  for (int i = 1; i < n; ++i) s += f.accel(a + i * h) * (i % 2 ? 4 : 2);
  double work = s * h / 3;  // ∫ ÿ dy from y_IDP to y0 (negative of the KE gained inward)
  EXPECT_NEAR(f.v0() * f.v0() / 2, work, 1e-4 * std::fabs(work));
  EXPECT_LT(f.v0(), 0);
}

TEST(AppendixF, IntegratorReachesTheAnalyticIdpAndConverges) {
  AppendixF f;
  double prev = 1e9;
  for (double h : {1e-4, 5e-5, 2.5e-5}) {
    auto r = run_appendix_f(f, h, 3);
    ASSERT_EQ(r.cycles.size(), 3u);
    double worst = 0;
    for (const auto& c : r.cycles) {
      worst = std::max(worst, std::fabs(c.typed_error));
      EXPECT_LT(std::fabs(c.vertex_error), 1e-6) << "H=" << h;  // the integration itself
      EXPECT_GT(c.typed_error, 0);  // the typed IDP is one step past the minimum
    }
    EXPECT_LT(worst, prev) << "H=" << h;
    prev = worst;
  }
  EXPECT_LT(prev, 5e-5);
  // "the initial values should be duplicated at the centre point"
  auto r = run_appendix_f(f, 2.5e-5, 2);
  EXPECT_NEAR(r.cycles[0].centre_speed, std::fabs(f.v0()), 1e-3);
}

TEST(AppendixF, HalvingAbove600PsiIsCheaperForTheSameAccuracy) {
  AppendixF f;
  auto fine = run_appendix_f(f, 2.5e-5, 2, false);
  auto vs = run_appendix_f(f, 5e-5, 2, true);
  EXPECT_LT(vs.steps, fine.steps);
  EXPECT_NEAR(vs.cycles[0].typed_error, fine.cycles[0].typed_error, 1e-6);
}

TEST(ErrorPerCycle, MemoMethodAgainstAdaptive) {
  auto e = pmc_error_per_cycle(appendix_e_deck(), 3);
  ASSERT_EQ(e.size(), 3u);
  for (const auto& c : e) {
    // the lagged pressures (A1) cost the PMC program some 0.01 in at the IDP and
    // 0.1 in at the ODP per cycle at H = 5e-5 s; far more would mean a broken integrator
    EXPECT_GT(std::fabs(c.d_y_odp), 1e-3);
    EXPECT_LT(std::fabs(c.d_y_odp), 0.2);
    EXPECT_LT(std::fabs(c.d_y_idp), 0.03);
    EXPECT_LT(std::fabs(c.d_time), 1e-3);
  }
}

TEST(Plots, FiguresAreWrittenAsPngAndSvg) {
  std::string dir = std::string(SDS_BINARY_DIR) + "/tests/model/plots-test";
  std::filesystem::remove_all(dir);
  Trace t;
  RunOptions o;
  o.cycles = 15;
  o.on_step = t.recorder();
  auto r = run_odp_start<double>(appendix_e_deck(), o);
  auto files = write_figures(dir, r.cycles, t);
  EXPECT_EQ(files.size(), 20u);  // E1-E10 (E3 ours), each PNG and SVG
  for (const auto& f : files) {
    ASSERT_TRUE(std::filesystem::exists(f)) << f;
    EXPECT_GT(std::filesystem::file_size(f), 2000u) << f;
  }
  EXPECT_THROW(write_figure("/proc/no-such-dir/x", Figure{"x", "t", "x", "y", {}}), ModelError);
}

}  // namespace
}  // namespace sds::model
