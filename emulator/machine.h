// machine.h — an SDS 920 with its peripherals and the operator's console.
//
//   Machine m(std::cout, std::cerr);           // 920, 8K, typewriter on stdout
//   m.console().execute("att cr decks/fortran/fort,decks/fortran/hello.cbn");
//   m.console().execute("att -n cp hello.bo");
//   m.console().execute("boot cr");            // FILL from the card reader
//   // ... "HALT instruction, P: 00224 (BRU 223)"; hello.bo holds the object deck
//
// The Machine owns the Cpu, the IoSystem (W buffer) and the devices, and teaches the
// console (emulator/console.h) the device commands SIMH spells the same way:
//   att [-n] cr FILE[,FILE...]   stack decks in the card reader (CBN or text)
//   att [-n] cp|ptp|lpt FILE     punch/printer output (always a new file)
//   att ptr FILE                 paper tape to read
//   att tty FILE                 copy of everything the typewriter prints
//   att dac|plot|scope FILE      D-A samples (CSV), plotter / oscilloscope picture
//   det DEV | det all            detach (output files are completed)
//   boot cr | boot ptr           FILL (sds-software README §4; sds920.md §9.1)
//   show cr|cp|ptr|ptp|lpt|tty|chan|dac   device state
//   set tty cps=N, set cr cpm=N, set ptr cps=N, set ptp cps=N, set lpt lpm=N
//   expect [N] "text"            stop (silently) when the typewriter has printed
//                                `text` N times (SIMH EXPECT, the form the goldens use)
//   type "text"                  the operator types text (typed_text(): blanks kept, a
//                                carriage return added unless it ends with one)
// While the machine runs, keys typed on the console's keyboard (Console::Keyboard) go to
// the typewriter's keyboard; a program waiting for one makes the console wait for it.
// Every run of the machine goes through run() (the console's go/c/step/boot too): at
// every stop the devices are brought up to the stop's cycle and their files flushed, so
// transcripts, punch, printer and plot files are complete after a halt, an error or
// the host's stop request (emulator/host_stop.h: SIGINT, SIGTERM; the application
// installs the signal handlers, the machine none). Operator messages (reader empty, end
// of tape) go to `err`.
//
// Limits on the whole run, each with its name (docs/OPERATOR.md, "Limits"):
//   m.set_limits({.seconds = 3600, .instructions = 1'000'000'000});
//   Stop s = m.run();       // a runaway program: s.message names the limit, and
//   m.limit_message()       // "limit max-seconds (3600 s of 920 time) reached at P 00413
//                           //  (MAIN, statement 1 + 1); 920 time 3600.000 s, 450000001
//                           //  instructions"
// A file that cannot be written (a full disk, /dev/full) stops the machine with an I/O
// error naming it; output_error() keeps the first such failure for the caller's exit.
//
// Known inaccuracies: see io_system.h and devices.h; the D-A interface is a
// definition (docs/DA-CONVERTER.md).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

#include "emulator/console.h"
#include "emulator/cpu.h"
#include "emulator/io/dac.h"
#include "emulator/io/devices.h"
#include "emulator/io/io_system.h"

namespace sds {

// The keys of a console `type` or an operator's `type` action: "TEXT" with the escapes
// \r \n \t \b \\ \" \ooo, or the bare text; blanks are kept, and a carriage return is
// added unless the text ends with one. False when there is no text at all.
bool typed_text(const std::string& rest, std::string& keys);

class Machine {
 public:
  Machine(std::ostream& out, std::ostream& err, CpuConfig cfg = CpuConfig::sds920());
  ~Machine();
  Machine(const Machine&) = delete;
  Machine& operator=(const Machine&) = delete;

  Cpu& cpu() { return cpu_; }
  Console& console() { return *console_; }
  io::IoSystem& io() { return io_; }
  io::Typewriter& typewriter() { return tty_; }
  const io::Typewriter& typewriter() const { return tty_; }
  io::CardReader& card_reader() { return cr_; }
  io::CardPunch& card_punch() { return cp_; }
  io::PaperTapeReader& tape_reader() { return ptr_; }
  io::PaperTapePunch& tape_punch() { return ptp_; }
  io::LinePrinter& printer() { return lpt_; }
  io::DaConverter& dac() { return dac_; }

  // Whether the typewriter's output is also written to `out` (the console). An `out`
  // that is bad from the start (std::ostream(nullptr)) discards it; one that fails later
  // is an output error.
  void set_echo_typewriter(bool on) { echo_ = on; }
  // Brings the devices to the CPU's clock and flushes every file (called at stops).
  void sync();
  // Completes and closes everything (also done by the destructor).
  void finish();
  // FILL from "cr" or "ptr" without running: the five words at 0-4, P = 1. Returns an
  // error text or "".
  std::string fill(const std::string& device);
  // Runs the CPU (P already set) until it stops or the clock reaches `cycle_limit`
  // (0 = no limit); prints no stop message; SIGINT stops it. Pressing RUN after the
  // machine stood halted, the typewriter or printer first finishes the word in W (the
  // operator takes longer than that); a run that ended at `cycle_limit` is a look at
  // the running machine, not a stop: nothing is drained or flushed, and the next run
  // goes on as if there had been no pause.
  Stop run(Cycle cycle_limit = 0, std::uint64_t max_instructions = UINT64_MAX);

  // The run's limits, counted from the machine's start (its clock and instruction
  // count); 0 = none. Once one is reached every run() returns at once with the same
  // stop: CycleLimit for max-seconds, StepDone for max-instructions, its message
  // naming the limit.
  struct Limits {
    double seconds = 0;               // max-seconds: 920 time
    std::uint64_t instructions = 0;   // max-instructions
  };
  void set_limits(const Limits& l) { limits_ = l; }
  const Limits& limits() const { return limits_; }
  // "" until a limit is reached, then its name and value ("max-seconds (3600 s of 920 time)").
  const std::string& limit_reached() const { return limit_reached_; }
  // The limit, where the program was (where()) and the clock, for the user.
  std::string limit_message() const;
  // Where an address is in the program's terms: "P 00413 (MAIN, statement 1 + 1)". The
  // locator, set by whoever loaded a program with a map (toolchain/locate.h), names the
  // unit and statement; without one only P is given.
  void set_locator(std::function<std::string(Word)> f) { locator_ = std::move(f); }
  std::string where(Word p) const;
  // The first failure to write an output (a device's file, the typewriter's stream),
  // "" when everything written so far is in its file.
  std::string output_error() const;
  // Stop (silently) after the typewriter has printed `text` `count` times.
  void expect(const std::string& text, unsigned count = 1);
  bool expect_fired() const { return expect_fired_; }

 private:
  std::string cmd_attach(const std::vector<std::string>& w);
  std::string cmd_detach(const std::vector<std::string>& w);
  std::string cmd_boot(const std::vector<std::string>& w);
  std::string cmd_expect(const std::vector<std::string>& w);
  std::string cmd_type(const std::vector<std::string>& w);
  std::string set_device(const std::vector<std::string>& w);
  void expect_check(const std::string& s);
  void flush_out();  // out(), noting a failure
  // The console's streams (what `set console log=FILE` copies).
  std::ostream& out() { return console_->out(); }
  std::ostream& err() { return console_->err(); }

  const std::string out_name_;  // for the message when out() fails
  const bool out_checked_;      // a stream that is bad from the start discards on purpose
  Cpu cpu_;
  io::IoSystem io_;
  io::Typewriter tty_;
  io::PaperTapeReader ptr_;
  io::PaperTapePunch ptp_;
  io::CardReader cr_;
  io::CardPunch cp_;
  io::LinePrinter lpt_;
  io::DaConverter dac_;
  std::unique_ptr<Console> console_;
  bool echo_ = true;
  bool finished_ = false;
  std::string out_error_;  // out() failed
  Limits limits_;
  std::string limit_reached_;
  Stop limit_stop_;
  std::function<std::string(Word)> locator_;
  bool looked_ = false;  // the last run ended at its cycle limit: the machine still runs

  // expect
  std::string expect_text_;
  unsigned expect_left_ = 0;
  std::string expect_window_;
  bool expect_fired_ = false;
};

}  // namespace sds
