// terminal.h — the host's terminal as the console's keyboard (Console::Keyboard) while
// the emulated machine runs, and `!` as the host's shell. The console itself never
// touches a terminal (a browser page drives the same Console without one).
//
//   HostKeyboard kb(/*script_mode=*/true);
//   console.set_keyboard(&kb);   // keys typed during go/c/step/boot go to the 920;
//                                // ^E (or ^C) stops it: "Simulation stopped, P: ..."
//   console.set_shell(host_shell);
//
// Standard input is the keyboard: a terminal is put in raw mode while the machine runs
// (no echo: the 920's typewriter prints what is typed, as on SIMH's console) and back
// when it stops. When the console reads its commands from standard input (interactive
// mode) and that is not a terminal, it has no keyboard: the input is commands only.
// A script run with a pipe or file on standard input reads the 920's keys from it
// (`printf 'AB' | sds920 sim read.sim`, as SIMH does); at its end no key can come, and a
// program waiting for one stops with "I/O stall".
#pragma once

#include <string>

#include "emulator/console.h"

namespace sds::app {

class HostKeyboard final : public Console::Keyboard {
 public:
  // `commands_on_stdin`: the console reads its commands from standard input.
  explicit HostKeyboard(bool commands_on_stdin);
  ~HostKeyboard() override;
  // Whether there is a keyboard at all (see above).
  bool usable() const { return usable_; }
  bool is_terminal() const { return tty_; }

  void running(bool on) override;
  bool keys(std::string& out, int wait_ms) override;

 private:
  struct Saved;
  bool usable_ = false, tty_ = false, raw_ = false, ended_ = false;
  Saved* saved_ = nullptr;
};

// `! COMMAND` through /bin/sh; `!` alone starts $SHELL (or /bin/sh).
int host_shell(const std::string& command);

}  // namespace sds::app
