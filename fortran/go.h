// go.h — compile, link with the run-time, and run: `sds920 go PROG.f`.
//
//   GoOptions o;  o.sources = {"hello.f"};  o.runtime_dir = "fortran/runtime";
//   GoResult r = go(o, std::cout, std::cerr);   // the typewriter on std::cout
//   r.ok; r.typed == "\r\nHELLO => 1\r\n*STOP*\r\n"
//
// build_program() is the toolchain in one call, used by `go` and by the reproduction
// (listings/reproduce.h): FORTRAN units through the compiler, .s files through the
// assembler, then the run-time — the resident units of fortran/runtime (stmt io fmt conv
// fp math, and every math*.s with absolute words, such as 230SYS) always, the other
// math*.s decks as a library searched for what the program calls.
//
// Without an operator procedure, `go` is the plainest operator: it presses RUN at every
// PAUSE (reporting it on `err`) and ends when the run-time has typed *STOP*. Any other
// halt (a run-time error) ends the run with status 1.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "emulator/cpu.h"
#include "loader/linker.h"

namespace sds::fortran {

// Throws std::runtime_error carrying the located diagnostics of the first unit that fails.
loader::LinkResult build_program(const std::vector<std::filesystem::path>& sources,
                                 const std::filesystem::path& runtime_dir, std::size_t memory_words = 8192);

struct GoOptions {
  std::vector<std::filesystem::path> sources;  // .f (FORTRAN) and .s (SYMBOL) files
  std::filesystem::path runtime_dir;           // fortran/runtime
  std::string cards, printer, typewriter, procedure, tape_in, tape_out, punch;  // files
  std::string model = "920";
  std::size_t memory_words = 8192;
  std::uint64_t max_instructions = 2'000'000'000;
};

struct GoResult {
  bool ok = false;
  int status = 0;     // exit status for the CLI
  std::string error;  // what went wrong
  std::string map;
  std::string typed;  // everything the typewriter typed
  double emulated_s = 0;
};

GoResult go(const GoOptions& o, std::ostream& typewriter, std::ostream& err);

}  // namespace sds::fortran
