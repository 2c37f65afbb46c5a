// compare.h — our FORTRAN compiler against the original Digitek compiler, unit by unit:
// the object decks' items word for word and the listing's tables line for line.
//
//   auto c = compare_with_digitek(decks.dir, source, "prog.f");   // toolchain/digitek.h
//   c.ok && c.units.size() == 2
//   c.units[0].same()          // code, data tables and ALLOCATION tables all identical
//   c.units[1].difference      // "code item 14: ours 52416161 LDA ICON 1, the original's
//                              //  52416160 LDA ICON 0" with the items around it
//   c.report()                 // one line per unit, the differences below
//
// What is compared (loader/digitek_deck.h): the code items (instructions with their
// symbolic addresses, labels, FORMAT text, the constant pool), the array and scalar
// tables, the closing block (pool sizes, the data area's parts, COMMON) and the
// externals; the typed COMMON ALLOCATION, PROGRAM ALLOCATION and SUBPROGRAMS REQUIRED
// (order included). Two decks equal in all of these load the same words with any loader.
// The punch buffer's leftover words on a unit's last card are not compared.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "loader/digitek_deck.h"

namespace sds::toolchain {

struct UnitComparison {
  std::string name;
  bool code = false, tables = false, listing = false;
  bool syntax = false;     // the original marked a card SYNTAX (and left that statement out)
  std::string difference;  // the first one found, with context; empty when the unit is the same
  bool same() const { return code && tables && listing && !syntax; }
};

struct Comparison {
  bool ok = false;
  std::string error;  // a compiler failed to run, rejected the source, or the unit counts differ
  std::vector<UnitComparison> units;
  bool identical() const;
  std::string report() const;
};

Comparison compare_with_digitek(const std::filesystem::path& decks, const std::string& source,
                                const std::string& name);

// The same for units already compiled: ours against theirs (for batches of programs).
UnitComparison compare_units(const loader::DigitekUnit& ours, const std::string& our_listing,
                             const loader::DigitekUnit& theirs, const std::string& their_listing);

// The COMMON ALLOCATION ... THE END part of a typed listing, blank lines and trailing
// blanks dropped.
std::string allocation_tables(const std::string& listing);

}  // namespace sds::toolchain
