// front_panel.h — the 920's console as the web page (web/page/) drives it: the memo's
// program built once, a Machine with it loaded, the 1965 operator playing a procedure,
// the console's SIMH commands, the panel's buttons and switches; every run goes through
// Machine::run in slices, paced against the host's clock, with the host given the
// processor back between slices (the browser draws the panel then).
//
//   FrontPanel fp("/sds920", {now_ms, sleep_ms});   // a folder holding listings/, fortran/runtime/
//   fp.build();                      // "" (fp.build_ms()) or the toolchain's diagnostics
//   fp.new_machine();                // the program loaded, P at its start
//   fp.set_speed(0);                 // as fast as possible (1 = 1965 speed, 10, 100)
//   fp.play("idp-start.op");         // Appendix E: the operator plays it; returns 0
//   fp.machine().typewriter().printed()   // the transcript `sds920 reproduce idp` types
//   fp.play("idp-start.op", 1);      // the same setting up, ended at the first halt
//   fp.machine().cpu().set_breakpoint_switch(3, true);   // (PAUSE 7): you are the operator
//   fp.command("c");                 // RUN: the console's `c`, run in slices
//   fp.command("ex a");              // any command of `sds920 sim`
//   fp.halt();                       // from the host between slices: the run stops
//
// The host functions are the only link to the outside: `now_ms` a monotonic clock,
// `sleep_ms` gives the host its turn for that long (web/main.cpp: emscripten_sleep, so
// the page stays live while a procedure plays; a native test passes a plain sleep).
// Nothing here answers a halt: procedures are played by emulator/operator.h, and
// between them the user is the operator.
//
// Known inaccuracies: HALT takes effect between slices (at most a slice of 920 time
// late: 0.01-0.2 s by the speed; the machine is then brought to a proper stop through
// Machine::run with no instruction to run); during an operator's `wait` action the page
// is not given its turn (idp-start.op waits 3 s of 920 time once).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <string>

#include "emulator/machine.h"
#include "emulator/operator.h"
#include "loader/linker.h"

namespace sds::web {

struct Host {
  std::function<double()> now_ms;          // monotonic milliseconds
  std::function<void(double ms)> sleep_ms;  // the host's turn; 0 = just a turn
};

// Keeps the 920's clock in step with the host's at a ratio, and hands the host its turns.
class Pacer {
 public:
  explicit Pacer(Host host) : host_(std::move(host)) {}
  // 1 = 1965 speed, 10, 100 ...; 0 = as fast as possible.
  void set_ratio(double r) { ratio_ = r, anchored_ = false; }
  double ratio() const { return ratio_; }
  // A run starts (after the machine stood): the ratio counts from here.
  void restart();
  // The run ended: its time since the host's last turn counts as busy.
  void stop();
  // Between slices, at 920 time `seconds`: sleeps while the 920 is ahead of the ratio,
  // and gives the host a turn every kTurnMs of work, or four times as long as the
  // host's turns take (a slow host drawing the page), at most kMaxWorkMs.
  void pace(double seconds);
  // The host's turn of `ms` while the 920 stands (waiting for a key).
  void idle(double ms) { turn(ms); }
  // Host milliseconds spent running (not in the host's turns), since the construction.
  double busy_ms() const { return busy_ms_; }
  static constexpr double kTurnMs = 30, kMaxWorkMs = 250;

 private:
  void turn(double ms);
  Host host_;
  double ratio_ = 0;
  bool anchored_ = false;
  double wall0_ = 0, emu0_ = 0, last_turn_ = 0, busy_ms_ = 0, turn_ms_ = 0;
};

class FrontPanel {
 public:
  FrontPanel(std::filesystem::path root, Host host);
  ~FrontPanel();

  // Compiles, assembles and links the memo's program (listings/session.h); "" or the
  // diagnostics.
  std::string build();
  double build_ms() const { return build_ms_; }
  // A fresh Machine with the built program loaded (P at its start), the typewriter not
  // echoed to the console (the page has the paper).
  void new_machine();
  Machine& machine() { return *m_; }

  // Plays listings/procedures/NAME to its end (status as Operator::run); with `halts`
  // non-zero it ends after that many halts (the memo's setting up, then the user).
  int play(const std::string& name, unsigned halts = 0);
  // One console line (`sds920 sim`'s language); go, c, step and boot run in slices.
  bool command(const std::string& line);
  // Stops the run (or the procedure) at the next slice.
  void halt() { halt_requested_ = true; }
  void set_speed(double ratio) { pace_.set_ratio(ratio); }
  // The key (or text) at the typewriter's keyboard; "" or why it has no key.
  std::string type(const std::string& text);

  // What the page shows.
  bool running() const { return running_; }
  bool waiting_for_key() const { return waiting_key_; }
  // A run of this panel ended at a look (a procedure ended while the program ran): RUN
  // (`c`) goes on as if there had been no pause.
  bool standing() const { return standing_; }
  const Stop& last_stop() const { return last_stop_; }
  // n of PAUSE n when the machine is halted at one, else -1.
  int pause() const;
  const std::string& procedure() const { return procedure_; }
  Operator::Ending ending() const { return ending_; }
  double busy_ms() const { return pace_.busy_ms(); }
  // Console output, the operator's log and the machine's notices since the last call.
  std::string take_output();

 private:
  Stop run_sliced(std::uint64_t max_instructions);
  Stop halt_now();
  static bool waits_for_key(const Stop& s, const Machine& m);

  std::filesystem::path root_;
  Host host_;
  Pacer pace_;
  std::ostringstream out_;
  std::unique_ptr<loader::LinkResult> program_;
  std::unique_ptr<Machine> m_;
  double build_ms_ = 0;
  bool halt_requested_ = false, running_ = false, waiting_key_ = false, standing_ = false;
  Stop last_stop_;
  std::string procedure_;
  Operator::Ending ending_ = Operator::Ending::NotRun;
};

}  // namespace sds::web
