// image.cpp — see image.h; formats in docs/OBJECT-FORMAT.md.
#include "loader/image.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <sstream>

#include "loader/sds_binary.h"

namespace sds::loader {

std::size_t Image::count() const {
  std::size_t n = 0;
  for (std::size_t a = 0; a < memory_words && a < loaded.size(); ++a) n += loaded[a];
  return n;
}

std::vector<std::pair<Word, Word>> Image::blocks() const {
  std::vector<std::pair<Word, Word>> b;
  for (std::size_t a = 0; a < loaded.size();) {
    if (!loaded[a]) {
      ++a;
      continue;
    }
    std::size_t e = a;
    while (e < loaded.size() && loaded[e]) ++e;
    b.push_back({static_cast<Word>(a), static_cast<Word>(e - a)});
    a = e;
  }
  return b;
}

std::string write_image(const Image& im) {
  std::ostringstream o;
  o << "SDSIMG 1\nMEMORY " << im.memory_words << "\n";
  if (im.start) o << "START " << octal(*im.start, 5) << "\n";
  for (auto [a, n] : im.blocks()) {
    o << "BLOCK " << octal(a, 5) << ' ' << n << "\n";
    for (Word i = 0; i < n; ++i) o << octal(im.words[a + i]) << ((i % 8 == 7 || i + 1 == n) ? "\n" : " ");
  }
  o << "END\n";
  return o.str();
}

bool looks_like_image(std::string_view text) { return text.substr(0, 7) == "SDSIMG "; }

namespace {
bool number(std::string_view s, unsigned long& v, int base) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, base);
  return ec == std::errc() && p == s.data() + s.size();
}
}  // namespace

ImageReadResult read_image(std::string_view text, const std::string& filename) {
  ImageReadResult r;
  std::istringstream in{std::string(text)};
  std::string line;
  int no = 0;
  auto fail = [&](const std::string& m) {
    r.image.reset();
    r.error = filename + ":" + std::to_string(no) + ": " + m;
    return r;
  };
  Image im;
  bool header = false, end = false;
  Word addr = 0;
  unsigned long pending = 0;  // words still expected in the current BLOCK
  while (std::getline(in, line)) {
    ++no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::vector<std::string> f;
    for (std::string w; ls >> w;) f.push_back(w);
    if (f.empty()) continue;
    if (!header) {
      if (f.size() != 2 || f[0] != "SDSIMG" || f[1] != "1") return fail("not an image file (no SDSIMG 1 header)");
      header = true;
      continue;
    }
    if (end) return fail("text after END");
    unsigned long v = 0, n = 0;
    if (pending) {
      for (const std::string& w : f) {
        if (!pending) return fail("more words than the BLOCK count");
        if (!number(w, v, 8) || v > kWordMask) return fail("bad octal word '" + w + "'");
        if (addr >= im.memory_words) return fail("word at " + octal(addr, 5) + " beyond the memory size");
        im.set(addr++, static_cast<Word>(v));
        --pending;
      }
      continue;
    }
    if (f[0] == "MEMORY") {
      if (f.size() != 2 || !number(f[1], v, 10) || (v != 4096 && v != 8192 && v != 12288 && v != 16384))
        return fail("MEMORY must be 4096, 8192, 12288 or 16384");
      im.memory_words = v;
    } else if (f[0] == "START") {
      if (f.size() != 2 || !number(f[1], v, 8) || v > kAddrMask) return fail("START needs an octal address");
      im.start = static_cast<Word>(v);
    } else if (f[0] == "BLOCK") {
      if (f.size() != 3 || !number(f[1], v, 8) || !number(f[2], n, 10) || n == 0 || v + n > CoreMemory::kMaxWords)
        return fail("BLOCK needs an octal address and a decimal count inside 16K");
      addr = static_cast<Word>(v);
      pending = n;
    } else if (f[0] == "END") {
      end = true;
    } else {
      return fail("unknown record " + f[0]);
    }
  }
  if (!header) return fail("empty image file");
  if (pending) return fail("BLOCK ends early (" + std::to_string(pending) + " words missing)");
  if (!end) return fail("no END record");
  r.image = std::move(im);
  return r;
}

// ------------------------------------------------------------------------- paper tape

namespace {

std::uint8_t frame(Word six) {
  six &= 077;
  return static_cast<std::uint8_t>(six | ((std::popcount(six) % 2) ? 0 : 0100));
}

void put_word(std::vector<std::uint8_t>& out, Word w) {
  for (int s = 18; s >= 0; s -= 6) out.push_back(frame(w >> s));
}

// Instruction words built from the one ISA table.
Word op(std::string_view mnemonic, Word address = 0) { return isa::find(mnemonic)->word | (address & kAddrMask); }

}  // namespace

namespace {

// Runs of words to load: the loaded blocks, joined across gaps shorter than a record's
// two-word head (the gap then loads as 0).
std::vector<std::pair<Word, Word>> records_of(const Image& im) {
  std::vector<std::pair<Word, Word>> r;
  for (auto [a, n] : im.blocks()) {
    if (!r.empty() && a - (r.back().first + r.back().second) <= 2) r.back().second = a + n - r.back().first;
    else r.push_back({a, n});
  }
  return r;
}

// The highest `size` words at or above 00012 that no record touches: where a loader
// runs while the records are read.
std::optional<Word> free_run(const Image& im, const std::vector<std::pair<Word, Word>>& records, Word size) {
  for (Word l = static_cast<Word>(im.memory_words) - size; l >= 012; --l) {
    bool clear = true;
    for (auto [a, n] : records)
      if (a < l + size && l < a + n) {
        clear = false;
        break;
      }
    if (clear) return l;
  }
  return std::nullopt;
}

constexpr Word kTapeLoaderWords = 10;

// The tape's second-stage loader at L (docs/OBJECT-FORMAT.md §4).
std::array<Word, kTapeLoaderWords> tape_loader(Word L) {
  return {
      op("WIM", L + 3),        // L:   a record's store word (WIM a+n,2) or the end's BRU L+7
      op("WIM", L + 6),        // L+1: its count -n, or at the end the transfer word
      op("LDX", L + 6),        // L+2: X = -n
      0,                       // L+3: executed: stores the record's n words at a .. a+n-1
      op("BRX", L + 3),        // L+4
      op("BRU", L),            // L+5: the next record
      0,                       // L+6: count / transfer
      isa::find("BRTW")->word, // L+7: SKS 21000: skip when the tape has ended (W not busy)
      op("BRU", L + 7),        // L+8
      op("BRU", L + 6),        // L+9: BRU start, or HLT
  };
}

}  // namespace

Punched punch_tape(const Image& im) {
  const auto records = records_of(im);
  if (records.empty()) return {{}, "image is empty"};
  const auto loader = free_run(im, records, kTapeLoaderWords);
  if (!loader) return {{}, "no 10 free words for the tape loader"};
  const Word L = *loader;
  const auto ld = tape_loader(L);
  // sds920.md §9.2: the fill reads these eight words into 00002-00011; they read the
  // loader into L .. L+9 and start it.
  const Word boot[8] = {
      op("WIM", 012) | kIndexBit,                    // 2: WIM 12,2   next words to 12+X, X = -7..-1
      op("BRX", 2),                                  // 3: BRX 2
      op("LDX", 011),                                // 4: LDX 11     X = -10
      op("WIM", L + kTapeLoaderWords) | kIndexBit,   // 5: WIM L+10,2 the loader to L .. L+9
      isa::find("BRTW")->word,                       // 6: SKS 21000  leave the loop at the end of tape
      op("BRX", 5),                                  // 7: BRX 5
      op("BRU", L),                                  // 10: the loader
      negate(kTapeLoaderWords),                      // 11: -10
  };
  Punched p;
  p.bytes.assign(10, 0);
  for (Word w : boot) put_word(p.bytes, w);
  for (Word w : ld) put_word(p.bytes, w);
  for (auto [a, n] : records) {
    put_word(p.bytes, op("WIM", a + n) | kIndexBit);
    put_word(p.bytes, negate(n));
    for (Word k = 0; k < n; ++k) put_word(p.bytes, im.words[a + k]);
  }
  put_word(p.bytes, op("BRU", L + 7));
  put_word(p.bytes, im.start ? op("BRU", *im.start) : op("HLT"));
  p.bytes.insert(p.bytes.end(), 10, 0);
  return p;
}

ImageReadResult read_tape(const std::vector<std::uint8_t>& bytes, const std::string& filename, std::size_t memory) {
  ImageReadResult r;
  std::size_t i = 0;
  while (i < bytes.size() && bytes[i] == 0) ++i;  // leader
  // Every word up to the first blank frame.
  std::vector<Word> w;
  for (; i + 4 <= bytes.size() && bytes[i] != 0; i += 4) {
    Word v = 0;
    for (int k = 0; k < 4; ++k) {
      const std::uint8_t b = bytes[i + static_cast<std::size_t>(k)];
      if (b != frame(b & 077)) {
        r.error = filename + ": frame " + std::to_string(i + static_cast<std::size_t>(k)) + " has bad parity";
        return r;
      }
      v = (v << 6) | (b & 077);
    }
    w.push_back(v);
  }
  if (w.size() < 8 || w[0] != (op("WIM", 012) | kIndexBit) || w[1] != op("BRX", 2)) {
    r.error = filename + ": not a bootstrap tape (sds920.md §9.2)";
    return r;
  }
  const Word n = negate(w[7]) & kAddrMask;
  const Word end = w[3] & kAddrMask;
  if (n > end || w.size() < 8 + std::size_t{n}) {
    r.error = filename + ": tape shorter than its count word says";
    return r;
  }
  Image im(memory);
  const Word bru = isa::find("BRU")->opcode();
  const Word L = end - n;
  const bool two_stage = n == kTapeLoaderWords && w[6] == op("BRU", L) &&
                         std::equal(w.begin() + 8, w.begin() + 8 + n, tape_loader(L).begin());
  if (!two_stage) {  // the program itself after the bootstrap (sds920.md §9.2)
    for (Word k = 0; k < n; ++k) im.set(end - n + k, w[8 + k]);
    if (opcode_of(w[6]) == bru) im.start = w[6] & kAddrMask;
    r.image = std::move(im);
    return r;
  }
  for (std::size_t k = 8 + n;;) {
    if (k + 2 > w.size()) {
      r.error = filename + ": tape ends inside a record (no end record)";
      return r;
    }
    const Word store = w[k], count = w[k + 1];
    if (store == op("BRU", L + 7)) {
      if (opcode_of(count) == bru) im.start = count & kAddrMask;
      break;
    }
    const Word len = negate(count) & kWordMask;
    const Word to = store & kAddrMask;
    if ((store & ~kAddrMask) != (op("WIM") | kIndexBit) || len == 0 || len > to || k + 2 + len > w.size()) {
      r.error = filename + ": bad record at word " + std::to_string(k);
      return r;
    }
    for (Word j = 0; j < len; ++j) im.set(to - len + j, w[k + 2 + j]);
    k += 2 + len;
  }
  r.image = std::move(im);
  return r;
}

// ------------------------------------------------------------------------- card deck

Punched punch_deck(const Image& im) {
  auto blocks = im.blocks();
  if (blocks.empty()) return {{}, "image is empty"};
  constexpr Word kPerCard = 39;  // words after the card's first (instruction) word
  // Cards cover [a, a+39) each; the loader (9 words) must lie outside every card.
  std::vector<Word> card_addr;
  for (auto [a, n] : blocks) {
    Word from = a;
    if (!card_addr.empty() && card_addr.back() + kPerCard > a) from = card_addr.back() + kPerCard;
    for (Word x = from; x < a + n; x += kPerCard) card_addr.push_back(x);
  }
  auto covered = [&](Word lo, Word hi) {  // any card or loaded word in [lo, hi]?
    for (Word c : card_addr)
      if (c <= hi && lo < c + kPerCard) return true;
    return false;
  };
  std::optional<Word> loader;
  for (Word l = static_cast<Word>(im.memory_words) - 040; l >= 012; --l)
    if (!covered(l, l + 037)) {
      loader = l;
      break;
    }
  if (!loader) return {{}, "no 32 free words for the card loader"};
  const Word L = *loader;
  // The second-stage loader (docs/OBJECT-FORMAT.md §4).
  std::array<Word, 32> ld{};
  ld[0] = isa::find("SKS")->word | 012006;  // skip when the reader is ready
  ld[1] = op("BRU", L);
  ld[2] = isa::find("EOM")->word | 03606;   // connect the card reader, binary, W
  ld[3] = op("WIM", L + 5);                 // card word 0 -> L+5
  ld[4] = op("LDX", L + 010);               // X = -39
  ld[5] = 0;                                // card word 0: WIM a+39,2 / BRU start / HLT
  ld[6] = op("BRX", L + 5);
  ld[7] = op("BRU", L);
  ld[010] = negate(kPerCard);
  // The transfer card: its word 0 (BRU L+11) reads the card's other 39 words, waits until
  // the reader has let go of W, and starts the program.
  ld[011] = op("WIM", L + 017);             // the rest of the transfer card, discarded
  ld[012] = op("BRX", L + 011);
  ld[013] = isa::find("BRTW")->word;        // SKS 21000: skip when W is no longer busy
  ld[014] = op("BRU", L + 013);
  ld[015] = im.start ? op("BRU", *im.start) : op("HLT");
  std::vector<std::array<Word, 40>> cards;
  std::array<Word, 40> boot{};
  boot[0] = op("WIM", 012) | kIndexBit;
  boot[1] = op("BRX", 2);
  boot[2] = op("LDX", 011);
  boot[3] = op("WIM", L + 32) | kIndexBit;
  boot[4] = op("BRX", 5);
  boot[5] = op("BRU", L);
  boot[6] = 0;
  boot[7] = negate(32);
  for (int k = 0; k < 32; ++k) boot[static_cast<std::size_t>(8 + k)] = ld[static_cast<std::size_t>(k)];
  cards.push_back(boot);
  for (Word a : card_addr) {
    std::array<Word, 40> c{};
    c[0] = op("WIM", a + kPerCard) | kIndexBit;
    for (Word k = 0; k < kPerCard; ++k) {
      const Word addr = a + k;
      c[k + 1] = addr < im.words.size() && im.loaded[addr] ? im.words[addr] : 0;
    }
    cards.push_back(c);
  }
  std::array<Word, 40> last{};
  last[0] = op("BRU", L + 011);
  cards.push_back(last);
  Punched p;
  for (const auto& c : cards) {
    auto bytes = card_bytes(c);
    p.bytes.insert(p.bytes.end(), bytes.begin(), bytes.end());
  }
  return p;
}

ImageReadResult read_deck(const std::vector<std::uint8_t>& bytes, const std::string& filename, std::size_t memory) {
  ImageReadResult r;
  auto fail = [&](const std::string& m) {
    r.image.reset();
    r.error = filename + ": " + m;
    return r;
  };
  auto cbn = read_cbn(bytes, filename);
  if (!cbn.ok()) {
    r.error = cbn.errors.front().str();
    if (!r.error.empty() && r.error.back() == '\n') r.error.pop_back();
    return r;
  }
  if (cbn.cards.size() < 2) return fail("not a self-loading deck (fewer than two cards)");
  const CardWords boot = card_words(cbn.cards[0]);
  if (boot[0] != (op("WIM", 012) | kIndexBit) || boot[1] != op("BRX", 2) || opcode_of(boot[5]) != isa::find("BRU")->opcode())
    return fail("not a self-loading deck (card 1 is not the card bootstrap)");
  const Word L = boot[5] & kAddrMask;
  Image im(memory);
  for (std::size_t c = 1; c < cbn.cards.size(); ++c) {
    const CardWords w = card_words(cbn.cards[c]);
    if (w[0] == op("BRU", L + 011)) {  // the transfer card: the start is the loader's word 15
      const Word t = boot[8 + 015];
      if (opcode_of(t) == isa::find("BRU")->opcode()) im.start = t & kAddrMask;
      r.image = std::move(im);
      return r;
    }
    if ((w[0] & ~kAddrMask) != (op("WIM") | kIndexBit) || (w[0] & kAddrMask) < 39)
      return fail("card " + std::to_string(c + 1) + " is neither a data card nor the transfer card");
    const Word a = (w[0] & kAddrMask) - 39;
    for (Word k = 0; k < 39; ++k)
      if (a + k < im.memory_words) im.set(a + k, w[k + 1]);
  }
  return fail("the deck has no transfer card");
}

void load_image(const Image& im, Cpu& cpu) {
  cpu.memory().resize(im.memory_words);
  for (std::size_t a = 0; a < im.memory_words; ++a)
    if (im.loaded[a]) cpu.memory().write(static_cast<Word>(a), im.words[a]);
  if (im.start) cpu.regs().p = *im.start;
}

}  // namespace sds::loader
