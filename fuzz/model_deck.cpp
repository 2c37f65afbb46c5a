// model_deck.cpp — libFuzzer: a model data deck (model/deck.h, the memo's statement-105
// cards): read, or refused with a ModelError naming card and column.
#include "fuzz/fuzz_util.h"
#include "model/deck.h"
#include "model/number.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 20000) return -1;
  try {
    const sds::model::Deck d = sds::model::parse_deck(sds::fuzz::text(data, size), "fuzz.deck");
    (void)sds::model::format_deck_dump(d);
  } catch (const sds::model::ModelError& e) {
    sds::fuzz::require(std::string(e.what()).rfind("fuzz.deck:", 0) == 0, "a deck error without its place", e.what());
  }
  return 0;
}
