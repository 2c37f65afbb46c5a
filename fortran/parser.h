// parser.h — phase 3: statements of one program unit to the syntax tree of ast.h.
//
//   UnitCards u = read_cards(src, d).units[0];
//   UnitAst ast = parse_unit(u, d);
//   "      GO TO (11,12,13) JB"   -> Stmt ComputedGoto, labels {11,12,13}, rhs Ref JB
//   "      IF (SENSE SWITCH 3) 146,148" -> Stmt IfSenseSwitch, number 3, labels {146,148}
//   "      DO=PDEL*(CYD+YEXH)**G2" -> an assignment to the variable DO (the memo's line)
//
// Classification follows FORTRAN II's blank-free rules (fortran2.md §3.3): a statement
// with '=' outside parentheses is an assignment unless it reads DOn[,]v=m1,m2...; else its
// leading keyword names it. Rejected like the original: IF ACCUMULATOR OVERFLOW, IF
// QUOTIENT OVERFLOW, IF DIVIDE CHECK, dimensions in COMMON (§3.3 table).
//
// Known inaccuracies: READ/WRITE (INPUT/OUTPUT) TAPE are parsed and compiled, but the
// memo does not use them and they were not checked against the original's code.
#pragma once

#include "fortran/ast.h"
#include "fortran/cards.h"
#include "fortran/diagnostics.h"

namespace sds::fortran {

UnitAst parse_unit(const UnitCards& unit, Diagnostics& diags);

}  // namespace sds::fortran
