// operator.cpp — procedure files and the interactive console. See operator.h and
// docs/OPERATOR.md.
#include "emulator/operator.h"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "emulator/host_stop.h"
#include "emulator/pause.h"
#include "emulator/text.h"
#include "emulator/input_file.h"

namespace sds {
namespace {

constexpr double kLookSeconds = 0.05;  // between the operator's looks at the running machine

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

// A quoted text at the start of `r`: its length with the quotes, 0 if there is none.
std::size_t quoted_length(const std::string& r) {
  if (r.empty() || r[0] != '"') return 0;
  std::size_t close = 1;
  while (close < r.size() && (r[close] != '"' || r[close - 1] == '\\')) ++close;
  return close < r.size() ? close + 1 : 0;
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

bool decimal_word(const std::string& s, Word& v) {
  if (s.empty() || s.size() > 7 || s.find_first_not_of("0123456789") != std::string::npos) return false;
  v = static_cast<Word>(std::stoul(s));
  return true;
}

// The key of a paper block's reading position: lines and texts are read apart.
std::string paper_key(const Operator::Block& b) { return (b.kind == Operator::Block::Line ? "L" : "T") + b.text; }

}  // namespace

std::string Operator::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) return path + ": cannot open operator procedure";
  std::string text, error;
  if (!read_limited(in, path, kMaxSourceBytes, "operator procedure", text, error)) return error;
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse(text, path, dir.empty() ? "." : dir);
}

// ${NAME} replaced by the parameter's value.
std::string Operator::substitute(const std::string& line, std::string& error) const {
  std::string out;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line.compare(i, 2, "${") != 0) {
      out += line[i];
      continue;
    }
    const std::size_t close = line.find('}', i);
    if (close == std::string::npos) {
      error = "unclosed ${";
      return {};
    }
    const std::string name = line.substr(i + 2, close - i - 2);
    auto it = params_.find(name);
    if (it == params_.end()) {
      error = "unknown parameter ${" + name + "} (declare it first: param " + name + " DEFAULT)";
      return {};
    }
    out += it->second;
    i = close;
  }
  return out;
}

std::string Operator::parse(const std::string& text, const std::string& name, const std::string& dir) {
  name_ = name;
  params_["DIR"] = dir;
  std::istringstream in(text);
  int n = 0;
  Block* cur = nullptr;
  for (std::string raw; std::getline(in, raw);) {
    ++n;
    auto bad = [&](const std::string& why) { return name + ":" + std::to_string(n) + ": " + why; };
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
    std::string error;
    line = substitute(line, error);
    if (!error.empty()) return bad(error);
    std::istringstream ws(line);
    std::string kw;
    ws >> kw;
    std::string rest;
    std::getline(ws, rest);
    rest = trim(rest);
    if (kw == "param") {
      std::istringstream ps(rest);
      std::string p, value;
      ps >> p;
      std::getline(ps, value);
      value = trim(value);
      if (p.empty() || p.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != std::string::npos || p == "DIR")
        return bad("param needs a NAME (capitals, digits, _) and a default: param NAME DEFAULT");
      auto it = set_.find(p);
      params_[p] = it != set_.end() ? it->second : value;
    } else if (kw == "console") {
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
        if (what == "halts") limits_.halts = static_cast<unsigned>(std::stoul(v));
        else if (what == "repeats") limits_.repeats = static_cast<unsigned>(std::stoul(v));
        else if (what == "time") limits_.seconds = std::stod(v);
        else if (what == "instructions") limits_.instructions = std::stoull(v);
        else if (what == "reader-empty") limits_.reader_empty = std::stod(v);
        else if (what == "no-halt") limits_.no_halt = std::stod(v);
        else if (what == "typed") {
          if (!quoted(v, limits_.typed)) return bad("limit typed needs a text");
        } else return bad("unknown limit '" + what + "' (halts, repeats, time, instructions, typed, reader-empty, no-halt)");
      } catch (...) {
        return bad("limit " + what + ": not a number: '" + v + "'");
      }
    } else if (kw == "on") {
      Block b;
      b.line = n;
      std::string spec = rest;
      const bool typed = spec.rfind("typed", 0) == 0, lines = spec.rfind("line", 0) == 0;
      if (typed || lines) {  // on typed|line "TEXT" [N] [once]
        b.kind = typed ? Block::Typed : Block::Line;
        const char* form = typed ? "on typed" : "on line";
        const std::string r = trim(spec.substr(typed ? 5 : 4));
        const std::size_t len = quoted_length(r);
        if (!len || !quoted(r.substr(0, len), b.text) || b.text.empty())
          return bad(std::string(form) + " needs a quoted text: " + form + " \"TEXT\" [N] [once]");
        spec = r.substr(len);
        has_paper_blocks_ = true;
      } else if (const auto at = spec.find(" after "); at != std::string::npos) {  // on STOP [once] after "TEXT"
        const std::string r = trim(spec.substr(at + 7));
        if (quoted_length(r) != r.size() || !quoted(r, b.after) || b.after.empty())
          return bad("after needs a quoted text, last: on STOP [once] after \"TEXT\"");
        spec = spec.substr(0, at);
      }
      std::istringstream ls(spec);
      std::vector<std::string> w;
      for (std::string t; ls >> t;) w.push_back(t);
      if (!w.empty() && w.back() == "once") b.once = true, w.pop_back();
      const bool paper = typed || lines;
      // A stop block's condition on the machine: `if reader empty`.
      if (const auto at = std::find(w.begin(), w.end(), "if"); at != w.end()) {
        if (paper || w.end() - at != 3 || at[1] != "reader" || at[2] != "empty")
          return bad("a condition is 'if reader empty', after the stop: on STOP if reader empty [once]");
        b.reader_empty = true;
        w.erase(at, w.end());
      }
      const std::string what = paper ? (typed ? "typed" : "line") : (w.empty() ? "" : w[0]);
      const std::string v = paper ? (w.empty() ? "" : w[0]) : (w.size() > 1 ? w[1] : "");
      if (w.size() > (paper ? 1u : 2u)) return bad("on " + what + ": unexpected '" + w.back() + "'");
      if (paper) {
        b.value = 1;
        if (!v.empty()) {
          if (!decimal_word(v, b.value)) return bad("on " + what + ": the occurrence must be a number: '" + v + "'");
          if (b.value == 0) return bad("on " + what + ": the occurrence counts from 1");
        }
      } else if (what == "pause") {  // on pause [N | N-M]: decimal, as written in FORTRAN
        b.kind = Block::Pause;
        b.value = 0, b.last = kAddrMask;
        if (!v.empty()) {
          const auto dash = v.find('-');
          if (!decimal_word(v.substr(0, dash), b.value) ||
              !decimal_word(dash == std::string::npos ? v : v.substr(dash + 1), b.last) || b.last < b.value)
            return bad("on pause needs a number or a range N-M: '" + v + "'");
        }
      } else if (what == "halt") {
        b.kind = v.empty() ? Block::AnyHalt : Block::Halt;
        if (!v.empty() && !octal_word(v, b.value)) return bad("on halt needs an octal P: '" + v + "'");
      } else if (what == "error") {
        b.kind = Block::Error;
      } else if (what == "any") {
        b.kind = Block::Any;
      } else {
        return bad("unknown stop '" + what +
                   "' (pause [N], halt [P], error, any, typed \"TEXT\", line \"TEXT\")");
      }
      blocks_.push_back(b);
      cur = &blocks_.back();
    } else {
      if (!cur) return bad("'" + kw + "' outside an 'on' block");
      // Whether the machine runs at this point of the block: it does in a paper block,
      // and after `run` in a stop block.
      bool running = cur->watches_paper();
      for (const Action& a : cur->actions) running = running || a.kind == Action::Run;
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
        if (!typed_text(rest, a.text)) return bad("type needs a text");
      } else if (kw == "run") {
        if (cur->watches_paper()) return bad("run in an 'on " + std::string(cur->kind == Block::Typed ? "typed" : "line") +
                                             "' block: the machine is already running");
        if (running) return bad("run twice in a block");
        a.kind = Action::Run;
      } else if (kw == "stop") {
        a.kind = Action::Stop;
      } else if (kw == "do") {
        a.kind = Action::Console;
        a.text = rest;
      } else if (kw == "mark") {
        if (rest.empty() || rest.find_first_of(" \t") != std::string::npos) return bad("mark needs a NAME");
        a.kind = Action::Mark;
        a.text = rest;
      } else if (kw == "wait") {
        // Only while the machine runs: a halted 920 does not advance its clock.
        if (!running) return bad("wait belongs in an 'on typed' block or after run (the machine is halted here)");
        if (rest == "keys") {
          a.kind = Action::WaitKeys;
        } else {
          a.kind = Action::Wait;
          try {
            a.seconds = std::stod(rest);
          } catch (...) {
            return bad("wait needs seconds of emulated time or 'keys': '" + rest + "'");
          }
          if (a.seconds <= 0) return bad("wait needs a positive time");
        }
      } else {
        return bad("unknown action '" + kw + "' (switch, set, reset, type, run, stop, do, wait, mark)");
      }
      cur->actions.push_back(a);
    }
  }
  for (const auto& [p, v] : set_)
    if (!params_.count(p)) return name + ": no parameter " + p + " in the procedure";
  return {};
}

Operator::Block* Operator::match(const Stop& s) {
  const bool halt = s.reason == StopReason::Halt;
  const int pause = halt ? pause_number(m_.cpu().memory().read(s.p)) : -1;
  const bool error = s.reason == StopReason::IoError || s.reason == StopReason::IoStall ||
                     s.reason == StopReason::Unassigned || s.reason == StopReason::IndirectLimit;
  const std::string& paper = m_.typewriter().printed();
  for (Block& b : blocks_) {
    if (b.used) continue;
    bool hit = false;
    switch (b.kind) {
      case Block::Pause:
        hit = pause >= 0 && static_cast<Word>(pause) >= b.value && static_cast<Word>(pause) <= b.last;
        break;
      case Block::Halt: hit = halt && pause < 0 && s.p == b.value; break;
      case Block::AnyHalt: hit = halt && pause < 0; break;
      case Block::Error: hit = error; break;
      case Block::Any: hit = true; break;
      case Block::Typed:
      case Block::Line: break;  // the paper, not a stop (watch_paper)
    }
    if (hit && !b.after.empty()) hit = paper.find(b.after, paper_start_) != std::string::npos;
    if (hit && b.reader_empty) hit = m_.card_reader().hopper() == 0;
    if (hit) {
      b.used = b.once;
      return &b;
    }
  }
  return nullptr;
}

// Each occurrence of a text on the paper goes to the first `on typed` block for that
// text that is not used up (file order), so a run of `once` blocks answers the program's
// prompts one by one; a block fires at its N-th occurrence. `on line` blocks count the
// same way, an occurrence once its line has been typed to its end.
Operator::Outcome Operator::watch_paper() {
  const std::string& paper = m_.typewriter().printed();
  for (Block& b : blocks_) {
    if (!b.watches_paper() || b.used) continue;
    std::size_t& at = paper_at_[paper_key(b)];
    for (std::size_t p; !b.used && (p = paper.find(b.text, at)) != std::string::npos;) {
      std::size_t end = p + b.text.size();
      if (b.kind == Block::Line) {
        const std::size_t nl = paper.find('\n', end);
        if (nl == std::string::npos) break;  // the line is still being typed
        end = nl + 1;
      }
      at = end;
      // The first unused block for this text gets the occurrence; it may not be `b`.
      Block* owner = nullptr;
      for (Block& o : blocks_)
        if (o.kind == b.kind && !o.used && o.text == b.text) {
          owner = &o;
          break;
        }
      if (++owner->seen < owner->value) continue;
      owner->seen = 0;
      owner->used = owner->once;
      log_ << "\n[operator: " << (b.kind == Block::Line ? "line" : "typed") << " \"" << owner->text << "\" at "
           << m_.cpu().seconds() << " s]\n";
      if (act(*owner, -1) == Outcome::End) return Outcome::End;
    }
  }
  return Outcome::Hold;
}

void Operator::run_while(const std::function<bool()>& go_on) {
  if (!pending_.empty()) return;  // the machine already stopped during an earlier wait
  const Cycle look = static_cast<Cycle>(kLookSeconds * 1e6 / m_.cpu().config().cycle_us);
  while (go_on()) {
    Stop s = m_.run(m_.cpu().cycles() + look);
    if (s.reason != StopReason::CycleLimit || !m_.limit_reached().empty()) {
      pending_.push_back(s);  // answered after the block
      return;
    }
  }
}

Operator::Outcome Operator::act(Block& b, int pause) {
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
          ending_ = Ending::Failed;
          return Outcome::End;
        }
        break;
      }
      case Action::Console:
        if (!m_.console().execute(a.text)) {
          ending_ = Ending::Failed;
          return Outcome::End;
        }
        break;
      case Action::Mark: {
        Mark mk{a.text, b.line, m_.cpu().cycles(), m_.cpu().seconds(), m_.cpu().instructions(), pause,
                m_.dac().samples().size(), m_.typewriter().printed().size()};
        marks_.push_back(mk);
        log_ << "[operator: mark " << a.text << " at " << mk.seconds << " s]\n";
        break;
      }
      case Action::Wait: {  // on at the first look after S seconds
        const double t0 = m_.cpu().seconds();
        run_while([&] { return m_.cpu().seconds() - t0 <= a.seconds; });
        break;
      }
      case Action::WaitKeys:
        run_while([&] { return m_.typewriter().pending_keys() > 0; });
        break;
      case Action::Run: run = true; break;
      case Action::Stop: ending_ = Ending::Stopped; return Outcome::End;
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
  if (!start()) {
    ending_ = Ending::BadStart;
    return 1;
  }
  if (!limits_.typed.empty()) m_.expect(limits_.typed);
  const std::string& paper = m_.typewriter().printed();
  // What was typed before the procedure started is not looked at (a text that began
  // just before is still found).
  paper_start_ = paper.size();
  for (const Block& b : blocks_)
    if (b.watches_paper()) paper_at_[paper_key(b)] = paper.size() - std::min(paper.size(), b.text.size() - 1);
  start_cycle_ = m_.cpu().cycles();
  start_instructions_ = m_.cpu().instructions();
  const double us = m_.cpu().config().cycle_us;
  const Cycle limit = limits_.seconds > 0 ? start_cycle_ + static_cast<Cycle>(limits_.seconds * 1e6 / us) : 0;
  const Cycle look =
      has_paper_blocks_ || look_ || limits_.reader_empty > 0 ? static_cast<Cycle>(kLookSeconds * 1e6 / us) : 0;
  // limit no-halt and reader-empty count from the start and from each RUN.
  Cycle resumed = start_cycle_;
  double empty_since = -1;
  auto no_halt_at = [&] { return limits_.no_halt > 0 ? resumed + static_cast<Cycle>(limits_.no_halt * 1e6 / us) : 0; };
  // What ended the procedure, logged as "[operator: WHY]" and kept (why_ended()).
  auto end = [&](Ending e, int status, const std::string& why = {}) {
    ending_ = e;
    const bool nl = !why.empty() && why[0] == '\n';  // on a line of its own after the paper
    why_ = why.substr(nl);
    if (!why_.empty()) log_ << (nl ? "\n" : "") << "[operator: " << why_ << "]\n";
    return status;
  };
  auto clock = [&] {
    std::ostringstream c;
    c << ", 920 time " << m_.cpu().seconds() << " s";
    return c.str();
  };
  auto ended = [&] { return ending_ == Ending::Failed ? 1 : 0; };  // a block's stop, or an action failed
  for (;;) {
    Stop s;
    if (!pending_.empty()) {
      s = pending_.front();
      pending_.erase(pending_.begin());
    } else {
      Cycle until = limit;
      if (const Cycle nh = no_halt_at(); nh && (!until || nh < until)) until = nh;
      if (look && (!until || m_.cpu().cycles() + look < until)) until = m_.cpu().cycles() + look;
      std::uint64_t budget = UINT64_MAX;
      if (limits_.instructions) {
        const std::uint64_t used = m_.cpu().instructions() - start_instructions_;
        budget = used < limits_.instructions ? limits_.instructions - used : 0;
      }
      s = m_.run(until, budget);
    }
    last_stop_ = s;
    // The machine's own limits (max-seconds, max-instructions) and a file that could not
    // be written end the procedure whatever its blocks say.
    if (!m_.limit_reached().empty()) return end(Ending::RunLimit, 1, "\n" + m_.limit_message());
    if (const std::string e = m_.output_error(); !e.empty())
      return end(Ending::OutputError, 1, "\noutput lost: " + e + "; stopped at " + m_.where(s.p) + clock());
    if (m_.expect_fired())
      return end(Ending::Limit, 0, "\nlimit typed \"" + limits_.typed + "\" after " + std::to_string(halts_) + " halts" + clock());
    const bool at_limit = s.reason == StopReason::CycleLimit && limit && m_.cpu().cycles() >= limit;
    if (s.reason == StopReason::CycleLimit && !at_limit) {  // the runaways
      std::ostringstream v;
      if (const Cycle nh = no_halt_at(); nh && m_.cpu().cycles() >= nh) {
        v << "limit no-halt " << limits_.no_halt << ": no halt within " << limits_.no_halt << " s of 920 time, at "
          << m_.where(m_.cpu().regs().p) << clock();
        return end(Ending::RunLimit, 1, "\n" + v.str());
      }
      if (limits_.reader_empty > 0) {
        if (m_.card_reader().hopper() > 0) empty_since = -1;
        else if (empty_since < 0) empty_since = m_.cpu().seconds();
        else if (m_.cpu().seconds() - empty_since >= limits_.reader_empty) {
          v << "limit reader-empty " << limits_.reader_empty << ": the card reader has been empty for "
            << limits_.reader_empty << " s of 920 time and the machine has not halted, at " << m_.where(m_.cpu().regs().p)
            << clock() << ": waiting for cards that are not there";
          return end(Ending::RunLimit, 1, "\n" + v.str());
        }
      }
    }
    // A look at the running machine (or the program waiting for a key): the paper, and
    // the caller's own look.
    if (s.reason == StopReason::CycleLimit && !at_limit) {
      if (has_paper_blocks_ && watch_paper() == Outcome::End) return ended();
      if (look_ && !look_()) return end(Ending::Look, 0, "\nended by the caller's look" + clock());
      continue;
    }
    // The program waits at the keyboard and nothing is typed: the caller's next line.
    if (s.reason == StopReason::IoStall && keyboard_ && m_.io().w().unit == 001 && m_.typewriter().pending_keys() == 0) {
      std::string line, err;
      if (keyboard_(line)) {
        if (line.empty() || line.back() != '\r') line += '\r';
        if (!m_.typewriter().type(line, m_.cpu().cycles(), err)) return end(Ending::Failed, 1, "\nkeyboard: " + err);
        continue;
      }
    }
    if (s.reason == StopReason::IoStall && has_paper_blocks_) {
      if (watch_paper() == Outcome::End) return ended();
      // The program asked for a key that a block just typed: it goes on reading.
      if (m_.typewriter().pending_keys() > 0) continue;
    }
    const int pause = s.reason == StopReason::Halt ? pause_number(m_.cpu().memory().read(s.p)) : -1;
    // A PAUSE as the memo and the procedures number it (decimal), not as the NOP's octal.
    if (pause >= 0) log_ << "\nPAUSE " << pause << ", P: " << octal(s.p, 5) << ", 920 time " << m_.cpu().seconds() << " s\n";
    else log_ << '\n' << m_.console().stop_message(s) << '\n';
    std::ostringstream v;
    if (s.reason == StopReason::CycleLimit) {
      v << "limit time " << limits_.seconds << " s";
      return end(Ending::Limit, 0, v.str());
    }
    if (s.reason == StopReason::Interrupted)
      return end(Ending::Interrupted, 1, "stopped (" + s.message + ") at " + m_.where(s.p) + clock());
    if (s.reason == StopReason::Halt) {
      ++halts_;
      if (pause >= 0) ++pauses_;
    }
    if (halts_ >= limits_.halts) return end(Ending::Limit, 0, "limit halts " + std::to_string(halts_) + clock());
    if (limits_.instructions && m_.cpu().instructions() - start_instructions_ >= limits_.instructions)
      return end(Ending::Limit, 0,
                 "limit instructions " + std::to_string(limits_.instructions) + " at " + m_.where(s.p) + clock());
    Block* b = match(s);
    if (!b) return end(Ending::Unanswered, 1, "no procedure for this stop");
    // The same answer to the same stop, again and again (RUN at a PAUSE in a loop): a
    // runaway, not a procedure.
    if (b == last_block_ && s.p == last_p_ && s.reason == last_reason_) {
      if (++repeats_ >= limits_.repeats)
        return end(Ending::RunLimit, 1,
                   "limit repeats " + std::to_string(limits_.repeats) + ": " + name_ + ":" + std::to_string(b->line) +
                       " answered the same stop at " + m_.where(s.p) + " " + std::to_string(repeats_) +
                       " times in a row" + clock());
    } else {
      last_block_ = b, last_p_ = s.p, last_reason_ = s.reason, repeats_ = 1;
    }
    const Outcome o = act(*b, pause);
    if (o == Outcome::End) return ended();
    if (s.reason == StopReason::Halt) resumed = m_.cpu().cycles(), empty_since = -1;
    if (o == Outcome::Hold) return end(Ending::Stopped, 0);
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
    m_.io().advance(m_.cpu().cycles());  // what the typewriter has typed by now, on the terminal
    std::cout << std::flush;
    last_stop_ = s;
    if (!m_.limit_reached().empty() || !m_.output_error().empty()) {
      log_ << "\r\n[operator: " << (m_.limit_reached().empty() ? "output lost: " + m_.output_error() : m_.limit_message())
           << "]\r\n" << std::flush;
      ending_ = m_.limit_reached().empty() ? Ending::OutputError : Ending::RunLimit;
      return 1;
    }
    if (s.reason == StopReason::Interrupted && host_stop_signal()) {
      log_ << "\r\n[operator: stopped (" << s.message << ") at " << m_.where(s.p) << "]\r\n" << std::flush;
      ending_ = Ending::Interrupted;
      return 1;
    }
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
