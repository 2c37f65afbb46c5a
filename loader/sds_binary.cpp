// sds_binary.cpp — see sds_binary.h.
#include "loader/sds_binary.h"

#include <algorithm>
#include <bit>
#include <map>

#include "loader/charset.h"

namespace sds::loader {

CbnReadResult read_cbn(const std::vector<std::uint8_t>& bytes, const std::string& filename) {
  CbnReadResult r;
  if (bytes.size() % 160 != 0) {
    r.errors.push_back(
        Diagnostic{filename, {}, "size " + std::to_string(bytes.size()) + " is not a whole number of 160-byte cards", "", ""});
    return r;
  }
  for (std::size_t i = 0; i < bytes.size(); i += 160) {
    Card c;
    for (std::size_t k = 0; k < 160; ++k) {
      const std::uint8_t b = bytes[i + k];
      if (std::popcount(static_cast<unsigned>(b & 0177)) % 2 == 0) {
        // Two bytes a column (the card's 12 rows in 6 + 6 bits).
        r.errors.push_back(Diagnostic{filename, {static_cast<int>(i / 160 + 1), static_cast<int>(k / 2 + 1)},
                                      "byte " + std::to_string(k) + " has even parity", "", "", true});
        r.cards.clear();
        return r;
      }
      c[k] = b;
    }
    r.cards.push_back(c);
  }
  return r;
}

CardWords card_words(const Card& c) {
  CardWords w{};
  for (std::size_t k = 0; k < 40; ++k) {
    auto col = [&](std::size_t n) { return (Word(c[2 * n] & 077) << 6) | (c[2 * n + 1] & 077); };
    w[k] = (col(2 * k) << 12) | col(2 * k + 1);
  }
  return w;
}

std::vector<std::uint8_t> card_bytes(const CardWords& w) {
  std::vector<std::uint8_t> b;
  auto half = [](Word six) {
    six &= 077;
    return static_cast<std::uint8_t>(six | (std::popcount(six) % 2 ? 0 : 0100));
  };
  for (Word v : w)
    for (Word col : {v >> 12, v & 07777}) b.push_back(half(col >> 6)), b.push_back(half(col));
  b[0] |= 0200;  // card mark
  return b;
}

std::string card_text(const Card& c) {
  // IBM 026 FORTRAN punches (sds-software README §3.3); rows as bit 11 = 12 ... bit 0 = 9.
  static const std::map<Word, char> table = [] {
    std::map<Word, char> t;
    auto rows = [](std::initializer_list<int> rs) {
      Word v = 0;
      for (int r : rs) v |= Word{1} << (r == 12 ? 11 : r == 11 ? 10 : 9 - r);
      return v;
    };
    t[0] = ' ';
    for (int d = 0; d <= 9; ++d) t[rows({d})] = static_cast<char>('0' + d);
    for (int i = 0; i < 9; ++i) t[rows({12, i + 1})] = static_cast<char>('A' + i);
    for (int i = 0; i < 9; ++i) t[rows({11, i + 1})] = static_cast<char>('J' + i);
    for (int i = 0; i < 8; ++i) t[rows({0, i + 2})] = static_cast<char>('S' + i);
    t[rows({12})] = '+';
    t[rows({11})] = '-';
    t[rows({0, 1})] = '/';
    t[rows({3, 8})] = '=';
    t[rows({4, 8})] = '\'';
    t[rows({12, 3, 8})] = '.';
    t[rows({12, 4, 8})] = ')';
    t[rows({11, 3, 8})] = '$';
    t[rows({11, 4, 8})] = '*';
    t[rows({0, 3, 8})] = ',';
    t[rows({0, 4, 8})] = '(';
    t[rows({11, 7, 8})] = '^';
    return t;
  }();
  std::string s;
  for (std::size_t n = 0; n < 80; ++n) {
    const Word v = (Word(c[2 * n] & 077) << 6) | (c[2 * n + 1] & 077);
    auto it = table.find(v);
    s += it == table.end() ? '?' : it->second;
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

Word record_checksum(const CardWords& w, int count) {
  Word x = (w[0] & 077770000) ^ 077770000;
  for (int k = 1; k < count; ++k) x ^= w[static_cast<std::size_t>(k)];
  return ((x >> 12) ^ x) & 07777;
}

bool standard_binary(const CardWords& w) {
  const Word cw = w[0];
  const int n = static_cast<int>((cw >> 15) & 077);
  return ((cw >> 12) & 7) == 5 && n >= 2 && n <= 40 && record_checksum(w, n) == (cw & 07777);
}

DeckReadResult read_standard_binary(const std::vector<std::uint8_t>& bytes, const std::string& filename) {
  DeckReadResult r;
  auto cbn = read_cbn(bytes, filename);
  if (!cbn.ok()) {
    r.errors = std::move(cbn.errors);
    return r;
  }
  ObjectUnit unit;
  bool relocatable = false, any = false;
  std::vector<std::pair<std::string, Word>> chains;  // REF name, relative address of the last use
  std::string catalog_name;
  auto fail = [&](int card, const std::string& m) {
    r.errors.push_back(Diagnostic{filename, {card, 0}, m, "", "", true});
  };
  int card_no = 0;
  for (const Card& c : cbn.cards) {
    ++card_no;
    const CardWords w = card_words(c);
    if (!standard_binary(w)) {
      std::string text = card_text(c);
      if (text.find('?') == std::string::npos && !text.empty()) {
        r.catalog.push_back(text);
        // A catalog card `^2  NAME  date  size` heads each library deck.
        if (text.size() > 8 && text[0] == '^') {
          std::size_t a = text.find_first_not_of(' ', 2);
          std::size_t b = text.find(' ', a);
          catalog_name = a == std::string::npos ? "" : text.substr(a, b - a);
        }
      } else {
        ++r.other_cards;
      }
      continue;
    }
    BinaryRecord rec;
    rec.card = card_no;
    rec.type = static_cast<int>(w[0] >> 21);
    const int n = static_cast<int>((w[0] >> 15) & 077);
    rec.words.assign(w.begin(), w.begin() + n);
    r.records.push_back(rec);
    any = true;
    if (rec.type == 0) {
      const Word aw = w[1];
      if (aw & 030000000) {
        fail(card_no, "special relocation words are not supported");
        continue;
      }
      const bool rel = aw & 00100000;
      const bool has_bits = aw & 02000000;
      relocatable |= rel;
      const int data = n - 2 - (has_bits ? 1 : 0);
      if (has_bits && data > 24) {  // one relocation bit per word, 24 in the word
        fail(card_no, "data record of " + std::to_string(data) + " words with relocation bits (at most 24)");
        continue;
      }
      const Word bits = has_bits ? w[static_cast<std::size_t>(n - 1)] : 0;
      for (int k = 0; k < data; ++k) {
        ObjectWord ow;
        ow.section = rel ? Section::Relocatable : Section::Absolute;
        ow.location = ((aw & kAddrMask) + static_cast<Word>(k)) & kAddrMask;
        ow.value = w[static_cast<std::size_t>(2 + k)];
        ow.reloc = has_bits && (bits >> (23 - k)) & 1 ? Reloc::Relative : Reloc::None;
        if (rel) unit.size = std::max(unit.size, ow.location + 1);
        unit.words.push_back(ow);
      }
    } else if (rec.type == 1) {
      if ((n - 1) % 3 != 0) {
        fail(card_no, "DEF/REF record of " + std::to_string(n) + " words is not 1 + 3k");
        continue;
      }
      for (int k = 1; k + 2 < n; k += 3) {
        const std::string name = unpack_name(w[static_cast<std::size_t>(k)], w[static_cast<std::size_t>(k + 1)]);
        const Word v = w[static_cast<std::size_t>(k + 2)];
        const Word sub = v >> 22;
        if (sub == 2) unit.defs.push_back({name, v & kAddrMask, (v & 00100000) != 0});
        else if (sub == 1) {
          if (std::find(unit.refs.begin(), unit.refs.end(), name) == unit.refs.end()) unit.refs.push_back(name);
          chains.push_back({name, v & kAddrMask});
        } else fail(card_no, "entry " + name + " has subtype " + std::to_string(sub));
      }
    } else if (rec.type == 2) {
      fail(card_no, "POP definition records are not supported");
    } else if (rec.type == 3) {
      if (n >= 2) unit.size = std::max(unit.size, w[1] & kAddrMask);
      if (n >= 3 && opcode_of(w[2]) == 01)
        unit.start = StartAddress{relocatable ? Reloc::Relative : Reloc::None, w[2] & kAddrMask, {}};
      if (!relocatable) unit.size = 0;
      // Resolve the REF chains into External words.
      std::map<Word, ObjectWord*> by_loc;
      for (ObjectWord& ow : unit.words)
        if (ow.section == Section::Relocatable) by_loc[ow.location] = &ow;
      for (const auto& [name, head] : chains) {
        Word at = head;
        for (int guard = 0; at != 0; ++guard) {
          auto it = by_loc.find(at);
          if (it == by_loc.end() || guard > 040000) {
            fail(card_no, "REF chain of " + name + " leads to " + octal(at, 5) + ", outside the deck");
            break;
          }
          ObjectWord& ow = *it->second;
          at = ow.value & kAddrMask;
          ow.value &= ~kAddrMask;
          ow.reloc = Reloc::External;
          ow.external = name;
        }
      }
      unit.name = !unit.defs.empty() ? unit.defs.front().name : catalog_name;
      unit.source = filename + " card " + std::to_string(card_no);
      r.units.push_back(std::move(unit));
      unit = ObjectUnit{};
      relocatable = any = false;
      chains.clear();
      catalog_name.clear();
    } else {
      fail(card_no, "record type " + std::to_string(rec.type) + " is not handled");
    }
  }
  // The library closes with a lone DEF record (777SYS, fortran2.md §5.5): a marker.
  if (any && unit.words.empty() && unit.refs.empty() && unit.defs.size() == 1) r.end_marker = unit.defs[0].name;
  else if (any) fail(card_no, "deck ends without an end record");
  return r;
}

namespace {

// One record on one card: control word (type, count, 5, checksum), then `body`.
std::vector<std::uint8_t> record_card(int type, const std::vector<Word>& body) {
  CardWords w{};
  const int count = static_cast<int>(body.size()) + 1;
  for (std::size_t k = 0; k < body.size(); ++k) w[k + 1] = body[k] & kWordMask;
  w[0] = (static_cast<Word>(type) << 21) | (static_cast<Word>(count) << 15) | 050000;
  w[0] |= record_checksum(w, count);
  return card_bytes(w);
}

}  // namespace

StandardBinaryWrite write_standard_binary(const ObjectUnit& u) {
  StandardBinaryWrite r;
  auto fail = [&](const std::string& m) { r.errors.push_back(Diagnostic{u.name.empty() ? u.source : u.name, {}, m, "", ""}); };
  auto put = [&](const std::vector<std::uint8_t>& card) { r.bytes.insert(r.bytes.end(), card.begin(), card.end()); };
  if (u.common) fail("COMMON " + std::to_string(u.common) + ": SDS standard binary has no COMMON block");
  // Entries of a DEF/REF record: name (2 words), value (2 DEF / 1 REF in bits 0-1).
  auto entries = [&](const std::vector<std::array<Word, 3>>& list) {
    for (std::size_t i = 0; i < list.size(); i += 13) {
      std::vector<Word> body;
      for (std::size_t k = i; k < list.size() && k < i + 13; ++k) body.insert(body.end(), list[k].begin(), list[k].end());
      put(record_card(1, body));
    }
  };
  std::vector<std::array<Word, 3>> defs;
  for (const Definition& d : u.defs) {
    const auto n = pack_name(d.name);
    defs.push_back({n[0], n[1], 040000000 | (d.relocatable ? 00100000 : 0) | (d.value & kAddrMask)});
  }
  entries(defs);
  // The words in address order, each external's address field the previous use of its name.
  std::vector<ObjectWord> words = u.words;
  std::stable_sort(words.begin(), words.end(), [](const ObjectWord& a, const ObjectWord& b) {
    return a.section != b.section ? a.section == Section::Absolute : a.location < b.location;
  });
  std::map<std::string, Word> last_use;
  std::vector<std::string> ref_order;
  for (ObjectWord& w : words) {
    const std::string where = (w.section == Section::Relocatable ? "relative " : "absolute ") + octal(w.location, 5);
    if (w.reloc == Reloc::Common) fail("the word at " + where + " refers to COMMON, which standard binary cannot relocate");
    if (w.reloc != Reloc::External) continue;
    if (w.section != Section::Relocatable || w.location == 0)
      fail("the use of " + w.external + " at " + where + " cannot be chained (a chain ends at relative 0)");
    if (w.value & kAddrMask) fail("the use of " + w.external + " at " + where + " has an offset, which a chain cannot keep");
    auto it = last_use.find(w.external);
    if (it == last_use.end()) ref_order.push_back(w.external);
    w.value = (w.value & ~kAddrMask) | (it == last_use.end() ? 0 : it->second);
    last_use[w.external] = w.location;
  }
  // Data records: runs of consecutive words of one section, 24 at most.
  for (std::size_t i = 0; i < words.size();) {
    const bool rel = words[i].section == Section::Relocatable;
    std::size_t j = i + 1;
    while (j < words.size() && j - i < 24 && words[j].section == words[i].section &&
           words[j].location == words[j - 1].location + 1)
      ++j;
    Word bits = 0;
    for (std::size_t k = i; k < j; ++k)
      if (words[k].reloc == Reloc::Relative) bits |= Word{1} << (23 - (k - i));
    std::vector<Word> body{(words[i].location & kAddrMask) | (rel ? 00100000 : 0) | (bits ? 02000000 : 0)};
    for (std::size_t k = i; k < j; ++k) body.push_back(words[k].value);
    if (bits) body.push_back(bits);
    put(record_card(0, body));
    i = j;
  }
  std::vector<std::array<Word, 3>> refs;
  for (const std::string& n : ref_order) {
    const auto p = pack_name(n);
    refs.push_back({p[0], p[1], 020000000 | 00100000 | last_use[n]});
  }
  entries(refs);
  std::vector<Word> end{00100000 | (u.size & kAddrMask)};
  if (u.start) {
    if (u.start->reloc == Reloc::External) fail("a start address in another unit (" + u.start->external + ")");
    end.push_back(00100000 | (u.start->value & kAddrMask));
  }
  put(record_card(3, end));
  if (!r.ok()) r.bytes.clear();
  return r;
}

}  // namespace sds::loader
