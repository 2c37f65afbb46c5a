// go.h — compile, link with the run-time, and run: `sds920 go PROG.f`.
//
//   GoOptions o;  o.sources = {"hello.f"};  o.runtime_dir = "fortran/runtime";
//   GoResult r = go(o, std::cout, std::cerr);   // the typewriter on std::cout
//   r.ok; r.typed == "\r\nHELLO => 1\r\n*STOP*\r\n"
//
// The program is built by build_program() (toolchain/build_program.h).
//
// The operator is the procedure given (GoOptions::procedure, docs/OPERATOR.md) or,
// without one, listings/procedures/go.op (built in): RUN at every PAUSE (the log on
// `err` says "PAUSE n"), the end when the run-time has typed *STOP* and halted. Any
// other stop (a run-time error halt) ends the run with status 1.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace sds::toolchain {

struct GoOptions {
  std::vector<std::filesystem::path> sources;  // .f (FORTRAN) and .s (SYMBOL) files
  std::filesystem::path runtime_dir;           // fortran/runtime
  std::string cards, printer, typewriter, procedure, tape_in, tape_out, punch;  // files
  std::string model = "920";
  std::size_t memory_words = 8192;
  std::uint64_t max_instructions = 2'000'000'000;  // without a procedure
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

}  // namespace sds::toolchain
