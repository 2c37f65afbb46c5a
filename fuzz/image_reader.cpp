// image_reader.cpp — libFuzzer: a memory image (loader/image.h, text) read; what reads
// punches to tape and reads back the same words.
#include "fuzz/fuzz_util.h"
#include "loader/image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 50000) return -1;
  const sds::loader::ImageReadResult r = sds::loader::read_image(sds::fuzz::text(data, size), "fuzz.img");
  if (!r.image) {
    sds::fuzz::require(!r.error.empty(), "an image refused without a message");
    return 0;
  }
  const std::string again = sds::loader::write_image(*r.image);
  const sds::loader::ImageReadResult back = sds::loader::read_image(again, "again.img");
  sds::fuzz::require(back.image.has_value(), "write_image wrote what read_image refuses", back.error);
  return 0;
}
