// linker.cpp — see linker.h.
#include "loader/linker.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

namespace sds::loader {
namespace {

std::string dec(std::uint64_t v, int digits = 5) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%0*llu", digits, static_cast<unsigned long long>(v));
  return buf;
}

std::string unit_label(const ObjectUnit& u) {
  std::string n = u.name.empty() ? "(unnamed)" : u.name;
  return "unit " + n + " (" + u.source + ")";
}

// Words a unit needs at the top of memory.
// A compiler address 077xxx is masked to the installed size (fortran2.md §5.2).
Word common_need(const ObjectUnit& u, std::size_t mem) {
  const Word mask = static_cast<Word>(mem - 1);
  Word need = u.common;
  for (const CommonName& c : u.common_names) need = std::max<Word>(need, static_cast<Word>(mem) - (c.address & mask));
  if (!u.common_names.empty()) return need;  // a compiled unit: its COMMON is what it names
  for (const ObjectWord& w : u.words)
    if (w.reloc == Reloc::Common) need = std::max<Word>(need, static_cast<Word>(mem) - (w.value & mask));
  return need;
}

}  // namespace

LinkResult link(const std::vector<ObjectUnit>& units, const std::vector<ObjectUnit>& library, const LinkOptions& opt) {
  LinkResult r;
  const std::size_t mem = opt.memory_words;
  r.image = Image(mem);
  if (mem != 4096 && mem != 8192 && mem != 12288 && mem != 16384) {
    r.errors.push_back("memory size " + std::to_string(mem) + " is not 4K, 8K, 12K or 16K");
    return r;
  }
  if (units.empty()) {
    r.errors.push_back("nothing to link");
    return r;
  }

  // ---- select: the named units, then library units until no reference is outstanding.
  std::vector<const ObjectUnit*> sel;
  std::vector<bool> lib_flag;
  std::map<std::string, const ObjectUnit*> definer;
  auto add = [&](const ObjectUnit& u, bool lib) {
    sel.push_back(&u);
    lib_flag.push_back(lib);
    for (const Definition& d : u.defs) {
      auto [it, fresh] = definer.try_emplace(d.name, &u);
      if (!fresh)
        r.errors.push_back("entry point " + d.name + " is defined by both " + unit_label(*it->second) + " and " +
                           unit_label(u));
    }
  };
  for (const ObjectUnit& u : units) add(u, false);
  std::vector<bool> pulled(library.size(), false);
  for (bool progress = true; progress;) {
    progress = false;
    std::set<std::string> outstanding;
    for (const ObjectUnit* u : sel)
      for (const std::string& ref : u->refs)
        if (!definer.count(ref)) outstanding.insert(ref);
    if (outstanding.empty()) break;
    for (std::size_t i = 0; i < library.size(); ++i) {
      if (pulled[i]) continue;
      bool wanted = false;
      for (const Definition& d : library[i].defs) wanted |= outstanding.count(d.name) > 0;
      if (!wanted) continue;
      pulled[i] = true;
      add(library[i], true);
      for (const Definition& d : library[i].defs) outstanding.erase(d.name);
      progress = true;
    }
  }
  for (const ObjectUnit* u : sel)
    for (const std::string& ref : u->refs)
      if (!definer.count(ref)) r.errors.push_back("undefined external " + ref + " (referenced by " + unit_label(*u) + ")");

  // ---- COMMON at the top of memory.
  Word common = 0;
  for (const ObjectUnit* u : sel) common = std::max(common, common_need(*u, mem));
  if (common > mem) {
    r.errors.push_back("COMMON of " + std::to_string(common) + " words does not fit in " + std::to_string(mem));
    return r;
  }
  r.common_size = common;
  r.common_base = static_cast<Word>(mem) - common;

  // ---- origin and placement.
  std::optional<Word> top;  // the highest absolute word below COMMON
  for (const ObjectUnit* u : sel)
    for (const ObjectWord& w : u->words)
      if (w.section == Section::Absolute && w.location < r.common_base) top = std::max(top.value_or(0), w.location);
  Word origin = opt.original_loader ? kOriginalLoaderOrigin : 02730;
  if (opt.origin) origin = *opt.origin;
  else if (top && !opt.original_loader) origin = *top + 1;
  auto has_absolute = [](const ObjectUnit& u) {
    return std::any_of(u.words.begin(), u.words.end(), [](const ObjectWord& w) { return w.section == Section::Absolute; });
  };
  // original_loader: the resident units first-fit into [after the absolute words, origin)
  Word low = top ? *top + 1 : 0;
  std::vector<std::optional<Word>> low_origin(sel.size());
  if (opt.original_loader)
    for (std::size_t i = 0; i < sel.size(); ++i)
      if (has_absolute(*sel[i]) && sel[i]->size && low + sel[i]->size <= origin) {
        low_origin[i] = low;
        low += sel[i]->size;
      }
  Word next = origin;
  r.units.resize(sel.size());
  for (std::size_t i = 0; i < sel.size(); ++i) {
    const ObjectUnit& u = *sel[i];
    PlacedUnit& p = r.units[i];
    p.name = u.name;
    p.source = u.source;
    p.from_library = lib_flag[i];
    p.link_word = opt.original_loader && !u.base && u.size && !low_origin[i];
    if (p.link_word) ++next;
    p.origin = low_origin[i] ? *low_origin[i] : next;
    p.size = u.size;
    for (const ObjectWord& w : u.words) p.absolute_words += w.section == Section::Absolute;
    if (u.base) p.base = p.origin + *u.base;
    for (const Definition& d : u.labels) p.labels[d.name] = (p.origin + d.value) & kAddrMask;
    const Word mask = static_cast<Word>(mem - 1);
    for (const CommonName& c : u.common_names) p.common = std::min(p.common.value_or(c.address & mask), c.address & mask);
    if (low_origin[i]) continue;
    if (next + u.size > r.common_base) {
      r.errors.push_back("memory overflow: " + unit_label(u) + " needs " + octal(next, 5) + "-" +
                         octal(next + u.size - 1, 5) + " but " +
                         (common ? "COMMON starts at " + octal(r.common_base, 5)
                                 : "memory ends at " + octal(mem - 1, 5)) +
                         " (" + std::to_string(next + u.size - r.common_base) + " words too many)");
    }
    next += u.size;
  }
  // the link words: 010000000 + the origin of what follows (the original library's)
  for (std::size_t i = 0; i < sel.size(); ++i)
    if (r.units[i].link_word) {
      Word after = next;
      for (std::size_t k = i + 1; k < sel.size(); ++k)
        if (!low_origin[k]) {
          after = r.units[k].origin - (r.units[k].link_word ? 1 : 0);
          break;
        }
      r.image.set(r.units[i].origin - 1, 010000000 | (after & kAddrMask));
    }
  r.first_free = next;
  if (!r.errors.empty()) return r;

  // ---- entry points.
  for (std::size_t i = 0; i < sel.size(); ++i) {
    PlacedUnit& p = r.units[i];
    p.entry = p.origin;
    bool found = false;
    for (const Definition& d : sel[i]->defs) {
      r.entries[d.name] = d.relocatable ? (p.origin + d.value) & kAddrMask : d.value;
      if (!found && d.relocatable) p.entry = r.entries[d.name], found = true;
    }
    if (const auto& s = sel[i]->start; s && s->reloc == Reloc::Relative) p.entry = (p.origin + s->value) & kAddrMask;
  }

  // ---- words.
  std::vector<int> owner(CoreMemory::kMaxWords, -1);
  const Word mask = static_cast<Word>(mem - 1);
  for (std::size_t i = 0; i < sel.size(); ++i) {
    const ObjectUnit& u = *sel[i];
    const Word o = r.units[i].origin;
    for (const ObjectWord& w : u.words) {
      const Word addr = w.section == Section::Absolute ? w.location : o + w.location;
      if (addr >= mem) {
        r.errors.push_back(unit_label(u) + ": word at " + octal(addr, 5) + " is beyond the " + std::to_string(mem) +
                           "-word memory");
        continue;
      }
      if (owner[addr] >= 0) {
        r.errors.push_back(unit_label(u) + " overlaps " + unit_label(*sel[static_cast<std::size_t>(owner[addr])]) +
                           " at " + octal(addr, 5));
        continue;
      }
      owner[addr] = static_cast<int>(i);
      Word v = w.value;
      const Word field = v & kAddrMask;
      switch (w.reloc) {
        case Reloc::None: break;
        case Reloc::Relative: v = (v & ~kAddrMask) | ((field + o) & kAddrMask); break;
        case Reloc::Common: v = (v & ~kAddrMask) | (field & mask); break;
        case Reloc::External: v = (v & ~kAddrMask) | ((field + r.entries[w.external]) & kAddrMask); break;
      }
      r.image.set(addr, v);
    }
  }
  // ---- start address: the option, else the first unit with an END address.
  if (opt.start) r.image.start = *opt.start;
  for (std::size_t i = 0; i < sel.size() && !r.image.start; ++i) {
    const auto& s = sel[i]->start;
    if (!s) continue;
    if (s->reloc == Reloc::Relative) r.image.start = (r.units[i].origin + s->value) & kAddrMask;
    else if (s->reloc == Reloc::External) r.image.start = (r.entries[s->external] + s->value) & kAddrMask;
    else r.image.start = s->value;
  }

  // ---- the map, in the memo's Appendix D layout (fortran2.md §5.7).
  std::ostringstream m;
  const Word erasable = r.common_base > next ? r.common_base - next : 0;
  m << "NAME\tOCTAL ENTRY\tOCTAL BASE\tDEC SIZE\tDEC PROG\n";
  m << "920 CORE\t0000\t" << octal(mem - 1, 5) << "\t" << dec(mem) << "\t\n";
  m << "USED MEM\t\t\t" << dec(mem - erasable) << "\t\n";
  m << "ERASABLE\t" << octal(next, 5) << "\t\t" << dec(erasable) << "\t\n";
  m << "COMMON\t" << octal(r.common_base, 5) << "\t\t" << dec(common) << "\t\n";
  for (const PlacedUnit& p : r.units) {
    m << p.name << "\t";
    if (p.size) {
      m << octal(p.entry, 5) << "\t" << (p.base ? octal(*p.base, 5) : "") << "\t" << dec(p.size + p.link_word) << "\t";
      if (p.base) m << dec(*p.base - p.entry);
    } else {
      m << "\t\t" << dec(p.absolute_words) << "\t";  // an absolute unit: its word count
    }
    m << "\n";
  }
  // COMMON ALLOCATION: the compiler's addresses, as the memo prints them.
  std::vector<CommonName> cn;
  std::set<std::string> seen;
  for (const ObjectUnit* u : sel)
    for (const CommonName& c : u->common_names)
      if (seen.insert(c.name).second) cn.push_back(c);
  if (!cn.empty()) {
    m << "\nCOMMON ALLOCATION\n\n";
    for (std::size_t i = 0; i < cn.size(); ++i)
      m << octal(cn[i].address, 5) << " " << cn[i].name << ((i % 4 == 3 || i + 1 == cn.size()) ? "\n" : "\t");
  }
  // SUBPROGRAMS REQUIRED: what the first (main) unit calls, in its order.
  const auto& req = sel.front()->refs;
  if (!req.empty()) {
    m << "\nSUBPROGRAMS REQUIRED\n\n";
    for (std::size_t i = 0; i < req.size(); ++i)
      m << req[i] << ((i % 6 == 5 || i + 1 == req.size()) ? "\n" : "\t");
  }
  r.map = m.str();
  return r;
}

}  // namespace sds::loader
