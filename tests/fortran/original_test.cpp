// original_test.cpp — our run-time beside the surviving 1965 system, both on the emulated
// 920 (tests/fortran/original_harness.h): every floating-point, conversion and integer POP
// against frun.bo's handler (RT63, repaired as it loads), the library functions against
// flib_corrected's; identical A, B, X, OV, overflow indicator and stored words for every
// operand, and the median 920 time per call within 3 %.
//
//   FLS with A:B = 1.0, operand 3.0: both give A=40000000 B=00000001 (-1.0 * 2**1) in
//   86 memory cycles.
//
// Operands: 100,000 random ones per POP (the generator of runtime_test.cpp: random
// fractions over the whole exponent range, zeros, +-0.5, +-(1 - 2^-38), small integers),
// one call in four indexed, plus the edge cases (zero, equal and opposite, a fraction of
// -1.0, exponent differences of 39 and more, overflow, underflow). Skipped, with the
// reason, where ../shared/sds-software is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>

#include "emulator/disasm.h"
#include "loader/sds_binary.h"
#include "tests/fortran/original_harness.h"

namespace sds::fortran {
namespace {

using test::Harness;
using test::OriginalSystem;
using test::PopDriver;
using test::PopResult;

Real39 W(Word lo, Word hi) { return Real39::from_words(lo, hi); }

// x = f * 2^e with a 39-bit fraction f (units 2^-38).
Real39 make(std::int64_t f, int e) {
  const std::uint64_t u = static_cast<std::uint64_t>(f) & ((std::uint64_t{1} << 39) - 1);
  return W(static_cast<Word>(((u & 077777) << 9) | (static_cast<unsigned>(e) & 0777)), static_cast<Word>(u >> 15));
}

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
    if (kind == 5) f &= ~std::int64_t{077777};  // low fraction zero
    if (g_() & 1) f = -f;
    return make(f, e);
  }
  Word word() {
    switch (g_() % 4) {
      case 0: return from_signed(static_cast<std::int64_t>(g_() % 201) - 100);
      case 1: return static_cast<Word>(g_() & kWordMask);
      default: return from_signed(static_cast<std::int64_t>(g_() % 200001) - 100000);
    }
  }
  unsigned below(unsigned n) { return static_cast<unsigned>(g_() % n); }

 private:
  Real39 pick(std::initializer_list<double> v) { return Real39(*(v.begin() + g_() % v.size())); }
  std::mt19937_64 g_;
};

// The edge cases of the issue: zero, equal and opposite, fraction -1.0, exponent
// differences of 39 and more, overflow and underflow, as (x, y) pairs.
std::vector<std::pair<Real39, Real39>> edge_pairs() {
  std::vector<Real39> v = {Real39(), Real39(1.0), Real39(-1.0), Real39(0.5), Real39(-0.5), make(-(std::int64_t{1} << 38), 0),
                           make(-(std::int64_t{1} << 38), 255), make(-(std::int64_t{1} << 38), -256), W(077777377, 037777777),
                           W(0400, 020000000), W(0400, 060000000), W(077777400, 037777777), W(01377, 040000000)};
  for (int e : {-256, -255, -200, -40, -39, -38, -1, 0, 1, 38, 39, 40, 63, 64, 65, 200, 254, 255})
    for (std::int64_t f : {std::int64_t{1} << 37, (std::int64_t{1} << 38) - 1, -(std::int64_t{1} << 37), -(std::int64_t{1} << 38),
                           (std::int64_t{3} << 36) + 12345, -((std::int64_t{3} << 36) + 12345)})
      v.push_back(make(f, e));
  std::vector<std::pair<Real39, Real39>> out;
  for (const Real39 x : v)
    for (const Real39 y : v) out.emplace_back(x, y);
  for (const Real39 x : v) out.emplace_back(x, fln(x));  // equal and opposite
  return out;
}

// One POP call: A:B, the operand cells, X and whether the POP word is indexed.
struct Call {
  Real39 acc;
  std::vector<Word> operand;
  Word x = 0;
  bool indexed = false;
  Word a = ~Word{0};  // A when it is not acc's high word (integer POPs)
};

std::string show(const Call& c) {
  std::string s = "A:B " + octal(c.a != ~Word{0} ? c.a : c.acc.hi()) + " " + octal(c.acc.lo()) + " M";
  for (Word w : c.operand) s += " " + octal(w);
  if (c.indexed) s += " X " + octal(c.x);
  return s;
}

PopResult run(PopDriver& d, const char* pop, const Call& c, std::vector<Word>& stored) {
  const Word n = static_cast<Word>(c.operand.size());
  const Word addr = PopDriver::kOperand - (c.indexed ? c.x * (abi::find_pop(pop)->real_operand ? 2 : 1) : 0);
  PopResult r = d.pop(pop, c.acc, c.operand, c.x, c.indexed, addr, c.a);
  stored.clear();
  for (Word k = 0; k < std::max<Word>(n, 2); ++k) stored.push_back(d.cell(PopDriver::kOperand + k));
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

class Original : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    original_ = OriginalSystem::open(why_).release();
    ours_ = new Harness(test::arithmetic_units());
  }
  static void TearDownTestSuite() {
    delete original_;
    delete ours_;
    original_ = nullptr;
    ours_ = nullptr;
  }
  void SetUp() override {
    if (!original_) GTEST_SKIP() << "the 1965 system could not be loaded: " << why_;
  }
  static OriginalSystem* original_;
  static Harness* ours_;
  static std::string why_;
};
OriginalSystem* Original::original_ = nullptr;
Harness* Original::ours_ = nullptr;
std::string Original::why_;

// The repairs are needed: as keyed, FLM of two random operands is wrong (the low halves
// enter MUL signed) -- the harness really runs frun.bo's code.
TEST_F(Original, TheDeckAsKeyedNeedsTheRepairs) {
  std::string why;
  auto keyed = OriginalSystem::open(why, false);
  ASSERT_TRUE(keyed) << why;
  const Real39 x = make((std::int64_t{5} << 35) + 0123456, 3), y = make(-(std::int64_t{6} << 35) - 0765432, -2);
  EXPECT_NE(keyed->pop("FLM", x, y).value, original_->pop("FLM", x, y).value);
  EXPECT_EQ(original_->pop("FLM", x, y).value, flm(x, y));
}

TEST_F(Original, PopsAreIdenticalAndAsFast) {
  Gen g(19630101);
  struct Pop {
    const char* name;
    enum Kind { Real, Int, IntA, Unary, Store, Double } kind;
  };
  const Pop pops[] = {{"FLA", Pop::Real}, {"FLS", Pop::Real}, {"FLM", Pop::Real},  {"FLD", Pop::Real},
                      {"FLN", Pop::Unary}, {"LDP", Pop::Real}, {"STD", Pop::Store}, {"LTX", Pop::Real},
                      {"XST", Pop::Store}, {"LTF", Pop::Int},  {"FST", Pop::IntA},  {"FTA", Pop::Int},
                      {"FTS", Pop::Int},  {"FTM", Pop::Int},  {"FTD", Pop::Int},   {"XMP", Pop::IntA},
                      {"XDV", Pop::IntA}, {"DPA", Pop::Double}, {"DPS", Pop::Double}, {"DPM", Pop::Double}};
  const auto edges = edge_pairs();
  const int n = 100000;
  for (const Pop& p : pops) {
    std::vector<double> theirs_us, ours_us;
    int identical = 0, calls = 0;
    auto one = [&](const Call& c, bool timed) {
      std::vector<Word> s1, s2;
      const PopResult a = run(*original_, p.name, c, s1), b = run(*ours_, p.name, c, s2);
      ++calls;
      ASSERT_EQ(a.stop, StopReason::Halt) << p.name << " (1963) " << show(c);
      ASSERT_EQ(b.stop, StopReason::Halt) << p.name << " " << show(c);
      ASSERT_EQ(octal(b.a) + " " + octal(b.b) + " X " + octal(b.x), octal(a.a) + " " + octal(a.b) + " X " + octal(a.x))
          << p.name << " " << show(c) << " (ours = 1963)";
      ASSERT_EQ(b.indicator, a.indicator) << p.name << " indicator " << show(c);
      ASSERT_EQ(b.ov, a.ov) << p.name << " OV " << show(c);
      ASSERT_EQ(s2, s1) << p.name << " stored words " << show(c);
      ++identical;
      if (timed) {
        theirs_us.push_back(static_cast<double>(a.cycles));
        ours_us.push_back(static_cast<double>(b.cycles));
      }
    };
    auto operand_of = [&](Real39 y) -> std::vector<Word> {
      switch (p.kind) {
        case Pop::Int: case Pop::IntA: return {g.word(), 0};
        case Pop::Unary: return {};
        case Pop::Double: return {g.word(), g.word()};
        default: return {y.lo(), y.hi()};
      }
    };
    for (int i = 0; i < n; ++i) {
      Call c;
      c.acc = g.real();
      c.operand = operand_of(g.real());
      if (p.kind == Pop::IntA) c.a = g.word();
      if (p.kind == Pop::Double) c.acc = W(g.word(), g.word());
      if (g.below(4) == 0) c.indexed = true, c.x = g.below(8);
      one(c, true);
      if (HasFatalFailure()) return;
    }
    for (const auto& [x, y] : edges) {
      Call c;
      c.acc = x;
      c.operand = p.kind == Pop::Int || p.kind == Pop::IntA ? std::vector<Word>{y.hi()} : operand_of(y);
      if (p.kind == Pop::IntA) c.a = x.hi();
      one(c, false);
      if (HasFatalFailure()) return;
    }
    const double t = median(theirs_us), o = median(ours_us);
    std::printf("%-4s %7d identical of %7d   median cycles 1963 %5.0f  ours %5.0f  ratio %.3f\n", p.name, identical,
                calls, t, o, o / t);
    EXPECT_NEAR(o / t, 1.0, 0.03) << p.name << ": median 920 time " << o << " cycles against the 1963 " << t;
  }
}

// ------------------------------------------------------------------ library functions
// Our library decks (fortran/runtime/math*.s) linked into the 1965 machine's free core:
// called through the same 1963 FFA as the originals, they must leave the same A, B, X,
// OV, indicator and typed text, in the same 920 time. The twin (float39) and our own
// run-time (a Harness with a typewriter) must give the same values too.
class OriginalLibrary : public Original {
 protected:
  void SetUp() override {
    Original::SetUp();
    if (IsSkipped()) return;
    if (ours_in_original_.empty()) {
      std::vector<loader::ObjectUnit> units;
      for (const char* f : {"mathsqrt.s", "mathexp.s", "mathlog.s", "mathsin.s", "mathatan.s", "mathpow.s", "mathabs.s",
                            "mathiabs.s", "mathifix.s", "mathmod.s", "mathamod.s", "mathdim.s", "mathidim.s",
                            "mathlocf.s", "mathsign.s", "mathisgn.s"})
        units.push_back(test::assemble_unit(f));
      ours_in_original_ = original_->link_ours(units, 010000);
    }
    if (!own_) own_ = std::make_unique<Harness>(test::arithmetic_units(), CpuConfig::sds920(), true);
  }
  // One call in the three systems; the results compared, the two 920 times recorded.
  void compare(const std::string& f, const std::vector<PopDriver::Arg>& args, std::vector<double>& theirs,
               std::vector<double>& ours, Real39 twin, bool check_twin, bool own_b = true) {
    OriginalSystem& o = *original_;
    const std::size_t p0 = o.paper().size();
    const PopResult a = o.call(f == "POWER" ? "230SYS" : f, args);
    const std::string ta = o.paper().substr(p0);
    const std::size_t p1 = o.paper().size();
    const PopResult b = o.call_at(ours_in_original_.at(f), args);
    const std::string tb = o.paper().substr(p1);
    const PopResult c = own_->call(f, args);
    std::string what = f + "(" + octal_words(args[0].r);
    if (args.size() > 1) what += ", " + (args[1].real ? octal_words(args[1].r) : std::to_string(args[1].i));
    what += ")";
    ASSERT_EQ(a.stop, StopReason::Halt) << what << " (1965)";
    ASSERT_EQ(b.stop, StopReason::Halt) << what;
    ASSERT_EQ(b.halt_at, a.halt_at) << what;
    ASSERT_EQ(octal(b.a) + " " + octal(b.b) + " X " + octal(b.x), octal(a.a) + " " + octal(a.b) + " X " + octal(a.x))
        << what << " (ours = 1965)";
    ASSERT_EQ(b.ov, a.ov) << what << " OV";
    ASSERT_EQ(b.indicator, a.indicator) << what << " indicator";
    ASSERT_EQ(tb, ta) << what << " typed";
    ASSERT_EQ(c.a, a.a) << what << " (our run-time)";
    // (own_b false: the routine leaves B as the argument POPs did, and ours leave another)
    if (own_b) {
      ASSERT_EQ(c.b, a.b) << what << " (our run-time)";
    }
    if (check_twin) {
      ASSERT_EQ(octal_words(twin), octal_words(a.value)) << what << " (twin)";
    }
    theirs.push_back(static_cast<double>(a.cycles));
    ours.push_back(static_cast<double>(b.cycles));
  }
  static std::map<std::string, Word> ours_in_original_;
  static std::unique_ptr<Harness> own_;
};
std::map<std::string, Word> OriginalLibrary::ours_in_original_;
std::unique_ptr<Harness> OriginalLibrary::own_;

// x = f * 2^e, f uniform in [0.5, 1), e uniform in [emin, emax], the sign as asked.
Real39 spread(std::mt19937_64& g, int emin, int emax, bool negatives) {
  const std::int64_t f = static_cast<std::int64_t>(g() & ((std::uint64_t{1} << 37) - 1)) | (std::int64_t{1} << 37);
  const int e = emin + static_cast<int>(g() % static_cast<unsigned>(emax - emin + 1));
  return make(negatives && (g() & 1) ? -f : f, e);
}

TEST_F(OriginalLibrary, FunctionsAreIdenticalAndAsFast) {
  std::mt19937_64 g(19650701);
  struct Fn {
    const char* name;
    Real39 (*twin)(Real39);
    int emin, emax;
    bool negatives;  // also negative arguments (for SQRT and ALOG the error paths)
  };
  const Fn fns[] = {{"SQRT", sqrt, -256, 255, false}, {"EXP", exp, -256, 9, true},  {"ALOG", log, -256, 255, false},
                    {"SIN", sin, -256, 40, true},     {"COS", cos, -256, 40, true}, {"ATAN", atan, -256, 255, true}};
  const int n = 20000;
  for (const Fn& f : fns) {
    std::vector<double> theirs, ours;
    for (int i = 0; i < n; ++i) {
      // Nine in ten over the whole domain, one in ten where the routines are used most
      // (|x| < 4), and the edges: 0, a fraction of -1.0, the extreme exponents.
      Real39 x = i % 10 == 0 ? spread(g, -2, 2, true) : spread(g, f.emin, f.emax, f.negatives);
      if (i < 8) x = std::array<Real39, 8>{Real39(), make(-(std::int64_t{1} << 38), 0), make(1ll << 37, -256),
                                           make((1ll << 38) - 1, 255), Real39(1.0), Real39(-1.0), Real39(0.5),
                                           make(-(std::int64_t{1} << 38), 255)}[i];
      clear_library_errors();
      compare(f.name, {PopDriver::real(x)}, theirs, ours, f.twin(x), true);
      if (HasFatalFailure()) return;
    }
    // The error paths (SQRT and ALOG of negatives, ALOG of 0) are part of the domain too.
    if (!f.negatives)
      for (int i = 0; i < 200; ++i) {
        const Real39 x = fln(spread(g, f.emin, f.emax, false));
        compare(f.name, {PopDriver::real(x)}, theirs, ours, f.twin(x), true);
        if (HasFatalFailure()) return;
      }
    const double t = median(theirs), o = median(ours);
    std::printf("%-5s %6zu identical   median 920 time per call 1965 %5.0f  ours %5.0f cycles  ratio %.3f\n", f.name,
                theirs.size(), t, o, o / t);
    EXPECT_NEAR(o / t, 1.0, 0.03) << f.name;
  }
}

// ABS and IABS take a real or an integer (ABS floats an integer, IABS fixes a real toward
// zero): 100,000 arguments each, half of each type, with 0, +-1, -2^23, +-(2^23 - 1),
// reals beyond the integer range, fractions and negatives among them.
TEST_F(OriginalLibrary, AbsAndIabsAreIdenticalAndAsFast) {
  std::mt19937_64 g(19650703);
  Gen words(19650704);
  const std::int32_t ints[] = {0, 1, -1, -8388608, 8388607, -8388607, 2, -2};
  const Real39 reals[] = {Real39(), Real39(1.0), Real39(-1.0), Real39(-8388608.0), Real39(8388607.5), Real39(-8388607.5),
                          Real39(8388608.0), Real39(-8388609.0), Real39(1e9), Real39(-1e9), Real39(0.5), Real39(-0.5),
                          Real39(-0.999), Real39(2.5), Real39(-2.5), Real39(-7.5), make(-(std::int64_t{1} << 38), 0),
                          make(-(std::int64_t{1} << 38), 24), make(-(std::int64_t{1} << 38), 255), make(1ll << 37, -256)};
  for (const char* f : {"ABS", "IABS"}) {
    std::vector<double> theirs, ours;
    auto one = [&](const PopDriver::Arg& a) {
      compare(f, {a}, theirs, ours, a.real ? abs(a.r) : Real39(), a.real && std::string(f) == "ABS");
    };
    for (const std::int32_t i : ints) {
      one(PopDriver::integer(i));
      if (HasFatalFailure()) return;
    }
    for (const Real39 x : reals) {
      one(PopDriver::real(x));
      if (HasFatalFailure()) return;
    }
    for (int i = 0; i < 50000; ++i) {
      one(PopDriver::integer(to_signed(words.word())));
      if (HasFatalFailure()) return;
      const Real39 x = i % 4 == 0 ? spread(g, -256, 255, true) : i % 4 == 1 ? spread(g, -4, 30, true) : words.real();
      one(PopDriver::real(x));
      if (HasFatalFailure()) return;
    }
    const double t = median(theirs), o = median(ours);
    std::printf("%-5s %6zu identical   median 920 time per call 1965 %5.0f  ours %5.0f cycles  ratio %.3f\n", f,
                theirs.size(), t, o, o / t);
    EXPECT_NEAR(o / t, 1.0, 0.03) << f;
  }
}

TEST_F(OriginalLibrary, PowerIsIdenticalAndAsFast) {
  std::mt19937_64 g(19650702);
  std::vector<double> theirs, ours;
  auto uni = [&](long double lo, long double hi) {
    return Real39::from_long_double(std::uniform_real_distribution<long double>(lo, hi)(g));
  };
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    Real39 x, y;
    switch (i % 8) {
      case 0: x = uni(0.001L, 1000), y = uni(-10, 10); break;
      case 1: x = spread(g, -256, 255, false), y = uni(-3, 3); break;
      case 2: x = uni(-50, 50), y = float_int(static_cast<std::int32_t>(g() % 41) - 20); break;  // X**I
      case 3: x = uni(-50, 50), y = uni(-4, 4); break;                                           // N**F
      case 4: x = uni(-1000, 1000), y = Real39(2.0); break;                                     // X**2
      case 5: x = (g() & 1) ? Real39() : uni(-2, 2), y = (g() % 3) ? uni(-3, 3) : ((g() & 1) ? Real39() : fln(Real39())); break;
      case 6: x = uni(1, 1e6L), y = uni(-60, 60); break;  // overflow and underflow in EXP
      default: x = uni(0.5L, 2), y = spread(g, -256, 30, true); break;
    }
    clear_library_errors();
    compare("POWER", {PopDriver::real(x), PopDriver::real(y)}, theirs, ours, pow(x, y), true);
    if (HasFatalFailure()) return;
  }
  // I**J.
  for (int i = 0; i < 4000; ++i) {
    std::int32_t a = static_cast<std::int32_t>(g() % 41) - 20, b = static_cast<std::int32_t>(g() % 31) - 10;
    if (i % 10 == 0) b = static_cast<std::int32_t>(g() % 40001) - 20000;
    if (i < 6) a = std::array<std::int32_t, 6>{0, 0, 0, 1, -1, -1}[i], b = std::array<std::int32_t, 6>{0, -3, 5, -7, -7, 8}[i];
    clear_library_errors();
    const std::int32_t want = ipow(a, b);
    compare("POWER", {PopDriver::integer(a), PopDriver::integer(b)}, theirs, ours, Real39(), false);
    if (HasFatalFailure()) return;
    ASSERT_EQ(original_->call("230SYS", {PopDriver::integer(a), PopDriver::integer(b)}).a, from_signed(want))
        << a << "**" << b << " (twin)";
  }
  const double t = median(theirs), o = median(ours);
  std::printf("**    %6zu identical   median 920 time per call 1965 %5.0f  ours %5.0f cycles  ratio %.3f\n",
              theirs.size(), t, o, o / t);
  EXPECT_NEAR(o / t, 1.0, 0.03);
}

// The errors as the 1965 system has them: the message, no halt (the library's BRM 0401),
// the value it then gives, no indicator; the same with our routines and in our run-time.
TEST_F(OriginalLibrary, ErrorsTypeTheSameAndGoOn) {
  struct Case {
    const char* f;
    std::vector<PopDriver::Arg> args;
    const char* typed;
  };
  const Case cases[] = {
      {"SQRT", {PopDriver::real(Real39(-4.0))}, "ERR SQRT   \r\n"},
      {"ALOG", {PopDriver::real(Real39())}, "ERR LOG    \r\n"},
      {"ALOG", {PopDriver::real(Real39(-0.5))}, "ERR LOG    \r\n"},
      {"EXP", {PopDriver::real(Real39(180.0))}, "ERR EXP    \r\n"},
      {"EXP", {PopDriver::real(Real39(-180.0))}, ""},
      {"POWER", {PopDriver::real(Real39()), PopDriver::real(fln(Real39()))}, "ERR 0**N   \r\n"},
      {"POWER", {PopDriver::real(Real39()), PopDriver::real(Real39(-1.5))}, "ERR 0**N   \r\n"},
      {"POWER", {PopDriver::real(Real39()), PopDriver::real(Real39(2.5))}, ""},
      {"POWER", {PopDriver::real(Real39(-2.0)), PopDriver::real(Real39(2.5))}, "ERR N**F   \r\n"},
      {"POWER", {PopDriver::real(Real39(10.0)), PopDriver::real(Real39(100.0))}, "ERR EXP    \r\n"},
      {"POWER", {PopDriver::real(Real39(10.0)), PopDriver::real(Real39(-100.0))}, ""},
      {"POWER", {PopDriver::integer(0), PopDriver::integer(0)}, "ERR 0**N   \r\n"},
      {"POWER", {PopDriver::integer(0), PopDriver::integer(-2)}, "ERR 0**N   \r\n"},
  };
  std::vector<double> t, o;
  for (const Case& c : cases) {
    const std::size_t p0 = original_->paper().size();
    const PopResult r = original_->call(std::string(c.f) == "POWER" ? "230SYS" : c.f, c.args);
    const std::string typed = original_->paper().substr(p0);
    EXPECT_EQ(typed, c.typed) << c.f;
    EXPECT_EQ(r.halt_at, PopDriver::kProgram + static_cast<Word>(c.args.size()) + 2) << c.f << ": no halt";
    EXPECT_FALSE(r.indicator) << c.f;
    compare(c.f, c.args, t, o, Real39(), false);
    if (HasFatalFailure()) return;
  }
}

// Original and our routines in one program: the 1965 230SYS calling our EXP and ALOG (it
// counts in X across the call of EXP: a negative base to an odd power comes out
// negative only if EXP keeps X), our 230SYS calling the 1965 EXP and ALOG, and our
// run-time (POPs, FFA, the typer) running the 1965 library's decks as our linker links
// them from flib_corrected.
TEST_F(OriginalLibrary, OriginalAndOurRoutinesMix) {
  OriginalSystem& o = *original_;
  // Our 230SYS with their EXP and ALOG.
  const auto ours_theirs = o.link_ours({test::assemble_unit("mathpow.s")}, 014000, {"EXP", "ALOG"});
  // Their 230SYS with our EXP and ALOG: its two BRMs to EXP and ALOG pointed at ours
  // (a copy of the deck's words, so that the original stays as loaded).
  const Word theirs = o.entry("230SYS"), copy = 014400;
  int patched = 0;
  for (Word k = 0; k < 0152; ++k) {
    Word w = o.cell(theirs + k);
    if ((w & 077740000) == 04300000 || (w & 077740000) == 044300000) {  // BRM, with the loader's mark
      const Word to = w & kAddrMask;
      if (to == o.entry("EXP")) w = 04300000 | ours_in_original_.at("EXP"), ++patched;
      else if (to == o.entry("ALOG")) w = 04300000 | ours_in_original_.at("ALOG"), ++patched;
    } else if ((w & kAddrMask) >= theirs && (w & kAddrMask) < theirs + 0152 && (w & 037700000) != 0) {
      w = (w & ~kAddrMask) | ((w & kAddrMask) - theirs + copy);  // the deck's own addresses, moved
    }
    o.cpu().memory().write(copy + k, w);
  }
  ASSERT_EQ(patched, 2) << "the 1965 230SYS's calls of ALOG and EXP";
  std::mt19937_64 g(1966);
  int negative_odd = 0;
  for (int i = 0; i < 3000; ++i) {
    const Real39 x = Real39::from_long_double(std::uniform_real_distribution<long double>(-30, 30)(g));
    const Real39 y = (i & 1) ? float_int(static_cast<std::int32_t>(g() % 15) - 7)
                             : Real39::from_long_double(std::uniform_real_distribution<long double>(-3, 3)(g));
    const std::vector<PopDriver::Arg> args = {PopDriver::real(x), PopDriver::real(y)};
    const PopResult want = o.call("230SYS", args);
    const PopResult a = o.call_at(ours_theirs.at("POWER"), args);
    const PopResult b = o.call_at(copy, args);
    ASSERT_EQ(octal_words(a.value), octal_words(want.value)) << "our 230SYS, their EXP/ALOG";
    ASSERT_EQ(octal_words(b.value), octal_words(want.value)) << "their 230SYS, our EXP/ALOG";
    ASSERT_EQ(a.x, want.x);
    ASSERT_EQ(b.x, want.x);
    if (x.negative() && (fix(y) & 1) && float_int(fix(y)) == y && want.value.negative()) ++negative_odd;
  }
  EXPECT_GT(negative_odd, 100) << "the X-carried sign of a negative base to an odd power";
  // Our run-time with the 1965 library's decks (flib_corrected) linked in.
  std::vector<std::uint8_t> bytes;
  {
    std::ifstream in(test::shared_dir() / "sds-software/decks/fortran/flib_corrected", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto deck = loader::read_standard_binary(bytes, "flib_corrected");
  ASSERT_TRUE(deck.errors.empty());
  std::vector<loader::ObjectUnit> lib;
  for (const auto& u : deck.units)
    for (const char* n : {"SQRT", "EXP", "ALOG", "COS", "ATAN", "230SYS"})
      if (u.name == n) lib.push_back(u);
  ASSERT_EQ(lib.size(), 6u);
  Harness mixed({"fp.s", "stmt.s"}, CpuConfig::sds920(), true, lib);
  for (int i = 0; i < 3000; ++i) {
    const Real39 x = spread(g, -30, 30, true), y = Real39::from_long_double(std::uniform_real_distribution<long double>(-3, 3)(g));
    for (const char* f : {"SQRT", "EXP", "ALOG", "SIN", "COS", "ATAN"}) {
      const Real39 v = std::string(f) == "SQRT" || std::string(f) == "ALOG" ? abs(x) : x;
      ASSERT_EQ(octal_words(mixed.call(f, {PopDriver::real(v)}).value), octal_words(own_->call(f, {PopDriver::real(v)}).value))
          << f << "(" << octal_words(v) << "): the 1965 deck in our run-time";
    }
    const Real39 b = abs(x);
    ASSERT_EQ(octal_words(mixed.call("230SYS", {PopDriver::real(b), PopDriver::real(y)}).value),
              octal_words(own_->call("POWER", {PopDriver::real(b), PopDriver::real(y)}).value))
        << "230SYS " << octal_words(b) << " " << octal_words(y);
  }
}

// The small decks of the 1965-66 library: IFIX (IFIX INT AINT), MOD, AMOD, DIM, IDIM,
// LOCF. 20,000 random arguments each over the whole domain (reals of every exponent, of
// the integer range and beyond it, integers of all 24 bits) and the edges: 0, +-1,
// -2^23, mixed signs, zero divisors.
TEST_F(OriginalLibrary, SmallDecksAreIdenticalAndAsFast) {
  std::mt19937_64 g(19650705);
  Gen words(19650706);
  const std::int32_t int_edges[] = {0, 1, -1, -8388608, 8388607, -8388607, 2, -2, 7, -7, 17, -17, 5, -5};
  const Real39 real_edges[] = {Real39(), Real39(1.0), Real39(-1.0), Real39(-8388608.0), Real39(8388607.5),
                               Real39(-8388607.5), Real39(8388608.0), Real39(-8388609.0), Real39(1e9), Real39(-1e9),
                               Real39(0.5), Real39(-0.5), Real39(-0.999), Real39(2.5), Real39(-2.5), Real39(7.5),
                               Real39(-7.5), make(-(std::int64_t{1} << 38), 0), make(-(std::int64_t{1} << 38), 24),
                               make(-(std::int64_t{1} << 38), 255), make(1ll << 37, -256), make((1ll << 38) - 1, 255)};
  auto real_arg = [&](int i) {
    return i % 3 == 0 ? spread(g, -256, 255, true) : i % 3 == 1 ? spread(g, -4, 30, true) : words.real();
  };
  auto int_arg = [&](int i) {
    return i % 2 == 0 ? to_signed(words.word()) : static_cast<std::int32_t>(g() % 2001) - 1000;
  };
  struct Deck {
    const char* name;
    int args;
    bool real;
  };
  const Deck decks[] = {{"IFIX", 1, true}, {"AINT", 1, true}, {"MOD", 2, false},
                        {"AMOD", 2, true}, {"DIM", 2, true},  {"IDIM", 2, false}};
  for (const Deck& d : decks) {
    std::vector<double> theirs, ours;
    auto one = [&](const std::vector<PopDriver::Arg>& a) {
      clear_library_errors();
      const std::string n = d.name;
      const Real39 twin = n == "AINT" ? aint(a[0].r) : n == "AMOD" ? amod(a[0].r, a[1].r) : n == "DIM" ? dim(a[0].r, a[1].r) : Real39();
      compare(d.name, a, theirs, ours, twin, n == "AINT" || n == "AMOD" || n == "DIM", n != "IDIM");
    };
    auto arg = [&](int i) { return d.real ? PopDriver::real(real_arg(i)) : PopDriver::integer(int_arg(i)); };
    std::vector<PopDriver::Arg> edges;
    if (d.real)
      for (const Real39 x : real_edges) edges.push_back(PopDriver::real(x));
    else
      for (const std::int32_t x : int_edges) edges.push_back(PopDriver::integer(x));
    for (const auto& x : edges) {
      if (d.args == 1) {
        one({x});
        if (HasFatalFailure()) return;
      } else {
        for (const auto& y : edges) {
          one({x, y});
          if (HasFatalFailure()) return;
        }
      }
    }
    for (int i = 0; i < 20000; ++i) {
      PopDriver::Arg x = arg(i), y = arg(i + 1);
      // Pairs of like size too (small quotients, differences that cancel), and now and
      // then a zero second argument.
      if (d.args == 2 && i % 4 == 1) y = d.real ? PopDriver::real(flm(x.r, spread(g, -3, 3, true))) : PopDriver::integer(int_arg(1));
      if (d.args == 2 && i % 97 == 0) y = d.real ? PopDriver::real(Real39()) : PopDriver::integer(0);
      one(d.args == 1 ? std::vector<PopDriver::Arg>{x} : std::vector<PopDriver::Arg>{x, y});
      if (HasFatalFailure()) return;
    }
    const double t = median(theirs), o = median(ours);
    std::printf("%-5s %6zu identical   median 920 time per call 1965 %5.0f  ours %5.0f cycles  ratio %.3f\n", d.name,
                theirs.size(), t, o, o / t);
    EXPECT_NEAR(o / t, 1.0, 0.03) << d.name;
  }
  // SIGN and ISIGN take reals or integers, in all four mixes.
  for (const char* f : {"SIGN", "ISIGN"}) {
    std::vector<double> theirs, ours;
    const std::string n = f;
    auto one = [&](const PopDriver::Arg& x, const PopDriver::Arg& y) {
      clear_library_errors();
      compare(f, {x, y}, theirs, ours, x.real && y.real ? sign(x.r, y.r) : Real39(), n == "SIGN" && x.real && y.real,
              n == "SIGN" || x.real);
    };
    std::vector<PopDriver::Arg> edges;
    for (const Real39 x : real_edges) edges.push_back(PopDriver::real(x));
    for (const std::int32_t x : int_edges) edges.push_back(PopDriver::integer(x));
    for (const auto& x : edges)
      for (const auto& y : edges) {
        one(x, y);
        if (HasFatalFailure()) return;
      }
    for (int i = 0; i < 20000; ++i) {
      const PopDriver::Arg x = i % 4 < 2 ? PopDriver::real(real_arg(i)) : PopDriver::integer(int_arg(i));
      const PopDriver::Arg y = i % 2 ? PopDriver::real(real_arg(i + 1)) : PopDriver::integer(int_arg(i + 1));
      one(x, y);
      if (HasFatalFailure()) return;
    }
    const double t = median(theirs), o = median(ours);
    std::printf("%-5s %6zu identical   median 920 time per call 1965 %5.0f  ours %5.0f cycles  ratio %.3f\n", f,
                theirs.size(), t, o, o / t);
    EXPECT_NEAR(o / t, 1.0, 0.03) << f;
  }
  // LOCF: the address of a real or an integer actual, whatever X the caller has.
  std::vector<double> theirs, ours;
  for (int i = 0; i < 200; ++i) {
    const std::vector<PopDriver::Arg> a = {i % 2 ? PopDriver::real(real_arg(i)) : PopDriver::integer(int_arg(i))};
    compare("LOCF", a, theirs, ours, Real39(), false, false);
    if (HasFatalFailure()) return;
  }
  std::printf("LOCF  %6zu identical   median 920 time per call 1965 %5.0f  ours %5.0f cycles\n", theirs.size(),
              median(theirs), median(ours));
  EXPECT_NEAR(median(ours) / median(theirs), 1.0, 0.03) << "LOCF";
}

}  // namespace
}  // namespace sds::fortran

namespace sds::fortran {
namespace {

// ------------------------------------------------------------------ the callee's dummies
// A CALL as compiled code makes it, run in both systems: XFA/FFA then XNA/FNA for the
// actuals (each maybe indexed: an array element), BRM to a subprogram whose prologue is
// BRM* 0201 and one XSD/FSD per dummy (0100/0101), then BRM* 0202 (or a HLT right after
// the last dummy, to see A and B as FSD/XSD leave them). Compared: A, B, X, OV, the two
// words of every slot, 015 and 016 (from the table base 071), what is typed, where a
// wrong-type dummy halts (the ERR ARGM halt, RUN goes on), and the 920 time of the whole.
struct Dummies {
  Word a = 0, b = 0, x = 0;
  bool ov = false;
  std::vector<Word> words;  // slots, then 015 and 016 less (071)
  std::string typed;
  std::vector<Word> halts;  // P at every halt, the last the program's own
  Cycle cycles = 0;
};

struct CallShape {
  std::vector<bool> real;     // the actuals' types
  std::vector<bool> dummy;    // the dummies' types
  std::vector<bool> index;    // the actual indexed by X (an array element)
  Word x = 0;                 // X at the call
  bool check = true;          // BRM* 0202 at the end
};

Dummies run_call(Machine& m, const std::function<std::string()>& paper, const CallShape& c) {
  auto& mem = m.cpu().memory();
  const Word prog = PopDriver::kProgram, sub = prog + 040, cells = PopDriver::kOperand, slots = cells + 0100;
  auto pop = [](const char* n) { return abi::find_pop(n)->code << 15; };
  Word at = prog;
  for (std::size_t k = 0; k < c.real.size(); ++k) {
    // an indexed actual (an array element): the POP word's address is the cell less X
    // (doubled for a REAL), so that the element is the actual's own cell
    const Word cell = cells + 2 * static_cast<Word>(k), step = c.real[k] ? 2 : 1;
    const char* n = k == 0 ? (c.real[k] ? "FFA" : "XFA") : (c.real[k] ? "FNA" : "XNA");
    mem.write(at++, pop(n) | (c.index[k] ? kIndexBit | ((cell - step * c.x) & kAddrMask) : cell));
  }
  mem.write(at++, 04300000 | (sub & kAddrMask));
  mem.write(at, 0);
  Word s = sub;
  mem.write(s++, 0);
  mem.write(s++, 04340000 | 0201);
  for (std::size_t k = 0; k < c.dummy.size(); ++k) {
    mem.write(s++, pop(c.dummy[k] ? "FSD" : "XSD") | (slots + 2 * static_cast<Word>(k)));
    mem.write(slots + 2 * k, 0);
    mem.write(slots + 2 * k + 1, 0);
  }
  if (c.check) mem.write(s++, 04340000 | 0202);
  mem.write(s, 0);
  mem.write(abi::kOverflowFlag, 0);
  Registers& r = m.cpu().regs();
  r.a = r.b = 0;
  r.x = c.x;
  r.p = prog;
  r.ov = false;
  const std::size_t p0 = paper().size();
  Dummies out;
  const Cycle c0 = m.cpu().cycles();
  for (int n = 0; n < 4; ++n) {
    const Stop st = m.run(0, 100000);
    EXPECT_EQ(st.reason, StopReason::Halt);
    out.halts.push_back(r.p);
    if (r.p == s + 1 || st.reason != StopReason::Halt) break;
  }
  out.cycles = m.cpu().cycles() - c0 - out.halts.size();
  // after 201SYS or 202SYS, A holds the table pointer 016: it is compared from the table
  // base too (the two systems' tables lie at different places: (071) is 0300 in ours)
  out.a = c.check || c.dummy.empty() ? (r.a - mem.read(071)) & kWordMask : r.a;
  out.b = r.b, out.x = r.x, out.ov = r.ov;
  for (std::size_t k = 0; k < 2 * c.dummy.size(); ++k) out.words.push_back(mem.read(slots + static_cast<Word>(k)));
  out.words.push_back((mem.read(015) - mem.read(071)) & kWordMask);
  out.words.push_back((mem.read(016) - mem.read(071)) & kWordMask);
  out.typed = paper().substr(p0);
  return out;
}

// Everything but the time, for one comparison that shows all of it.
std::string show(const Dummies& d) {
  std::string s = "A " + octal(d.a) + " B " + octal(d.b) + " X " + octal(d.x) + (d.ov ? " OV" : "") + " words";
  for (Word w : d.words) s += " " + octal(w);
  s += " halts";
  for (Word h : d.halts) s += " " + octal(h);
  return s + " typed \"" + d.typed + "\"";
}

TEST_F(OriginalLibrary, DummiesAreIdenticalAndAsFast) {
  std::mt19937_64 g(19630100);
  Harness& ours = *own_;
  OriginalSystem& theirs = *original_;
  std::vector<double> t_fsd, o_fsd, t_xsd, o_xsd;
  int identical = 0, wrong = 0, argn = 0, calls = 0;
  const int n = 100000;
  for (int i = 0; i < n + 64; ++i) {
    CallShape c;
    const unsigned nargs = i < 64 ? 1 + i % 4 : 1 + static_cast<unsigned>(g() % (g() % 4 == 0 ? 8 : 3));
    for (unsigned k = 0; k < nargs; ++k) {
      const bool real = i < 64 ? ((i >> (k + 2)) & 1) != 0 : (g() & 1) != 0;
      c.real.push_back(real);
      c.index.push_back(g() % 4 == 0);
      // one call in 200 with a dummy of the other type (ERR ARGM)
      c.dummy.push_back(g() % 200 == 0 ? !real : real);
    }
    // X at the call: any word, or a small one (then some actuals are indexed by it)
    c.x = i % 3 == 0 ? static_cast<Word>(g() & kWordMask) : static_cast<Word>(g() % 16);
    if (c.x >= 16) c.index.assign(nargs, false);
    // one call in 50 with a dummy more or less than the actuals (202SYS: ERR ARGN; an
    // XSD/FSD beyond the actuals takes the table word there), one in 100 without actuals
    // (no XFA/FFA: the table pointers as the previous call left them)
    if (const unsigned r = static_cast<unsigned>(g() % 100); r < 2) {
      c.dummy.push_back(g() & 1);
    } else if (r < 4 && nargs > 1) {
      c.dummy.pop_back();
    } else if (r == 4) {
      c.real.clear(), c.index.clear();
      c.dummy.resize(g() % 2);
    }
    c.check = g() % 4 != 0;
    const Dummies a = run_call(theirs.machine(), [&] { return theirs.paper(); }, c);
    const Dummies b = run_call(ours.machine(), [&] { return ours.paper(); }, c);
    ++calls;
    std::string what = "X " + octal(c.x) + " actuals";
    for (std::size_t k = 0; k < c.real.size(); ++k) what += std::string(c.real[k] ? " R" : " I") + (c.index[k] ? "(X)" : "");
    what += " dummies";
    for (const bool d : c.dummy) what += d ? " R" : " I";
    if (!c.check) what += " no 202SYS";
    ASSERT_EQ(show(b), show(a)) << what << " (ours = 1963/1965)";
    ++identical;
    if (a.typed.find("ARGN") != std::string::npos) ++argn;
    if (a.halts.size() > 1) ++wrong;
    // the time of a call that types is the message typer's and the typewriter's (the
    // typer is this project's: fortran/runtime/README.md)
    if (!a.typed.empty()) continue;
    ASSERT_EQ(b.cycles, a.cycles) << what << ": cycles";
    if (c.real.size() == 1 && c.dummy.size() == 1 && c.check) (c.real[0] ? t_fsd : t_xsd).push_back(static_cast<double>(a.cycles)),
        (c.real[0] ? o_fsd : o_xsd).push_back(static_cast<double>(b.cycles));
  }
  std::printf("FSD/XSD %d calls identical of %d (%d with a wrong-type dummy, %d ERR ARGN)   one argument "
              "with 202SYS: FSD 1965 %.0f ours %.0f cycles, XSD 1965 %.0f ours %.0f\n",
              identical, calls, wrong, argn, median(t_fsd), median(o_fsd), median(t_xsd), median(o_xsd));
  EXPECT_GT(wrong, 100);
  EXPECT_GT(argn, 100);
  EXPECT_NEAR(median(o_fsd) / median(t_fsd), 1.0, 0.03);
  EXPECT_NEAR(median(o_xsd) / median(t_xsd), 1.0, 0.03);
}

}  // namespace
}  // namespace sds::fortran
