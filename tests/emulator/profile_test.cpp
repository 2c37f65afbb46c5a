// profile_test.cpp — emulator/profile.h: cycles by address, and by caller and function.
#include <gtest/gtest.h>

#include "emulator/cpu.h"
#include "emulator/profile.h"

namespace sds {
namespace {

constexpr Word kBrm = 004300000, kBrr = 005100000, kLda = 007600000;

// MAIN (01000) calls the leaf at 03000 directly, then the function at 02000, which
// calls the same leaf; the leaf's time must land in two different cells.
TEST(Profiler, ChargesLeafTimeToCallerAndFunction) {
  Cpu cpu;
  auto& m = cpu.memory();
  m.write(01000, kBrm | 03000);
  m.write(01001, kBrm | 02000);
  m.write(01002, 0);  // HLT
  m.write(02001, kLda | 04000);
  m.write(02002, kBrm | 03000);
  m.write(02003, kBrr | 02000);
  m.write(03001, kBrr | 03000);
  Profiler p;
  const int main_ = p.add_region("MAIN", 01000, 01777, Profiler::kProgram);
  const int fn = p.add_region("FN", 02000, 02777, Profiler::kFunction);
  const int leaf = p.add_region("LEAF", 03000, 03777, Profiler::kLeaf);
  cpu.set_profiler(&p);
  cpu.regs().p = 01000;
  EXPECT_EQ(cpu.run().reason, StopReason::Halt);
  const Cycle brr = p.at(03001).cycles / 2;
  EXPECT_EQ(p.at(03001).count, 2u);
  EXPECT_GT(brr, 0u);
  EXPECT_EQ(p.cycles(main_, 0, leaf), brr);
  EXPECT_EQ(p.cycles(main_, fn, leaf), brr);
  EXPECT_EQ(p.cycles(main_, fn, fn), p.at(02001).cycles + p.at(02002).cycles + p.at(02003).cycles);
  EXPECT_EQ(p.cycles(main_, 0, main_), p.at(01000).cycles + p.at(01001).cycles + p.at(01002).cycles);
  EXPECT_EQ(p.total(), cpu.cycles());
  p.clear();
  EXPECT_EQ(p.total(), 0u);
  EXPECT_EQ(p.at(03001).count, 0u);
}

// A cycle limit stops the plain (non-debug) loop at the instruction that reaches it.
TEST(Cpu, CycleLimitStopsTheFastLoop) {
  Cpu cpu;
  cpu.memory().write(0100, 000100100);  // BRU 100: a tight loop, 1 cycle each
  cpu.regs().p = 0100;
  const Stop s = cpu.run(UINT64_MAX, 1000);
  EXPECT_EQ(s.reason, StopReason::CycleLimit);
  EXPECT_GE(cpu.cycles(), 1000u);
  EXPECT_LT(cpu.cycles(), 1010u);
}

}  // namespace
}  // namespace sds
