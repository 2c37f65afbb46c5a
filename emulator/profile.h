// profile.h — where the 920's time goes: a profiler the CPU feeds one instruction at a
// time, with the cycles it charged, and that sorts them by address and by caller.
//
//   Profiler prof;
//   int main_ = prof.add_region("MAIN", 01000, 04677, Profiler::kProgram);
//   int pow_  = prof.add_region("POWER", 07000, 07143, Profiler::kFunction);
//   int fp    = prof.add_region("FP", 07144, 10077, Profiler::kLeaf);
//   cpu.set_profiler(&prof);  cpu.run();
//   prof.cycles(main_, 0, fp)     // FP cycles spent for MAIN directly
//   prof.cycles(main_, pow_, fp)  // FP cycles spent inside ** called from MAIN
//   prof.at(addr).count           // fetches of the word at addr (the POP vector word
//                                 // at 0100+op counts that POP's executions)
//
// Regions are address ranges with a level. A kProgram region (a FORTRAN unit) becomes
// the caller of everything executed after it; a kFunction region (a library function)
// becomes the function of everything executed after it until a kProgram region runs
// again; a kLeaf region (the floating-point package, I/O) is only charged. So the POPs
// that ** executes are charged to (caller, POWER, FP), and a breakdown can be inclusive
// without a call stack — the SDS code has none to look at (BRM keeps its mark in the
// subroutine's first word). Cycles an interlocked W-buffer instruction waits for its
// device are kept apart as `waited`.
//
// Known inaccuracies: a function that calls a FORTRAN unit back (none in the memo's
// program) would lose its caller; EXP called from ** and EXP called directly look alike.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "emulator/memory.h"
#include "emulator/word.h"

namespace sds {

class Profiler {
 public:
  enum Level : std::uint8_t { kProgram, kFunction, kLeaf };
  struct Region {
    std::string name;
    Word first, last;
    Level level;
  };
  struct Site {
    Cycle cycles = 0, waited = 0;
    std::uint64_t count = 0;
  };

  Profiler() { regions_.push_back({"(other)", 0, 0, kProgram}); }

  // Regions must be added before the run; later ones win where they overlap.
  int add_region(std::string name, Word first, Word last, Level level) {
    const int id = static_cast<int>(regions_.size());
    if (id > 255) throw std::length_error("Profiler: more than 255 regions");
    regions_.push_back({std::move(name), first, last, level});
    for (Word a = first; a <= last && a < CoreMemory::kMaxWords; ++a) region_of_[a] = static_cast<std::uint8_t>(id);
    table_.assign(regions_.size() * regions_.size() * regions_.size(), Site{});
    return id;
  }
  const std::vector<Region>& regions() const { return regions_; }

  // The CPU's hook: the instruction fetched at `loc` took `n` cycles, `waited` of them
  // standing at an interlocked buffer instruction.
  void charge(Word loc, Cycle n, Cycle waited) {
    Site& s = site_[loc];
    s.cycles += n, s.waited += waited, ++s.count;
    const int r = region_of_[loc];
    if (regions_[r].level == kProgram) caller_ = r, function_ = 0;
    else if (regions_[r].level == kFunction) function_ = r;
    Site& t = table_[(static_cast<std::size_t>(caller_) * regions_.size() + function_) * regions_.size() + r];
    t.cycles += n, t.waited += waited, ++t.count;
  }

  const Site& at(Word addr) const { return site_[addr & (CoreMemory::kMaxWords - 1)]; }
  // Cycles of region `r` executed for `caller` inside `function` (0: none).
  const Site& cell(int caller, int function, int r) const {
    return table_[(static_cast<std::size_t>(caller) * regions_.size() + function) * regions_.size() + r];
  }
  Cycle cycles(int caller, int function, int r) const { return cell(caller, function, r).cycles; }
  Cycle total() const {
    Cycle t = 0;
    for (const Site& s : site_) t += s.cycles;
    return t;
  }
  void clear() {
    site_.assign(CoreMemory::kMaxWords, Site{});
    table_.assign(table_.size(), Site{});
    caller_ = function_ = 0;
  }

 private:
  std::vector<Region> regions_;
  std::vector<std::uint8_t> region_of_ = std::vector<std::uint8_t>(CoreMemory::kMaxWords);
  std::vector<Site> site_ = std::vector<Site>(CoreMemory::kMaxWords);
  std::vector<Site> table_ = std::vector<Site>(1);
  int caller_ = 0, function_ = 0;
};

}  // namespace sds
