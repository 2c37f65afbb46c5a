// limit_cycle.h — the engine's periodic orbit found directly: the fixed point of the cycle
// map (state at one outer dead point → state at the next) by Newton's method, instead of
// running the §5.1 start for hundreds of cycles.
//
// Example:
//   LimitCycle lc = find_limit_cycle(appendix_e_deck());     // the memo's method (PMC)
//   lc.cycle.rpm, lc.cycle.pdel      // 1823.708, 41.55656: where the ODP start ends
//   lc.spectral_radius               // 0.9776 < 1: stable (the exhaust receiver's mode)
//   lc.evaluations                   // engine cycles run in all, warm-up included
//
// The state at the ODP (OdpState). On the Poincaré section ẏ = 0 the piston's state is
// its position; the program carries six more quantities from one cycle to the next:
//   PB1, PC1     bounce and compressor pressures at the ODP (129: B0 and C0 of the next
//                compression stroke; with the bounce cylinder's leakage, G5 < G4, PB1 is a
//                state of its own whenever PB does not fall to PBREF),
//   PDEL         the delivery pressure from the last IDP (the diesel pressure through the
//                exhaust and intake of the next compression stroke, and D0),
//   XMOLD, TOLD  mass and temperature of the gas in the exhaust receiver (§3.3.5),
//   PERIOD       the last cycle's period, used by the next IDP's receiver balance.
// Everything else the program holds at the ODP is recomputed before it is read (129's
// curve constants, the integrator's history: M = 1 restarts it) or is discrete (sense
// lights, H, the codes JB/JC/JD), taken from the last cycle evaluated. Time is not a state:
// X starts at 0, so the next ODP's X is the period.
//
// Two maps, because the memo's method is a discrete map with a phase of its own:
// * The section map (CycleMap::Kind::kSection, 7 states). The adaptive integrator stops
//   on ẏ = 0 exactly. INTRKPMC stops at the first step past ẏ = 0; the section point is
//   found inside that step by cubic Hermite interpolation of ẏ (slopes ÿ) and of y
//   (slopes ẏ), and PB, PC are evaluated there on the curves of the step.
// * The program's own map (Kind::kProgram, PMC only, 8 states): the ODP is the step past
//   ẏ = 0, as the program types it, and Y(2) there (between 0 and about -2 in/s) is the
//   eighth state: where the dead point fell between two steps, the phase of the step
//   grid, on which the next cycle depends (the period is a whole number of steps). This is
//   the map the §5.1 transient iterates.
//
// Both are only piecewise smooth. INTRKPMC detects every breakpoint (PB = PBREF,
// compressor inlet and outlet, exhaust ports, the 600-psi step halving, the IDP and its
// combustion) at a step and restarts there (M = 1), so a change of the start state that
// moves a breakpoint by one step makes the map jump: on the section map by up to 3e-4 of
// PERIOD (the combustion moving to the next half step at the IDP) and 2e-5 of y, about
// every 8e-4 of y (docs/MODEL.md has the scan); the delivery-pressure iteration
// (1891-1895, stopped at |P - PMEAN| <= 0.1 psi) jumps by ~0.006 psi when its count of
// iterations changes, in both integrators. Hence the finite-difference steps, as
// fractions of each state's scale: PMC's section map 1e-2 (a difference spans many
// pieces, so the jumps add at most ~3e-4/1e-2 to a slope; with 1e-3 they corrupt the
// Jacobian by ~0.3 and Newton stalls near 1e-2); the program's map 1e-7 (inside one
// piece, where the map is smooth down to its rounding, ~1e-13); adaptive 1e-6 (smooth to
// its 1e-11 tolerance; wider steps would straddle the PDEL iteration's jumps).
//
// The solve: a warm-up of the ODP start (its regime: cycle 1 is special), then
//   1. Newton on the section map: forward-difference Jacobian, Broyden's rank-one update
//      between fresh ones, a step halved while it does not lower |F(s) - s|, a plain
//      cycle (what the transient does) where Newton cannot; it ends at the map's noise
//      floor (typically 1e-8..1e-6 for PMC, 1e-12 adaptive). That is the result for the
//      adaptive integrator.
//   2. PMC: Newton on the program's own map from the program's state after that cycle,
//      again after 20 plain cycles if need be (they let the grid's phase settle). Its
//      fixed point, when there is one, is exact (1e-11) and is where the transient ends:
//      for the memo's deck 1823.708 RPM, PDEL 41.55656, which 12 different ODP starts
//      reach after ~1000 cycles; the section map's fixed point differs from it by ~2e-3
//      (the grid restarted on the section is another discretisation). Near the memo's
//      parameters the program's map may instead have several fixed points (~0.1 % apart)
//      or none: its transient then ends in a cycle of 2 to 10 engine cycles (e.g. W =
//      23.57, F1 = 60, PBREF = 70 alternates between 1904.76 and 1906.27 RPM). Then the
//      section map's fixed point, finished to its floor, is the result.
// The Floquet multipliers are the eigenvalues (Eigen::EigenSolver) of a fresh Jacobian at
// the reported fixed point; Eigen's LU with partial pivoting solves each Newton system.
//
// Known inaccuracies: the discrete state (which breakpoints a cycle passes, the step size
// at the ODP) is that of the warm-up's last cycle and then of each accepted iterate; a
// fixed point on the border of two regimes (e.g. PB just reaching PBREF) is found only to
// the jump there; where the program's map has several fixed points, the one found need
// not be the one a given transient reaches.
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <string>
#include <vector>

#include "model/deck.h"
#include "model/program.h"
#include "model/run.h"

namespace sds::model {

// The state at the ODP, in the memo's units; kYdot only in the program's map.
struct OdpState {
  enum Index { kY, kPB1, kPC1, kPDEL, kXMOLD, kTOLD, kPERIOD, kYdot, kSize };
  static constexpr int kSection = kYdot;  // the section map's dimension
  static constexpr const char* kNames[kSize] = {"y_odp", "pb1", "pc1", "pdel", "xmold", "told", "period", "ydot_odp"};
  static constexpr const char* kUnits[kSize] = {"in", "psi", "psi", "psi", "lb", "K", "s", "in/s"};
};

// One engine cycle as a map of the ODP state.
class CycleMap {
 public:
  enum class Kind { kSection, kProgram };
  // `after_odp`: a program just after an ODP (its parameters and discrete state).
  CycleMap(const Program<double>& after_odp, Integrator integrator, Kind kind, double tolerance = 1e-11);

  struct Result {
    Eigen::VectorXd next;     // the state at the next ODP
    CycleRecord cycle;        // that cycle's IDP values and ODP (period, rpm)
    Program<double> program;  // the program just after that ODP (its discrete state)
  };
  Result operator()(const Eigen::VectorXd& s) const;

  int dimension() const { return kind_ == Kind::kSection ? OdpState::kSection : OdpState::kSize; }
  Kind kind() const { return kind_; }
  // The state of a program just after outer_dead_point (e.g. of a transient).
  Eigen::VectorXd state_of(const Program<double>& after_odp) const;
  // Adopts the discrete state of `after_odp` for the following evaluations.
  void rebase(const Program<double>& after_odp);
  long evaluations() const { return evaluations_; }

 private:
  Program<double> base_;
  Integrator integrator_;
  Kind kind_;
  double tolerance_;
  mutable long evaluations_ = 0;
};

struct LimitCycleOptions {
  Integrator integrator = Integrator::kPmc;
  double tolerance = 1e-11;  // the adaptive integrator's relative tolerance
  int warmup_cycles = 5;     // cycles of the §5.1 ODP start run first (its regime)
  int max_iterations = 40;   // Newton iterations per stage
  bool program_map = true;   // PMC: also look for the program's own fixed point (stage 2)
  int lock_attempts = 2;     // PMC: retries of the program's map after plain cycles
  int lock_cycles = 20;      // PMC: plain cycles before each retry
};

struct NewtonIterate {
  int stage;        // 1: section map, 2: program's map (PMC)
  int iteration;
  double residual;  // max_i |F(s)_i - s_i| / scale_i
  double step;      // damping factor of the accepted step (1 = the full Newton step)
  bool fresh;       // the step used a fresh finite-difference Jacobian (else Broyden's)
};

// The reported fixed point is the program's own map's where stage 2 found one (PMC),
// else the section map's.
struct LimitCycle {
  bool converged = false;   // the reported fixed point reached its map's tolerance or floor
  std::string message;      // how it ended
  CycleMap::Kind map = CycleMap::Kind::kSection;  // the map of the reported fixed point
  Eigen::VectorXd state;    // the fixed point (OdpState order)
  Eigen::VectorXd scale;    // the states' scales (the warm-up's last ODP)
  CycleRecord cycle;        // the cycle from the fixed point (IDP values, ODP, period)
  // The section map's fixed point: stage 1's end (for PMC with a program fixed point found
  // it stopped at 1e-5, as a start for stage 2).
  Eigen::VectorXd section_state;
  CycleRecord section_cycle;
  double section_residual = 0;
  bool section_converged = false;
  bool program_found = false;  // PMC: the reported fixed point is the program's own map's
  double residual = 0;      // max_i |F(s)_i - s_i| / scale_i there
  Eigen::MatrixXd jacobian; // dF/ds at the fixed point (finite differences)
  std::vector<std::complex<double>> multipliers;  // its eigenvalues, largest modulus first
  double spectral_radius = 0;                     // max |multiplier|; < 1: stable
  int warmup = 0;           // cycles of the ODP start run first
  long evaluations = 0;     // engine cycles run in all (warm-up, Newton, Jacobians)
  std::vector<NewtonIterate> history;
};

// The solve described above. Throws ModelError when the deck's parameters make the
// program fail in the warm-up; returns converged = false when Newton cannot reach the
// tolerance or floor of its map.
LimitCycle find_limit_cycle(const Deck& deck, const LimitCycleOptions& o = {});

}  // namespace sds::model
