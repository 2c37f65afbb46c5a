// cmd_link.cpp — `sds920 link A.rel B.rel ... [--library DIR|FILE] [--memory 8k]
// [--origin 02730] -o PROG.img --map MAP.txt [--tape PROG.ptp] [--deck PROG.cbn]`:
// the linking loader (loader/linker.h). Inputs are our object files or SDS standard
// binary card decks (CBN); errors name the unit and exit 1 with no image written.
//
// `sds920 link --digitek A.bo B.bo ... [--decks DIR] -o PROG.img [--map MAP.txt]`: the
// original FORTRAN loader with the original library and run-time on the emulated 920
// (toolchain/digitek.h), as its operator ran it: --map gets what it typed (the load map,
// the label map, MISSING SUBPROGRAMS), -o the memory after loading.
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "app/loader_files.h"
#include "loader/linker.h"
#include "toolchain/digitek.h"

namespace sds::app {

namespace {

void link_digitek(const std::vector<std::string>& inputs, const std::string& decks_option, const std::string& output,
                  const std::string& map) {
  const auto decks = toolchain::find_digitek_decks(decks_option, source_tree());
  if (!decks.ok()) {
    std::cerr << "sds920 link --digitek: " << decks.error << "\n";
    return;
  }
  std::vector<std::vector<std::uint8_t>> objects;
  for (const auto& f : inputs) {
    auto b = read_bytes(f);
    if (!b) {
      std::cerr << f << ": cannot open\n";
      return;
    }
    objects.push_back(std::move(*b));
  }
  const auto l = toolchain::digitek_load(decks.dir, objects);
  bool written = true;
  if (map == "-") std::cout << l.typed;
  else if (!map.empty()) written = write_output(map, l.typed);
  if (!l.ok) {
    std::cerr << "sds920 link --digitek: " << l.error << "\n";
    return;
  }
  if (!write_output(output, loader::write_image(l.image)) || !written) return;
  exit_status() = 0;
}

}  // namespace

void add_link_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("link", "Link object files and library decks into a memory image");
  static std::vector<std::string> inputs, libraries;
  static std::string output, map, tape, deck, memory = "8k", origin, start, decks;
  static bool digitek = false;
  cmd->add_option("files", inputs, "object files (.rel) or binary card decks, in load order")->required();
  cmd->add_option("--library", libraries, "library file or directory, searched until closure (repeatable)");
  cmd->add_option("--memory", memory, "installed memory: 4k, 8k, 12k or 16k");
  cmd->add_option("--origin", origin, "octal origin of the first relocatable unit (default: after the resident run-time)");
  cmd->add_option("--start", start, "octal start address (default: the first unit's END address)");
  cmd->add_option("-o,--output", output, "memory image (.img)")->required();
  cmd->add_option("--map", map, "write the memory map (memo Appendix D layout) here; - for stdout");
  cmd->add_option("--tape", tape, "also punch a self-loading paper tape (SIMH .ptp)");
  cmd->add_option("--deck", deck, "also punch a self-loading binary card deck (SIMH .cbn)");
  cmd->add_flag("--digitek", digitek, "load with the original 1965-66 FORTRAN loader, library and run-time on the emulated 920");
  cmd->add_option("--decks", decks, "folder of the original decks (default: $SDS920_DIGITEK_DECKS, ../shared/...)");
  cmd->callback([] {
    exit_status() = 1;
    if (digitek) {
      link_digitek(inputs, decks, output, map);
      return;
    }
    std::vector<Diagnostic> errors;
    std::vector<loader::ObjectUnit> units, lib;
    for (const auto& f : inputs) read_units(f, units, errors);
    for (const auto& f : libraries) read_library(f, lib, errors);
    loader::LinkOptions opt;
    auto mem = parse_memory(memory);
    if (!mem) errors.push_back(Diagnostic{"--memory " + memory, {}, "expected 4k, 8k, 12k or 16k", "", ""});
    else opt.memory_words = *mem;
    if (!origin.empty()) {
      if (auto o = parse_octal(origin)) opt.origin = *o;
      else errors.push_back(Diagnostic{"--origin " + origin, {}, "expected an octal address", "", ""});
    }
    if (!start.empty()) {
      if (auto s = parse_octal(start)) opt.start = *s;
      else errors.push_back(Diagnostic{"--start " + start, {}, "expected an octal address", "", ""});
    }
    if (!errors.empty()) {
      for (const auto& e : errors) std::cerr << e << "\n";
      return;
    }
    auto r = loader::link(units, lib, opt);
    if (!r.ok()) {
      for (const Diagnostic& d : r.diagnostics) std::cerr << "link: " << d.str();
      return;
    }
    if (!write_output(output, loader::write_image(r.image))) return;
    if (map == "-") std::cout << r.map;
    else if (!map.empty() && !write_output(map, r.map)) return;
    for (auto [path, punched] : {std::pair{tape, &loader::punch_tape}, std::pair{deck, &loader::punch_deck}}) {
      if (path.empty()) continue;
      auto p = punched(r.image);
      if (!p.error.empty()) {
        std::cerr << path << ": " << p.error << "\n";
        return;
      }
      if (!write_bytes(path, p.bytes.data(), p.bytes.size())) return;
    }
    exit_status() = 0;
  });
}

}  // namespace sds::app
