// cmd_asm.cpp — `sds920 asm FILE.s [-o FILE.rel] [--listing FILE.lst] [--deck FILE.bo]`:
// assemble one unit (loader/assembler.h); --deck also punches it in SDS standard binary
// (loader/sds_binary.h), which the original FORTRAN loader loads like a library deck. Errors go to stderr as file:line:col with the line and a caret;
// a unit with errors writes no object file and exits 1.
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/commands.h"
#include "app/loader_files.h"
#include "loader/assembler.h"
#include "loader/sds_binary.h"
#include "emulator/input_file.h"

namespace sds::app {

void add_asm_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("asm", "Assemble an SDS SYMBOL-style source into a relocatable object file");
  static std::string input, output, listing, deck;
  cmd->add_option("file", input, "assembly source (.s)")->required();
  cmd->add_option("-o,--output", output, "object file (default: the source name with .rel)");
  cmd->add_option("--listing", listing, "write an SDS-style listing here");
  cmd->add_option("--deck", deck, "also punch the unit in SDS standard binary (CBN cards) here");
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
    auto r = loader::assemble(source, input);
    if (!listing.empty() && !write_output(listing, r.listing)) exit_status() = 1;
    if (!r.ok()) {
      std::cerr << r.errors() << r.diagnostics.size() << (r.diagnostics.size() == 1 ? " error" : " errors")
                << " in " << input << "; no object written\n";
      exit_status() = 1;
      return;
    }
    std::string out = output;
    if (out.empty()) {
      auto dot = input.rfind('.');
      auto slash = input.rfind('/');
      out = (dot != std::string::npos && (slash == std::string::npos || dot > slash) ? input.substr(0, dot) : input) + ".rel";
    }
    if (!write_output(out, loader::write_object(*r.unit))) exit_status() = 1;
    if (!deck.empty()) {
      const auto b = loader::write_standard_binary(*r.unit);
      for (const Diagnostic& e : b.errors) std::cerr << input << ": " << e << "\n";
      if (!b.ok()) {
        std::cerr << "no standard binary deck written\n";
        exit_status() = 1;
        return;
      }
      if (!write_bytes(deck, b.bytes.data(), b.bytes.size())) exit_status() = 1;
    }
  });
}

}  // namespace sds::app
