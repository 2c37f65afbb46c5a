// limit_cycle_test.cpp — the limit cycle by Newton shooting (model/limit_cycle.h) against
// the §5.1 ODP start run for 400 cycles, and its Floquet multipliers.
//
// Example: for the memo's deck (W = 23.57) the shooting's RPM, PDEL, TDEL, TNEW, GHP, SFC,
// IDP and ODP lie within the 400-cycle start's own convergence of its last cycle: over its
// last 100 cycles the start still moves by up to M = max |x(400) - x(j)|, j = 300..399,
// which for a geometric approach with the slowest multiplier mu leaves
// |x(400) - x(inf)| ~ M mu^100 / (1 - mu^100) (= 0.12 M for mu = 0.978).
//
// Known inaccuracies: the estimate assumes the start's last 100 cycles approach along the
// slowest modes (the others are below 0.85: 0.85^300 ~ 1e-21); a window of 100 cycles,
// not 20, because the memo's method still hops between neighbouring step counts of the
// period until ~cycle 380 at W = 23.7, and the adaptive integrator's slowest pair of
// multipliers is complex (0.9778 ± 0.0072i), so a short window can fall on a turning
// point. The margin is 1.5 times the estimate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/limit_cycle.h"
#include "model/run.h"

namespace sds::model {
namespace {

struct Quantity {
  const char* name;
  double CycleRecord::*field;
};
const Quantity kQuantities[] = {{"rpm", &CycleRecord::rpm},     {"pdel", &CycleRecord::pdel},
                                {"tdel", &CycleRecord::tdel},   {"tnew", &CycleRecord::tnew},
                                {"ghp", &CycleRecord::ghp},     {"sfc", &CycleRecord::sfc},
                                {"y_idp", &CycleRecord::y_idp}, {"y_odp", &CycleRecord::y_odp},
                                {"pb_odp", &CycleRecord::pb_odp}};

// The shooting against the 400-cycle start, quantity by quantity.
void expect_agrees_with_400_cycle_start(const Deck& d, Integrator integrator) {
  LimitCycleOptions lo;
  lo.integrator = integrator;
  const LimitCycle lc = find_limit_cycle(d, lo);
  ASSERT_TRUE(lc.converged) << lc.message;
  RunOptions ro;
  ro.cycles = 400;
  ro.integrator = integrator;
  const auto t = run_odp_start<double>(d, ro).cycles;
  ASSERT_EQ(t.size(), 400u);
  const double mu = lc.spectral_radius, muk = std::pow(mu, 100);
  ASSERT_LT(mu, 1);
  for (const Quantity& q : kQuantities) {
    const double last = t[399].*q.field, limit = lc.cycle.*q.field;
    double moves = 0;
    for (size_t j = 299; j < 399; ++j) moves = std::max(moves, std::fabs(last - t[j].*q.field));
    const double convergence = moves * muk / (1 - muk);
    EXPECT_LE(std::fabs(limit - last), 1.5 * convergence + 1e-9 * std::fabs(last))
        << q.name << ": limit cycle " << limit << ", cycle 400 " << last << ", still moving by " << moves;
  }
}

TEST(LimitCycle, MemoMethodAgreesWithThe400CycleStartW2357) {
  // W = 23.57 as the transcript's typed "1/" dump (gasifier-notes A3): the program's own
  // map has its fixed point where every ODP start ends (1823.708 RPM, 658 steps of H).
  expect_agrees_with_400_cycle_start(appendix_e_deck(), Integrator::kPmc);
  const LimitCycle lc = find_limit_cycle(appendix_e_deck());
  EXPECT_EQ(lc.map, CycleMap::Kind::kProgram);
  EXPECT_LT(lc.residual, 1e-10);
  EXPECT_NEAR(lc.cycle.period, 658 * 5e-5, 1e-12);  // a whole number of steps
  EXPECT_NEAR(lc.cycle.rpm, 1823.708, 5e-4);
  EXPECT_NEAR(lc.cycle.pdel, 41.55656, 5e-5);
}

TEST(LimitCycle, MemoMethodAgreesWithThe400CycleStartW237) {
  Deck d = appendix_e_deck();
  d.W = 23.7;  // the data card's value
  expect_agrees_with_400_cycle_start(d, Integrator::kPmc);
}

TEST(LimitCycle, AdaptiveAgreesWithItsOwn400CycleStart) {
  expect_agrees_with_400_cycle_start(appendix_e_deck(), Integrator::kAdaptive);
}

TEST(LimitCycle, FixedPointReproducesItselfOneCycleLater) {
  // The reported state is a fixed point of the cycle map that found it: one more cycle
  // from it returns it to the residual's accuracy (for both integrators).
  for (Integrator i : {Integrator::kPmc, Integrator::kAdaptive}) {
    LimitCycleOptions lo;
    lo.integrator = i;
    const LimitCycle lc = find_limit_cycle(appendix_e_deck(), lo);
    Program<double> p(appendix_e_deck());
    p.initialize();
    p.start_at_odp();
    for (int k = 0; k < 30; ++k) p.run_cycle();  // the running engine's discrete state
    CycleMap map(p, i, lc.map);
    const Eigen::VectorXd next = map(lc.state).next;
    const double r = ((next - lc.state).cwiseQuotient(lc.scale)).cwiseAbs().maxCoeff();
    EXPECT_LT(r, 1e-9) << (i == Integrator::kPmc ? "pmc" : "adaptive");
  }
}

TEST(LimitCycle, FloquetMultipliersInsideTheUnitCircleForTheMemosCase) {
  // The memo's case is a stable engine: every multiplier inside the unit circle. The
  // slowest, ~0.978, is the exhaust receiver's (its mass and temperature relax over
  // ~45 cycles, which is why the ODP start needs hundreds); the piston's own modes die
  // within a few cycles.
  for (Integrator i : {Integrator::kPmc, Integrator::kAdaptive}) {
    LimitCycleOptions lo;
    lo.integrator = i;
    const LimitCycle lc = find_limit_cycle(appendix_e_deck(), lo);
    ASSERT_FALSE(lc.multipliers.empty());
    EXPECT_EQ(static_cast<int>(lc.multipliers.size()), lc.map == CycleMap::Kind::kProgram ? 8 : 7);
    for (const auto& m : lc.multipliers) EXPECT_LT(std::abs(m), 1.0);
    EXPECT_GT(lc.spectral_radius, 0.95);
    EXPECT_LT(lc.spectral_radius, 0.99);
    EXPECT_NEAR(std::abs(lc.multipliers.front()), lc.spectral_radius, 0);
  }
}

TEST(LimitCycle, SectionMapsFixedPointIsNearTheProgramsOwn) {
  // Restarting the step grid on the section is another discretisation of the same
  // engine: its fixed point differs from the program's by a few tenths of a per cent.
  const LimitCycle lc = find_limit_cycle(appendix_e_deck());
  ASSERT_TRUE(lc.section_converged);
  EXPECT_NE(lc.section_cycle.pdel, lc.cycle.pdel);
  EXPECT_NEAR(lc.section_cycle.rpm / lc.cycle.rpm, 1, 2e-3);
  EXPECT_NEAR(lc.section_cycle.pdel / lc.cycle.pdel, 1, 5e-3);
  EXPECT_NEAR(lc.section_cycle.tnew / lc.cycle.tnew, 1, 2e-3);
}

TEST(LimitCycle, TakesFewerCyclesThanTheStart) {
  // Cycles run, not time (benchmarks measure time: bench_model BM_ModelLimitCycleSolve):
  // the 400-cycle start is still 2e-2 K from its limit in TNEW; the shooting's fixed
  // point is exact to 1e-10 in fewer than half its cycles.
  for (double w : {23.57, 23.7}) {
    Deck d = appendix_e_deck();
    d.W = w;
    const LimitCycle lc = find_limit_cycle(d);
    EXPECT_LT(lc.evaluations, 200) << "W = " << w;
  }
}

TEST(LimitCycle, AdaptiveStateIsOnTheSection) {
  // The adaptive integrator ends the power stroke on ẏ = 0: its map has 7 states, and
  // its period is not a whole number of steps.
  LimitCycleOptions lo;
  lo.integrator = Integrator::kAdaptive;
  const LimitCycle lc = find_limit_cycle(appendix_e_deck(), lo);
  EXPECT_EQ(lc.map, CycleMap::Kind::kSection);
  EXPECT_EQ(lc.state.size(), OdpState::kSection);
  EXPECT_EQ(lc.cycle.ydot_odp, 0.0);
  EXPECT_NEAR(lc.state[OdpState::kPERIOD], lc.cycle.period, 1e-12 * lc.cycle.period);
}

TEST(LimitCycle, ImpossibleDeckIsAnErrorNotACrash) {
  Deck d = appendix_e_deck();
  d.W = 0.01;  // the piston flies past the bounce cylinder's end in the warm-up
  EXPECT_THROW(find_limit_cycle(d), ModelError);
}

}  // namespace
}  // namespace sds::model
