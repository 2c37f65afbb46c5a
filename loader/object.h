// object.h — one relocatable program unit (what `sds920 asm` writes and `link` reads).
//
//   ObjectUnit u;  u.name = "DEMO";  u.size = 2;
//   u.words.push_back({Section::Relocatable, 0, 07600001, Reloc::Relative});  // LDA *+1
//   u.words.push_back({Section::Relocatable, 1, 0, Reloc::External, "SQRT"}); // DATA SQRT
//   std::string text = write_object(u);     // "SDSREL 1\nIDENT DEMO\n..."
//   read_objects(text, "demo.rel").units[0].words.size() == 2
//
// Relocation always acts on the 14-bit address field (bits 10-23) of a word, modulo
// 040000, as the SDS loaders do (fortran2.md §5.6: one relocation bit per data word):
//   Relative  field += origin of the unit's relocatable section
//   Common    field &= installed memory size - 1  (CEQU 077610 -> 017610 on 8K, §5.2)
//   External  field += address of the named entry point (DEF of another unit)
// The text format is specified in docs/OBJECT-FORMAT.md.
//
// Known inaccuracies: SDS standard binary decks are read into this same structure
// (sds_binary.h); their REF chains become External words, so one 1965 deck word that
// both continues a chain and carries an offset cannot be represented (none seen).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "emulator/diagnostic.h"
#include "emulator/word.h"

namespace sds::loader {

enum class Section : std::uint8_t { Absolute, Relocatable };
enum class Reloc : std::uint8_t { None, Relative, Common, External };

struct ObjectWord {
  Section section = Section::Relocatable;
  Word location = 0;  // absolute address, or offset in the relocatable section
  Word value = 0;
  Reloc reloc = Reloc::None;
  std::string external;  // for Reloc::External
};

struct Definition {
  std::string name;
  Word value = 0;
  bool relocatable = false;
};

// A COMMON name as the compiler assigned it (for the map's COMMON ALLOCATION).
struct CommonName {
  std::string name;
  Word address = 0;  // counted down from 077777
};

struct StartAddress {
  Reloc reloc = Reloc::None;  // None (absolute), Relative or External
  Word value = 0;
  std::string external;
};

struct ObjectUnit {
  std::string name;      // IDENT (empty: unnamed, as a SYMBOL deck in the memo's map)
  std::string source;    // file it came from, for messages
  Word size = 0;         // words in the relocatable section (literals included)
  Word common = 0;       // COMMON n: words at the top of memory this unit uses
  std::optional<Word> base;  // value (relocatable) of a symbol BASE, for the map
  std::vector<Definition> defs;
  // Every relocatable label of the unit, DEF or not. Kept in memory only (the .rel
  // format has no place for it, as SDS's had none): for profiles and the debugger.
  std::vector<Definition> labels;
  std::vector<std::string> refs;
  std::vector<CommonName> common_names;
  std::vector<ObjectWord> words;
  std::optional<StartAddress> start;

  const Definition* find_def(std::string_view n) const;
};

std::string write_object(const ObjectUnit& u);
// Several units may follow each other in one text (a library file).
struct ObjectReadResult {
  std::vector<ObjectUnit> units;
  std::vector<Diagnostic> errors;  // at the file's line: "file:line: message"
  bool ok() const { return errors.empty(); }
};
ObjectReadResult read_objects(std::string_view text, const std::string& filename);
// Whether `text` starts like an object file of ours.
bool looks_like_object(std::string_view text);

}  // namespace sds::loader
