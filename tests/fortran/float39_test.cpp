// float39_test.cpp — the REAL twin against the observed constants of fortran2.md §4.2,
// against long double, against the 920's own MUL/DIV (sds::Cpu), and its accuracy table.
//
//   ./test_float39 --gtest_filter=Accuracy.*   prints the README's accuracy table
//
// Known inaccuracies: the reference values are long double (64-bit mantissa), enough for
// errors in units of the 39th bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "emulator/cpu.h"
#include "fortran/float39.h"

namespace sds::fortran {
namespace {

Real39 W(Word39 lo, Word39 hi) { return Real39::from_words(lo, hi); }

// fortran2.md §4.2, "Observed constants (word n, word n+1) [V-run]".
TEST(Float39, ObservedConstants) {
  struct Row { double v; Word39 lo, hi; };
  const Row rows[] = {{0.5, 0, 020000000},       {1.0, 1, 020000000},   {1.5, 1, 030000000},
                      {2.0, 2, 020000000},       {2.5, 2, 024000000},   {3.0, 2, 030000000},
                      {50.0, 6, 031000000},      {2500.0, 014, 023420000}};
  for (const Row& r : rows) {
    EXPECT_EQ(Real39(r.v), W(r.lo, r.hi)) << r.v << " -> " << octal_words(Real39(r.v));
    EXPECT_EQ(float_int(static_cast<int>(r.v * 2) ) , scale(W(r.lo, r.hi), 1)) << r.v;
  }
  EXPECT_EQ(Real39(1.0e-5), W(010706760, 024761326)) << octal_words(Real39(1.0e-5));
  // The run-time's input conversion gives the same truncated word as the compiler.
  EXPECT_EQ(*parse_real("1.0E-5"), W(010706760, 024761326)) << octal_words(*parse_real("1.0E-5"));
  EXPECT_EQ(*parse_real("1.E-5"), W(010706760, 024761326));
  EXPECT_EQ(*parse_real("2.5E3"), Real39(2500.0));
  EXPECT_EQ(*parse_real(".5E+2"), Real39(50.0));
}

// The compiler stores -0.5 * 2^e as the fraction 1.1000... (Real39(double)); the 1963
// POPs normalise with NOD, which leaves a negative power of two as a fraction of -1.0,
// one exponent lower: the same value, other words (they compare equal with <=>).
TEST(Float39, NormalisedNegativesAndZero) {
  EXPECT_EQ(Real39(0.0), W(0, 0));
  EXPECT_EQ(Real39(-0.5), W(0, 060000000));      // the compiler's form
  EXPECT_EQ(Real39(-1.0), W(1, 060000000));      // -1.0 = -0.5 * 2^1
  EXPECT_EQ(fln(Real39(1.0)), W(0, 040000000));  // -1.0 * 2^0: NOD's form
  EXPECT_TRUE(fln(Real39(1.0)) <= Real39(-1.0) && fln(Real39(1.0)) >= Real39(-1.0));
  EXPECT_EQ(fln(Real39(-0.75)), Real39(0.75));
  EXPECT_EQ(fln(W(0, 040000000)), Real39(1.0));  // -(-1.0) = 0.5 * 2^1
  EXPECT_EQ(float_int(-8388608), W(027, 040000000));
  EXPECT_EQ(float_int(-1), W(0, 040000000));
  EXPECT_EQ(flm(Real39(-1.0), Real39(-1.0)), Real39(1.0));
  EXPECT_EQ(flm(W(0, 040000000), W(0, 040000000)), Real39(1.0));  // (-1) * (-1): rotated
  EXPECT_EQ(fla(Real39(-0.25), Real39(-0.25)), W(0777, 040000000));
  EXPECT_EQ(static_cast<double>(fla(Real39(-0.25), Real39(-0.25))), -0.5);
  EXPECT_EQ(fla(Real39(1.0), Real39(-1.0)), Real39(0.0));
}

TEST(Float39, ExactResultsAreExact) {
  EXPECT_EQ(flm(Real39(1.5), Real39(2.5)), Real39(3.75));
  EXPECT_EQ(fld(Real39(3.75), Real39(2.5)), Real39(1.5));
  EXPECT_EQ(fld(Real39(-3.75), Real39(1.5)), Real39(-2.5));
  EXPECT_EQ(fla(Real39(1.0e6), Real39(0.125)), Real39(1000000.125));
  EXPECT_EQ(fls(Real39(2500.0), Real39(50.0)), Real39(2450.0));
  EXPECT_EQ(fix(Real39(-2.75)), -2);
  EXPECT_EQ(fix(Real39(2.75)), 2);
  EXPECT_EQ(fix(Real39(0.99)), 0);
  EXPECT_EQ(fix(Real39(8388607.0)), 8388607);
}

TEST(Float39, TruncationNotRounding) {
  // 1/3 = 0.0101..., 2/3 = 0.1010...: truncated, the last bit stays 0 / 1 as the pattern says.
  // Both are F = floor(2^39 / 3) / 2^38 = 0.101010...10 (the 39th bit is 0: truncated).
  const std::uint32_t f = static_cast<std::uint32_t>((std::int64_t{1} << 39) / 3);  // low 32 bits
  const Word39 hi = static_cast<Word39>(((std::int64_t{1} << 39) / 3) >> 15), lo = (f & 077777) << 9;
  EXPECT_EQ(hi, 025252525u);
  EXPECT_EQ(fld(Real39(1.0), Real39(3.0)), W(lo | 0777, hi));
  EXPECT_EQ(fld(Real39(2.0), Real39(3.0)), W(lo, hi));
  EXPECT_LE(fld(Real39(1.0), Real39(3.0)).to_long_double(), 1.0L / 3.0L);
  // Alignment drops the bits of the smaller operand below the 39th (towards minus
  // infinity), before the add or subtract: x + tiny is x, x - tiny is x too (the 1963 FLS
  // errs upwards there), x + (-tiny) is x less one unit of x (2^-37).
  const Real39 tiny = scale(Real39(1.0), -40);
  EXPECT_EQ(fla(Real39(1.0), tiny), Real39(1.0));
  EXPECT_EQ(fls(Real39(1.0), tiny), Real39(1.0));
  EXPECT_EQ(fla(Real39(1.0), fln(tiny)), W(077776000, 037777777));  // 1 - 2^-37
  EXPECT_LT(fla(Real39(1.0), fln(tiny)).to_long_double(), 1.0L);
}

TEST(Float39, OverflowUnderflowDivideByZero) {
  clear_overflow_indicator();
  const Real39 big = scale(Real39(0.75), 255);
  EXPECT_FALSE(overflow_indicator());
  const Real39 o = flm(big, big);
  EXPECT_TRUE(overflow_indicator());
  EXPECT_EQ(o, W(077777377, 037777777));
  clear_overflow_indicator();
  EXPECT_EQ(fld(Real39(5.0), Real39(0.0)).hi(), 037777777u);
  EXPECT_TRUE(overflow_indicator());
  clear_overflow_indicator();
  EXPECT_EQ(fld(Real39(-5.0), Real39(0.0)), W(0377, 040000000));  // -1.0 * 2^255
  EXPECT_TRUE(overflow_indicator());
  clear_overflow_indicator();
  // A quotient's exponent of 511 or more wraps the 9-bit field past -1: 0, no indicator.
  EXPECT_EQ(fld(scale(Real39(0.75), 255), scale(Real39(0.5), -256)), Real39(0.0));
  EXPECT_FALSE(overflow_indicator());
  clear_overflow_indicator();
  const Real39 small = scale(Real39(0.5), -256);
  EXPECT_EQ(flm(small, small), Real39(0.0));
  EXPECT_FALSE(overflow_indicator());
}

// Exact reference for one operation, then the twin's error in units of the 39th bit of
// the exact result (truncation: between 0 and a few units below).
long double ulp_of(long double v) {
  int e = 0;
  std::frexp(v, &e);
  return std::ldexp(1.0L, e - 38);
}

Real39 random_real(std::mt19937_64& g, int emin, int emax) {
  const std::int64_t f = static_cast<std::int64_t>(g() & ((std::uint64_t{1} << 37) - 1)) | (std::int64_t{1} << 37);
  const int e = emin + static_cast<int>(g() % static_cast<unsigned>(emax - emin + 1));
  const Real39 r = scale(Real39::from_long_double(std::ldexp(static_cast<long double>(f), -38)), e);
  return (g() & 1) ? fln(r) : r;
}

// The 1963 POPs' errors (rt63-arithmetic.md): add and subtract exact but for the aligned
// operand's truncation, one unit of the larger operand, which cancellation magnifies in
// units of the result (up to 64 here); multiply and divide within about one unit.
TEST(Float39, ArithmeticAgainstLongDouble) {
  std::mt19937_64 g(920);
  double worst[4] = {0, 0, 0, 0};
  const double bound[4] = {64.0, 1.1, 1.1, 64.0};
  for (int i = 0; i < 200000; ++i) {
    const Real39 x = random_real(g, -20, 20), y = random_real(g, -20, 20);
    const long double lx = x.to_long_double(), ly = y.to_long_double();
    const long double exact[4] = {lx + ly, lx * ly, lx / ly, lx - ly};
    const Real39 got[4] = {fla(x, y), flm(x, y), fld(x, y), fls(x, y)};
    for (int k = 0; k < 4; ++k) {
      if (exact[k] == 0) {
        EXPECT_TRUE(got[k].is_zero());
        continue;
      }
      const double err = static_cast<double>((got[k].to_long_double() - exact[k]) / ulp_of(exact[k]));
      worst[k] = std::max(worst[k], std::fabs(err));
      ASSERT_LE(std::fabs(err), bound[k]) << k << " " << octal_words(x) << " " << octal_words(y);
      // Every result is normalised (a negative power of two as a fraction of -1.0).
      const std::int64_t f = got[k].fraction();
      ASSERT_TRUE(f >= (std::int64_t{1} << 37) || (f <= -(std::int64_t{1} << 37) && f >= -(std::int64_t{1} << 38)))
          << octal_words(got[k]);
    }
  }
  std::printf("max |error| (units of bit 39): add %.2f  mul %.2f  div %.2f  sub %.2f\n", worst[0], worst[1],
              worst[2], worst[3]);
}

// The twin's partial products and quotients are the 920's MUL and DIV: run them on the CPU.
TEST(Float39, MulAndDivAreThe920Instructions) {
  Cpu cpu(CpuConfig::sds920());
  auto run = [&](Word op, Word a, Word b, Word m) {
    cpu.memory().write(0100, (op << 15) | 0200);
    cpu.memory().write(0101, 0);
    cpu.memory().write(0200, m);
    cpu.regs().a = a, cpu.regs().b = b, cpu.regs().p = 0100;
    cpu.run(10);
    return std::pair<Word, Word>(cpu.regs().a, cpu.regs().b);
  };
  std::mt19937_64 g(7);
  for (int i = 0; i < 20000; ++i) {
    // MUL of two positive words: high word = (a*m) >> 23.
    const Word a = static_cast<Word>(g() & 037777777), m = static_cast<Word>(g() & 037777777);
    const auto [ph, pl] = run(064, a, 0, m);
    const std::uint64_t prod = (std::uint64_t{a} * m) << 1;
    ASSERT_EQ(ph, static_cast<Word>(prod >> 24));
    ASSERT_EQ(pl, static_cast<Word>(prod & 077777777));
    // DIV of a 47-bit non-negative dividend by a larger positive divisor (FLD's two
    // divides): quotient n / d, remainder n % d, n = AB >> 1.
    const Word d = static_cast<Word>((g() & 017777777) | 020000000);
    const Word ah = static_cast<Word>(g() % d), bl = static_cast<Word>(g() & 077777776);
    const auto [q, r] = run(065, ah, bl, d);
    const std::uint64_t n = (std::uint64_t{ah} << 23) | (bl >> 1);
    ASSERT_EQ(q, static_cast<Word>(n / d)) << std::oct << ah << " " << bl << " " << d;
    ASSERT_EQ(r, static_cast<Word>(n % d));
    // Negative dividend t:0 (FLD's correction term): truncation towards zero.
    const Word t = static_cast<Word>((~(g() & 0177777) + 1) & 077777777);
    const auto [q2, r2] = run(065, t, 0, d);
    const std::int64_t tn = (static_cast<std::int64_t>(t) - (1 << 24)) * (std::int64_t{1} << 23);
    ASSERT_EQ(q2, static_cast<Word>((tn / static_cast<std::int64_t>(d)) & 077777777));
    (void)r2;
  }
}

TEST(Float39, FormatLikeTheMemo) {
  EXPECT_EQ(format_f(Real39(60.0), 12, 6), "   60.000000");
  EXPECT_EQ(format_f(Real39(0.3), 10, 4), "    0.3000");
  EXPECT_EQ(format_f(*parse_real("150."), 10, 4), "  150.0000");
  EXPECT_EQ(format_f(Real39(-2.5), 8, 3), "  -2.500");
  EXPECT_EQ(format_f(Real39(0.0), 6, 2), "  0.00");
  EXPECT_EQ(format_f(Real39(0.005), 6, 2), "  0.00");  // 0.005 is stored truncated
  EXPECT_EQ(format_f(Real39(0.0051), 6, 2), "  0.01");
  EXPECT_EQ(format_f(Real39(1234.5678), 11, 5), " 1234.56780");
  EXPECT_EQ(format_f(Real39(123456789.0), 12, 2).size(), 12u);
  EXPECT_EQ(format_f(Real39(123456789.0), 14, 2), "  123456789.00");
  EXPECT_EQ(format_e(Real39(12345.678), 14, 6), "  0.123457E 05");
  EXPECT_EQ(format_e(Real39(-0.00012346), 13, 4), "  -0.1235E-03");
  EXPECT_EQ(format_e(Real39(-0.00012345), 13, 4), "  -0.1234E-03");  // stored truncated
  EXPECT_EQ(format_e(Real39(1.0), 10, 3), " 0.100E 01");
  EXPECT_EQ(format_e(Real39(0.0), 10, 3), " 0.000E 00");
  EXPECT_EQ(format_e(Real39(9.9999999), 10, 3), " 0.100E 02");
  EXPECT_EQ(format_e(scale(Real39(0.75), 255), 14, 6), "  0.434220E 77");  // the largest exponent
  EXPECT_EQ(format_i(3, 3), "  3");
  EXPECT_EQ(format_i(-150, 6), "  -150");
  EXPECT_EQ(format_i(12345, 3), "123");  // too narrow: the leftmost w characters
}

// The memo's App. E: the data cards (as punched) read by the run-time and typed back in
// F12.6 (the parameter typeout) give exactly the memo's digits.
TEST(Float39, MemoAppendixEParameterTypeout) {
  const std::pair<const char*, const char*> rows[] = {
      {"60.", "60.000000"},     {"3.27", "3.270000"},   {"4.48", "4.480000"},     {"300.0", "300.000000"},
      {"19.7", "19.700000"},    {"14.12", "14.120000"}, {"14.7", "14.700000"},    {"1.4", "1.400000"},
      {"1.33", "1.330000"},     {"1.35", "1.350000"},   {".00005", "0.000050"},   {"70.0", "70.000000"},
      {"293.0", "293.000000"},  {"1500.0", "1500.000000"}, {"0.0", "0.000000"},  {"7.4315", "7.431500"},
      {"63.455", "63.455000"},  {"9.621", "9.621000"},  {"6.257", "6.257000"},    {"5.921", "5.921000"},
      {"5.25", "5.250000"},     {"6912.0", "6912.000000"}};
  for (const auto& [card, typed] : rows) {
    const std::string out = format_f(*parse_real(card), 12, 6);
    EXPECT_EQ(out.substr(out.find_first_not_of(' ')), typed) << card;
    EXPECT_EQ(out.size(), 12u);
  }
}

TEST(Float39, InputConversion) {
  EXPECT_EQ(*parse_real("150."), Real39(150.0));
  EXPECT_EQ(*parse_real(" -2.5 "), Real39(-2.5));
  EXPECT_EQ(*parse_real("1.5-3"), *parse_real("1.5E-3"));
  EXPECT_EQ(*parse_real(""), Real39(0.0));
  EXPECT_EQ(*parse_real("12345", 2), *parse_real("123.45"));
  EXPECT_EQ(*parse_real("1 2 3"), Real39(123.0));
  std::string err;
  EXPECT_FALSE(parse_real("1.2X", 0, &err));
  EXPECT_NE(err.find("ICHR"), std::string::npos);
  EXPECT_NE(err.find("column 4"), std::string::npos);
  EXPECT_FALSE(parse_real("1..2", 0, &err));
  EXPECT_FALSE(parse_real("1E", 0, &err));
  EXPECT_EQ(*parse_int(" 3"), 3);
  EXPECT_EQ(*parse_int("-8388608"), -8388608);
  EXPECT_FALSE(parse_int("8388608", &err));
  EXPECT_NE(err.find("INOV"), std::string::npos);
  EXPECT_FALSE(parse_int("3.", &err));
  // Round trip: E format with 11 digits and back, within a few units.
  std::mt19937_64 g(11);
  for (int i = 0; i < 2000; ++i) {
    const Real39 x = random_real(g, -60, 60);
    const std::string s = format_e(x, 20, 11);
    const Real39 y = *parse_real(s);
    const long double rel = std::fabs((y.to_long_double() - x.to_long_double()) / x.to_long_double());
    ASSERT_LT(rel, 6e-11L) << s;  // 11 digits of m in [0.1, 1)
  }
}

// The original compiler's conversion of a constant (the words of `sds920 fortran
// listings/main.f`, which the Digitek diff tests hold to the original's) is not 236SYS's.
TEST(Float39, CompilerConstantsAreTheOriginalCompilers) {
  EXPECT_EQ(octal_words(*compiler_real("0.4")), "31463777 31463146");
  EXPECT_EQ(octal_words(*compiler_real(".1666666666667")), "25252776 25252525");
  EXPECT_EQ(octal_words(*parse_real(".1666666666667")), "25243776 25252525");  // 236SYS: lower
  EXPECT_EQ(octal_words(*compiler_real("725.1699")), "64420012 26522557");  // keyed: 64417012
  EXPECT_EQ(octal_words(*parse_real("725.1699")), "64417012 26522557");
  EXPECT_EQ(*compiler_real("386.4"), *compiler_real("3.864E2"));
  EXPECT_EQ(*compiler_real("1e-05"), *compiler_real(".00001"));
  EXPECT_EQ(*compiler_real("12"), Real39(12.0));
  EXPECT_EQ(*compiler_real("0."), Real39(0.0));
  EXPECT_FALSE(compiler_real("1.2X"));
  EXPECT_FALSE(compiler_real("1.E99"));
}

TEST(Float39, TemplateNumberType) {
  auto poly = [](auto x) { return x * x - 2 * x / 4 + 1.5; };
  const Real39 r = poly(Real39(3.0));
  EXPECT_EQ(r, Real39(9.0));
  EXPECT_NEAR(poly(3.0), static_cast<double>(r), 0.0);
  Real39 a = 1.0;
  a += 2;
  a *= 3.0;
  EXPECT_TRUE(a == Real39(9.0));
  EXPECT_TRUE(Real39(1.0) < Real39(2.0));
  EXPECT_TRUE(Real39(-1.0) < Real39(-0.5));
  EXPECT_TRUE(-Real39(2.0) <= Real39(-2.0));
  EXPECT_NEAR(static_cast<double>(sqrt(Real39(2.0))), std::sqrt(2.0), 1e-11);
}

TEST(Float39, Functions) {
  EXPECT_EQ(sqrt(Real39(4.0)), Real39(2.0));
  EXPECT_EQ(sqrt(Real39(0.0)), Real39(0.0));
  EXPECT_EQ(exp(Real39(0.0)), Real39(1.0));
  EXPECT_NEAR(static_cast<double>(log(Real39(1.0))), 0.0, 4e-12);  // the 1965 ALOG(1.0) = 3.2E-12
  EXPECT_EQ(abs(Real39(-3.0)), Real39(3.0));
  EXPECT_EQ(sign(Real39(3.0), Real39(-1.0)), Real39(-3.0));
  EXPECT_EQ(ipow(2, 3), 8);
  EXPECT_EQ(ipow(3, 4), 81);
  EXPECT_NEAR(static_cast<double>(pow(Real39(2.0), Real39(0.5))), std::sqrt(2.0), 2e-11);
  // The library's errors type a message and go on; no overflow indicator.
  clear_overflow_indicator();
  clear_library_errors();
  EXPECT_EQ(log(Real39(-1.0)), Real39(0.0));
  EXPECT_EQ(exp(Real39(-300.0)), Real39(0.0));
  EXPECT_EQ(exp(Real39(300.0)), W(077777377, 037777777));
  EXPECT_EQ(sqrt(Real39(-4.0)), Real39(2.0));
  EXPECT_EQ(pow(Real39(0.0), Real39(0.0)), Real39(1.0));
  EXPECT_EQ(library_errors(), "LOG EXP SQRT 0**N");
  EXPECT_FALSE(overflow_indicator());
}

// The accuracy table of README.md: maximum |error| in units of the 39th bit of the exact
// (long double) result, or of 0.5..1 (2^-38) where the result is below 0.5 in magnitude:
// the 1965 library's routines work in fixed point, so their error is absolute there.
struct Acc { const char* name; double worst; long double at; };

template <class F, class R>
Acc sweep(const char* name, F f, R ref, long double lo, long double hi, int n, std::mt19937_64& g) {
  Acc a{name, 0, 0};
  std::uniform_real_distribution<long double> u(lo, hi);
  for (int i = 0; i < n; ++i) {
    const Real39 x = Real39::from_long_double(u(g));
    const long double exact = ref(x.to_long_double());
    if (exact == 0) continue;
    const long double unit = ulp_of(std::fabs(exact) < 0.5L ? 0.5L : exact);
    const double err = static_cast<double>(std::fabs((f(x).to_long_double() - exact) / unit));
    if (err > a.worst) a.worst = err, a.at = x.to_long_double();
  }
  return a;
}

TEST(Accuracy, Table) {
  std::mt19937_64 g(1965);
  const int n = 20000;
  std::vector<Acc> rows = {
      sweep("SQRT (1E-6..1E6)", [](Real39 x) { return sqrt(x); }, [](long double x) { return std::sqrt(x); }, 1e-6L, 1e6L, n, g),
      sweep("EXP (-80..80)", [](Real39 x) { return exp(x); }, [](long double x) { return std::exp(x); }, -80.0L, 80.0L, n, g),
      sweep("ALOG (1E-6..1E6)", [](Real39 x) { return log(x); }, [](long double x) { return std::log(x); }, 1e-6L, 1e6L, n, g),
      sweep("ALOG (0.5..2)", [](Real39 x) { return log(x); }, [](long double x) { return std::log(x); }, 0.5L, 2.0L, n, g),
      sweep("SIN (-10..10)", [](Real39 x) { return sin(x); }, [](long double x) { return std::sin(x); }, -10.0L, 10.0L, n, g),
      sweep("COS (-10..10)", [](Real39 x) { return cos(x); }, [](long double x) { return std::cos(x); }, -10.0L, 10.0L, n, g),
      sweep("ATAN (-50..50)", [](Real39 x) { return atan(x); }, [](long double x) { return std::atan(x); }, -50.0L, 50.0L, n, g),
      sweep("** (x in .1..10, y = 1.4)", [](Real39 x) { return pow(x, Real39(1.4)); },
            [](long double x) { return std::pow(x, Real39(1.4).to_long_double()); }, 0.1L, 10.0L, n, g),
  };
  // Decimal input: random 11-digit mantissas with exponents E-30..E30, against strtold.
  {
    Acc a{"decimal input (11 digits, E-30..E30)", 0, 0};
    for (int i = 0; i < n; ++i) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "0.%011lluE%+03d", static_cast<unsigned long long>(g() % 100000000000ULL),
                    static_cast<int>(g() % 61) - 30);
      const long double exact = std::strtold(buf, nullptr);
      if (exact == 0) continue;
      const double err = static_cast<double>(std::fabs((parse_real(buf)->to_long_double() - exact) / ulp_of(exact)));
      if (err > a.worst) a.worst = err, a.at = exact;
    }
    rows.push_back(a);
  }
  // Decimal output: E20.11 of random values; the printed number against the value, in
  // units of bit 39 beyond the half-unit of the 11th digit that rounding allows.
  {
    Acc a{"decimal output (E20.11, beyond the digit rounding)", 0, 0};
    std::uniform_real_distribution<long double> u(-30.0L, 30.0L);
    for (int i = 0; i < n; ++i) {
      const Real39 x = Real39::from_long_double(std::pow(10.0L, u(g)));
      std::string s = format_e(x, 20, 11);
      if (s[s.find('E') + 1] == ' ') s[s.find('E') + 1] = '+';  // strtold wants a sign
      const long double printed = std::strtold(s.c_str(), nullptr), v = x.to_long_double();
      int e10 = 0;
      std::sscanf(s.c_str() + s.find('E') + 1, "%d", &e10);
      const long double allowed = 0.5L * std::pow(10.0L, e10 - 11);
      const long double beyond = std::max(0.0L, std::fabs(printed - v) - allowed);
      const double err = static_cast<double>(beyond / ulp_of(v));
      if (err > a.worst) a.worst = err, a.at = v;
    }
    rows.push_back(a);
  }
  std::printf("| function | max error (units of bit 39) | at x |\n|---|---|---|\n");
  for (const Acc& a : rows) std::printf("| %s | %.2f | %.6Lg |\n", a.name, a.worst, a.at);
  for (const Acc& a : rows) EXPECT_LT(a.worst, 64.0) << a.name;
}

}  // namespace
}  // namespace sds::fortran
