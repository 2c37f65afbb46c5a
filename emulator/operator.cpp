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

#include "emulator/text.h"

namespace sds {
namespace {

std::string trim(const std::string& s) { return std::string(text::trim(s)); }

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
      Block b;
      b.line = n;
      std::string spec = rest;
      const bool typed = spec.rfind("typed", 0) == 0;
      if (typed) {  // on typed "TEXT" [N] [once]
        b.kind = Block::Typed;
        std::string r = trim(spec.substr(5));
        std::size_t close = 1;
        while (close < r.size() && (r[close] != '"' || r[close - 1] == '\\')) ++close;
        if (r.empty() || r[0] != '"' || close >= r.size() || !quoted(r.substr(0, close + 1), b.text) || b.text.empty())
          return bad("on typed needs a quoted text: on typed \"TEXT\" [N] [once]");
        spec = r.substr(close + 1);
        has_typed_ = true;
      }
      std::istringstream ls(spec);
      std::vector<std::string> w;
      for (std::string t; ls >> t;) w.push_back(t);
      if (!w.empty() && w.back() == "once") b.once = true, w.pop_back();
      const std::string what = typed ? "typed" : (w.empty() ? "" : w[0]);
      const std::string v = typed ? (w.empty() ? "" : w[0]) : (w.size() > 1 ? w[1] : "");
      if (w.size() > (typed ? 1u : 2u)) return bad("on " + what + ": unexpected '" + w.back() + "'");
      if (typed) {
        b.value = 1;
        if (!v.empty()) {
          try {
            b.value = static_cast<Word>(std::stoul(v));
          } catch (...) {
            return bad("on typed: the occurrence must be a number: '" + v + "'");
          }
          if (b.value == 0) return bad("on typed: the occurrence counts from 1");
        }
      } else if (what == "pause") {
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
        return bad("unknown stop '" + what + "' (pause N, halt [P], error, any, typed \"TEXT\")");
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
      } else if (kw == "wait") {
        // Only while the machine runs: a halted 920 does not advance its clock.
        if (cur->kind != Block::Typed) return bad("wait belongs in an 'on typed' block (the machine is halted here)");
        a.kind = Action::Wait;
        try {
          a.seconds = std::stod(rest);
        } catch (...) {
          return bad("wait needs seconds of emulated time: '" + rest + "'");
        }
        if (a.seconds <= 0) return bad("wait needs a positive time");
      } else {
        return bad("unknown action '" + kw + "' (switch, set, reset, type, run, stop, do, wait)");
      }
      if (cur->kind == Block::Typed && a.kind == Action::Run)
        return bad("run in an 'on typed' block: the machine is already running");
      cur->actions.push_back(a);
    }
  }
  return {};
}

Operator::Block* Operator::match(const Stop& s) {
  const CoreMemory& mem = m_.cpu().memory();
  const bool halt = s.reason == StopReason::Halt;
  const Word next = mem.read(s.p);
  const bool pause = halt && opcode_of(next) == 020 && !(next & (kIndexBit | kIndirectBit | kPopBit));
  const bool error = s.reason == StopReason::IoError || s.reason == StopReason::IoStall ||
                     s.reason == StopReason::Unassigned || s.reason == StopReason::IndirectLimit;
  for (Block& b : blocks_) {
    if (b.used) continue;
    bool hit = false;
    switch (b.kind) {
      case Block::Pause: hit = pause && (next & kAddrMask) == b.value; break;
      case Block::Halt: hit = halt && s.p == b.value; break;
      case Block::AnyHalt: hit = halt; break;
      case Block::Error: hit = error; break;
      case Block::Any: hit = true; break;
      case Block::Typed: break;  // the paper, not a stop (watch_paper)
    }
    if (hit) {
      b.used = b.once;
      return &b;
    }
  }
  return nullptr;
}

// Each occurrence of a text on the paper goes to the first `on typed` block for that
// text that is not used up (file order), so a run of `once` blocks answers the program's
// prompts one by one; a block fires at its N-th occurrence.
Operator::Outcome Operator::watch_paper(bool& fired) {
  fired = false;
  const std::string& paper = m_.typewriter().printed();
  for (Block& b : blocks_) {
    if (b.kind != Block::Typed || b.used) continue;
    std::size_t& at = typed_at_[b.text];
    for (std::size_t p; !b.used && (p = paper.find(b.text, at)) != std::string::npos;) {
      at = p + b.text.size();
      // The first unused block for this text gets the occurrence; it may not be `b`.
      Block* owner = nullptr;
      for (Block& o : blocks_)
        if (o.kind == Block::Typed && !o.used && o.text == b.text) {
          owner = &o;
          break;
        }
      if (++owner->seen < owner->value) continue;
      owner->seen = 0;
      owner->used = owner->once;
      fired = true;
      log_ << "\n[operator: typed \"" << owner->text << "\" at " << m_.cpu().seconds() << " s]\n";
      if (act(*owner) == Outcome::End) return Outcome::End;
    }
  }
  return Outcome::Hold;
}

Operator::Outcome Operator::act(Block& b) {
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
          return Outcome::End;
        }
        break;
      }
      case Action::Console:
        if (!m_.console().execute(a.text)) return Outcome::End;
        break;
      case Action::Wait: {
        if (!pending_.empty()) break;  // the machine already stopped during an earlier wait
        const Cycle until = m_.cpu().cycles() + static_cast<Cycle>(a.seconds * 1e6 / m_.cpu().config().cycle_us);
        Stop s = m_.run(until);
        if (s.reason != StopReason::CycleLimit) pending_.push_back(s);  // handled after the block
        break;
      }
      case Action::Run: run = true; break;
      case Action::Stop: return Outcome::End;
    }
  }
  return run ? Outcome::Run : Outcome::Hold;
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
  // With `on typed` blocks the operator reads the paper every 0.05 s of emulated time.
  const Cycle slice = has_typed_ ? static_cast<Cycle>(0.05 * 1e6 / us) : 0;
  for (;;) {
    Stop s;
    if (!pending_.empty()) {
      s = pending_.front();
      pending_.erase(pending_.begin());
    } else {
      Cycle until = limit;
      if (slice && (!limit || m_.cpu().cycles() + slice < limit)) until = m_.cpu().cycles() + slice;
      s = m_.run(until);
    }
    if (m_.expect_fired()) {
      log_ << "\n[operator: typed \"" << typed_ << "\" after " << halts_ << " halts, "
           << m_.cpu().seconds() << " s]\n";
      return 0;
    }
    if (has_typed_) {
      bool fired = false;
      if (watch_paper(fired) == Outcome::End) return 0;
      if (!pending_.empty() && s.reason == StopReason::CycleLimit) continue;  // a wait's stop comes next
      if (s.reason == StopReason::CycleLimit && !(limit && m_.cpu().cycles() >= limit)) continue;
      // The program asked for a key that the block just typed: it goes on reading.
      if (s.reason == StopReason::IoStall && m_.typewriter().pending_keys() > 0) continue;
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
    Block* b = match(s);
    if (!b) {
      log_ << "[operator: no procedure for this stop]\n";
      return 1;
    }
    if (act(*b) != Outcome::Run) return 0;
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
