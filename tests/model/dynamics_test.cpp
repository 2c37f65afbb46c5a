// dynamics_test.cpp — the IDP calculations' energy balances, INTRKPMC's order, the
// ODP start's limit cycle, and the adaptive integrator's agreement with itself and with
// the memo's method as its step shrinks.
//
// Example: after 180..190, XMNEW*TNEW == XMOLD*TOLD + XMDEL*TDEL (the receiver's energy
// balance, §3.3.5) and F*k5 == PDM*(Y00-Y0) + Y0*(PDM-PD1)/G3 (eq. 3.4).
//
// Known inaccuracies: none.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/analysis.h"
#include "model/run.h"

namespace sds::model {
namespace {

Program<double> at_first_idp(const Deck& d) {
  Program<double> p(d);
  p.initialize();
  p.start_at_odp();
  p.run_compression_stroke();
  return p;
}

TEST(IdpCalculations, ReceiverEnergyAndMassBalance) {
  Program<double> p = at_first_idp(appendix_e_deck());
  p.inner_dead_point();
  const double xmold_before = p.current_cycle().xmold;
  // §3.3.5: m_new = m_old + m_del, T_new by the energy balance, eq. 3.3 for TDEL
  EXPECT_NEAR(p.XMNEW, xmold_before + p.XMDEL, 1e-15);
  EXPECT_NEAR(p.XMNEW * p.TNEW, xmold_before * p.TAMB() + p.XMDEL * p.TDEL, 1e-12);
  EXPECT_NEAR(p.TDEL, p.TAMB() + p.F1() * p.XK2 / (2 * p.XK1 * p.YS), 1e-12);
  // the iteration stopped with |P - PMEAN| <= 0.1 and m = m_new - w_mean * period
  EXPECT_LE(std::fabs(p.P - p.PMEAN), 0.1);
  EXPECT_NEAR(p.XM, p.XMNEW - p.WMEAN * p.PERIOD, 1e-15);
  EXPECT_NEAR(p.PDEL(), p.PMEAN, 0);
  EXPECT_NEAR(p.PINL(), 1.13 * p.PDEL(), 1e-12);
  // eq. 3.7 and 3.8
  EXPECT_NEAR(p.GHP, p.XK4 * p.WMEAN * p.TNEW * (1 - std::pow(p.PATM() / p.PDEL(), 1 - 1 / p.G3())), 1e-9);
  EXPECT_NEAR(p.SFC, p.F1() * .0036 / (p.PERIOD * p.GHP), 1e-9);
  EXPECT_GT(p.GHP, 0);
}

TEST(IdpCalculations, CombustionEnergyBalanceAllThreeBranches) {
  Deck d = appendix_e_deck();
  Program<double> base = at_first_idp(d);
  ASSERT_LE(base.Y1(), .327);  // the first stroke reaches the first-stroke injection point
  const double k5 = base.XK5, g3 = base.G3();
  // (a) F > F2: constant-volume rise to PDMAX, then constant pressure (188, eq. 3.4)
  {
    Program<double> p = base;
    p.PDMAX() = p.PD() * 1.5;
    p.inner_dead_point();
    double F = .5 * p.F1();
    ASSERT_EQ(p.PDM, p.PDMAX());
    ASSERT_GT(p.Y00(), p.Y0());
    EXPECT_NEAR(F * k5, p.PDM * (p.Y00() - p.Y0()) + p.Y0() * (p.PDM - p.PD1) / g3, 1e-9);
  }
  // (b) F < F2: constant volume only (186): F*k5 = Y0*(PDM-PD1)/G3, Y00 = Y0
  {
    Program<double> p = base;
    p.F1() = 2.0;
    p.inner_dead_point();
    double F = .5 * p.F1();
    EXPECT_LT(p.PDM, p.PDMAX());
    EXPECT_EQ(p.Y00(), p.Y0());
    EXPECT_NEAR(F * k5, p.Y0() * (p.PDM - p.PD1) / g3, 1e-9);
  }
  // (c) PD already at PDMAX (1875): all of the fuel burns at constant pressure
  {
    Program<double> p = base;
    p.PDMAX() = p.PD();
    p.inner_dead_point();
    double F = .5 * p.F1();
    EXPECT_NEAR(F * k5, p.PDM * (p.Y00() - p.Y0()), 1e-9);
  }
  // (d) no injection (IDP outside .327 on the first stroke, 181): no combustion
  {
    Program<double> p = base;
    p.Y1() = 0.5;
    p.inner_dead_point();
    EXPECT_EQ(p.PDM, p.PD1);
    EXPECT_EQ(p.Y00(), p.Y0());
    EXPECT_EQ(p.current_cycle().f_burnt, 0.0);
  }
}

TEST(Program, SenseLightsTestAndTurnOff) {
  Program<double> p(appendix_e_deck());
  p.sense_light(5);
  EXPECT_TRUE(p.light_on(5));
  EXPECT_TRUE(p.test_light(5));
  EXPECT_FALSE(p.test_light(5));
  p.sense_light(24);
  p.sense_light(0);
  EXPECT_FALSE(p.light_on(24));
}

TEST(Intrkpmc, FourthOrderOnAHarmonicOscillator) {
  // y'' = -y from y=1: after t=1 the error shrinks ~16x per halving of H.
  auto err = [](double H) {
    Intrkpmc<double> k;
    int M = 1;
    double X = 0, Y1 = 1, Y2 = 0, Z1 = 0, Z2 = 0;
    int n = static_cast<int>(std::lround(1.0 / H));
    for (int i = 0; i < n; ++i) k.step(M, X, Y1, Y2, Z1, Z2, H, [&] { return -Y1; });
    EXPECT_NEAR(X, 1.0, 1e-12);
    return std::fabs(Y1 - std::cos(1.0));
  };
  double e1 = err(0.01), e2 = err(0.005);
  EXPECT_LT(e1, 1e-7);
  EXPECT_GT(e1 / e2, 12.0);
}

TEST(OdpStart, ReachesALimitCycleIn400Cycles) {
  RunOptions o;
  o.cycles = 400;
  auto r = run_odp_start<double>(appendix_e_deck(), o);
  ASSERT_EQ(r.cycles.size(), 400u);
  double lo = 1e9, hi = 0, ylo = 1e9, yhi = 0;
  for (size_t i = 380; i < 400; ++i) {
    lo = std::min(lo, r.cycles[i].rpm);
    hi = std::max(hi, r.cycles[i].rpm);
    ylo = std::min(ylo, r.cycles[i].y_odp);
    yhi = std::max(yhi, r.cycles[i].y_odp);
    EXPECT_FALSE(r.cycles[i].beyond_oml);
    EXPECT_LE(r.cycles[i].y_idp, .7874);  // fuel is injected every cycle
  }
  EXPECT_LT((hi - lo) / hi, 0.003);  // steady within 0.3 % (the RPM's step quantisation)
  EXPECT_LT(yhi - ylo, 0.002);
  EXPECT_GT(r.cycles.back().rpm, r.cycles.front().rpm);  // it speeds up from the start
  EXPECT_GT(r.cycles.back().pdel, r.cycles.front().pdel);  // delivery pressure builds up
}

TEST(Adaptive, ConvergesWithTolerance) {
  auto cyc = [](double tol) {
    RunOptions o;
    o.cycles = 3;
    o.integrator = Integrator::kAdaptive;
    o.tolerance = tol;
    return run_odp_start<double>(appendix_e_deck(), o).cycles.back();
  };
  auto a = cyc(1e-8), b = cyc(1e-12);
  EXPECT_NEAR(a.y_idp, b.y_idp, 1e-6);
  EXPECT_NEAR(a.y_odp, b.y_odp, 1e-6);
  EXPECT_NEAR(a.period, b.period, 1e-8);
}

TEST(Adaptive, MemoMethodApproachesItAsTheStepShrinks) {
  // The program's error (mostly the one-step pressure lag, A1) is first order in H:
  // a quarter of the step gives about a quarter of the first-cycle ODP error.
  RunOptions ao;
  ao.cycles = 1;
  ao.integrator = Integrator::kAdaptive;
  double ref = run_odp_start<double>(appendix_e_deck(), ao).cycles[0].y_odp;
  auto pmc = [](double h) {
    Deck d = appendix_e_deck();
    d.C[26] = h;
    RunOptions o;
    o.cycles = 1;
    return run_odp_start<double>(d, o).cycles[0].y_odp;
  };
  double e1 = std::fabs(pmc(5e-5) - ref), e4 = std::fabs(pmc(1.25e-5) - ref);
  EXPECT_GT(e1, 1e-3);
  EXPECT_LT(e4, e1 / 2.5);
}

TEST(Errors, ImpossibleParametersGiveAMessageNotACrash) {
  Deck d = appendix_e_deck();
  d.W = 0.01;  // a feather-weight piston flies past the bounce cylinder's end
  RunOptions o;
  o.cycles = 5;
  try {
    run_odp_start<double>(d, o);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("statement"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sds::model

namespace sds::model {
namespace {

TEST(Output, CsvHasTheIssuesColumns) {
  RunOptions o;
  o.cycles = 2;
  auto r = run_odp_start<double>(appendix_e_deck(), o);
  std::ostringstream s;
  write_cycles_csv(s, r.cycles);
  std::string text = s.str();
  EXPECT_EQ(text.rfind("cycle,y_idp,y_odp,rpm,pdel,tdel,tnew,ghp,sfc,pb_odp,", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
  EXPECT_NE(text.find("\n2,"), std::string::npos);
}

TEST(Output, OdpStartTypesEveryBreakpointKind) {
  RunOptions o;
  o.cycles = 2;
  o.typeouts = true;
  auto r = run_odp_start<double>(appendix_e_deck(), o);
  for (const char* k : {"1/", "EX CL ", "PB=PBREF,Y", "IDP", "2/", "3/ ", "COMP OUTL", "EX OP ", "ODP", "COMP INL "}) {
    bool seen = false;
    for (const auto& l : r.paper) seen = seen || l.rfind(k, 0) == 0;
    EXPECT_TRUE(seen) << k;
  }
  // cycle 1 has no compressor intake (PC1 = 0, JC = 1 throughout, A10): COMP INL first
  // appears in cycle 2, after the first RPM line
  size_t rpm = 0, inl = 0;
  for (size_t i = 0; i < r.paper.size(); ++i) {
    if (!rpm && r.paper[i].find(" RPM") != std::string::npos) rpm = i;
    if (!inl && r.paper[i].rfind("COMP INL", 0) == 0) inl = i;
  }
  EXPECT_GT(inl, rpm);
}

TEST(Output, IdpStartDividesByAZeroPeriod) {
  // A11: PERIOD = 1.8*X = 0 at the IDP start's 175, so WDEL and SFC are +Inf (double)
  auto r = run_idp_start<double>(appendix_e_deck(), RunOptions{});
  ASSERT_EQ(r.cycles.size(), 1u);
  EXPECT_TRUE(std::isinf(r.cycles[0].wdel));
  EXPECT_TRUE(std::isinf(r.cycles[0].sfc));
  EXPECT_NEAR(r.cycles[0].pdel, 21.5102, 5e-5);
}

}  // namespace
}  // namespace sds::model
