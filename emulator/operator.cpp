// operator.cpp — procedure files and the interactive console. See operator.h and
// docs/OPERATOR.md.
#include "emulator/operator.h"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

namespace sds {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// Text after the keyword: "..." (quotes removed, \r \n \" \\ escapes) or the bare rest.
bool quoted(const std::string& rest, std::string& out) {
  const std::string r = trim(rest);
  if (r.size() >= 2 && r.front() == '"' && r.back() == '"') {
    out.clear();
    for (std::size_t i = 1; i + 1 < r.size(); ++i) {
      if (r[i] == '\\' && i + 2 < r.size()) {
        const char e = r[++i];
        out += e == 'r' ? '\r' : e == 'n' ? '\n' : e == 't' ? '\t' : e;
      } else {
        out += r[i];
      }
    }
    return true;
  }
  out = r;
  return !r.empty();
}

bool octal_word(const std::string& s, Word& v) {
  if (s.empty() || s.size() > 8) return false;
  Word x = 0;
  for (char c : s) {
    if (c < '0' || c > '7') return false;
    x = x * 8 + static_cast<Word>(c - '0');
  }
  v = x;
  return true;
}

}  // namespace

std::string Operator::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) return path + ": cannot open operator procedure";
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

std::string Operator::parse(const std::string& text, const std::string& name) {
  name_ = name;
  std::istringstream in(text);
  int n = 0;
  Block* cur = nullptr;
  for (std::string raw; std::getline(in, raw);) {
    ++n;
    std::string line = raw;
    // A comment starts with '#' outside quotes.
    bool q = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '"') q = !q;
      if (line[i] == '#' && !q) {
        line.erase(i);
        break;
      }
    }
    line = trim(line);
    if (line.empty()) continue;
    std::istringstream ws(line);
    std::string kw;
    ws >> kw;
    std::string rest;
    std::getline(ws, rest);
    rest = trim(rest);
    auto bad = [&](const std::string& why) { return name + ":" + std::to_string(n) + ": " + why; };
    if (kw == "console") {
      if (rest.empty()) return bad("console needs a command");
      console_.push_back(rest);
    } else if (kw == "start") {
      if (rest.empty()) return bad("start needs: boot cr | boot ptr | go ADDR | continue");
      start_ = rest;
    } else if (kw == "limit") {
      std::istringstream ls(rest);
      std::string what;
      ls >> what;
      std::string v;
      std::getline(ls, v);
      v = trim(v);
      try {
        if (what == "halts") max_halts_ = static_cast<unsigned>(std::stoul(v));
        else if (what == "time") max_seconds_ = std::stod(v);
        else if (what == "typed") {
          if (!quoted(v, typed_)) return bad("limit typed needs a text");
        } else return bad("unknown limit '" + what + "' (halts, time, typed)");
      } catch (...) {
        return bad("limit " + what + ": not a number: '" + v + "'");
      }
    } else if (kw == "on") {
      std::istringstream ls(rest);
      std::string what, v;
      ls >> what >> v;
      Block b;
      b.line = n;
      if (what == "pause") {
        b.kind = Block::Pause;
        try {
          b.value = static_cast<Word>(std::stoul(v));  // decimal, as written in FORTRAN
        } catch (...) {
          return bad("on pause needs a number");
        }
      } else if (what == "halt") {
        b.kind = v.empty() ? Block::AnyHalt : Block::Halt;
        if (!v.empty() && !octal_word(v, b.value)) return bad("on halt needs an octal P: '" + v + "'");
      } else if (what == "error") {
        b.kind = Block::Error;
      } else if (what == "any") {
        b.kind = Block::Any;
      } else {
        return bad("unknown stop '" + what + "' (pause N, halt [P], error, any)");
      }
      blocks_.push_back(b);
      cur = &blocks_.back();
    } else {
      if (!cur) return bad("'" + kw + "' outside an 'on' block");
      Action a{};
      if (kw == "switch" || kw == "set" || kw == "reset") {
        std::istringstream ls(rest);
        std::string sw, st;
        ls >> sw >> st;
        if (sw.size() != 1 || sw[0] < '1' || sw[0] > '4') return bad("breakpoint switch must be 1-4");
        a.kind = Action::Switch;
        a.n = sw[0] - '0';
        if (kw == "set") a.on = true;
        else if (kw == "reset") a.on = false;
        else if (st == "on") a.on = true;
        else if (st == "off") a.on = false;
        else return bad("switch N on|off");
      } else if (kw == "type") {
        a.kind = Action::Type;
        if (!quoted(rest, a.text)) return bad("type needs a text");
        if (a.text.empty() || a.text.back() != '\r') a.text += '\r';
      } else if (kw == "run") {
        a.kind = Action::Run;
      } else if (kw == "stop") {
        a.kind = Action::Stop;
      } else if (kw == "do") {
        a.kind = Action::Console;
        a.text = rest;
      } else {
        return bad("unknown action '" + kw + "' (switch, set, reset, type, run, stop, do)");
      }
      cur->actions.push_back(a);
    }
  }
  return {};
}

const Operator::Block* Operator::match(const Stop& s) const {
  const CoreMemory& mem = m_.cpu().memory();
  const bool halt = s.reason == StopReason::Halt;
  const Word next = mem.read(s.p);
  const bool pause = halt && opcode_of(next) == 020 && !(next & (kIndexBit | kIndirectBit | kPopBit));
  const bool error = s.reason == StopReason::IoError || s.reason == StopReason::IoStall ||
                     s.reason == StopReason::Unassigned || s.reason == StopReason::IndirectLimit;
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Pause: if (pause && (next & kAddrMask) == b.value) return &b; break;
      case Block::Halt: if (halt && s.p == b.value) return &b; break;
      case Block::AnyHalt: if (halt) return &b; break;
      case Block::Error: if (error) return &b; break;
      case Block::Any: return &b;
    }
  }
  return nullptr;
}

bool Operator::act(const Block& b) {
  bool run = false;
  for (const Action& a : b.actions) {
    switch (a.kind) {
      case Action::Switch:
        m_.cpu().set_breakpoint_switch(a.n, a.on);
        log_ << "[operator: breakpoint switch " << a.n << (a.on ? " on]" : " off]") << '\n';
        break;
      case Action::Type: {
        std::string err;
        if (!m_.typewriter().type(a.text, m_.cpu().cycles(), err)) {
          log_ << name_ << ":" << b.line << ": " << err << '\n';
          return false;
        }
        break;
      }
      case Action::Console:
        if (!m_.console().execute(a.text)) return false;
        break;
      case Action::Run: run = true; break;
      case Action::Stop: return false;
    }
  }
  return run;
}

bool Operator::start() {
  for (const std::string& c : console_)
    if (!m_.console().execute(c)) return false;
  std::istringstream ss(start_);
  std::string verb, arg;
  ss >> verb >> arg;
  if (verb == "boot") {
    std::string e = m_.fill(arg);
    if (!e.empty()) {
      log_ << name_ << ": start: " << e << '\n';
      return false;
    }
  } else if (verb == "go") {
    Word p = 0;
    if (!octal_word(arg, p) || p > kAddrMask) {
      log_ << name_ << ": start go needs an octal address\n";
      return false;
    }
    m_.cpu().regs().p = p;
  } else if (verb != "continue") {
    log_ << name_ << ": start: unknown '" << start_ << "'\n";
    return false;
  }
  return true;
}

int Operator::run() {
  if (!start()) return 1;
  if (!typed_.empty()) m_.expect(typed_);
  const double us = m_.cpu().config().cycle_us;
  const Cycle limit = max_seconds_ > 0 ? static_cast<Cycle>(max_seconds_ * 1e6 / us) : 0;
  for (;;) {
    Stop s = m_.run(limit);
    if (m_.expect_fired()) {
      log_ << "\n[operator: typed \"" << typed_ << "\" after " << halts_ << " halts, "
           << m_.cpu().seconds() << " s]\n";
      return 0;
    }
    log_ << '\n' << m_.console().stop_message(s) << '\n';
    if (s.reason == StopReason::CycleLimit) {
      log_ << "[operator: time limit " << max_seconds_ << " s]\n";
      return 0;
    }
    if (s.reason == StopReason::Interrupted) return 1;
    if (s.reason == StopReason::Halt) ++halts_;
    if (halts_ >= max_halts_) {
      log_ << "[operator: " << halts_ << " halts]\n";
      return 0;
    }
    const Block* b = match(s);
    if (!b) {
      log_ << "[operator: no procedure for this stop]\n";
      return 1;
    }
    if (!act(*b)) return 0;
  }
}

// ---- interactive -------------------------------------------------------------------

namespace {
struct RawTerminal {
  termios saved{};
  bool ok = false;
  RawTerminal() {
    if (!isatty(0) || tcgetattr(0, &saved) != 0) return;
    termios raw = saved;
    raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO | ISIG));
    raw.c_iflag &= static_cast<tcflag_t>(~(IXON | ICRNL));
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    ok = tcsetattr(0, TCSANOW, &raw) == 0;
  }
  ~RawTerminal() {
    if (ok) tcsetattr(0, TCSANOW, &saved);
  }
};
}  // namespace

int Operator::interactive(bool real_time) {
  RawTerminal term;
  if (!term.ok) {
    log_ << "interactive mode needs a terminal on standard input\n";
    return 2;
  }
  if (!start()) return 1;
  log_ << "[operator: keys go to the typewriter; ^B 1-4 toggles a breakpoint switch, ^R RUN, ^E HALT, ^Q quit]\r\n";
  const double us = m_.cpu().config().cycle_us;
  const Cycle slice = static_cast<Cycle>(0.02 * 1e6 / us);  // 20 ms of emulated time
  bool running = true, switch_prefix = false;
  const auto host0 = std::chrono::steady_clock::now();
  const double emu0 = m_.cpu().seconds();
  for (;;) {
    char c = 0;
    while (::read(0, &c, 1) == 1) {
      if (switch_prefix) {
        switch_prefix = false;
        if (c >= '1' && c <= '4') {
          const int n = c - '0';
          m_.cpu().set_breakpoint_switch(n, !m_.cpu().breakpoint_switch(n));
          log_ << "\r\n[BPT" << n << (m_.cpu().breakpoint_switch(n) ? " on]" : " off]") << "\r\n" << std::flush;
        }
        continue;
      }
      if (c == 0x02) switch_prefix = true;
      else if (c == 0x11) return 0;
      else if (c == 0x05) {
        running = false;
        log_ << "\r\n[HALT, P: " << octal(m_.cpu().regs().p, 5) << "]\r\n" << std::flush;
      } else if (c == 0x12) {
        running = true;
        log_ << "\r\n[RUN]\r\n" << std::flush;
      } else {
        std::string err;
        if (!m_.typewriter().type(std::string(1, c == '\n' ? '\r' : c), m_.cpu().cycles(), err))
          log_ << "\a" << std::flush;  // no such key: the bell, as SIMH
      }
    }
    if (!running) {
      pollfd p{0, POLLIN, 0};
      ::poll(&p, 1, 50);
      continue;
    }
    Stop s = m_.run(m_.cpu().cycles() + slice);
    std::cout << std::flush;
    if (s.reason != StopReason::CycleLimit) {
      if (s.reason == StopReason::IoStall && m_.typewriter().pending_keys() == 0 &&
          s.message.find("operator") != std::string::npos) {
        pollfd p{0, POLLIN, 0};  // the program waits for a key
        ::poll(&p, 1, 50);
        continue;
      }
      running = false;
      if (s.reason == StopReason::Halt) ++halts_;
      log_ << "\r\n" << m_.console().stop_message(s) << "\r\n[^R to RUN]\r\n" << std::flush;
    }
    if (real_time) {  // keep emulated time in step with the wall clock
      const double ahead = (m_.cpu().seconds() - emu0) -
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - host0).count();
      if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
  }
}

}  // namespace sds
