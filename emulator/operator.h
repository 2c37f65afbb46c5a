// operator.h — the 1965 operator: a procedure file that answers the machine's halts and
// PAUSEs, and an interactive console mode.
//
//   # the memo's breakpoint run (docs/OPERATOR.md)
//   console att cr gasifier.cbn     <- any console command, before the start
//   start boot cr                   <- boot cr | boot ptr | go ADDR | continue
//   limit halts 20                  <- stop after 20 halts / pauses
//   limit time 900                  <- ... or 900 s of emulated time
//   limit typed "END OF RUN"        <- ... or when the typewriter prints this
//   on pause 1                      <- the machine halted at PAUSE 1 (HLT; NOP 1)
//     switch 1 on
//     type "0.25  1.5"              <- a line typed at the typewriter (CR added)
//     run                           <- press RUN
//   on halt 00224                   <- a HLT leaving P = 00224 (octal)
//     stop
//   on pause 3 once                 <- answers one PAUSE 3 only (the next one falls
//     run                              through to a later block)
//   on typed "L,C[L]" once          <- as soon as the typewriter has printed this,
//     type "8,3.27,"                   without a stop: the machine keeps running
//     wait 1                        <- let it run 1 s of emulated time
//     switch 1 on
//
//   Operator op(machine, std::cout);
//   std::string err = op.load("run.op");       // "run.op:7: unknown action 'swich'"
//   int status = op.run();                     // 0 when a stop/limit ended it
//
// A stop that no `on` block answers ends the procedure (status 1), and so do errors
// of the machine (I/O error, unassigned instruction) unless an `on error` block is
// given. Known inaccuracies: the operator is instantaneous (no think time is added to
// the emulated clock between halts).
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "emulator/machine.h"

namespace sds {

class Operator {
 public:
  Operator(Machine& m, std::ostream& log) : m_(m), log_(log) {}

  // Parses a procedure; returns "" or "file:line: message".
  std::string load(const std::string& path);
  std::string parse(const std::string& text, const std::string& name);
  // Runs the procedure: console lines, start, then answer stops until a limit.
  int run();
  // Interactive terminal mode: the typewriter on the terminal, keys go to its
  // keyboard; ^B 1-4 toggles a breakpoint switch, ^R presses RUN, ^E halts, ^Q quits.
  int interactive(bool real_time);

  unsigned halts() const { return halts_; }

  struct Action {
    enum Kind { Switch, Type, Run, Stop, Console, Wait } kind = Run;
    int n = 0;
    bool on = false;
    std::string text;
    double seconds = 0;  // Wait
  };
  struct Block {
    enum Kind { Pause, Halt, AnyHalt, Error, Any, Typed } kind = Any;
    Word value = 0;         // Pause: N; Halt: P; Typed: the occurrence that fires it
    std::string text;       // Typed
    bool once = false;      // answers one stop / fires once, then is skipped
    bool used = false;
    std::size_t scan = 0;   // Typed: the paper before this has been looked at
    unsigned seen = 0;      // Typed: occurrences found so far
    std::vector<Action> actions;
    int line = 0;
  };

 private:
  enum class Outcome { Run, Hold, End };  // after a block: RUN pressed, not pressed, stop
  Block* match(const Stop& s);
  Outcome act(Block& b);
  // Fires the first `on typed` block whose text has appeared; Hold if none did.
  Outcome watch_paper(bool& fired);
  bool start();

  Machine& m_;
  std::ostream& log_;
  std::string name_;
  std::vector<std::string> console_;
  std::string start_ = "continue";
  unsigned max_halts_ = 1000;
  double max_seconds_ = 0;
  std::string typed_;
  std::vector<Block> blocks_;
  bool has_typed_ = false;
  std::map<std::string, std::size_t> typed_at_;  // per text: the paper read so far
  std::vector<Stop> pending_;  // a stop that came during a `wait`
  unsigned halts_ = 0;
};

}  // namespace sds
