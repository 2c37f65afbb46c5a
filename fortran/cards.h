// cards.h — phase 1: card images to statements, and the deck split into program units.
//
//   auto deck = read_cards("  15  R = 0.0 - 0.5 * B/A\n      END\n", diags);
//   deck.units[0].statements[0].label == 15
//   deck.units[0].statements[0].text  == "R = 0.0 - 0.5 * B/A"   (columns 7-72, raw)
//   deck.units[0].cards.size() == 2        // every card is listed, numbered from 1 per unit
//
// Card format (fortran2.md §3.1): C in column 1 = comment; columns 1-5 statement number;
// column 6 non-blank and not 0 = continuation (the memo punches digits 1-8 there);
// columns 7-72 the statement; columns 73-80 identification, ignored (the memo's X, T1,
// VS codes). A TAB in columns 1-6 skips to column 7 (cards typed on a terminal). A unit
// ends with its END statement; the original compiler read one unit per RUN.
// A statement has at most kMaxContinuationCards continuation cards: the original compiler
// marks the eleventh card of a statement and types OVERFLOW (measured with `sds920 fortran
// --digitek`: 9 continuations compile, 10 do not). The limit also bounds how deeply an
// expression can nest (10 cards of 66 columns), so the recursive parser's depth.
//
// Known inaccuracies: a card with a non-digit in columns 1-5 is an error here; the
// original's reaction is unknown. Blank cards are listed and otherwise ignored.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fortran/diagnostics.h"

namespace sds::fortran {

inline constexpr int kMaxContinuationCards = 9;

struct Card {
  int line = 0;       // line in the source file
  std::string text;   // columns 1-72, tabs expanded, trailing blanks removed
};

struct Statement {
  int label = 0;                  // 0 = none
  SourcePos label_pos;
  std::string text;               // columns 7-72 of the first card and its continuations
  std::vector<SourcePos> pos;     // where each character of `text` came from
  int line = 0;                   // line of the first card
  std::string card;               // first card's text, for diagnostics
  std::string card_of(SourcePos p) const;  // the card at p.line (for caret display)
  std::vector<std::pair<int, std::string>> cards;  // (line, text) of all its cards
};

struct UnitCards {
  std::vector<Card> cards;            // every card, comments included, for the listing
  std::vector<Statement> statements;  // the last one is END unless the deck ended early
  bool has_end = false;
};

struct Deck {
  std::vector<UnitCards> units;
};

// Splits `source` (one card per line) into units and statements. Errors (bad label
// field, continuation without a statement, missing END) go to `diags`.
Deck read_cards(std::string_view source, Diagnostics& diags);

// Statement text with blanks removed, as FORTRAN II scans it, and where each character
// came from. Upper-cased.
struct Squeezed {
  std::string s;
  std::vector<SourcePos> pos;
  SourcePos at(std::size_t i) const { return i < pos.size() ? pos[i] : (pos.empty() ? SourcePos{} : SourcePos{pos.back().line, pos.back().col + 1}); }
};
Squeezed squeeze(const Statement& st);

}  // namespace sds::fortran
