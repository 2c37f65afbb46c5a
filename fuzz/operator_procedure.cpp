// operator_procedure.cpp — libFuzzer: an operator procedure (emulator/operator.h, the
// .op files of listings/procedures) parsed and, when it parses, run briefly: the
// instruction, time and halt limits are capped whatever the procedure says. An error
// must name the procedure's file and line.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "emulator/machine.h"
#include "emulator/operator.h"
#include "fuzz/fuzz_util.h"

namespace {

void enter_private_directory() {
  static bool done = false;
  if (done) return;
  done = true;
  char tmpl[] = "/tmp/sds920-fuzz-XXXXXX";
  if (char* d = mkdtemp(tmpl)) std::filesystem::current_path(d);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 6000) return -1;
  enter_private_directory();
  std::string text;
  std::istringstream in(sds::fuzz::text(data, size));
  for (std::string line; std::getline(in, line);)
    if (sds::fuzz::safe_line(line)) text += line + "\n";
  std::ostringstream out, err, log;
  sds::Machine m(out, err);
  m.console().set_runner([&m](std::uint64_t max_instructions, sds::Cycle cycle_limit) {  // a `do go` is capped too
    const sds::Cycle cap = m.cpu().cycles() + 2'000'000;
    return m.run(cycle_limit ? std::min(cycle_limit, cap) : cap, std::min<std::uint64_t>(max_instructions, 50000));
  });
  sds::Operator op(m, log);
  const std::string error = op.parse(text, "fuzz.op", ".");
  if (!error.empty()) {
    sds::fuzz::require(error.rfind("fuzz.op:", 0) == 0, "a procedure error without its file and line", error);
    return 0;
  }
  auto& lim = op.limits();
  lim.instructions = lim.instructions ? std::min<std::uint64_t>(lim.instructions, 50000) : 50000;
  lim.seconds = lim.seconds > 0 ? std::min(lim.seconds, 5.0) : 5.0;
  lim.halts = std::min(lim.halts, 20u);
  (void)op.run();
  m.finish();
  return 0;
}
