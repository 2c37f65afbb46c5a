// runtime_test.cpp — the run-time's POPs (fortran/runtime/fp.s) and library functions
// (math*.s) on the emulated 920 against the C++ twin (fortran/float39.h): identical bits
// required. (tests/fortran/original_test.cpp holds both against the 1963 run-time and the
// 1965-66 library themselves.)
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
    if (f == "mathpow.s") {
      EXPECT_GE(n, 8);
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
  // -0.5 comes out as NOD leaves it: a fraction of -1.0, exponent -1.
  EXPECT_EQ(h.pop("FLN", Real39(0.5), std::vector<Word>{}).value, W(0777, 040000000));
  EXPECT_EQ(static_cast<double>(fln(Real39(0.5))), -0.5);
}

TEST(Runtime, OverflowIndicatorAndDivideByZero) {
  Harness h;
  const Real39 big = scale(Real39(0.75), 255);
  auto r = h.pop("FLM", big, big);
  EXPECT_TRUE(r.indicator);
  EXPECT_EQ(r.value, W(077777377, 037777777));
  r = h.pop("FLD", Real39(-5.0), Real39(0.0));
  EXPECT_TRUE(r.indicator);
  EXPECT_EQ(r.value, W(0377, 040000000)) << "negative overflow: a fraction of -1.0 * 2**255";
  EXPECT_EQ(h.cell(abi::kOverflowFlag), 040000000u) << "the indicator is set to the sign bit, as in RT63";
  r = h.pop("FLM", scale(Real39(0.5), -200), scale(Real39(0.5), -200));
  EXPECT_FALSE(r.indicator);
  EXPECT_EQ(r.value, Real39(0.0));
  // A quotient exponent of 511 and more wraps the 9-bit field past -1: 0, no indicator.
  r = h.pop("FLD", scale(Real39(0.75), 255), scale(Real39(0.5), -256));
  EXPECT_EQ(r.value, fld(scale(Real39(0.75), 255), scale(Real39(0.5), -256)));
  EXPECT_EQ(r.value, Real39());
  EXPECT_FALSE(r.indicator);
  // XDV by zero: the 920's DIV overflow, OV on, no indicator (as RT63).
  r = h.pop("XDV", Real39(), std::vector<Word>{0}, 0, false, Harness::kOperand, 5);
  EXPECT_FALSE(r.indicator);
  EXPECT_TRUE(r.ov);
  r = h.pop("FLA", Real39(1.0), Real39(2.0));
  EXPECT_FALSE(r.ov) << "a POP leaves OV as it found it";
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
    // DPM: 48-bit fractions, the high 48 bits of the product (the twin's dpm).
    const Word al = static_cast<Word>(d() & 077777777), ah = static_cast<Word>(d() & 077777777);
    const Word ml = static_cast<Word>(d() & 077777777), mh = static_cast<Word>(d() & 077777777);
    r = h.pop("DPM", Real39::from_words(al, ah), std::vector<Word>{ml, mh});
    const auto want = dpm(ah, al, ml, mh);
    ASSERT_EQ(r.a, want[0]) << octal(ah) << " " << octal(al) << " * " << octal(mh) << " " << octal(ml);
    ASSERT_EQ(r.b, want[1]) << octal(ah) << " " << octal(al) << " * " << octal(mh) << " " << octal(ml);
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
    if (j != 0 && !(k == -(1 << 23) && j == -1) && k / j < (1 << 23) && k / j >= -(1 << 23)) {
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

// The library functions (math*.s, one deck per function as the 1965 library) through the
// real calling sequence (FFA, BRM) against the twin's functions, on a machine with a
// typewriter: the errors type ERR xxxx and go on.
class Library : public ::testing::Test {
 protected:
  Harness h{test::arithmetic_units(), CpuConfig::sds920(), true};
};

// One deck per function, as the 1965 library: a program that calls SQRT pulls SQRT, not
// EXP or ATAN.
TEST(LibraryDecks, TheLinkerPullsOnlyWhatIsCalled) {
  std::vector<loader::ObjectUnit> units, library;
  auto add = [](std::vector<loader::ObjectUnit>& v, const std::string& f) {
    const std::string path = std::string(SDS_SOURCE_DIR) + "/fortran/runtime/" + f;
    auto r = loader::assemble(test::read_source(path), path);
    ASSERT_TRUE(r.ok()) << r.errors();
    v.push_back(*r.unit);
  };
  auto m = loader::assemble(" IDENT MAIN\n REF SQRT\nFFA POPD 0115\nSTART FFA X\n BRM SQRT\n HLT\nX DATA 4,020000000\n END START\n",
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
  EXPECT_EQ(std::find(names.begin(), names.end(), "EXP"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "ATAN"), names.end());
  Cpu cpu;
  loader::load_image(l.image, cpu);
  cpu.run(100000);
  EXPECT_EQ(Real39::from_words(cpu.regs().b, cpu.regs().a), sqrt(Real39(8.0))) << "SQRT(8.0)";
}

TEST_F(Library, KnownValues) {
  EXPECT_EQ(h.call("SQRT", {Harness::real(Real39(2.0))}).value, W(046376001, 026501171));
  EXPECT_EQ(h.call("SQRTF", {Harness::real(Real39(2.0))}).value, sqrt(Real39(2.0)));
  EXPECT_EQ(h.call("EXP", {Harness::real(Real39(1.0))}).value, W(013043002, 025576052));
  EXPECT_EQ(h.call("ALOG", {Harness::real(Real39(2.0))}).value, log(Real39(2.0)));
  EXPECT_NEAR(static_cast<double>(h.call("ALOG", {Harness::real(Real39(2.0))}).value), 0.693147180559945, 1e-11);
  EXPECT_EQ(h.call("ATAN", {Harness::real(Real39(1.0))}).value, W(024210000, 031103755));
  EXPECT_NEAR(static_cast<double>(h.call("SIN", {Harness::real(Real39(1.0))}).value), 0.841470984807897, 1e-11);
  EXPECT_NEAR(static_cast<double>(h.call("COS", {Harness::real(Real39(1.0))}).value), 0.540302305868140, 1e-11);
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
  EXPECT_EQ(h.cell(0230) >> 15, 01u) << "230SYS slot holds BRU POWER";
}

// The errors: ERR xxxx on the typewriter (BRM 0401), then the function goes on with the
// 1965 library's value; no halt, no overflow indicator.
TEST_F(Library, ErrorsTypeAndGoOn) {
  struct Case {
    const char* f;
    std::vector<Harness::Arg> args;
    const char* typed;
    Real39 value;
  };
  const Real39 big = W(077777377, 037777777);
  const Case cases[] = {
      {"SQRT", {Harness::real(Real39(-4.0))}, "ERR SQRT   \r", sqrt(Real39(4.0))},
      {"ALOG", {Harness::real(Real39(0.0))}, "ERR LOG    \r", Real39()},
      {"ALOG", {Harness::real(Real39(-2.0))}, "ERR LOG    \r", Real39()},
      {"EXP", {Harness::real(Real39(200.0))}, "ERR EXP    \r", big},
      {"POWER", {Harness::real(Real39()), Harness::real(fln(Real39()))}, "ERR 0**N   \r", Real39(1.0)},
      {"POWER", {Harness::real(Real39(-2.0)), Harness::real(Real39(2.5))}, "ERR N**F   \r", pow(Real39(2.0), Real39(2.5))},
      {"POWER", {Harness::real(Real39(10.0)), Harness::real(Real39(100.0))}, "ERR EXP    \r", big},
  };
  for (const Case& c : cases) {
    const std::size_t before = h.paper().size();
    const auto r = h.call(c.f, c.args);
    EXPECT_EQ(r.stop, StopReason::Halt) << c.f;
    EXPECT_EQ(r.halt_at, Harness::kProgram + static_cast<Word>(c.args.size()) + 2) << c.f << ": no halt of its own";
    EXPECT_EQ(r.value, c.value) << c.f;
    EXPECT_FALSE(r.indicator) << c.f;
    std::string typed = h.paper().substr(before);
    EXPECT_NE(typed.find(c.typed), std::string::npos) << c.f << " typed [" << typed << "]";
  }
  // No error: nothing typed. An underflow: 0, silently.
  const std::size_t before = h.paper().size();
  EXPECT_EQ(h.call("EXP", {Harness::real(Real39(-200.0))}).value, Real39());
  EXPECT_EQ(h.call("POWER", {Harness::real(Real39()), Harness::real(Real39(2.5))}).value, Real39());
  EXPECT_EQ(h.paper().size(), before);
}

TEST_F(Library, FunctionsMatchTheTwinBitForBit) {
  std::mt19937_64 g(1966);
  auto uni = [&](long double lo, long double hi) {
    return Real39::from_long_double(std::uniform_real_distribution<long double>(lo, hi)(g));
  };
  auto wide = [&] {
    const int e = static_cast<int>(g() % 511) - 255;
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
    const auto i1 = static_cast<std::int32_t>(g() % 41) - 20, j1 = static_cast<std::int32_t>(g() % 21) - 5;
    ASSERT_EQ(h.call("POWER", {Harness::integer(i1), Harness::integer(j1)}).a, from_signed(ipow(i1, j1))) << i1 << "**" << j1;
    // A negative base with an integral REAL exponent (the compiler floats X**I, X**2).
    const Real39 xb = uni(-20, 20), yi = float_int(static_cast<std::int32_t>(g() % 21) - 10);
    clear_overflow_indicator();
    const Real39 want = pow(xb, yi);
    const auto got = h.call("POWER", {Harness::real(xb), Harness::real(yi)});
    ASSERT_EQ(got.value, want) << octal_words(xb) << "**" << octal_words(yi);
  }
}

// ** as the 1965 library does it: y = 2.0 is x*x; a negative base with an integral y is
// (-x)**y with the sign of the odd power; I**J multiplies.
TEST_F(Library, PowerSpecialCases) {
  auto pr = [&](Real39 x, Real39 y) { return h.call("POWER", {Harness::real(x), Harness::real(y)}).value; };
  EXPECT_EQ(pr(Real39(-3.0), Real39(2.0)), flm(Real39(-3.0), Real39(-3.0)));
  EXPECT_EQ(pr(Real39(1.7), Real39(2.0)), flm(Real39(1.7), Real39(1.7)));
  EXPECT_NE(pr(Real39(1.7), Real39(3.0)), flm(flm(Real39(1.7), Real39(1.7)), Real39(1.7))) << "3.0 is EXP/ALOG";
  EXPECT_TRUE(pr(Real39(-2.0), Real39(3.0)).negative());
  EXPECT_NEAR(static_cast<double>(pr(Real39(-2.0), Real39(3.0))), -8.0, 1e-9);
  EXPECT_FALSE(pr(Real39(-2.0), Real39(4.0)).negative());
  EXPECT_EQ(pr(Real39(0.0), Real39(3.0)), Real39());
  EXPECT_EQ(h.call("POWER", {Harness::integer(-2), Harness::integer(3)}).a, from_signed(-8));
  EXPECT_EQ(h.call("POWER", {Harness::integer(-1), Harness::integer(-3)}).a, from_signed(-1));
  EXPECT_EQ(h.call("POWER", {Harness::integer(5), Harness::integer(-1)}).a, 0u);
  EXPECT_EQ(h.call("POWER", {Harness::integer(7), Harness::integer(0)}).a, 1u);
  EXPECT_EQ(ipow(-3, 3), -27);
}

// The fixed-point cores' branches and boundaries: EXP's e < -2 path (shifts up to 47),
// the exponents at overflow and underflow; ALOG's factor table at each leading-bit group
// and near 1; SQRT's eight cubics.
TEST_F(Library, FixedPointEdgesMatchTheTwin) {
  std::vector<Real39> xs;
  const auto add = [&](Real39 v) {
    for (int d = -2; d <= 2; ++d) {
      const std::int64_t f = v.fraction() + d;
      if (f == 0) continue;
      const std::uint64_t u = static_cast<std::uint64_t>(f) & ((std::uint64_t{1} << 39) - 1);
      const Real39 w = Real39::from_words(static_cast<Word>(((u & 077777) << 9) | (static_cast<unsigned>(v.exponent()) & 0777)),
                                          static_cast<Word>(u >> 15));
      if ((w.hi() >> 22) != 1) continue;  // normalised arguments only
      xs.push_back(w);
      xs.push_back(fln(w));
    }
  };
  for (const long double v : {0.25L, 0.5L, 0.5625L, 0.625L, 0.6875L, 0.75L, 0.8125L, 0.875L, 0.9375L, 0.987L, 1.0L,
                              1.0397208L, 176.0L, 176.75L, 177.4L, 88.7L, 255.9L, 0.70710678118654752L,
                              1.41421356237309505L, 0.99999999L, 2.0L, 1e-10L})
    add(Real39::from_long_double(v));
  for (const int e : {-256, -100, -49, -48, -47, -46, -10, -3, -2, -1, 0, 1, 8, 9, 255})
    add(scale(Real39(0.75), e)), add(scale(Real39(0.5), e));
  for (const Real39 x : xs) {
    struct F { const char* name; Real39 (*twin)(Real39); };
    for (const F& f : {F{"EXP", exp}, F{"ALOG", log}, F{"SQRT", sqrt}, F{"SIN", sin}, F{"ATAN", atan}}) {
      const Real39 want = f.twin(x);
      const auto got = h.call(f.name, {Harness::real(x)});
      ASSERT_EQ(got.stop, StopReason::Halt) << f.name;
      ASSERT_EQ(got.value, want) << f.name << "(" << octal_words(x) << " = " << x.to_long_double() << ") got "
                                 << octal_words(got.value) << " want " << octal_words(want);
    }
  }
}

}  // namespace
}  // namespace sds::fortran
