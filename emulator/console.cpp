// console.cpp — SIMH command language. See console.h; the commands and the differences
// from SIMH 3.8-1 are in docs/CONSOLE.md.
#include "emulator/console.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <iostream>
#include <iterator>
#include <sstream>

#include "emulator/disasm.h"
#include "emulator/text.h"
#include "emulator/io/charset.h"
#include "emulator/snapshot.h"
#include "emulator/input_file.h"

#ifndef SDS920_VERSION
#define SDS920_VERSION "0"
#endif

namespace sds {
namespace {

using text::lower;
using text::trim_blanks;  // a typed line: blanks and tabs only (its other characters are the user's)
using text::upper;

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> w;
  std::istringstream is(line);
  for (std::string s; is >> s;) w.push_back(s);
  return w;
}

// Splits at commas and blanks, dropping empty pieces.
std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',' || c == ' ' || c == '\t') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool parse_number(const std::string& s, std::uint64_t& v, int radix) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, radix);
  return ec == std::errc() && p == s.data() + s.size();
}
bool parse_octal(const std::string& s, std::uint64_t& v) { return parse_number(s, v, 8); }
bool parse_decimal(const std::string& s, std::uint64_t& v) { return parse_number(s, v, 10); }

std::string join(const std::vector<std::string>& w, std::size_t from) {
  std::string s;
  for (std::size_t i = from; i < w.size(); ++i) s += (i > from ? " " : "") + w[i];
  return s;
}

std::string octal_text(std::uint64_t v) {
  std::ostringstream o;
  o << std::oct << v;
  return o.str();
}

// SIMH's abbreviation rule for a keyword written "con{figuration}": the part before the
// brace must be there, and the word must be a prefix of the whole.
bool abbreviates(const std::string& word, const std::string& pattern) {
  const auto brace = pattern.find('{');
  const std::string required = pattern.substr(0, brace);
  std::string full = required;
  if (brace != std::string::npos) full += pattern.substr(brace + 1, pattern.find('}') - brace - 1);
  const std::string w = lower(word);
  return w.size() >= required.size() && w.size() <= full.size() && full.compare(0, w.size(), w) == 0;
}

// Examine/deposit switches, SIMH-style letters: bit (letter - 'A').
constexpr unsigned sw(char c) { return 1u << (c - 'A'); }

// Digits of the largest value of `bits` bits in `radix`.
int width(int bits, int radix) {
  const double max = std::ldexp(1.0, bits) - 1;
  int n = 1;
  for (double x = max; x >= radix; x /= radix) ++n;
  return n;
}

std::string in_radix(std::uint64_t v, int radix, int digits) {
  static const char kDigits[] = "0123456789ABCDEF";
  std::string s;
  do {
    s.insert(s.begin(), kDigits[v % static_cast<unsigned>(radix)]);
    v /= static_cast<unsigned>(radix);
  } while (v);
  if (static_cast<int>(s.size()) < digits) s.insert(0, static_cast<std::size_t>(digits) - s.size(), '0');
  return s;
}

Cpu* g_running = nullptr;  // for SIGINT while the bare CPU runs
extern "C" void on_sigint(int) {
  if (g_running) g_running->interrupt();
}

constexpr int kMaxDoDepth = 10;  // SIMH's limit of nested do files

}  // namespace

// What `set console log=FILE` needs: everything written to the console's streams also
// goes to the log file.
class Console::LogTee final : public std::streambuf {
 public:
  LogTee(std::streambuf* target, std::ofstream& log) : target_(target), log_(log) {}

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    if (log_.is_open()) log_.put(static_cast<char>(c));
    return target_ ? target_->sputc(static_cast<char>(c)) : c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (log_.is_open()) log_.write(s, n);
    return target_ ? target_->sputn(s, n) : n;
  }
  int sync() override {
    if (log_.is_open()) log_.flush();
    return target_ ? target_->pubsync() : 0;
  }

 private:
  std::streambuf* target_;
  std::ofstream& log_;
};

// One element of a list: a register, or an address range with an optional count.
struct Console::Item {
  std::string reg;  // register name, or "" for memory
  std::uint64_t lo = 0, hi = 0;
  std::uint32_t count = 0;
};

Console::Console(Cpu& cpu, std::ostream& out, std::ostream& err)
    : cpu_(cpu),
      out_tee_(std::make_unique<LogTee>(out.rdbuf(), log_)),
      err_tee_(std::make_unique<LogTee>(err.rdbuf(), log_)),
      out_(out_tee_.get()),
      err_(err_tee_.get()) {
  auto reg = [this](const char* n, Word Registers::*field, int digits, int bits, Word mask) {
    add_register(n, {[this, field] { return cpu_.regs().*field; },
                     [this, field, mask](Word v) {
                       cpu_.regs().*field = v & mask;
                       if (field == &Registers::p) cpu_.forget_breakpoint_stop();
                     },
                     digits, bits});
  };
  reg("P", &Registers::p, 5, 14, kAddrMask);
  reg("A", &Registers::a, 8, 24, kWordMask);
  reg("B", &Registers::b, 8, 24, kWordMask);
  reg("X", &Registers::x, 8, 24, kWordMask);
  add_register("OV", {[this] { return Word{cpu_.regs().ov}; }, [this](Word v) { cpu_.regs().ov = v & 1; }, 1, 1});
  for (int n = 1; n <= 4; ++n)
    add_register("BPT" + std::to_string(n), {[this, n] { return Word{cpu_.breakpoint_switch(n)}; },
                                             [this, n](Word v) { cpu_.set_breakpoint_switch(n, v & 1); }, 1, 1});

  // SIMH 3.8-1's commands in its order: a prefix selects the first that it begins
  // (`b` boot, `br` break, `d`/`de` deposit, `det` detach). Commands without a handler
  // are the Machine's (attach, detach, boot) and the toolchain's (load).
  auto me = [this](std::string (Console::*f)(const Words&)) { return [this, f](const Words& w) { return (this->*f)(w); }; };
  define("reset", [this](const Words&) { reset_machine(); return std::string(); }, "r{eset}",
         "power-on reset: registers cleared, W buffer and devices idle");
  define("examine", me(&Console::cmd_examine), "e{xamine} {-odhmca} <list>",
         "show memory words or registers (list: a,b  a-b  a:b  a/n  state)");
  define("deposit", me(&Console::cmd_deposit), "d{eposit} {-odhmca} <list> <value>",
         "store a value (octal; -d decimal, -h hex, -c characters, -a one ASCII character, or an instruction)");
  define("run", [this](const Words& w) { return cmd_go(w, true); }, "ru{n} {<addr>}", "reset, then start at addr (or P)");
  define("go", [this](const Words& w) { return cmd_go(w, false); }, "go {<addr>}", "start at addr (or P)");
  define("step", me(&Console::cmd_step), "s{tep} {<n>}", "execute n instructions (1 if not given)");
  define("continue",
         [this](const Words&) {
           run_machine();
           return std::string();
         },
         "c{ont}", "go on from P");
  define("boot", {}, "", "");
  define("break", [this](const Words& w) { return cmd_break(w, true); }, "br{eak} <list>{[n]}{;<commands>}",
         "set breakpoints: stop before executing an address (at the nth arrival with [n]), then run the commands");
  define("nobreak", [this](const Words& w) { return cmd_break(w, false); }, "nobr{eak} <list>|all",
         "clear breakpoints (without a list: the one at P)");
  define("attach", {}, "", "");
  define("detach", {}, "", "");
  define("save", me(&Console::cmd_save), "sa{ve} <file>",
         "write the CPU, core memory and clock to a file (docs/CONSOLE.md: the devices are not saved)");
  define("restore", me(&Console::cmd_restore), "rest{ore}|ge{t} <file>", "read back what save wrote; the devices are reset");
  define("get", me(&Console::cmd_restore), "", "");
  commands_.back().alias = true;
  define("load", {}, "", "");
  const Handler leave = [this](const Words&) {
    exited_ = true;
    out_ << "Goodbye\n";
    return std::string();
  };
  define("exit", leave, "exi{t}|q{uit}|by{e}", "leave the console");
  define("quit", leave, "", "");
  define("bye", leave, "", "");
  commands_.end()[-1].alias = commands_.end()[-2].alias = true;
  define("set", me(&Console::cmd_set), "set cpu 4k|8k|12k|16k|920|930|history=n|unassigned=stop|nop|indlim=n|cycle=us",
         "configure the CPU");
  define("show", me(&Console::cmd_show), "sh{ow} cpu {history{=n}}|br{eak} {<list>}|ti{me}|clock",
         "the CPU, breakpoints, instructions executed, the emulated clock");
  define("do", me(&Console::cmd_do), "do {-v} <file> {<arg>...}",
         "run the commands of a file; %1..%9 are the args, %0 the file (-v: show each line)");
  define("echo",
         [this](const Words&) {
           out_ << echo_text_ << '\n';
           return std::string();
         },
         "echo <text>", "print the text");
  define("help", me(&Console::cmd_help), "h{elp} {<command>}", "this list, or the lines of one command");
  add_help("set console log=<file>|nolog", "copy everything the console prints to a file (appended), or stop");
  add_help("set break|nobreak <list>", "as break, nobreak");
  add_help("sh{ow} con{figuration}|dev{ices}|ve{rsion}|cons{ole}", "the devices with their state, their names, "
           "the simulator's version, the console's settings");
  add_help("! {<command>}", "run a command of the host's shell (a shell without one)");
}

Console::~Console() {
  out_.flush();
  err_.flush();
}

void Console::define(const std::string& name, Handler h, const std::string& syntax, const std::string& help) {
  commands_.push_back({name, std::move(h), syntax, help});
}

void Console::add_command(const std::string& verb, Handler h) {
  const std::string v = lower(verb);
  for (Command& c : commands_)
    if (c.name == v) {
      c.handler = std::move(h);
      return;
    }
  commands_.push_back({v, std::move(h), "", ""});
}

void Console::add_help(const std::string& syntax, const std::string& text) {
  // The command's name: the syntax's first word without its braces.
  std::string name;
  for (char c : syntax) {
    if (c == ' ' || c == '|') break;
    if (c != '{' && c != '}') name += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  for (Command& c : commands_)
    if (c.name == name && c.syntax.empty()) {
      c.syntax = syntax, c.help = text;
      return;
    }
  // One more line of a command that has one: after its last line.
  auto last = commands_.end();
  for (auto it = commands_.begin(); it != commands_.end(); ++it)
    if (it->name == name || it->name == name + " ") last = it;
  if (last != commands_.end()) commands_.insert(std::next(last), Command{name + " ", {}, syntax, text});
  else commands_.push_back({name, {}, syntax, text});
}

void Console::add_register(const std::string& name, Register r) {
  const std::string n = upper(name);
  if (!registers_.count(n)) register_order_.push_back(n);
  if (!r.bits) r.bits = 3 * r.digits;
  registers_[n] = std::move(r);
}

void Console::add_device(const std::string& name, std::function<std::string()> describe) {
  devices_.push_back({name, std::move(describe)});
}

void Console::reset_machine() {
  cpu_.reset();
  cpu_.forget_breakpoint_stop();
  for (auto& f : reset_hooks_) f();
}

bool Console::execute(const std::string& raw) {
  std::string line = raw;
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.pop_back();
  const auto start = line.find_first_not_of(" \t");
  if (start == std::string::npos || line[start] == ';' || line[start] == '#') return true;  // comment
  std::string error;
  std::vector<std::string> words;
  if (line[start] == '!') {
    words = {line.substr(start)};
    error = cmd_shell(std::string(trim_blanks(line.substr(start + 1))));
  } else {
    words = split_words(line);
    if (words.empty()) return true;  // only white space (form feeds, vertical tabs): a blank line
    const auto end_of_verb = line.find_first_of(" \t", start);
    args_ = end_of_verb == std::string::npos ? std::string() : std::string(trim_blanks(line.substr(end_of_verb)));
    // echo prints the rest of the line as SIMH does: leading blanks dropped, trailing kept.
    echo_text_.clear();
    if (end_of_verb != std::string::npos)
      if (const auto a = line.find_first_not_of(" \t", end_of_verb); a != std::string::npos) echo_text_ = line.substr(a);
    try {
      error = dispatch(words);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (!error.empty()) {
    ++failures_;
    out_.flush();
    err_ << (where_.empty() ? "" : where_ + ": ") << error << ": " << join(words, 0) << '\n';
    err_.flush();
  }
  // The commands of a breakpoint just hit run as the next lines (SIMH): in order, once
  // the command that ran the machine is done; those of a breakpoint hit by an action
  // come after them.
  if (!in_actions_) {
    in_actions_ = true;
    while (!pending_actions_.empty() && !exited_) {
      const std::string a = pending_actions_.front();
      pending_actions_.erase(pending_actions_.begin());
      execute(a);
    }
    in_actions_ = false;
  }
  return error.empty();
}

std::string Console::dispatch(const Words& w) {
  const std::string verb = lower(w[0]);
  for (const Command& c : commands_)
    if (c.handler && c.name.compare(0, verb.size(), verb) == 0) return c.handler(w);
  return "Unknown command";
}

// ----------------------------------------------------------------- examine and deposit

// A list of registers and address ranges: NAME, NAME-NAME, state, a, a-b, a:b, a/n, each
// with [n] when `counts` (breakpoints). Addresses are octal, n of a/n too (as SIMH).
std::string Console::parse_items(const std::string& list, bool registers, std::vector<Item>& items) const {
  for (std::string e : split_list(list)) {
    Item it;
    if (const auto br = e.find('['); br != std::string::npos) {
      std::uint64_t n = 0;
      if (registers || e.back() != ']' || !parse_decimal(e.substr(br + 1, e.size() - br - 2), n) || n > UINT32_MAX)
        return "Invalid argument";
      it.count = static_cast<std::uint32_t>(n);
      e.erase(br);
    }
    const std::string name = upper(e);
    if (registers) {
      if (name == "STATE") {
        for (const std::string& r : register_order_) items.push_back({r, 0, 0, 0});
        continue;
      }
      if (registers_.count(name)) {
        items.push_back({name, 0, 0, 0});
        continue;
      }
      if (const auto dash = name.find('-'); dash != std::string::npos) {
        auto a = std::find(register_order_.begin(), register_order_.end(), name.substr(0, dash));
        auto b = std::find(register_order_.begin(), register_order_.end(), name.substr(dash + 1));
        if (a != register_order_.end() && b != register_order_.end()) {
          if (b < a) return "Invalid argument";
          for (; a <= b; ++a) items.push_back({*a, 0, 0, 0});
          continue;
        }
      }
    }
    const auto sep = name.find_first_of("-:/");
    if (!parse_octal(name.substr(0, sep), it.lo)) return "Invalid argument";
    it.hi = it.lo;
    if (sep != std::string::npos) {
      std::uint64_t v = 0;
      if (!parse_octal(name.substr(sep + 1), v)) return "Invalid argument";
      if (name[sep] == '/') {
        if (v == 0) return "Invalid argument";
        it.hi = it.lo + v - 1;
      } else {
        if (v < it.lo) return "Invalid argument";
        it.hi = v;
      }
    }
    items.push_back(it);
  }
  if (items.empty()) return "Too few arguments";
  return {};
}

std::string Console::format_value(Word v, unsigned s, bool is_register, int bits) const {
  if (!is_register) {
    if ((s & sw('A')) && v <= 0377) {  // one ASCII character (SIMH: the low 7 bits)
      const unsigned c = v & 0177;
      if (c < 040) return "<" + in_radix(c, 8, 3) + ">";
      return std::string(1, static_cast<char>(c));
    }
    if (s & sw('C')) {  // four characters of the 920's internal code
      std::string t;
      for (int k = 18; k >= 0; k -= 6) t += io::sds_to_ascii((v >> k) & 077);
      return t;
    }
    if (s & sw('M')) return disassemble(v, cpu_.config().model);
  }
  const int radix = (s & sw('O')) ? 8 : (s & sw('D')) ? 10 : (s & sw('H')) ? 16 : 8;
  return in_radix(v, radix, width(bits, radix));
}

std::string Console::parse_value(const std::string& text, unsigned s, bool is_register, int bits, Word& v) const {
  if (text.empty()) return "Too few arguments";
  const bool ascii = (s & sw('A')) || text[0] == '\'';
  const bool chars = (s & sw('C')) || text[0] == '"';
  if (ascii || chars) {
    if (is_register) return "Invalid argument";
    const std::string t = (s & (sw('A') | sw('C'))) ? text : text.substr(1);
    if (t.empty()) return "Invalid argument";
    if (ascii) {  // one character with the 0200 bit, as SIMH's SDS console
      v = (static_cast<unsigned char>(t[0]) & 0177) | 0200;
      return {};
    }
    v = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      unsigned code = 0;
      if (k < t.size()) {
        // '?' and '!' are how SIMH prints 072 and 052 (TAB and CR on the typewriter);
        // its console takes them back as those codes.
        auto c = t[k] == '?' ? 072u : t[k] == '!' ? 052u : io::ascii_to_sds(t[k]);
        if (!c || t[k] == '\r' || t[k] == '\t') return "Invalid argument";
        code = *c;
      }
      v = (v << 6) | code;
    }
    return {};
  }
  const int radix = (s & sw('O')) ? 8 : (s & sw('D')) ? 10 : (s & sw('H')) ? 16 : 8;
  std::uint64_t n = 0;
  if (parse_number(text, n, radix)) {
    if (n > kWordMask) return "Invalid argument";
    v = static_cast<Word>(n);
  } else if (std::isalpha(static_cast<unsigned char>(text[0]))) {  // an instruction
    ParsedInstruction pi = assemble_instruction(text, cpu_.config().model);
    if (!pi.word) return "Invalid argument (" + pi.error + ")";
    v = *pi.word;
  } else {
    return "Invalid argument";
  }
  if (bits < 24 && v >> bits) return "Invalid argument";
  return {};
}

namespace {
// Leading switches of a command's arguments ("-d -m ..."): letters as sw() bits.
unsigned take_switches(std::string& text) {
  unsigned s = 0;
  for (;;) {
    text = std::string(trim_blanks(text));
    if (text.size() < 2 || text[0] != '-' || !std::isalpha(static_cast<unsigned char>(text[1]))) return s;
    std::size_t i = 1;
    for (; i < text.size() && std::isalpha(static_cast<unsigned char>(text[i])); ++i)
      s |= 1u << (std::toupper(static_cast<unsigned char>(text[i])) - 'A');
    if (i < text.size() && text[i] != ' ' && text[i] != '\t') return s;
    text.erase(0, i);
  }
}
}  // namespace

std::string Console::cmd_examine(const Words&) {
  std::string text = args_;
  const unsigned s = take_switches(text);
  if (text.empty()) return "Too few arguments";
  std::vector<Item> items;
  if (std::string e = parse_items(text, true, items); !e.empty()) return e;
  for (const Item& it : items) {
    if (!it.reg.empty()) {
      const Register& r = registers_.at(it.reg);
      out_ << it.reg << ":\t" << format_value(r.get(), s, true, r.bits) << '\n';
      continue;
    }
    for (std::uint64_t a = it.lo; a <= it.hi; ++a) {
      if (a >= cpu_.memory().size()) return "Address space exceeded";
      out_ << octal_text(a) << ":\t" << format_value(cpu_.memory().read(static_cast<Word>(a)), s, false, 24) << '\n';
    }
  }
  return {};
}

std::string Console::cmd_deposit(const Words&) {
  std::string text = args_;
  const unsigned s = take_switches(text);
  const auto blank = text.find_first_of(" \t");
  if (text.empty() || blank == std::string::npos) return "Too few arguments";
  const std::string list = text.substr(0, blank);
  // The value: the rest of the line, its blanks kept for -c ("d -c 100 A B").
  std::string value = text.substr(text.find_first_not_of(" \t", blank));
  if (!(s & (sw('C') | sw('A'))) && value[0] != '"' && value[0] != '\'') value = std::string(trim_blanks(value));
  std::vector<Item> items;
  if (std::string e = parse_items(list, true, items); !e.empty()) return e;
  for (const Item& it : items) {
    Word v = 0;
    if (!it.reg.empty()) {
      Register& r = registers_.at(it.reg);
      if (std::string e = parse_value(value, s, true, r.bits, v); !e.empty()) return e;
      r.set(v);
      continue;
    }
    if (std::string e = parse_value(value, s, false, 24, v); !e.empty()) return e;
    for (std::uint64_t a = it.lo; a <= it.hi; ++a) {
      if (a >= cpu_.memory().size()) return "Address space exceeded";
      cpu_.memory().write(static_cast<Word>(a), v);
    }
  }
  return {};
}

// ------------------------------------------------------------------------- set, show

std::string Console::cmd_set(const Words& w) {
  if (w.size() < 2) return "Too few arguments";
  const std::string dev = upper(w[1]);
  if (dev == "CONSOLE") return cmd_console(w);
  if (dev == "BREAK" || dev == "NOBREAK") {
    args_ = std::string(trim_blanks(args_.substr(w[1].size())));
    return cmd_break(w, dev == "BREAK");
  }
  if (dev != "CPU") {
    if (auto it = set_.find(dev); it != set_.end()) return it->second(w);
    return "Non-existent device";
  }
  if (w.size() < 3) return "Too few arguments";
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
      return "Non-existent parameter";
    }
  }
  return {};
}

// set console log=FILE | nolog: SIMH appends to the log and says so on the console.
std::string Console::cmd_console(const Words& w) {
  if (w.size() < 3) return "Too few arguments";
  for (std::size_t i = 2; i < w.size(); ++i) {
    const std::string opt = w[i];
    const std::string key = upper(opt.substr(0, opt.find('=')));
    if (key == "NOLOG") {
      if (log_.is_open()) {
        out_ << "Log file closed\n";
        out_.flush();
        log_.close();
      }
    } else if (key == "LOG") {
      const auto eq = opt.find('=');
      if (eq == std::string::npos || eq + 1 == opt.size()) return "Too few arguments";
      if (log_.is_open()) {
        out_ << "Log file closed\n";
        out_.flush();
        log_.close();
      }
      log_.open(opt.substr(eq + 1), std::ios::binary | std::ios::app);
      if (!log_) {
        log_.close();
        return opt.substr(eq + 1) + ": cannot open the log file";
      }
      out_ << "Logging to file \"" << opt.substr(eq + 1) << "\"\n";
    } else {
      return "Non-existent parameter";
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

std::string Console::cmd_show(const Words& w) {
  if (w.size() < 2) return "Too few arguments";
  const std::string what = upper(w[1]);
  const std::string cpu_line = [&] {
    const CpuConfig& c = cpu_.config();
    std::ostringstream o;
    o << "CPU, " << cpu_.memory().size() / 1024 << "KW, " << (c.model == k920 ? "920" : "930") << ", cycle "
      << c.cycle_us << " us, history " << cpu_.history_size();
    return o.str();
  }();
  if (abbreviates(w[1], "br{eak}")) return cmd_show_break(w);
  if (abbreviates(w[1], "ti{me}")) {
    out_ << "Time:\t" << cpu_.instructions() << '\n';
    return {};
  }
  if (what == "CLOCK") {  // ours: the emulated clock in cycles and seconds
    out_ << "Cycles:\t" << cpu_.cycles() << "\nSeconds:\t" << cpu_.seconds() << "\nInstructions:\t"
         << cpu_.instructions() << '\n';
    return {};
  }
  if (abbreviates(w[1], "con{figuration}") || abbreviates(w[1], "dev{ices}")) {
    const bool config = abbreviates(w[1], "con{figuration}");
    out_ << "SDS 920 simulator configuration\n\n" << (config ? cpu_line : "CPU") << '\n';
    for (const auto& [name, describe] : devices_) out_ << name << (config ? ", " + describe() : "") << '\n';
    return {};
  }
  if (abbreviates(w[1], "ve{rsion}")) {
    out_ << "SDS 920 simulator (sds920) V" << SDS920_VERSION << '\n';
    return {};
  }
  if (abbreviates(w[1], "cons{ole}")) {
    out_ << "WRU = " << octal_text(static_cast<unsigned>(kStopKey)) << '\n'
         << (log_.is_open() ? "Logging enabled" : "Logging disabled") << '\n';
    return {};
  }
  if (what == "CPU") {
    if (w.size() == 2) {
      out_ << cpu_line << '\n';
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

// ---------------------------------------------------------------------- breakpoints

// br [-e] LIST[;COMMANDS] and nobr LIST|all; without a list, the address in P.
std::string Console::cmd_break(const Words&, bool on) {
  std::string text = args_;
  const unsigned s = take_switches(text);
  if (on && (s & ~sw('E'))) return "Command not allowed";  // the CPU has execution breakpoints only
  std::string actions;
  if (const auto semi = text.find(';'); on && semi != std::string::npos) {
    actions = std::string(trim_blanks(text.substr(semi + 1)));
    text = std::string(trim_blanks(text.substr(0, semi)));
  }
  std::vector<Item> items;
  if (text.empty()) {
    items.push_back({"", cpu_.regs().p, cpu_.regs().p, 0});
  } else if (!on && lower(text) == "all") {
    cpu_.clear_breakpoints();
    break_counts_.clear();
    break_actions_.clear();
    return {};
  } else {
    // Items are set one by one: a bad one leaves those before it set (SIMH).
    for (const std::string& e : split_list(text)) {
      std::vector<Item> one;
      if (std::string err = parse_items(e, false, one); !err.empty()) return err;
      if (one[0].hi > kAddrMask) return "Address space exceeded";
      for (std::uint64_t a = one[0].lo; a <= one[0].hi; ++a) {
        const Word addr = static_cast<Word>(a);
        set_break(addr, on, one[0].count);
        if (!on) break_actions_.erase(addr);
        else if (!actions.empty()) break_actions_[addr] = actions;
      }
    }
    return {};
  }
  for (const Item& it : items) {
    const Word addr = static_cast<Word>(it.lo);
    set_break(addr, on, it.count);
    if (!on) break_actions_.erase(addr);
    else if (!actions.empty()) break_actions_[addr] = actions;
  }
  return {};
}

// A breakpoint with a count n > 1 lets n-1 arrivals pass and stops at the nth, and at
// every one after it (SIMH `br addr[n]`); run_machine() counts the arrivals down.
void Console::set_break(Word addr, bool on, std::uint32_t count) {
  cpu_.set_breakpoint(addr, on);
  if (on && count > 1) break_counts_[addr] = count;
  else break_counts_.erase(addr);
}

// show break [LIST]: "ADDR:\tE [n]; commands" as SIMH.
std::string Console::cmd_show_break(const Words& w) {
  std::vector<Word> addrs = cpu_.breakpoints();
  if (w.size() > 2) {
    std::vector<Item> items;
    if (std::string e = parse_items(join(w, 2), false, items); !e.empty()) return e;
    std::erase_if(addrs, [&](Word a) {
      return std::none_of(items.begin(), items.end(), [a](const Item& i) { return a >= i.lo && a <= i.hi; });
    });
  }
  for (Word a : addrs) {
    out_ << octal_text(a) << ":\tE";
    if (auto n = break_counts_.find(a); n != break_counts_.end()) out_ << " [" << n->second << ']';
    if (auto it = break_actions_.find(a); it != break_actions_.end()) out_ << "; " << it->second;
    out_ << '\n';
  }
  return {};
}

// ------------------------------------------------------------------------------ run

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

Stop Console::run_once(std::uint64_t max_instructions, Cycle cycle_limit) {
  if (runner_) return runner_(max_instructions, cycle_limit);
  g_running = &cpu_;
  auto old = std::signal(SIGINT, on_sigint);
  Stop s = cpu_.run(max_instructions, cycle_limit);
  std::signal(SIGINT, old);
  g_running = nullptr;
  return s;
}

// Keys typed while the machine ran go to the 920 (the bell for a key it has none for);
// ^E or ^C stops it. Returns true for a stop key; `typed` tells if a key went in.
bool Console::deliver_keys(const std::string& keys, bool& typed) {
  for (char c : keys) {
    if (c == kStopKey || c == '\003') return true;
    if (!key_sink_) continue;
    if (key_sink_(c)) typed = true;
    else out_ << '\a';
  }
  return false;
}

// With a keyboard the machine runs in slices of emulated time (each about 10 ms of host
// time; a slice ending is no stop for the devices: Machine::run's look) and the console
// looks at the keyboard between them. When the program waits for a key the console
// waits for the user, as on SIMH's console.
Stop Console::run_sliced(std::uint64_t max_instructions) {
  if (!keyboard_ || keyboard_ended_) return run_once(max_instructions, 0);
  struct Running {
    Keyboard* k;
    explicit Running(Keyboard* kb) : k(kb) { k->running(true); }
    ~Running() { k->running(false); }
  } running(keyboard_);
  const std::uint64_t i0 = cpu_.instructions();
  Cycle slice = 1000;
  for (;;) {
    const std::uint64_t done = cpu_.instructions() - i0;
    const std::uint64_t left = max_instructions == UINT64_MAX ? UINT64_MAX : max_instructions - std::min(done, max_instructions);
    if (keyboard_ended_) return run_once(left, 0);
    const auto t0 = std::chrono::steady_clock::now();
    Stop s = run_once(left, cpu_.cycles() + slice);
    const double host = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (host < 0.005 && slice < (Cycle{1} << 40)) slice *= 2;
    else if (host > 0.02 && slice > 1000) slice /= 2;
    out_.flush();
    const bool waits = key_wait_ && key_wait_(s);
    std::string keys;
    keyboard_ended_ = !keyboard_->keys(keys, 0);
    bool typed = false;
    if (deliver_keys(keys, typed)) {
      if (s.reason != StopReason::CycleLimit) return s;
      run_once(0, 0);  // a run of no instructions: the devices see a stop
      return {StopReason::Interrupted, cpu_.regs().p, {}};
    }
    if (s.reason == StopReason::CycleLimit) continue;
    if (!waits) return s;
    while (!typed && !keyboard_ended_) {
      keys.clear();
      keyboard_ended_ = !keyboard_->keys(keys, 100);
      if (deliver_keys(keys, typed)) return {StopReason::Interrupted, cpu_.regs().p, {}};
    }
    if (!typed) return s;  // end of input: the program's wait stands
  }
}

Stop Console::run_machine(std::uint64_t max_instructions) {
  for (auto& f : run_hooks_) f();
  const std::uint64_t i0 = cpu_.instructions();
  Stop s;
  for (;;) {
    const std::uint64_t done = cpu_.instructions() - i0;
    s = run_sliced(max_instructions == UINT64_MAX ? UINT64_MAX : max_instructions - std::min(done, max_instructions));
    // An arrival at a breakpoint with arrivals left to pass: counted, and the run goes on
    // (the CPU executes the breakpoint it stopped at).
    if (s.reason != StopReason::Breakpoint) break;
    auto n = break_counts_.find(s.p);
    if (n == break_counts_.end()) break;
    if (--n->second == 0) {
      break_counts_.erase(n);
      break;
    }
  }
  bool print = true;
  for (auto& f : stop_hooks_) print = f(s) && print;
  if (print) out_ << '\n' << stop_message(s) << '\n';
  out_.flush();
  if (s.reason == StopReason::Breakpoint)
    if (auto it = break_actions_.find(s.p); it != break_actions_.end()) {
      std::string rest = it->second;
      for (std::size_t semi; (semi = rest.find(';')) != std::string::npos; rest.erase(0, semi + 1))
        pending_actions_.push_back(rest.substr(0, semi));
      pending_actions_.push_back(rest);
    }
  return s;
}

std::string Console::cmd_go(const Words& w, bool reset_first) {
  if (w.size() > 2) return "Too many arguments";
  std::uint64_t addr = 0;
  if (w.size() == 2 && (!parse_octal(w[1], addr) || addr > kAddrMask)) return "Invalid argument";
  if (reset_first) reset_machine();
  if (w.size() == 2) {
    cpu_.regs().p = static_cast<Word>(addr);
    cpu_.forget_breakpoint_stop();
  }
  run_machine();
  return {};
}

std::string Console::cmd_step(const Words& w) {
  if (w.size() > 2) return "Too many arguments";
  std::uint64_t n = 1;
  if (w.size() == 2 && (!parse_decimal(w[1], n) || n == 0)) return "Invalid argument";
  run_machine(n);
  return {};
}

// ------------------------------------------------------------- files: do, save, restore

int Console::run_file(const std::string& path, const Words& args, bool verbose) {
  std::ifstream in(path);
  if (!in) return 2;
  ++do_depth_;
  const std::string where = where_;
  const unsigned failures = failures_;
  std::string line;
  for (int n = 1; !exited_; ++n) {
    const LineRead got = read_line_limited(in, line);
    if (got == LineRead::End) break;
    if (got == LineRead::TooLong) {
      err_ << path << ":" << n << ": line longer than " << kMaxLineBytes << " characters (the limit kMaxLineBytes, "
           << "docs/LIMITS.md); the rest of " << path << " is not run\n";
      ++failures_;
      where_ = where;
      --do_depth_;
      return 3;
    }
    // %0 the file, %1..%9 its arguments (missing ones empty), as SIMH's do.
    std::string l;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '%' && i + 1 < line.size() && std::isdigit(static_cast<unsigned char>(line[i + 1]))) {
        const std::size_t k = static_cast<std::size_t>(line[++i] - '0');
        l += k == 0 ? path : k <= args.size() ? args[k - 1] : std::string();
      } else {
        l += line[i];
      }
    }
    if (verbose) out_ << "do> " << l << '\n';
    where_ = path + ":" + std::to_string(n);
    execute(l);
  }
  where_ = where;
  --do_depth_;
  out_.flush();
  return failures_ == failures ? 0 : 1;
}

std::string Console::cmd_do(const Words&) {
  std::string text = args_;
  const unsigned s = take_switches(text);
  Words w = split_words(text);
  if (w.empty()) return "Too few arguments";
  if (do_depth_ >= kMaxDoDepth) return "Nested DO command limit exceeded";
  const int r = run_file(w[0], Words(w.begin() + 1, w.end()), (s & sw('V')) != 0);
  if (r == 2) return "File open error";
  if (r == 3) return "Line too long";
  return {};
}

int Console::run_script(const std::string& path, const std::vector<std::string>& args) {
  int r = run_file(path, args, false);
  if (r == 2) err_ << path << ": cannot open script\n";
  if (r == 3) r = 2;  // (said why)
  err_.flush();
  return r;
}

int Console::run_interactive(std::istream& in) {
  const unsigned failures = failures_;
  std::string line;
  while (!exited_) {
    out_ << "sim> " << std::flush;
    const LineRead got = read_line_limited(in, line);
    if (got == LineRead::End) break;
    if (got == LineRead::TooLong) {
      err_ << "a line longer than " << kMaxLineBytes << " characters (the limit kMaxLineBytes, docs/LIMITS.md): "
           << "the console stops reading\n";
      ++failures_;
      break;
    }
    if (log_.is_open()) log_ << line << '\n';  // the log shows what was typed, as SIMH's
    execute(line);
  }
  return failures_ == failures ? 0 : 1;
}

std::string Console::cmd_save(const Words& w) {
  if (w.size() != 2) return w.size() < 2 ? "Too few arguments" : "Too many arguments";
  std::ofstream o(w[1], std::ios::binary | std::ios::trunc);
  o << save_state(cpu_);
  if (!o) return w[1] + ": cannot write";
  return {};
}

std::string Console::cmd_restore(const Words& w) {
  if (w.size() != 2) return w.size() < 2 ? "Too few arguments" : "Too many arguments";
  std::ifstream in(w[1], std::ios::binary);
  if (!in) return "File open error";
  std::string text, error;
  if (!read_limited(in, w[1], kMaxSourceBytes, "saved state", text, error)) return error;
  if (std::string e = restore_state(text, w[1], cpu_); !e.empty()) return e;
  cpu_.forget_breakpoint_stop();
  for (auto& f : reset_hooks_) f();  // the devices are not saved: W disconnected, all idle
  return {};
}

// ------------------------------------------------------------------------ help, shell

std::string Console::cmd_help(const Words& w) {
  auto line = [this](const Command& c) {
    std::string s = c.syntax.empty() ? c.name : c.syntax;
    if (!c.help.empty()) s += std::string(s.size() < 30 ? 30 - s.size() : 1, ' ') + c.help;
    out_ << s << '\n';
  };
  if (w.size() < 2) {
    for (const Command& c : commands_)
      if (!c.syntax.empty() || (c.handler && !c.alias)) line(c);
    return {};
  }
  if (w.size() > 2) return "Too many arguments";
  const std::string verb = lower(w[1]);
  const Command* found = nullptr;
  for (const Command& c : commands_)
    if ((c.handler || !c.syntax.empty()) && c.name.compare(0, verb.size(), verb) == 0) {
      found = &c;
      break;
    }
  if (!found) return "Invalid argument";
  // The command's lines (a name with a blank after it is a further line of the same).
  std::string name = found->name;
  for (const Command& c : commands_) {
    const std::string n = c.name.substr(0, c.name.find(' '));
    if (n == name && (!c.syntax.empty() || (c.handler && !c.alias))) line(c);
  }
  return {};
}

std::string Console::cmd_shell(const std::string& command) {
  if (!shell_) return "Command not allowed (no host shell here)";
  out_.flush();
  err_.flush();
  shell_(command);
  return {};
}

}  // namespace sds
