// digitek_deck.cpp — see digitek_deck.h.
#include "loader/digitek_deck.h"

#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>

#include "emulator/isa.h"
#include "loader/charset.h"
#include "loader/sds_binary.h"

namespace sds::loader {
namespace {

constexpr Word kSysItem = 005, kLitItem = 011, kLabelItem = 0160;  // bits 0-8 of a control item
constexpr Word kDefineOp = 0403;                                  // bits 0-8 of a label definition
constexpr int kItemsPerCard = 34;

// The integer partners of the real POPs that the 920 has as instructions (digitek_deck.h).
struct PseudoPop {
  Word pop;
  const char* mnemonic;
};
constexpr PseudoPop kPseudoPops[] = {{0124, "LDA"}, {0106, "STA"}, {0130, "ADD"}, {0134, "SUB"}, {0146, "CNA"}};

std::optional<Word> pseudo_pop_opcode(Word pop) {
  for (const PseudoPop& p : kPseudoPops)
    if (p.pop == pop)
      for (const Instruction& in : isa::kTable)
        if (in.mnemonic == p.mnemonic) return in.opcode();
  return std::nullopt;
}
const char* pseudo_pop_name(Word pop) {
  for (const PseudoPop& p : kPseudoPops)
    if (p.pop == pop) return p.mnemonic;
  return nullptr;
}

Word end_around_sum(const CardWords& w, int last) {
  std::uint64_t s = 0;
  for (int k = 0; k <= last; ++k) {
    s += w[static_cast<std::size_t>(k)];
    while (s >> 24) s = (s & kWordMask) + (s >> 24);
  }
  return static_cast<Word>(s);
}

bool digitek_card(const CardWords& w) { return (w[0] & 077770000) == 00050000; }

// Columns 73-80: the card's sequence number in Hollerith digits (a row punch each).
void put_sequence(CardWords& w, int n) {
  std::string d = std::to_string(n);
  d = std::string(d.size() < 8 ? 8 - d.size() : 0, '0') + d;
  auto col = [](char c) { return c == '0' ? Word{01000} : Word{1} << (9 - (c - '0')); };
  for (int k = 0; k < 4; ++k)
    w[static_cast<std::size_t>(36 + k)] = (col(d[static_cast<std::size_t>(2 * k)]) << 12) | col(d[static_cast<std::size_t>(2 * k + 1)]);
}

// The Hollerith digits of columns 73-80 (0 when they are not digits).
int sequence_of(const CardWords& w) {
  int n = 0;
  for (int k = 0; k < 8; ++k) {
    const Word col = (w[static_cast<std::size_t>(36 + k / 2)] >> (k % 2 ? 0 : 12)) & 07777;
    int d = -1;
    if (col == 01000) d = 0;
    for (int r = 1; r <= 9; ++r)
      if (col == Word{1} << (9 - r)) d = r;
    if (d < 0) return 0;
    n = 10 * n + d;
  }
  return n;
}

std::string area_name(DigitekArea a) {
  switch (a) {
    case DigitekArea::Real: return "REAL";
    case DigitekArea::Int: return "INT";
    case DigitekArea::Label: return "LABEL";
    case DigitekArea::RealConst: return "RCON";
    case DigitekArea::IntConst: return "ICON";
    case DigitekArea::Array: return "ARRAY";
    case DigitekArea::Transfer: return "TV";
    case DigitekArea::Temp: return "TEMP";
    case DigitekArea::Slot: return "SLOT";
  }
  return "?";
}

}  // namespace

std::string digitek_name(Word w0, Word w1) {
  std::string s;
  for (Word w : {w0, w1})
    for (int k = 0; k < 4; ++k) {
      const Word c = (w >> (18 - 6 * k)) & 077;
      s += c == 012 || c == 060 ? ' ' : from_sds(c);
    }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::pair<Word, Word> digitek_pack_name(const std::string& name) {
  Word w[2] = {0, 0};
  for (std::size_t k = 0; k < 8; ++k) {
    Word c = 012;  // the compiler pads names with the typewriter space
    if (k < name.size()) c = to_sds(name[k]).value_or(012);
    w[k / 4] |= c << (18 - 6 * (k % 4));
  }
  return {w[0], w[1]};
}

bool looks_like_digitek_deck(const std::vector<std::uint8_t>& bytes) {
  auto cbn = read_cbn(bytes);
  return cbn.ok() && !cbn.cards.empty() && digitek_card(card_words(cbn.cards.front()));
}

DigitekReadResult read_digitek_deck(const std::vector<std::uint8_t>& bytes, const std::string& filename) {
  DigitekReadResult r;
  auto cbn = read_cbn(bytes, filename);
  if (!cbn.ok()) {
    r.errors = std::move(cbn.errors);
    return r;
  }
  auto at_card = [&](std::size_t card, const std::string& m) {
    r.errors.push_back(Diagnostic{filename, {static_cast<int>(card), 0}, m, "", "", true});
  };
  std::size_t c = 0;
  while (c < cbn.cards.size()) {
    // One unit: its cards are numbered 0, 1, 2 ... in word 0.
    const std::size_t first = c;
    std::vector<CardWords> cards;
    for (; c < cbn.cards.size(); ++c) {
      CardWords w = card_words(cbn.cards[c]);
      if (!digitek_card(w)) {
        at_card(c + 1, "not a FORTRAN object card (word 0 " + octal(w[0]) + ")");
        return r;
      }
      if ((w[0] & 07777) != cards.size()) break;
      cards.push_back(w);
    }
    if (cards.empty()) {
      at_card(c + 1, "numbered " + std::to_string(cbn.cards[c][0]) + " where a unit's first card (0) belongs");
      return r;
    }
    std::vector<Word> s;
    for (const CardWords& w : cards) s.insert(s.end(), w.begin() + 1, w.begin() + 1 + kItemsPerCard);
    DigitekUnit u;
    u.source = filename + " card " + std::to_string(first + 1);
    u.file = filename;
    u.card = static_cast<int>(first + 1);
    std::size_t i = 0;
    auto fail = [&](const std::string& m) {
      const std::size_t card = first + 1 + std::min(i, s.size() - 1) / kItemsPerCard;
      at_card(card, m);
    };
    auto next = [&]() -> std::optional<Word> {
      if (i >= s.size()) return std::nullopt;
      return s[i++];
    };
    auto need = [&](const char* what) -> Word {
      auto w = next();
      if (!w) throw std::runtime_error(std::string("the deck ends inside the ") + what);
      return *w;
    };
    try {
      const Word type = need("header");
      if (type != kDigitekMain && type != kDigitekSubprogram)
        throw std::runtime_error("header word " + octal(type) + " is neither 04000000 (main) nor 02000000");
      u.main = type == kDigitekMain;
      need("header");
      const Word n0 = need("header"), n1 = need("header");
      u.name = digitek_name(n0, n1);
      if (need("header") != kDigitekSection) throw std::runtime_error("no 00600000 after the header");
      for (;;) {
        const Word w = need("code");
        if (w == kDigitekSection) break;
        u.code.push_back(w);
        if (!(w & kDigitekMark) && (w >> 15) == kLitItem) {
          const Word n = w & 077777;
          for (Word k = 0; k < n; ++k) u.code.push_back(need("literal words"));
        }
      }
      for (Word w; (w = need("array table")) != kDigitekSection;) u.arrays.push_back(w);
      for (auto* table : {&u.ints, &u.reals})
        for (Word w; (w = need("scalar tables")) != kDigitekSection;) table->push_back({w, need("scalar tables")});
      Word* block[] = {&u.int_consts, &u.real_const_words, &u.tv, &u.slots, &u.temps, &u.arrays_at,
                       &u.ints_at, &u.reals_at, &u.end, &u.common};
      for (Word* b : block) *b = need("closing block");
      if (!(u.tv <= u.slots && u.slots <= u.temps && u.temps <= u.arrays_at && u.arrays_at <= u.ints_at &&
            u.ints_at <= u.reals_at && u.reals_at <= u.end))
        throw std::runtime_error("the data area's parts are out of order");
      for (Word k = u.tv; k < u.slots; ++k) {
        const Word a = need("external names"), b = need("external names");
        u.externals.push_back(digitek_name(a, b));
      }
    } catch (const std::exception& e) {
      fail(e.what());
      return r;
    }
    // The rest of the last card is what the punch buffer held; the checksums cover the
    // words written.
    const std::size_t used_last = i - (cards.size() - 1) * kItemsPerCard;  // items on the last card
    for (std::size_t k = used_last; k < kItemsPerCard; ++k) u.tail.push_back(cards.back()[1 + k]);
    for (std::size_t k = 0; k < cards.size(); ++k) {
      const int last = k + 1 == cards.size() ? static_cast<int>(used_last) : kItemsPerCard;
      if (end_around_sum(cards[k], last) != cards[k][35])
        at_card(first + k + 1,
                "checksum " + octal(cards[k][35]) + ", the words sum to " + octal(end_around_sum(cards[k], last)));
    }
    u.sequence = sequence_of(cards.front());
    r.units.push_back(std::move(u));
  }
  return r;
}

std::vector<std::uint8_t> punch_digitek_deck(const std::vector<DigitekUnit>& units) {
  std::vector<std::uint8_t> out;
  int sequence = 0;
  for (const DigitekUnit& u : units) {
    if (u.sequence > 0) sequence = u.sequence - 1;
    std::vector<Word> s = {u.main ? kDigitekMain : kDigitekSubprogram, 0};
    auto [n0, n1] = digitek_pack_name(u.name);
    s.insert(s.end(), {n0, n1, kDigitekSection});
    s.insert(s.end(), u.code.begin(), u.code.end());
    s.push_back(kDigitekSection);
    s.insert(s.end(), u.arrays.begin(), u.arrays.end());
    s.push_back(kDigitekSection);
    for (const auto* table : {&u.ints, &u.reals}) {
      for (const auto& [a, b] : *table) s.insert(s.end(), {a, b});
      s.push_back(kDigitekSection);
    }
    s.insert(s.end(), {u.int_consts, u.real_const_words, u.tv, u.slots, u.temps, u.arrays_at, u.ints_at,
                       u.reals_at, u.end, u.common});
    for (const std::string& x : u.externals) {
      auto [a, b] = digitek_pack_name(x);
      s.insert(s.end(), {a, b});
    }
    for (std::size_t at = 0, card = 0; at < s.size(); at += kItemsPerCard, ++card) {
      CardWords w{};
      w[0] = 00050000 | static_cast<Word>(card);
      const std::size_t n = std::min<std::size_t>(kItemsPerCard, s.size() - at);
      for (std::size_t k = 0; k < n; ++k) w[1 + k] = s[at + k];
      w[35] = end_around_sum(w, static_cast<int>(n));
      for (std::size_t k = n; k < kItemsPerCard && k - n < u.tail.size(); ++k) w[1 + k] = u.tail[k - n];
      put_sequence(w, ++sequence);
      auto b = card_bytes(w);
      out.insert(out.end(), b.begin(), b.end());
    }
  }
  return out;
}

DigitekObject digitek_to_object(const DigitekUnit& u) {
  DigitekObject o;
  ObjectUnit& ob = o.unit;
  ob.name = u.name;
  ob.source = u.source;
  auto fail = [&](std::size_t item, const std::string& m) {
    o.errors.push_back(Diagnostic{u.file.empty() ? u.source : u.file, {u.card, 0},
                                  "unit " + u.name + ": item " + std::to_string(item) + ": " + m, "", "", u.card > 0});
  };
  // Pass 1: where each item's word goes, internal labels.
  std::map<Word, Word> label_at;
  Word at = 8;
  for (std::size_t k = 0; k < u.code.size(); ++k) {
    const Word w = u.code[k];
    if (w & kDigitekMark) {
      if ((w >> 15) == kDefineOp) {
        if (!label_at.try_emplace(w & kAddrMask, at).second)
          fail(k, "internal label " + octal(w & kAddrMask, 5) + " defined twice");
      } else {
        ++at;
      }
    } else if ((w >> 15) == kLitItem) {
      const Word n = w & 077777;
      at += n;
      k += n;
    } else if ((w >> 15) == kLabelItem) {
      o.labels.push_back({static_cast<int>(w & 077777), at});
    } else {
      ++at;
    }
  }
  const Word base = at;
  const Word pool = base - u.int_consts - u.real_const_words;
  ob.size = base + u.end;
  ob.base = base;
  ob.common = u.common;
  if (u.real_const_words + u.int_consts > base - 8) fail(0, "constant pool larger than the code");

  // Scalars: index -> origin-relative address (or COMMON field), the loader's order.
  struct Place {
    Word field;
    bool common;
  };
  auto scalar = [&](const std::vector<std::pair<Word, Word>>& table, bool real, Word index) -> Place {
    Word skipped = 0;
    for (const auto& [code, where] : table) {
      const Word i = real ? code / 2 : code;
      if (i == index) {
        if ((where & 077700000) == 077700000) return {where & kAddrMask, true};
        return {(base + where) & kAddrMask, false};
      }
      if (i < index) ++skipped;
    }
    const Word width = real ? 2 : 1;
    return {(base + (real ? u.reals_at : u.ints_at) + (index - skipped) * width) & kAddrMask, false};
  };

  auto word = [&](Word at_, Word value, Reloc reloc, std::string ext = {}) {
    ob.words.push_back({Section::Relocatable, at_, value & kWordMask, reloc, std::move(ext)});
  };
  // The header the loader builds (fortran2.md §5.1).
  word(0, (u.main ? kDigitekMain : kDigitekSubprogram) | ob.size, Reloc::Relative);
  auto [n0, n1] = digitek_pack_name(u.name);
  word(1, n0, Reloc::None);
  word(2, n1, Reloc::None);
  for (Word k = 0; Word p : {u.tv, u.slots, u.arrays_at, u.ints_at, u.reals_at}) word(3 + k++, base + p, Reloc::Relative);
  if (u.main) ob.start = StartAddress{Reloc::Relative, 8, {}};
  else ob.defs.push_back({u.name, 8, true});
  ob.refs = u.externals;

  // Pass 2: the words.
  at = 8;
  for (std::size_t k = 0; k < u.code.size(); ++k) {
    Word w = u.code[k];
    if (w & kDigitekMark) {
      if ((w >> 15) == kDefineOp) continue;
      if (w & kPopBit) {
        const Word pop = (w >> 15) & 0177;
        if (auto op = pseudo_pop_opcode(pop)) w = (w & ~(0177u << 15)) | (*op << 15);
      }
      const Word f = w & kAddrMask;
      const auto area = static_cast<DigitekArea>(f / kDigitekAreaSpan);
      const Word place = f % kDigitekAreaSpan;
      Word field = 0;
      Reloc reloc = Reloc::Relative;
      switch (area) {
        case DigitekArea::Real:
        case DigitekArea::Int: {
          const bool real = area == DigitekArea::Real;
          if (place % 2) fail(k, "odd scalar code " + octal(place, 5));
          Place p = scalar(real ? u.reals : u.ints, real, place / 2);
          field = p.field;
          if (p.common) reloc = Reloc::Common;
          break;
        }
        case DigitekArea::Label: {
          auto it = label_at.find(f);
          if (it == label_at.end()) fail(k, "internal label " + octal(f, 5) + " is never defined");
          else field = it->second;
          break;
        }
        case DigitekArea::RealConst:
          if (place >= u.real_const_words) fail(k, "real constant " + std::to_string(place) + " beyond the pool");
          field = pool + u.int_consts + place;
          break;
        case DigitekArea::IntConst:
          if (place >= u.int_consts) fail(k, "integer constant " + std::to_string(place) + " beyond the pool");
          field = pool + place;
          break;
        case DigitekArea::Array: {
          const Word a = place / 5;
          if (a >= u.arrays.size()) {
            fail(k, "array " + std::to_string(a) + " is not in the array table");
            break;
          }
          const Word e = u.arrays[a];
          if (e & kDigitekMark) {
            field = (e + place % 5) & kAddrMask;
            reloc = Reloc::Common;
          } else {
            field = (base + e + place % 5) & kAddrMask;
          }
          break;
        }
        case DigitekArea::Transfer:
          if (place / 2 >= u.externals.size()) fail(k, "transfer vector entry " + std::to_string(place / 2) + " beyond the externals");
          field = base + u.tv + place / 2;
          break;
        case DigitekArea::Temp: field = base + u.temps + place; break;
        case DigitekArea::Slot: field = base + u.slots + place; break;
        default: fail(k, "address " + octal(f, 5) + " is in no area"); break;
      }
      word(at++, (w & ~kAddrMask) | (field & kAddrMask), reloc);
      continue;
    }
    const Word kind = w >> 15;
    if (kind == kLitItem) {
      const Word n = w & 077777;
      for (Word j = 1; j <= n; ++j) word(at++, u.code[k + j], Reloc::None);
      k += n;
    } else if (kind == kLabelItem) {
      continue;
    } else if (kind == kSysItem) {
      const Word slot = w & 0777;
      word(at++, 04340000 | slot, Reloc::None);  // BRM* 0nnn
      std::string name = octal(slot, 3) + "SYS";
      if (std::find(ob.refs.begin(), ob.refs.end(), name) == ob.refs.end()) ob.refs.push_back(name);
    } else if ((w & 077777777) == (0146u << 15)) {
      word(at++, 04601000, Reloc::None);  // POP 0146, the integer partner of FLN: CNA
    } else {
      word(at++, w, Reloc::None);
    }
  }
  // The transfer vector: BRU entry, filled by the loader.
  for (std::size_t k = 0; k < u.externals.size(); ++k) word(base + u.tv + static_cast<Word>(k), 00100000, Reloc::External, u.externals[k]);
  return o;
}

std::string format_digitek_unit(const DigitekUnit& u, const std::function<std::string(Word)>& pop_name) {
  std::string s = std::string(u.main ? "MAIN " : "SUBPROGRAM ") + u.name + "\n";
  auto mnemonic = [&](Word w) -> std::string {
    if (w & kPopBit) {
      const Word pop = (w >> 15) & 0177;
      if (const char* p = pseudo_pop_name(pop)) return p;
      if (pop_name) {
        std::string n = pop_name(pop);
        if (!n.empty()) return n;
      }
      return "POP " + octal(pop, 3);
    }
    const Word op = opcode_of(w);
    if (op == 0 && (w & kDigitekMark)) return "DATA";  // a word holding an address (FORMAT, DO variable)
    for (const Instruction& in : isa::kTable)
      if (in.primary() && in.opcode() == op) return std::string(in.mnemonic);
    return "OP " + octal(op, 2);
  };
  for (std::size_t k = 0; k < u.code.size(); ++k) {
    const Word w = u.code[k];
    std::string line = "  " + octal(w) + "  ";
    if (w & kDigitekMark) {
      const Word f = w & kAddrMask;
      const auto area = static_cast<DigitekArea>(f / kDigitekAreaSpan);
      std::string where = area_name(area) + " " + std::to_string(f % kDigitekAreaSpan);
      if ((w >> 15) == kDefineOp) line += "*" + where;
      else line += mnemonic(w) + ((w & kIndirectBit) ? "*" : "") + " " + where + ((w & kIndexBit) ? ",2" : "");
    } else if ((w >> 15) == kLitItem) {
      const Word n = w & 077777;
      line += "LIT " + std::to_string(n) + ":";
      for (Word j = 1; j <= n && k + j < u.code.size(); ++j) line += " " + octal(u.code[k + j]);
      k += n;
    } else if ((w >> 15) == kLabelItem) {
      line += "LABEL " + std::to_string(w & 077777);
    } else if ((w >> 15) == kSysItem) {
      line += "BRM* " + octal(w & 0777, 4) + " (" + octal(w & 0777, 3) + "SYS)";
    } else {
      line += "ABS";
    }
    s += line + "\n";
  }
  auto list = [&](const char* title, const std::vector<Word>& v) {
    s += title;
    for (Word w : v) s += " " + octal(w);
    s += "\n";
  };
  list("ARRAYS", u.arrays);
  for (const auto& [title, table] : {std::pair{"INTS", &u.ints}, std::pair{"REALS", &u.reals}}) {
    s += title;
    for (const auto& [a, b] : *table) s += " " + std::to_string(a) + ":" + octal(b);
    s += "\n";
  }
  s += "POOL " + std::to_string(u.int_consts) + " " + std::to_string(u.real_const_words) + "  TV " +
       std::to_string(u.tv) + " SLOTS " + std::to_string(u.slots) + " TEMPS " + std::to_string(u.temps) +
       " ARRAYS " + std::to_string(u.arrays_at) + " INTS " + std::to_string(u.ints_at) + " REALS " +
       std::to_string(u.reals_at) + " END " + std::to_string(u.end) + " COMMON " + std::to_string(u.common) + "\n";
  s += "EXTERNALS";
  for (const std::string& x : u.externals) s += " " + x;
  s += "\n";
  return s;
}

}  // namespace sds::loader
