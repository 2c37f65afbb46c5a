// sds_binary.h — SIMH CBN card files and SDS standard binary records (the Digitek
// FORTRAN library and run-time decks of ../shared/sds-software), read into ObjectUnits.
//
//   auto cards = read_cbn(bytes);               // 160 bytes per card, odd parity checked
//   card_words(cards.cards[2])[1] == 02100000   // load address 0, relocatable, reloc word follows
//   auto deck = read_standard_binary(bytes, "flib_corrected");
//   deck.units[0].defs[0].name == "230SYS";  deck.records.size() == 267 (+ 56 catalog cards)
//
// Card layout: sds-software README §3.1-3.2 (word k = columns 2k+1, 2k+2). Record layout
// and checksum: README §3.2 and fortran2.md §5.6: control word = type (bits 0-2), word
// count incl. the control word (bits 3-8), 5 (bits 9-11), folded checksum (bits 12-23).
// Data record: word 1 = load address (00100000 relocatable, 02000000 a relocation word
// follows the data, one bit per data word, MSB first). Type 1: 3-word entries, name
// (8 characters) + value whose top 2 bits are 2 (DEF) or 1 (REF; the value is the last
// use of a chain through the address fields, ended by 0). Type 3: end, size word and
// optional transfer word `BRU start`.
//
// write_standard_binary punches an ObjectUnit (sds920 asm --deck) so that the original
// FORTRAN loader loads it like a library deck.
//
// Known inaccuracies: special relocation (020000000 / 010000000 flags) and POP records
// (type 2) are reported, not applied (none occur in these decks); a REF chain word keeps
// no offset of its own.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "loader/object.h"

namespace sds::loader {

using Card = std::array<std::uint8_t, 160>;
using CardWords = std::array<Word, 40>;

struct CbnReadResult {
  std::vector<Card> cards;
  std::vector<Diagnostic> errors;  // size not a multiple of 160, or a byte with even parity (its card and column)
  bool ok() const { return errors.empty(); }
};
CbnReadResult read_cbn(const std::vector<std::uint8_t>& bytes, const std::string& filename = "");
CardWords card_words(const Card& c);
std::vector<std::uint8_t> card_bytes(const CardWords& w);  // with card mark and parity
// The 80 columns as Hollerith text (IBM 026 code), '?' for other punch combinations.
std::string card_text(const Card& c);

struct BinaryRecord {
  int card = 0;  // 1-based card number in the file
  int type = 0;  // 0 data, 1 DEF/REF, 2 POP, 3 end
  std::vector<Word> words;  // the record, control word first
};
// Whether the card holds a standard binary record (bits 9-11 = 5, count 2..40, checksum).
bool standard_binary(const CardWords& w);
Word record_checksum(const CardWords& w, int count);

struct DeckReadResult {
  std::vector<ObjectUnit> units;      // one per end record
  std::vector<BinaryRecord> records;  // every standard binary record, checksum verified
  std::vector<std::string> catalog;   // catalog / text cards, one line each
  int other_cards = 0;                // bootstrap cards and the like
  std::string end_marker;             // a closing DEF-only record (the library's 777SYS)
  std::vector<Diagnostic> errors;     // at their card: "file: card N: message"
  bool ok() const { return errors.empty(); }
};
DeckReadResult read_standard_binary(const std::vector<std::uint8_t>& bytes, const std::string& filename);

// One unit punched as the SDS assemblers punch a relocatable deck (the library's layout):
// a DEF record, data records of up to 24 words with their relocation bits, a REF record
// whose entries head chains through the uses' address fields, the end record (size,
// BRU start). What the format cannot carry is an error, naming the word: a COMMON
// reference or COMMON block, an external with an offset or at relative location 0.
struct StandardBinaryWrite {
  std::vector<std::uint8_t> bytes;  // CBN cards
  std::vector<Diagnostic> errors;   // the unit's (file: the unit's name): "NAME: message"
  bool ok() const { return errors.empty(); }
};
StandardBinaryWrite write_standard_binary(const ObjectUnit& u);

}  // namespace sds::loader
