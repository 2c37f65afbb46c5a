// charset.h — the SDS 920's 6-bit internal code, card (Hollerith) codes, tape parity.
//
//   sds_to_ascii(021) == 'A'            // SDS internal code, as SIMH renders it
//   ascii_to_sds('A') == 021, ascii_to_sds(' ') == 012 (typewriter space)
//   hollerith_to_sds(0x900) == 021      // rows 12+1 = 'A' (card reader, BCD mode)
//   sds_to_hollerith(021) == 0x900      // card punch, BCD mode
//   text_to_hollerith('(') == 0x222     // IBM 026 FORTRAN: 0-4-8
//   odd_parity(001) == 001, odd_parity(003) == 0103   // paper-tape channel 7
//
// Facts: sds920.md §8 (the code table) and §7.7 (Hollerith <-> internal code);
// sds-software README §3.3 (026 FORTRAN punches) and §8 (SIMH's ASCII substitutes for
// the non-ASCII symbols: check mark '%', stop code '@', triangle '^' ...). A Hollerith
// column is 12 bits: bit 11 = row 12, bit 10 = row 11, bit 9 = row 0, bit 8 = row 1 ...
// bit 0 = row 9 (README §3.1).
//
// Known inaccuracies: whether the 920's typewriter used exactly the 930 code (case
// shift, colour shift) is unknown (sds920.md §8 [OPEN]); the 930 table is used.
#pragma once

#include <cstdint>
#include <optional>

namespace sds::io {

// Internal code -> the ASCII character SIMH prints (typewriter control codes excepted:
// the typewriter itself turns 052 into CR LF, 072 into TAB and 032 into BS).
char sds_to_ascii(unsigned code);
// ASCII key -> internal code (keyboard). Lower case is upper case. CR, TAB and BS give
// 052, 072, 032; space gives 012 (typewriter space). nullopt: no such key.
std::optional<unsigned> ascii_to_sds(char c);

inline constexpr unsigned kSdsCarriageReturn = 052;
inline constexpr unsigned kSdsTab = 072;
inline constexpr unsigned kSdsBackspace = 032;
inline constexpr unsigned kSdsBlank = 060;
inline constexpr unsigned kIllegalPunch = 0177;

// Card reader, BCD mode: one column to internal code; kIllegalPunch for a multiple
// punch that has no code (sds920.md §7.7).
unsigned hollerith_to_sds(unsigned column);
// Card punch, BCD mode: internal code to the column's punches.
unsigned sds_to_hollerith(unsigned code);
// Text decks: one ASCII character to its IBM 026 FORTRAN punches; nullopt if the
// character cannot be punched.
std::optional<unsigned> text_to_hollerith(char c);

// Paper tape: 6 data bits plus channel 7 (0100) making the frame's 7 bits odd.
unsigned odd_parity(unsigned six_bits);
// CBN bytes carry odd parity in bit 6 over bits 0-6 (README §3.1).
bool cbn_byte_ok(std::uint8_t b);
std::uint8_t cbn_byte(unsigned six_bits);

}  // namespace sds::io
