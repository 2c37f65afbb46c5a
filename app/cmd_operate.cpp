// cmd_operate.cpp — `sds920 operate [SETUP.sim] [RUN.op]`: the 1965 operator.
//
//   sds920 operate --memo listings/procedures/idp-start.op   # memo App. E, as reproduce idp
//   sds920 operate setup.sim memo.op                         # answers halts/PAUSEs from a file
//   sds920 operate setup.sim --interactive                   # the typewriter on this terminal
//
// SETUP.sim is a console script (att, d, set ...) run first; the procedure's `start`
// line then starts the machine (docs/OPERATOR.md). --memo loads the memo's program
// (listings/, built as `sds920 reproduce` builds it) before either.
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "app/run_limits.h"
#include "emulator/machine.h"
#include "emulator/operator.h"
#include "listings/session.h"
#include "toolchain/build_program.h"
#include "toolchain/console_load.h"

namespace sds::app {

void add_operate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("operate", "Run a program with an operator procedure, or interactively");
  static std::vector<std::string> files, params;
  static std::string procedure, model = "920", plot, scope, dac, transcript;
  static bool interactive = false, fast = false, memo = false;
  static double max_seconds = kDefaultMaxSeconds;
  static std::uint64_t max_instructions = kDefaultMaxInstructions;
  cmd->add_option("files", files, "SETUP.sim (console script run first) and/or RUN.op (the procedure)");
  cmd->add_option("--procedure,-p", procedure, "operator procedure file (docs/OPERATOR.md)");
  cmd->add_option("--param", params, "a procedure parameter NAME=VALUE (param NAME DEFAULT in the file)");
  cmd->add_flag("--memo", memo, "load the memo's program (listings/, as sds920 reproduce builds it) first");
  cmd->add_flag("--interactive,-i", interactive, "typewriter on this terminal; ^B n switch, ^R RUN, ^E HALT, ^Q quit");
  cmd->add_flag("--fast", fast, "interactive: do not slow emulated time to the wall clock");
  cmd->add_option("--cpu", model, "CPU model")->check(CLI::IsMember({"920", "930"}));
  cmd->add_option("--plot", plot, "plotter picture (.png, .svg, .pdf)");
  cmd->add_option("--scope", scope, "memory-oscilloscope picture (.png, .svg, .pdf)");
  cmd->add_option("--dac", dac, "D-A samples (CSV)");
  cmd->add_option("--transcript", transcript, "copy of the typewriter's output");
  add_run_limits(cmd, max_seconds, max_instructions);
  cmd->callback([] {
    std::string setup;
    for (const std::string& f : files) {
      std::string& slot = f.size() > 3 && f.compare(f.size() - 3, 3, ".op") == 0 ? procedure : setup;
      if (!slot.empty()) {
        std::cerr << "operate: two " << (&slot == &procedure ? "procedures" : "setup scripts") << ": " << slot
                  << " and " << f << '\n';
        exit_status() = 2;
        return;
      }
      slot = f;
    }
    Machine m(std::cout, std::cerr, model == "930" ? CpuConfig::sds930() : CpuConfig::sds920());
    // An interactive operator is the limit himself.
    if (!interactive) m.set_limits({max_seconds, max_instructions});
    if (memo) {
      try {
        toolchain::load_program(listings::build_memo_program(data_root()), m);
      } catch (const std::exception& e) {
        std::cerr << "operate: the memo's program: " << e.what() << '\n';
        exit_status() = 1;
        return;
      }
    }
    auto attach = [&](const char* dev, const std::string& f) {
      return f.empty() || m.console().execute(std::string("att ") + dev + " " + f);
    };
    if (!attach("plot", plot) || !attach("scope", scope) || !attach("dac", dac) || !attach("tty", transcript)) {
      exit_status() = 2;
      return;
    }
    loader::add_load_command(m.console());  // `load FILE` in SETUP.sim, as in `sds920 sim`
    if (!setup.empty() && m.console().run_script(setup) != 0) {
      exit_status() = 2;
      return;
    }
    Operator op(m, std::cerr);
    for (const std::string& p : params) {
      const auto eq = p.find('=');
      if (eq == std::string::npos || eq == 0) {
        std::cerr << "operate: --param needs NAME=VALUE: '" << p << "'\n";
        exit_status() = 2;
        return;
      }
      op.set(p.substr(0, eq), p.substr(eq + 1));
    }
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
      std::cerr << "operate: give a procedure (RUN.op or --procedure FILE) or --interactive\n";
      exit_status() = 2;
    }
    m.finish();
  });
}

}  // namespace sds::app
