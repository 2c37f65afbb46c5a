// analysis.h — per-cycle output and the memo method's error per cycle.
//
// Example:
//   write_cycles_csv(std::cout, run_odp_start<double>(deck, {.cycles = 3}).cycles);
//   // cycle,y_idp,y_odp,rpm,pdel,tdel,tnew,ghp,sfc,pb_odp,...  (doubles in round-trip
//   // precision, csv.h; the columns' units are in docs/MODEL.md)
//   auto e = pmc_error_per_cycle(deck, 400);   // e[k].d_y_odp: PMC minus DP45, one cycle
//
// The error per cycle is local: at the start of every cycle the PMC program's whole
// state (COMMON, sense lights, INTRKPMC's statics) is copied, the copy is carried
// through that one cycle by the adaptive integrator, and its IDP/ODP are compared with
// what the PMC program computes for the same cycle. The accumulated difference of two
// long runs would mix in the different limit cycles the two reach.
//
// Known inaccuracies: the PMC dead point is the first step past ẏ = 0 (as the program
// types it); the adaptive one is located exactly, so part of the difference is that
// detection offset (about ½·ÿ·h² in position).
#pragma once

#include <ostream>
#include <vector>

#include "model/deck.h"
#include "model/program.h"

namespace sds::model {

void write_cycles_csv(std::ostream& out, const std::vector<CycleRecord>& cycles);

struct CycleError {
  int cycle = 0;
  double y_idp = 0, y_odp = 0, rpm = 0;          // the PMC program's values
  double d_y_idp = 0, d_y_odp = 0, d_time = 0, d_pdel = 0, d_pb_odp = 0;  // PMC − adaptive
};

std::vector<CycleError> pmc_error_per_cycle(const Deck& deck, int cycles, double rtol = 1e-11);

// The same ODP start in the SDS 39-bit arithmetic (Real39) and in double, cycle by
// cycle: the fields d_* are Real39 − double (accumulated, not local).
std::vector<CycleError> float39_difference_per_cycle(const Deck& deck, int cycles);
void write_errors_csv(std::ostream& out, const std::vector<CycleError>& e);

}  // namespace sds::model
