// operator.h — the 1965 operator: a procedure file that answers the machine's halts and
// PAUSEs, and an interactive console mode. The only code that answers them: every run of
// the memo's program, `sds920 go` and the reproduction play a procedure
// (listings/procedures/*.op, docs/OPERATOR.md).
//
//   # the memo's breakpoint run (docs/OPERATOR.md)
//   param CARDS ${DIR}/deck.cbn     <- a parameter (set by the caller, or this default)
//   console att cr ${CARDS}         <- any console command, before the start
//   start boot cr                   <- boot cr | boot ptr | go ADDR | continue
//   limit halts 20                  <- stop after 20 halts / pauses
//   limit time 900                  <- ... or 900 s of emulated time from the start
//   limit typed "END OF RUN"        <- ... or when the typewriter prints this
//   limit reader-empty 600          <- status 1: the reader empty 600 s without a halt
//   limit no-halt 14400             <- status 1: 4 hours of 920 time without a halt
//   on pause 1                      <- the machine halted at PAUSE 1 (HLT; NOP 1)
//     switch 1 on
//     type "0.25  1.5"              <- a line typed at the typewriter (CR added)
//     run                           <- press RUN
//     wait 3                        <- let it run 3 s of emulated time
//     switch 1 off                     (then the next action)
//   on pause 2-4 once               <- any of PAUSE 2, 3, 4, answered once
//     run
//   on halt 00224                   <- a HLT (not a PAUSE) leaving P = 00224 (octal)
//     stop
//   on any after "*STOP*"           <- any stop, once the typewriter has printed *STOP*
//     stop
//   on halt if reader empty         <- a halt that finds the card reader's hopper empty
//     stop
//   on typed "L,C[L]" once          <- as soon as the typewriter has printed this,
//     type "8,3.27,"                   without a stop: the machine keeps running
//     wait keys                     <- until the program has read the keys
//   on line "RPM"                   <- each line holding RPM, once it is typed to its end
//     mark cycle                    <- the caller picks up the time, the D-A samples ...
//
//   Operator op(machine, std::cout);
//   op.set("CARDS", "my.cbn");
//   std::string err = op.load("run.op");       // "run.op:7: unknown action 'swich' (...)"
//   int status = op.run();                     // 0 when a stop/limit ended it
//   op.marks()[0].seconds;  op.pauses();  op.ending();
//
// A stop that no `on` block answers ends the procedure (status 1), and so do errors
// of the machine (I/O error, unassigned instruction) unless an `on error` block is
// given. The operator looks at the machine every 0.05 s of emulated time while it runs
// when the procedure has `on typed`/`on line` blocks or the caller set on_look(); a look
// is not a stop (emulator/machine.h: nothing is drained or flushed), so looking does not
// change the run. Known inaccuracies: the operator is instantaneous (no think time is
// added to the emulated clock between halts).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "emulator/machine.h"

namespace sds {

class Operator {
 public:
  Operator(Machine& m, std::ostream& log) : m_(m), log_(log) {}

  // A parameter's value, overriding the procedure's `param NAME DEFAULT` (set before
  // load/parse; a name the procedure does not declare is an error there).
  void set(const std::string& name, const std::string& value) { set_[name] = value; }
  // Parses a procedure; returns "" or "file:line: message". ${DIR} is the file's folder.
  std::string load(const std::string& path);
  std::string parse(const std::string& text, const std::string& name, const std::string& dir = ".");
  // Runs the procedure: console lines, start, then answer stops until a limit.
  int run();
  // Interactive terminal mode: the typewriter on the terminal, keys go to its
  // keyboard; ^B 1-4 toggles a breakpoint switch, ^R presses RUN, ^E halts, ^Q quits.
  int interactive(bool real_time);

  // The caller's own look at the running machine, at each of the operator's looks
  // (every 0.05 s of emulated time); returning false ends the procedure (status 0).
  void on_look(std::function<bool()> f) { look_ = std::move(f); }
  // Lines for the typewriter's keyboard (`sds920 go --keyboard FILE`): when the program
  // waits at the keyboard with nothing typed, the next line is typed (a CR added);
  // returning false means there are no more, and the wait is a stop like any other.
  void on_keyboard(std::function<bool(std::string& line)> f) { keyboard_ = std::move(f); }

  struct Mark {
    std::string name;
    int line = 0;             // of the block in the procedure
    Cycle cycle = 0;
    double seconds = 0;       // the 920's clock
    std::uint64_t instructions = 0;
    int pause = -1;           // the PAUSE the block answered, -1 if none
    std::size_t da_samples = 0;  // D-A samples so far (m.dac().samples())
    std::size_t paper = 0;       // characters typed so far (m.typewriter().printed())
  };
  const std::vector<Mark>& marks() const { return marks_; }

  struct Limits {
    unsigned halts = 1000;          // HLT and PAUSE
    unsigned repeats = 100;         // one block answering the same stop (same P) in a row
    double seconds = 0;             // of emulated time from the start; 0 = none
    std::uint64_t instructions = 0;  // from the start; 0 = none
    std::string typed;              // end as soon as the typewriter has printed this
    // Runaways, counted from the start or the last RUN; 0 = none. They end with status 1.
    double reader_empty = 0;        // s of 920 time the card reader may stay empty without a halt
    double no_halt = 0;             // s of 920 time the machine may run without a halt
  };
  // The `limit` lines, which the caller may change after load().
  Limits& limits() { return limits_; }

  // What ended the procedure.
  // Stopped: a block's `stop`; Limit: one of the procedure's `limit`s (status 0); Failed:
  // a `type` or `do` action failed; RunLimit: the machine's max-seconds or
  // max-instructions, or `limit repeats`, `reader-empty` or `no-halt`; OutputError: a file could not be written;
  // Interrupted: the host's stop request (SIGINT, SIGTERM). All but the first two and
  // Look end with status 1.
  enum class Ending { NotRun, Stopped, Limit, Look, Unanswered, Interrupted, BadStart, Failed, RunLimit, OutputError };
  Ending ending() const { return ending_; }
  // The operator's words for the ending ("limit repeats 100: go.op:10 answered ..."), ""
  // when a block's `stop` ended it.
  const std::string& why_ended() const { return why_; }
  unsigned halts() const { return halts_; }
  unsigned pauses() const { return pauses_; }  // of halts(): PAUSEs
  const Stop& last_stop() const { return last_stop_; }

  struct Action {
    enum Kind { Switch, Type, Run, Stop, Console, Wait, WaitKeys, Mark } kind = Run;
    int n = 0;
    bool on = false;
    std::string text;
    double seconds = 0;  // Wait
  };
  struct Block {
    enum Kind { Pause, Halt, AnyHalt, Error, Any, Typed, Line } kind = Any;
    Word value = 0;         // Pause: first N; Halt: P; Typed, Line: the occurrence that fires it
    Word last = 0;          // Pause: last N (= value for one PAUSE)
    std::string text;       // Typed, Line
    std::string after;      // a stop block: only once the typewriter has printed this
    bool once = false;      // answers one stop / fires once, then is skipped
    bool reader_empty = false;  // a stop block: only when the card reader's hopper is empty
    bool used = false;
    unsigned seen = 0;      // Typed, Line: occurrences found so far
    std::vector<Action> actions;
    int line = 0;
    bool watches_paper() const { return kind == Typed || kind == Line; }
  };

 private:
  enum class Outcome { Run, Hold, End };  // after a block: RUN pressed, not pressed, stop
  Block* match(const Stop& s);
  Outcome act(Block& b, int pause);
  // Fires the `on typed`/`on line` blocks whose text has appeared; End if one stopped.
  Outcome watch_paper();
  // Lets the machine run (RUN already pressed) in looks until `done`, or it stops.
  void run_while(const std::function<bool()>& go_on);
  bool start();
  std::string substitute(const std::string& line, std::string& error) const;

  Machine& m_;
  std::ostream& log_;
  std::string name_;
  std::map<std::string, std::string> set_, params_;
  std::vector<std::string> console_;
  std::string start_ = "continue";
  Limits limits_;
  std::vector<Block> blocks_;
  bool has_paper_blocks_ = false;
  std::function<bool()> look_;
  std::function<bool(std::string&)> keyboard_;
  std::map<std::string, std::size_t> paper_at_;  // per block kind and text: the paper read so far
  std::size_t paper_start_ = 0;                  // the paper's length when the procedure started
  Cycle start_cycle_ = 0;
  std::uint64_t start_instructions_ = 0;
  std::vector<Stop> pending_;  // a stop that came during a `wait`
  std::vector<Mark> marks_;
  unsigned halts_ = 0, pauses_ = 0;
  Stop last_stop_;
  const Block* last_block_ = nullptr;  // limit repeats: the last answer and its stop
  Word last_p_ = 0;
  StopReason last_reason_ = StopReason::None;
  unsigned repeats_ = 0;
  Ending ending_ = Ending::NotRun;
  std::string why_;
};

}  // namespace sds
