// codegen.h — phase 5: one analysed unit to code, as the original compiler's object deck
// (loader/digitek_deck.h) and as assembly text (docs/ASSEMBLY.md).
//
//   CodeGen out = generate(sema, diags);
//   "      K = Y"          ->  LDP  Y  /  XST  K                   (fortran2.md §5.4)
//   "      A(I) = X*Y"     ->  LDP  X  /  FLM  Y  /  LDX  I  /  STD  A-2,2
//   "      SENSE LIGHT 3"  ->  LDA  ZZK1  /  BRM*  0227      (ZZK1  DATA 3, the pool)
//   out.deck.code: 52500000 50400000 ... (LDP REAL 0, XST INT 0: the original's items)
//   out.layout.addr[U] == 020, out.words == whole unit incl. the 8-word header
//
// Every instruction is generated once, with a symbolic target (a scalar, an array's
// element base, a constant of the pool, a label, a temporary, a dummy slot, a transfer
// vector entry, an absolute address); the deck's items and the assembly's operands are
// both read off it, so `sds920 asm` of the text and the FORTRAN loader's reading of the
// deck give the same words (tests/fortran/digitek_diff_test.cpp checks it).
//
// The unit is laid out as the original compiler lays it out and its loader places it
// (fortran2.md §5.1, observed on the original's decks): the 8-word header, the code
// (FORMAT text and statement functions in line), the constant pool (integers, then
// reals), then at BASE the transfer vector, the dummy slots (fortran/COMPILER.md: the
// names the original's name-list routine takes before the first executable statement),
// the temporaries (2 words each, integers and reals alike), the arrays (EQUIVALENCE's
// first, then DIMENSION order), the integer and the real scalars in code order.
// Checked against the original compiler, running on the emulated 920: the deck's items
// word for word for the listings, the corpus and generated programs (the differential
// tests); what is still not the original's is listed there.
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "fortran/diagnostics.h"
#include "fortran/sema.h"
#include "loader/digitek_deck.h"

namespace sds::fortran {

struct CodeGen {
  std::string assembly;   // one unit: IDENT ... END
  loader::DigitekUnit deck;  // the same unit as the original compiler punches it
  Layout layout;          // the data area (needs the temporary count, so it is made here)
  int temp_words = 0;     // words between the dummies' slots and the arrays
  int code_words = 0;     // header + code + constants (origin to BASE-1)
  int words = 0;          // the whole unit (origin to LAST)
  std::map<int, int> labels;  // statement number -> words from the origin (loader label map)
  std::vector<const Symbol*> program_allocation;  // PROGRAM ALLOCATION, in the original's order
};

CodeGen generate(const Sema& sema, Diagnostics& diags);

// The 2-word REAL of fortran2.md §4.2 for a non-negative value, truncated (§3.2).
// Returns false when out of range.
bool real_words(long double value, std::uint32_t& low, std::uint32_t& high);

// A constant as written ("1.E-5", ".25E+2", "386.4", "12") to its 2-word REAL the way
// the original compiler converts it: usually the truncated value, now and then one unit
// of the 39th bit above it (codegen.cpp has the algorithm). False when out of range.
bool digitek_real(std::string_view text, std::uint32_t& low, std::uint32_t& high);

}  // namespace sds::fortran
