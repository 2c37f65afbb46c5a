// go.h — compile, link with the run-time, and run: `sds920 go PROG.f`.
//
//   GoOptions o;  o.sources = {"hello.f"};  o.runtime_dir = "fortran/runtime";
//   GoResult r = go(o, std::cout, std::cerr);   // typewriter and printer on std::cout
//   r.ok; r.typed == "\r\nHELLO => 1\r\n*STOP*\r\n"; r.emulated_s, r.instructions
//
// The program is built by build_program() (toolchain/build_program.h).
//
// The typewriter and the line printer go to `out` unless a file is named for them; when
// both go to `out` they share it, so their lines come in the order the 920 printed them.
// `keyboard` lines answer ACCEPT: when the program waits at the typewriter's keyboard,
// the next line is typed ("-": read from standard input, a line when it is asked for).
//
// The operator is the procedure given (GoOptions::procedure, docs/OPERATOR.md) or,
// without one, listings/procedures/go.op (built in): RUN at every PAUSE (the log on
// `err` says "PAUSE n"), the end when the run-time has typed *STOP* and halted. The
// run-time's STOP halt ends a given procedure normally too, when no block answers it.
// Any other stop (a run-time error halt) ends the run with status 1, and so do the
// limits: max_seconds of 920 time and max_instructions (docs/OPERATOR.md, "Limits"),
// whose message names the limit, P, the unit and statement, and the 920 time.
//
// time_statement: the run is profiled (emulator/profile.h; the 920 time is the same, the
// host is slower). Statement N's code runs from its label ZZLn to the next statement
// label of its unit, so unlabelled statements after it count with it. Every FORTRAN
// unit is a program region, the rest of core (run-time, library, POP vector) leaves: a
// call from statement N is charged to it until a FORTRAN unit's code runs again.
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
  std::string keyboard;                        // lines for ACCEPT; "-" = standard input
  std::string model = "920";
  std::size_t memory_words = 8192;
  // The run's limits (Machine::Limits); 0 = none. Four hours of 920 time are at most
  // 1.8 billion instructions (one 8 us cycle each); the instruction limit, a few host
  // seconds, comes first for a runaway.
  double max_seconds = 4 * 3600;
  std::uint64_t max_instructions = 1'000'000'000;
  // Time the statement labelled N of the first unit that has it (0: none): the 920 time
  // from each arrival at its first word until the program reaches another statement
  // label of a FORTRAN unit, run-time and library calls included (GoResult::timed_*).
  int time_statement = 0;
};

struct GoResult {
  bool ok = false;
  int status = 0;     // exit status for the CLI
  std::string error;  // what went wrong
  std::string map;
  std::string typed;  // everything the typewriter typed
  std::string ended;  // how the run ended: "STOP", "limit max-seconds ...", a stop message
  double emulated_s = 0;
  std::uint64_t instructions = 0;
  // --time-statement N: where statement N is ("MAIN, statement N"), how often it ran,
  // and its 920 time in all (µs).
  std::string timed_where;
  std::uint64_t timed_count = 0;
  double timed_us = 0;
};

GoResult go(const GoOptions& o, std::ostream& out, std::ostream& err);

}  // namespace sds::toolchain
