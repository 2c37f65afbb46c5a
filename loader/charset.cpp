// charset.cpp — see charset.h. The table is emulator/io/charset's.
#include "loader/charset.h"

#include <cctype>

#include "emulator/io/charset.h"

namespace sds::loader {
namespace {

// Codes whose ASCII form in the I/O table is a stand-in, not the character itself:
// typewriter space/backspace/CR/tab, check mark, stop code, triangle, squiggle, delete.
constexpr bool stand_in(unsigned code) {
  switch (code) {
    case 012: case 017: case 032: case 037: case 052: case 057: case 072: case 075: case 077:
      return true;
    default:
      return false;
  }
}

}  // namespace

std::optional<Word> to_sds(char c) {
  if (c == ' ') return Word{io::kSdsBlank};
  auto code = io::ascii_to_sds(c);
  if (!code || stand_in(*code) || std::isspace(static_cast<unsigned char>(c))) return std::nullopt;
  return static_cast<Word>(*code);
}

char from_sds(Word code) { return stand_in(code & 077) ? '?' : io::sds_to_ascii(code & 077); }

std::array<Word, 2> pack_name(std::string_view name) {
  std::array<Word, 2> w{0, 0};
  for (std::size_t i = 0; i < 8; ++i) {
    Word c = io::kSdsBlank;
    if (i < name.size())
      if (auto s = to_sds(name[i])) c = *s;
    w[i / 4] = (w[i / 4] << 6) | c;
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
