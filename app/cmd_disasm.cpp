// cmd_disasm.cpp — `sds920 disasm FILE [--cpu 920|930]`: object files, memory images,
// self-loading tapes and decks (what `link` writes) and SDS standard binary card decks,
// disassembled from the one ISA table (disasm.h).
//
//   sds920 disasm demo.rel   ->  "R 00000  07600004 R  LDA 4"
//   sds920 disasm prog.img   ->  "01000  07600200  LDA 200"
//   sds920 disasm flib_corrected -> per deck: DEF/REF names, then its words
//   sds920 disasm hello.bo   ->  the Digitek compiler's items, then the unit as loaded
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/loader_files.h"
#include "emulator/disasm.h"
#include "fortran/runtime_abi.h"
#include "loader/digitek_deck.h"
#include "toolchain/console_load.h"

namespace sds::app {
namespace {

void print_unit(const loader::ObjectUnit& u, Model model) {
  std::cout << "UNIT " << (u.name.empty() ? "(unnamed)" : u.name) << "  " << u.source << "  size " << u.size
            << " (" << octal(u.size, 5) << ")";
  if (u.common) std::cout << "  COMMON " << u.common;
  std::cout << "\n";
  for (const auto& d : u.defs) std::cout << "  DEF " << d.name << " " << octal(d.value, 5) << (d.relocatable ? " R" : "") << "\n";
  for (const auto& r : u.refs) std::cout << "  REF " << r << "\n";
  auto words = u.words;
  std::stable_sort(words.begin(), words.end(), [](const auto& a, const auto& b) {
    return std::pair(a.section, a.location) < std::pair(b.section, b.location);
  });
  for (const auto& w : words) {
    const char mark = w.reloc == loader::Reloc::Relative ? 'R' : w.reloc == loader::Reloc::Common ? 'C'
                    : w.reloc == loader::Reloc::External ? 'X' : ' ';
    std::cout << (w.section == loader::Section::Absolute ? "A " : "R ") << octal(w.location, 5) << "  "
              << octal(w.value) << " " << mark << "  " << disassemble(w.value, model);
    if (w.reloc == loader::Reloc::External) std::cout << "  +" << w.external;
    std::cout << "\n";
  }
  if (u.start) std::cout << "  START " << octal(u.start->value, 5) << (u.start->reloc == loader::Reloc::Relative ? " R" : "") << "\n";
}

}  // namespace

void add_disasm_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("disasm", "Disassemble an object file, a memory image or a binary card deck");
  static std::string file, model = "920";
  cmd->add_option("file", file, ".rel object, .img image, .ptp tape, self-loading deck or CBN card deck")->required();
  cmd->add_option("--cpu", model, "decode for this model")->check(CLI::IsMember({"920", "930"}));
  cmd->callback([] {
    const Model m = model == "930" ? k930 : k920;
    exit_status() = 1;
    auto bytes = read_bytes(file);
    if (!bytes) {
      std::cerr << file << ": cannot open\n";
      return;
    }
    const std::string_view text(reinterpret_cast<const char*>(bytes->data()), bytes->size());
    if (loader::looks_like_object(text)) {
      auto r = loader::read_objects(text, file);
      for (const auto& e : r.errors) std::cerr << e << "\n";
      for (const auto& u : r.units) print_unit(u, m);
      exit_status() = r.errors.empty() ? 0 : 1;
      return;
    }
    const bool tape = file.size() > 4 && file.substr(file.size() - 4) == ".ptp";
    auto deck = bytes->size() % 160 == 0 ? loader::read_deck(*bytes, file, 16384) : loader::ImageReadResult{};
    if (loader::looks_like_image(text) || tape || deck.image) {
      auto r = deck.image ? std::move(deck) : loader::read_image_file(file, 16384);
      if (!r.image) {
        std::cerr << r.error << "\n";
        return;
      }
      std::cout << "IMAGE " << file << "  memory " << r.image->memory_words;
      if (r.image->start) std::cout << "  start " << octal(*r.image->start, 5);
      std::cout << "\n";
      for (auto [a, n] : r.image->blocks())
        for (Word i = 0; i < n; ++i)
          std::cout << octal(a + i, 5) << "  " << octal(r.image->words[a + i]) << "  "
                    << disassemble(r.image->words[a + i], m) << "\n";
      exit_status() = 0;
      return;
    }
    if (bytes->size() % 160 != 0) {
      std::cerr << file << ": not an object file (SDSREL), image (SDSIMG), .ptp tape or CBN card deck\n";
      return;
    }
    if (loader::looks_like_digitek_deck(*bytes)) {
      // The original FORTRAN compiler's object deck: its items, then the unit as the
      // FORTRAN loader lays it out.
      auto r = loader::read_digitek_deck(*bytes, file);
      for (const auto& e : r.errors) std::cerr << e << "\n";
      bool ok = r.errors.empty();
      std::cout << "FORTRAN OBJECT DECK " << file << ": " << r.units.size() << " units\n";
      for (const auto& du : r.units) {
        std::cout << loader::format_digitek_unit(du, [](Word pop) {
          const auto* p = fortran::abi::pop_by_code(pop);
          return p ? std::string(p->name) : std::string();
        });
        auto o = loader::digitek_to_object(du);
        for (const auto& e : o.errors) std::cerr << e << "\n";
        ok = ok && o.errors.empty();
        print_unit(o.unit, m);
      }
      exit_status() = ok ? 0 : 1;
      return;
    }
    auto d = loader::read_standard_binary(*bytes, file);
    for (const auto& e : d.errors) std::cerr << e << "\n";
    if (d.records.empty()) {
      if (d.errors.empty()) std::cerr << file << ": not an object file, image, tape or binary card deck\n";
      return;
    }
    std::cout << "DECK " << file << ": " << d.records.size() << " standard binary records (checksums good), "
              << d.catalog.size() << " text cards, " << d.other_cards << " other cards, " << d.units.size()
              << " units\n";
    for (const auto& u : d.units) print_unit(u, m);
    exit_status() = d.errors.empty() ? 0 : 1;
  });
}

}  // namespace sds::app
