// run.h — the two starting procedures of the memo (§5.1 ODP start, §5.2 / Appendix E
// IDP start) as drivers of Program<T>, with the operator's switch settings and keyed
// alterations of C(L) made where the memo's procedure makes them.
//
// Example:
//   RunOptions o; o.cycles = 400;
//   RunResult r = run_odp_start<double>(read_deck_file("model/data/appendix-e.deck"), o);
//   r.cycles.back().rpm      // engine speed in the limit cycle
//   RunResult e = run_idp_start<double>(appendix_e_deck(), {.cycles = 1, .typeouts = true});
//   e.paper                  // "1/ ...", "  725.16990", "2/ ...", "P/ ...", "COMP OUTL ...", "ODP ...", " 1666 RPM"
//
// The IDP procedure (memo App. E): pass 1 enters PD=150 and Y(1)=3.27 at PAUSE 3 and types
// C(40)=D0 (one-trip DO, A9); RESTARTING; pass 2 enters PB=60, PC=14.12, PD=150,
// PDMAX=150, Y(1)=.30, types the 2/ line, then at PAUSE 4 enters D0=725.1699 and Y00=3.27,
// so the diesel pressure stays at 150 psi to the exhaust port; switch 4 is set for the
// first two steps (the two P/ lines), then switches 2 and 3 for COMP OUTL, ODP and RPM.
//
// Known inaccuracies: the operator's timing is idealised (each alteration happens at the
// first pause the procedure names, before any integration step of that stroke).
#pragma once

#include <ostream>
#include <type_traits>
#include <string>
#include <vector>

#include "model/adaptive.h"
#include "model/deck.h"
#include "model/program.h"

namespace sds::model {

enum class Integrator { kPmc, kAdaptive };

struct RunOptions {
  int cycles = 1;
  bool typeouts = false;             // collect the typewriter paper (switches 2 and 3 set)
  std::ostream* echo = nullptr;      // also print the paper as it is typed
  Integrator integrator = Integrator::kPmc;
  double tolerance = 1e-11;          // adaptive integrator's relative tolerance
  std::function<void(const StepSample&)> on_step;
};

struct RunResult {
  std::vector<CycleRecord> cycles;
  std::vector<std::string> paper;
  long steps = 0;  // integration steps (PMC) or accepted steps (adaptive)
};

namespace detail {

template <class T>
void key_alteration(Program<T>& p, int L, const std::string& keyed) {
  // 310: TYPE 600 (/$L,C(L)$/), ACCEPT 605 (I3,F12.6) — the operator keys "L,value,".
  p.tw.type({"L,C[L]"});
  p.tw.operator_keys(std::to_string(L) + "," + keyed + ",");
  p.C[static_cast<size_t>(L)] = NumberOps<T>::keyed(keyed);
}

template <class T>
void type_c_range(Program<T>& p, int L1, int L2) {
  // 340: TYPE 620, ACCEPT 625 (2I3), TYPE 630 ((6F11.5)); L2 blank = 0: one-trip DO (A9)
  p.tw.type({"L1,L2"});
  p.tw.operator_keys(std::to_string(L1) + "," + (L2 ? std::to_string(L2) : std::string()));
  int last = L2 < L1 ? L1 : L2;
  std::string line;
  int n = 0;
  for (int i = L1; i <= last; ++i) {
    line += Program<T>::f(p.C[static_cast<size_t>(i)], 11, 5);
    if (++n == 6) {
      p.tw.type({line}, false);
      line.clear();
      n = 0;
    }
  }
  if (n) p.tw.type({line}, false);
}

// Runs whole cycles until o.cycles are recorded; returns the adaptive integrator's
// accepted steps (0 for PMC, whose steps Program counts).
template <class T>
long run_strokes(Program<T>& p, const RunOptions& o, bool starts_in_power_stroke) {
  AdaptiveIntegrator* ad = nullptr;
  AdaptiveIntegrator adaptive(o.tolerance);
  if (o.integrator == Integrator::kAdaptive) {
    if constexpr (std::is_same_v<T, double>) ad = &adaptive;
    else throw ModelError("model: the adaptive integrator runs in double only");
  }
  bool first = true;
  while (static_cast<int>(p.records().size()) < o.cycles) {
    if (!(first && starts_in_power_stroke)) {
      if constexpr (std::is_same_v<T, double>) {
        if (ad) ad->compression_stroke(p);
        else p.run_compression_stroke();
      } else {
        p.run_compression_stroke();
      }
      p.inner_dead_point();
    }
    if constexpr (std::is_same_v<T, double>) {
      if (ad) ad->power_stroke(p);
      else p.run_power_stroke();
    } else {
      p.run_power_stroke();
    }
    p.outer_dead_point();
    first = false;
  }
  return ad ? ad->accepted_steps() : 0;
}

}  // namespace detail

// §5.1: start at the outer dead point (switch 4 reset at 126, so 128).
template <class T>
RunResult run_odp_start(const Deck& deck, const RunOptions& o) {
  Program<T> p(deck);
  p.tw.enabled = o.typeouts;
  p.tw.echo = o.echo;
  p.on_step = o.on_step;
  p.sw[3] = o.typeouts;
  if (o.typeouts) p.tw.type(format_deck_dump(deck));  // 103 (switch 3 set)
  p.sw[2] = o.typeouts;
  p.initialize();
  p.start_at_odp();
  long extra = detail::run_strokes(p, o, false);
  return RunResult{p.records(), p.tw.paper(), p.steps() + extra};
}

// §5.2 and Appendix E: start at the inner dead point, the memo's typed procedure.
template <class T>
RunResult run_idp_start(const Deck& deck, const RunOptions& o, Program<T>* out = nullptr) {
  Program<T> p(deck);
  p.tw.enabled = o.typeouts;
  p.tw.echo = o.echo;
  // 1. LOAD SIMULATION AND READ IN PARAMETERS: switch 4 set (cards), switch 3 set: 1/ dump
  p.sw[4] = true;
  p.sw[3] = true;
  p.tw.type(format_deck_dump(deck));
  // ---- pass 1: find D0 for PD = 150 held to Y = 3.27 ----
  p.initialize();  // 114..125; 126: PAUSE 15
  p.sw[4] = false;  // reset 4, set 1, clear the halt: 175, 178, PAUSE 3
  p.sw[1] = true;
  p.sw[2] = false;
  p.first_idp_init();
  detail::key_alteration(p, 3, "150.");
  detail::key_alteration(p, 8, "3.27");
  p.sw[1] = false;
  p.power_stroke_init();  // 180..190: D0 = PDM*(CYD+Y00)**G3
  // 191 with switch 1 set: PAUSE 4, 2S-3S-4S, PAUSE 8, 2S: type C(40)
  detail::type_c_range(p, 40, 0);
  // restart (2S-3R): 110 RESTARTING, PAUSE 7, 102 (switch 3 reset: no dump), 113, 114
  p.tw.type({"RESTARTING", ""});
  p.sw[3] = false;
  // ---- pass 2 ----
  p.initialize();
  p.first_idp_init();  // 126 PAUSE 15 → 175 → PAUSE 3
  detail::key_alteration(p, 1, "60.");
  detail::key_alteration(p, 2, "14.12");
  detail::key_alteration(p, 3, "150.");
  detail::key_alteration(p, 30, "150.");
  detail::key_alteration(p, 8, ".30");
  p.sw[1] = false;
  p.sw[2] = true;  // SET S SW 2 FOR IDP TYPEOUT
  p.new_cycle();
  p.cur_record_idp_from_state();
  p.power_stroke_init();  // types the 2/ line
  p.sw[2] = false;
  // SET S SW 1 DURING TYPEOUT TO ENTER D0, Y00: PAUSE 4 at 191 (switch 2 reset: 310)
  p.at_191 = [](Program<T>& q) {
    detail::key_alteration(q, 40, "725.1699");
    detail::key_alteration(q, 42, "3.27");
    q.sw[4] = true;  // NOW SET S SW 4 TO ENSURE THAT THE CORRECT VALUES ARE BEING USED
  };
  p.on_step = o.on_step;
  p.power_step();
  p.power_step();
  p.sw[4] = false;
  p.sw[2] = true;  // dead-point typeouts
  p.sw[3] = true;  // breakpoint typeouts
  bool odp = false;
  for (long n = 0; !odp; ++n) {
    if (n > p.max_steps_per_stroke) throw ModelError("model: IDP start: the power stroke did not reach an ODP");
    odp = p.power_step();
  }
  p.outer_dead_point();
  long extra = detail::run_strokes(p, o, false);
  RunResult r{p.records(), p.tw.paper(), p.steps() + extra};
  if (out) *out = p;
  return r;
}

}  // namespace sds::model
