// lexer.h — phase 2: the blank-free statement text to tokens.
//
//   Squeezed q = squeeze(stmt);            // "Y(I)=Y(I)+H*T"
//   auto toks = tokenize(q, 0, q.s.size(), diags);
//   toks: Name Y, ( , Name I, ), =, Name Y, (, Name I, ), +, Name H, *, Name T, End
//   tokenize of "1.E-5" gives one Real token; "2**3" gives Int, Power, Int
//
// FORTRAN II ignores blanks (fortran2.md §3.1), so the statement is first squeezed
// (cards.h) and classified by its leading keyword (parser.cpp); only the pieces that are
// expressions or lists come here. Names keep all their letters; sema truncates them to
// the 8 significant characters of §3.2.
//
// Known inaccuracies: Hollerith constants (nH...) outside FORMAT are not recognised (the
// reference saw none tested, §3.3); integer constants above 8388607 are rejected here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fortran/cards.h"
#include "fortran/diagnostics.h"

namespace sds::fortran {

enum class Tok { Name, Int, Real, Plus, Minus, Star, Slash, Power, LParen, RParen, Comma, Equals, End };

struct Token {
  Tok kind = Tok::End;
  std::string text;
  SourcePos pos;
  std::int32_t ivalue = 0;   // Int
  long double rvalue = 0;    // Real
};

// Tokens of q.s[from, to), always ending with an End token (positioned after the text).
std::vector<Token> tokenize(const Squeezed& q, std::size_t from, std::size_t to, Diagnostics& diags,
                            const std::string& card);

const char* tok_name(Tok t);

}  // namespace sds::fortran
