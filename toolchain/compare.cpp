// compare.cpp — see compare.h.
#include "toolchain/compare.h"

#include <sstream>

#include "fortran/compiler.h"
#include "fortran/runtime_abi.h"
#include "toolchain/digitek.h"

namespace sds::toolchain {
namespace {

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string pop_name(Word pop) {
  const auto* p = fortran::abi::pop_by_code(pop);
  return p ? std::string(p->name) : std::string();
}

// The item lines of a unit's dump (format_digitek_unit) and where each code item is.
struct Dump {
  std::vector<std::string> lines;
  std::vector<std::size_t> item_line;  // code item index -> line
};
Dump dump(const loader::DigitekUnit& u) {
  Dump d;
  d.lines = lines_of(loader::format_digitek_unit(u, pop_name));
  // line 0 is the title; each following line until ARRAYS is one item (a LIT line holds its words)
  for (std::size_t i = 0, l = 1; i < u.code.size() && l < d.lines.size(); ++l) {
    d.item_line.push_back(l);
    const Word w = u.code[i];
    const bool lit = !(w & loader::kDigitekMark) && (w >> 15) == 011;
    const std::size_t n = lit ? (w & 077777) : 0;
    for (std::size_t k = 0; k <= n && i < u.code.size(); ++k, ++i)
      if (k) d.item_line.push_back(l);
  }
  return d;
}

std::string context(const Dump& d, std::size_t line, const char* who) {
  std::string s = std::string("  ") + who + ":\n";
  const std::size_t from = line > 4 ? line - 4 : 1, to = std::min(d.lines.size(), line + 4);
  for (std::size_t l = from; l < to; ++l) s += (l == line ? "  > " : "    ") + d.lines[l] + "\n";
  return s;
}

}  // namespace

std::string allocation_tables(const std::string& listing) {
  std::size_t from = listing.find("COMMON ALLOCATION");
  const std::size_t prog = listing.find("PROGRAM ALLOCATION");
  if (from == std::string::npos || (prog != std::string::npos && prog < from)) from = prog;
  if (from == std::string::npos) return {};
  std::size_t to = listing.find("THE END", from);
  std::string out;
  for (std::string l : lines_of(listing.substr(from, to == std::string::npos ? std::string::npos : to - from))) {
    while (!l.empty() && (l.back() == ' ' || l.back() == '\r')) l.pop_back();
    if (!l.empty()) out += l + "\n";
  }
  return out;
}

UnitComparison compare_units(const loader::DigitekUnit& ours, const std::string& our_listing,
                             const loader::DigitekUnit& theirs, const std::string& their_listing) {
  UnitComparison c;
  c.name = theirs.name;
  std::string& diff = c.difference;
  // code items
  c.code = ours.code == theirs.code && ours.main == theirs.main && ours.name == theirs.name;
  if (!c.code) {
    std::size_t i = 0;
    while (i < ours.code.size() && i < theirs.code.size() && ours.code[i] == theirs.code[i]) ++i;
    const Dump a = dump(ours), b = dump(theirs);
    if (ours.name != theirs.name || ours.main != theirs.main) {
      diff += "unit header: ours " + std::string(ours.main ? "main " : "subprogram ") + ours.name + ", the original's " +
              (theirs.main ? "main " : "subprogram ") + theirs.name + "\n";
    } else if (i == ours.code.size() || i == theirs.code.size()) {
      diff += "code: ours has " + std::to_string(ours.code.size()) + " items, the original " +
              std::to_string(theirs.code.size()) + "; the first " + std::to_string(i) + " are the same\n";
    } else {
      diff += "code item " + std::to_string(i) + ": ours " + octal(ours.code[i]) + ", the original's " +
              octal(theirs.code[i]) + "\n";
    }
    const std::size_t la = i < a.item_line.size() ? a.item_line[i] : a.lines.size() - 1;
    const std::size_t lb = i < b.item_line.size() ? b.item_line[i] : b.lines.size() - 1;
    diff += context(a, la, "ours") + context(b, lb, "the original");
  }
  // data tables and the closing block
  c.tables = ours.arrays == theirs.arrays && ours.ints == theirs.ints && ours.reals == theirs.reals &&
             ours.int_consts == theirs.int_consts && ours.real_const_words == theirs.real_const_words &&
             ours.tv == theirs.tv && ours.slots == theirs.slots && ours.temps == theirs.temps &&
             ours.arrays_at == theirs.arrays_at && ours.ints_at == theirs.ints_at &&
             ours.reals_at == theirs.reals_at && ours.end == theirs.end && ours.common == theirs.common &&
             ours.externals == theirs.externals;
  if (!c.tables) {
    auto tail = [](const loader::DigitekUnit& u) {
      std::string s = loader::format_digitek_unit(u, pop_name);
      return s.substr(s.find("\nARRAYS") + 1);
    };
    diff += "tables and data area:\n  ours:\n" + tail(ours) + "  the original:\n" + tail(theirs);
  }
  // the typed tables
  const std::string ta = allocation_tables(our_listing), tb = allocation_tables(their_listing);
  c.listing = ta == tb;
  if (!c.listing) diff += "ALLOCATION tables:\n  ours:\n" + ta + "  the original:\n" + tb;
  return c;
}

bool Comparison::identical() const {
  if (!ok) return false;
  for (const auto& u : units)
    if (!u.same()) return false;
  return true;
}

std::string Comparison::report() const {
  if (!ok) return "not compared: " + error + "\n";
  std::string s;
  for (const auto& u : units) {
    s += u.name + ": " + (u.same() ? "identical" : "differs") + (u.code ? "" : " [code]") +
         (u.tables ? "" : " [tables]") + (u.listing ? "" : " [listing]") + (u.syntax ? " [SYNTAX]" : "") + "\n";
    if (!u.same()) s += u.difference;
  }
  return s;
}

Comparison compare_with_digitek(const std::filesystem::path& decks, const std::string& source,
                                const std::string& name) {
  Comparison r;
  const auto theirs = digitek_compile(decks, source, name);
  if (!theirs.ok) {
    r.error = "the Digitek compiler: " + theirs.error;
    return r;
  }
  const auto their_deck = loader::read_digitek_deck(theirs.deck, "the original's deck");
  if (!their_deck.errors.empty()) {
    r.error = their_deck.errors.front().headline();
    return r;
  }
  const auto ours = fortran::compile(source, name);
  if (!ours.ok()) {
    r.error = "our compiler: " + ours.diagnostics.format();
    return r;
  }
  if (ours.units.size() != their_deck.units.size() || ours.units.size() != theirs.units.size()) {
    r.error = "ours compiles " + std::to_string(ours.units.size()) + " units, the original " +
              std::to_string(theirs.units.size()) + " (" + std::to_string(their_deck.units.size()) + " decks)";
    return r;
  }
  // our listing, split per unit at THE END
  std::vector<std::string> our_listings;
  {
    std::string rest = ours.listing;
    for (std::size_t k = 0; k < ours.units.size(); ++k) {
      const auto end = rest.find("THE END");
      const std::size_t cut = end == std::string::npos ? rest.size() : end + 7;
      our_listings.push_back(rest.substr(0, cut));
      rest.erase(0, cut);
    }
  }
  for (std::size_t k = 0; k < ours.units.size(); ++k) {
    r.units.push_back(compare_units(ours.units[k].deck, our_listings[k], their_deck.units[k], theirs.units[k].listing));
    if (theirs.units[k].syntax_error) {
      // the statement the original rejects is left out of its deck; the rest is compared
      UnitComparison& u = r.units.back();
      u.syntax = true;
      std::string marks;
      for (const std::string& l : lines_of(theirs.units[k].listing))
        if (l.rfind("=", 0) == 0) marks = l;
        else if (l == "SYNTAX") u.difference = "the original marks SYNTAX at\n" + marks + "\n" + u.difference;
    }
  }
  r.ok = true;
  return r;
}

}  // namespace sds::toolchain
