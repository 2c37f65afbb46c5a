// reproduce.h — the 1965 run, end to end: the memo's program compiled, assembled and
// linked with our toolchain, run on the emulated 920 by the memo's operator.
//
//   ReproduceOptions o;  o.mode = "idp";  o.out = "out";
//   ReproduceResult r = reproduce(o);
//   r.transcript contains "  725.16990", "2/  150.0000 ...", both "P/" lines,
//   "COMP OUTL    2.1188   97.9233   24.3533  150.0000" and " 1666 RPM";
//   out/ holds map.txt, typewriter.txt, timing.json, plotter.png, oscilloscope.png (and
//   comparison.csv for odp; profile.txt with o.profile; figures/ with o.figures).
//
// `idp` is the inner-dead-point start of memo Appendix E, keystroke for keystroke: the
// operator (emulator/operator.h) plays listings/procedures/idp-start.op (the steps of
// idp-start.txt). `odp` is the outer-dead-point start of memo §5.1, odp-start.op, run
// for a number of engine cycles (the procedure marks each RPM line) and compared cycle
// by cycle with the native model (model/). The CLI (`sds920 reproduce`) and the tests
// call this one function.
//
// The procedures answer a run-time error halt (ERR ...) with RUN, as the memo's operator
// would have; `error_halts` counts them (none in either procedure). With
// `interactive` the user is the operator: the same program, decks and switches (S SW 4
// SET for the card read-in), the typewriter and the switches on the terminal.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace sds::listings {

struct ReproduceOptions {
  std::string mode = "idp";             // "idp" or "odp"
  int cycles = 40;                      // odp: engine cycles to run
  std::filesystem::path out;            // where to write the results (none if empty)
  std::filesystem::path root;           // the source tree (listings/, fortran/runtime/)
  std::filesystem::path deck;           // the parameter cards read at 105 (9 cards, as
                                        // listings/data/appendix-e.dat, which is the default)
  std::ostream* progress = nullptr;     // a line per engine cycle / typeout
  std::ostream* typewriter = nullptr;   // the typewriter's paper as it is typed
  bool profile = false;                 // charge the 920's time to what it was spent on
                                        // (profile.txt; the run takes the CPU's debug loop)
  // The operator is the user at this terminal instead of the memo's procedure
  // (emulator/operator.h interactive mode: ^B n switch n, ^R RUN, ^E HALT, ^Q quit);
  // `real_time` keeps the emulated clock in step with the wall clock.
  bool interactive = false, real_time = true;
  // The run's limits (Machine::Limits; 0 = none). max_seconds < 0: 600 s of 920 time
  // per engine cycle asked for and 600 more (odp; the memo's cycle is about 150 s), an
  // hour (idp). Not applied with `interactive`: the user is the operator.
  double max_seconds = -1;
  std::uint64_t max_instructions = 0;
  bool figures = false;                 // also the memo's Figures E1-E12 (listings/figures.h)
                                        // into out/figures, each from its own run (~20 s)
};

struct CycleTime {
  int cycle;
  double emulated_s;  // 920 time at the cycle's RPM typeout
  double host_s;
  int rpm;            // as typed
  double y_odp, pb_odp;
};

struct TimeShare {
  std::string what;
  double seconds;  // of 920 time
};

struct ReproduceResult {
  bool ok = false;
  std::string message;     // why not, when !ok
  std::string map;         // the loader's memory map
  std::string transcript;  // everything the typewriter typed
  double emulated_s = 0, host_s = 0;
  int error_halts = 0;
  std::uint64_t instructions = 0;  // executed by the 920
  std::vector<CycleTime> cycles;
  std::string profile;             // the breakdown of the 920's time (with options.profile)
  std::vector<TimeShare> time_by_what_ran;  // its "by what ran" rows; they add up to profiled_s
  double profiled_s = 0;           // 920 time profiled (odp: from the first RPM typeout on)
  // A breakpoint typeout (S SW 3, the memo's T2 lines COMP INL, EX CL, PB=PBREF,Y, 3/,
  // COMP OUTL, EX OP; memo §5.1 "3 to 4 seconds"): its characters, the blank line its
  // FORMAT starts with and the carriage return, at the typewriter's rate; 0 if none typed.
  double breakpoint_typeout_s = 0;
  std::vector<std::filesystem::path> figures;  // the pictures written (with options.figures)
};

// Compiles listings/*.f, assembles listings/*.s and fortran/runtime/*.s, links for an
// 8K 920 (COMMON at 17560). Throws std::runtime_error with the diagnostics on failure.
ReproduceResult reproduce(const ReproduceOptions& o);

}  // namespace sds::listings
