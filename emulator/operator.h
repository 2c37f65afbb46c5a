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
    enum Kind { Switch, Type, Run, Stop, Console } kind;
    int n = 0;
    bool on = false;
    std::string text;
  };
  struct Block {
    enum Kind { Pause, Halt, AnyHalt, Error, Any } kind;
    Word value = 0;
    std::vector<Action> actions;
    int line = 0;
  };

 private:
  const Block* match(const Stop& s) const;
  bool act(const Block& b);  // false: stop the procedure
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
  unsigned halts_ = 0;
};

}  // namespace sds
