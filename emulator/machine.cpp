// machine.cpp — Cpu + IoSystem + devices + console commands. See machine.h.
#include "emulator/machine.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <ostream>
#include <sstream>

#include "emulator/host_stop.h"

#include "emulator/text.h"

namespace sds {
namespace {

using text::lower;

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    std::size_t c = s.find(',', start);
    if (c == std::string::npos) c = s.size();
    if (c > start) out.push_back(s.substr(start, c - start));
    start = c + 1;
  }
  return out;
}

// SIMH-style quoted text: "..." with \r \n \t \\ \" and \ooo escapes.
bool unquote(const std::string& in, std::string& out) {
  if (in.size() < 2 || in.front() != '"' || in.back() != '"') return false;
  out.clear();
  for (std::size_t i = 1; i + 1 < in.size(); ++i) {
    char c = in[i];
    if (c != '\\' || i + 2 >= in.size()) {
      out += c;
      continue;
    }
    char e = in[++i];
    switch (e) {
      case 'r': out += '\r'; break;
      case 'n': out += '\n'; break;
      case 't': out += '\t'; break;
      case 'b': out += '\b'; break;
      case '\\': out += '\\'; break;
      case '"': out += '"'; break;
      default:
        if (e >= '0' && e <= '7') {
          int v = e - '0';
          for (int k = 0; k < 2 && i + 2 < in.size() && in[i + 1] >= '0' && in[i + 1] <= '7'; ++k) v = v * 8 + (in[++i] - '0');
          out += static_cast<char>(v);
        } else {
          out += e;
        }
    }
  }
  return true;
}

std::string join_from(const std::vector<std::string>& w, std::size_t from) {
  std::string s;
  for (std::size_t i = from; i < w.size(); ++i) s += (i > from ? " " : "") + w[i];
  return s;
}

bool parse_number(const std::string& s, double& v) {
  try {
    std::size_t n = 0;
    v = std::stod(s, &n);
    return n == s.size() && v > 0;
  } catch (...) {
    return false;
  }
}

}  // namespace

Machine::Machine(std::ostream& out_stream, std::ostream& err_stream, CpuConfig cfg)
    : out_name_(&out_stream == &std::cout ? "standard output" : "the typewriter's output stream"),
      out_checked_(out_stream.good()),
      cpu_(cfg),
      io_(cpu_) {
  for (io::Device* d : std::initializer_list<io::Device*>{&tty_, &ptr_, &ptp_, &cr_, &cp_, &lpt_, &dac_}) io_.add(d);
  console_ = std::make_unique<Console>(cpu_, out_stream, err_stream);
  io_.set_notice_sink([this](const std::string& s) {
    this->out().flush();
    this->err() << s << '\n';
  });
  tty_.set_printer([this](const std::string& s) {
    if (!echo_) return;
    this->out() << s;
    if (out_checked_ && !this->out() && out_error_.empty()) {
      out_error_ = out_name_ + ": cannot write (" + (errno ? std::strerror(errno) : "write failed") + ")";
      tty_.output_failed(out_error_);
    }
  });
  tty_.add_listener([this](const std::string& s) { expect_check(s); });

  Console& c = *console_;
  c.add_command("attach", [this](const auto& w) { return cmd_attach(w); });
  c.add_command("detach", [this](const auto& w) { return cmd_detach(w); });
  c.add_command("boot", [this](const auto& w) { return cmd_boot(w); });
  c.add_command("expect", [this](const auto& w) { return cmd_expect(w); });
  c.add_command("type", [this](const auto& w) { return cmd_type(w); });
  c.add_help("at{tach} {-n} <dev> <file>", "attach a file: cr (decks A,B,...), ptr (tape), cp ptp lpt tty (output), "
             "dac plot scope (D-A samples, pictures)");
  c.add_help("det{ach} <dev>|all", "detach (output files are completed)");
  c.add_help("b{oot} cr|ptr", "FILL from the card reader or the paper-tape reader and run");
  c.add_help("exp{ect} {[n]} \"<text>\"", "stop when the typewriter has printed the text (the nth time)");
  c.add_help("t{ype} \"<text>\"|<text>", "type on the typewriter's keyboard (a carriage return is added)");
  c.add_help("set tty|cr|ptr|ptp|lpt|dac <param>=<value>", "device speeds (cps, cpm, lpm), the oscilloscope (docs/IO.md)");
  c.add_help("sh{ow} cr|cp|ptr|ptp|lpt|tty|chan|dac", "a device's state");
  for (const char* dev : {"TTY", "TTO", "TTI", "CR", "CP", "PTR", "PTP", "LPT", "DAC"})
    c.add_set_handler(dev, [this](const auto& w) { return set_device(w); });
  c.add_show_handler("CR", [this](const auto&) { out() << cr_.describe() << '\n'; return std::string(); });
  c.add_show_handler("CP", [this](const auto&) { out() << cp_.describe() << '\n'; return std::string(); });
  c.add_show_handler("PTR", [this](const auto&) { out() << ptr_.describe() << '\n'; return std::string(); });
  auto ptp = [this] {
    return std::string(ptp_.attached() ? "attached, " : "not attached, ") + std::to_string(ptp_.frames()) + " frames punched";
  };
  auto lpt = [this] {
    return std::string(lpt_.attached() ? "attached, " : "not attached, ") + std::to_string(lpt_.lines()) + " lines printed";
  };
  auto tty = [this] {
    std::ostringstream o;
    o << tty_.char_seconds * 1e3 << " ms a character, " << tty_.pending_keys() << " keys waiting";
    return o.str();
  };
  c.add_show_handler("PTP", [this, ptp](const auto&) { out() << "PTP     " << ptp() << '\n'; return std::string(); });
  c.add_show_handler("LPT", [this, lpt](const auto&) { out() << "LPT     " << lpt() << '\n'; return std::string(); });
  auto show_tty = [this, tty](const auto&) {
    out() << "TTY     " << tty() << '\n';
    return std::string();
  };
  c.add_show_handler("TTY", show_tty);
  c.add_show_handler("TTO", show_tty);
  c.add_show_handler("CHAN", [this](const auto&) { out() << io_.describe_w() << '\n'; return std::string(); });
  c.add_show_handler("DAC", [this](const auto&) { out() << dac_.describe() << '\n'; return std::string(); });
  // `show config`: one line a device, its state as the device describes it.
  c.add_device("CHAN", [this] { return io_.describe_w(); });
  c.add_device("TTY", tty);
  c.add_device("PTR", [this] { return ptr_.describe(); });
  c.add_device("PTP", ptp);
  c.add_device("CR", [this] { return cr_.describe(); });
  c.add_device("CP", [this] { return cp_.describe(); });
  c.add_device("LPT", lpt);
  c.add_device("DAC", [this] { return dac_.describe(); });
  // A reset or boot discards W, as SIMH's reset does.
  c.on_reset([this] {
    io_.reset();
    looked_ = false;
  });
  c.set_runner([this](std::uint64_t max_instructions, Cycle cycle_limit) {
    Stop s = run(cycle_limit, max_instructions);
    // A slice of the console's run: what the typewriter has typed by now, on the console.
    if (s.reason == StopReason::CycleLimit) io_.advance(cpu_.cycles());
    // At the console ^C (SIGINT) stops the machine and the console goes on, as SIMH's;
    // SIGTERM stays: every later run returns at once, and the command ends.
    if (s.reason == StopReason::Interrupted && host_stop_signal() == SIGINT) clear_host_stop();
    return s;
  });
  // Keys typed while the machine runs go to the typewriter's keyboard, struck now.
  c.on_key([this](char k) {
    std::string error;
    return tty_.type(std::string(1, k == '\n' ? '\r' : k), cpu_.cycles(), error);
  });
  c.set_key_wait([this](const Stop& s) {
    return s.reason == StopReason::IoStall && tty_.keyboard_connected() && tty_.pending_keys() == 0;
  });
  c.on_stop([this](const Stop&) {
    const bool quiet = expect_fired_;
    expect_fired_ = false;
    return !quiet;
  });
}

Machine::~Machine() { finish(); }

void Machine::sync() {
  io_.advance(cpu_.cycles());
  io_.flush_all();
  flush_out();
}

void Machine::finish() {
  if (finished_) return;
  finished_ = true;
  io_.advance(cpu_.cycles());
  io_.finish_all();
  flush_out();
}

void Machine::flush_out() {
  errno = 0;
  out().flush();
  if (out_checked_ && !out() && out_error_.empty())
    out_error_ = out_name_ + ": cannot write (" + (errno ? std::strerror(errno) : "write failed") + ")";
}

std::string Machine::output_error() const {
  for (const io::Device* d : io_.devices())
    if (!d->write_error().empty()) return d->write_error();
  return out_error_;
}

std::string Machine::where(Word p) const {
  std::string w = "P " + octal(p, 5);
  if (locator_)
    if (std::string unit = locator_(p); !unit.empty()) w += " (" + unit + ")";
  return w;
}

std::string Machine::limit_message() const {
  if (limit_reached_.empty()) return {};
  char clock[96];
  std::snprintf(clock, sizeof clock, "; 920 time %.3f s, %llu instructions", cpu_.seconds(),
                static_cast<unsigned long long>(cpu_.instructions()));
  return "limit " + limit_reached_ + " reached at " + where(limit_stop_.p) + clock;
}

void Machine::expect_check(const std::string& s) {
  if (!expect_left_) return;
  expect_window_ += s;
  for (;;) {
    const std::size_t p = expect_window_.find(expect_text_);
    if (p == std::string::npos) break;
    expect_window_.erase(0, p + expect_text_.size());
    if (--expect_left_ == 0) {
      expect_fired_ = true;
      expect_window_.clear();
      io_.hold();
      cpu_.interrupt();
      return;
    }
  }
  if (expect_window_.size() > expect_text_.size()) expect_window_.erase(0, expect_window_.size() - expect_text_.size());
}

std::string Machine::cmd_expect(const std::vector<std::string>& w) {
  std::size_t i = 1;
  unsigned count = 1;
  if (i < w.size() && w[i].size() > 2 && w[i].front() == '[' && w[i].back() == ']') {
    try {
      count = static_cast<unsigned>(std::stoul(w[i].substr(1, w[i].size() - 2)));
    } catch (...) {
      return "Invalid argument";
    }
    if (count == 0) return "Invalid argument";
    ++i;
  }
  if (i >= w.size()) {  // `expect` alone: forget the rule
    expect_left_ = 0;
    return {};
  }
  std::string text;
  if (!unquote(join_from(w, i), text) || text.empty()) return "Invalid argument (expect [N] \"text\")";
  expect_text_ = text;
  expect_left_ = count;
  expect_window_.clear();
  return {};
}

bool typed_text(const std::string& rest, std::string& keys) {
  const auto a = rest.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return false;
  const std::string r = rest.substr(a, rest.find_last_not_of(" \t\r\n") - a + 1);
  if (!unquote(r, keys)) keys = r;
  if (keys.empty() || keys.back() != '\r') keys += '\r';
  return true;
}

std::string Machine::cmd_type(const std::vector<std::string>&) {
  std::string text;
  if (!typed_text(console_->arguments(), text)) return "Too few arguments";
  std::string error;
  if (!tty_.type(text, cpu_.cycles(), error)) return error;
  return {};
}

std::string Machine::cmd_attach(const std::vector<std::string>& w) {
  std::size_t i = 1;
  while (i < w.size() && w[i][0] == '-') ++i;  // -n (new file), -q, -e: output files are always new
  if (i + 2 != w.size()) return i + 2 > w.size() ? "Missing argument" : "Too many arguments";
  const std::string dev = lower(w[i]);
  const std::string& file = w[i + 1];
  std::string error;
  bool ok = false;
  if (dev == "cr") ok = cr_.attach(split_commas(file), error);
  else if (dev == "cp") ok = cp_.attach(file, error);
  else if (dev == "ptr") ok = ptr_.attach(file, error);
  else if (dev == "ptp") ok = ptp_.attach(file, error);
  else if (dev == "lpt") ok = lpt_.attach(file, error);
  else if (dev == "tty" || dev == "tto") ok = tty_.attach_transcript(file, error);
  else if (dev == "dac") ok = dac_.attach_csv(file, error);
  else if (dev == "plot") ok = dac_.attach_plot(file, error);
  else if (dev == "scope") ok = dac_.attach_scope(file, error);
  else return "Non-existent device";
  return ok ? std::string() : error;
}

std::string Machine::cmd_detach(const std::vector<std::string>& w) {
  if (w.size() != 2) return w.size() < 2 ? "Missing argument" : "Too many arguments";
  io_.advance(cpu_.cycles());
  const std::string dev = lower(w[1]);
  const bool all = dev == "all";
  bool known = all;
  if (all || dev == "cr") cr_.detach(), known = true;
  if (all || dev == "cp") cp_.detach(), known = true;
  if (all || dev == "ptr") ptr_.detach(), known = true;
  if (all || dev == "ptp") ptp_.detach(), known = true;
  if (all || dev == "lpt") lpt_.detach(), known = true;
  if (all || dev == "tty" || dev == "tto") tty_.detach_transcript(), known = true;
  if (all || dev == "dac") dac_.detach_csv(), known = true;
  if (all || dev == "plot") dac_.detach_plot(), known = true;
  if (all || dev == "scope") dac_.detach_scope(), known = true;
  return known ? std::string() : "Non-existent device";
}

// FILL, as SIMH models the console's fill switch (sds-software README §4): five words
// at 0-4, start at 1; the first word read from the device goes to 2 and is executed.
std::string Machine::cmd_boot(const std::vector<std::string>& w) {
  if (w.size() != 2) return w.size() < 2 ? "Missing argument" : "Too many arguments";
  if (std::string e = fill(w[1]); !e.empty()) return e;
  console_->run_machine();
  return {};
}

std::string Machine::fill(const std::string& device) {
  const std::string dev = lower(device);
  Word eom = 0;
  if (dev == "cr") {
    if (!cr_.attached()) return "CR: not attached (att cr FILE first)";
    eom = 000203606;  // EOM 3606: card reader, binary, 4 characters a word
  } else if (dev == "ptr") {
    if (!ptr_.attached()) return "PTR: not attached (att ptr FILE first)";
    eom = 000203604;  // EOM 3604: paper-tape reader, binary, 4 characters a word
  } else {
    return "Non-existent device";
  }
  cpu_.reset();
  cpu_.forget_breakpoint_stop();
  io_.reset();
  looked_ = false;
  CoreMemory& m = cpu_.memory();
  m.write(0, 077777771);  // -7
  m.write(1, 007100000);  // LDX 0
  m.write(2, eom);
  m.write(3, 003200002);  // WIM 2
  m.write(4, 000100002);  // BRU 2
  cpu_.regs().p = 1;
  return {};
}

namespace {
std::string host_stop_text(int why) {
  if (why == SIGINT) return "SIGINT";
  if (why == SIGTERM) return "SIGTERM";
  return "the host asked the run to stop";
}
}  // namespace

Stop Machine::run(Cycle cycle_limit, std::uint64_t max_instructions) {
  if (!limit_reached_.empty()) return limit_stop_;
  if (const int why = host_stop_signal()) {
    if (looked_) sync();  // the run that was looked at ends here
    looked_ = false;
    return Stop{StopReason::Interrupted, cpu_.regs().p, host_stop_text(why)};
  }
  // The run's limits: the tighter of the caller's and the machine's.
  const double us = cpu_.config().cycle_us;
  const Cycle max_cycle = limits_.seconds > 0 ? static_cast<Cycle>(std::ceil(limits_.seconds * 1e6 / us)) : 0;
  Cycle until = cycle_limit;
  if (max_cycle && (!until || max_cycle < until)) until = max_cycle;
  std::uint64_t budget = max_instructions;
  if (limits_.instructions)
    budget = std::min(budget, limits_.instructions > cpu_.instructions() ? limits_.instructions - cpu_.instructions() : 0);
  Stop s;
  if (budget == 0) {
    s = Stop{StopReason::StepDone, cpu_.regs().p, {}};
  } else if (until && cpu_.cycles() >= until) {
    s = Stop{StopReason::CycleLimit, cpu_.regs().p, {}};
  } else {
    io_.release();
    // While the machine stood halted, the typewriter or printer finished the word in W.
    if (!looked_) io_.drain_output(cpu_.cycles());
    set_running_cpu(&cpu_);
    s = cpu_.run(budget, until);
    set_running_cpu(nullptr);
  }
  if (s.reason == StopReason::CycleLimit && max_cycle && cpu_.cycles() >= max_cycle) {
    char v[64];
    std::snprintf(v, sizeof v, "%g", limits_.seconds);
    limit_reached_ = std::string("max-seconds (") + v + " s of 920 time)";
  } else if (s.reason == StopReason::StepDone && limits_.instructions && cpu_.instructions() >= limits_.instructions) {
    limit_reached_ = "max-instructions (" + std::to_string(limits_.instructions) + " instructions)";
  }
  if (!limit_reached_.empty()) s.message = "limit " + limit_reached_;
  looked_ = s.reason == StopReason::CycleLimit && limit_reached_.empty();
  if (looked_) return s;
  sync();
  if (s.reason == StopReason::Interrupted && host_stop_signal()) s.message = host_stop_text(host_stop_signal());
  // A file that could not be written ends the run as an I/O error naming it.
  if (std::string e = output_error(); !e.empty() && s.reason != StopReason::IoError) s = Stop{StopReason::IoError, s.p, e};
  if (!limit_reached_.empty()) limit_stop_ = s;
  return s;
}

void Machine::expect(const std::string& text, unsigned count) {
  expect_text_ = text;
  expect_left_ = text.empty() ? 0 : count;
  expect_window_.clear();
  expect_fired_ = false;
}

std::string Machine::set_device(const std::vector<std::string>& w) {
  const std::string dev = lower(w[1]);
  for (std::size_t i = 2; i < w.size(); ++i) {
    const std::string opt = lower(w[i]);
    // The oscilloscope (docs/DA-CONVERTER.md): set dac scope=xy|time, origin=IN, erase.
    if (dev == "dac" && (opt == "erase" || opt == "scope=xy" || opt == "scope=time")) {
      if (opt == "erase") dac_.erase_scope();
      else dac_.scope_mode = opt == "scope=xy" ? io::ScopeMode::XY : io::ScopeMode::Time;
      continue;
    }
    const auto eq = opt.find('=');
    if (eq == std::string::npos) return "Invalid argument";
    const std::string key = opt.substr(0, eq);
    double v = 0;
    if (!parse_number(opt.substr(eq + 1), v)) return "Invalid argument";
    if ((dev == "tty" || dev == "tto") && key == "cps") tty_.char_seconds = 1.0 / v;
    else if ((dev == "tty" || dev == "tti") && key == "keys") tty_.key_seconds = 1.0 / v;
    else if (dev == "ptr" && key == "cps") ptr_.frame_seconds = 1.0 / v;
    else if (dev == "ptp" && key == "cps") ptp_.frame_seconds = 1.0 / v;
    else if (dev == "cr" && key == "cpm") {
      // 1/3 of a card time feeds it, 2/3 read its 80 columns (400 cpm: 50 + 100 ms).
      const double card = 60.0 / v;
      cr_.feed_seconds = card / 3;
      cr_.column_seconds = card * 2 / 3 / 80;
    } else if (dev == "lpt" && key == "lpm") lpt_.line_seconds = 60.0 / v;
    else if (dev == "dac" && key == "origin") dac_.scope_origin_y = v;
    else return "Invalid argument";
  }
  return {};
}

}  // namespace sds
