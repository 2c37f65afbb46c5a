// timing_probe.h — what one FORTRAN statement costs on the emulated 920, with our
// compiler and run-time and with the original 1965 Digitek system, side by side.
//
//   ProbeOptions o;  o.root = ".";  o.shared = "../shared";
//   ProbeResult r = run_timing_probe(o);        // `sds920 timing-probe`
//   r.rows[2].statement == "Z=X+Y";
//   r.rows[2].ours_us   ~ 928                   // our fp.s, 920 timing (8 µs cycle)
//   r.rows[2].digitek_us ~ 936                  // the 1963 run-time's FLA on the same CPU
//
// Why: the memo says "about 2.5 minutes" of 920 time per engine cycle; our reproduction
// took 6.3. The issue asks to find out why before tuning. Both systems run here on the
// same emulated CPU with the same cycle table (sds920-timing.md), so the ratio isolates
// the run-time's algorithms from the CPU's timing assumptions.
//
// How: one FORTRAN program, a DO loop of `iterations` passes per statement between
// PAUSEs, is compiled twice — by our compiler (fortran/) and, on the emulated 920, by
// the Digitek compiler deck (../shared/sds-software/decks/fortran/fort) — and loaded
// with its own run-time (fortran/runtime, or the Digitek loader, library and run-time
// frun.bo). The 920's clock is read at each PAUSE; a statement's cost is its loop's time
// less the empty loop's, divided by the passes.
//
// Known inaccuracies: frun.bo is the 1963 run-time re-keyed from the 4K technical manual
// (sds-software README §1.1), the library decks are of 1965-66: the memo's own run-time
// may differ in detail. Its PRINT path is broken (README §S3) but no output is needed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sds::listings {

struct ProbeOptions {
  std::filesystem::path root;    // the project (fortran/runtime)
  std::filesystem::path shared;  // ../shared (sds-software/decks/fortran)
  int iterations = 100;          // on the SDS 920 (Session: 8K, 8 µs cycle)
  // The statements timed, each inside its own loop (X=1.5, Y=2.3, J=3, K=5 beforehand; I is the DO
  // index).
  std::vector<std::string> statements = {
      "Z=X",       "Z=X+Y",     "Z=X-Y",    "Z=X*Y",     "Z=X/Y",  "Z=X**Y", "Z=EXP(X)",
      "Z=ALOG(X)", "Z=SQRT(X)", "Z=SIN(X)", "Z=ATAN(X)", "Z=X**2", "L=J*K"};
};

struct ProbeRow {
  std::string statement;
  double ours_us = 0;     // µs of 920 time per execution, our system
  double digitek_us = 0;  // the same with the 1965 Digitek system
};

struct ProbeResult {
  bool ok = false;
  std::string error;   // what failed, with the system and the stop
  std::string source;  // the probe program
  std::vector<ProbeRow> rows;
  double empty_loop_ours_us = 0, empty_loop_digitek_us = 0;  // per pass, subtracted
};

ProbeResult run_timing_probe(const ProbeOptions& o);

// The table as `sds920 timing-probe` prints it.
std::string format_probe(const ProbeResult& r);

}  // namespace sds::listings
