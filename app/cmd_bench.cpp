// cmd_bench.cpp — `sds920 bench [FILE...]`: emulated instructions per host second and
// emulated against real time, for SIMH-style scripts (default: ../shared/simh/bench_add.sim
// and bench_muldiv.sim) or linked memory images (.img, bootstrap .ptp), on the whole machine
// with cycle accounting on, as it always is. bench/compare_simh.sh runs /usr/bin/sds beside it.
//
//   sds920 bench                          the two SIMH loops, best of 3
//   sds920 bench --loop plain demo.img    an image on the plain loop (cpu.h Cpu::Loop)
//   -> "bench_add.sim: 131078000 instructions in 0.210 s host = 624.2 M instructions/s
//       (CPU 0.205 s); emulated 2359.6 s on the 920 = 11236 x real time"
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "emulator/machine.h"
#include "toolchain/console_load.h"

namespace sds::app {
namespace {

bool is_image(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".img" || ext == ".ptp";
}

struct Result {
  bool ok = true;
  std::uint64_t instructions = 0;
  double emulated = 0;
};

// One run of `path` on a fresh machine whose output is discarded.
Result run_once(const std::string& path, Cpu::Loop loop, std::uint64_t max_instructions) {
  std::ostringstream sink;
  Machine m(sink, std::cerr);
  m.set_echo_typewriter(false);
  m.cpu().set_loop(loop);
  Result r;
  if (is_image(path)) {
    auto img = loader::read_image_file(path, CoreMemory::kMaxWords);
    if (!img.image) {
      std::cerr << img.error << '\n';
      return {false, 0, 0};
    }
    loader::load_image(*img.image, m.cpu());
    const Stop s = m.run(0, max_instructions);
    r.ok = s.reason == StopReason::Halt || s.reason == StopReason::StepDone;
    if (!r.ok) std::cerr << path << ": " << m.console().stop_message(s) << '\n';
  } else {
    r.ok = m.console().run_script(path) == 0;
  }
  m.finish();
  r.instructions = m.cpu().instructions();
  r.emulated = m.cpu().seconds();
  return r;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Measure emulated instructions per second on SIMH scripts or memory images");
  static std::vector<std::string> files;
  static int repeat = 3;
  static std::string loop = "fused";
  static std::uint64_t max_instructions = 1000000000;
  cmd->add_option("files", files, "scripts (.sim) or images (.img, .ptp) to time (default: the ../shared/simh loops)");
  cmd->add_option("--repeat", repeat, "runs per file; the fastest is reported")->check(CLI::PositiveNumber);
  cmd->add_option("--loop", loop, "run loop: fused (default), decoded or plain (cpu.h Cpu::Loop)")
      ->check(CLI::IsMember({"fused", "decoded", "plain"}));
  cmd->add_option("--max-instructions", max_instructions, "images: stop after this many instructions");
  cmd->callback([] {
    if (files.empty()) {
      const auto shared = shared_root("bench", "simh/bench_add.sim", "the SIMH speed-test scripts");
      for (const char* s : {"bench_add.sim", "bench_muldiv.sim"}) files.push_back((shared / "simh" / s).string());
    }
    const Cpu::Loop l = loop == "plain" ? Cpu::Loop::Plain : loop == "decoded" ? Cpu::Loop::Decoded : Cpu::Loop::Fused;
    for (const std::string& path : files) {
      if (!std::filesystem::exists(path)) {
        std::cerr << path << ": no such file\n";
        exit_status() = 2;
        continue;
      }
      double best = 1e300, best_cpu = 1e300;
      Result r;
      for (int i = 0; i < repeat; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        r = run_once(path, l, max_instructions);
        best_cpu = std::min(best_cpu, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        if (!r.ok) exit_status() = 1;
      }
      std::printf(
          "%s: %llu instructions in %.3f s host = %.1f M instructions/s (CPU %.3f s); emulated %.1f s on the "
          "920 = %.0f x real time\n",
          std::filesystem::path(path).filename().c_str(), static_cast<unsigned long long>(r.instructions), best,
          r.instructions / best / 1e6, best_cpu, r.emulated, r.emulated / best);
    }
  });
}

}  // namespace sds::app
