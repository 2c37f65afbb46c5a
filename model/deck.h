// deck.h — the gasifier's parameter card deck, in the layout of the memo's statement 105:
//   READ 505,C(12),(C(I),I=15,35),AB,AC,AD,CYB,CYC,CYD,W,YOML,VREC,XK1,XK2,XK4,XK5
//   505 FORMAT(F12.6/6F12.6/5F12.6/6F12.6/4F12.6/6F12.6/3F12.6/4F12.6)
//
// Example (model/data/appendix-e.deck, the memo's Appendix E data with W = 23.57):
//   Deck d = read_deck_file("model/data/appendix-e.deck");
//   d.C[12] == 60.0 (PBREF);  d.C[26] == 0.00005 (H);  d.W == 23.57
//
// Card rules (FORTRAN II input, fortran2.md §3.5): eight cards of 1,6,5,6,4,6,3,4 fields,
// each field 12 columns wide; a blank field is zero; a field without a decimal point has
// six implied decimals (F12.6); a comma ends a field early (as the operator types
// "3,150.,"), so "60.,", "3.27,4.48,..." also work. Lines starting with '#' are not cards
// (comments about the deck); they are not a 1965 feature.
//
// Known inaccuracies: E-format exponents inside F fields are accepted as the run-time's
// CONSCN does, but columns beyond 72 are an error here rather than ignored.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sds::model {

struct Deck {
  std::array<double, 61> C{};  // COMMON C(1..60); the deck fills C(12) and C(15..35)
  double AB = 0, AC = 0, AD = 0, CYB = 0, CYC = 0, CYD = 0;  // areas, clearances
  double W = 0, YOML = 0, VREC = 0;                          // weight, OML, receiver
  double XK1 = 0, XK2 = 0, XK4 = 0, XK5 = 0;                 // constants of §3.3
  std::string source;  // where it was read from, for messages
};

// Parses a deck; `where` names the source in messages ("file:line: ...").
Deck parse_deck(const std::string& text, const std::string& where);
Deck read_deck_file(const std::string& path);

// The memo's Appendix E deck as typed back in the transcript's "1/" dump (W = 23.57).
Deck appendix_e_deck();

// Statement 510's typeout of a deck (the "1/" dump, switch 3 set), one string per line.
std::vector<std::string> format_deck_dump(const Deck& d);

}  // namespace sds::model
