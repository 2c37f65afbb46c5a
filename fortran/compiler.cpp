// compiler.cpp — drives the phases unit by unit and builds the listing.
//
//   compile(src, "a.f").listing: "=     1        PRINT 13" ... "PROGRAM ALLOCATION" ... "THE END"
//
// Known inaccuracies: as compiler.h (no page layout of the typewriter listing).
#include "fortran/compiler.h"

#include "fortran/cards.h"
#include "fortran/codegen.h"
#include "fortran/parser.h"
#include "fortran/sema.h"

namespace sds::fortran {

namespace {

std::string listing_card(const std::string& text) {
  // the original typed ( ) as [ ] (fortran2.md §3.1)
  std::string t = text;
  for (char& c : t) {
    if (c == '(') c = '[';
    else if (c == ')') c = ']';
  }
  return t;
}

std::string number6(int n) {
  std::string s = std::to_string(n);
  return std::string(s.size() < 6 ? 6 - s.size() : 0, ' ') + s;
}

}  // namespace

CompileResult compile(std::string_view source, const std::string& filename) {
  CompileResult r;
  r.diagnostics = Diagnostics(filename);
  Diagnostics& d = r.diagnostics;
  Deck deck = read_cards(source, d);
  std::string assembly;
  for (const UnitCards& uc : deck.units) {
    std::size_t errors_before = d.count();
    UnitAst ast = parse_unit(uc, d);
    std::unique_ptr<Sema> sema = analyze(ast, d);
    CompiledUnit cu;
    cu.name = ast.name;
    Layout lay;
    std::vector<const Symbol*> program;
    bool unit_ok = d.count() == errors_before;
    if (unit_ok) {
      CodeGen cg = generate(*sema, d);
      // The unit's code and data, more than a 920 can hold: the assembler would refuse
      // the generated code; reported here, at the unit's END card.
      if (d.count() == errors_before && cg.words > kMaxUnitWords && !uc.cards.empty())
        d.error({uc.cards.back().line, 7},
                "this unit needs " + std::to_string(cg.words) + " words of code and data, more than the largest 920 memory (" +
                    std::to_string(kMaxUnitWords) + " words)",
                uc.cards.back().text);
      unit_ok = d.count() == errors_before;
      lay = cg.layout;
      cu.assembly = cg.assembly;
      cu.deck = cg.deck;
      cu.deck.source = filename;
      cu.temp_words = cg.temp_words;
      cu.words = cg.words;
      cu.code_words = cg.code_words;
      cu.labels = cg.labels;
      program = cg.program_allocation;
    } else {
      lay = layout(*sema, 0);
      program = program_allocation_order(*sema);
    }
    d.sort_from(errors_before);
    // listing: every card numbered, errors under their card, then the allocation
    std::vector<Diagnostic> mine(d.list().begin() + static_cast<long>(errors_before), d.list().end());
    int n = 0;
    for (const Card& c : uc.cards) {
      r.listing += "=" + number6(++n) + "  " + listing_card(c.text) + "\n";
      for (const Diagnostic& x : mine)
        if (x.pos.line == c.line)
          r.listing += std::string(static_cast<std::size_t>(8 + std::max(0, x.pos.col - 1)), ' ') + "^ " + x.message + "\n";
    }
    r.listing += "\n\n" + allocation_listing(*sema, lay, program) + "\n";
    for (const Symbol* s : sema->common_listing) cu.common.push_back({s->name, false, s->common_addr});
    for (const Symbol* s : program)
      cu.program.push_back({s->name, s->dummy, s->dummy ? 0u : static_cast<unsigned>(lay.addr.count(s) ? lay.addr.at(s) : 0)});
    for (const Symbol* s : sema->externals) cu.subprograms.push_back(s->name);
    if (unit_ok) assembly += cu.assembly + "\n";
    r.units.push_back(std::move(cu));
  }
  if (deck.units.empty() && !d.any()) d.error({1, 1}, "no program unit in the source");
  if (!d.any()) r.assembly = assembly;
  return r;
}

}  // namespace sds::fortran
