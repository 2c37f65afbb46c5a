// text.h — the small text helpers every layer uses (header-only, the lowest layer):
// blanks trimmed, case folded, octal numbers written and read.
//
//   text::trim("  LDA 0100 \t\r\n") == "LDA 0100"
//   text::trim_blanks(" x\r\t") == "x\r"     (blanks and tabs only: a typed line's other characters are its own)
//   text::without_cr("A\r\nB\r\n") == "A\nB\n"   (a typewriter's paper as text lines)
//   text::upper("lda") == "LDA";  text::lower("CR") == "cr"
//   text::octal_number(0100) == "0100";  text::octal_number(-3) == "-03";  text::octal_number(0) == "0"
//   text::octal_digits(0100) == "100"
//   text::parse_octal("02730") == 02730;  text::parse_octal("8") == std::nullopt
//   text::parse_decimal("12") == 12
// (octal(v, digits) with leading zeros is emulator/word.h's.)
//
// Known inaccuracies: none known; ASCII only (the SDS character sets are io/charset.h's).
#pragma once

#include <cctype>
#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace sds::text {

inline bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

inline std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

inline std::string without_cr(std::string_view s) {
  std::string r;
  r.reserve(s.size());
  for (char c : s)
    if (c != '\r') r += c;
  return r;
}

inline std::string upper(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return r;
}

inline std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

// The digits alone, no leading zero: 0100 -> "100", 0 -> "0".
inline std::string octal_digits(std::uint64_t v) {
  std::string s;
  do s.insert(s.begin(), static_cast<char>('0' + (v & 7))), v >>= 3;
  while (v);
  return s;
}

// As an octal constant is written in SYMBOL and C: a leading 0 (but "0" for zero), a
// minus sign before it.
inline std::string octal_number(std::int64_t v) {
  if (v < 0) return "-" + octal_number(-v);
  return v == 0 ? "0" : "0" + octal_digits(static_cast<std::uint64_t>(v));
}

inline std::optional<std::uint64_t> parse_octal(std::string_view s) {
  std::uint64_t v = 0;
  if (s.empty()) return std::nullopt;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 8);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

inline std::optional<std::uint64_t> parse_decimal(std::string_view s) {
  std::uint64_t v = 0;
  if (s.empty()) return std::nullopt;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 10);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace sds::text
