// cmd_demo.cpp — `sds920 demo`: the bundled demo script, with the emulated instruction
// rate and emulated time.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "emulator/machine.h"

namespace sds::app {

void add_demo_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo", "Run the bundled demo loop and print emulated rates");
  static std::string script;
  cmd->add_option("--script", script, "the demo script (default: examples/demo.sim of the data root)")
      ->check(CLI::ExistingFile);
  cmd->callback([] {
    if (script.empty()) script = (data_root() / "examples" / "demo.sim").string();
    Machine m(std::cout, std::cerr);
    Cpu& cpu = m.cpu();
    auto t0 = std::chrono::steady_clock::now();
    int status = m.console().run_script(script);
    double host = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double emulated = cpu.seconds();
    std::printf("\n%llu instructions, %llu memory cycles of %.2f us\n",
                static_cast<unsigned long long>(cpu.instructions()),
                static_cast<unsigned long long>(cpu.cycles()), cpu.config().cycle_us);
    std::printf("emulated time %.3f s, emulated rate %.0f instructions/s (the SDS %s's own speed)\n",
                emulated, emulated > 0 ? cpu.instructions() / emulated : 0.0,
                cpu.config().model == k920 ? "920" : "930");
    std::printf("host time %.3f s, %.1f M emulated instructions per host second (%.0fx real time)\n",
                host, host > 0 ? cpu.instructions() / host / 1e6 : 0.0, host > 0 ? emulated / host : 0.0);
    exit_status() = status;
  });
}

}  // namespace sds::app
