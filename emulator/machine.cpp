// machine.cpp — Cpu + IoSystem + devices + console commands. See machine.h.
#include "emulator/machine.h"

#include <algorithm>
#include <cctype>
#include <csignal>
#include <ostream>

namespace sds {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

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

Machine::Machine(std::ostream& out, std::ostream& err, CpuConfig cfg)
    : out_(out), err_(err), cpu_(cfg) {
  cpu_.attach(&io_);
  for (io::Device* d : std::initializer_list<io::Device*>{&tty_, &ptr_, &ptp_, &cr_, &cp_, &lpt_, &dac_}) io_.add(d);
  console_ = std::make_unique<Console>(cpu_, out_, err_);
  io_.set_notice_sink([this](const std::string& s) {
    out_.flush();
    err_ << s << '\n';
  });
  tty_.set_printer([this](const std::string& s) {
    if (echo_) out_ << s;
  });
  tty_.add_listener([this](const std::string& s) { expect_check(s); });

  Console& c = *console_;
  auto verbs = [&](std::initializer_list<const char*> names, Console::Handler h) {
    for (const char* n : names) c.add_command(n, h);
  };
  verbs({"at", "att", "atta", "attac", "attach"}, [this](const auto& w) { return cmd_attach(w); });
  verbs({"det", "deta", "detac", "detach"}, [this](const auto& w) { return cmd_detach(w); });
  verbs({"bo", "boo", "boot"}, [this](const auto& w) { return cmd_boot(w); });
  verbs({"exp", "expe", "expec", "expect"}, [this](const auto& w) { return cmd_expect(w); });
  verbs({"type"}, [this](const auto& w) { return cmd_type(w); });
  for (const char* dev : {"TTY", "TTO", "TTI", "CR", "CP", "PTR", "PTP", "LPT", "DAC"})
    c.add_set_handler(dev, [this](const auto& w) { return set_device(w); });
  c.add_show_handler("CR", [this](const auto&) { out_ << cr_.describe() << '\n'; return std::string(); });
  c.add_show_handler("CP", [this](const auto&) { out_ << cp_.describe() << '\n'; return std::string(); });
  c.add_show_handler("PTR", [this](const auto&) { out_ << ptr_.describe() << '\n'; return std::string(); });
  c.add_show_handler("PTP", [this](const auto&) {
    out_ << "PTP     " << (ptp_.attached() ? "attached, " : "not attached, ") << ptp_.frames() << " frames punched\n";
    return std::string();
  });
  c.add_show_handler("LPT", [this](const auto&) {
    out_ << "LPT     " << (lpt_.attached() ? "attached, " : "not attached, ") << lpt_.lines() << " lines printed\n";
    return std::string();
  });
  auto show_tty = [this](const auto&) {
    out_ << "TTY     " << tty_.char_seconds * 1e3 << " ms a character, " << tty_.pending_keys() << " keys waiting\n";
    return std::string();
  };
  c.add_show_handler("TTY", show_tty);
  c.add_show_handler("TTO", show_tty);
  c.add_show_handler("CHAN", [this](const auto&) { out_ << io_.describe_w() << '\n'; return std::string(); });
  c.add_show_handler("DAC", [this](const auto&) { out_ << dac_.describe() << '\n'; return std::string(); });
  // A reset or boot discards W, as SIMH's reset does.
  c.on_reset([this] {
    io_.reset();
    looked_ = false;
  });
  c.set_runner([this](std::uint64_t max_instructions) { return run(0, max_instructions); });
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
  out_.flush();
}

void Machine::finish() {
  if (finished_) return;
  finished_ = true;
  io_.advance(cpu_.cycles());
  io_.finish_all();
  out_.flush();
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

std::string Machine::cmd_type(const std::vector<std::string>& w) {
  if (w.size() < 2) return "Missing argument";
  std::string text;
  if (!unquote(join_from(w, 1), text)) text = join_from(w, 1) + "\r";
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
// SIGINT stops the running machine. The handler goes in at the first run and stays: a pair
// of sigaction calls per run costs more than the run itself when the operator looks at the
// machine every 0.05 s of 920 time (several thousand runs per engine cycle). Outside a run
// SIGINT does what it did before the first run.
Cpu* volatile g_machine_running = nullptr;
void (*g_sigint_before)(int) = SIG_DFL;
extern "C" void machine_on_sigint(int sig) {
  if (Cpu* c = g_machine_running) return c->interrupt();
  if (g_sigint_before == SIG_IGN) return;
  if (g_sigint_before != SIG_DFL) return g_sigint_before(sig);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}
void install_sigint_handler() {
  static const bool installed = [] {
    const auto before = std::signal(SIGINT, machine_on_sigint);
    if (before != SIG_ERR) g_sigint_before = before;
    return true;
  }();
  (void)installed;
}
}  // namespace

Stop Machine::run(Cycle cycle_limit, std::uint64_t max_instructions) {
  io_.release();
  // While the machine stood halted, the typewriter or printer finished the word in W.
  if (!looked_) io_.drain_output(cpu_.cycles());
  install_sigint_handler();
  g_machine_running = &cpu_;
  Stop s = cpu_.run(max_instructions, cycle_limit);
  g_machine_running = nullptr;
  looked_ = s.reason == StopReason::CycleLimit;
  if (!looked_) sync();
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
