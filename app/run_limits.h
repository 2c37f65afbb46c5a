// run_limits.h — the options every command that runs the machine has (go, run, operate,
// sim, reproduce): --max-seconds (920 time) and --max-instructions, Machine::Limits
// (docs/OPERATOR.md, "Limits"). The defaults stop a runaway program within a few host
// seconds: four hours of 920 time (a long FORTRAN run takes more than one) are at most
// 1.8 billion instructions, and the instruction limit comes first.
//
//   static double secs = kDefaultMaxSeconds;  static std::uint64_t insts = kDefaultMaxInstructions;
//   add_run_limits(cmd, secs, insts);          // "--max-seconds 3600", "--max-instructions ..."
#pragma once

#include <cstdint>

#include <CLI/CLI.hpp>

namespace sds::app {

constexpr double kDefaultMaxSeconds = 4 * 3600;
constexpr std::uint64_t kDefaultMaxInstructions = 1'000'000'000;

inline void add_run_limits(CLI::App* cmd, double& seconds, std::uint64_t& instructions) {
  cmd->add_option("--max-seconds", seconds, "stop the run at this much 920 time, in seconds (0: no limit)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-instructions", instructions, "stop the run after this many instructions (0: no limit)")
      ->capture_default_str();
}

}  // namespace sds::app
