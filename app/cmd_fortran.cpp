// cmd_fortran.cpp — `sds920 fortran FILE.f [-o FILE.s] [--listing FILE.lst] [--deck FILE.bo]
// [--digitek [--decks DIR]]`: the FORTRAN II compiler (fortran/compiler.h), or the original
// 1965-66 Digitek compiler on the emulated 920 (toolchain/digitek.h).
//
//   sds920 fortran intrkpmc.f -o intrkpmc.s --listing intrkpmc.lst
//   -> intrkpmc.s (assembly for `sds920 asm`), the listing with PROGRAM ALLOCATION etc.;
//      errors on stderr as file:line:col with the card and a caret, exit status 1.
//   sds920 fortran intrkpmc.f --deck intrkpmc.bo
//   -> also the object deck as the original compiler punches it (loader/digitek_deck.h),
//      for the original FORTRAN loader (`sds920 link --digitek`) or `sds920 link`.
//   sds920 fortran --compare intrkpmc.f
//   -> "INTRKPMC: identical" or where our deck or tables first differ from the original's
//      (toolchain/compare.h); exit status 1 if any unit differs.
//   sds920 fortran --digitek intrkpmc.f --listing intrkpmc.lst --deck intrkpmc.bo
//   -> the original compiler deck compiles it on the emulated 920, unit by unit as its
//      operator ran it: its typed listing and its punched object deck.
//
// Without -o the assembly goes next to the source (FILE.s); `-o FILE.rel` assembles every
// unit (loader/assembler.h) and writes their relocatable objects into one file for
// `sds920 link`. Without --listing no listing is written.
// Known inaccuracies: an assembler error in generated code (a compiler bug) is reported
// against the generated text, not the FORTRAN card.
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "app/loader_files.h"
#include "emulator/input_file.h"
#include "fortran/compiler.h"
#include "loader/assembler.h"
#include "loader/digitek_deck.h"
#include "loader/object.h"
#include "toolchain/compare.h"
#include "toolchain/digitek.h"

namespace sds::app {
namespace {

bool write_text(const std::string& path, const std::string& text) { return write_output(path, text); }

// The original compiler on the emulated 920.
void run_digitek(const std::string& input, const std::string& source, const std::string& decks_option,
                 const std::string& listing, const std::string& deck) {
  const auto decks = toolchain::find_digitek_decks(decks_option, source_tree());
  if (!decks.ok()) {
    std::cerr << "sds920 fortran --digitek: " << decks.error << "\n";
    exit_status() = 1;
    return;
  }
  const auto c = toolchain::digitek_compile(decks.dir, source, input);
  if (!c.ok) {
    std::cerr << input << ": the Digitek compiler: " << c.error << "\n";
    exit_status() = 1;
    return;
  }
  if (!listing.empty() && !write_text(listing, c.typed)) exit_status() = 1;
  else if (listing.empty()) std::cout << c.typed;
  if (!deck.empty() && !write_bytes(deck, c.deck.data(), c.deck.size())) exit_status() = 1;
  int marked = 0;
  for (const auto& u : c.units) marked += u.syntax_error;
  std::cerr << input << ": " << c.units.size() << " unit" << (c.units.size() == 1 ? "" : "s") << " compiled by the "
            << "Digitek compiler, " << c.deck.size() / 160 << " cards punched";
  if (marked) std::cerr << "; " << marked << " with SYNTAX marks (the listing shows where)";
  std::cerr << "\n";
  if (marked) exit_status() = 1;
}

// Ours against the original, unit by unit.
void run_compare(const std::string& input, const std::string& source, const std::string& decks_option) {
  const auto decks = toolchain::find_digitek_decks(decks_option, source_tree());
  if (!decks.ok()) {
    std::cerr << "sds920 fortran --compare: " << decks.error << "\n";
    exit_status() = 1;
    return;
  }
  const auto c = toolchain::compare_with_digitek(decks.dir, source, input);
  std::cout << c.report();
  if (!c.identical()) exit_status() = 1;
}

}  // namespace

void add_fortran_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("fortran", "Compile a FORTRAN II source deck to SDS assembly");
  static std::string input, output, listing, deck, decks;
  static bool digitek = false, compare = false;
  cmd->add_option("FILE", input, "FORTRAN II source, one card per line")->required();
  cmd->add_option("-o,--output", output, "assembly output (default FILE.s)");
  cmd->add_option("--listing", listing, "write the compiler listing here");
  cmd->add_option("--deck", deck, "also punch the object deck in the original compiler's format (SIMH CBN)");
  cmd->add_flag("--digitek", digitek, "compile with the original 1965-66 Digitek compiler on the emulated 920");
  cmd->add_flag("--compare", compare,
                "compile with ours and with the original compiler and report, unit by unit, where the "
                "object decks or the ALLOCATION tables differ (exit 1 if they do)");
  cmd->add_option("--decks", decks,
                  "folder of the Digitek decks (default: $SDS920_DIGITEK_DECKS, else "
                  "../shared/sds-software/decks/fortran beside the source tree)");
  cmd->callback([] {
    std::ifstream in(input, std::ios::binary);
    if (!in) {
      std::cerr << input << ": cannot open\n";
      exit_status() = 1;
      return;
    }
    std::string source, error;
    if (!read_limited(in, input, kMaxSourceBytes, "source", source, error)) {
      std::cerr << error << "\n";
      exit_status() = 1;
      return;
    }
    if (compare) {
      run_compare(input, source, decks);
      return;
    }
    if (digitek) {
      if (!output.empty()) {
        std::cerr << "sds920 fortran --digitek: the original compiler writes a listing and an object deck "
                     "(--listing, --deck), no assembly (-o)\n";
        exit_status() = 1;
        return;
      }
      run_digitek(input, source, decks, listing, deck);
      return;
    }
    auto r = sds::fortran::compile(source, input);
    if (!listing.empty() && !write_text(listing, r.listing)) exit_status() = 1;
    if (!r.ok()) {
      std::cerr << r.diagnostics.format();
      std::cerr << r.diagnostics.count() << " error" << (r.diagnostics.count() == 1 ? "" : "s")
                << "; no code written\n";
      exit_status() = 1;
      return;
    }
    std::string out = output;
    if (out.empty()) {
      auto dot = input.rfind('.');
      out = (dot == std::string::npos ? input : input.substr(0, dot)) + ".s";
    }
    std::string text = r.assembly;
    if (out.size() > 4 && out.substr(out.size() - 4) == ".rel") {
      text.clear();
      for (const auto& u : r.units) {
        auto a = sds::loader::assemble(u.assembly, input + ":" + u.name + ".s");
        if (!a.ok()) {
          std::cerr << a.errors() << "internal error: the generated assembly of " << u.name
                    << " does not assemble; write it with -o FILE.s to inspect it\n";
          exit_status() = 1;
          return;
        }
        text += sds::loader::write_object(*a.unit);
      }
    }
    if (!write_text(out, text)) {
      exit_status() = 1;
      return;
    }
    if (!deck.empty()) {
      std::vector<loader::DigitekUnit> units;
      for (const auto& u : r.units) units.push_back(u.deck);
      const auto cards = loader::punch_digitek_deck(units);
      if (!write_bytes(deck, cards.data(), cards.size())) {
        exit_status() = 1;
        return;
      }
    }
    for (const auto& u : r.units)
      std::cerr << u.name << ": " << u.words << " words (" << u.code_words << " before BASE)\n";
  });
}

}  // namespace sds::app
