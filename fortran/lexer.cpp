// lexer.cpp — phase 2 of the FORTRAN compiler: blank-free text to tokens.
//
//   tokenize of "X=.5E+2**I" -> Name X, =, Real 50.0, **, Name I, End
//
// Known inaccuracies: as lexer.h (no Hollerith constants outside FORMAT).
#include "fortran/lexer.h"

#include <cctype>
#include <cstdlib>

namespace sds::fortran {

namespace {
bool digit(char c) { return c >= '0' && c <= '9'; }
bool letter(char c) { return c >= 'A' && c <= 'Z'; }
}  // namespace

const char* tok_name(Tok t) {
  switch (t) {
    case Tok::Name: return "a name";
    case Tok::Int: return "an integer constant";
    case Tok::Real: return "a real constant";
    case Tok::Plus: return "'+'";
    case Tok::Minus: return "'-'";
    case Tok::Star: return "'*'";
    case Tok::Slash: return "'/'";
    case Tok::Power: return "'**'";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::Comma: return "','";
    case Tok::Equals: return "'='";
    case Tok::End: return "the end of the statement";
  }
  return "?";
}

std::vector<Token> tokenize(const Squeezed& q, std::size_t from, std::size_t to, Diagnostics& diags,
                            const std::string& card) {
  std::vector<Token> out;
  const std::string& s = q.s;
  std::size_t i = from;
  while (i < to) {
    Token t;
    t.pos = q.at(i);
    char c = s[i];
    if (letter(c)) {
      std::size_t j = i;
      while (j < to && (letter(s[j]) || digit(s[j]))) ++j;
      t.kind = Tok::Name;
      t.text = s.substr(i, j - i);
      i = j;
    } else if (digit(c) || (c == '.' && i + 1 < to && digit(s[i + 1]))) {
      std::size_t j = i;
      while (j < to && digit(s[j])) ++j;
      bool real = false;
      if (j < to && s[j] == '.') {
        real = true;
        ++j;
        while (j < to && digit(s[j])) ++j;
      }
      // exponent: E, optional sign, digits (1.E-5, 2.5E3, .5E+2)
      if (j < to && s[j] == 'E') {
        std::size_t k = j + 1;
        if (k < to && (s[k] == '+' || s[k] == '-')) ++k;
        if (k < to && digit(s[k])) {
          while (k < to && digit(s[k])) ++k;
          real = true;
          j = k;
        }
      }
      t.text = s.substr(i, j - i);
      if (real) {
        t.kind = Tok::Real;
        t.rvalue = std::strtold(t.text.c_str(), nullptr);
      } else {
        t.kind = Tok::Int;
        long long v = 0;
        bool big = false;
        for (char d : t.text) {  // stops at the first digit past the limit: 20 digits do not overflow
          v = v * 10 + (d - '0');
          if (v > 8388607) {
            big = true;
            break;
          }
        }
        if (big) diags.error(t.pos, "integer constant " + t.text + " is larger than 8388607", card);
        t.ivalue = static_cast<std::int32_t>(big ? 0 : v);
      }
      i = j;
    } else {
      ++i;
      switch (c) {
        case '+': t.kind = Tok::Plus; break;
        case '-': t.kind = Tok::Minus; break;
        case '*':
          if (i < to && s[i] == '*') {
            ++i;
            t.kind = Tok::Power;
          } else {
            t.kind = Tok::Star;
          }
          break;
        case '/': t.kind = Tok::Slash; break;
        case '(': t.kind = Tok::LParen; break;
        case ')': t.kind = Tok::RParen; break;
        case ',': t.kind = Tok::Comma; break;
        case '=': t.kind = Tok::Equals; break;
        default:
          diags.error(t.pos, std::string("character '") + c + "' is not allowed here", card);
          continue;
      }
      t.text = std::string(1, c);
    }
    out.push_back(std::move(t));
  }
  Token end;
  end.kind = Tok::End;
  end.pos = to > from ? SourcePos{q.at(to - 1).line, q.at(to - 1).col + 1} : q.at(from);
  out.push_back(end);
  return out;
}

}  // namespace sds::fortran
