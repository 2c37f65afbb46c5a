// console.cpp — SIMH command language. See console.h.
#include "emulator/console.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>

#include "emulator/disasm.h"

namespace sds {
namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> w;
  std::istringstream is(line);
  for (std::string s; is >> s;) w.push_back(s);
  return w;
}

bool parse_octal(const std::string& s, std::uint64_t& v) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 8);
  return ec == std::errc() && p == s.data() + s.size();
}

bool parse_decimal(const std::string& s, std::uint64_t& v) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 10);
  return ec == std::errc() && p == s.data() + s.size();
}

std::string join(const std::vector<std::string>& w, std::size_t from) {
  std::string s;
  for (std::size_t i = from; i < w.size(); ++i) s += (i > from ? " " : "") + w[i];
  return s;
}

// Abbreviation rule for verbs: `dep` and `deposit` both mean deposit.
bool is_verb(const std::string& w, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (w == n) return true;
  return false;
}

Cpu* g_running = nullptr;  // for SIGINT while the machine runs
extern "C" void on_sigint(int) {
  if (g_running) g_running->interrupt();
}

}  // namespace

Console::Console(Cpu& cpu, std::ostream& out, std::ostream& err) : cpu_(cpu), out_(out), err_(err) {
  auto reg = [this](const char* n, Word Registers::*field, int digits, Word mask) {
    registers_[n] = {[this, field] { return cpu_.regs().*field; },
                     [this, field, mask](Word v) { cpu_.regs().*field = v & mask; }, digits};
  };
  reg("A", &Registers::a, 8, kWordMask);
  reg("B", &Registers::b, 8, kWordMask);
  reg("X", &Registers::x, 8, kWordMask);
  reg("P", &Registers::p, 5, kAddrMask);
  registers_["OV"] = {[this] { return Word{cpu_.regs().ov}; }, [this](Word v) { cpu_.regs().ov = v & 1; }, 1};
  for (int n = 1; n <= 4; ++n)
    registers_["BPT" + std::to_string(n)] = {[this, n] { return Word{cpu_.breakpoint_switch(n)}; },
                                             [this, n](Word v) { cpu_.set_breakpoint_switch(n, v & 1); }, 1};
}

bool Console::execute(const std::string& raw) {
  std::string line = raw;
  if (auto c = line.find(';'); c != std::string::npos) line.erase(c);  // comment
  if (!line.empty() && line[0] == '#') line.clear();
  std::vector<std::string> words = split_words(line);
  if (words.empty()) return true;
  std::string error;
  if (upper(words[0]) == "ECHO") {  // echo keeps the rest of the raw line
    auto p = raw.find_first_not_of(" \t", raw.find_first_not_of(" \t") + words[0].size());
    out_ << (p == std::string::npos ? std::string() : raw.substr(p)) << '\n';
    return true;
  }
  try {
    error = dispatch(words);
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (error.empty()) return true;
  out_.flush();
  err_ << (where_.empty() ? "" : where_ + ": ") << error << ": " << join(words, 0) << '\n';
  return false;
}

std::string Console::dispatch(const std::vector<std::string>& w) {
  const std::string verb = [&] {
    std::string v = w[0];
    for (char& c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return v;
  }();
  if (is_verb(verb, {"d", "de", "dep", "depo", "depos", "deposi", "deposit"})) return cmd_deposit(w);
  if (is_verb(verb, {"e", "ex", "exa", "exam", "exami", "examin", "examine"})) return cmd_examine(w);
  if (is_verb(verb, {"set"})) return cmd_set(w);
  if (is_verb(verb, {"sh", "sho", "show"})) return cmd_show(w);
  if (is_verb(verb, {"g", "go"})) return cmd_go(w, false);
  if (is_verb(verb, {"ru", "run"})) return cmd_go(w, true);
  if (is_verb(verb, {"c", "co", "con", "cont", "conti", "contin", "continu", "continue"})) {
    if (w.size() > 1) return "Too many arguments";
    run_machine();
    return {};
  }
  if (is_verb(verb, {"s", "st", "ste", "step"})) return cmd_step(w);
  if (is_verb(verb, {"b", "br", "bre", "brea", "break"})) return cmd_break(w, true);
  if (is_verb(verb, {"nobr", "nobre", "nobrea", "nobreak"})) return cmd_break(w, false);
  if (is_verb(verb, {"re", "res", "rese", "reset"})) {
    cpu_.reset();
    for (auto& f : reset_hooks_) f();
    return {};
  }
  if (is_verb(verb, {"exi", "exit", "q", "qu", "qui", "quit", "bye"})) {
    exited_ = true;
    return {};
  }
  if (auto it = commands_.find(verb); it != commands_.end()) return it->second(w);
  return "Unknown command";
}

std::string Console::parse_value(const std::vector<std::string>& w, std::size_t from, Word& v) const {
  if (from >= w.size()) return "Missing value";
  if (std::isalpha(static_cast<unsigned char>(w[from][0]))) {  // symbolic instruction
    ParsedInstruction pi = assemble_instruction(join(w, from), cpu_.config().model);
    if (!pi.word) return "Invalid argument (" + pi.error + ")";
    v = *pi.word;
    return {};
  }
  if (w.size() > from + 1) return "Too many arguments";
  std::uint64_t n = 0;
  if (!parse_octal(w[from], n) || n > kWordMask) return "Invalid argument";
  v = static_cast<Word>(n);
  return {};
}

std::string Console::cmd_deposit(const std::vector<std::string>& w) {
  std::size_t i = 1;
  while (i < w.size() && w[i][0] == '-') ++i;  // switches such as -m are accepted
  if (i + 1 >= w.size()) return "Missing argument";
  Word v = 0;
  if (std::string e = parse_value(w, i + 1, v); !e.empty()) return e;
  const std::string target = upper(w[i]);
  if (auto it = registers_.find(target); it != registers_.end()) {
    it->second.set(v);
    return {};
  }
  std::uint64_t lo = 0, hi = 0;
  auto dash = target.find('-');
  if (!parse_octal(target.substr(0, dash), lo) ||
      (dash != std::string::npos ? !parse_octal(target.substr(dash + 1), hi) : (hi = lo, false)) ||
      hi < lo)
    return "Invalid argument";
  if (hi >= cpu_.memory().size()) return "Address out of range";
  for (std::uint64_t a = lo; a <= hi; ++a) cpu_.memory().write(static_cast<Word>(a), v);
  return {};
}

std::string Console::cmd_examine(const std::vector<std::string>& w) {
  char mode = 'o';
  std::size_t i = 1;
  for (; i < w.size() && w[i][0] == '-'; ++i) {
    const std::string sw = upper(w[i]);
    if (sw == "-M") mode = 'm';
    else if (sw == "-D") mode = 'd';
    else if (sw == "-O") mode = 'o';
    else return "Invalid switch";
  }
  if (i >= w.size()) return "Missing argument";
  std::vector<std::string> items;
  for (; i < w.size(); ++i) {
    std::string s = w[i];
    for (std::size_t p; (p = s.find(',')) != std::string::npos; s.erase(0, p + 1))
      if (p) items.push_back(s.substr(0, p));
    if (!s.empty()) items.push_back(s);
  }
  auto show = [&](const std::string& label, Word v, int digits) {
    out_ << label << ":\t";
    if (mode == 'm') out_ << disassemble(v, cpu_.config().model);
    else if (mode == 'd') out_ << v;
    else out_ << octal(v, digits);
    out_ << '\n';
  };
  for (const std::string& item : items) {
    const std::string name = upper(item);
    if (auto it = registers_.find(name); it != registers_.end()) {
      show(name, it->second.get(), it->second.digits);
      continue;
    }
    std::uint64_t lo = 0, hi = 0;
    auto dash = name.find('-');
    if (!parse_octal(name.substr(0, dash), lo) ||
        (dash != std::string::npos ? !parse_octal(name.substr(dash + 1), hi) : (hi = lo, false)) ||
        hi < lo)
      return "Invalid argument";
    if (hi >= cpu_.memory().size()) return "Address out of range";
    for (std::uint64_t a = lo; a <= hi; ++a) {
      std::ostringstream label;
      label << std::oct << a;
      show(label.str(), cpu_.memory().read(static_cast<Word>(a)), 8);
    }
  }
  return {};
}

std::string Console::cmd_set(const std::vector<std::string>& w) {
  if (w.size() < 3) return "Missing argument";
  const std::string dev = upper(w[1]);
  if (dev != "CPU") {
    if (auto it = set_.find(dev); it != set_.end()) return it->second(w);
    return "Non-existent device";
  }
  for (std::size_t i = 2; i < w.size(); ++i) {
    const std::string opt = upper(w[i]);
    CpuConfig cfg = cpu_.config();
    if (opt == "4K" || opt == "8K" || opt == "12K" || opt == "16K") {
      cpu_.memory().resize(std::stoul(opt) * 1024);
    } else if (opt == "920" || opt == "930") {
      CpuConfig m = opt == "920" ? CpuConfig::sds920() : CpuConfig::sds930();
      m.indirect_limit = cfg.indirect_limit;
      m.unassigned_stops = cfg.unassigned_stops;
      m.sks_rule = cfg.sks_rule;
      cpu_.configure(m);
    } else if (opt.rfind("HISTORY", 0) == 0 || opt.rfind("HIST", 0) == 0) {
      auto eq = opt.find('=');
      std::uint64_t n = 0;
      if (eq == std::string::npos) n = 0;
      else if (!parse_decimal(opt.substr(eq + 1), n) || n > 1000000) return "Invalid argument";
      cpu_.set_history(static_cast<std::size_t>(n));
    } else if (opt.rfind("UNASSIGNED=", 0) == 0) {
      std::string v = opt.substr(11);
      if (v != "STOP" && v != "NOP") return "Invalid argument";
      cfg.unassigned_stops = v == "STOP";
      cpu_.configure(cfg);
    } else if (opt.rfind("SKS=", 0) == 0) {  // several tests in one SKS word (cpu.h SksRule)
      const std::string v = opt.substr(4);
      if (v != "ALL" && v != "SIMH") return "Invalid argument";
      cfg.sks_rule = v == "ALL" ? SksRule::AllClear : SksRule::Simh;
      cpu_.configure(cfg);
    } else if (opt.rfind("INDLIM=", 0) == 0) {
      std::uint64_t n = 0;
      if (!parse_decimal(opt.substr(7), n) || n == 0 || n > 1000) return "Invalid argument";
      cfg.indirect_limit = static_cast<int>(n);
      cpu_.configure(cfg);
    } else if (opt.rfind("CYCLE=", 0) == 0) {  // memory cycle in microseconds
      double us = 0;
      try { us = std::stod(opt.substr(6)); } catch (...) { return "Invalid argument"; }
      if (!(us > 0)) return "Invalid argument";
      cfg.cycle_us = us;
      cpu_.configure(cfg);
    } else {
      return "Invalid argument";
    }
  }
  return {};
}

void Console::print_history(std::size_t n) {
  out_ << "PC    OV A        B        X        EA    IR\n\n";
  for (const HistoryEntry& h : cpu_.history(n))
    out_ << octal(h.p, 5) << ' ' << (h.ov ? '1' : '0') << "  " << octal(h.a) << ' ' << octal(h.b)
         << ' ' << octal(h.x) << ' ' << octal(h.ea, 5) << ' ' << disassemble(h.ir, cpu_.config().model)
         << '\n';
}

std::string Console::cmd_show(const std::vector<std::string>& w) {
  if (w.size() < 2) return "Missing argument";
  const std::string what = upper(w[1]);
  if (what == "TIME") {
    out_ << "Time:\t" << cpu_.instructions() << '\n';
    return {};
  }
  if (what == "CLOCK") {  // ours: the emulated clock in cycles and seconds
    out_ << "Cycles:\t" << cpu_.cycles() << "\nSeconds:\t" << cpu_.seconds() << "\nInstructions:\t"
         << cpu_.instructions() << '\n';
    return {};
  }
  if (what == "BREAK") {
    for (Word a : cpu_.breakpoints()) out_ << octal(a, 5) << ":\tE\n";
    return {};
  }
  if (what == "CPU") {
    if (w.size() == 2) {
      const CpuConfig& c = cpu_.config();
      out_ << "CPU, " << (c.model == k920 ? "920" : "930") << ", " << cpu_.memory().size() / 1024
           << "KW, cycle " << c.cycle_us << " us, history " << cpu_.history_size() << '\n';
      return {};
    }
    const std::string opt = upper(w[2]);
    if (opt.rfind("HIST", 0) == 0) {
      std::size_t n = cpu_.history_size();
      if (auto eq = opt.find('='); eq != std::string::npos) {
        std::uint64_t k = 0;
        if (!parse_decimal(opt.substr(eq + 1), k)) return "Invalid argument";
        n = static_cast<std::size_t>(k);
      }
      if (cpu_.history_size() == 0) return "History table not enabled";
      print_history(n);
      return {};
    }
    return "Invalid argument";
  }
  if (auto it = show_.find(what); it != show_.end()) return it->second(w);
  return "Non-existent device";
}

std::string Console::stop_message(const Stop& s) const {
  const char* why = "Stopped";
  switch (s.reason) {
    case StopReason::None: why = "Stopped"; break;
    case StopReason::Halt: why = "HALT instruction"; break;
    case StopReason::Breakpoint: why = "Breakpoint"; break;
    case StopReason::StepDone: why = "Step expired"; break;
    case StopReason::Unassigned: why = "Invalid instruction"; break;
    case StopReason::IndirectLimit: why = "Nested indirects exceed limit"; break;
    case StopReason::IoStall: why = "I/O stall"; break;
    case StopReason::IoError: why = "Invalid I/O operation"; break;
    case StopReason::CycleLimit: why = "Time limit expired"; break;
    case StopReason::Interrupted: why = "Simulation stopped"; break;
  }
  std::string m = why;
  if (!s.message.empty()) m += " (" + s.message + ")";
  return m + ", P: " + octal(s.p, 5) + " (" + disassemble(cpu_.memory().read(s.p), cpu_.config().model) + ")";
}

Stop Console::run_machine(std::uint64_t max_instructions) {
  for (auto& f : run_hooks_) f();
  Stop s;
  if (runner_) {
    s = runner_(max_instructions);
  } else {
    g_running = &cpu_;
    auto old = std::signal(SIGINT, on_sigint);
    s = cpu_.run(max_instructions);
    std::signal(SIGINT, old);
    g_running = nullptr;
  }
  bool print = true;
  for (auto& f : stop_hooks_) print = f(s) && print;
  if (print) out_ << '\n' << stop_message(s) << '\n';
  out_.flush();
  return s;
}

std::string Console::cmd_go(const std::vector<std::string>& w, bool reset_first) {
  if (w.size() > 2) return "Too many arguments";
  std::uint64_t addr = 0;
  if (w.size() == 2 && (!parse_octal(w[1], addr) || addr > kAddrMask)) return "Invalid argument";
  if (reset_first) {
    cpu_.reset();
    for (auto& f : reset_hooks_) f();
  }
  if (w.size() == 2) cpu_.regs().p = static_cast<Word>(addr);
  run_machine();
  return {};
}

std::string Console::cmd_step(const std::vector<std::string>& w) {
  if (w.size() > 2) return "Too many arguments";
  std::uint64_t n = 1;
  if (w.size() == 2 && (!parse_decimal(w[1], n) || n == 0)) return "Invalid argument";
  run_machine(n);
  return {};
}

std::string Console::cmd_break(const std::vector<std::string>& w, bool on) {
  if (w.size() < 2) {
    if (on) return "Missing argument";
    cpu_.clear_breakpoints();
    return {};
  }
  for (std::size_t i = 1; i < w.size(); ++i) {
    std::string s = w[i];
    if (s[0] == '-') continue;  // -e (execution), the only kind
    std::uint64_t a = 0;
    if (!parse_octal(s, a) || a > kAddrMask) return "Invalid argument";
    cpu_.set_breakpoint(static_cast<Word>(a), on);
  }
  return {};
}

int Console::run_script(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    err_ << path << ": cannot open script\n";
    return 2;
  }
  int status = 0;
  std::string line;
  for (int n = 1; !exited_ && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    where_ = path + ":" + std::to_string(n);
    if (!execute(line)) status = 1;
  }
  where_.clear();
  out_.flush();
  return status;
}

int Console::run_interactive(std::istream& in) {
  int status = 0;
  std::string line;
  while (!exited_) {
    out_ << "sim> " << std::flush;
    if (!std::getline(in, line)) break;
    if (!execute(line)) status = 1;
  }
  return status;
}

}  // namespace sds
