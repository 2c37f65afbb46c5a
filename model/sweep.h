// sweep.h — the limit cycle (or an N-cycle start) over a grid of parameters, on all cores.
//
// Example:
//   SweepOptions o;
//   o.params = {parse_sweep_param("F1=60:80:5"), parse_sweep_param("PBREF=50:70:3")};
//   SweepResult r = run_sweep(appendix_e_deck(), o);      // 15 limit cycles
//   write_sweep_csv(std::cout, r);                        // F1,PBREF,W,H,integrator,...,rpm,...
//   write_sweep_plots("plots", r);                        // sweep-rpm.png/.svg, ... (sweep_plots.cpp)
//
// A parameter is named as in the memo (C(L)'s EQUIVALENCE names, or the card's AB..XK5):
// F1 fuel setting, PBREF bounce reference pressure, W piston weight, H integration step,
// and the rest of statement 105's deck (sweep_parameter_names()). "NAME=FROM:TO:STEPS" is
// STEPS values evenly from FROM to TO, both included (STEPS = 1 needs FROM = TO); the grid
// is every combination, the first parameter varying slowest.
//
// Why a std::thread pool: the points are independent and coarse (10-50 ms each) but
// unequal (Newton needs more iterations at some), so each worker takes the next point
// from one atomic counter until none is left; a result goes to its point's slot, so the
// CSV is the same whatever the number of threads. No library is needed for that
// (OpenMP or TBB would add a dependency and a runtime for twenty lines), and a point that
// fails (the piston hits an end at some weight) is caught in its worker and recorded as
// that point's status, never crossing threads.
//
// Known inaccuracies: a parameter that the program derives others from at 114..128 (e.g.
// YINIT) is applied to the deck before the start, as the operator would key it at
// PAUSE 1; nothing is re-derived between points.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "model/deck.h"
#include "model/limit_cycle.h"

namespace sds::model {

struct SweepParam {
  std::string name;  // canonical (upper case) name
  double from = 0, to = 0;
  int steps = 1;
  double value(int i) const { return steps == 1 ? from : from + (to - from) * i / (steps - 1); }
};

// "NAME=FROM:TO:STEPS"; throws ModelError saying what is wrong with it.
SweepParam parse_sweep_param(const std::string& spec);
// The names a sweep accepts, and the deck field each one sets (throws for an unknown one).
std::vector<std::string> sweep_parameter_names();
double& deck_parameter(Deck& d, const std::string& name);

struct SweepOptions {
  std::vector<SweepParam> params;
  LimitCycleOptions limit;   // the integrator, and how the limit cycle is found
  int cycles = 0;            // 0: the limit cycle; N > 0: the last cycle of an N-cycle ODP start
  int threads = 0;           // 0: std::thread::hardware_concurrency()
  // Called after each point (from the worker that finished it, one call at a time).
  std::function<void(size_t done, size_t total)> progress;
};

struct SweepPoint {
  std::vector<double> values;  // the parameters' values, in SweepOptions::params order
  Deck deck;                   // the deck of this point
  bool ok = false;             // the point ran (converged or not)
  std::string error;           // why not, when !ok
  LimitCycle limit;            // the limit cycle (cycles = 0)
  CycleRecord cycle;           // the reported cycle (the limit cycle's, or the start's last)
  double change = 0;           // N-cycle start: max relative change of the state in its last cycle
  double seconds = 0;          // host time of this point
};

struct SweepResult {
  std::vector<SweepParam> params;
  std::vector<SweepPoint> points;
  Integrator integrator = Integrator::kPmc;
  int cycles = 0;
  int threads = 1;
  double wall_seconds = 0;
};

// Checks the grid (at least one parameter, no name twice, at most 100000 points, every
// value inside its parameter's domain) and throws ModelError if it is bad; then runs it.
SweepResult run_sweep(const Deck& base, const SweepOptions& o);

// One limit cycle or start at `deck`, as a sweep point (the single-point case of the
// sweep, shared with `sds920 model limit`).
SweepPoint run_point(const Deck& deck, const SweepOptions& o);

// CSV: a header row, then a row per point; doubles in round-trip precision (csv.h);
// docs/MODEL.md gives every column and its unit.
void write_sweep_csv(std::ostream& out, const SweepResult& r);

// Cairo plots, PNG and SVG (sweep_plots.cpp): RPM, GHP, PDEL, SFC, TDEL and the ODP
// stroke against the first parameter, one curve per combination of the others; returns
// the files written.
std::vector<std::string> write_sweep_plots(const std::string& dir, const SweepResult& r);

}  // namespace sds::model
