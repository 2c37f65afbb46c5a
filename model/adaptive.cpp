// adaptive.cpp — Dormand–Prince 5(4) with event location on the gasifier's strokes (see
// adaptive.h for what it solves and how it differs from the memo's method).
//
// Example: AdaptiveIntegrator(1e-11).power_stroke(p) after p.power_stroke_init().
//
// Known inaccuracies: see adaptive.h.
#include "model/adaptive.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <type_traits>
#include <vector>

namespace sds::model {
namespace {

// Dormand & Prince (1980) RK5(4)7M as its Butcher tableau: stage i's state is
// x + h·Σ_j A(i,j)·k_j; the step x + h·Σ b_j k_j (5th order; A's last row, so the 7th stage
// is the next step's first: FSAL); the error estimate h·Σ e_j k_j, e = b - b̂ (4th order).
// The nodes c = 0, 1/5, 3/10, 4/5, 8/9, 1, 1 are not needed: the ODE is autonomous.
// The coefficients are constexpr arrays seen through Eigen::Map: the tableau as matrices,
// its numbers still constants to the compiler.
constexpr double kA[7][7] = {
    {0, 0, 0, 0, 0, 0, 0},
    {1.0 / 5, 0, 0, 0, 0, 0, 0},
    {3.0 / 40, 9.0 / 40, 0, 0, 0, 0, 0},
    {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0, 0},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0, 0},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0, 0},
    {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0}};
constexpr double kE[7] = {71.0 / 57600, 0, -71.0 / 16695, 71.0 / 1920, -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
struct DormandPrince {
  Eigen::Map<const Eigen::Matrix<double, 7, 7, Eigen::RowMajor>> A{&kA[0][0]};
  Eigen::Map<const Eigen::Matrix<double, 7, 1>> e{kE};
};
const DormandPrince kDp{};

struct Event {
  std::function<double(double y, double v)> g;  // > 0 before the event
  std::function<void(double y, double v)> fire;
  bool active = true;
};

}  // namespace

double AdaptiveIntegrator::accel(const Program<double>& p, double y, int jb, int jc, int jd, double dir, double* pbo,
                                 double* pco, double* pdo) {
  double pb, pc, pd;
  switch (jb) {
    case 1: pb = p.B0() * std::pow(p.CYB - y, -p.G4()); break;
    case 2: pb = p.PBREF(); break;
    default: pb = p.B0() * std::pow(p.CYB - y, -p.G5()); break;
  }
  switch (jc) {
    case 1: pc = p.PCINT(); break;
    case 2: pc = p.C0() * std::pow(p.CYC - y, -p.G1()); break;
    default: pc = p.PINL(); break;
  }
  switch (jd) {
    case 1: pd = p.PDEL(); break;
    case 2: pd = p.D0() * std::pow(p.CYD + y, -p.G2()); break;
    case 3: pd = p.PDMAX(); break;
    case 4: pd = p.D0() * std::pow(p.CYD + y, -p.G3()); break;
    default: pd = p.PDO1() - (p.PDO1() - p.PDEL()) * (y - p.YEXH()) * 2.0; break;
  }
  if (pbo) *pbo = pb;
  if (pco) *pco = pc;
  if (pdo) *pdo = pd;
  double fr = dir > 0 ? p.FRICT() : -p.FRICT();
  return p.WK() * (pd * p.AD - pb * p.AB - pc * p.AC + p.PNB * (p.AC - p.AD) - fr);
}

template <class Rhs>
AdaptiveIntegrator::State AdaptiveIntegrator::dp_step(const State& s, double h, Rhs&& rhs, double* err) const {
  // x = (y, ẏ); x' = f(x) = (ẏ, a(y, ẏ)); K's columns are the stages f(x_i).
  using Vec2 = Eigen::Vector2d;
  auto f = [&](const Vec2& x) { return Vec2(x[1], rhs(x[0], x[1])); };
  Eigen::Matrix<double, 2, 7> K;
  const Vec2 x0(s.y, s.v);
  K.col(0) = f(x0);
  // Stage I's state from the I stages before it, x0 + h·K·A(I, 0..I-1)ᵀ, summed in stage
  // order component by component: Eigen's product (or Vector2d sums) for these 2×I
  // blocks measured 30-40 % slower per cycle (bench_model BM_ModelAdaptiveCycle, medians,
  // 150 against 205 µs), this 0-10 %.
  auto stage = [&]<int I>(std::integral_constant<int, I>) {
    double a = 0, b = 0;
    for (int j = 0; j < I; ++j) a += kDp.A(I, j) * K(0, j), b += kDp.A(I, j) * K(1, j);
    return Vec2(x0[0] + h * a, x0[1] + h * b);
  };
  K.col(1) = f(stage(std::integral_constant<int, 1>{}));
  K.col(2) = f(stage(std::integral_constant<int, 2>{}));
  K.col(3) = f(stage(std::integral_constant<int, 3>{}));
  K.col(4) = f(stage(std::integral_constant<int, 4>{}));
  K.col(5) = f(stage(std::integral_constant<int, 5>{}));
  const Vec2 x1 = stage(std::integral_constant<int, 6>{});  // A's last row is b
  if (err) {
    K.col(6) = f(x1);
    const Vec2 ex = h * (K * kDp.e);
    const double sy = rtol_ * (1.0 + std::max(std::fabs(s.y), std::fabs(x1[0])));
    const double sv = rtol_ * (100.0 + std::max(std::fabs(s.v), std::fabs(x1[1])));
    *err = std::max(std::fabs(ex[0]) / sy, std::fabs(ex[1]) / sv);
  }
  return State{s.t + h, x1[0], x1[1]};
}

namespace {

// Integrates until the `final_event` fires, handling the others on the way.
template <class Step, class Rhs>
void integrate_stroke(Step&& step, Rhs&& rhs, double& t, double& y, double& v, std::vector<Event>& ev, size_t final_event,
                      long& accepted, long& rejected, const std::function<void(double, double, double)>& observe) {
  double h = 1e-5;
  const double hmax = 2e-4;
  bool done = false;
  long guard = 0;
  while (!done) {
    if (++guard > 5'000'000) throw ModelError("model: adaptive integrator: the stroke does not end");
    double err = 0;
    auto s1 = step(t, y, v, h, &err);
    if (!(err <= 1.0)) {
      ++rejected;
      double fac = err == err ? std::max(0.2, 0.9 * std::pow(err, -0.2)) : 0.2;
      h *= fac;
      if (h < 1e-14) throw ModelError("model: adaptive integrator: step size underflow at t=" + std::to_string(t));
      continue;
    }
    // Earliest event whose function changes sign over the step.
    double best = 2.0;
    size_t which = ev.size();
    for (size_t k = 0; k < ev.size(); ++k) {
      if (!ev[k].active) continue;
      double g0 = ev[k].g(y, v), g1 = ev[k].g(s1.y, s1.v);
      if (!(g0 > 0 && g1 <= 0)) continue;
      // Illinois regula falsi on θ ∈ (0, 1], each g evaluated on a re-taken DP step.
      double lo = 0, hi = 1, glo = g0, ghi = g1;
      int side = 0;
      for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
        double th = (glo * hi - ghi * lo) / (glo - ghi);
        if (!(th > lo && th < hi)) th = 0.5 * (lo + hi);
        auto sm = step(t, y, v, th * h, nullptr);
        double gm = ev[k].g(sm.y, sm.v);
        if (gm > 0) {
          lo = th; glo = gm;
          if (side == -1) ghi *= 0.5;
          side = -1;
        } else {
          hi = th; ghi = gm;
          if (side == 1) glo *= 0.5;
          side = 1;
        }
      }
      if (hi < best) {
        best = hi;
        which = k;
      }
    }
    ++accepted;
    if (which < ev.size()) {
      auto se = step(t, y, v, best * h, nullptr);
      t = se.t; y = se.y; v = se.v;
      ev[which].active = false;
      ev[which].fire(y, v);
      if (which == final_event) done = true;
    } else {
      t = s1.t; y = s1.y; v = s1.v;
    }
    if (observe) observe(t, y, v);
    (void)rhs;
    double fac = err > 0 ? std::min(5.0, std::max(0.2, 0.9 * std::pow(err, -0.2))) : 5.0;
    h = std::min(hmax, h * fac);
  }
}

}  // namespace

void AdaptiveIntegrator::compression_stroke(Program<double>& p) {
  const double dir = -1;
  int jb = p.PB1 > p.PBREF() ? 1 : 2;
  int jc = p.PC1 > p.PCINT() ? 2 : 1;
  int jd = p.Y1() > p.YEXH() ? 1 : 2;
  auto rhs = [&](double y, double v) { (void)v; return accel(p, y, jb, jc, jd, dir); };
  auto step = [&](double t, double y, double v, double h, double* err) { return dp_step(State{t, y, v}, h, rhs, err); };
  std::vector<Event> ev;
  ev.push_back({[&](double y, double) { double pb; accel(p, y, 1, jc, jd, dir, &pb); return pb - p.PBREF(); },
                [&](double, double) { jb = 2; }, jb == 1});
  ev.push_back({[&](double y, double) { double pc; accel(p, y, jb, 2, jd, dir, nullptr, &pc); return pc - p.PCINT(); },
                [&](double y, double) { jc = 1; p.YCINT = y; p.sense_light(4); }, jc == 2});
  ev.push_back({[&](double y, double) { return y - p.YEXH(); }, [&](double, double) { jd = 2; }, jd == 1});
  // The IDP: ẏ rises through zero; armed after the first step leaves ẏ = 0.
  ev.push_back({[&](double, double v) { return -v; }, [&](double, double) {}, true});
  double t = p.X(), y = p.Y1(), v = p.Y2();
  std::function<void(double, double, double)> obs;
  if (p.on_step)
    obs = [&](double tt, double yy, double vv) {
      double pb, pc, pd, a = accel(p, yy, jb, jc, jd, dir, &pb, &pc, &pd);
      p.on_step(StepSample{tt, yy, vv, a, pb, pc, pd, 0, p.cycle()});
    };
  // Take the first step off the dead point by hand so that -v > 0 holds.
  {
    double err;
    double h0 = 1e-7;
    auto s1 = step(t, y, v, h0, &err);
    if (!(s1.v < 0)) throw ModelError("model: adaptive: the piston does not move inward at the start of the compression stroke");
    t = s1.t; y = s1.y; v = s1.v;
  }
  integrate_stroke(step, rhs, t, y, v, ev, 3, accepted_, rejected_, obs);
  p.X() = t;
  p.Y1() = y;
  p.Y2() = 0.0;
  accel(p, y, jb, jc, jd, dir, &p.PB(), &p.PC(), &p.PD());
  p.JB = jb; p.JC = jc; p.JD = jd;
}

void AdaptiveIntegrator::power_stroke(Program<double>& p) {
  const double dir = 1;
  int jb = 3;
  int jd = p.Y1() < p.Y00() ? 3 : 4;
  int jc = p.PC1 < p.PINL() ? 2 : 3;
  auto rhs = [&](double y, double v) { (void)v; return accel(p, y, jb, jc, jd, dir); };
  auto step = [&](double t, double y, double v, double h, double* err) { return dp_step(State{t, y, v}, h, rhs, err); };
  std::vector<Event> ev;
  ev.push_back({[&](double y, double) { return p.Y00() - y; }, [&](double, double) { if (jd == 3) jd = 4; }, jd == 3});
  ev.push_back({[&](double y, double) { double pc; accel(p, y, jb, 2, jd, dir, nullptr, &pc); return p.PINL() - pc; },
                [&](double, double) { jc = 3; }, jc == 2});
  ev.push_back({[&](double y, double) { return p.YEXH() - y; },
                [&](double y, double) {
                  double pd;
                  accel(p, y, jb, jc, jd, dir, nullptr, nullptr, &pd);
                  if (pd > p.PDEL()) { jd = 5; p.PDO1() = pd; }
                  else jd = 1;
                },
                p.Y1() < p.YEXH()});
  ev.push_back({[&](double y, double) { return jd == 5 ? p.YEXH() + 0.5 - y : 1.0; }, [&](double, double) { jd = 1; }, true});
  ev.push_back({[&](double, double v) { return v; }, [&](double, double) {}, true});
  double t = p.X(), y = p.Y1(), v = p.Y2();
  std::function<void(double, double, double)> obs;
  if (p.on_step)
    obs = [&](double tt, double yy, double vv) {
      double pb, pc, pd, a = accel(p, yy, jb, jc, jd, dir, &pb, &pc, &pd);
      p.on_step(StepSample{tt, yy, vv, a, pb, pc, pd, 1, p.cycle()});
    };
  {
    double err;
    auto s1 = step(t, y, v, 1e-7, &err);
    if (!(s1.v > 0)) throw ModelError("model: adaptive: the piston does not move outward at the start of the power stroke");
    t = s1.t; y = s1.y; v = s1.v;
  }
  integrate_stroke(step, rhs, t, y, v, ev, 4, accepted_, rejected_, obs);
  p.X() = t;
  p.Y1() = y;
  p.Y2() = 0.0;
  accel(p, y, jb, jc, jd, dir, &p.PB(), &p.PC(), &p.PD());
  p.JB = jb; p.JC = jc; p.JD = jd;
}

}  // namespace sds::model
