// terminal.cpp — see terminal.h.
#include "app/terminal.h"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cstdlib>

namespace sds::app {

struct HostKeyboard::Saved {
  termios mode;
};

HostKeyboard::HostKeyboard(bool commands_on_stdin) {
  tty_ = ::isatty(0) == 1;
  usable_ = tty_ || !commands_on_stdin;
  if (tty_) {
    saved_ = new Saved;
    if (tcgetattr(0, &saved_->mode) != 0) {
      delete saved_;
      saved_ = nullptr;
      usable_ = tty_ = false;
    }
  }
}

HostKeyboard::~HostKeyboard() {
  running(false);
  delete saved_;
}

void HostKeyboard::running(bool on) {
  if (!tty_ || on == raw_) return;
  if (on) {
    termios raw = saved_->mode;
    // Characters one by one, no echo, no signals: ^C and ^E arrive as keys and stop the
    // machine; CR stays CR (the 920's carriage return).
    raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO | ISIG | IEXTEN));
    raw.c_iflag &= static_cast<tcflag_t>(~(IXON | ICRNL | INLCR));
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    raw_ = tcsetattr(0, TCSANOW, &raw) == 0;
  } else {
    tcsetattr(0, TCSANOW, &saved_->mode);
    raw_ = false;
  }
}

bool HostKeyboard::keys(std::string& out, int wait_ms) {
  if (!usable_ || ended_) return false;
  pollfd p{0, POLLIN, 0};
  for (int timeout = wait_ms;; timeout = 0) {
    if (::poll(&p, 1, timeout) <= 0) return true;
    if (!(p.revents & (POLLIN | POLLHUP))) return true;
    char buf[256];
    const ssize_t n = ::read(0, buf, sizeof buf);
    if (n <= 0) {
      // A terminal in raw mode reads 0 when nothing is there; a pipe or file at its end.
      if (!tty_) ended_ = true;
      return !ended_;
    }
    out.append(buf, static_cast<std::size_t>(n));
    if (n < static_cast<ssize_t>(sizeof buf)) return true;
  }
}

int host_shell(const std::string& command) {
  if (!command.empty()) return std::system(command.c_str());
  const char* shell = std::getenv("SHELL");
  return std::system(shell && *shell ? shell : "/bin/sh");
}

}  // namespace sds::app
