// card_source.h — a reader of FORTRAN II card source for the listing checks.
//
//   auto deck = read_deck(text, "main.f", {"X", "T1"});
//   deck.units[0].name == "$$$$$$$$";  deck.units[1].name == "INTRKPMC"
//   deck.errors == {"main.f:12: label field 'A12' is not numeric"}   // when it is not
//   auto refs = label_references(deck.units[0]);      // every GO TO/IF/DO/ASSIGN/FORMAT use
//
// Card layout (fortran2.md §3.1, the memo's listings): C in column 1 = comment; columns
// 1-5 statement label (digits), column 6 continuation (blank or 0 = first card, the memo
// numbers continuations 1, 2, 3 ...), columns 7-72 statement, columns 73-80 the memo's
// identification codes (X, T1, T2, T3, VS). Blanks are not significant in statements, so
// statements are classified on their text with blanks removed (outside $...$ FORMAT text
// nothing depends on blanks).
//
// Known inaccuracies: only the statement forms of fortran2.md §3.3 that the memo's program
// and the lab routines use are classified (no READ INPUT TAPE, FREQUENCY, statement
// functions); Hollerith nH fields are not recognised inside FORMAT (the memo uses $...$).
#pragma once

#include <set>
#include <string>
#include <vector>

namespace sds::listings_test {

enum class Kind {
  Comment,
  Format,
  Declaration,  // DIMENSION, COMMON, EQUIVALENCE
  Header,       // SUBROUTINE, FUNCTION
  Executable,
  End,
};

struct Statement {
  int line = 0;              // line of the first card
  std::string label;         // digits of columns 1-5, no blanks; empty when none
  std::string text;          // columns 7-72 of all its cards, joined
  std::string squeezed;      // text without blanks (FORMAT text too)
  std::string ident;         // columns 73-80 of the first card, trimmed
  Kind kind = Kind::Executable;
};

struct Unit {
  std::string name;          // "$$$$$$$$" for the main program
  bool function = false;
  std::vector<std::string> dummies;
  std::vector<Statement> statements;
  std::string file;
};

struct Deck {
  std::vector<Unit> units;
  std::vector<std::string> errors;  // "file:line: message"
};

// Reads one file of card images. Identification codes other than `idents` in columns
// 73-80 are errors (that is how a statement running past column 72 shows).
Deck read_deck(const std::string& text, const std::string& file,
               const std::set<std::string>& idents);

enum class RefKind { Control, Format, DoEnd, Assign };
struct LabelRef {
  std::string label;
  RefKind kind;
  int line;
};
// Every statement label a unit refers to; unrecognised statements go to `errors`.
std::vector<LabelRef> label_references(const Unit& u, std::vector<std::string>& errors);

// Names in the order the compiler first meets them in the unit's executable statements
// (assignment left side first), with whether each is followed by '(' at its first use.
struct NameUse {
  std::string name;
  bool call;       // CALL name
  bool paren;      // name( ... )
};
std::vector<NameUse> names_in_order(const Unit& u);

// DIMENSION entries in order: name and element count.
std::vector<std::pair<std::string, int>> dimensions(const Unit& u);
// COMMON names in order.
std::vector<std::string> common_names(const Unit& u);
// EQUIVALENCE pairs (name, array, 1-based element), e.g. (PB, C, 1).
struct Equivalence {
  std::string name;
  std::string array;
  int element;
};
std::vector<Equivalence> equivalences(const Unit& u);

// FORMAT text between the outer parentheses -> records of field widths
// ("F12.6/6F12.6" -> {{12}, {12,12,12,12,12,12}}); only I, F, E, X fields and '/'.
std::vector<std::vector<std::pair<char, int>>> format_records(const std::string& squeezed_format);

}  // namespace sds::listings_test
