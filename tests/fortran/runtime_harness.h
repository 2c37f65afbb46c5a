// runtime_harness.h — assemble the run-time's absolute units (fortran/runtime/*.s) into an
// sds::Cpu and run one POP at a time; shared by runtime_test.cpp and bench_runtime.cpp.
//
//   Harness h;                                   // assembles fp.s, links it, loads it
//   auto r = h.pop("FLM", Real39(1.5), {Real39(2.5)});
//   r.value == Real39(3.75); r.cycles == emulated memory cycles of the POP alone
//
// Known inaccuracies: the run-time units are linked on their own (no compiled program);
// the POP word and its operands sit at fixed addresses above them (kProgram, kOperand).
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "emulator/cpu.h"
#include "emulator/machine.h"
#include "fortran/float39.h"
#include "fortran/runtime_abi.h"
#include "loader/assembler.h"
#include "loader/linker.h"

namespace sds::fortran::test {

inline std::string read_source(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

struct PopResult {
  Word a = 0, b = 0, x = 0;
  Real39 value;       // A:B as a REAL
  bool indicator = false;
  bool ov = false;    // the overflow flip-flop after the return
  Cycle cycles = 0;   // from the POP word to its return, HLT excluded
  StopReason stop = StopReason::None;
  Word halt_at = 0;   // P after the HLT that ended the run
};

// The arithmetic half of the run-time: the POPs, the library functions (one deck each,
// as the 1965 library) and their helpers; stmt.s provides 201SYS/202SYS and FSD/XSD.
inline std::vector<std::string> arithmetic_units() {
  return {"fp.s",       "stmt.s",     "math.s",     "mathsqrt.s", "mathexp.s",  "mathlog.s",
          "mathsin.s",  "mathatan.s", "mathabs.s",  "mathiabs.s", "mathfloat.s", "mathifix.s",
          "mathmod.s",  "mathsign.s", "mathisgn.s", "mathpow.s",  "mathamod.s", "mathdim.s",
          "mathidim.s", "mathlocf.s"};
}

// Runs POPs and library calls on a loaded 920: the operand cells, the POP word or the
// calling sequence and a HLT are written at `program`/`operand`, A, B, X set, and the
// CPU run to the HLT. Shared by Harness (our run-time) and OriginalSystem (the 1965 one,
// tests/fortran/original_harness.h), so both are driven and timed alike.
class PopDriver {
 public:
  static constexpr Word kProgram = 016000;  // POP word, then HLT
  static constexpr Word kOperand = 016100;  // operand cells

  PopDriver(Cpu& cpu, std::map<std::string, Word> entries) : cpu_(cpu), entries_(std::move(entries)) {}
  virtual ~PopDriver() = default;
  PopDriver(const PopDriver&) = delete;
  PopDriver& operator=(const PopDriver&) = delete;

  Word entry(const std::string& name) const {
    auto it = entries_.find(name);
    if (it == entries_.end()) throw std::runtime_error(name + ": not defined by the run-time");
    return it->second;
  }
  bool has(const std::string& name) const { return entries_.count(name) != 0; }
  Cpu& cpu() { return cpu_; }

  // Runs POP `name` (fortran/runtime_abi.h) with A:B = `acc`, X = `x`, the operand cells
  // `operand` at kOperand (+ indexed address `addr_offset` in the POP word).
  PopResult pop(std::string_view name, Real39 acc, const std::vector<Word>& operand, Word x = 0,
                bool indexed = false, Word addr = kOperand, Word a_override = ~Word{0}) {
    const abi::Pop* p = abi::find_pop(name);
    if (!p) throw std::runtime_error(std::string(name) + ": no such POP");
    for (std::size_t i = 0; i < operand.size(); ++i) cpu_.memory().write(kOperand + static_cast<Word>(i), operand[i]);
    cpu_.memory().write(kProgram, (p->code << 15) | (indexed ? kIndexBit : 0) | (addr & (kAddrMask | kIndirectBit)));
    cpu_.memory().write(kProgram + 1, 0);  // HLT
    cpu_.memory().write(abi::kOverflowFlag, 0);
    Registers& r = cpu_.regs();
    r.a = a_override != ~Word{0} ? a_override : acc.hi();
    r.b = acc.lo();
    r.x = x;
    return finish(100000, false);
  }
  PopResult pop(std::string_view name, Real39 acc, Real39 y, Word x = 0) {
    return pop(name, acc, std::vector<Word>{y.lo(), y.hi()}, x);
  }
  Word cell(Word addr) { return cpu_.memory().read(addr); }

  // Calls library routine `entry` (BRM entry) as compiled code does: FFA/XFA for the
  // first actual, FNA/XNA for the rest (kOperand + 2i), then the value in A (A:B).
  // `x` is X at the call (the caller's index register, which the routine must keep).
  struct Arg {
    bool real;
    Real39 r;
    std::int32_t i;
  };
  PopResult call(const std::string& name, const std::vector<Arg>& args, Word x = 0) {
    return call_at(entry(name), args, x);
  }
  PopResult call_at(Word entry_address, const std::vector<Arg>& args, Word x = 0) {
    Word at = kProgram;
    for (std::size_t k = 0; k < args.size(); ++k) {
      const Word cell = kOperand + 2 * static_cast<Word>(k);
      const Arg& a = args[k];
      if (a.real) {
        cpu_.memory().write(cell, a.r.lo());
        cpu_.memory().write(cell + 1, a.r.hi());
      } else {
        cpu_.memory().write(cell, static_cast<Word>(a.i) & kWordMask);
      }
      const char* pop = k == 0 ? (a.real ? "FFA" : "XFA") : (a.real ? "FNA" : "XNA");
      cpu_.memory().write(at++, (abi::find_pop(pop)->code << 15) | cell);
    }
    cpu_.memory().write(at++, 04300000 | entry_address);  // BRM entry
    cpu_.memory().write(at, 0);                            // HLT
    cpu_.memory().write(abi::kOverflowFlag, 0);
    Registers& r = cpu_.regs();
    r.a = r.b = 0;
    r.x = x;
    return finish(1000000, true);
  }
  static Arg real(Real39 v) { return {true, v, 0}; }
  static Arg integer(std::int32_t v) { return {false, Real39(), v}; }

 protected:
  std::map<std::string, Word>& entries() { return entries_; }
  // Runs the CPU from P for at most `budget` instructions (a machine with devices
  // overrides it, to serve them).
  virtual Stop run_cpu(std::uint64_t budget) { return cpu_.run(budget); }

 private:
  // POPs do no I/O: the bare CPU runs them; library calls may type (run_cpu).
  PopResult finish(std::uint64_t budget, bool may_type) {
    Registers& r = cpu_.regs();
    r.p = kProgram;
    r.ov = false;
    const Cycle c0 = cpu_.cycles();
    PopResult out;
    out.stop = (may_type ? run_cpu(budget) : cpu_.run(budget)).reason;
    out.cycles = cpu_.cycles() - c0 - 1;  // the HLT's own cycle
    out.a = r.a, out.b = r.b, out.x = r.x;
    out.value = Real39::from_words(r.b, r.a);
    out.indicator = cpu_.memory().read(abi::kOverflowFlag) != 0;
    out.ov = r.ov;
    out.halt_at = r.p;
    return out;
  }

  Cpu& cpu_;
  std::map<std::string, Word> entries_;
};

// Our run-time's units (fortran/runtime/*.s), assembled, linked on their own (with any
// `extra` units, e.g. decks of the 1965 library) and loaded into a bare Cpu, or, with
// `devices`, into a Machine whose typewriter types the run-time's messages (`paper()`).
inline loader::ObjectUnit assemble_unit(const std::string& file) {
  const std::string path = std::string(SDS_SOURCE_DIR) + "/fortran/runtime/" + file;
  auto r = loader::assemble(read_source(path), path);
  if (!r.ok()) throw std::runtime_error(r.errors());
  return *r.unit;
}

struct OwnMachine {
  OwnMachine(CpuConfig cfg, bool devices) : m(paper_, err_, cfg), devices(devices) {}
  std::ostringstream paper_, err_;
  Machine m;
  bool devices;
};
class Harness : private OwnMachine, public PopDriver {
 public:
  explicit Harness(std::vector<std::string> units = {"fp.s"}, CpuConfig cfg = CpuConfig::sds920(),
                   bool devices = false, const std::vector<loader::ObjectUnit>& extra = {})
      : OwnMachine(cfg, devices), PopDriver(m.cpu(), {}) {
    std::vector<loader::ObjectUnit> objs;
    for (const std::string& u : units) objs.push_back(assemble_unit(u));
    for (const loader::ObjectUnit& u : extra) objs.push_back(u);
    loader::LinkResult l = loader::link(objs, {});
    if (!l.ok()) throw std::runtime_error("link: " + l.diagnostics[0].message);
    loader::load_image(l.image, m.cpu());
    entries() = l.entries;
    first_free_ = l.first_free;
    if (first_free_ > kProgram) throw std::runtime_error("run-time overlaps the test program area");
  }
  Word first_free() const { return first_free_; }
  std::string paper() const { return paper_.str(); }
  Machine& machine() { return m; }

 protected:
  Stop run_cpu(std::uint64_t budget) override { return devices ? m.run(0, budget) : m.cpu().run(budget); }

 private:
  Word first_free_ = 0;
};

}  // namespace sds::fortran::test
