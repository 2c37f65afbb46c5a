// cmd_operate.cpp — `sds920 operate SETUP.sim --procedure RUN.op`: the 1965 operator.
//
//   sds920 operate setup.sim --procedure memo.op      # answers halts/PAUSEs from a file
//   sds920 operate setup.sim --interactive            # the typewriter on this terminal
//
// SETUP.sim is a console script (att, d, set ...) run first; the procedure's `start`
// line then starts the machine (docs/OPERATOR.md).
#include <iostream>

#include "app/commands.h"
#include "emulator/machine.h"
#include "emulator/operator.h"

namespace sds::app {

void add_operate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("operate", "Run a program with an operator procedure, or interactively");
  static std::string setup, procedure, model = "920", plot, scope, dac, transcript;
  static bool interactive = false, fast = false;
  cmd->add_option("setup", setup, "console script run first (attach decks, deposit, set switches)");
  cmd->add_option("--procedure,-p", procedure, "operator procedure file (docs/OPERATOR.md)");
  cmd->add_flag("--interactive,-i", interactive, "typewriter on this terminal; ^B n switch, ^R RUN, ^E HALT, ^Q quit");
  cmd->add_flag("--fast", fast, "interactive: do not slow emulated time to the wall clock");
  cmd->add_option("--cpu", model, "CPU model")->check(CLI::IsMember({"920", "930"}));
  cmd->add_option("--plot", plot, "plotter picture (.png, .svg, .pdf)");
  cmd->add_option("--scope", scope, "memory-oscilloscope picture (.png, .svg, .pdf)");
  cmd->add_option("--dac", dac, "D-A samples (CSV)");
  cmd->add_option("--transcript", transcript, "copy of the typewriter's output");
  cmd->callback([] {
    Machine m(std::cout, std::cerr, model == "930" ? CpuConfig::sds930() : CpuConfig::sds920());
    auto attach = [&](const char* dev, const std::string& f) {
      return f.empty() || m.console().execute(std::string("att ") + dev + " " + f);
    };
    if (!attach("plot", plot) || !attach("scope", scope) || !attach("dac", dac) || !attach("tty", transcript)) {
      exit_status() = 2;
      return;
    }
    if (!setup.empty() && m.console().run_script(setup) != 0) {
      exit_status() = 2;
      return;
    }
    Operator op(m, std::cerr);
    if (!procedure.empty()) {
      if (std::string e = op.load(procedure); !e.empty()) {
        std::cerr << e << '\n';
        exit_status() = 2;
        return;
      }
    }
    if (interactive) exit_status() = op.interactive(!fast);
    else if (!procedure.empty()) exit_status() = op.run();
    else {
      std::cerr << "operate: give --procedure FILE or --interactive\n";
      exit_status() = 2;
    }
    m.finish();
  });
}

}  // namespace sds::app
