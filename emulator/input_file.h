// input_file.h — every file the project reads whole (sources, card decks, paper tapes,
// object files and images, console scripts, operator procedures, model decks, saved
// states) is read through read_input_file under a named size limit, so that no input
// can make the process's resident size grow without bound (docs/LIMITS.md). A file
// beyond its limit, or one without an end (/dev/zero), is an error naming the file and
// the limit; nothing of it is used.
//
//   std::ifstream in("deck.cbn", std::ios::binary);   // (the caller says when it cannot open)
//   std::string text, e;
//   if (!read_limited(in, "deck.cbn", kMaxDeckBytes, "card deck", text, e)) ...
//   // e == "deck.cbn: card deck larger than 16777216 bytes (the limit kMaxDeckBytes,
//   //        docs/LIMITS.md)"
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace sds {

// Sources (FORTRAN, assembly), console scripts, operator procedures, model decks,
// saved states: 4 MiB, some 50,000 cards of 80 columns (the 920 has 16,384 words).
inline constexpr std::uintmax_t kMaxSourceBytes = std::uintmax_t{4} << 20;
// Card decks (CBN: 160 bytes a card, so 100,000 cards), paper tapes, object files and
// memory images: 16 MiB.
inline constexpr std::uintmax_t kMaxDeckBytes = std::uintmax_t{16} << 20;

// A line of a console script, of the console's keyboard or of a keyboard file: 64 KiB.
inline constexpr std::size_t kMaxLineBytes = std::size_t{64} << 10;

// Reads one line (without its '\n') of at most `max` characters. End: nothing was left;
// TooLong: the line goes on beyond `max` (the rest of it stays unread).
enum class LineRead { Ok, End, TooLong };
LineRead read_line_limited(std::istream& in, std::string& line, std::size_t max = kMaxLineBytes);

// Reads the rest of `in` (the file `path`, opened) into `data`; false with `error`
// ("PATH: card deck larger than N bytes (the limit ...)", "PATH: cannot read") otherwise. `what` names the
// kind of file ("card deck", "source").
bool read_limited(std::istream& in, const std::string& path, std::uintmax_t limit, const char* what,
                  std::string& data, std::string& error);

// The limit's name for a limit (kMaxSourceBytes or kMaxDeckBytes).
const char* input_limit_name(std::uintmax_t limit);

}  // namespace sds
