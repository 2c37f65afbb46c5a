// console_script.cpp — libFuzzer: a console script (the SIMH command language, emulator/
// console.h) on a Machine. Every run the script starts is capped (instructions and 920
// time) so that no script can hang the fuzzer; the run happens in a private directory,
// and a line naming a path outside it is dropped (fuzz_util.h safe_line).
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "emulator/machine.h"
#include "fuzz/fuzz_util.h"

namespace {

constexpr std::uint64_t kMaxInstructions = 50000;
constexpr sds::Cycle kMaxCycles = 2'000'000;  // 16 s of 920 time

void enter_private_directory() {
  static bool done = false;
  if (done) return;
  done = true;
  char tmpl[] = "/tmp/sds920-fuzz-XXXXXX";
  if (char* d = mkdtemp(tmpl)) std::filesystem::current_path(d);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4000) return -1;
  enter_private_directory();
  std::ostringstream out, err;
  sds::Machine m(out, err);
  m.console().set_runner([&m](std::uint64_t max_instructions, sds::Cycle cycle_limit) {
    const sds::Cycle cap = m.cpu().cycles() + kMaxCycles;
    return m.run(cycle_limit ? std::min(cycle_limit, cap) : cap, std::min(max_instructions, kMaxInstructions));
  });
  std::istringstream in(sds::fuzz::text(data, size));
  int lines = 0;
  for (std::string line; std::getline(in, line) && ++lines <= 64;) {
    if (!sds::fuzz::safe_line(line)) continue;
    m.console().execute(line);
    if (m.console().exited()) break;
  }
  m.finish();
  return 0;
}
