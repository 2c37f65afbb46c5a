// cmd_run.cpp — `sds920 run PROG.img [--cpu 920|930] [--max-instructions N]`: load a
// linked image (or a bootstrap .ptp tape) into the emulated CPU, run it from its start
// address until it stops, and print the stop message as the console would.
//
//   sds920 run demo.img   ->  "HALT instruction, P: 02735 (HLT)"
//                             "A: 00000074  B: 00000000  X: 00000000  OV: 0"
//                             "31 instructions, 62 memory cycles, 0.000496 s emulated"
// Exit status 0 after a HLT, 1 for any other stop or a bad file.
#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/loader_files.h"
#include "emulator/console.h"
#include "app/run_limits.h"
#include "emulator/machine.h"
#include "toolchain/console_load.h"

namespace sds::app {

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a linked memory image on the emulated CPU until it halts");
  static std::string file, model = "920", start;
  static double max_seconds = kDefaultMaxSeconds;
  static std::uint64_t max_instructions = kDefaultMaxInstructions;
  cmd->add_option("image", file, "memory image (.img) or bootstrap tape (.ptp)")->required();
  cmd->add_option("--cpu", model, "CPU model")->check(CLI::IsMember({"920", "930"}));
  add_run_limits(cmd, max_seconds, max_instructions);
  cmd->add_option("--start", start, "octal start address (default: the image's)");
  cmd->callback([] {
    exit_status() = 1;
    auto r = loader::read_image_file(file, 16384);
    if (!r.image) {
      std::cerr << r.error << "\n";
      return;
    }
    // The whole machine, so a program that types reaches the typewriter (stdout).
    Machine machine(std::cout, std::cerr, model == "930" ? CpuConfig::sds930() : CpuConfig::sds920());
    Cpu& cpu = machine.cpu();
    loader::load_image(*r.image, cpu);
    if (!start.empty()) {
      auto s = parse_octal(start);
      if (!s) {
        std::cerr << "--start " << start << ": expected an octal address\n";
        return;
      }
      cpu.regs().p = *s;
    } else if (!r.image->start) {
      std::cerr << file << ": the image has no start address (END without one); give --start\n";
      return;
    }
    machine.set_limits({max_seconds, max_instructions});
    Stop s = machine.run();
    machine.finish();
    std::cout << "\n" << machine.console().stop_message(s) << "\n";
    if (!machine.limit_reached().empty()) std::cerr << "sds920 run: " << machine.limit_message() << "\n";
    const Registers& g = cpu.regs();
    std::cout << "A: " << octal(g.a) << "  B: " << octal(g.b) << "  X: " << octal(g.x) << "  OV: " << g.ov << "\n";
    std::printf("%llu instructions, %llu memory cycles, %.6f s emulated\n",
                static_cast<unsigned long long>(cpu.instructions()), static_cast<unsigned long long>(cpu.cycles()),
                cpu.seconds());
    exit_status() = s.reason == StopReason::Halt ? 0 : 1;
  });
}

}  // namespace sds::app
