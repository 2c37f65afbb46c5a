// tape_reader.cpp — libFuzzer: a paper tape (the 920's fill format, loader/image.h).
#include "fuzz/fuzz_util.h"
#include "loader/image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 100000) return -1;
  const auto bytes = sds::fuzz::bytes(data, size);
  for (std::size_t memory : {4096u, 16384u}) {
    const sds::loader::ImageReadResult r = sds::loader::read_tape(bytes, "fuzz.ptp", memory);
    sds::fuzz::require(r.image.has_value() || !r.error.empty(), "a tape refused without a message");
  }
  return 0;
}
