// limit_cycle.cpp — Newton shooting on the ODP cycle map (limit_cycle.h).
//
// Example: find_limit_cycle(appendix_e_deck()).spectral_radius < 1 (the memo's case is
// stable).
//
// Known inaccuracies: see limit_cycle.h.
#include "model/limit_cycle.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "model/adaptive.h"

namespace sds::model {
namespace {

using S = OdpState;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Cubic Hermite interpolation on a step of length h: the value at θ ∈ [0, 1] from the end
// values f0, f1 and the end slopes d0, d1 (per unit time).
double hermite(double f0, double d0, double f1, double d1, double h, double th) {
  const double t2 = th * th, t3 = t2 * th;
  return (2 * t3 - 3 * t2 + 1) * f0 + (t3 - 2 * t2 + th) * h * d0 + (-2 * t3 + 3 * t2) * f1 + (t3 - t2) * h * d1;
}

struct StepEnd {
  double x, y, v, a;
};

// Puts the state s into p (a copy of a program just after an ODP) and runs 129.
void load_state(Program<double>& p, const VectorXd& s) {
  p.X() = 0;
  p.T_ = 0;
  p.Y1() = s[S::kY];
  p.Y2() = s.size() > S::kYdot ? s[S::kYdot] : 0.0;
  p.PB1 = p.PB() = s[S::kPB1];
  p.PC1 = p.PC() = s[S::kPC1];
  p.PDEL() = s[S::kPDEL];
  p.PD() = s[S::kPDEL];  // after the blow-down the diesel is at PDEL (JD = 1)
  p.XMOLD = s[S::kXMOLD];
  p.TOLD = s[S::kTOLD];
  p.PERIOD = s[S::kPERIOD];
  p.clear_records();
  p.begin_compression();
}

}  // namespace

CycleMap::CycleMap(const Program<double>& after_odp, Integrator integrator, Kind kind, double tolerance)
    : base_(after_odp), integrator_(integrator), kind_(kind), tolerance_(tolerance) {
  if (kind == Kind::kProgram && integrator == Integrator::kAdaptive)
    throw ModelError("model: limit cycle: the adaptive integrator's ODP is on the section already");
  base_.clear_records();
  base_.on_step = nullptr;
  base_.at_191 = nullptr;
  base_.tw.enabled = false;
}

void CycleMap::rebase(const Program<double>& after_odp) {
  base_ = after_odp;
  base_.clear_records();
}

VectorXd CycleMap::state_of(const Program<double>& p) const {
  VectorXd s(dimension());
  s[S::kY] = p.Y1();
  s[S::kPB1] = p.PB1;
  s[S::kPC1] = p.PC1;
  s[S::kPDEL] = p.PDEL();
  s[S::kXMOLD] = p.XMOLD;
  s[S::kTOLD] = p.TOLD;
  s[S::kPERIOD] = p.PERIOD;
  if (kind_ == Kind::kProgram) s[S::kYdot] = p.Y2();
  return s;
}

CycleMap::Result CycleMap::operator()(const VectorXd& s) const {
  ++evaluations_;
  Result r{VectorXd(dimension()), CycleRecord{}, base_};
  Program<double>& q = r.program;
  load_state(q, s);
  if (kind_ == Kind::kProgram) {  // the program's own cycle, as the transient runs it
    q.run_cycle();
    r.cycle = q.last_cycle();
    r.next = state_of(q);
    return r;
  }
  double y_odp, x_odp, pb, pc, pd;
  if (integrator_ == Integrator::kAdaptive) {
    AdaptiveIntegrator ad(tolerance_);
    ad.compression_stroke(q);
    q.inner_dead_point();
    ad.power_stroke(q);  // ends on the section: Y(2) = 0 at the located zero
    y_odp = q.Y1();
    x_odp = q.X();
    pb = q.PB();
    pc = q.PC();
  } else {
    q.run_compression_stroke();
    q.inner_dead_point();
    StepEnd a{q.X(), q.Y1(), q.Y2(), q.Z2()}, b = a;
    for (long n = 0;; ++n) {
      if (n >= q.max_steps_per_stroke) throw ModelError("model: limit cycle: the power stroke did not reach an ODP");
      a = b;
      const bool odp = q.power_step();
      b = StepEnd{q.X(), q.Y1(), q.Y2(), q.Z2()};  // Z(2): ÿ at the step's end
      if (odp) break;
    }
    // ẏ falls through zero inside the last step (a.v > 0 >= b.v): bisect the Hermite
    // cubic of ẏ, then take y there.
    const double h = b.x - a.x;
    double lo = 0, hi = 1;
    if (a.v > 0 && b.v < 0) {
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (lo + hi);
        (hermite(a.v, a.a, b.v, b.a, h, m) > 0 ? lo : hi) = m;
      }
    }
    y_odp = hermite(a.y, a.v, b.y, b.v, h, hi);
    x_odp = a.x + hi * h;
    // PB, PC on the curves of the last step, at the section's position (no lag: ẏ = 0)
    AdaptiveIntegrator::accel(q, y_odp, q.JB, q.JC, q.JD, 1.0, &pb, &pc, &pd);
  }
  CycleRecord c = q.current_cycle();
  c.x_odp = x_odp;
  c.y_odp = y_odp;
  c.ydot_odp = 0;
  c.pb_odp = pb;
  c.period = x_odp;
  c.rpm = 60.0 / x_odp;
  c.mm = static_cast<long>(c.rpm);
  r.cycle = c;
  r.next[S::kY] = y_odp;
  r.next[S::kPB1] = pb;
  r.next[S::kPC1] = pc;
  r.next[S::kPDEL] = q.PDEL();
  r.next[S::kXMOLD] = q.XMOLD;
  r.next[S::kTOLD] = q.TOLD;
  r.next[S::kPERIOD] = x_odp;
  // The discrete state the program carries into the next cycle (sense lights, H, codes).
  q.outer_dead_point();
  return r;
}

namespace {

struct Stage {
  int number;
  double fd;        // finite-difference step, a fraction of each state's scale
  bool central;     // central (2n cycles) or forward (n cycles) differences
  double tol;       // stop at max |F(s)-s|/scale <= tol
  int max_iterations;
  int picard_steps = 0;  // plain cycles allowed where Newton fails
};

struct StageEnd {
  VectorXd s;
  CycleMap::Result f;
  double residual;
  MatrixXd J;        // scaled: (dF/ds) with rows and columns divided/multiplied by scale
  bool j_fresh;      // J is a finite-difference Jacobian at s (not Broyden-updated)
  bool converged;
  std::string message;
};

// The finite-difference Jacobian of the map at x (F(x) = fx) in the scaled variables.
MatrixXd jacobian(const CycleMap& map, const VectorXd& x, const VectorXd& fx, const VectorXd& scale, const Stage& st) {
  const int n = map.dimension();
  MatrixXd J(n, n);
  for (int j = 0; j < n; ++j) {
    VectorXd xp = x;
    xp[j] += st.fd * scale[j];
    const VectorXd fp = map(xp).next;
    if (st.central) {
      VectorXd xm = x;
      xm[j] -= st.fd * scale[j];
      J.col(j) = (fp - map(xm).next).cwiseQuotient(scale) / (2 * st.fd);
    } else {
      J.col(j) = (fp - fx).cwiseQuotient(scale) / st.fd;
    }
  }
  return J;
}

// Newton with Broyden updates on G(s) = F(s) - s = 0 in the scaled variables z = s / scale.
// A step is accepted when it lowers |G|₂ (the max-norm, reported, can rise while the
// others fall); otherwise it is halved, up to five times.
StageEnd newton(CycleMap& map, VectorXd s, const VectorXd& scale, const Stage& st, std::vector<NewtonIterate>& history) {
  const int n = map.dimension();
  const MatrixXd I = MatrixXd::Identity(n, n);
  auto scaled_residual = [&](const VectorXd& x, const CycleMap::Result& fx) {
    return VectorXd((fx.next - x).cwiseQuotient(scale));
  };
  CycleMap::Result f = map(s);
  VectorXd r = scaled_residual(s, f);
  double res = r.cwiseAbs().maxCoeff();
  history.push_back({st.number, 0, res, 0, false});
  MatrixXd J;
  bool fresh = false, have_j = false;
  int picard = 0;
  for (int it = 1; it <= st.max_iterations; ++it) {
    if (res <= st.tol) return {s, f, res, J, fresh && have_j, true, "converged"};
    if (!have_j) {
      J = jacobian(map, s, f.next, scale, st);
      have_j = fresh = true;
    }
    const VectorXd dz = (J - I).partialPivLu().solve(-r);
    std::optional<CycleMap::Result> fn;
    VectorXd sn, rn;
    double lambda = 1;
    for (int k = 0; k < 6; ++k, lambda *= 0.5) {
      sn = s + lambda * dz.cwiseProduct(scale);
      // The program's ODP is the first step with Y(2) <= 0: a start with Y(2) > 0 is
      // not one of its states.
      if (map.kind() == CycleMap::Kind::kProgram && sn[S::kYdot] > 0) continue;
      try {
        fn = map(sn);
      } catch (const ModelError&) {
        fn.reset();  // a step so long that the program fails (e.g. the piston hits an end)
        continue;
      }
      rn = scaled_residual(sn, *fn);
      if (rn.norm() < r.norm()) break;
      fn.reset();
    }
    if (!fn && fresh && picard < st.picard_steps) {
      // Newton cannot lower the residual here, but one cycle of the map (what the
      // transient does) always moves towards an attracting fixed point; then a fresh J.
      ++picard;
      sn = f.next;
      try {
        fn = map(sn);
      } catch (const ModelError&) {
        fn.reset();
      }
      if (fn) {
        history.push_back({st.number, it, scaled_residual(sn, *fn).cwiseAbs().maxCoeff(), 0, false});
        s = sn;
        f = std::move(*fn);
        r = scaled_residual(s, f);
        res = r.cwiseAbs().maxCoeff();
        map.rebase(f.program);
        have_j = false;
        continue;
      }
    }
    if (!fn) {
      if (fresh) return {s, f, res, J, true, false, "no Newton step lowers the residual"};
      have_j = false;  // the Broyden update has gone stale: a fresh Jacobian, same point
      --it;
      continue;
    }
    // Broyden's update with the step actually taken: J += (ΔF - J Δz) Δzᵀ / (Δzᵀ Δz).
    const VectorXd step = lambda * dz;
    const VectorXd dF = (fn->next - f.next).cwiseQuotient(scale);
    J += (dF - J * step) * step.transpose() / step.squaredNorm();
    history.push_back({st.number, it, rn.cwiseAbs().maxCoeff(), lambda, fresh});
    fresh = false;
    s = sn;
    f = std::move(*fn);
    r = rn;
    res = r.cwiseAbs().maxCoeff();
    map.rebase(f.program);
  }
  if (res <= st.tol) return {s, f, res, J, false, true, "converged"};
  return {s, f, res, J, false, false, "the iteration limit was reached"};
}

}  // namespace

LimitCycle find_limit_cycle(const Deck& deck, const LimitCycleOptions& o) {
  const bool pmc = o.integrator == Integrator::kPmc;
  LimitCycle lc;
  // Warm-up: the memo's ODP start, so that the discrete state is that of a running engine
  // (cycle 1 has no compressor intake and injects at .327 in; the first cycles build up
  // PDEL) and Newton starts in the limit cycle's regime.
  Program<double> p(deck);
  p.initialize();
  p.start_at_odp();
  AdaptiveIntegrator warm(o.tolerance);
  const int warmup = std::max(1, o.warmup_cycles);
  for (int k = 0; k < warmup; ++k) {
    if (pmc) {
      p.run_cycle();
    } else {
      warm.compression_stroke(p);
      p.inner_dead_point();
      warm.power_stroke(p);
      p.outer_dead_point();
    }
  }
  lc.warmup = warmup;
  long evaluations = 0;
  // Stage 1: the section map (forward differences: the Jacobian only steers Newton).
  CycleMap section(p, o.integrator, CycleMap::Kind::kSection, o.tolerance);
  VectorXd scale = section.state_of(p).cwiseAbs().cwiseMax(1e-12);
  StageEnd end = newton(section, section.state_of(p), scale,
                        pmc ? Stage{1, 1e-2, false, o.program_map ? 1e-5 : 1e-7, o.max_iterations, 3}
                            : Stage{1, 1e-6, false, 1e-11, o.max_iterations, 3},
                        lc.history);
  evaluations += section.evaluations();
  // Where Newton stops on the section map: PMC's jumps leave a floor of ~1e-6..1e-5.
  const double section_floor = pmc ? 1e-5 : 1e-10;
  end.converged = end.converged || end.residual <= section_floor;
  lc.section_state = end.s;
  lc.section_cycle = end.f.cycle;
  lc.section_residual = end.residual;
  lc.section_converged = end.converged;
  CycleMap map = section;
  if (pmc && o.program_map && end.residual <= 1e-3) {
    // Stage 2: the program's own map, from its state at the step past the section's ODP:
    // first at once, then (where Newton cannot lower the residual) after `lock_cycles`
    // plain cycles each, which let the step grid's phase settle.
    const StageEnd section_end = end;
    const long before_more = section.evaluations();
    Program<double> q = end.f.program;
    VectorXd scale8(S::kSize);
    scale8 << scale, 1.0;  // ẏ at the step past: 0 to about -2 in/s; 1 in/s as its scale
    for (int attempt = 0; attempt <= o.lock_attempts; ++attempt) {
      if (attempt > 0) {
        for (int k = 0; k < o.lock_cycles; ++k) q.run_cycle();
        evaluations += o.lock_cycles;
        lc.history.push_back({2, -o.lock_cycles, 0, 0, false});
      }
      CycleMap m(q, o.integrator, CycleMap::Kind::kProgram, o.tolerance);
      StageEnd e = newton(m, m.state_of(q), scale8, Stage{2, 1e-7, false, 1e-11, o.max_iterations, 0}, lc.history);
      evaluations += m.evaluations();
      if (e.converged) {
        end = std::move(e);
        map = m;
        scale = scale8;
        break;
      }
      q = e.f.program;
    }
    lc.program_found = map.kind() == CycleMap::Kind::kProgram;
    if (!lc.program_found) {  // then the section map's fixed point is the result: finish it
      StageEnd more = newton(section, lc.section_state, scale, Stage{1, 1e-2, false, 1e-7, o.max_iterations, 3}, lc.history);
      evaluations += section.evaluations() - before_more;
      end = more.residual < section_end.residual ? std::move(more) : section_end;
      end.converged = end.converged || end.residual <= section_floor;
      lc.section_state = end.s;
      lc.section_cycle = end.f.cycle;
      lc.section_residual = end.residual;
      lc.section_converged = end.converged;
    }
  }
  // A fresh Jacobian at the fixed point: the Floquet multipliers. On PMC's section map
  // central differences of 1e-2 (the slopes across its jumps); on the program's map
  // forward differences of 1e-7 (inside one piece); adaptive: central, 1e-6.
  {
    const Stage js = map.kind() == CycleMap::Kind::kProgram ? Stage{3, 1e-7, false, 0, 0, 0}
                     : pmc                                   ? Stage{3, 1e-2, true, 0, 0, 0}
                                                             : Stage{3, 1e-6, true, 0, 0, 0};
    const long before = map.evaluations();
    end.J = jacobian(map, end.s, end.f.next, scale, js);
    evaluations += map.evaluations() - before;
  }
  lc.jacobian = scale.asDiagonal() * end.J * scale.cwiseInverse().asDiagonal();  // unscaled
  Eigen::EigenSolver<MatrixXd> es(end.J, false);  // the scaled J is similar: same eigenvalues
  for (int i = 0; i < es.eigenvalues().size(); ++i) lc.multipliers.push_back(es.eigenvalues()[i]);
  std::sort(lc.multipliers.begin(), lc.multipliers.end(),
            [](const std::complex<double>& a, const std::complex<double>& b) { return std::abs(a) > std::abs(b); });
  lc.spectral_radius = lc.multipliers.empty() ? 0 : std::abs(lc.multipliers.front());
  lc.converged = end.converged;
  if (lc.converged && pmc && !lc.program_found)
    lc.message = o.program_map ? "section map's fixed point; none of the program's own map near it"
                               : "section map's fixed point";
  else
    lc.message = lc.converged ? "converged" : end.message;
  lc.map = map.kind();
  lc.state = end.s;
  lc.scale = scale;
  lc.cycle = end.f.cycle;
  lc.residual = end.residual;
  lc.evaluations = evaluations + warmup;
  return lc;
}

}  // namespace sds::model
