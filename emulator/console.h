// console.h — the operator's console: SIMH's SDS command language over a Cpu.
//
//   Cpu cpu;
//   Console con(cpu, std::cout, std::cerr);
//   con.execute("d 100 LDA 200");        // symbolic deposit, from the ISA table
//   con.execute("d 101 HLT");
//   con.execute("d 200 24");
//   con.execute("go 100");               // prints "\nHALT instruction, P: 00102 (HLT)\n"
//   con.execute("ex a");                 // prints "A:\t00000024\n"
//   int status = con.run_script("bench_add.sim");   // non-zero if any line was bad
//
// Output is what SIMH 3.8-1 prints for the same commands (register and memory examines,
// stop messages), so a script's examined values diff line by line against /usr/bin/sds.
// Errors go to the error stream as `file:line: message: text`; the script goes on.
//
// Devices extend the console without the console knowing them: add_command() for new
// verbs (att, det, boot), add_register() for new names (bpt switches are built in),
// add_set_handler()/add_show_handler() for `set DEV ...` / `show DEV`, and
// on_reset() for `reset`/`run`.
#pragma once

#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "emulator/cpu.h"

namespace sds {

class Console {
 public:
  // A command handler gets the words after the verb; it returns an error text or "".
  using Handler = std::function<std::string(const std::vector<std::string>& args)>;
  struct Register {
    std::function<Word()> get;
    std::function<void(Word)> set;
    int digits;  // octal digits shown by `ex`
  };

  Console(Cpu& cpu, std::ostream& out, std::ostream& err);

  // One command line; returns false (after printing a message) if it was bad.
  bool execute(const std::string& line);
  // Runs a script file; returns 0 if every line was good, 1 otherwise (2: unreadable).
  int run_script(const std::string& path);
  // Reads commands from `in` with a `sim> ` prompt until exit or end of input.
  int run_interactive(std::istream& in);
  bool exited() const { return exited_; }

  void add_command(const std::string& verb, Handler h) { commands_[verb] = std::move(h); }
  void add_register(const std::string& name, Register r) { registers_[name] = std::move(r); }
  void add_set_handler(const std::string& device, Handler h) { set_[device] = std::move(h); }
  void add_show_handler(const std::string& device, Handler h) { show_[device] = std::move(h); }
  void on_reset(std::function<void()> f) { reset_hooks_.push_back(std::move(f)); }
  // Called after every run of the machine, before the stop message; a hook returning
  // false suppresses the message (an EXPECT match stops silently, as in SIMH).
  void on_stop(std::function<bool(const Stop&)> f) { stop_hooks_.push_back(std::move(f)); }
  // Called just before the machine starts running (go, c, step, boot).
  void on_run(std::function<void()> f) { run_hooks_.push_back(std::move(f)); }
  // What runs the machine for go/c/step/boot: the Machine that owns this console
  // (Machine::run, with its devices); without one the bare CPU runs.
  void set_runner(std::function<Stop(std::uint64_t max_instructions)> f) { runner_ = std::move(f); }

  // Runs the CPU (P already set) and prints the stop message; used by go/c/step/boot.
  Stop run_machine(std::uint64_t max_instructions = UINT64_MAX);
  // The stop message SIMH would print ("HALT instruction, P: 00110 (HLT)").
  std::string stop_message(const Stop& s) const;

  Cpu& cpu() { return cpu_; }
  std::ostream& out() { return out_; }
  std::ostream& err() { return err_; }

 private:
  std::string dispatch(const std::vector<std::string>& words);
  std::string cmd_deposit(const std::vector<std::string>& a);
  std::string cmd_examine(const std::vector<std::string>& a);
  std::string cmd_set(const std::vector<std::string>& a);
  std::string cmd_show(const std::vector<std::string>& a);
  std::string cmd_go(const std::vector<std::string>& a, bool reset_first);
  std::string cmd_step(const std::vector<std::string>& a);
  std::string cmd_break(const std::vector<std::string>& a, bool on);
  std::string parse_value(const std::vector<std::string>& words, std::size_t from, Word& v) const;
  void print_history(std::size_t n);

  Cpu& cpu_;
  std::ostream& out_;
  std::ostream& err_;
  std::map<std::string, Handler> commands_;
  std::map<std::string, Register> registers_;
  std::map<std::string, Handler> set_;
  std::map<std::string, Handler> show_;
  std::vector<std::function<void()>> reset_hooks_;
  std::vector<std::function<bool(const Stop&)>> stop_hooks_;
  std::vector<std::function<void()>> run_hooks_;
  std::function<Stop(std::uint64_t)> runner_;
  std::string where_;  // "file:line" of the line being executed, for messages
  bool exited_ = false;
};

}  // namespace sds
