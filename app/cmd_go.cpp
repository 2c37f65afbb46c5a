// cmd_go.cpp — `sds920 go PROG.f [more .f or .s] ...`: compile, link with the run-time,
// run (toolchain/go.h). The typewriter and PRINT's printer go to stdout, in the order
// printed, unless files are named for them; the 920 time used is reported at the end,
// and with --time-statement N that of statement N.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "app/run_limits.h"
#include "toolchain/files.h"
#include "toolchain/go.h"

namespace sds::app {

void add_go_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("go", "Compile FORTRAN II (and SYMBOL) sources, link with the run-time, run");
  static toolchain::GoOptions o;
  static std::vector<std::string> files;
  static std::string map;
  cmd->add_option("sources", files, ".f and .s files, main program first")->required();
  cmd->add_option("--cards", o.cards, "card deck for READ (CBN or text)");
  cmd->add_option("--printer", o.printer, "line-printer file for PRINT (default: stdout, with the typewriter)");
  cmd->add_option("--typewriter", o.typewriter, "file for the typewriter's output (default: stdout)");
  cmd->add_option("--keyboard", o.keyboard,
                  "lines typed at the keyboard for ACCEPT, one each time the program waits for one (- = stdin)");
  cmd->add_option("--operator", o.procedure, "operator procedure (docs/OPERATOR.md)");
  cmd->add_option("--tape-in", o.tape_in, "paper tape for ACCEPT TAPE");
  cmd->add_option("--tape-out", o.tape_out, "paper tape for PUNCH TAPE");
  cmd->add_option("--punch", o.punch, "card-punch file for PUNCH (CBN)");
  cmd->add_option("--map", map, "write the memory map here");
  cmd->add_option("--cpu", o.model, "920 or 930")->check(CLI::IsMember({"920", "930"}));
  cmd->add_option("--runtime", o.runtime_dir, "the run-time's folder (default: fortran/runtime of the data root)");
  cmd->add_option("--time-statement", o.time_statement,
                  "report the 920 time of the statement labelled N, run-time calls included (per execution and in all)")
      ->check(CLI::Range(1, 99999));
  add_run_limits(cmd, o.max_seconds, o.max_instructions);
  cmd->callback([] {
    exit_status() = 1;
    for (const std::string& f : files) {
      std::error_code ec;
      if (!std::filesystem::is_regular_file(f, ec)) {
        std::cerr << "sds920 go: " << f << ": no such source file\n";
        return;
      }
      o.sources.push_back(f);
    }
    if (o.runtime_dir.empty()) o.runtime_dir = data_root() / "fortran" / "runtime";
    toolchain::GoResult r = toolchain::go(o, std::cout, std::cerr);
    std::cout.flush();
    if (!map.empty() && !r.map.empty())
      if (std::string e = toolchain::write_file(map, r.map); !e.empty()) {
        std::cerr << "sds920 go: " << e << '\n';
        r.status = 1;
      }
    if (!r.error.empty()) std::cerr << "sds920 go: " << r.error << '\n';
    else
      std::fprintf(stderr, "[go: %s; 920 time %.3f s, %llu instructions]\n", r.ended.c_str(), r.emulated_s,
                   static_cast<unsigned long long>(r.instructions));
    if (!r.timed_where.empty())
      std::fprintf(stderr, "[go: %s ran %llu times, %.1f us of 920 time each, %.1f us in all]\n", r.timed_where.c_str(),
                   static_cast<unsigned long long>(r.timed_count), r.timed_count ? r.timed_us / r.timed_count : 0.0,
                   r.timed_us);
    exit_status() = r.status;
  });
}

}  // namespace sds::app
