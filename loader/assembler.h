// assembler.h — the two-pass SYMBOL-style assembler of docs/ASSEMBLY.md.
//
//   auto r = assemble(" IDENT DEMO\nSTART LDA =5\n ADD X\n HLT\nX DATA 3\n END START\n", "demo.s");
//   r.ok() == true;  r.unit->name == "DEMO";  r.unit->size == 5   // 4 words + literal 5
//   r.unit->words[0].value == 07600004  (LDA 4, Reloc::Relative: the literal pool follows END)
//   assemble(" LDA NOWHERE\n END\n", "bad.s").errors() ==
//       "bad.s:1:6: undefined symbol NOWHERE\n LDA NOWHERE\n     ^\n"
//
// Mnemonics, forms and opcode words come only from emulator/isa.h (isa::find and Form);
// the assembler keeps no list of its own. Pass 1 assigns locations and defines labels,
// EQU/CEQU/POPD; pass 2 evaluates every operand and builds the words, so forward
// references work everywhere except in BSS counts and origins (as in SYMBOL).
//
// Known inaccuracies against SDS SYMBOL: no macros, no OPD/PZE/OCT/TEXT directives, no
// special relocation kinds beyond those of object.h; `*` and `/` bind tighter than `+`
// and `-` (SYMBOL's own precedence was not found in the references); symbols keep their
// first 8 characters, as SYMBOL does, so two long names may collide silently.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "emulator/diagnostic.h"
#include "loader/object.h"

namespace sds::loader {

// "file:line:col: message\n<source line>\n<caret>\n" (emulator/diagnostic.h)
using sds::Diagnostic;

struct AssembleResult {
  std::optional<ObjectUnit> unit;        // empty when there were errors
  std::vector<Diagnostic> diagnostics;   // every error, in line order
  std::string listing;                   // SDS-style listing (also when there are errors)
  bool ok() const { return unit.has_value(); }
  std::string errors() const;            // all diagnostics, formatted
};

AssembleResult assemble(std::string_view source, std::string filename);

}  // namespace sds::loader
