// MUL and DIV: the reference's worked examples, and the fast DIV against the algorithm.
#include <gtest/gtest.h>

#include <random>

#include "emulator/arith.h"

using namespace sds;

TEST(Arith, MultiplyExamples) {  // sds920.md §4.4 and the SIMH probe (step_probe.sim)
  AB r = multiply(012345670, 3);
  EXPECT_EQ(r.a, 0u);
  EXPECT_EQ(r.b, 076543120u);
  r = multiply(3, from_signed(-2));  // integer 3 x -2 = -6 appears as 2*(-6)
  EXPECT_EQ(r.a, 077777777u);
  EXPECT_EQ(r.b, 077777764u);
  r = multiply(040000000, 040000000);  // (-1) x (-1) overflows
  EXPECT_TRUE(r.overflow);
  EXPECT_EQ(r.a, 040000000u);
  EXPECT_EQ(r.b, 0u);
  r = multiply(020000000, 020000000);  // 0.5 x 0.5 = 0.25
  EXPECT_EQ(r.a, 010000000u);
  EXPECT_FALSE(r.overflow);
  EXPECT_EQ(multiply(0, 077777777).a, 0u);
}

TEST(Arith, DivideExamples) {  // sds920.md §4.5
  AB q = divide(0, 0200, 7);  // 2N in AB, N = 64: 64 div 7, 64 mod 7
  EXPECT_EQ(q.a, 011u);
  EXPECT_EQ(q.b, 1u);
  q = divide(0, 0100, 7);  // N itself in B: 32/7 as the reference notes (A=4, B=4)
  EXPECT_EQ(q.a, 4u);
  EXPECT_EQ(q.b, 4u);
  q = divide(010000000, 0, 020000000);  // 0.25 / 0.5 = 0.5
  EXPECT_EQ(q.a, 020000000u);
  EXPECT_FALSE(q.overflow);
  EXPECT_TRUE(divide(020000000, 0, 010000000).overflow);  // 0.5 / 0.25 does not fit
  EXPECT_TRUE(divide(1, 0, 0).overflow);                   // divide by zero
  // MUL then DIV by the same operand restores A (bench_muldiv.sim's loop).
  AB p = multiply(02322, 011427);
  AB back = divide(p.a, p.b, 011427);
  EXPECT_EQ(back.a, 02322u);
  EXPECT_EQ(back.b, 0u);
}

TEST(Arith, FastDivideMatchesTheAlgorithmBitForBit) {
  std::mt19937_64 rng(920);
  for (int i = 0; i < 2000000; ++i) {
    Word a = rng() & kWordMask, b = rng() & kWordMask, m = rng() & kWordMask;
    switch (i % 4) {  // bias towards quotients that fit
      case 0: a >>= 1 + rng() % 23; break;
      case 1: a = from_signed(to_signed(a) >> (1 + rng() % 23)); break;
      case 2: m = (rng() % 2) ? 1 + rng() % 01000 : m; break;
      default: break;
    }
    AB f = divide(a, b, m), r = divide_reference(a, b, m);
    ASSERT_EQ(f.a, r.a) << std::oct << a << ' ' << b << ' ' << m;
    ASSERT_EQ(f.b, r.b) << std::oct << a << ' ' << b << ' ' << m;
    ASSERT_EQ(f.overflow, r.overflow) << std::oct << a << ' ' << b << ' ' << m;
  }
}
