// cmd_sim.cpp — `sds920 sim [SCRIPT]`: the operator's console (emulator/console.h).
#include <iostream>

#include "app/commands.h"
#include "emulator/machine.h"
#include "toolchain/console_load.h"

namespace sds::app {

void add_sim_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sim", "Run a SIMH-style console script, or the console interactively");
  static std::string script;
  static std::string model = "920";
  cmd->add_option("script", script, "SIMH command script (.sim)");
  cmd->add_option("--cpu", model, "CPU model before the script runs")->check(CLI::IsMember({"920", "930"}));
  cmd->callback([] {
    // The whole machine: CPU, W buffer and peripherals (emulator/machine.h).
    Machine machine(std::cout, std::cerr, model == "930" ? CpuConfig::sds930() : CpuConfig::sds920());
    Console& console = machine.console();
    loader::add_load_command(console);  // `load FILE`: a linked image or bootstrap tape
    exit_status() = script.empty() ? console.run_interactive(std::cin) : console.run_script(script);
    machine.finish();
  });
}

}  // namespace sds::app
