// object_reader.cpp — libFuzzer: an object file of ours (loader/object.h) read, and what
// reads links (the linker's own checks on units it did not assemble).
#include "fuzz/fuzz_util.h"
#include "loader/linker.h"
#include "loader/object.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 50000) return -1;
  const sds::loader::ObjectReadResult r = sds::loader::read_objects(sds::fuzz::text(data, size), "fuzz.o");
  if (!r.errors.empty() || r.units.empty()) return 0;
  sds::loader::LinkOptions opt;
  opt.memory_words = 16384;
  const sds::loader::LinkResult l = sds::loader::link(r.units, {}, opt);
  sds::fuzz::require(l.ok() || !l.diagnostics.empty(), "a link refused without a message");
  return 0;
}
