// cbn_reader.cpp — libFuzzer: a SIMH CBN card deck (loader/sds_binary.h): the cards, their
// words and text, and the SDS standard binary records on them.
#include "fuzz/fuzz_util.h"
#include "loader/sds_binary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 160 * 400) return -1;
  const auto bytes = sds::fuzz::bytes(data, size);
  const sds::loader::CbnReadResult c = sds::loader::read_cbn(bytes);
  for (const auto& card : c.cards) {
    (void)sds::loader::card_words(card);
    (void)sds::loader::card_text(card);
  }
  const sds::loader::DeckReadResult d = sds::loader::read_standard_binary(bytes, "fuzz.cbn");
  // Every error is located: the file, and a card of the deck when it names one.
  for (const auto& e : d.errors)
    sds::fuzz::require(e.file == "fuzz.cbn" && (!e.card || (e.pos.line >= 1 && static_cast<std::size_t>(e.pos.line) <=
                                                                                  size / 160)),
                       "a deck error without its file or with a card the deck does not have", e.str());
  for (const auto& u : d.units) (void)sds::loader::write_standard_binary(u);
  return 0;
}
