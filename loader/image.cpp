// image.cpp — see image.h; formats in docs/OBJECT-FORMAT.md.
#include "loader/image.h"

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

Punched punch_tape(const Image& im) {
  Punched p;
  auto blocks = im.blocks();
  if (blocks.empty()) return {{}, "image is empty"};
  const Word lo = blocks.front().first;
  const Word hi = blocks.back().first + blocks.back().second - 1;
  if (lo < 012)
    return {{}, "the tape bootstrap runs in 00002-00011; the image loads at " + octal(lo, 5)};
  const Word n = hi - lo + 1;
  if (lo + n > kAddrMask) return {{}, "the image reaches the top of the address space"};
  // sds920.md §9.2: the fill reads these eight words into 00002-00011.
  const Word boot[8] = {
      op("WIM", 012) | kIndexBit,        // 2: WIM 12,2   next words to 12+X, X = -7..-1
      op("BRX", 2),                      // 3: BRX 2
      op("LDX", 011),                    // 4: LDX 11     X = -n
      op("WIM", lo + n) | kIndexBit,     // 5: WIM a+n,2  program words to a..a+n-1
      isa::find("BRTW")->word,           // 6: SKS 21000  leave the loop at the end of tape
      op("BRX", 5),                      // 7: BRX 5
      im.start ? op("BRU", *im.start) : op("HLT"),  // 10: start, or halt at 00011
      negate(n),                         // 11: -n
  };
  p.bytes.assign(10, 0);
  for (Word w : boot) put_word(p.bytes, w);
  for (Word a = lo; a <= hi; ++a) put_word(p.bytes, im.words[a]);
  p.bytes.insert(p.bytes.end(), 10, 0);
  return p;
}

ImageReadResult read_tape(const std::vector<std::uint8_t>& bytes, const std::string& filename, std::size_t memory) {
  ImageReadResult r;
  std::size_t i = 0;
  while (i < bytes.size() && bytes[i] == 0) ++i;  // leader
  // The words after the leader: the 8 bootstrap words, then as many as word 11 says.
  std::vector<Word> w;
  std::size_t want = 8;
  for (; i + 4 <= bytes.size() && w.size() < want; i += 4) {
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
    if (w.size() == 8) want = 8 + (negate(w[7]) & kAddrMask);
  }
  if (w.size() < 8 || w[0] != (op("WIM", 012) | kIndexBit) || w[1] != op("BRX", 2)) {
    r.error = filename + ": not a bootstrap tape (sds920.md §9.2)";
    return r;
  }
  const Word n = negate(w[7]);
  const Word end = w[3] & kAddrMask;
  if (n > end || w.size() < 8 + n) {
    r.error = filename + ": tape shorter than its count word says";
    return r;
  }
  Image im(memory);
  for (Word k = 0; k < n; ++k) im.set(end - n + k, w[8 + k]);
  if (opcode_of(w[6]) == isa::find("BRU")->opcode()) im.start = w[6] & kAddrMask;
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
  last[0] = im.start ? op("BRU", *im.start) : op("HLT");
  cards.push_back(last);
  Punched p;
  for (const auto& c : cards) {
    auto bytes = card_bytes(c);
    p.bytes.insert(p.bytes.end(), bytes.begin(), bytes.end());
  }
  return p;
}

void load_image(const Image& im, Cpu& cpu) {
  cpu.memory().resize(im.memory_words);
  for (std::size_t a = 0; a < im.memory_words; ++a)
    if (im.loaded[a]) cpu.memory().write(static_cast<Word>(a), im.words[a]);
  if (im.start) cpu.regs().p = *im.start;
}

}  // namespace sds::loader
