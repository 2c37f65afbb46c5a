// charset.h — SDS internal 6-bit character code <-> ASCII, for BCD, character constants
// and the names in object records.
//
//   to_sds('A') == 021        to_sds('0') == 0        to_sds(' ') == 060
//   from_sds(062) == 'S'      pack_name("SQRT") == {062505163, 060606060}  // 8 chars
//   unpack_name(02030062, 070626060) == "230SYS"
//
// Code table: ../shared/reference/fortran2.md §6 (SDS 930 internal code, SIMH sds_sys.c
// "per 930 Ref Man Appendix A"). Blank is 060 (the card/printer blank SYMBOL's BCD uses),
// not the typewriter space 012.
//
// Known inaccuracies: characters with no printable ASCII twin (check mark 017, stop code
// 037, triangle 057, squiggle 075, delete 077, carriage return 052, tab 072) map to '?'
// when decoded and cannot be written in source text.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "emulator/word.h"

namespace sds::loader {

// SDS internal code of an ASCII character (lower case as upper), or nullopt.
std::optional<Word> to_sds(char c);
// ASCII of an SDS internal code; '?' when it has none.
char from_sds(Word code);
// Eight characters, blank-padded, in two words (first character in bits 0-5).
std::array<Word, 2> pack_name(std::string_view name);
// The name in two words, trailing blanks removed.
std::string unpack_name(Word w0, Word w1);

}  // namespace sds::loader
