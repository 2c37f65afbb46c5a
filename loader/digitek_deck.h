// digitek_deck.h — the object decks of the original Digitek FORTRAN II compiler (PAL
// 850957, ../shared/sds-software/decks/fortran/fort), as its FORTRAN loader reads them.
//
//   auto r = read_digitek_deck(bytes, "hello.bo");      // golden S2: one card
//   r.units[0].main && r.units[0].name == "$$$$$$$$"
//   r.units[0].code == {00500211, 040007070, 00500223, 040307070, 016000015, ...}
//   ObjectUnit u = digitek_to_object(r.units[0]);         // 18 words, as the loader lays it out
//   punch_digitek_deck(r.units) == bytes                  // columns 1-80, card for card
//
// A card (fortran2.md §5.6, decoded here): word 0 = 0005nnnn (binary card, nnnn its
// number in the unit from 0), words 1-34 a stream of items, word 35 the end-around-carry
// sum of the words written (0 to the last item; a last card's unwritten words keep what
// the compiler's punch buffer held), columns 73-80 the card number from 1 in Hollerith.
// The stream of one unit:
//
//   04000000 0 name name  (02000000 for a SUBROUTINE or FUNCTION)    header
//   00600000                                                          begin code
//   code items ... 00600000                                           the code, the constant pool last
//   arrays ... 00600000                                               element base per array code
//   (code, where) ... 00600000                                        integer scalars not allocated here
//   (code, where) ... 00600000                                        real scalars not allocated here
//   n_int_consts real_const_words TV SLOTS TEMPS ARRAYS INTS REALS END COMMON   (BASE-relative)
//   external names, two words each (TV order; there are SLOTS - TV of them)
//
// Code items: a word with bit 0 set is an instruction whose address field is symbolic:
// field / 03434 is the area (DigitekArea) and field % 03434 the place in it; opcode 03
// there defines an internal label at this point instead of a word. A POP item of an even
// number the machine has as an instruction stands for it (0124 LDA, 0106 STA, 0130 ADD,
// 0134 SUB: the integer partner of LDP, STD, FLA, FLS). Without bit 0: 005nnn = BRM*
// 0nnn (the statement routine nnnSYS), 011 n = n literal words follow (FORMAT text, the
// constant pool), 0160 n = statement label n (for the label map), anything else an
// absolute word (HLT, NOP n, SKA 025, a count). The loader builds the unit's 8-word
// header (fortran2.md §5.1), stores the code from origin+8, puts BASE after it, fills
// the transfer vector with BRU entry, and allocates the integer and real scalars in code
// order, skipping those the two tables place elsewhere (dummies, COMMON, EQUIVALENCE).
//
// Evidence: every golden deck of ../shared/sds-software and the differential tests
// (tests/loader/digitek_deck_test.cpp, tests/fortran/digitek_diff_test.cpp), which load
// the original compiler's decks with the original loader on the emulated 920 and with
// digitek_to_object + our linker, word for word.
// Known inaccuracies: the table of pseudo-POPs holds the ones the compiler was seen to
// punch; an unknown one is an error, not a guess.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "loader/object.h"

namespace sds::loader {

// What a symbolic address field points into (field / kDigitekAreaSpan).
enum class DigitekArea : int {
  Real = 0,       // real scalar, code = 2 x its place in first-use order
  Int = 1,        // integer scalar, code = 2 x its place
  Label = 2,      // internal label n (defined by an opcode-03 item)
  RealConst = 3,  // real constant, word offset among the pool's reals
  IntConst = 4,   // integer constant, its place in the pool
  Array = 5,      // element base of array k: code = 5k (+ a word offset)
  Transfer = 6,   // transfer vector entry k: code = 2k
  Temp = 7,       // temporary, word offset
  Slot = 8,       // dummy-argument slot, word offset
};
inline constexpr Word kDigitekAreaSpan = 03434;
inline constexpr Word kDigitekMark = 040000000;   // bit 0: the address is symbolic
inline constexpr Word kDigitekSection = 00600000; // begin/end of the code, end of a table
inline constexpr Word kDigitekMain = 04000000, kDigitekSubprogram = 02000000;

constexpr Word digitek_address(DigitekArea a, Word place) {
  return static_cast<Word>(a) * kDigitekAreaSpan + place;
}

struct DigitekUnit {
  bool main = true;
  std::string name;                 // "$$$$$$$$" for the main program
  std::vector<Word> code;           // the code items (LIT blocks included), without the 00600000s
  std::vector<Word> arrays;         // element base of each array: BASE-relative, or 040000000 | 037xxx in COMMON
  // Scalars the loader does not allocate in its area: (index, where); where = BASE-relative
  // address, or 077700000 | 077xxx in COMMON (a dummy gives 0: it is reached through its slot).
  std::vector<std::pair<Word, Word>> ints, reals;
  Word int_consts = 0, real_const_words = 0;
  Word tv = 0, slots = 0, temps = 0, arrays_at = 0, ints_at = 0, reals_at = 0, end = 0, common = 0;
  std::vector<std::string> externals;  // transfer-vector order
  std::vector<Word> tail;           // words 1-34 of the last card after the stream (punch buffer)
  int sequence = 0;                 // columns 73-80 of its first card (0: after the previous unit)
  std::string source;               // "file card N", for messages
  std::string file;                 // the deck it was read from, and its first card there
  int card = 0;
};

struct DigitekReadResult {
  std::vector<DigitekUnit> units;
  std::vector<Diagnostic> errors;  // at their card: "file: card N: message"
  bool ok() const { return errors.empty(); }
};
// Whether the CBN deck's first card is a Digitek compiler object card.
bool looks_like_digitek_deck(const std::vector<std::uint8_t>& bytes);
DigitekReadResult read_digitek_deck(const std::vector<std::uint8_t>& bytes, const std::string& filename);

// The cards of the units, one after another: word 0 numbers a unit's cards from 0, columns
// 73-80 count the cards of the whole run from 1 (or from a unit's `sequence`).
std::vector<std::uint8_t> punch_digitek_deck(const std::vector<DigitekUnit>& units);

// The unit as the FORTRAN loader places it: origin-relative words (header, code, pool,
// transfer vector), DEF of a subprogram's name at its entry, the start of a main program,
// REFs of the externals and of the nnnSYS routines it calls. `errors` gets what cannot be
// loaded (an unknown item, an address outside its area).
struct DigitekObject {
  ObjectUnit unit;
  std::vector<std::pair<int, Word>> labels;  // statement label -> origin-relative address
  std::vector<Diagnostic> errors;             // at the unit's first card: "file: card N: unit U: item I: ..."
  bool ok() const { return errors.empty(); }
};
DigitekObject digitek_to_object(const DigitekUnit& u);

// The items as text, one line each, for listings and for diffs in tests:
// "  0010  52416160  LDA   INT 0" ... `pop_name` names POP numbers (the run-time's).
std::string format_digitek_unit(const DigitekUnit& u, const std::function<std::string(Word)>& pop_name = {});

// Two 8-character names as the compiler packs them (typewriter blanks 012).
std::string digitek_name(Word w0, Word w1);
std::pair<Word, Word> digitek_pack_name(const std::string& name);

}  // namespace sds::loader
