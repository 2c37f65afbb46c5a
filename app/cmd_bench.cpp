// cmd_bench.cpp — `sds920 bench [SCRIPT...]`: emulated instructions per host second for
// SIMH-style scripts (default: ../shared/simh/bench_add.sim and bench_muldiv.sim), with
// cycle accounting on, as it always is. bench/compare_simh.sh runs /usr/bin/sds beside it.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "emulator/machine.h"

namespace sds::app {

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Measure emulated instructions per second on SIMH scripts");
  static std::vector<std::string> scripts;
  static int repeat = 3;
  cmd->add_option("scripts", scripts, "scripts to time (default: the ../shared/simh loops)");
  cmd->add_option("--repeat", repeat, "runs per script; the best is reported")->check(CLI::PositiveNumber);
  cmd->callback([] {
    if (scripts.empty()) {
      const auto shared = shared_root("bench", "simh/bench_add.sim", "the SIMH speed-test scripts");
      for (const char* s : {"bench_add.sim", "bench_muldiv.sim"}) scripts.push_back((shared / "simh" / s).string());
    }
    for (const std::string& path : scripts) {
      if (!std::filesystem::exists(path)) {
        std::cerr << path << ": no such script\n";
        exit_status() = 2;
        continue;
      }
      double best = 1e300;
      std::uint64_t instructions = 0;
      double emulated = 0;
      for (int r = 0; r < repeat; ++r) {
        std::ostringstream sink;
        Machine m(sink, std::cerr);
        Cpu& cpu = m.cpu();
        auto t0 = std::chrono::steady_clock::now();
        if (m.console().run_script(path) != 0) exit_status() = 1;
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        instructions = cpu.instructions();
        emulated = cpu.seconds();
      }
      std::printf("%s: %llu instructions in %.3f s host = %.1f M instructions/s; emulated %.1f s on the 920\n",
                  std::filesystem::path(path).filename().c_str(),
                  static_cast<unsigned long long>(instructions), best, instructions / best / 1e6, emulated);
    }
  });
}

}  // namespace sds::app
