// adaptive.h — an independent integrator for the same physics as the memo's program:
// Dormand–Prince 5(4) with adaptive steps and event location for every breakpoint of the
// pressure curves (PB=PBREF, PC=PCINT, Y=YEXH, Y=Y00, PC=PINL, end of blow-down) and for
// both dead points (ẏ=0). It replaces INTRKPMC and the step-by-step code selection of the
// main program; the dead-point calculations (IDP 173..190, ODP 229..233) are the same code
// (Program<double>::inner_dead_point / outer_dead_point).
//
// Example:
//   Program<double> p(appendix_e_deck()); p.initialize(); p.start_at_odp();
//   AdaptiveIntegrator a(1e-11);
//   a.compression_stroke(p); p.inner_dead_point(); a.power_stroke(p); p.outer_dead_point();
//   // p.last_cycle() now holds the cycle's IDP/ODP, integrated to ~1e-10 in.
//
// Physics differences from the program, on purpose: the pressures are those at the
// current position (the program's lag one step, gasifier-notes A1, is a property of its
// method, and it is part of the error this integrator measures); friction opposes the
// stroke's direction of motion from its first instant (the program subtracts it at
// Y(2)=0, A2); the dead point is the exact zero of ẏ, not the first step past it.
//
// Known inaccuracies: events are located to ~1e-13 of the step by bisection on re-taken
// DP steps; a code change that the program would make between steps (a pressure
// touching a breakpoint without crossing it) is not seen.
#pragma once

#include "model/program.h"

namespace sds::model {

class AdaptiveIntegrator {
 public:
  explicit AdaptiveIntegrator(double rtol = 1e-11) : rtol_(rtol) {}

  // From the state after 129 (compression curves set) to the IDP: leaves X, Y(1),
  // Y(2)=0 and PB, PC, PD at the IDP; sets sense light 4 and YCINT at compressor intake.
  void compression_stroke(Program<double>& p);
  // From the state after 190 to the ODP.
  void power_stroke(Program<double>& p);

  long accepted_steps() const { return accepted_; }
  long rejected_steps() const { return rejected_; }

  // Acceleration (eq. 4.6) and pressures at position y with codes jb, jc, jd, without the
  // one-step lag; dir is the stroke's direction (-1 compression, +1 power).
  static double accel(const Program<double>& p, double y, int jb, int jc, int jd, double dir, double* pb = nullptr,
                      double* pc = nullptr, double* pd = nullptr);

 private:
  struct State {
    double t, y, v;
  };
  template <class Rhs>
  State dp_step(const State& s, double h, Rhs&& rhs, double* err) const;

  double rtol_;
  long accepted_ = 0, rejected_ = 0;
};

}  // namespace sds::model
