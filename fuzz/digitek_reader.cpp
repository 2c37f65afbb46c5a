// digitek_reader.cpp — libFuzzer: a Digitek compiler object deck (loader/digitek_deck.h)
// read, each unit turned into an object unit and formatted as the listing shows it.
#include "fuzz/fuzz_util.h"
#include "loader/digitek_deck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 160 * 400) return -1;
  const auto bytes = sds::fuzz::bytes(data, size);
  (void)sds::loader::looks_like_digitek_deck(bytes);
  const sds::loader::DigitekReadResult r = sds::loader::read_digitek_deck(bytes, "fuzz.cbn");
  for (const auto& e : r.errors)
    sds::fuzz::require(e.file == "fuzz.cbn" && (!e.card || (e.pos.line >= 1 && static_cast<std::size_t>(e.pos.line) <=
                                                                                  size / 160)),
                       "a deck error without its file or with a card the deck does not have", e.str());
  for (const auto& u : r.units) {
    (void)sds::loader::digitek_to_object(u);
    (void)sds::loader::format_digitek_unit(u);
  }
  if (r.errors.empty() && !r.units.empty()) (void)sds::loader::punch_digitek_deck(r.units);
  return 0;
}
