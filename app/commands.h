// commands.h — the sds920 subcommands. Each add_*_command registers one subcommand (and
// its options) on the CLI11 app; its implementation is in cmd_<name>.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace sds::app {

void add_sim_command(CLI::App& app);    // cmd_sim.cpp: the SIMH-style console
void add_operate_command(CLI::App& app);  // cmd_operate.cpp: the 1965 operator (docs/OPERATOR.md)
void add_bench_command(CLI::App& app);  // cmd_bench.cpp: emulated instruction rates
void add_demo_command(CLI::App& app);   // cmd_demo.cpp: the bundled demo loop and its rates
void add_model_command(CLI::App& app);  // cmd_model.cpp: the native gasifier model
void add_asm_command(CLI::App& app);    // cmd_asm.cpp: assembler (loader/assembler.h)
void add_link_command(CLI::App& app);   // cmd_link.cpp: linking loader and memory map
void add_disasm_command(CLI::App& app); // cmd_disasm.cpp: objects, images, card decks
void add_run_command(CLI::App& app);    // cmd_run.cpp: run a linked image until it halts
void add_fortran_command(CLI::App& app);  // cmd_fortran.cpp: FORTRAN II compiler (fortran/compiler.h)

void add_go_command(CLI::App& app);         // cmd_go.cpp: compile, link, run
void add_reproduce_command(CLI::App& app);  // cmd_reproduce.cpp: the 1965 run, end to end
void add_figures_command(CLI::App& app);    // cmd_figures.cpp: memo App. E figures on the emulated 920
void add_timing_probe_command(CLI::App& app);  // cmd_timing_probe.cpp: our run-time's times against Digitek's

// Exit status for a subcommand: set by the command's callback.
int& exit_status();

}  // namespace sds::app
