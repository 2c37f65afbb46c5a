// cmd_go.cpp — `sds920 go PROG.f [more .f or .s] ...`: compile, link with the run-time,
// run (toolchain/go.h). PRINT goes to the printer file, stdout when none is named.
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "toolchain/go.h"

namespace sds::app {

void add_go_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("go", "Compile FORTRAN II (and SYMBOL) sources, link with the run-time, run");
  static toolchain::GoOptions o;
  static std::vector<std::string> files;
  static std::string map;
  cmd->add_option("sources", files, ".f and .s files, main program first")->required()->check(CLI::ExistingFile);
  cmd->add_option("--cards", o.cards, "card deck for READ (CBN or text)");
  cmd->add_option("--printer", o.printer, "line-printer file for PRINT (default: stdout)");
  cmd->add_option("--typewriter", o.typewriter, "file for the typewriter's output (default: stdout)");
  cmd->add_option("--operator", o.procedure, "operator procedure (docs/OPERATOR.md)");
  cmd->add_option("--tape-in", o.tape_in, "paper tape for ACCEPT TAPE");
  cmd->add_option("--tape-out", o.tape_out, "paper tape for PUNCH TAPE");
  cmd->add_option("--punch", o.punch, "card-punch file for PUNCH (CBN)");
  cmd->add_option("--map", map, "write the memory map here");
  cmd->add_option("--cpu", o.model, "920 or 930")->check(CLI::IsMember({"920", "930"}));
  cmd->add_option("--runtime", o.runtime_dir, "the run-time's folder (default: fortran/runtime of the data root)");
  cmd->callback([] {
    if (o.runtime_dir.empty()) o.runtime_dir = data_root() / "fortran" / "runtime";
    for (auto& f : files) o.sources.push_back(f);
    toolchain::GoResult r = toolchain::go(o, std::cout, std::cerr);
    if (!map.empty()) std::ofstream(map) << r.map;
    if (!r.error.empty()) std::cerr << "sds920 go: " << r.error << '\n';
    exit_status() = r.status;
  });
}

}  // namespace sds::app
