// sema.h — phase 4: names, types, storage classes and the allocation of one unit.
//
//   UnitAst ast = parse_unit(u, d);
//   Sema sema = analyze(ast, cards, d);
//   sema.find("H")->common_addr == 077672      // EQUIVALENCE (H,C(26)) with COMMON C,A,B,D
//   sema.externals == {"ACCEL", "IABS"}        // order of first reference = transfer vector
//   Layout l = layout(sema, /*scratch_words=*/6);
//   l.addr["U"] == 020 (relative to BASE)     // INTRKPMC's PROGRAM ALLOCATION
//
// Rules (fortran2.md §3.2, §5.1, §5.2): type by first letter (I-N integer), 8 significant
// characters; integer 1 word, real 2 words; COMMON downward from 077777, the first name
// highest, each block ascending; EQUIVALENCE shares storage, also into COMMON. The data
// area after BASE: transfer vector (one word per external, first reference order), the
// unit's dummy slots (2 words each), the code generator's scratch (codegen.h), arrays,
// integer scalars, real scalars. Dummies are listed as DUMMY; the unit's own name is an
// ordinary variable (the FUNCTION value).
//
// Known inaccuracies: EQUIVALENCE between two local variables that are both arrays is
// allocated at the first one.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fortran/ast.h"
#include "fortran/cards.h"
#include "fortran/diagnostics.h"

namespace sds::fortran {

// The largest 920 memory (16K words): no array, COMMON or unit can be larger.
inline constexpr int kMaxUnitWords = 16384;

struct Symbol {
  enum class Kind { Variable, External, StmtFunc };
  std::string name;
  Kind kind = Kind::Variable;
  Type type = Type::Real;
  std::vector<int> dims;           // empty = scalar
  bool dummy = false;
  int dummy_index = -1;            // position in the SUBROUTINE/FUNCTION list
  bool in_common = false;
  std::uint32_t common_addr = 0;   // 077xxx address of the first word
  int first_use = 0;               // order of first appearance
  SourcePos pos;
  // EQUIVALENCE to a local: the symbol shares the storage of `equiv_root` at word offset
  Symbol* equiv_root = nullptr;
  int equiv_offset = 0;
  bool is_unit_name = false;
  bool called = false;             // External used in CALL (subroutine)
  // Words of storage; saturates at kTooManyWords (bounds whose product passes any 920
  // memory are refused by sema, kMaxUnitWords), so that no sum of them overflows.
  static constexpr int kTooManyWords = 1 << 24;
  int words() const {
    std::int64_t n = type == Type::Real ? 2 : 1;
    for (int d : dims) n = std::min<std::int64_t>(n * std::max(d, 0), kTooManyWords);
    return static_cast<int>(n);
  }
  int elem_words() const { return type == Type::Real ? 2 : 1; }
  bool array() const { return !dims.empty(); }
};

struct StmtFunc {
  Symbol* sym = nullptr;
  std::vector<std::string> dummies;
  std::vector<Type> dummy_types;
  const Stmt* stmt = nullptr;
  int first_slot = 0;              // index of its first dummy slot
};

struct Sema {
  const UnitAst* ast = nullptr;
  std::map<std::string, std::unique_ptr<Symbol>> symbols;
  std::vector<Symbol*> order;              // all variables, first appearance order
  std::vector<Symbol*> externals;          // transfer-vector order
  std::vector<Symbol*> common;             // COMMON statement order
  std::vector<Symbol*> common_listing;     // COMMON ALLOCATION order (then equivalenced)
  std::vector<Symbol*> dummies;            // SUBROUTINE/FUNCTION argument order
  std::vector<StmtFunc> stmt_funcs;
  std::uint32_t common_low = 0100000;      // lowest COMMON address used (0100000 = none)
  std::map<int, const Stmt*> labels;       // statement number -> statement
  Symbol* find(const std::string& name) const {
    auto it = symbols.find(name);
    return it == symbols.end() ? nullptr : it->second.get();
  }
  int dummy_slots() const;                 // unit dummies + statement-function dummies
};

// Resolves names and types, checks labels, DO nesting and declarations. Errors go to
// diags; the returned Sema is usable for the listing even when there are errors.
std::unique_ptr<Sema> analyze(const UnitAst& ast, Diagnostics& diags);

// The data area once the code generator knows its scratch words: BASE, the transfer
// vector, the unit's dummy slots, `scratch_words` (what the code generator reserves after
// them: the EQUIVALENCE scratch, the statement functions' slots, the temporaries), the
// local arrays, the integer scalars, the real scalars.
struct Layout {
  int tv = 0, slots = 0, temps = 0, arrays = 0, ints = 0, reals = 0, size = 0;  // BASE-relative
  std::map<const Symbol*, int> addr;       // BASE-relative address of local storage / slots
  int temp_base() const { return tv; }
};
// `scalar_order`: the order of the integer and real scalars (default: first use).
Layout layout(const Sema& sema, int scratch_words, const std::vector<const Symbol*>* scalar_order = nullptr);

// PROGRAM ALLOCATION, COMMON ALLOCATION and SUBPROGRAMS REQUIRED as the original typed
// them (fortran2.md §3.1; goldens S1, S4).
std::string allocation_listing(const Sema& sema, const Layout& l, const std::vector<const Symbol*>& program);
// The PROGRAM ALLOCATION's names when there is no code (a unit with errors): arrays,
// integer and real scalars in first-use order. The code generator has the original's.
std::vector<const Symbol*> program_allocation_order(const Sema& sema);

Type implicit_type(const std::string& name);

}  // namespace sds::fortran
