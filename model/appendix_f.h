// appendix_f.h — the memo's Appendix F test case: a double-acting piston between two
// gas springs, ÿ = c·[1/y^γ − 1/(CL−y)^γ], c = g·A·P0·y0^γ/W, y0 = CL/2, whose inner
// dead point is known in closed form: y_IDP = y0·(P0/Pdmax)^(1/γ)  (F2), reached from
// y0 with the initial speed of (F3).
//
// Example:
//   AppendixF f;                          // CL = 6.54 in, P0 = 60 psi, Pdmax = 1500 psi
//   auto r = run_appendix_f(f, 5e-5, 10);  // INTRKPMC, H = 5e-5 s, 10 cycles
//   r.cycles[0].typed_error               // Y(1) at the first step past the IDP − y_IDP
//
// The memo prints (F1) with (P2 − P1), which pushes the piston away from the centre and
// makes (F3) negative (gasifier-notes A16); the restoring sign is used in both. The
// parameters are ours, in the gasifier's ranges (stroke, diesel area, piston weight,
// pressures 60–1500 psi, γ = 1.33).
//
// Known inaccuracies: the memo's "sequence of step changes" is not listed; here the
// program's own rule is offered (halve H while the pressure is ≥ 600 psi, restart at
// each change and at each dead point).
#pragma once

#include <vector>

namespace sds::model {

struct AppendixF {
  double CL = 6.54;      // in: cylinder length between the heads
  double P0 = 60.0;      // psi at the centre
  double Pdmax = 1500.0; // psi at the IDP
  double gamma = 1.33;
  double A = 9.621;      // in² (the diesel piston's)
  double W = 23.57;      // lb
  double g = 386.4;      // in/s²
  double y0() const { return CL / 2; }
  double c() const;
  double y_idp() const;     // (F2)
  double v0() const;        // (F3), negative: towards y = 0
  double accel(double y) const;
};

struct AppendixFCycle {
  int cycle;
  double typed_idp;        // Y(1) at the first step with Y(2) > 0 (what the program takes)
  double vertex_idp;       // parabola through the last three steps: the integrator's own minimum
  double typed_error;      // typed_idp − y_IDP
  double vertex_error;     // vertex_idp − y_IDP
  double pmax;             // P1 at the typed IDP (should be Pdmax)
  double centre_speed;     // |ẏ| at the next crossing of y0 (should be |v0|)
};

struct AppendixFRun {
  double h;
  bool halving;
  long steps;
  std::vector<AppendixFCycle> cycles;
};

AppendixFRun run_appendix_f(const AppendixF& f, double h, int cycles, bool halve_above_600 = false);

}  // namespace sds::model
