// appendix_f.cpp — the double-acting piston test case run through INTRKPMC (appendix_f.h).
//
// Example: run_appendix_f(AppendixF{}, 2.5e-5, 5).cycles[4].vertex_error is ~1e-6 in.
//
// Known inaccuracies: see appendix_f.h.
#include "model/appendix_f.h"

#include <cmath>

#include "model/intrkpmc.h"
#include "model/number.h"

namespace sds::model {

double AppendixF::c() const { return g * A * P0 * std::pow(y0(), gamma) / W; }
double AppendixF::y_idp() const { return y0() * std::pow(P0 / Pdmax, 1.0 / gamma); }
double AppendixF::v0() const {
  // (F3) with the restoring sign: ẏ0² = 2c/(γ−1)·[y_IDP^(1−γ) + (CL−y_IDP)^(1−γ) − y0^(1−γ) − (CL−y0)^(1−γ)]
  double yi = y_idp(), e = 1 - gamma;
  double v2 = 2 * c() / (gamma - 1) * (std::pow(yi, e) + std::pow(CL - yi, e) - std::pow(y0(), e) - std::pow(CL - y0(), e));
  if (!(v2 > 0)) throw ModelError("appendix F: (F3) gives no real initial speed for these parameters");
  return -std::sqrt(v2);
}
double AppendixF::accel(double y) const { return c() * (std::pow(y, -gamma) - std::pow(CL - y, -gamma)); }

AppendixFRun run_appendix_f(const AppendixF& f, double h1, int cycles, bool halve) {
  if (!(h1 > 0) || cycles < 1) throw ModelError("appendix F: the step must be > 0 and cycles >= 1");
  Intrkpmc<double> k;
  int M = 1;
  double X = 0, Y1 = f.y0(), Y2 = f.v0(), Z1 = 0, Z2 = 0, H = h1;
  auto acc = [&] {
    if (!(Y1 > 0 && Y1 < f.CL)) throw ModelError("appendix F: the piston left the cylinder (y = " + std::to_string(Y1) + ")");
    return f.accel(Y1);
  };
  AppendixFRun run{h1, halve, 0, {}};
  const double yi = f.y_idp();
  double prev2 = Y1, prev1 = Y1;
  bool inward = true, high = false, want_centre = false;
  double last_centre = 0;
  long guard = 0;
  while (static_cast<int>(run.cycles.size()) < cycles) {
    if (++guard > 50'000'000) throw ModelError("appendix F: no dead point found");
    if (halve) {  // the program's VS rule: half step while the pressure is >= 600 psi
      double p = f.P0 * std::pow(f.y0() / std::min(Y1, f.CL - Y1), f.gamma);
      bool now = p >= 600;
      if (now != high) {
        high = now;
        H = now ? h1 * .5 : h1;
        M = 1;
      }
    }
    double y_before = Y1;
    k.step(M, X, Y1, Y2, Z1, Z2, H, acc);
    ++run.steps;
    if (want_centre && (y_before - f.y0()) * (Y1 - f.y0()) <= 0) {
      last_centre = std::fabs(Y2);
      want_centre = false;
      if (!run.cycles.empty()) run.cycles.back().centre_speed = last_centre;
    }
    bool dead = inward ? Y2 > 0 : Y2 < 0;
    if (dead) {
      if (inward) {
        // Parabola through the last three positions (equal steps): its vertex.
        double a = prev1, b = Y1, c0 = prev2;  // y(n-2)=c0, y(n-1)=a, y(n)=b
        double den = c0 - 2 * a + b;
        double vertex = den != 0 ? a - (b - c0) * (b - c0) / (8 * den) : a;
        AppendixFCycle cy{};
        cy.cycle = static_cast<int>(run.cycles.size()) + 1;
        cy.typed_idp = Y1;
        cy.vertex_idp = vertex;
        cy.typed_error = Y1 - yi;
        cy.vertex_error = vertex - yi;
        cy.pmax = f.P0 * std::pow(f.y0() / Y1, f.gamma);
        run.cycles.push_back(cy);
        want_centre = true;
      }
      inward = !inward;
      M = 1;  // the program restarts INTRKPMC at each dead point (129, 180)
    }
    prev2 = prev1;
    prev1 = Y1;
  }
  return run;
}

}  // namespace sds::model
