// snapshot.cpp — see snapshot.h.
#include "emulator/snapshot.h"

#include <charconv>
#include <iomanip>
#include <map>
#include <sstream>
#include <vector>

namespace sds {
namespace {

// Every CpuConfig field by name: the one list that save and restore share.
struct Field {
  const char* name;
  std::string (*get)(const CpuConfig&);
  bool (*set)(CpuConfig&, const std::string&);
};

template <typename T>
bool number(const std::string& s, T& v) {
  if constexpr (std::is_floating_point_v<T>) {
    try {
      std::size_t n = 0;
      v = static_cast<T>(std::stod(s, &n));
      return n == s.size();
    } catch (...) {
      return false;
    }
  } else {
    long long x = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (ec != std::errc() || p != s.data() + s.size() || x < 0) return false;
    v = static_cast<T>(x);
    return static_cast<long long>(v) == x;
  }
}

std::string text(double d) {
  std::ostringstream o;
  o << std::setprecision(17) << d;
  return o.str();
}

#define SDS_FIELD(f)                                                                       \
  Field {                                                                                  \
    #f, [](const CpuConfig& c) { return text(static_cast<double>(c.f)); },                 \
        [](CpuConfig& c, const std::string& s) { return number(s, c.f); }                  \
  }
const Field kFields[] = {
    {"model", [](const CpuConfig& c) { return std::string(c.model == k930 ? "930" : "920"); },
     [](CpuConfig& c, const std::string& s) {
       if (s != "920" && s != "930") return false;
       c.model = s == "930" ? k930 : k920;
       return true;
     }},
    SDS_FIELD(cycle_us), SDS_FIELD(carry_into_x0), SDS_FIELD(em_bits_in_marks), SDS_FIELD(unassigned_stops),
    SDS_FIELD(indirect_limit), SDS_FIELD(mul_cycles), SDS_FIELD(div_cycles), SDS_FIELD(shift_cycles),
    SDS_FIELD(shift_cycles_per_position), SDS_FIELD(brx_no_branch_extra), SDS_FIELD(pop_cycles),
};
#undef SDS_FIELD

bool octal_number(const std::string& s, std::uint64_t& v) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 8);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

std::string save_state(const Cpu& cpu) {
  std::ostringstream o;
  o << "SDS920-STATE 1\nCONFIG";
  for (const Field& f : kFields) o << ' ' << f.name << '=' << f.get(cpu.config());
  const Registers& r = cpu.regs();
  o << "\nMEMORY " << cpu.memory().size() << "\nREGISTERS " << octal(r.a) << ' ' << octal(r.b) << ' ' << octal(r.x)
    << ' ' << octal(r.p, 5) << ' ' << (r.ov ? 1 : 0) << "\nSWITCHES";
  for (int n = 1; n <= 4; ++n) o << ' ' << (cpu.breakpoint_switch(n) ? 1 : 0);
  o << "\nCLOCK " << cpu.cycles() << ' ' << cpu.instructions() << ' ' << cpu.waited_cycles() << '\n';
  const CoreMemory& m = cpu.memory();
  for (Word a = 0; a < m.size();) {
    if (!m.read(a)) {
      ++a;
      continue;
    }
    Word e = a;
    while (e < m.size() && m.read(e)) ++e;
    o << "BLOCK " << octal(a, 5) << ' ' << (e - a) << '\n';
    for (Word i = a; i < e; ++i) o << octal(m.read(i)) << ((i - a) % 8 == 7 || i + 1 == e ? '\n' : ' ');
    a = e;
  }
  o << "END\n";
  return o.str();
}

std::string restore_state(std::string_view text_in, const std::string& name, Cpu& cpu) {
  std::istringstream in{std::string(text_in)};
  std::string line;
  int no = 0;
  auto bad = [&](const std::string& m) { return name + ":" + std::to_string(no) + ": " + m; };
  CpuConfig cfg = cpu.config();
  std::size_t memory = 0;
  Registers regs;
  bool switches[4] = {};
  Cycle cycles = 0, waited = 0;
  std::uint64_t instructions = 0;
  std::vector<std::pair<Word, Word>> words;
  bool header = false, end = false, have_regs = false, have_clock = false;
  Word addr = 0;
  std::uint64_t pending = 0;
  while (std::getline(in, line)) {
    ++no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::vector<std::string> f;
    for (std::string w; ls >> w;) f.push_back(w);
    if (f.empty()) continue;
    if (!header) {
      if (f.size() != 2 || f[0] != "SDS920-STATE" || f[1] != "1") return bad("not a saved machine (no SDS920-STATE 1 header)");
      header = true;
      continue;
    }
    if (end) return bad("text after END");
    if (pending) {
      for (const std::string& w : f) {
        std::uint64_t v = 0;
        if (!pending) return bad("more words than the BLOCK count");
        if (!octal_number(w, v) || v > kWordMask) return bad("bad octal word '" + w + "'");
        words.push_back({addr++, static_cast<Word>(v)});
        --pending;
      }
      continue;
    }
    if (f[0] == "CONFIG") {
      for (std::size_t i = 1; i < f.size(); ++i) {
        const auto eq = f[i].find('=');
        const std::string key = f[i].substr(0, eq);
        const Field* field = nullptr;
        for (const Field& k : kFields)
          if (key == k.name) field = &k;
        if (!field || eq == std::string::npos) return bad("unknown CONFIG field '" + key + "'");
        if (!field->set(cfg, f[i].substr(eq + 1))) return bad("bad value for " + key);
      }
    } else if (f[0] == "MEMORY") {
      if (f.size() != 2 || !number(f[1], memory) || (memory != 4096 && memory != 8192 && memory != 12288 && memory != 16384))
        return bad("MEMORY must be 4096, 8192, 12288 or 16384");
    } else if (f[0] == "REGISTERS") {
      std::uint64_t v[5] = {};
      if (f.size() != 6) return bad("REGISTERS needs A B X P OV");
      for (int i = 0; i < 5; ++i)
        if (!octal_number(f[static_cast<std::size_t>(i) + 1], v[i]) || v[i] > kWordMask) return bad("bad register value");
      if (v[3] > kAddrMask || v[4] > 1) return bad("bad register value");
      regs = {static_cast<Word>(v[0]), static_cast<Word>(v[1]), static_cast<Word>(v[2]), static_cast<Word>(v[3]), v[4] != 0};
      have_regs = true;
    } else if (f[0] == "SWITCHES") {
      if (f.size() != 5) return bad("SWITCHES needs four 0/1 values");
      for (int i = 0; i < 4; ++i) {
        const std::string& s = f[static_cast<std::size_t>(i) + 1];
        if (s != "0" && s != "1") return bad("SWITCHES needs four 0/1 values");
        switches[i] = s == "1";
      }
    } else if (f[0] == "CLOCK") {
      if (f.size() != 4 || !number(f[1], cycles) || !number(f[2], instructions) || !number(f[3], waited))
        return bad("CLOCK needs cycles, instructions and cycles waited");
      have_clock = true;
    } else if (f[0] == "BLOCK") {
      std::uint64_t a = 0, n = 0;
      if (f.size() != 3 || !octal_number(f[1], a) || !number(f[2], n) || n == 0 || a + n > CoreMemory::kMaxWords)
        return bad("BLOCK needs an octal address and a decimal count inside 16K");
      addr = static_cast<Word>(a);
      pending = n;
    } else if (f[0] == "END") {
      end = true;
    } else {
      return bad("unknown record " + f[0]);
    }
  }
  if (!header) return bad("empty file");
  if (pending) return bad("BLOCK ends early");
  if (!end || !memory || !have_regs || !have_clock) return bad("incomplete (MEMORY, REGISTERS, CLOCK and END are needed)");
  for (auto [a, v] : words)
    if (a >= memory) return bad("word at " + octal(a, 5) + " beyond the memory size");
  cpu.configure(cfg);
  cpu.memory().resize(memory);
  cpu.memory().clear();
  cpu.memory().resize(memory);
  for (auto [a, v] : words) cpu.memory().write(a, v);
  cpu.regs() = regs;
  for (int n = 1; n <= 4; ++n) cpu.set_breakpoint_switch(n, switches[n - 1]);
  cpu.set_clock(cycles, instructions, waited);
  return {};
}

}  // namespace sds
