// compiler.h — the FORTRAN II compiler's entry point: source text to assembly + listing.
//
//   auto r = sds::fortran::compile("      PRINT 13\n   13 FORMAT(12H0HELLO WORLD)\n      END\n",
//                                  "hello.f");
//   r.ok()                    == true
//   r.units[0].name           == "$$$$$$$$"
//   r.listing  contains "=     1        PRINT 13", "PROGRAM ALLOCATION", "THE END"
//   r.assembly is one IDENT ... END block per unit, for loader/assembler.h
//
// Phases, one file each: cards.cpp (card images), lexer.cpp, parser.cpp, sema.cpp
// (names, types, allocation), codegen.cpp (assembly text). A deck may hold several
// units, each ended by END, as the original compiler read them one per RUN (fortran2.md
// §3.1). Every error is reported (file:line:col, card, caret); if any unit has an error
// the assembly is empty.
//
// Known inaccuracies: the listing is the original's content and order, but its page
// layout (form feeds, the blank lines of the typewriter run) is not reproduced.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "fortran/diagnostics.h"
#include "loader/digitek_deck.h"

namespace sds::fortran {

struct AllocationEntry {
  std::string name;
  bool dummy = false;
  unsigned address = 0;   // BASE-relative (PROGRAM) or 077xxx (COMMON)
};

struct CompiledUnit {
  std::string name;                            // "$$$$$$$$" for the main program
  std::vector<AllocationEntry> common;         // COMMON ALLOCATION, in listing order
  std::vector<AllocationEntry> program;        // PROGRAM ALLOCATION, in listing order
  std::vector<std::string> subprograms;        // SUBPROGRAMS REQUIRED
  std::string assembly;                        // empty if the unit has errors
  loader::DigitekUnit deck;                    // the object deck the original compiler punches
  int temp_words = 0;                          // words between the dummies' slots and the arrays
  int words = 0;                               // unit size incl. the 8-word header
  int code_words = 0;                          // origin to BASE-1
  std::map<int, int> labels;                   // statement number -> words from the origin
};

struct CompileResult {
  std::vector<CompiledUnit> units;
  std::string listing;
  std::string assembly;                        // all units; empty when there are errors
  Diagnostics diagnostics;
  bool ok() const { return !diagnostics.any(); }
};

CompileResult compile(std::string_view source, const std::string& filename);

}  // namespace sds::fortran
