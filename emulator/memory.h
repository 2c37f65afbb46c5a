// memory.h — SDS 920 core memory: 4K to 16K words of 24 bits.
//
//   CoreMemory m(8192);      // an 8K 920, as in the memo's map ("920 CORE 0000 17777")
//   m.write(017777, 5);      // last word of the 8K
//   m.read(020000) == 0      // beyond the installed modules
//
// The 14-bit address reaches 16K words. What a 920 does on a reference to a module that
// is not installed is unknown (sds920.md §12 item 14); as SIMH does, reads give 0 and
// writes are ignored. Kept as a plain array so the CPU's hot loop indexes it directly.
#pragma once

#include <array>
#include <cstddef>

#include "emulator/word.h"

namespace sds {

class CoreMemory {
 public:
  static constexpr std::size_t kMaxWords = 16384;

  explicit CoreMemory(std::size_t words = kMaxWords) { resize(words); }

  // Installed size: 4096, 8192, 12288 or 16384 words.
  std::size_t size() const { return size_; }
  void resize(std::size_t words) {
    size_ = words > kMaxWords ? kMaxWords : words;
    for (std::size_t a = size_; a < kMaxWords; ++a) w_[a] = 0;
  }
  Word read(Word addr) const { return addr < size_ ? w_[addr] : 0; }
  // The CPU's read of a 14-bit address, without the size test: the words beyond size()
  // are kept 0 (resize clears them, write ignores them), so it equals read().
  Word fetch(Word addr) const { return w_[addr & (kMaxWords - 1)]; }
  void write(Word addr, Word v) {
    if (addr < size_) w_[addr] = v & kWordMask;
  }
  void clear() { w_.fill(0); }

 private:
  std::array<Word, kMaxWords> w_{};
  std::size_t size_ = kMaxWords;
};

}  // namespace sds
