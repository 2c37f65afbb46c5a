// digitek.h — the original 1965-66 Digitek FORTRAN II compiler and loader (PAL 850957,
// ../shared/sds-software/decks/fortran) on the emulated 920, run as their operator did.
//
//   auto decks = find_digitek_decks("", source_root);     // --decks, $SDS920_DIGITEK_DECKS, ../shared
//   DigitekCompile c = digitek_compile(decks.dir, "      PRINT 13\n   13 FORMAT(12H0HELLO WORLD)\n"
//                                                  "      END\n", "hello.f");
//   c.units[0].listing   // "=     1        PRINT 13\n..." ... "PROGRAM ALLOCATION\n..." "THE END\n"
//   c.deck               // the punched object cards (golden S2: one card, byte for byte)
//   DigitekLoad l = digitek_load(decks.dir, {c.deck});
//   l.map[0].name == "$$$$$$$$";  l.map[0].origin == 03206;  l.image.words[03216] == 04340211
//
// The compiler (golden S1, S2): FILL from the card reader with the compiler deck and the
// source behind it, breakpoint switch 1 reset (punch) and 2 reset (type every card); it
// types SET PAPER / COMPILER READY and halts; each RUN compiles one unit, punches its
// deck and halts at COMPILER READY again; the operator stops when the reader is empty.
// The loader (golden S3, S4): FILL with the loader deck, the object decks, the library,
// the two-card loader and the run-time; switch 2 set types the map, switch 3 the label
// map; LOAD MAIN PROGRAM. halts, RUN loads everything and the two-card loader halts at
// location 4 (P = 5) after the run-time. A missing subprogram makes the loader type
// MISSING SUBPROGRAMS and wait: reported as an error with the names.
//
// Known inaccuracies: the run-time deck frun.bo is the 1963 one re-keyed from the 4K
// manual (sds-software README §7); programs loaded with it load and map correctly but
// their output statements do not work, so this is a compiler and loader, not a way to
// run FORTRAN programs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "emulator/word.h"
#include "loader/image.h"

namespace sds::toolchain {

// The decks this needs, in the order the operator stacks them.
inline constexpr const char* kDigitekDecks[] = {"fort", "fldr", "flib_corrected", "ldr_2crd", "frun.bo"};
inline constexpr const char* kDigitekDecksEnv = "SDS920_DIGITEK_DECKS";

struct DeckSearch {
  std::filesystem::path dir;
  std::string error;  // which deck is missing where, and where such decks come from
  bool ok() const { return error.empty(); }
};
// --decks DIR (when not empty), else $SDS920_DIGITEK_DECKS, else
// source_root/../shared/sds-software/decks/fortran.
DeckSearch find_digitek_decks(const std::string& option, const std::filesystem::path& source_root);

struct DigitekUnitListing {
  std::string listing;  // the cards as typed, then the ALLOCATION tables, SUBPROGRAMS REQUIRED, THE END
  bool syntax_error = false;  // the compiler marked a card (caret and SYNTAX)
};

struct DigitekCompile {
  bool ok = false;
  std::string error;                     // the run did not end at COMPILER READY with the reader empty
  std::string typed;                     // everything the typewriter typed, carriage returns as \n
  std::vector<DigitekUnitListing> units; // one per RUN
  std::vector<std::uint8_t> deck;        // every punched card, CBN
};
// `list_all` = breakpoint switch 2 reset (type every card; set: only the first and last).
DigitekCompile digitek_compile(const std::filesystem::path& decks, const std::string& source,
                               const std::string& name, bool list_all = true);

struct DigitekMapLine {
  std::string name;  // "*PROGRAM" for the total line
  Word entry = 0, origin = 0, last = 0;
  int size = 0;      // decimal, LAST - ORIGIN + 1
  std::optional<Word> common, base;
  std::vector<std::pair<int, Word>> labels;  // the label map lines before this unit's line
};

struct DigitekLoadOptions {
  bool map = true;          // breakpoint switch 2
  bool label_map = true;    // breakpoint switch 3
  bool run_time = true;     // the two-card loader and frun.bo behind the library
  std::size_t memory_words = 8192;
};

struct DigitekLoad {
  bool ok = false;
  std::string error;
  std::string typed;                 // map, label map, messages; carriage returns as \n
  std::vector<DigitekMapLine> map;   // one line per unit, then *PROGRAM
  std::vector<std::string> missing;  // MISSING SUBPROGRAMS
  loader::Image image;               // the whole memory after loading; START 1 (the run-time's restart)
  const DigitekMapLine* find(const std::string& name) const;
};
DigitekLoad digitek_load(const std::filesystem::path& decks, const std::vector<std::vector<std::uint8_t>>& objects,
                         const DigitekLoadOptions& o = {});

// The map lines of a loader typeout (NAME ENTRY ORIGIN LAST SIZE/10 COMMON BASE).
std::vector<DigitekMapLine> parse_digitek_map(const std::string& typed);

}  // namespace sds::toolchain
