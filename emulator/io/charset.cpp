// charset.cpp — see charset.h.
#include "emulator/io/charset.h"

#include <bit>
#include <cctype>

namespace sds::io {
namespace {

// The 930 Reference Manual table in SIMH's ASCII rendering (sds-software README §8):
// index = internal code. 032/052/072 are the typewriter's BS/CR/TAB; on the printer
// SIMH shows them as '?', '!', '?'.
constexpr char kToAscii[65] =
    "0123456789 =':>%"    // 00-17
    "+ABCDEFGHI?.)[<@"    // 20-37
    "-JKLMNOPQR!$*];^"    // 40-57
    " /STUVWXYZ?,(~\\#";  // 60-77

constexpr unsigned row(int r) {  // Hollerith row (12, 11, 0..9) -> column bit
  return r == 12 ? 0x800u : r == 11 ? 0x400u : 1u << (9 - r);
}

}  // namespace

char sds_to_ascii(unsigned code) { return kToAscii[code & 077]; }

std::optional<unsigned> ascii_to_sds(char c) {
  switch (c) {
    case '\r': case '\n': return kSdsCarriageReturn;
    case '\t': return kSdsTab;
    case '\b': return kSdsBackspace;
    case ' ': return 012;
    default: break;
  }
  const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (unsigned i = 0; i < 64; ++i) {
    if (i == 012 || i == 060 || i == 032 || i == 052 || i == 072) continue;
    if (kToAscii[i] == u) return i;
  }
  return std::nullopt;
}

unsigned hollerith_to_sds(unsigned col) {
  col &= 07777;
  unsigned code = 0;
  const unsigned digits = col & 0x1ff;  // rows 1-9
  switch (col & 0xe00) {                // zones 12, 11, 0
    case 0x000: if (!digits) return kSdsBlank; code = 000; break;
    case 0x200: if (!digits) return 000; code = 060; break;   // 0 alone is the digit 0
    case 0x400: code = 040; break;
    case 0x600: code = 052; break;                             // 11-0
    case 0x800: code = 020; break;
    case 0xa00: code = 032; break;                             // 12-0
    default: return kIllegalPunch;
  }
  unsigned d = digits;
  if (d & row(8)) code += 010, d &= ~row(8);
  if (d == 0) return code;
  if (std::popcount(d) != 1) return kIllegalPunch;
  for (int r = 1; r <= 9; ++r)
    if (d == row(r)) return code + static_cast<unsigned>(r);
  return kIllegalPunch;
}

unsigned sds_to_hollerith(unsigned code) {
  code &= 077;
  if (code == 000) return row(0);
  if (code == kSdsBlank) return 0;
  unsigned col = 0;
  switch (code & 060) {
    case 020: col = row(12); break;
    case 040: col = row(11); break;
    case 060: col = row(0); break;
    default: break;
  }
  unsigned d = code & 017;
  if (d > 9) col |= row(8), d -= 8;
  if (d) col |= row(static_cast<int>(d));
  return col;
}

std::optional<unsigned> text_to_hollerith(char c) {
  const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (u >= '1' && u <= '9') return row(u - '0');
  if (u == '0') return row(0);
  if (u >= 'A' && u <= 'I') return row(12) | row(u - 'A' + 1);
  if (u >= 'J' && u <= 'R') return row(11) | row(u - 'J' + 1);
  if (u >= 'S' && u <= 'Z') return row(0) | row(u - 'S' + 2);
  switch (u) {
    case ' ': return 0u;
    case '+': case '&': return row(12);
    case '-': return row(11);
    case '/': return row(0) | row(1);
    case '=': return row(3) | row(8);
    case '\'': return row(4) | row(8);
    case ':': return row(5) | row(8);
    case '>': return row(6) | row(8);
    case '"': return row(7) | row(8);
    case '.': return row(12) | row(3) | row(8);
    case ')': return row(12) | row(4) | row(8);
    case '[': return row(12) | row(5) | row(8);
    case '<': return row(12) | row(6) | row(8);
    case '$': return row(11) | row(3) | row(8);
    case '*': return row(11) | row(4) | row(8);
    case ']': return row(11) | row(5) | row(8);
    case ';': return row(11) | row(6) | row(8);
    case ',': return row(0) | row(3) | row(8);
    case '(': case '%': return row(0) | row(4) | row(8);
    case '\\': return row(0) | row(6) | row(8);
    default: return std::nullopt;
  }
}

unsigned odd_parity(unsigned six) {
  six &= 077;
  return (std::popcount(six) & 1) ? six : (six | 0100);
}

bool cbn_byte_ok(std::uint8_t b) { return (std::popcount(static_cast<unsigned>(b & 0177)) & 1) == 1; }

std::uint8_t cbn_byte(unsigned six) { return static_cast<std::uint8_t>(odd_parity(six)); }

}  // namespace sds::io
