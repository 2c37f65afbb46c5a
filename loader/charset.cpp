// charset.cpp — see charset.h.
#include "loader/charset.h"

#include <cctype>

namespace sds::loader {
namespace {

// Index = SDS internal code; '?' = no ASCII twin (fortran2.md §6).
constexpr std::string_view kCode =
    "0123456789?=':>?"   // 00-17 (012 typewriter space, 017 check mark)
    "+ABCDEFGHI?.)[<?"   // 20-37 (032 backspace, 037 stop code)
    "-JKLMNOPQR?$*];?"   // 40-57 (052 carriage return, 057 triangle)
    " /STUVWXYZ?,(?\\?"; // 60-77 (072 tab, 075 squiggle, 077 delete)

}  // namespace

std::optional<Word> to_sds(char c) {
  c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (c == '?') return std::nullopt;
  auto p = kCode.find(c);
  if (p == std::string_view::npos) return std::nullopt;
  return static_cast<Word>(p);
}

char from_sds(Word code) { return kCode[code & 077]; }

std::array<Word, 2> pack_name(std::string_view name) {
  std::array<Word, 2> w{0, 0};
  for (int i = 0; i < 8; ++i) {
    Word c = 060;
    if (static_cast<std::size_t>(i) < name.size())
      if (auto s = to_sds(name[static_cast<std::size_t>(i)])) c = *s;
    w[static_cast<std::size_t>(i / 4)] = (w[static_cast<std::size_t>(i / 4)] << 6) | c;
  }
  return w;
}

std::string unpack_name(Word w0, Word w1) {
  std::string s;
  for (Word w : {w0, w1})
    for (int sh = 18; sh >= 0; sh -= 6) s += from_sds((w >> sh) & 077);
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace sds::loader
