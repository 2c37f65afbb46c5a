// codegen.h — phase 5: one analysed unit to assembly text (docs/ASSEMBLY.md).
//
//   CodeGen out = generate(sema, diags);
//   "      K = Y"          ->  LDP  Y  /  XST  K                   (fortran2.md §5.4)
//   "      A(I) = X*Y"     ->  LDP  X  /  FLM  Y  /  LDX  I  /  STD  A-2,2
//   "      SENSE LIGHT 3"  ->  LDA  ZZK1  /  BRM*  0227      (ZZK1  DATA 3, the pool)
//   out.layout.addr[U] == 020, out.words == whole unit incl. the 8-word header
//
// The unit is laid out as §5.1: link word, name, the five BASE pointers, the entry, the
// code (FORMAT text and statement functions in line), the constant pool, then the data
// area at BASE (transfer vector, temporaries, dummy slots, arrays, integers, reals).
// Statement code follows the table of §5.4; the machine is known only through
// emulator/isa.h mnemonics and the run-time through fortran/runtime_abi.h.
//
// Expression strategy: an operand that needs no register to address (a scalar, a
// constant, a one-subscript element indexed by a constant or a variable) is used
// straight from memory; otherwise the right operand is computed first and parked in a
// temporary, then the left one, then `op temporary` — the order the original shows for
// `SQRT(A(4))+ABS(-2.)`. Temporaries are reused from statement to statement.
//
// Checked against the original: unit sizes and every statement label's address in the
// 1966 loader's map for INTRKPMC (465 words), ACCEL (151), hello (18) and the goldens'
// helper units; the memo's main program gets the memo's 8 temporaries.
// Known inaccuracies: the size rule of the temporary area is inferred from those units
// (see alloc_temp); the exact instructions of arithmetic IF (SKA 025 / SKG 023, five
// words as the original) and of chains with several complex terms are reconstructions
// of the same length, not copies; integer * and / are never reordered.
#pragma once

#include <map>
#include <string>

#include "fortran/diagnostics.h"
#include "fortran/sema.h"

namespace sds::fortran {

struct CodeGen {
  std::string assembly;   // one unit: IDENT ... END
  Layout layout;          // the data area (needs the temporary count, so it is made here)
  int temp_words = 0;
  int code_words = 0;     // header + code + constants (origin to BASE-1)
  int words = 0;          // the whole unit (origin to LAST)
  std::map<int, int> labels;  // statement number -> words from the origin (loader label map)
};

CodeGen generate(const Sema& sema, Diagnostics& diags);

// The 2-word REAL of fortran2.md §4.2 for a non-negative value, truncated like the
// original's compile-time conversion (§3.2). Returns false when out of range.
bool real_words(long double value, std::uint32_t& low, std::uint32_t& high);

}  // namespace sds::fortran
