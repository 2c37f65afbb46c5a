// ast.h — the parsed program unit: expressions, I/O lists and statements.
//
//   "Y(I)=Y(I)+H*T"  ->  Stmt{kind Assign, lhs Ref(Y,[Ref I]),
//                              rhs Bin('+', Ref(Y,[Ref I]), Bin('*', Ref H, Ref T))}
//   "DO 105 J=1,4"   ->  Stmt{kind Do, do_end 105, do_var J, m1 Int 1, m2 Int 4}
//
// The parser fills the syntax; sema (sema.h) fills the annotations marked "sema:".
//
// Known inaccuracies: none known; the tree carries exactly what FORTRAN II can say.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fortran/diagnostics.h"

namespace sds::fortran {

enum class Type : std::uint8_t { Int, Real };

struct Symbol;

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  enum class Kind { Int, Real, Ref, Neg, Bin };
  // sema: what a Ref turned out to be
  enum class RefKind { Unresolved, Scalar, Element, WholeArray, FunctionCall, StmtFuncCall, SfDummy };
  Kind kind = Kind::Int;
  SourcePos pos;
  std::int32_t ival = 0;
  long double rval = 0;
  std::string text;               // constant text or name as written
  std::string name;               // Ref: name, 8 significant characters
  bool has_args = false;          // Ref: written with (...)
  bool paren = false;             // written in parentheses
  std::vector<ExprPtr> args;      // Ref: subscripts or actual arguments
  char op = 0;                    // Bin: + - * / and '^' for **
  ExprPtr lhs, rhs;               // Bin; Neg uses lhs
  // sema:
  Type type = Type::Real;
  RefKind ref = RefKind::Unresolved;
  Symbol* sym = nullptr;
  int sf_index = -1;              // SfDummy: which dummy of the statement function
};

struct IoItem {
  ExprPtr ref;                    // a variable, element or whole array (when !is_do)
  bool is_do = false;             // implied DO: (items, var = m1, m2[, m3])
  std::vector<IoItem> items;
  ExprPtr var, m1, m2, m3;
  SourcePos pos;
};

enum class IoKind {
  Read, Punch, Print, Type, Accept, AcceptTape, PunchTape,
  ReadInputTape, WriteOutputTape, ReadTape, WriteTape
};

struct Stmt {
  enum class Kind {
    Assign, StmtFunc, Goto, ComputedGoto, AssignedGoto, AssignLabel, ArithIf, IfSenseSwitch,
    IfSenseLight, SenseLight, Do, Continue, Pause, Stop, End, Dimension, Common, Equivalence,
    Format, Io, Rewind, Backspace, EndFile, Subroutine, Function, Call, Return, Frequency
  };
  Kind kind = Kind::Continue;
  int label = 0;
  SourcePos pos;                  // start of the statement text
  std::string card;
  ExprPtr lhs, rhs;               // Assign / StmtFunc; rhs = the IF expression / unit / index
  std::vector<int> labels;        // GO TO lists, IF branches, ASSIGN label (labels[0])
  std::vector<SourcePos> label_pos;
  int number = 0;                 // SENSE LIGHT/SWITCH n, PAUSE n, STOP n
  // DO
  int do_end = 0;
  ExprPtr do_var, m1, m2, m3;
  // DIMENSION (arrays), COMMON (names), EQUIVALENCE (groups)
  struct ArrayDecl { std::string name; std::vector<int> dims; SourcePos pos; };
  std::vector<ArrayDecl> arrays;
  std::vector<std::pair<std::string, SourcePos>> names;
  std::vector<std::vector<ExprPtr>> groups;
  // FORMAT: the text from '(' to the matching ')', blanks kept (a continued card's up to
  // column 72); the characters from the '(' to the ')' that closes it, and the cards up to
  // that ')' (parser.cpp format_close)
  std::string format_text;
  int format_cards = 1;
  std::size_t format_span = 0;
  // I/O
  IoKind io = IoKind::Read;
  int format_label = 0;
  SourcePos format_pos;
  std::vector<IoItem> items;
  // SUBROUTINE / FUNCTION / CALL / statement function
  std::string name;
  SourcePos name_pos;
  std::vector<std::pair<std::string, SourcePos>> params;
  std::vector<ExprPtr> args;
  bool executable() const {
    switch (kind) {
      case Kind::StmtFunc: case Kind::Dimension: case Kind::Common: case Kind::Equivalence:
      case Kind::Format: case Kind::Subroutine: case Kind::Function: case Kind::Frequency:
        return false;
      default: return true;
    }
  }
};

struct UnitAst {
  enum class Kind { Main, Subroutine, Function };
  Kind kind = Kind::Main;
  std::string name = "$$$$$$$$";
  std::vector<Stmt> stmts;
};

}  // namespace sds::fortran
