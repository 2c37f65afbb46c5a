// adaptive.cpp — Dormand–Prince 5(4) with event location on the gasifier's strokes (see
// adaptive.h for what it solves and how it differs from the memo's method).
//
// Example: AdaptiveIntegrator(1e-11).power_stroke(p) after p.power_stroke_init().
//
// Known inaccuracies: see adaptive.h.
#include "model/adaptive.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace sds::model {
namespace {

// Dormand & Prince (1980) RK5(4)7M tableau.
// (The nodes c2..c5 = 1/5, 3/10, 4/5, 8/9 are not needed: the ODE is autonomous.)
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;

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
  // y' = v, v' = a(y, v): stages k = (v, a).
  auto f = [&](double y, double v, double& dy, double& dv) {
    dy = v;
    dv = rhs(y, v);
  };
  double ky[8], kv[8];
  f(s.y, s.v, ky[1], kv[1]);
  f(s.y + h * a21 * ky[1], s.v + h * a21 * kv[1], ky[2], kv[2]);
  f(s.y + h * (a31 * ky[1] + a32 * ky[2]), s.v + h * (a31 * kv[1] + a32 * kv[2]), ky[3], kv[3]);
  f(s.y + h * (a41 * ky[1] + a42 * ky[2] + a43 * ky[3]), s.v + h * (a41 * kv[1] + a42 * kv[2] + a43 * kv[3]), ky[4],
    kv[4]);
  f(s.y + h * (a51 * ky[1] + a52 * ky[2] + a53 * ky[3] + a54 * ky[4]),
    s.v + h * (a51 * kv[1] + a52 * kv[2] + a53 * kv[3] + a54 * kv[4]), ky[5], kv[5]);
  f(s.y + h * (a61 * ky[1] + a62 * ky[2] + a63 * ky[3] + a64 * ky[4] + a65 * ky[5]),
    s.v + h * (a61 * kv[1] + a62 * kv[2] + a63 * kv[3] + a64 * kv[4] + a65 * kv[5]), ky[6], kv[6]);
  State n;
  n.t = s.t + h;
  n.y = s.y + h * (b1 * ky[1] + b3 * ky[3] + b4 * ky[4] + b5 * ky[5] + b6 * ky[6]);
  n.v = s.v + h * (b1 * kv[1] + b3 * kv[3] + b4 * kv[4] + b5 * kv[5] + b6 * kv[6]);
  if (err) {
    f(n.y, n.v, ky[7], kv[7]);
    double ey = h * (e1 * ky[1] + e3 * ky[3] + e4 * ky[4] + e5 * ky[5] + e6 * ky[6] + e7 * ky[7]);
    double ev = h * (e1 * kv[1] + e3 * kv[3] + e4 * kv[4] + e5 * kv[5] + e6 * kv[6] + e7 * kv[7]);
    double sy = rtol_ * (1.0 + std::max(std::fabs(s.y), std::fabs(n.y)));
    double sv = rtol_ * (100.0 + std::max(std::fabs(s.v), std::fabs(n.v)));
    *err = std::max(std::fabs(ey) / sy, std::fabs(ev) / sv);
  }
  return n;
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
