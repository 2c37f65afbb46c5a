// cmd_timing_probe.cpp — `sds920 timing-probe [--iterations N]`: µs of 920 time per FORTRAN
// statement with our compiler and run-time and with the original 1965 Digitek system on
// the same emulated 920 (listings/timing_probe.h); why a cycle takes longer than the memo's.
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "listings/timing_probe.h"

namespace sds::app {

void add_timing_probe_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("timing-probe",
                                 "Time FORTRAN statements on the emulated 920: our run-time "
                                 "against the 1965 Digitek compiler, library and run-time");
  static listings::ProbeOptions o;
  cmd->add_option("--iterations", o.iterations, "passes of each statement's DO loop")
      ->check(CLI::Range(1, 8000));
  cmd->add_option("--statements", o.statements,
                  "the statements to time (default: arithmetic and functions)");
  cmd->add_option("--shared", o.shared, "the folder holding sds-software/decks/fortran (default: sds920 --shared)");
  cmd->add_option("--root", o.root, "the folder holding fortran/runtime/ (default: the data root)");
  cmd->callback([] {
    if (o.root.empty()) o.root = data_root();
    if (o.shared.empty())
      o.shared = shared_root("timing-probe", "sds-software/decks/fortran",
                             "the original 1965 Digitek FORTRAN II compiler, loader, library and run-time decks");
    const listings::ProbeResult r = listings::run_timing_probe(o);
    if (!r.ok) {
      std::cerr << "sds920 timing-probe: " << r.error << '\n';
      exit_status() = 1;
      return;
    }
    std::cout << listings::format_probe(r);
  });
}

}  // namespace sds::app
