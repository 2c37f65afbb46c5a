// charset.h — the assembler's view of the SDS internal code: BCD text, character
// constants and the 8-character names of object records.
//
//   to_sds('A') == 021        to_sds('0') == 0        to_sds(' ') == 060
//   from_sds(062) == 'S'      pack_name("SQRT") == {062505163, 060606060}  // 8 chars
//   unpack_name(02030062, 070626060) == "230SYS"
//
// The code table itself is the one of emulator/io/charset.h (sds920.md §8); this layer
// only fixes what SYMBOL's BCD means by a blank: 060, the card/printer blank, not the
// typewriter space 012. Characters that are only SIMH's stand-ins for non-ASCII symbols
// or typewriter controls ('%' check mark, '!' carriage return, ...) cannot be written in
// source text: to_sds gives nullopt for them.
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
