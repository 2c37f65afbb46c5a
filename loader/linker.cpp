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

// One link, phase by phase; each phase adds to r_ and its diagnostics.
class Linker {
 public:
  Linker(const std::vector<ObjectUnit>& units, const std::vector<ObjectUnit>& library, const LinkOptions& opt)
      : units_(units), library_(library), opt_(opt), mem_(opt.memory_words) {}

  LinkResult run() {
    r_.image = Image(mem_);
    if (!check_input()) return std::move(r_);
    select();
    if (!place_common()) return std::move(r_);
    place_units();
    link_words();
    if (!r_.ok()) return std::move(r_);
    entry_points();
    relocate();
    start_address();
    r_.map = map();
    return std::move(r_);
  }

 private:
  const std::vector<ObjectUnit>& units_;
  const std::vector<ObjectUnit>& library_;
  const LinkOptions& opt_;
  const std::size_t mem_;
  LinkResult r_;
  std::vector<const ObjectUnit*> sel_;  // the units linked, in placement order
  std::vector<bool> lib_flag_;
  std::map<std::string, const ObjectUnit*> definer_;
  std::vector<std::optional<Word>> low_origin_;  // original_loader: placed below the origin
  Word next_ = 0;                                // after the last relocatable unit

  void error(std::string message) { r_.diagnostics.push_back({"", {}, std::move(message), "", ""}); }

  // A memory size the 920 was sold with, and something to link.
  bool check_input() {
    if (mem_ != 4096 && mem_ != 8192 && mem_ != 12288 && mem_ != 16384) {
      error("memory size " + std::to_string(mem_) + " is not 4K, 8K, 12K or 16K");
      return false;
    }
    if (units_.empty()) {
      error("nothing to link");
      return false;
    }
    return true;
  }

  void add(const ObjectUnit& u, bool lib) {
    sel_.push_back(&u);
    lib_flag_.push_back(lib);
    for (const Definition& d : u.defs) {
      auto [it, fresh] = definer_.try_emplace(d.name, &u);
      if (!fresh)
        error("entry point " + d.name + " is defined by both " + unit_label(*it->second) + " and " + unit_label(u));
    }
  }

  // Select: the named units, then library units until no reference is outstanding.
  void select() {
    for (const ObjectUnit& u : units_) add(u, false);
    std::vector<bool> pulled(library_.size(), false);
    for (bool progress = true; progress;) {
      progress = false;
      std::set<std::string> outstanding;
      for (const ObjectUnit* u : sel_)
        for (const std::string& ref : u->refs)
          if (!definer_.count(ref)) outstanding.insert(ref);
      if (outstanding.empty()) break;
      for (std::size_t i = 0; i < library_.size(); ++i) {
        if (pulled[i]) continue;
        bool wanted = false;
        for (const Definition& d : library_[i].defs) wanted |= outstanding.count(d.name) > 0;
        if (!wanted) continue;
        pulled[i] = true;
        add(library_[i], true);
        for (const Definition& d : library_[i].defs) outstanding.erase(d.name);
        progress = true;
      }
    }
    for (const ObjectUnit* u : sel_)
      for (const std::string& ref : u->refs)
        if (!definer_.count(ref)) error("undefined external " + ref + " (referenced by " + unit_label(*u) + ")");
  }

  // COMMON at the top of memory.
  bool place_common() {
    Word common = 0;
    for (const ObjectUnit* u : sel_) common = std::max(common, common_need(*u, mem_));
    if (common > mem_) {
      error("COMMON of " + std::to_string(common) + " words does not fit in " + std::to_string(mem_));
      return false;
    }
    r_.common_size = common;
    r_.common_base = static_cast<Word>(mem_) - common;
    return true;
  }

  // Origin and placement: each relocatable section after the previous one.
  void place_units() {
    std::optional<Word> top;  // the highest absolute word below COMMON
    for (const ObjectUnit* u : sel_)
      for (const ObjectWord& w : u->words)
        if (w.section == Section::Absolute && w.location < r_.common_base) top = std::max(top.value_or(0), w.location);
    Word origin = opt_.original_loader ? kOriginalLoaderOrigin : 02730;
    if (opt_.origin) origin = *opt_.origin;
    else if (top && !opt_.original_loader) origin = *top + 1;
    auto has_absolute = [](const ObjectUnit& u) {
      return std::any_of(u.words.begin(), u.words.end(), [](const ObjectWord& w) { return w.section == Section::Absolute; });
    };
    // original_loader: the resident units first-fit into [after the absolute words, origin)
    Word low = top ? *top + 1 : 0;
    low_origin_.assign(sel_.size(), std::nullopt);
    if (opt_.original_loader)
      for (std::size_t i = 0; i < sel_.size(); ++i)
        if (has_absolute(*sel_[i]) && sel_[i]->size && low + sel_[i]->size <= origin) {
          low_origin_[i] = low;
          low += sel_[i]->size;
        }
    next_ = origin;
    r_.units.resize(sel_.size());
    for (std::size_t i = 0; i < sel_.size(); ++i) {
      const ObjectUnit& u = *sel_[i];
      PlacedUnit& p = r_.units[i];
      p.name = u.name;
      p.source = u.source;
      p.from_library = lib_flag_[i];
      p.link_word = opt_.original_loader && !u.base && u.size && !low_origin_[i];
      if (p.link_word) ++next_;
      p.origin = low_origin_[i] ? *low_origin_[i] : next_;
      p.size = u.size;
      for (const ObjectWord& w : u.words) p.absolute_words += w.section == Section::Absolute;
      if (u.base) p.base = p.origin + *u.base;
      for (const Definition& d : u.labels) p.labels[d.name] = (p.origin + d.value) & kAddrMask;
      const Word mask = static_cast<Word>(mem_ - 1);
      for (const CommonName& c : u.common_names) p.common = std::min(p.common.value_or(c.address & mask), c.address & mask);
      if (low_origin_[i]) continue;
      if (next_ + u.size > r_.common_base) {
        error("memory overflow: " + unit_label(u) + " needs " + octal(next_, 5) + "-" + octal(next_ + u.size - 1, 5) +
              " but " +
              (r_.common_size ? "COMMON starts at " + octal(r_.common_base, 5) : "memory ends at " + octal(mem_ - 1, 5)) +
              " (" + std::to_string(next_ + u.size - r_.common_base) + " words too many)");
      }
      next_ += u.size;
    }
    r_.first_free = next_;
  }

  // The link words: 010000000 + the origin of what follows (the original library's).
  void link_words() {
    for (std::size_t i = 0; i < sel_.size(); ++i)
      if (r_.units[i].link_word) {
        Word after = next_;
        for (std::size_t k = i + 1; k < sel_.size(); ++k)
          if (!low_origin_[k]) {
            after = r_.units[k].origin - (r_.units[k].link_word ? 1 : 0);
            break;
          }
        r_.image.set(r_.units[i].origin - 1, 010000000 | (after & kAddrMask));
      }
  }

  // Entry points: every DEF's absolute address, each unit's entry.
  void entry_points() {
    for (std::size_t i = 0; i < sel_.size(); ++i) {
      PlacedUnit& p = r_.units[i];
      p.entry = p.origin;
      bool found = false;
      for (const Definition& d : sel_[i]->defs) {
        r_.entries[d.name] = d.relocatable ? (p.origin + d.value) & kAddrMask : d.value;
        if (!found && d.relocatable) p.entry = r_.entries[d.name], found = true;
      }
      if (const auto& s = sel_[i]->start; s && s->reloc == Reloc::Relative) p.entry = (p.origin + s->value) & kAddrMask;
    }
  }

  // Words: relocated into the image, each address owned by one unit.
  void relocate() {
    std::vector<int> owner(CoreMemory::kMaxWords, -1);
    const Word mask = static_cast<Word>(mem_ - 1);
    for (std::size_t i = 0; i < sel_.size(); ++i) {
      const ObjectUnit& u = *sel_[i];
      const Word o = r_.units[i].origin;
      for (const ObjectWord& w : u.words) {
        const Word addr = w.section == Section::Absolute ? w.location : o + w.location;
        if (addr >= mem_) {
          error(unit_label(u) + ": word at " + octal(addr, 5) + " is beyond the " + std::to_string(mem_) +
                "-word memory");
          continue;
        }
        if (owner[addr] >= 0) {
          error(unit_label(u) + " overlaps " + unit_label(*sel_[static_cast<std::size_t>(owner[addr])]) + " at " +
                octal(addr, 5));
          continue;
        }
        owner[addr] = static_cast<int>(i);
        Word v = w.value;
        const Word field = v & kAddrMask;
        switch (w.reloc) {
          case Reloc::None: break;
          case Reloc::Relative: v = (v & ~kAddrMask) | ((field + o) & kAddrMask); break;
          case Reloc::Common: v = (v & ~kAddrMask) | (field & mask); break;
          case Reloc::External: v = (v & ~kAddrMask) | ((field + r_.entries[w.external]) & kAddrMask); break;
        }
        r_.image.set(addr, v);
      }
    }
  }

  // Start address: the option, else the first unit with an END address.
  void start_address() {
    if (opt_.start) r_.image.start = *opt_.start;
    for (std::size_t i = 0; i < sel_.size() && !r_.image.start; ++i) {
      const auto& s = sel_[i]->start;
      if (!s) continue;
      if (s->reloc == Reloc::Relative) r_.image.start = (r_.units[i].origin + s->value) & kAddrMask;
      else if (s->reloc == Reloc::External) r_.image.start = (r_.entries[s->external] + s->value) & kAddrMask;
      else r_.image.start = s->value;
    }
  }

  // The map, in the memo's Appendix D layout (fortran2.md §5.7).
  std::string map() const {
    std::ostringstream m;
    const Word erasable = r_.common_base > next_ ? r_.common_base - next_ : 0;
    m << "NAME\tOCTAL ENTRY\tOCTAL BASE\tDEC SIZE\tDEC PROG\n";
    m << "920 CORE\t0000\t" << octal(mem_ - 1, 5) << "\t" << dec(mem_) << "\t\n";
    m << "USED MEM\t\t\t" << dec(mem_ - erasable) << "\t\n";
    m << "ERASABLE\t" << octal(next_, 5) << "\t\t" << dec(erasable) << "\t\n";
    m << "COMMON\t" << octal(r_.common_base, 5) << "\t\t" << dec(r_.common_size) << "\t\n";
    for (const PlacedUnit& p : r_.units) {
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
    for (const ObjectUnit* u : sel_)
      for (const CommonName& c : u->common_names)
        if (seen.insert(c.name).second) cn.push_back(c);
    if (!cn.empty()) {
      m << "\nCOMMON ALLOCATION\n\n";
      for (std::size_t i = 0; i < cn.size(); ++i)
        m << octal(cn[i].address, 5) << " " << cn[i].name << ((i % 4 == 3 || i + 1 == cn.size()) ? "\n" : "\t");
    }
    // SUBPROGRAMS REQUIRED: what the first (main) unit calls, in its order.
    const auto& req = sel_.front()->refs;
    if (!req.empty()) {
      m << "\nSUBPROGRAMS REQUIRED\n\n";
      for (std::size_t i = 0; i < req.size(); ++i) m << req[i] << ((i % 6 == 5 || i + 1 == req.size()) ? "\n" : "\t");
    }
    return m.str();
  }
};

}  // namespace

std::string LinkResult::errors() const {
  std::string s;
  for (const Diagnostic& d : diagnostics) s += d.str();
  return s;
}

LinkResult link(const std::vector<ObjectUnit>& units, const std::vector<ObjectUnit>& library, const LinkOptions& opt) {
  return Linker(units, library, opt).run();
}

}  // namespace sds::loader
