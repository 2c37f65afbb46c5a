// linker.cpp — libFuzzer: several assembled units linked. The input is SYMBOL-style
// sources separated by lines "%%"; the last source is the library (units pulled as
// needed); the first byte picks the memory size and the loader's layout.
#include <sstream>

#include "fuzz/fuzz_util.h"
#include "loader/assembler.h"
#include "loader/linker.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 30000) return -1;
  const std::uint8_t mode = data[0];
  std::vector<std::string> sources(1);
  std::istringstream in(sds::fuzz::text(data + 1, size - 1));
  for (std::string line; std::getline(in, line);) {
    if (line == "%%") sources.emplace_back();
    else sources.back() += line + "\n";
  }
  if (sources.size() > 12) return -1;
  std::vector<sds::loader::ObjectUnit> units, library;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    auto a = sds::loader::assemble(sources[i], "u" + std::to_string(i) + ".s");
    if (!a.ok()) continue;
    (i + 1 == sources.size() && sources.size() > 1 ? library : units).push_back(std::move(*a.unit));
  }
  sds::loader::LinkOptions opt;
  opt.memory_words = 4096u * (1 + (mode & 3));
  opt.original_loader = mode & 4;
  if (mode & 8) opt.origin = static_cast<sds::Word>((mode >> 4) * 0400);
  const sds::loader::LinkResult l = sds::loader::link(units, library, opt);
  sds::fuzz::require(l.ok() || !l.diagnostics.empty(), "a link refused without a message");
  return 0;
}
