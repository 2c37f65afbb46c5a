// runtime_test.cpp — the run-time's POPs (fortran/runtime/fp.s) on the emulated 920
// against the C++ twin (fortran/float39.h): identical bits required.
//
//   FLM with A:B = 1.5 and 2.5 at 03000 -> A:B = 3.75, exactly the twin's flm(1.5, 2.5)
//
// The property test draws 100,000 operand pairs per POP: random fractions over the whole
// exponent range (so overflow and underflow occur), plus zeros, +-0.5, +-(1 - 2^-38) and
// small integers, which exercise carries, the -1.0 fix-up and the exact cases.
// Known inaccuracies: the indicator is compared as set/not set, not by its value.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

#include "tests/fortran/runtime_harness.h"

namespace sds::fortran {
namespace {

using test::Harness;

Real39 W(Word lo, Word hi) { return Real39::from_words(lo, hi); }

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : g_(seed) {}
  Real39 real() {
    const unsigned kind = g_() % 16;
    if (kind == 0) return Real39();
    if (kind == 1) return pick({0.5, -0.5, 1.0, -1.0, 3.0, -3.0, 0.1, 1e6});
    if (kind == 2) return W(static_cast<Word>((077777000 | (g_() & 0777))), 037777777);  // 1 - 2^-38
    if (kind == 3) return W(static_cast<Word>(01000 | (g_() & 0777)), 040000000);       // -(1 - 2^-38)
    if (kind == 4) return float_int(static_cast<std::int32_t>(g_() % 2001) - 1000);
    const int e = kind < 8 ? static_cast<int>(g_() % 512) - 256 : static_cast<int>(g_() % 41) - 20;
    std::int64_t f = static_cast<std::int64_t>(g_() & ((std::uint64_t{1} << 37) - 1)) | (std::int64_t{1} << 37);
    if (kind == 5) f &= ~std::int64_t{077777};  // low word zero
    if (g_() & 1) f = -f;
    const std::uint64_t u = static_cast<std::uint64_t>(f) & ((std::uint64_t{1} << 39) - 1);
    return W(static_cast<Word>(((u & 077777) << 9) | (static_cast<unsigned>(e) & 0777)), static_cast<Word>(u >> 15));
  }
  std::int32_t integer() {
    switch (g_() % 4) {
      case 0: return static_cast<std::int32_t>(g_() % 201) - 100;
      case 1: return static_cast<std::int32_t>(g_() & 077777777) - (1 << 23);
      default: return static_cast<std::int32_t>(g_() % 200001) - 100000;
    }
  }
  Real39 pick(std::initializer_list<double> v) { return Real39(*(v.begin() + g_() % v.size())); }

 private:
  std::mt19937_64 g_;
};

std::string show(Real39 v) { return octal_words(v); }

TEST(Runtime, AssemblesAndFillsThePopVector) {
  Harness h;
  for (const char* name : {"FLA", "FLS", "FLM", "FLD", "FLN", "LDP", "STD", "LTF", "LTX", "XST", "FST", "FTA",
                           "FTS", "FTM", "FTD", "XMP", "XDV", "DPS", "DPA", "DPM"}) {
    const Word vec = h.cell(abi::find_pop(name)->code);
    EXPECT_EQ(vec >> 15, 01u) << name << ": POP vector word is not a BRU: " << octal(vec);
  }
}

// runtime_abi.h is the one list of POP numbers: every POPD in the arithmetic half agrees.
TEST(Runtime, PopDeclarationsAgreeWithRuntimeAbi) {
  for (const std::string& f : test::arithmetic_units()) {
    if (f == "stmt.s") continue;
    std::istringstream in(test::read_source(std::string(SDS_SOURCE_DIR) + "/fortran/runtime/" + f));
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      std::istringstream w(line);
      std::string name, op, code;
      if (line.empty() || line[0] == '*' || line[0] == ' ' || !(w >> name >> op >> code) || op != "POPD") continue;
      const abi::Pop* p = abi::find_pop(name);
      ASSERT_NE(p, nullptr) << f << ": " << name << " is not in runtime_abi.h";
      EXPECT_EQ(std::stoul(code, nullptr, 8), p->code) << f << ": " << line;
      ++n;
    }
    if (f == "mathsqrt.s") {
      EXPECT_GT(n, 10);
    }
  }
}

TEST(Runtime, KnownValues) {
  Harness h;
  EXPECT_EQ(h.pop("FLM", Real39(1.5), Real39(2.5)).value, Real39(3.75));
  EXPECT_EQ(h.pop("FLD", Real39(1.0), Real39(2.5)).value, fld(Real39(1.0), Real39(2.5)));
  EXPECT_EQ(h.pop("FLA", Real39(1.0), Real39(-1.0)).value, Real39(0.0));
  EXPECT_EQ(h.pop("FLS", Real39(2500.0), Real39(50.0)).value, Real39(2450.0));
  EXPECT_EQ(h.pop("LDP", Real39(), Real39(1.0e-5)).value, W(010706760, 024761326));
  auto st = h.pop("STD", Real39(2.5), std::vector<Word>{0, 0});
  EXPECT_EQ(h.cell(Harness::kOperand), 2u);
  EXPECT_EQ(h.cell(Harness::kOperand + 1), 024000000u);
  (void)st;
  EXPECT_EQ(h.pop("LTF", Real39(), std::vector<Word>{from_signed(-7)}).value, Real39(-7.0));
  EXPECT_EQ(h.pop("LTX", Real39(), Real39(-2.75)).a, from_signed(-2));
  h.pop("XST", Real39(123.9), std::vector<Word>{0});
  EXPECT_EQ(h.cell(Harness::kOperand), 123u);
  h.pop("FST", Real39(), std::vector<Word>{0, 0}, 0, false, Harness::kOperand, 50);
  EXPECT_EQ(W(h.cell(Harness::kOperand), h.cell(Harness::kOperand + 1)), Real39(50.0));
  EXPECT_EQ(h.pop("FTA", Real39(0.5), std::vector<Word>{3}).value, Real39(3.5));
  EXPECT_EQ(h.pop("XMP", Real39(), std::vector<Word>{from_signed(-12)}, 0, false, Harness::kOperand, 1000).a,
            from_signed(-12000));
  EXPECT_EQ(h.pop("XDV", Real39(), std::vector<Word>{7}, 0, false, Harness::kOperand, from_signed(-100)).a,
            from_signed(-14));
  EXPECT_EQ(h.pop("FLN", Real39(0.5), std::vector<Word>{}).value, Real39(-0.5));
}

// 231SYS and 232SYS (math.s), called by BRM* 0231 / BRM* 0232 as the original compiler's
// code calls them: fix A:B into A (truncated), float A into A:B.
TEST(Runtime, FixAndFloatTheAccumulator) {
  Harness h(sds::fortran::test::arithmetic_units());
  auto call = [&](Word slot, Word a, Word b) {
    h.cpu().memory().write(Harness::kProgram, 04300000 | kIndirectBit | slot);  // BRM* slot
    h.cpu().memory().write(Harness::kProgram + 1, 0);                           // HLT
    Registers& r = h.cpu().regs();
    r.a = a, r.b = b, r.p = Harness::kProgram;
    EXPECT_EQ(h.cpu().run(10000).reason, StopReason::Halt);
    return r;
  };
  const Real39 v(-2.75);
  EXPECT_EQ(call(abi::kSysFixA, v.hi(), v.lo()).a, from_signed(-2));
  const Real39 w(123.9);
  EXPECT_EQ(call(abi::kSysFixA, w.hi(), w.lo()).a, 123u);
  const Registers r = call(abi::kSysFloatA, from_signed(-5), 0);
  EXPECT_EQ(Real39::from_words(r.b, r.a), Real39(-5.0));
}

TEST(Runtime, OverflowIndicatorAndDivideByZero) {
  Harness h;
  const Real39 big = scale(Real39(0.75), 255);
  auto r = h.pop("FLM", big, big);
  EXPECT_TRUE(r.indicator);
  EXPECT_EQ(r.value, W(077777377, 037777777));
  r = h.pop("FLD", Real39(-5.0), Real39(0.0));
  EXPECT_TRUE(r.indicator);
  EXPECT_EQ(r.value, W(01377, 040000000));
  r = h.pop("FLM", scale(Real39(0.5), -200), scale(Real39(0.5), -200));
  EXPECT_FALSE(r.indicator);
  EXPECT_EQ(r.value, Real39(0.0));
  r = h.pop("XDV", Real39(), std::vector<Word>{0}, 0, false, Harness::kOperand, 5);
  EXPECT_TRUE(r.indicator);
  EXPECT_FALSE(h.cpu().regs().ov) << "a POP leaves OV as it found it";
}

TEST(Runtime, IndexedRealOperandDoublesXAndKeepsIt) {
  Harness h;
  // FLA 03000-2,2 with X = 3 addresses the element at 03000 - 2 + 2*3 = 03004.
  std::vector<Word> cells(6, 0);
  cells[4] = Real39(0.25).lo(), cells[5] = Real39(0.25).hi();
  auto r = h.pop("FLA", Real39(1.0), cells, 3, true, Harness::kOperand - 2);
  EXPECT_EQ(r.value, Real39(1.25));
  EXPECT_EQ(r.x, 3u);
  // An integer operand is not doubled: FTA 03000,2 with X = 4 reads 03004.
  std::vector<Word> ints(6, 0);
  ints[4] = 2;
  r = h.pop("FTA", Real39(1.0), ints, 4, true, Harness::kOperand);
  EXPECT_EQ(r.value, Real39(3.0));
}

// Dummy arguments (fortran2.md §5.3): `FLM* slot` goes through the slot's word 0 (the
// actual's address); `FLA* slot+1` with X = i through word 1 (address + index tag), the
// tag's X doubled for 2-word elements.
TEST(Runtime, IndirectOperandsAsDummyArgumentsUseThem) {
  Harness h;
  const Word slot = Harness::kOperand + 040, actual = Harness::kOperand + 0100;
  auto& m = h.cpu().memory();
  m.write(slot, actual);
  m.write(slot + 1, actual | kIndexBit);
  for (Word k = 0; k < 8; ++k) m.write(actual + k, 0);
  m.write(actual, Real39(2.5).lo());
  m.write(actual + 1, Real39(2.5).hi());
  m.write(actual + 6, Real39(0.5).lo());
  m.write(actual + 7, Real39(0.5).hi());
  auto r = h.pop("FLM", Real39(1.5), std::vector<Word>{}, 0, false, slot | kIndirectBit);
  EXPECT_EQ(r.value, Real39(3.75));
  r = h.pop("FLA", Real39(1.0), std::vector<Word>{}, 3, false, (slot + 1) | kIndirectBit);
  EXPECT_EQ(r.value, Real39(1.5)) << "element 3 of the actual array (X doubled at the tagged level)";
  EXPECT_EQ(r.x, 3u);
}

// The property test: identical bits (A, B and the indicator) for every pair.
TEST(RuntimeProperty, HundredThousandPairsPerPopMatchTheTwin) {
  Harness h;
  Gen g(19650601);
  const int n = 100000;
  const std::pair<const char*, Real39 (*)(Real39, Real39)> binary[] = {
      {"FLA", fla}, {"FLS", fls}, {"FLM", flm}, {"FLD", fld}};
  for (const auto& [name, twin] : binary) {
    for (int i = 0; i < n; ++i) {
      const Real39 x = g.real(), y = g.real();
      clear_overflow_indicator();
      const Real39 want = twin(x, y);
      const auto got = h.pop(name, x, y);
      ASSERT_EQ(got.stop, StopReason::Halt) << name;
      ASSERT_EQ(got.value, want) << name << " x=" << show(x) << " y=" << show(y) << " got " << show(got.value)
                                 << " want " << show(want);
      ASSERT_EQ(got.indicator, overflow_indicator()) << name << " x=" << show(x) << " y=" << show(y);
    }
  }
  std::mt19937_64 d(48);
  for (int i = 0; i < n; ++i) {
    // DPA/DPS/DPM: 48-bit integers (A high), memory low word first; modulo 2^48.
    const std::uint64_t m48 = (std::uint64_t{1} << 48) - 1;
    const std::uint64_t u = (i % 7 == 0) ? (d() & 077777777) : d() & m48, v = (i % 5 == 0) ? (d() & 077777777) << 24 : d() & m48;
    const std::vector<Word> mem{static_cast<Word>(v & 077777777), static_cast<Word>(v >> 24)};
    auto r = h.pop("DPA", Real39::from_words(static_cast<Word>(u & 077777777), static_cast<Word>(u >> 24)), mem);
    ASSERT_EQ((std::uint64_t{r.a} << 24) | r.b, (u + v) & m48) << std::oct << u << " + " << v;
    r = h.pop("DPS", Real39::from_words(static_cast<Word>(u & 077777777), static_cast<Word>(u >> 24)), mem);
    ASSERT_EQ((std::uint64_t{r.a} << 24) | r.b, (u - v) & m48) << std::oct << u << " - " << v;
    const std::int32_t p1 = static_cast<std::int32_t>(d() & 077777777) - (1 << 23), p2 = static_cast<std::int32_t>(d() % 2000001) - 1000000;
    r = h.pop("DPM", Real39(), std::vector<Word>{from_signed(p2)}, 0, false, Harness::kOperand, from_signed(p1));
    ASSERT_EQ((std::uint64_t{r.a} << 24) | r.b, static_cast<std::uint64_t>(static_cast<std::int64_t>(p1) * p2) & m48)
        << p1 << " * " << p2;
  }
  for (int i = 0; i < n; ++i) {
    const Real39 x = g.real();
    const std::int32_t k = g.integer();
    clear_overflow_indicator();
    const std::int32_t fixed = fix(x);
    const bool fix_ov = overflow_indicator();
    auto r = h.pop("LTX", Real39(), x);
    ASSERT_EQ(r.a, from_signed(fixed)) << "LTX " << show(x);
    ASSERT_EQ(r.indicator, fix_ov) << "LTX " << show(x);
    ASSERT_EQ(h.pop("FLN", x, std::vector<Word>{}).value, fln(x)) << "FLN " << show(x);
    ASSERT_EQ(h.pop("LTF", Real39(), std::vector<Word>{from_signed(k)}).value, float_int(k)) << "LTF " << k;
    clear_overflow_indicator();
    const Real39 ftm = flm(x, float_int(k));
    ASSERT_EQ(h.pop("FTM", x, std::vector<Word>{from_signed(k)}).value, ftm) << "FTM " << show(x) << " " << k;
    ASSERT_EQ(h.pop("FTD", x, std::vector<Word>{from_signed(k)}).value, fld(x, float_int(k))) << "FTD";
    ASSERT_EQ(h.pop("FTA", x, std::vector<Word>{from_signed(k)}).value, fla(x, float_int(k))) << "FTA";
    ASSERT_EQ(h.pop("FTS", x, std::vector<Word>{from_signed(k)}).value, fls(x, float_int(k))) << "FTS";
    const std::int32_t j = g.integer();
    ASSERT_EQ(h.pop("XMP", Real39(), std::vector<Word>{from_signed(j)}, 0, false, Harness::kOperand,
                    from_signed(k)).a,
              from_signed(static_cast<std::int64_t>(k) * j))
        << "XMP " << k << " " << j;
    if (j != 0 && !(k == -(1 << 23) && j == -1)) {
      ASSERT_EQ(h.pop("XDV", Real39(), std::vector<Word>{from_signed(j)}, 0, false, Harness::kOperand,
                      from_signed(k)).a,
                from_signed(k / j))
          << "XDV " << k << " " << j;
    }
  }
}

// The same run-time on the 930 (1.75 us cycle, EM bits in the POP mark): same bits.
TEST(RuntimeProperty, RunsUnchangedOnThe930) {
  Harness h({"fp.s"}, CpuConfig::sds930());
  Gen g(930);
  for (int i = 0; i < 10000; ++i) {
    const Real39 x = g.real(), y = g.real();
    ASSERT_EQ(h.pop("FLA", x, y).value, fla(x, y)) << show(x) << " " << show(y);
    ASSERT_EQ(h.pop("FLM", x, y).value, flm(x, y)) << show(x) << " " << show(y);
    ASSERT_EQ(h.pop("FLD", x, y).value, fld(x, y)) << show(x) << " " << show(y);
  }
}

// The library functions (math.s) through the real calling sequence (FFA, BRM; the
// callee's 201SYS/FSD/202SYS from stmt.s) against the twin's functions.
class Library : public ::testing::Test {
 protected:
  Harness h{test::arithmetic_units()};
};

// One deck per function, as the 1965 library: a program that calls SQRT pulls SQRT and
// the helpers, not EXP or ATAN.
TEST(LibraryDecks, TheLinkerPullsOnlyWhatIsCalled) {
  std::vector<loader::ObjectUnit> units, library;
  auto add = [](std::vector<loader::ObjectUnit>& v, const std::string& f) {
    const std::string path = std::string(SDS_SOURCE_DIR) + "/fortran/runtime/" + f;
    auto r = loader::assemble(test::read_source(path), path);
    ASSERT_TRUE(r.ok()) << r.errors();
    v.push_back(*r.unit);
  };
  auto m = loader::assemble(" IDENT MAIN\n REF SQRT\nFFA POPD 0115\nSTART FFA X\n BRM SQRT\n HLT\nX DATA 3,020000000\n END START\n",
                            "main.s");
  ASSERT_TRUE(m.ok()) << m.errors();
  units.push_back(*m.unit);
  add(units, "fp.s");
  add(units, "stmt.s");
  for (const std::string& f : test::arithmetic_units())
    if (f.rfind("math", 0) == 0) add(library, f);
  const loader::LinkResult l = loader::link(units, library);
  ASSERT_TRUE(l.ok()) << (l.errors.empty() ? "" : l.errors[0]);
  std::vector<std::string> names;
  for (const auto& u : l.units) names.push_back(u.name);
  EXPECT_NE(std::find(names.begin(), names.end(), "SQRT"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "MATH"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "EXP"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "ATAN"), names.end());
  Cpu cpu;
  loader::load_image(l.image, cpu);
  cpu.run(100000);
  EXPECT_EQ(Real39::from_words(cpu.regs().b, cpu.regs().a), Real39(2.0)) << "SQRT(4.0)";
}

TEST_F(Library, KnownValues) {
  EXPECT_EQ(h.call("SQRT", {Harness::real(Real39(4.0))}).value, Real39(2.0));
  EXPECT_EQ(h.call("SQRTF", {Harness::real(Real39(2.0))}).value, sqrt(Real39(2.0)));
  EXPECT_EQ(h.call("EXP", {Harness::real(Real39(0.0))}).value, Real39(1.0));
  EXPECT_EQ(h.call("ALOG", {Harness::real(Real39(1.0))}).value, Real39(0.0));
  EXPECT_EQ(h.call("ABS", {Harness::real(Real39(-3.0))}).value, Real39(3.0));
  EXPECT_EQ(h.call("IABS", {Harness::integer(-7)}).a, 7u);
  EXPECT_EQ(h.call("FLOAT", {Harness::integer(-7)}).value, Real39(-7.0));
  EXPECT_EQ(h.call("IFIX", {Harness::real(Real39(-7.9))}).a, from_signed(-7));
  EXPECT_EQ(h.call("INT", {Harness::real(Real39(7.9))}).a, 7u);
  EXPECT_EQ(h.call("MOD", {Harness::integer(-17), Harness::integer(5)}).a, from_signed(-2));
  EXPECT_EQ(h.call("SIGN", {Harness::real(Real39(3.0)), Harness::real(Real39(-1.0))}).value, Real39(-3.0));
  EXPECT_EQ(h.call("SIGNF", {Harness::real(Real39(-3.0)), Harness::real(Real39(0.0))}).value, Real39(3.0));
  EXPECT_EQ(h.call("ISIGN", {Harness::integer(4), Harness::integer(-2)}).a, from_signed(-4));
  EXPECT_EQ(h.call("POWER", {Harness::integer(2), Harness::integer(3)}).a, 8u);
  EXPECT_EQ(h.call("POWER", {Harness::real(Real39(2.0)), Harness::real(Real39(0.5))}).value,
            pow(Real39(2.0), Real39(0.5)));
  auto r = h.call("ALOG", {Harness::real(Real39(-1.0))});
  EXPECT_TRUE(r.indicator);
  EXPECT_EQ(r.stop, StopReason::Halt);
  EXPECT_EQ(h.cell(0230) >> 15, 01u) << "230SYS slot holds BRU POWER";
}

TEST_F(Library, FunctionsMatchTheTwinBitForBit) {
  std::mt19937_64 g(1966);
  auto uni = [&](long double lo, long double hi) {
    return Real39::from_long_double(std::uniform_real_distribution<long double>(lo, hi)(g));
  };
  auto wide = [&] {
    const int e = static_cast<int>(g() % 200) - 100;
    const Real39 m = uni(0.5L, 1.0L);
    return scale((g() & 1) ? fln(m) : m, e);
  };
  const int n = 1500;
  for (int i = 0; i < n; ++i) {
    const Real39 xs[] = {wide(), uni(-200, 200), uni(-4, 4), uni(0.5L, 2.0L)};
    for (const Real39 x : xs) {
      struct F { const char* name; Real39 (*twin)(Real39); };
      const F fs[] = {{"SQRT", sqrt}, {"EXP", exp}, {"ALOG", log}, {"SIN", sin}, {"COS", cos}, {"ATAN", atan}};
      for (const F& f : fs) {
        clear_overflow_indicator();
        const Real39 want = f.twin(x);
        const bool ind = overflow_indicator();
        const auto got = h.call(f.name, {Harness::real(x)});
        ASSERT_EQ(got.stop, StopReason::Halt) << f.name;
        ASSERT_EQ(got.value, want) << f.name << "(" << octal_words(x) << " = " << x.to_long_double()
                                   << ") got " << octal_words(got.value) << " want " << octal_words(want);
        ASSERT_EQ(got.indicator, ind) << f.name << " " << octal_words(x);
      }
    }
    const Real39 b = uni(0.01L, 100), y = uni(-5, 5);
    ASSERT_EQ(h.call("POWER", {Harness::real(b), Harness::real(y)}).value, pow(b, y)) << octal_words(b) << " " << octal_words(y);
    const auto i1 = static_cast<std::int32_t>(g() % 20) + 1, j1 = static_cast<std::int32_t>(g() % 6);
    ASSERT_EQ(h.call("POWER", {Harness::integer(i1), Harness::integer(j1)}).a, from_signed(ipow(i1, j1))) << i1 << "**" << j1;
    // REAL ** INTEGER, negative bases and exponents too: repeated squaring, bit for bit.
    const Real39 xb = uni(-20, 20);
    const auto n = static_cast<std::int32_t>(g() % 41) - 20;
    clear_overflow_indicator();
    const Real39 want = powi(xb, n);
    const bool ind = overflow_indicator();
    const auto got = h.call("POWER", {Harness::real(xb), Harness::integer(n)});
    ASSERT_EQ(got.value, want) << octal_words(xb) << "**" << n;
    ASSERT_EQ(got.indicator, ind) << octal_words(xb) << "**" << n;
  }
}

// An INTEGER exponent is multiplication, so a negative base works as FORTRAN means it,
// exactly where the products are exact; 0**N, and the most negative N (unsigned halving).
TEST_F(Library, PowerWithIntegerExponentMultiplies) {
  auto pw = [&](Real39 x, std::int32_t n) { return h.call("POWER", {Harness::real(x), Harness::integer(n)}); };
  EXPECT_EQ(pw(Real39(-2.0), 3).value, Real39(-8.0));
  EXPECT_EQ(pw(Real39(-2.0), 2).value, Real39(4.0));
  EXPECT_EQ(pw(Real39(1.5), 0).value, Real39(1.0));
  EXPECT_EQ(pw(Real39(2.0), -2).value, Real39(0.25));
  EXPECT_EQ(pw(Real39(3.0), 5).value, Real39(243.0));
  EXPECT_EQ(pw(Real39(0.0), 3).value, Real39(0.0));
  EXPECT_TRUE(pw(Real39(0.0), 0).indicator);
  EXPECT_EQ(pw(Real39(1.0), -8388608).value, Real39(1.0));  // halts: the loop ends
  // A REAL exponent of integral value is one too (the compiler passes X**2 as 2.0).
  auto pr = [&](Real39 x, Real39 y) { return h.call("POWER", {Harness::real(x), Harness::real(y)}).value; };
  EXPECT_EQ(pr(Real39(-2.0), Real39(2.0)), Real39(4.0));
  EXPECT_EQ(pr(Real39(-2.0), Real39(-1.0)), Real39(-0.5));
  EXPECT_EQ(pr(Real39(-7.0), Real39(0.0)), Real39(1.0));
  EXPECT_EQ(pr(Real39(1.7), Real39(3.0)), powi(Real39(1.7), 3));
  EXPECT_EQ(pr(Real39(1.7), Real39(2.5)), exp(Real39(2.5) * log(Real39(1.7))));
  EXPECT_EQ(pr(Real39(1.7), Real39(16777216.0)), pow(Real39(1.7), Real39(16777216.0)));  // 2^24: EXP/ALOG
  EXPECT_EQ(h.call("POWER", {Harness::integer(-2), Harness::integer(3)}).a, from_signed(-8));
  EXPECT_EQ(ipow(-3, 3), -27);
}

// The fixed-point cores' branches and boundaries: EXP's |x| < 1/4 path (shift counts up
// to 256), the nearest-n decision at odd multiples of ln2/2, the exponents at overflow and
// underflow; ALOG around sqrt(1/2), at 1 (y = 0) and 1 +- 2^-38, the extreme exponents.
TEST_F(Library, FixedPointEdgesMatchTheTwin) {
  std::vector<Real39> xs;
  const auto add = [&](Real39 v) {
    for (int d = -2; d <= 2; ++d) {
      const std::int64_t f = v.fraction() + d;
      if (f == 0) continue;
      const std::uint64_t u = static_cast<std::uint64_t>(f) & ((std::uint64_t{1} << 39) - 1);
      const Real39 w = Real39::from_words(static_cast<Word>(((u & 077777) << 9) | (static_cast<unsigned>(v.exponent()) & 0777)),
                                          static_cast<Word>(u >> 15));
      xs.push_back(w);
      xs.push_back(fln(w));
    }
  };
  for (const long double v : {0.25L, 0.5L, 1.0L, 0.34657359L, 1.0397208L, 176.0L, 176.75L, 177.4L, 88.7L, 255.9L,
                              0.70710678118654752L, 1.41421356237309505L, 0.99999999L, 2.0L, 1e-10L})
    add(Real39::from_long_double(v));
  for (const int e : {-256, -100, -49, -48, -47, -46, -10, -3, -2, -1, 0, 1, 8, 9, 255})
    add(scale(Real39(0.75), e)), add(scale(Real39(0.5), e));
  for (const Real39 x : xs) {
    struct F { const char* name; Real39 (*twin)(Real39); };
    for (const F& f : {F{"EXP", exp}, F{"ALOG", log}}) {
      clear_overflow_indicator();
      const Real39 want = f.twin(x);
      const bool ind = overflow_indicator();
      const auto got = h.call(f.name, {Harness::real(x)});
      ASSERT_EQ(got.stop, StopReason::Halt) << f.name;
      ASSERT_EQ(got.value, want) << f.name << "(" << octal_words(x) << " = " << x.to_long_double() << ") got "
                                 << octal_words(got.value) << " want " << octal_words(want);
      ASSERT_EQ(got.indicator, ind) << f.name << " " << octal_words(x);
    }
  }
}

}  // namespace
}  // namespace sds::fortran
