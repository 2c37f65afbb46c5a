// word.h — the SDS 900-series 24-bit word, SDS bit numbering, octal text.
//
//   Word w = 07600200;            // LDA 200
//   field(w, 3, 8)  == 076        // opcode: SDS bits 3..8 (bit 0 is the MSB)
//   bit(w, 9)       == false      // not indirect
//   octal(w)        == "07600200" // eight digits, as the 920 console lights read
//   to_signed(077777777) == -1
//
// SDS numbers bits from the left: bit 0 is the sign (value 1 << 23), bit 23 the least
// significant (reference sds920.md, header). Every helper here takes SDS bit numbers so
// that code reads like the manual.
#pragma once

#include <cstdint>
#include <string>

namespace sds {

using Word = std::uint32_t;   // always kept to 24 bits
using Cycle = std::uint64_t;  // memory cycles since power-on

inline constexpr Word kWordMask = 077777777;
inline constexpr Word kSign = 040000000;       // bit 0
inline constexpr Word kAddrMask = 037777;      // bits 10-23, 14-bit address
inline constexpr Word kIndexBit = 020000000;   // bit 1, X tag
inline constexpr Word kPopBit = 010000000;     // bit 2, programmed operator
inline constexpr Word kIndirectBit = 040000;   // bit 9

// Value of SDS bit n in a 24-bit word.
constexpr Word bit_value(int n) { return Word{1} << (23 - n); }
constexpr bool bit(Word w, int n) { return (w & bit_value(n)) != 0; }
// Bits first..last (SDS numbering, first <= last) as an unsigned number.
constexpr Word field(Word w, int first, int last) {
  return (w >> (23 - last)) & ((Word{1} << (last - first + 1)) - 1);
}
constexpr Word opcode_of(Word w) { return field(w, 3, 8); }
constexpr std::int32_t to_signed(Word w) {
  w &= kWordMask;
  return (w & kSign) ? static_cast<std::int32_t>(w) - (1 << 24) : static_cast<std::int32_t>(w);
}
constexpr Word from_signed(std::int64_t v) { return static_cast<Word>(v) & kWordMask; }
constexpr Word negate(Word w) { return (~w + 1) & kWordMask; }

// Octal text with a fixed number of digits: octal(5, 5) == "00005".
std::string octal(std::uint64_t v, int digits = 8);

}  // namespace sds
