// image.h — a linked memory image: what `sds920 link` writes and `sds920 run` loads,
// and its two punched forms (self-loading paper tape, self-loading card deck).
//
//   Image im(8192);  im.set(01000, 07600200);  im.start = 01000;
//   write_image(im)        == "SDSIMG 1\nMEMORY 8192\nSTART 01000\nBLOCK 01000 1\n07600200\nEND\n"
//   punch_tape(im).bytes   -> SIMH .ptp: 10 blank frames, the 8-word bootstrap of
//                             sds920.md §9.2 that reads a 10-word loader, the records
//                             (01000, 1 word), the end record, 10 blank frames
//   punch_deck(im).bytes   -> CBN deck: a boot card for the card fill, data cards, a
//                             transfer card (docs/OBJECT-FORMAT.md §4)
//   load_image(im, cpu)    -> memory written, cpu.regs().p == 01000
//
// The formats are specified in docs/OBJECT-FORMAT.md.
//
// Known inaccuracies: the loaders stay in core where they ran (10 words for the tape, 14
// for the deck, in the highest words no record loads, usually COMMON); the card
// loader's handshake (SKS 012006 before each EOM 03606) follows the Rector loaders
// (sds-software README §4) but is not checked against a real 920 card reader.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "emulator/cpu.h"

namespace sds::loader {

struct Image {
  explicit Image(std::size_t memory = 8192) : memory_words(memory) {}
  std::size_t memory_words;
  std::vector<Word> words = std::vector<Word>(CoreMemory::kMaxWords, 0);
  std::vector<bool> loaded = std::vector<bool>(CoreMemory::kMaxWords, false);
  std::optional<Word> start;

  void set(Word addr, Word v) {
    words[addr & kAddrMask] = v & kWordMask;
    loaded[addr & kAddrMask] = true;
  }
  std::size_t count() const;
  // Runs of loaded words: {first address, length}.
  std::vector<std::pair<Word, Word>> blocks() const;
};

std::string write_image(const Image& im);
struct ImageReadResult {
  std::optional<Image> image;
  std::string error;  // "file:line: message"
};
ImageReadResult read_image(std::string_view text, const std::string& filename);
bool looks_like_image(std::string_view text);

struct Punched {
  std::vector<std::uint8_t> bytes;
  std::string error;  // non-empty: could not punch
};
// SIMH paper-tape file: frames of 6 bits with odd parity in 0100 (sds920.md §11.4).
Punched punch_tape(const Image& im);
// Reads back a tape of the §9.2 bootstrap form (for `load FILE.ptp` and tests).
ImageReadResult read_tape(const std::vector<std::uint8_t>& bytes, const std::string& filename,
                          std::size_t memory = 8192);
// SIMH CBN card deck that boots through the card fill (sds-software README §3-4).
Punched punch_deck(const Image& im);
// Reads back a deck punched by punch_deck (its data cards' unloaded words come back as 0).
ImageReadResult read_deck(const std::vector<std::uint8_t>& bytes, const std::string& filename,
                          std::size_t memory = 8192);

// Writes the loaded words into the CPU's memory (resized to the image's) and sets P.
void load_image(const Image& im, Cpu& cpu);

}  // namespace sds::loader
