// console.h — the operator's console: SIMH's SDS command language over a Cpu.
//
//   Cpu cpu;
//   Console con(cpu, std::cout, std::cerr);
//   con.execute("d 100 LDA 200");        // symbolic deposit, from the ISA table
//   con.execute("d 101 HLT");
//   con.execute("d 200 24");
//   con.execute("br 101[2];ex a");       // stop at the 2nd arrival, then examine A
//   con.execute("go 100");               // prints "\nHALT instruction, P: 00102 (HLT)\n"
//   con.execute("ex -d a,200/2");        // "A:\t00000020\n200:\t00000020\n201:\t00000000\n"
//   int status = con.run_script("bench_add.sim");   // non-zero if any line was bad
//
// The commands and their output are SIMH 3.8-1's for the same input (docs/CONSOLE.md
// lists them and every difference; tests/emulator/simh_console_test.cpp runs the same
// input through /usr/bin/sds and compares): examine/deposit with -o -d -h -m -c -a and
// lists, ranges (a-b, a:b, a/n) and registers; breakpoints with counts and actions;
// show break|cpu|time|dev|config|version|console; do FILE with %1..%9; save/restore
// (our own text format, emulator/snapshot.h); set console log=FILE|nolog; help; `!`.
// A verb may be shortened to any prefix; the first command in SIMH's order that starts
// with it is taken (`b` is boot, `br` break). Errors go to the error stream as
// `file:line: message: command`; a script goes on after a bad line.
//
// Devices extend the console without the console knowing them: add_command() for new
// verbs (att, det, boot) and add_help() for their help lines, add_register() for new
// names (bpt switches are built in), add_set_handler()/add_show_handler() for `set DEV
// ...` / `show DEV`, add_device() for `show config`, and on_reset() for `reset`/`run`.
// The console never touches a terminal: the layer that owns one gives it a Keyboard
// (keys while the machine runs, ^E to stop it) and a shell for `!`.
#pragma once

#include <cstdint>
#include <fstream>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "emulator/cpu.h"

namespace sds {

class Console {
 public:
  // A command handler gets the words of the line (the verb first); it returns an error
  // text or "". arguments() has the same line's text after the verb, blanks kept.
  using Handler = std::function<std::string(const std::vector<std::string>& args)>;
  struct Register {
    std::function<Word()> get;
    std::function<void(Word)> set;
    int digits;    // octal digits shown by `ex`
    int bits = 0;  // width for -d/-h and the deposit limit; 0: 3 * digits
  };
  // The host's keyboard while the machine runs, given by the layer that owns the terminal.
  class Keyboard {
   public:
    virtual ~Keyboard() = default;
    // The machine starts (true) or stops (false) running: e.g. the terminal's raw mode.
    virtual void running(bool on) = 0;
    // Appends the keys typed since the last call, waiting up to `wait_ms` for the first;
    // returns false once no key can come any more (end of input).
    virtual bool keys(std::string& out, int wait_ms) = 0;
  };
  static constexpr char kStopKey = 005;  // ^E, SIMH's WRU: stops the running machine

  Console(Cpu& cpu, std::ostream& out, std::ostream& err);
  ~Console();
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  // One command line; returns false (after printing a message) if it was bad.
  bool execute(const std::string& line);
  // Runs a script file (SIMH `do`): %0 is its name, %1..%9 the arguments. Returns 0 if
  // every line was good, 1 otherwise, 2 if it cannot be read.
  int run_script(const std::string& path, const std::vector<std::string>& args = {});
  // Reads commands from `in` with a `sim> ` prompt until exit or end of input.
  int run_interactive(std::istream& in);
  bool exited() const { return exited_; }

  void add_command(const std::string& verb, Handler h);
  // `help` line of a command added with add_command, in SIMH's form: the syntax with the
  // part that may be left out in braces ("at{tach} <dev> <file>"), then what it does.
  void add_help(const std::string& syntax, const std::string& text);
  void add_register(const std::string& name, Register r);
  void add_set_handler(const std::string& device, Handler h) { set_[device] = std::move(h); }
  void add_show_handler(const std::string& device, Handler h) { show_[device] = std::move(h); }
  // A device for `show dev` (its name) and `show config` (name, describe()).
  void add_device(const std::string& name, std::function<std::string()> describe);
  void on_reset(std::function<void()> f) { reset_hooks_.push_back(std::move(f)); }
  // Called after every run of the machine, before the stop message; a hook returning
  // false suppresses the message (an EXPECT match stops silently, as in SIMH).
  void on_stop(std::function<bool(const Stop&)> f) { stop_hooks_.push_back(std::move(f)); }
  // Called just before the machine starts running (go, c, step, boot).
  void on_run(std::function<void()> f) { run_hooks_.push_back(std::move(f)); }
  // What runs the machine for go/c/step/boot: the Machine that owns this console
  // (Machine::run, with its devices); without one the bare CPU runs. `cycle_limit` (0:
  // none) ends a slice of the run, after which the console looks at the keyboard.
  void set_runner(std::function<Stop(std::uint64_t max_instructions, Cycle cycle_limit)> f) { runner_ = std::move(f); }
  // Keys typed while the machine runs: where they go (the Machine's typewriter keyboard;
  // false for a key it has no code for: the console rings the bell) and whether a stop
  // means that the program waits for a key (the console then waits for one).
  void set_keyboard(Keyboard* k) { keyboard_ = k, keyboard_ended_ = false; }
  void on_key(std::function<bool(char)> f) { key_sink_ = std::move(f); }
  void set_key_wait(std::function<bool(const Stop&)> f) { key_wait_ = std::move(f); }
  // `! COMMAND` (and `!` alone: an interactive shell) runs this; without it `!` is refused.
  void set_shell(std::function<int(const std::string&)> f) { shell_ = std::move(f); }

  // Runs the CPU (P already set) and prints the stop message; used by go/c/step/boot.
  Stop run_machine(std::uint64_t max_instructions = UINT64_MAX);
  // The stop message SIMH would print ("HALT instruction, P: 00110 (HLT)").
  std::string stop_message(const Stop& s) const;
  // The text after the verb of the command being executed, blanks and quotes as typed.
  const std::string& arguments() const { return args_; }

  Cpu& cpu() { return cpu_; }
  // The console's streams: what goes through them also goes to `set console log=FILE`.
  std::ostream& out() { return out_; }
  std::ostream& err() { return err_; }

 private:
  using Words = std::vector<std::string>;
  struct Command {
    std::string name;  // full name; any prefix selects it (first match in order)
    Handler handler;
    std::string syntax, help;
    bool alias = false;  // another name of the command before it (quit, bye, get)
  };
  struct Item;  // one element of an examine/deposit/breakpoint list
  class LogTee;

  std::string dispatch(const Words& words);
  void define(const std::string& name, Handler h, const std::string& syntax, const std::string& help);
  std::string cmd_deposit(const Words& w);
  std::string cmd_examine(const Words& w);
  std::string cmd_set(const Words& w);
  std::string cmd_show(const Words& w);
  std::string cmd_go(const Words& w, bool reset_first);
  std::string cmd_step(const Words& w);
  std::string cmd_break(const Words& w, bool on);
  std::string cmd_show_break(const Words& w);
  void set_break(Word addr, bool on, std::uint32_t count);
  std::string cmd_do(const Words& w);
  std::string cmd_help(const Words& w);
  std::string cmd_console(const Words& w);
  std::string cmd_save(const Words& w);
  std::string cmd_restore(const Words& w);
  std::string cmd_shell(const std::string& command);
  std::string parse_items(const std::string& list, bool registers, std::vector<Item>& items) const;
  std::string parse_value(const std::string& text, unsigned switches, bool is_register, int bits, Word& v) const;
  std::string format_value(Word v, unsigned switches, bool is_register, int bits) const;
  // 0, 1 (a bad line), 2 (cannot open), 3 (a line beyond kMaxLineBytes: the rest not run).
  int run_file(const std::string& path, const Words& args, bool verbose);
  Stop run_sliced(std::uint64_t max_instructions);
  Stop run_once(std::uint64_t max_instructions, Cycle cycle_limit);
  bool deliver_keys(const std::string& keys, bool& typed);
  void print_history(std::size_t n);
  void reset_machine();

  Cpu& cpu_;
  std::ofstream log_;  // set console log=FILE
  std::unique_ptr<LogTee> out_tee_, err_tee_;
  std::ostream out_, err_;
  std::vector<Command> commands_;
  std::map<std::string, Register> registers_;
  std::vector<std::string> register_order_;  // `ex state`, register ranges
  std::map<std::string, Handler> set_;
  std::map<std::string, Handler> show_;
  std::vector<std::pair<std::string, std::function<std::string()>>> devices_;
  std::vector<std::function<void()>> reset_hooks_;
  std::vector<std::function<bool(const Stop&)>> stop_hooks_;
  std::vector<std::function<void()>> run_hooks_;
  std::function<Stop(std::uint64_t, Cycle)> runner_;
  Keyboard* keyboard_ = nullptr;
  std::function<bool(char)> key_sink_;
  std::function<bool(const Stop&)> key_wait_;
  std::function<int(const std::string&)> shell_;
  std::map<Word, std::string> break_actions_;  // `br ADDR;ACTION;...`
  std::map<Word, std::uint32_t> break_counts_;  // `br ADDR[n]`: arrivals still to pass
  std::vector<std::string> pending_actions_;   // actions of the breakpoint just hit
  std::string where_;  // "file:line" of the line being executed, for messages
  std::string args_;   // arguments() of the line being executed
  std::string echo_text_;  // the same, trailing blanks kept (echo)
  bool in_actions_ = false;   // breakpoint actions are being run
  int do_depth_ = 0;          // nesting of do files
  unsigned failures_ = 0;     // bad lines so far (run_script's status)
  bool keyboard_ended_ = false;
  bool exited_ = false;
};

}  // namespace sds
