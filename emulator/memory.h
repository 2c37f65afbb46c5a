// memory.h — SDS 920 core memory: 4K to 16K words of 24 bits.
//
//   CoreMemory m(8192);      // an 8K 920, as in the memo's map ("920 CORE 0000 17777")
//   m.write(017777, 5);      // last word of the 8K
//   m.read(020000) == 0      // beyond the installed modules
//
// The 14-bit address reaches 16K words. What a 920 does on a reference to a module that
// is not installed is unknown (sds920.md §12 item 14); as SIMH does, reads give 0 and
// writes are ignored. Kept as a plain array so the CPU's hot loop indexes it directly.
//
// A shadow (set_shadow) is a table of one entry per word that someone derives from the
// words: every write stores the shadow's reset value (64 bits) at the start of the written
// word's entry, resize() and clear() at every entry, whoever writes (the CPU, the console,
// the loader, a device). The CPU keeps its pre-decoded instructions there (cpu.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "emulator/word.h"

namespace sds {

class CoreMemory {
 public:
  static constexpr std::size_t kMaxWords = 16384;

  explicit CoreMemory(std::size_t words = kMaxWords) { resize(words); }
  CoreMemory(const CoreMemory& o) : w_(o.w_), size_(o.size_) {}  // without the shadow
  CoreMemory& operator=(const CoreMemory& o) {
    w_ = o.w_, size_ = o.size_;
    reset_shadow();
    return *this;
  }

  // Installed size: 4096, 8192, 12288 or 16384 words.
  std::size_t size() const { return size_; }
  void resize(std::size_t words) {
    size_ = words > kMaxWords ? kMaxWords : words;
    for (std::size_t a = size_; a < kMaxWords; ++a) w_[a] = 0;
    reset_shadow();
  }
  Word read(Word addr) const { return addr < size_ ? w_[addr] : 0; }
  // The CPU's read of a 14-bit address, without the size test: the words beyond size()
  // are kept 0 (resize clears them, write ignores them), so it equals read().
  Word fetch(Word addr) const { return w_[addr & (kMaxWords - 1)]; }
  void write(Word addr, Word v) {
    if (addr < size_) {
      w_[addr] = v & kWordMask;
      if (shadow_) shadow_[addr * shadow_stride_] = shadow_reset_;
    }
  }
  void clear() {
    w_.fill(0);
    reset_shadow();
  }

  // The words themselves, for the CPU's run loops, which keep the shadow in step
  // themselves when they write (Cpu).
  Word* words() { return w_.data(); }
  const Word* words() const { return w_.data(); }

  // From now on the kMaxWords entries at `entries`, `stride` 64-bit units apart (owned by
  // the caller), follow the words; `reset` marks an entry as not derived. A copy of the
  // memory has no shadow.
  void set_shadow(std::uint64_t* entries, std::size_t stride, std::uint64_t reset) {
    shadow_ = entries, shadow_stride_ = stride, shadow_reset_ = reset;
    reset_shadow();
  }

 private:
  void reset_shadow() {
    if (shadow_)
      for (std::size_t a = 0; a < kMaxWords; ++a) shadow_[a * shadow_stride_] = shadow_reset_;
  }
  std::array<Word, kMaxWords> w_{};
  std::size_t size_ = kMaxWords;
  std::uint64_t* shadow_ = nullptr;
  std::size_t shadow_stride_ = 1;
  std::uint64_t shadow_reset_ = 0;
};

}  // namespace sds
