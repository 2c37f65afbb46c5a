// cmd_fortran.cpp — `sds920 fortran FILE.f [-o FILE.s] [--listing FILE.lst]`: the
// FORTRAN II compiler (fortran/compiler.h).
//
//   sds920 fortran intrkpmc.f -o intrkpmc.s --listing intrkpmc.lst
//   -> intrkpmc.s (assembly for `sds920 asm`), the listing with PROGRAM ALLOCATION etc.;
//      errors on stderr as file:line:col with the card and a caret, exit status 1.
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
#include "fortran/compiler.h"
#include "loader/assembler.h"
#include "loader/object.h"

namespace sds::app {

void add_fortran_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("fortran", "Compile a FORTRAN II source deck to SDS assembly");
  static std::string input, output, listing;
  cmd->add_option("FILE", input, "FORTRAN II source, one card per line")->required();
  cmd->add_option("-o,--output", output, "assembly output (default FILE.s)");
  cmd->add_option("--listing", listing, "write the compiler listing here");
  cmd->callback([] {
    std::ifstream in(input, std::ios::binary);
    if (!in) {
      std::cerr << input << ": cannot open\n";
      exit_status() = 1;
      return;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    auto r = sds::fortran::compile(ss.str(), input);
    if (!listing.empty()) {
      std::ofstream l(listing, std::ios::binary);
      l << r.listing;
      if (!l) {
        std::cerr << listing << ": cannot write\n";
        exit_status() = 1;
      }
    }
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
    std::ofstream o(out, std::ios::binary);
    o << text;
    if (!o) {
      std::cerr << out << ": cannot write\n";
      exit_status() = 1;
      return;
    }
    for (const auto& u : r.units)
      std::cerr << u.name << ": " << u.words << " words (" << u.code_words << " before BASE)\n";
  });
}

}  // namespace sds::app
