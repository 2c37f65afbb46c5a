// cmd_sim.cpp — `sds920 sim [SCRIPT [ARGS...]] [--strict] [--max-seconds S]
// [--max-instructions N]`: the operator's console (emulator/console.h), with the host's
// terminal as its keyboard (app/terminal.h).
// As SIMH, a bad command does not change the exit status (0) unless --strict; a
// script that cannot be read exits 2. A script's runs have go's limits (app/run_limits.h)
// on the whole session: the limit's stop ends every later run at once, the message names
// the limit, P and the 920 time, and the exit status is 1. At the interactive console
// the user stops the machine (^E, ^C), so the limits apply only when given.
#include <iostream>

#include "app/commands.h"
#include "app/run_limits.h"
#include "app/terminal.h"
#include "emulator/machine.h"
#include "toolchain/console_load.h"

namespace sds::app {

void add_sim_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sim", "Run a SIMH-style console script, or the console interactively");
  static std::string script;
  static std::vector<std::string> args;
  static std::string model = "920";
  static bool strict = false;
  static double max_seconds = kDefaultMaxSeconds;
  static std::uint64_t max_instructions = kDefaultMaxInstructions;
  cmd->add_option("script", script, "SIMH command script (.sim), run as `do SCRIPT ARGS...`");
  cmd->add_option("args", args, "the script's %1..%9");
  cmd->add_option("--cpu", model, "CPU model before the script runs")->check(CLI::IsMember({"920", "930"}));
  cmd->add_flag("--strict", strict, "exit 1 if any command failed (SIMH exits 0)");
  add_run_limits(cmd, max_seconds, max_instructions);
  cmd->callback([cmd] {
    // The whole machine: CPU, W buffer and peripherals (emulator/machine.h).
    Machine machine(std::cout, std::cerr, model == "930" ? CpuConfig::sds930() : CpuConfig::sds920());
    Console& console = machine.console();
    loader::add_load_command(console);  // `load FILE`: a linked image, tape or deck
    HostKeyboard keyboard(script.empty());
    if (keyboard.usable()) console.set_keyboard(&keyboard);
    console.set_shell(host_shell);
    if (!script.empty() || cmd->count("--max-seconds") || cmd->count("--max-instructions"))
      machine.set_limits({max_seconds, max_instructions});
    int status = 0;
    if (script.empty()) {
      console.execute("show version");
      status = console.run_interactive(std::cin);
    } else {
      status = console.run_script(script, args);
    }
    machine.finish();
    exit_status() = status == 2 || (strict && status != 0) ? status : 0;
    if (!machine.limit_reached().empty()) {
      std::cerr << "sds920 sim: " << machine.limit_message() << "\n";
      if (exit_status() == 0) exit_status() = 1;
    }
  });
}

}  // namespace sds::app
