// linker.h — the linking loader: places units, maps COMMON, resolves externals, pulls
// library routines, and prints the memory map in the memo's Appendix D layout.
//
//   LinkOptions opt;  opt.memory_words = 8192;  opt.origin = 02730;
//   LinkResult r = link({main_unit, dmath1}, library_units, opt);
//   r.ok();  r.image.start == main's END address;  r.map ==
//     "NAME\tOCTAL ENTRY\tOCTAL BASE\tDEC SIZE\tDEC PROG\n920 CORE\t0000\t17777\t08192\t\n..."
//
// Placement (fortran2.md §5.7): the named units in the order given, then the library
// units in the order they were pulled, each relocatable section directly after the
// previous one from the origin upward. COMMON is the top of memory: its size is the
// largest `COMMON n` of any unit or what its lowest CEQU address needs (077560 -> 144
// words), and compiler addresses 077xxx are masked to the installed size (8K: 017xxx).
// The library is searched again and again until no outstanding reference is left that
// a library unit defines. Default origin: just after the highest absolute word of the
// loaded units (the resident run-time), or 02730 (the memo's main program) when none.
//
// The map's ENTRY is the unit's entry point (a compiled unit's is origin + 010, behind
// its link word and header; with original_loader a SYMBOL deck's is origin + 1, behind
// the loader's link word, which DEC SIZE counts, as the original loader's map does).
// A unit's COMMON need is what its COMMON names (or COMMON n) say; only a unit without
// names (assembly) is measured by its words, since compiled code addresses an array's
// element 0 (D-2 for D at 077560) below its COMMON.
//
// Known inaccuracies: the memo's loader printed no names for SYMBOL and library decks
// and put their entry (origin + 1) in the BASE column; this map names every unit and
// prints, for units that define a relocatable BASE, that address as BASE (blank
// otherwise). The original loader's per-unit COMMON column is PlacedUnit::common, not
// printed in the memo's layout. The memo's own numbers are not all consistent:
// its SYMBOL/library lines print origin - 7 where the chain of sizes puts them (DMATH1
// 10354 for 10363), and its ERASABLE 14414 is 8 words below the sum of the printed sizes
// (tests/loader rebuild the compiled units' lines exactly). Relocated words do not get the 1966 loader's bit-0
// mark (40000000), which the CPU ignores anyway.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "emulator/diagnostic.h"
#include "loader/image.h"
#include "loader/object.h"

namespace sds::loader {

struct LinkOptions {
  std::size_t memory_words = 8192;  // 4096, 8192, 12288, 16384
  std::optional<Word> origin;       // first relocatable word; default see above
  std::optional<Word> start;        // overrides the units' END addresses
  // The original 1966 FORTRAN loader's layout (golden S3/S4, toolchain/digitek.h): the
  // first unit at 03206 (default origin), every unit without a BASE (SYMBOL and library
  // decks) behind a link word 010000000 + the next unit's origin, and the units with
  // absolute words (the resident run-time: POP and transfer vectors) first-fit below the
  // origin, where the original's run-time is, or after the rest when they do not fit.
  bool original_loader = false;
};
inline constexpr Word kOriginalLoaderOrigin = 03206;

struct PlacedUnit {
  std::string name;
  std::string source;
  bool from_library = false;
  Word origin = 0;   // relocatable section
  Word size = 0;     // words in the relocatable section
  Word entry = 0;    // the END address, else the first relocatable DEF, else the origin
  bool link_word = false;    // original_loader: a link word at origin - 1 (counted in the map's size)
  std::optional<Word> common;  // the lowest COMMON address the unit names (masked), for the map
  Word absolute_words = 0;
  std::optional<Word> base;
  std::map<std::string, Word> labels;  // the unit's relocatable labels, absolute (in memory only)
};

struct LinkResult {
  Image image;
  std::string map;
  std::vector<Diagnostic> diagnostics;  // every error (no location: a unit's, named in the text)
  std::vector<PlacedUnit> units;
  std::map<std::string, Word> entries;  // every DEF, absolute address
  Word common_base = 0, common_size = 0;
  Word first_free = 0;                  // after the last relocatable unit
  bool ok() const { return diagnostics.empty(); }
  std::string errors() const;  // every diagnostic's text, one line each
};

LinkResult link(const std::vector<ObjectUnit>& units, const std::vector<ObjectUnit>& library,
                const LinkOptions& opt = {});

}  // namespace sds::loader
