// float39.cpp — the FORTRAN II REAL arithmetic, conversions and library functions; the
// algorithms are stated in float39.h; the POPs and library functions are those of the
// 1963 run-time and the 1965-66 library (fortran/runtime/fp.s, math*.s), the conversions
// this project's (conv.s).
//
//   flm(Real39(1.5), Real39(2.5)) == Real39(3.75)   // exact: no bits lost
//   fld(Real39(1.0), Real39(3.0)).words() == {025252777, 025252525}  (truncated 1/3)
//
// Known inaccuracies: see float39.h.
#include "fortran/float39.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "emulator/arith.h"

namespace sds::fortran {
namespace {

using i64 = std::int64_t;
constexpr i64 kF1 = i64{1} << 38;   // fraction 1.0 in units 2^-38
constexpr i64 kFHalf = i64{1} << 37;
constexpr i64 kAbSign = i64{1} << 47, kAbMod = i64{1} << 48;
constexpr int kExpMax = 255, kExpMin = -256;

thread_local bool g_overflow = false;

Real39 pack(i64 f, int e) {
  const std::uint64_t u = static_cast<std::uint64_t>(f) & ((std::uint64_t{1} << 39) - 1);
  return Real39::from_words(static_cast<Word39>(((u & 077777) << 9) | (static_cast<unsigned>(e) & 0777)),
                            static_cast<Word39>(u >> 15));
}

// ---- The registers as the POPs see them ----------------------------------------------
// A:B as one signed 48-bit integer (A the high word), and back.
i64 ab(Word a, Word b) {
  const i64 v = (static_cast<i64>(a & kWordMask) << 24) | (b & kWordMask);
  return v >= kAbSign ? v - kAbMod : v;
}
Word high_word(i64 p) { return static_cast<Word>((p >> 24) & kWordMask); }
Word low_word(i64 p) { return static_cast<Word>(p & kWordMask); }
// A 9-bit exponent field as a number (-256..255), as STE puts it into X.
int exponent_field(Word w) {
  const int e = static_cast<int>(w & 0777);
  return (e & 0400) ? e - 01000 : e;
}
// x's fraction as the A:B image with the exponent field cleared (fraction * 2^9).
i64 image(Real39 x) { return ab(x.hi(), x.lo() & ~Word{0777}); }

// NOD n: shift A:B left while bits 0 and 1 agree, at most n places; e counts the shifts.
i64 nod(i64 p, int n, int& e) {
  for (; n > 0 && p >= -(kAbSign >> 1) && p < (kAbSign >> 1); --n) p *= 2, --e;
  return p;
}

// LDE: the exponent's low 9 bits replace B's; the fraction bits below 2^-38 are dropped.
Real39 load_exponent(i64 p, int e) {
  return Real39::from_words((low_word(p) & ~Word{0777}) | (static_cast<Word>(e) & 0777), high_word(p));
}

// OVERFLOW (RT63 0562): indicator 017 set; the largest magnitude of the sign in A:
// +(1 - 2^-38) * 2^255, or a fraction of -1.0 * 2^255.
Real39 overflow_result(bool neg) {
  g_overflow = true;
  return neg ? Real39::from_words(0377, 040000000) : Real39::from_words(077777377, 037777777);
}

// An exponent outside -256..255 (RT63 0506): its low 9 bits are stored as usual (LDE),
// and the exit looks at them again: a field of -256..-2 is an overflow, any other value
// (an underflow, or an overflow so large that the field wrapped past -1) gives 0.
Real39 out_of_range(i64 p, int e) {
  if (exponent_field(static_cast<Word>(e)) <= -2) return overflow_result(p < 0);
  return {};
}

// The end of FLM, FLD, FLN (RT63 0730): NOD 4, the exponent range, LDE.
Real39 finish4(i64 p, int e) {
  p = nod(p, 4, e);
  if (e > kExpMax || e < kExpMin) return out_of_range(p, e);
  return load_exponent(p, e);
}

// The end of FLA and FLS (RT63 0475): s is the exact sum of the two aligned images. A sum
// that overflowed 48 bits (OV after ADC/SUC) is halved with its true sign, e + 1, and not
// normalised further; otherwise NOD up to 38 places (zero gets exponent 0).
Real39 fadd_end(i64 s, int e) {
  if (s >= kAbSign || s < -kAbSign) {
    s >>= 1;
    ++e;
    if (e > kExpMax) return out_of_range(s, e);
    return load_exponent(s, e);
  }
  s = nod(s, 38, e);
  if (high_word(s) == 0) e = 0;
  if (e < kExpMin) return out_of_range(s, e);
  return load_exponent(s, e);
}

// The image of the operand with the smaller exponent, shifted right d places (RSH: a
// difference of 64 or more counts 39) with the bits below 2^-38 cleared (truncation
// towards minus infinity).
i64 align(i64 p, int d) {
  const int k = d < 64 ? d : 39;
  const i64 r = k >= 48 ? (p < 0 ? -1 : 0) : p >> k;
  return r & ~i64{0777};
}

// FLA and FLS (RT63 0423, 0571): x = A:B, y = the operand. A zero is recognised by its
// high word alone.
Real39 fadd(Real39 x, Real39 y, bool sub) {
  if (y.hi() == 0) return fadd_end(image(x), x.exponent());
  if (x.hi() == 0) return fadd_end(sub ? -image(y) : image(y), y.exponent());
  const int d = y.exponent() - x.exponent();
  if (d >= 0) {
    const i64 xs = align(image(x), d);
    return fadd_end(sub ? xs - image(y) : xs + image(y), y.exponent());
  }
  const i64 ys = align(image(y), -d);
  return fadd_end(sub ? image(x) - ys : image(x) + ys, x.exponent());
}

// The low fraction bits of a word pair (B with its exponent field cleared) shifted right
// 2, logically: a positive word below 2^22 that MUL can take ("FORCE +").
Word low_forced(Real39 x) { return (x.lo() & ~Word{0777}) >> 2; }

}  // namespace

std::int64_t Real39::fraction() const {
  std::int64_t f = (static_cast<std::int64_t>(hi_) << 15) | (lo_ >> 9);
  if (f & (std::int64_t{1} << 38)) f -= std::int64_t{1} << 39;
  return f;
}

int Real39::exponent() const { return exponent_field(lo_); }

long double Real39::to_long_double() const {
  if (is_zero()) return 0.0L;
  return std::ldexp(static_cast<long double>(fraction()), exponent() - 38);
}

Real39 Real39::from_long_double(long double v) {
  if (v == 0 || std::isnan(v)) return {};
  const bool neg = v < 0;
  int e = 0;
  const long double m = std::frexp(neg ? -v : v, &e);  // [0.5, 1)
  if (std::isinf(v) || e > kExpMax) {
    g_overflow = true;
    return pack(neg ? -(kF1 - 1) : kF1 - 1, kExpMax);
  }
  if (e < kExpMin) return {};
  std::int64_t f = static_cast<std::int64_t>(std::floor(std::ldexp(m, 38)));
  if (neg) f = -f;
  if (f == -kF1) f = -kFHalf, ++e;
  return pack(f, e);
}

Real39::Real39(double v) : Real39(from_long_double(v)) {}
Real39::Real39(int v) : Real39(float_int(v)) {}

bool overflow_indicator() { return g_overflow; }
void clear_overflow_indicator() { g_overflow = false; }
void set_overflow_indicator() { g_overflow = true; }

// FLN (RT63 0714): the 39-bit negation. A low fraction of zero negates the high word
// alone; if that gives +-0.5 or -1.0 the result goes through the common end, so that
// -(-1.0 * 2^e) = 0.5 * 2^(e+1) (overflow at e = 255).
Real39 fln(Real39 x) {
  const Word xl = x.lo();
  if ((xl & ~Word{0777}) == 0) {
    const Word a = negate(x.hi());
    if (a == 0 || (a & 017777777) != 0) return Real39::from_words(xl, a);
    int e = x.exponent();
    if (a == 040000000) return finish4(ab(020000000, 0), e + 1);  // RCY 1
    return finish4(ab(a, 0), e);
  }
  return Real39::from_words((negate(xl & ~Word{0777}) & ~Word{0777}) | (xl & 0777), ~x.hi() & kWordMask);
}

Real39 fla(Real39 x, Real39 y) { return fadd(x, y, false); }
Real39 fls(Real39 x, Real39 y) { return fadd(x, y, true); }

// FLM (RT63 0600): P = MUL(XH, YH) + 4 * (A(MUL(XL', YH)) + A(MUL(YL', XH))), the low
// halves forced positive (low_forced); their product is dropped, each MUL's own high
// word floored. Exponent ex + ey; NOD 4. A product whose high word is 0 or -1.0 with no
// low fraction bits is not normalised: 0 is returned as it is, -1.0 (only (-1) * (-1))
// rotated right once.
Real39 flm(Real39 x, Real39 y) {
  const Word xh = x.hi(), yh = y.hi();
  const Word cross = (multiply(low_forced(x), yh).a + multiply(low_forced(y), xh).a) & kWordMask;
  const AB s4 = multiply(cross, 2), hh = multiply(xh, yh);
  const std::uint32_t lo = hh.b + s4.b;  // ADD: the carry goes to ADC
  const Word b = lo & kWordMask, a = (hh.a + s4.a + (lo >> 24)) & kWordMask;
  int e = x.exponent() + y.exponent();
  if ((a & 037777777) == 0 && (b & ~Word{0777}) == 0) {
    if (a != 040000000) return Real39::from_words(b, a);
    return finish4(ab(020000000 | ((b & 1) << 23), b >> 1), e + 1);  // RCY 1
  }
  return finish4(ab(a, b), e);
}

// FLD (RT63 0647): Q, R = DIV((XH:XL') / 4, YH) (a DIV overflow, y = 0 among them, is
// OVERFLOW with the quotient's sign); q2 = DIV(R/2 - Q*ML, YH) where the product is
// double length (ML = YL' / 4, forced positive); the quotient Q*2^24 + 4*q2 with the
// exponent ex - ey + 2; NOD 4.
Real39 fld(Real39 x, Real39 y) {
  const Word xh = x.hi(), yh = y.hi();
  const i64 n = ab(xh, x.lo() & ~Word{0777}) >> 2;
  const AB q = divide(high_word(n), low_word(n), yh);
  if (q.overflow) return overflow_result(((xh ^ yh) & kSign) != 0);
  const Word r2 = high_word(ab(q.b, 0) >> 1);
  const AB m = multiply(negate(low_forced(y)), q.a);
  const AB q2 = divide((m.a + r2) & kWordMask, m.b, yh);
  const AB f = multiply(q2.a, 2);
  const Word a = (q.a + f.a) & kWordMask;
  if (a == 0) return Real39::from_words(f.b, a);
  return finish4(ab(a, f.b), x.exponent() - y.exponent() + 2);
}

// FLOAT (RT63's subroutine at 01075): A:B = i:0, NOD up to 23 places from exponent 23.
// Exact; -2^k gives a fraction of -1.0.
Real39 float_int(std::int32_t i) {
  int e = 23;
  const i64 p = nod(ab(from_signed(i), 0), 23, e);
  return load_exponent(p, e);
}

// FIX (RT63's subroutine at 01031): the magnitude (FLN if negative) shifted right 23 - e
// places, the sign put back. An exponent below 0 or from 24 up gives 0 (the shift count
// wraps to 48 or more; the 1963 code has no overflow test here).
std::int32_t fix(Real39 x) {
  const bool neg = x.negative();
  const Real39 m = neg ? fln(x) : x;
  if ((m.lo() & 0700) != 0) return 0;  // e < 0 or e >= 64
  const int count = (23 - exponent_field(m.lo())) & 0777;
  const i64 p = ab(m.hi(), m.lo() & ~Word{0777});
  const Word a = count >= 48 ? (p < 0 ? kWordMask : 0) : high_word(p >> count);
  return to_signed(neg ? negate(a) : a);
}

Real39 scale(Real39 x, int n) {
  if (x.is_zero()) return x;
  const int e = x.exponent() + n;
  if (e > kExpMax) return overflow_result(x.negative());
  if (e < kExpMin) return {};
  return pack(x.fraction(), e);
}

namespace {
#include "fortran/float39_constants.inc"
}  // namespace

// ---------------------------------------------------------------------------------------
// Powers of ten: the FLM product of 10^(2^k) over the bits of n, low bits first.
std::optional<Real39> power_of_ten(int n) {
  static constexpr std::array<Real39, 7> kTable = {kTen1, kTen2, kTen4, kTen8, kTen16, kTen32, kTen64};
  if (n < 0 || n > 127) return std::nullopt;
  Real39 r = kOne;
  for (int k = 0; k < 7; ++k)
    if (n & (1 << k)) r = flm(r, kTable[k]);
  return r;
}

// ---------------------------------------------------------------------------------------
// Library functions: the 1965-66 library's decks, step for step.

// ---- The 920's registers, for the 1965 library's fixed-point routines -----------------
// Each member is one instruction as the emulated 920 executes it (emulator/cpu.cpp,
// arith.h): ADD/SUB put their carry into bit 0 of X and ADC/SUC take it from there, OV
// is sticky (ADC/SUC clear it first, OVT tests and clears it). The twins of the library
// routines below are written step for step with it, as fortran/runtime/math*.s are.
namespace {
struct Regs {
  Word a = 0, b = 0, x = 0;
  bool ov = false;

  static bool overflowed(Word s1, Word s2, Word sum) { return ((~(s1 ^ s2) & (s1 ^ sum)) & kSign) != 0; }
  void sum(Word m, std::uint32_t carry_in, bool with_carry) {
    if (with_carry) ov = false;
    const std::uint32_t t = a + m + carry_in;
    const Word s = t & kWordMask;
    if (overflowed(a, m, s)) ov = true;
    x = t > kWordMask ? (x | kSign) : (x & ~kSign);
    a = s;
  }
  Word carry() const { return (x & kSign) ? 1 : 0; }
  void add(Word m) { sum(m, 0, false); }
  void sub(Word m) { sum(~m & kWordMask, 1, false); }
  void adc(Word m) { sum(m, carry(), true); }
  void suc(Word m) { sum(~m & kWordMask, carry(), true); }
  // ADM: the memory cell m += A.
  void adm(Word& m) {
    const Word t = (m + a) & kWordMask;
    if (overflowed(m, a, t)) ov = true;
    m = t;
  }
  void mul(Word m) {
    const AB r = multiply(a, m);
    a = r.a, b = r.b;
    if (r.overflow) ov = true;
  }
  void div(Word m) {
    const AB r = divide(a, b, m);
    a = r.a, b = r.b;
    if (r.overflow) ov = true;
  }
  std::uint64_t ab() const { return (std::uint64_t{a} << 24) | b; }
  void set_ab(std::uint64_t v) {
    a = static_cast<Word>((v >> 24) & kWordMask);
    b = static_cast<Word>(v & kWordMask);
  }
  static constexpr std::uint64_t kMask48 = (std::uint64_t{1} << 48) - 1;
  void rsh(unsigned n) {
    const std::uint64_t v = ab();
    const bool neg = (v >> 47) & 1;
    set_ab(n >= 48 ? (neg ? kMask48 : 0) : n ? ((v >> n) | (neg ? (kMask48 << (48 - n)) : 0)) & kMask48 : v);
  }
  void lrsh(unsigned n) { set_ab(n >= 48 ? 0 : ab() >> n); }
  void rcy(unsigned n) {
    n %= 48;
    if (n) set_ab(((ab() >> n) | (ab() << (48 - n))) & kMask48);
  }
  void lcy(unsigned n) {
    n %= 48;
    if (n) set_ab(((ab() << n) | (ab() >> (48 - n))) & kMask48);
  }
  void lsh(unsigned n) {
    std::uint64_t v = ab();
    if (n > 48) n = 48;
    if (n) {
      const std::uint64_t lost = n == 48 ? v : v >> (47 - n);
      const std::uint64_t width = n == 48 ? kMask48 : ((std::uint64_t{1} << (n + 1)) - 1);
      if (n == 48 ? v != 0 : (lost != 0 && lost != width)) ov = true;
      v = n == 48 ? 0 : (v << n) & kMask48;
    }
    set_ab(v);
  }
  // NOD n: shift left while bits 0 and 1 agree, at most n places; X counts down.
  void nod(unsigned n) {
    std::uint64_t v = ab();
    unsigned done = 0;
    while (done < n && !(((v >> 47) ^ (v >> 46)) & 1)) v = (v << 1) & kMask48, ++done;
    set_ab(v);
    x = (x - done) & kWordMask;
  }
  // RCH f (the register-change micro-operations of sds920.md §4.9; tag = the index bit).
  void rch(Word f, bool tag = false) {
    const Word a0 = a, b0 = b, x0 = x;
    const bool exp_only = f & 0100;
    if (f & (01 | 010 | 0200 | 01000)) {
      const Word n = ((f & 01000) ? negate(a0) : 0) | ((f & 0200) ? x0 : 0) | ((f & 010) ? b0 : 0);
      a = exp_only ? ((a0 & ~Word{0777}) | (n & 0777)) : n;
    }
    if (f & (02 | 04 | 040)) {
      const Word n = ((f & 040) ? x0 : 0) | ((f & 04) ? a0 : 0);
      b = exp_only ? ((b0 & ~Word{0777}) | (n & 0777)) : n;
    }
    if (tag || (f & (0400 | 020))) {
      const Word n = ((f & 0400) ? a0 : 0) | ((f & 020) ? b0 : 0);
      x = exp_only ? (from_signed(exponent_field(n))) : n;
    }
  }
  void xab() { std::swap(a, b); }
  void xxa() { std::swap(a, x); }
  void cna() { a = negate(a); }
  void ste() { rch(0122); }  // X = B's exponent field, cleared in B
  void lde() { rch(0140); }  // B's exponent field = X's low 9 bits
  void eax(Word ea) { x = (x & ~kAddrMask) | (ea & kAddrMask); }
  // BRX: X + 1; true (the branch) when bit 9 of the new X is set.
  bool brx() {
    x = (x + 1) & kWordMask;
    return (x & 040000) != 0;
  }
  // OVT: true (the skip) when OV was off; OV is off after it.
  bool ovt() {
    const bool was = ov;
    ov = false;
    return !was;
  }
  // SKG: signed A > M.
  bool gt(Word m) const { return to_signed(a) > to_signed(m); }
  Real39 real() const { return Real39::from_words(b, a); }
  void load(Real39 v) { a = v.hi(), b = v.lo(); }
};

// The library's error messages: the run-time types ERR and the code and goes on.
thread_local std::string g_library_errors;
void library_error(const char* code) {
  if (!g_library_errors.empty()) g_library_errors += ' ';
  g_library_errors += code;
}
}  // namespace

const std::string& library_errors() { return g_library_errors; }
void clear_library_errors() { g_library_errors.clear(); }

// SQRT (the 1965-66 library's SQRT deck; fortran/runtime/mathsqrt.s): x = f * 2^e. A first
// approximation y0 ~ sqrt(f)/2 (for an odd e, sqrt(f/2)/2) is a cubic in x's high word,
// one of eight: e even or odd, and the quarter of [0.5, 1) that fraction bits 2 and 3
// select (the index (e & 1) * 16 + those bits: four tables of 20 words, interleaved).
// One Newton step y0 + (x/4)/y0 (x/8 for an odd e) with a two-word quotient (two DIVs)
// gives sqrt(f) or sqrt(f/2); the exponent is (e + 1)/2, floored. The dividend keeps x's
// exponent bits at its foot, as the registers hold it. 0 gives x's words back; a
// negative x types ERR SQRT and gives SQRT(-x).
Real39 sqrt(Real39 x) {
  static constexpr Word kT[32] = {  // c0[i], c1[i], c2[i], c3[i] at 4k + i, i = 0..3 and 16..19
      003571347, 004105632, 004377337, 004653532, 024035556, 022100301, 020524702, 017404074,
      064040313, 067137522, 071114033, 072364432, 004201570, 002442454, 001540204, 001133522,
      002511007, 002731406, 003134614, 003326443, 016135622, 014642160, 013621520, 012756406,
      067436343, 071611227, 073117403, 074060542, 003003710, 001641433, 001143077, 000652664};
  Regs r;
  r.load(x);
  if (r.a == 0) return r.real();
  if (r.a & kSign) {
    library_error("SQRT");
    r.load(fln(r.real()));
  }
  const Word xh = r.a, xl = r.b;
  r.rch(0414);  // A = XL, B = XH, X = XH
  r.lcy(4);
  const Word i = r.a & 023;  // e & 1 in bit 020, fraction bits 2 and 3
  r.a = xh;
  r.mul(kT[12 + i]);
  r.add(kT[8 + i]);
  r.mul(xh);
  r.add(kT[4 + i]);
  r.mul(xh);
  r.add(kT[i]);
  const Word y0 = r.a;
  r.a = xl;
  r.x = from_signed(exponent_field(xl));  // RCH 0500
  r.brx();
  r.xxa();
  r.rsh(1);  // (e + 1) / 2
  r.b = xh;
  r.rch(0450);  // A:B = XH:XL, X = the result's exponent
  if (r.b & 1) r.rsh(1);
  r.rsh(2);
  r.div(y0);
  const Word q = r.a;
  r.rch(012);  // BAC
  r.div(y0);
  r.mul(1);
  r.add(q);
  r.add(y0);
  r.lde();
  return r.real();
}

namespace {
// DPM on the registers (fortran/runtime/fp.s DPMH, the 1963 run-time's): A:B times the
// operand (low word mlo, high mhi) as 48-bit fractions, the high 48 bits; X kept; OV as
// a POP leaves it (set if it was, or if the last ADC overflowed).
void dpm(Regs& r, Word mlo, Word mhi) {
  const bool ov0 = r.ov;
  const Word x0 = r.x;
  r.ov = false;
  Word ah = r.a;
  r.rch(012);  // BAC
  r.rcy(2);
  r.mul(mhi);
  Word cross = r.a;
  r.a = mlo;
  r.lrsh(2);
  r.mul(ah);
  r.add(cross);
  r.mul(2);
  cross = r.b;
  std::swap(r.a, ah);  // XMA
  r.mul(mhi);
  r.xab();
  r.add(cross);
  r.xab();
  r.adc(ah);
  r.x = x0;
  r.ov = r.ov || ov0;
}
}  // namespace

std::array<Word39, 2> dpm(Word39 a, Word39 b, Word39 mlo, Word39 mhi) {
  Regs r;
  r.a = a & kWordMask, r.b = b & kWordMask;
  dpm(r, mlo & kWordMask, mhi & kWordMask);
  return {r.a, r.b};
}


// EXP (the 1965-66 library's EXP deck; fortran/runtime/mathexp.s): exp(x) = 2^(x log2 e).
// y = x's fraction * (log2 e)/2 by DPM; with s = e + 2 (at most 16) y * 2^s splits into
// the integer part N and the fraction F in [0, 1) (for e < -2, F = y shifted right, N = 0
// or -1). 2^F by multiplicative normalisation: P = 1/2; for k = 1..17, if F > log2(1 +
// 2^-k) (high words compared), F -= it (double length) and P += P * 2^-k; then
// P * (1/2 + F * ln2/2) (DPM twice) is 2^F/4, with the exponent N + 2, NOD 2. Out of range:
// an overflow types ERR EXP and gives the largest value (no indicator); an underflow 0.
Real39 exp(Real39 x) {
  // kTH[0..1]: (log2 e)/2 as a DPM operand (low, high); kTH[k + 1], kTL[k]: log2(1 + 2^-k),
  // k = 1..17, high and low words.
  static constexpr Word kTH[19] = {062453407, 013425216, 022560015, 012232360, 05340032, 02630773, 01327264,
                                   0556362,   0267745,   0134116,   056076,    027044,  013423,   05612,
                                   02705,     01342,     0561,      0270,      0134};
  static constexpr Word kTL[18] = {0,         07176750,  045715062, 016375721, 037262205, 067261667,
                                   064134120, 02667347,  010666317, 03776033,  062467170, 065427550,
                                   021660521, 016542177, 050623543, 024602400, 052357324, 025203177};
  Regs r;
  r.load(x);
  r.ste();
  Word yh = r.x;
  dpm(r, kTH[0], kTH[1]);
  std::swap(r.a, yh);  // A = e
  r.add(2);
  r.x = yh;
  Word n = 0, fh = 0, fl = 0;
  if (!r.gt(kWordMask)) {  // e < -2: F = y shifted right up to 47 places
    if (!r.gt(077777721)) r.a = 077777721;
    r.cna();
    r.xxa();
    r.rsh(r.x & 0777);
    fl = r.b;
    r.b = (r.a & kSign) ? kWordMask : 0;
    n = r.b;
    r.a &= 037777777;
  } else {
    if (r.gt(020)) r.a = 020;
    r.xxa();  // X = s
    fh = r.a, fl = r.b;
    r.mul(1);
    r.lsh(r.x & 0777);
    n = r.a;
    r.a = fh, r.b = fl;
    r.lsh(r.x & 0777);
    r.ov = false;  // ROV
    r.a &= 037777777;
    fl = r.b;
  }
  fh = r.a;
  Word ph = 020000000, pl = 0, count = 020;
  r.x = 040001;
  r.a = fh, r.b = fl;
  for (;;) {
    const Word k = r.x & kAddrMask;
    if (r.gt(kTH[k + 1])) {
      r.xab();
      r.sub(kTL[k]);
      r.xab();
      r.suc(kTH[k + 1]);
      fh = r.a, fl = r.b;
      r.a = ph, r.b = pl;
      r.rsh(r.x & 0777);
      r.xab();
      r.add(pl);
      r.xab();
      r.adc(ph);
      ph = r.a, pl = r.b;
      r.a = fh, r.b = fl;
    }
    count = (count + kWordMask) & kWordMask;  // SKR
    if (count & kSign) break;
    r.brx();
  }
  dpm(r, 077374550, 013056205);  // F * ln2/2
  r.add(020000000);
  dpm(r, pl, ph);
  std::swap(r.a, n);  // A = N
  r.add(2);
  r.x = r.a;
  r.a = n;
  r.nod(2);
  r.xxa();
  if (!r.gt(0377) && r.gt(077777377)) {
    r.xxa();
    r.lde();
    return r.real();
  }
  if (r.a & kSign) return {};
  library_error("EXP");
  return Real39::from_words(077777377, 037777777);
}

// ALOG (the 1965-66 library's ALOG deck; fortran/runtime/mathlog.s): ln x = ln2 * (e +
// log2 f), x = f * 2^e. e is normalised in a word (NOD 22, its exponent kept). log2 f by
// multiplicative normalisation: while f <= 0.987 (and below 1), the four leading bits of
// f pick a factor m (1.8, 1.6, ...; as m/2 with a doubling) that brings f near 1, f =
// f * m and S -= log2(m)/2 (double length); then u = f - 1 and log2(1 + u) by the cubic
// u(c1 + u(c2 + u(-c2 + u c3'))) (DPM, halved twice) plus S; shifted to e's scale and
// added to it (an overflow halves it), NOD 48, times ln2 by DPM, NOD 2. x <= 0 types
// ERR LOG and gives 0.
Real39 log(Real39 x) {
  static constexpr Word kStep[8][4] = {  // for f's bits 0.1abc: m/2 (low, high), log2(m)/2 (low, high)
      {014631462, 034631463, 064227562, 015442624}, {036560507, 031727024, 050460646, 013105451},
      {070243656, 027412172, 073022375, 010711175}, {031463146, 025463146, 027727703, 06732633},
      {075341217, 023656050, 063625232, 04756234},  {046314631, 022314631, 055357526, 03163621},
      {024365605, 021217270, 04761246, 01615443},   {071666213, 020324773, 011113304, 0457266}};
  Regs r;
  r.load(x);
  if (!r.gt(0)) {
    library_error("LOG");
    return {};
  }
  r.ste();
  Word fh = r.a, fl = r.b;
  r.rch(0202);  // A = e, B = 0
  r.eax(026);
  r.nod(026);
  const Word en = r.a, ex = r.x;
  Word sh = 0, sl = 0;
  r.a = fh;
  // (an unnormalised f would index outside the table; the twin gives up after 64 steps)
  for (int steps = 0; steps < 64 && !r.gt(037453004) && !(r.a & kSign) && (r.a & 020000000); ++steps) {
    r.b = 0;
    r.lcy(5);
    const Word* m = kStep[(r.b & 037777) - 8];
    r.x = r.b;  // (the table's address in the routine; only its bit 0 is used, as the carry)
    r.a = sl;
    r.sub(m[2]);
    sl = r.a;
    r.a = sh;
    r.suc(m[3]);
    sh = r.a;
    r.a = fh, r.b = fl;
    dpm(r, m[0], m[1]);
    r.lcy(1);
    fh = r.a, fl = r.b;
  }
  r.a ^= kSign;  // u = f - 1
  fh = r.a;
  r.b = fl;
  dpm(r, 032651004, 050725342);
  r.xab();
  r.add(034164020);
  r.xab();
  r.adc(036616047);
  dpm(r, fl, fh);
  r.rsh(1);
  r.xab();
  r.add(032651004);
  r.xab();
  r.adc(050725342);
  dpm(r, fl, fh);
  r.rsh(1);
  r.xab();
  r.sub(032651004);
  r.xab();
  r.suc(050725342);
  dpm(r, fl, fh);
  r.xab();
  r.add(sl);
  r.xab();
  r.adc(sh);
  r.x = ex;
  r.rsh(r.x & 0777);
  r.add(en);
  if (!r.ovt()) {
    r.rsh(1);
    r.a ^= kSign;
    r.brx();
  }
  r.nod(060);
  r.brx();
  dpm(r, 076764351, 026134413);  // ln 2
  r.nod(2);
  r.lde();
  return r.real();
}

namespace {
// SKD: the exponent fields of B and M compared; X = the difference of the whole words.
// True (the skip) when B's exponent is the smaller.
bool skd(Regs& r, Word m) {
  if (exponent_field(r.b) < exponent_field(m)) {
    r.x = (m - r.b) & kWordMask;
    return true;
  }
  r.x = (r.b - m) & kWordMask;
  return false;
}

// The SIN/COS deck's shift-count subroutine (+021): X = the SKD difference's low 9 bits
// (above 48: A = B = 0 and a count of 0), A = the high word that was in X, B's exponent
// field cleared.
void sc_count(Regs& r) {
  r.xxa();
  r.a &= 0777;
  if (r.gt(060)) r.rch(03, true);
  r.xxa();
  r.rch(0102);
}

// Its cosine polynomial (+0224): u = 2 * A:B; W = u^2; c0 + W(c1 + W(c2 + W(c3 + W(c4 +
// W c5)))) by DPM, double length. The cells u (t) and W are the deck's.
void sc_cos_series(Regs& r, Word& tl, Word& th, Word& wl, Word& wh) {
  static constexpr Word kC[6][2] = {{077777670, 017777777}, {066205536, 054205414}, {001644416, 004036037},
                                    {021370074, 077525054}, {017301301, 000007417}, {061565706, 077777627}};
  r.lsh(1);
  th = r.a, tl = r.b;
  dpm(r, tl, th);
  wh = r.a, wl = r.b;
  dpm(r, kC[5][0], kC[5][1]);
  for (int k = 4; k >= 0; --k) {
    r.xab();
    r.add(kC[k][0]);
    r.xab();
    r.adc(kC[k][1]);
    if (k > 0) dpm(r, wl, wh);
  }
}
}  // namespace

// SIN and COS (the 1965-66 library's COS deck, entries COS and SIN; fortran/runtime/
// mathsin.s): t = x / 2pi (FLD), as a fixed-point fraction of a turn (COS adds a quarter
// turn first); its three leading bits, the octant, choose the reduction: octants 0 and 7
// t itself, 3 and 4 half a turn less t, into the sine polynomial t * P(t^2) (DPM, scaled
// by the exponent kept in a cell, up to 48 places); 1, 2, 5, 6 the cosine polynomial of
// t -+ a quarter turn (negated for 5, 6). A t of exponent above 0 after the reduction
// gives the deck's constant 0.70710678... (the argument has no digits left).
Real39 sincos(Real39 x, bool cosine) {
  static constexpr Word kS[5][2] = {{024203215, 031103755}, {043335130, 075325041}, {073217644, 000050632},
                                    {015675342, 077777315}, {045521115, 000000002}};
  Regs r;
  Word e = 0, tl = 0, th = 0, wl = 0, wh = 0;
  r.load(fld(x, Real39::from_words(024210003, 031103755)));  // 2 pi
  if (cosine) {
    const bool small = skd(r, kWordMask);
    sc_count(r);
    if (small) r.rsh(r.x & 0777);
    else r.lsh(r.x & 0777);
    r.add(020000000);
    r.x = kWordMask;
    r.lde();
  } else {
    r.rch(0120);  // X = the exponent
  }
  e = r.x;
  if (skd(r, kWordMask)) {
    std::swap(r.a, e);
    r.add(3);
    std::swap(r.a, e);
    th = r.a, tl = r.b;
    sc_count(r);
    r.rsh(r.x & 0777);
  } else {
    sc_count(r);
    r.lsh(r.x & 0777);
    th = r.a, tl = r.b;
    r.x = 2;
    e = r.x;
  }
  const Word shifted = r.a;
  r.rch(022);
  r.lcy(3);
  std::swap(r.x, r.b);  // XXB: X = the octant
  r.a = shifted;
  const Word octant = r.x & kAddrMask;
  bool poly_end = false;  // the cosine paths end at +0121/+0122 directly
  if (octant == 3 || octant == 4) {
    r.xab();
    r.a ^= kWordMask;
    r.add(1);
    r.xab();
    r.a ^= 037777777;
    r.adc(0);
  } else if (octant == 5 || octant == 6) {
    r.add(020000000);
    sc_cos_series(r, tl, th, wl, wh);
    r.xab();
    r.cna();
    r.xab();
    if (r.b != 0) r.add(1);
    r.cna();
    poly_end = true;
  } else if (octant == 1 || octant == 2) {
    r.sub(020000000);
    sc_cos_series(r, tl, th, wl, wh);
    poly_end = true;
  } else {
    r.a = th, r.b = tl;
  }
  if (poly_end) {
    r.x = 1;
  } else {
    r.x = e;
    r.nod(030);
    r.xxa();
    if (r.gt(0)) return Real39::from_words(046377000, 026501171);
    r.xxa();
    th = r.a, tl = r.b, e = r.x;
    r.a = r.x;
    r.add(e);
    r.cna();
    if (r.gt(060)) {  // only the linear term: the last level entered at its ADD, A = B = 0
      r.rch(03);
      r.add(kS[0][0]);
      r.xab();
      r.adc(kS[0][1]);
    } else {
      r.x = r.a;
      r.a = th;
      dpm(r, tl, th);
      if (r.a == 040000000 && r.b == 0) r.a = 037777777, r.b = kWordMask;
      wh = r.a, wl = r.b;
      dpm(r, kS[4][0], kS[4][1]);
      for (int k = 3; k >= 0; --k) {
        r.rsh(r.x & 0777);
        r.xab();
        r.add(kS[k][0]);
        r.xab();
        r.adc(kS[k][1]);
        if (k > 0) dpm(r, wl, wh);
      }
    }
    dpm(r, tl, th);
    r.x = e;
  }
  r.nod(040);
  r.lde();
  return r.real();
}

Real39 sin(Real39 x) { return sincos(x, false); }
Real39 cos(Real39 x) { return sincos(x, true); }

namespace {
// The ATAN deck's words from +0313 on, constants and cells, by their offset in the deck:
// the deck indexes its tables by 2k past these (the sixteenths c at +0313+2k with other
// constants and cells between, atan c at +0334+2k), and an argument with nothing left to
// reduce (z at the largest value) reads past the tables into the cells, so the twin keeps
// the same layout.
struct AtanDeck {
  enum : Word { kE = 0324, kK = 0326, kSign = 0330, kZl = 0367, kZh, kDl, kDh, kYl, kYh, kSx, kXs, kFlag };
  Word d[0400] = {};
  AtanDeck() {
    static constexpr Word kWords[] = {
        02000000,  0377,      04000000,  01000000,  06000000,  040000,    010000000, 077777754, 012000000,
        0,         014000000, 0,         016000000, 0,         020000000, 1,         020000000, 051525434,
        01772556,  077113111, 03726672,  020362374, 05573031,  01260710,  07326147,  025737032, 010740027,
        021446450, 012227437, 042570244, 013400517, 052104070, 014441766, 077777560, 037777777, 025252606,
        065252525, 046314631, 06314631,  033333360, 073333333, 053567505, 046674022, 076};
    for (Word k = 0; k < sizeof kWords / sizeof kWords[0]; ++k) d[0313 + k] = kWords[k];
  }
  Word& at(Word off) { return d[off & 0377]; }
};

// The ATAN deck's shift to fixed point (+0265): A:B = the value, X = its exponent e:
// shifted right 1 - e places (-e beyond 62: 0).
void at_fixed(Regs& r) {
  r.xxa();
  r.cna();
  if (r.gt(076)) r.rch(03, true);
  r.xxa();
  r.rsh((1 + r.x) & 0777);
}

// Its series (+0214): A = the exponent e of w, X:B = w's high word and low fraction.
// e <= -20: w as it is (A = its high word, X = e); otherwise with v = w/2 (exponent e+1),
// W = v^2: v(c0 + W(c1 + W(c2 + W c3))) by DPM, each level shifted by -2(e+1), NOD 3.
void at_series(Regs& r, AtanDeck& m) {
  if (!r.gt(m.d[0322])) {
    r.xxa();
    return;
  }
  r.xxa();
  r.rsh(1);
  r.brx();
  m.d[m.kE] = r.x;
  m.d[m.kZh] = r.a, m.d[m.kZl] = r.b;
  r.a = r.x;
  r.add(m.d[m.kE]);
  r.cna();
  r.x = r.a;
  r.a = m.d[m.kZh];
  dpm(r, m.d[m.kZl], m.d[m.kZh]);
  m.d[m.kDh] = r.a, m.d[m.kDl] = r.b;
  dpm(r, m.d[0362], m.d[0363]);
  for (Word c = 0360;; c -= 2) {
    r.rsh(r.x & 0777);
    r.xab();
    r.add(m.d[c]);
    r.xab();
    r.adc(m.d[c + 1]);
    if (c == 0354) break;
    dpm(r, m.d[m.kDl], m.d[m.kDh]);
  }
  dpm(r, m.d[m.kZl], m.d[m.kZh]);
  r.x = m.d[m.kE];
  r.nod(3);
}
}  // namespace

// ATAN (the 1965-66 library's ATAN deck, entries ATAN and ATQA; fortran/runtime/
// mathatan.s) of y, or of y/x with a second argument (1.0 when there is none): z =
// min(|y|, |x|) / max (FLD), flagged when |y| is the larger (the result is then pi/2 less);
// z as a fixed-point fraction; below 1/32 atan z is the series itself; otherwise the
// sixteenth c = (k+1)/16 just below z (counted by subtracting) gives atan z = atan c +
// atan((z - c)/(1 + z c)) from a table of atan c and the series; pi less the result for
// a negative x; the sign of y*x. y = 0 gives 0 (x >= 0) or pi; x = 0 gives pi/2. The
// exponents are compared modulo 256 (SKA of the difference with 0377), so a y 256
// binary places below x goes the other way, through a quotient that overflows.
Real39 atan_yx(Real39 y, Real39 x) {
  AtanDeck m;
  Word* d = m.d;
  Regs r;
  r.load(y);
  d[m.kFlag] = r.a;
  if (r.a & kSign) r.load(fln(r.real()));
  d[m.kSign] = r.a, d[m.kYh] = r.a, d[m.kYl] = r.b;
  r.x = 0;
  bool done = false;
  if (d[m.kSign] == 0) {  // y = 0
    if (x.negative()) {
      r.a = d[0365], r.b = d[0364];
      r.eax(2);
      r.nod(014);
      r.lde();
    }
    done = true;
  }
  if (!done) {
    r.load(x);
    d[m.kXs] = r.a;
    d[m.kSign] = r.a ^ d[m.kFlag];
    if (r.a & kSign) r.load(fln(r.real()));
    if (r.a == 0) {  // x = 0: pi/2
      r.a = d[0365], r.b = d[0364];
      r.load(fln(r.real()));
      r.eax(1);
      r.lde();
      done = true;
    }
  }
  if (!done) {
    bool swapped = true;  // |x| / |y|, flagged; else |y| / |x|
    if (!skd(r, d[m.kYl])) {
      r.xxa();
      const bool equal = (r.a & d[0314]) == 0;
      r.xxa();
      swapped = equal && !r.gt(d[m.kYh]);
    }
    if (swapped) {
      r.x = kWordMask;
    } else {
      std::swap(r.a, d[m.kYh]);
      r.xab();
      std::swap(r.a, d[m.kYl]);
      r.rch(014, true);
    }
    d[m.kFlag] = r.x;
    r.load(fld(r.real(), Real39::from_words(d[m.kYl], d[m.kYh])));
    r.ste();
    d[m.kZh] = r.a, d[m.kZl] = r.b, d[m.kE] = r.x;
    r.xxa();
    const bool above = r.gt(0);
    r.xxa();
    if (!above) at_fixed(r);
    d[m.kDh] = r.a, d[m.kDl] = r.b;  // z, fixed point
    r.x = d[0320];
    r.sub(d[0316]);
    int tail = 0;
    if (r.a & kSign) {  // z < 1/32: the series alone
      r.a = d[m.kE], r.b = d[m.kZl], r.x = d[m.kZh];
      at_series(r, m);
      if (d[m.kFlag] & kSign) {
        at_fixed(r);
        tail = 152;
      } else if (!(d[m.kXs] & kSign)) {
        tail = 171;
      } else {
        at_fixed(r);
        r.rsh(1);
        tail = 163;
      }
    } else {
      for (;;) {
        r.sub(d[0313]);
        if (r.a & kSign) break;
        r.brx();
        r.brx();
      }
      r.a = d[m.kDh];
      d[m.kK] = r.x;
      d[m.kZl] = r.b;
      const Word c = 0313 + r.x;  // the sixteenth (k+1)/16 at +0313 + 2k
      r.mul(m.at(c));
      std::swap(r.a, d[m.kZl]);
      d[m.kZh] = r.b;
      r.rcy(1);
      r.mul(m.at(c));
      r.lcy(1);
      r.add(d[m.kZh]);
      r.rch(05);  // ABC
      r.adc(d[m.kZl]);
      r.add(d[0321]);
      r.eax(2);
      r.nod(1);
      r.lde();  // (1 + z c)/4, floating
      std::swap(r.a, d[m.kDh]);
      r.xab();
      std::swap(r.a, d[m.kDl]);
      r.x = d[m.kK];
      r.xab();
      r.sub(m.at(c));
      r.x = 1;
      r.nod(050);
      r.lde();  // z - c, floating
      r.load(fld(r.real(), Real39::from_words(d[m.kDl], d[m.kDh])));
      r.ste();
      r.xxa();
      at_series(r, m);
      at_fixed(r);
      r.x = d[m.kK];
      r.xab();
      r.add(m.at(0334 + r.x));
      r.xab();
      r.adc(m.at(0335 + r.x));
      tail = (d[m.kFlag] & kSign) ? 152 : 160;
    }
    if (tail == 152) {  // pi/2 less
      r.xab();
      r.add(d[0364]);
      r.cna();
      r.xab();
      r.adc(d[0365]);
      r.a ^= kWordMask;
      tail = 160;
    }
    if (tail == 160) {
      r.rsh(1);
      tail = (d[m.kXs] & kSign) ? 163 : 167;
    }
    if (tail == 163) {  // pi less, for a negative x
      r.xab();
      r.add(d[0364]);
      r.xab();
      r.adc(d[0365]);
      tail = 167;
    }
    if (tail == 167) {
      r.eax(2);
      r.nod(014);
    }
    r.lde();
  }
  return (d[m.kSign] & kSign) ? fln(r.real()) : r.real();
}

Real39 atan(Real39 x) { return atan_yx(x, Real39::from_words(1, 020000000)); }

// ** (230SYS of the 1965-66 library; fortran/runtime/mathpow.s), a REAL x and y:
//  y = 2.0 exactly (its words 2, 020000000): x * x by FLM;
//  x > 0: EXP(y * ALOG(x));
//  x < 0: y integral (FLOAT(FIX(y)) = y): (-x)**y, negated when FIX(y) is odd; otherwise
//    ERR N**F and (-x)**y;
//  x = 0: 0 when y's high word has bit 1 set (y > 0, or a fraction of exactly -0.5);
//    y = 0 (-0. too): ERR 0**N and 1.0; any other negative y: ERR 0**N and the largest
//    value + 1.0 (FLA), the largest value.
Real39 pow(Real39 x, Real39 y) {
  static const Real39 kOneR = Real39::from_words(1, 020000000);
  if ((y.hi() & 057777777) == 0 && y.lo() == 2) return flm(x, x);
  bool odd = false;
  if (x.hi() == 0) {
    if (y.hi() & 020000000) return Real39::from_words(0, 0);
    const Real39 r = fla(y.hi() == 0 ? Real39() : Real39::from_words(077777377, 037777777), kOneR);
    library_error("0**N");
    return r;
  }
  if (x.negative()) {
    const std::int32_t n = fix(y);
    if (fls(float_int(n), y).hi() == 0) odd = (n & 1) != 0;
    else library_error("N**F");
    x = fln(x);
  }
  const Real39 r = exp(flm(log(x), y));
  return odd ? fln(r) : r;
}

// I**J (230SYS, both INTEGER): J > 0: I multiplied in J - 1 times by XMP (the low 24
// bits kept), as long as X, counting up from -J, has bit 9 set; J = 0: 1 (0**0: ERR 0**N);
// J < 0: (-1)**J for I = -1, 1 for I = 1, ERR 0**N and 8388607 for I = 0, else 0.
std::int32_t ipow(std::int32_t i, std::int32_t j) {
  Regs r;
  const Word iw = from_signed(i);
  if (j == 0) {
    if (i == 0) library_error("0**N");
    return 1;
  }
  if (j < 0) {
    if (i == 1) return 1;
    if (i == 0) {
      library_error("0**N");
      return 037777777;
    }
    if (i != -1) return 0;
    r.x = from_signed(j);
  } else {
    r.x = from_signed(-static_cast<std::int64_t>(j));
  }
  r.a = iw;
  while (r.brx()) {
    r.mul(iw);  // XMP: the product's low 24 bits
    r.rsh(1);
    r.xab();
  }
  return to_signed(r.a);
}

Real39 abs(Real39 x) { return x.negative() ? fln(x) : x; }
Real39 aint(Real39 x) { return float_int(fix(x)); }
Real39 amod(Real39 x, Real39 y) { return fln(fls(flm(aint(fld(x, y)), y), x)); }
Real39 dim(Real39 x, Real39 y) {
  const Real39 d = fls(x, y);
  return d.negative() ? Real39() : d;
}
Real39 sign(Real39 a, Real39 b) { return b.negative() ? fln(abs(a)) : abs(a); }

// ---------------------------------------------------------------------------------------
// Conversions.

// The original compiler's decimal-to-binary conversion, as its code does it (traced on
// the emulated 920 in the compiler deck, 03147-03303; every one of 1400 sampled constants
// gives its bits): the digits into a 48-bit integer M (M = 16M x .625 + digit, the digits
// that would overflow dropped), normalised with X = 47 - shifts; then per decimal place
// below the point or of a negative exponent M = M x .8 (31463146 31463160, just above
// 0.1 x 8), X -= 3, per place above M = M x .625 (24000000 00000010), X += 4, each
// product the 48-bit one of its double-length multiply (three MULs, the low x low one
// dropped) normalised again; the 39-bit REAL is the top of M with X as the exponent.
namespace {
constexpr std::uint64_t kMask48 = (std::uint64_t{1} << 48) - 1;
std::uint64_t rsh48(std::uint64_t ab, int n) {
  const bool neg = (ab >> 47) & 1;
  ab >>= n;
  if (neg) ab |= (kMask48 << (48 - n)) & kMask48;
  return ab;
}
std::uint64_t mul48(Word nh, Word nl, std::uint64_t m) {
  auto ab = [](const AB& r) { return (std::uint64_t{r.a} << 24) | r.b; };
  const Word mh = static_cast<Word>(m >> 24), ml = static_cast<Word>(m & kWordMask);
  const std::uint64_t p1 = rsh48(ab(multiply(ml >> 1, nh)), 23);
  const std::uint64_t p2 = rsh48(ab(multiply(nl >> 1, mh)), 23);
  return (ab(multiply(mh, nh)) + ((p1 + p2) & kMask48)) & kMask48;
}
std::uint64_t nod48(std::uint64_t ab, int n, int& x) {
  for (int k = 0; k < n && !(((ab >> 47) ^ (ab >> 46)) & 1); ++k, --x) ab = (ab << 1) & kMask48;
  return ab;
}
}  // namespace

std::optional<Real39> compiler_real(std::string_view text) {
  std::uint64_t m = 0;
  int places = 0, exponent = 0;
  bool point = false;
  std::size_t i = 0;
  for (; i < text.size() && text[i] != 'E' && text[i] != 'e'; ++i) {
    if (text[i] == '.') {
      point = true;
      continue;
    }
    if (text[i] < '0' || text[i] > '9') return std::nullopt;
    if (((m >> 24) & 076000000) != 0) continue;  // no room for another digit: dropped
    m = mul48(024000000, 0, (m << 4) & kMask48);
    m = (m + static_cast<std::uint64_t>(text[i] - '0')) & kMask48;
    if (point) ++places;
  }
  if (i < text.size()) {  // the exponent, held to +-1000 (already far out of range)
    std::size_t k = i + 1;
    const bool neg = k < text.size() && text[k] == '-';
    if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
    for (; k < text.size() && text[k] >= '0' && text[k] <= '9'; ++k) exponent = std::min(exponent * 10 + (text[k] - '0'), 1000);
    if (neg) exponent = -exponent;
  }
  if (m == 0) return Real39{};
  if (exponent - places > 1000 || exponent - places < -1000) return std::nullopt;
  int x = 057;  // EAX 57
  m = nod48(m, 060, x);
  for (int d = exponent - places; d != 0; d += d < 0 ? 1 : -1) {
    if (d < 0) {
      m = nod48(mul48(031463146, 031463160, m), 057, x);
      x -= 3;
    } else {
      m = nod48(mul48(024000000, 000000010, m), 057, x);
      x += 4;
    }
  }
  if (x > 255 || x < -256) return std::nullopt;
  return Real39::from_words((static_cast<Word39>(m & kWordMask) & ~0777u) | (static_cast<Word39>(x) & 0777),
                            static_cast<Word39>(m >> 24));
}

std::optional<Real39> parse_real(std::string_view text, int implied_decimals, std::string* error) {
  auto fail = [&](char c, std::size_t at) -> std::optional<Real39> {
    if (error) *error = std::string("ICHR: bad character '") + c + "' at column " + std::to_string(at + 1);
    return std::nullopt;
  };
  std::size_t i = 0;
  const auto skip = [&] { while (i < text.size() && text[i] == ' ') ++i; };
  skip();
  bool neg = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) neg = text[i++] == '-';
  Real39 v;
  int sig = 0, scale10 = 0;
  bool point = false, any = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ') continue;
    if (c == '.') {
      if (point) return fail(c, i);
      point = true;
      continue;
    }
    if (c < '0' || c > '9') break;
    any = true;
    if (sig < 11) {
      if (sig > 0 || c != '0') ++sig;
      v = fla(flm(v, kTen), float_int(c - '0'));
      if (point) --scale10;
    } else if (!point) {
      ++scale10;
    }
  }
  int ex = 0;
  if (i < text.size()) {
    char c = text[i];
    if (c == 'E') {
      ++i;
      skip();
      if (i >= text.size()) return fail(c, i - 1);
      c = text[i];
    } else if (c != '+' && c != '-') {
      return fail(c, i);
    }
    bool eneg = false;
    if (c == '+' || c == '-') eneg = c == '-', ++i;
    bool edig = false;
    for (; i < text.size(); ++i) {
      const char d = text[i];
      if (d == ' ') continue;
      if (d < '0' || d > '9') return fail(d, i);
      ex = ex * 10 + (d - '0');
      if (ex > 999) ex = 999;
      edig = true;
    }
    if (!edig) return fail(c, i - 1);
    if (eneg) ex = -ex;
  }
  (void)any;
  if (!point) scale10 -= implied_decimals;
  const int p = scale10 + ex;
  if (!v.is_zero() && p != 0) {
    const auto t = power_of_ten(p < 0 ? -p : p);
    if (!t) {
      if (p < 0) return Real39{};
      return overflow_result(neg);
    }
    v = p > 0 ? flm(v, *t) : fld(v, *t);
  }
  return neg ? fln(v) : v;
}

std::optional<std::int32_t> parse_int(std::string_view text, std::string* error) {
  std::size_t i = 0;
  while (i < text.size() && text[i] == ' ') ++i;
  bool neg = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) neg = text[i++] == '-';
  std::int64_t v = 0;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ') continue;
    if (c < '0' || c > '9') {
      if (error) *error = std::string("ICHR: bad character '") + c + "' at column " + std::to_string(i + 1);
      return std::nullopt;
    }
    v = v * 10 + (c - '0');
    if (v > 8388607 + (neg ? 1 : 0)) {
      if (error) *error = "INOV: integer beyond 8388607";
      return std::nullopt;
    }
  }
  return static_cast<std::int32_t>(neg ? -v : v);
}

namespace {
// Decimal digits of FLOOR(t) for 0 <= t < 2^23 * 10^6, as the output routine forms them.
std::string integer_digits(Real39 t) {
  static const Real39 kMillion = *power_of_ten(6);
  std::int32_t hi = fix(fld(t, kMillion));
  std::int32_t lo = fix(fls(t, flm(float_int(hi), kMillion)));
  if (lo >= 1000000) lo -= 1000000, ++hi;
  if (lo < 0) lo = 0;
  std::string s = std::to_string(lo);
  if (hi > 0) s = std::to_string(hi) + std::string(6 - s.size(), '0') + s;
  return s;
}
std::string fit(std::string s, int w) {
  if (static_cast<int>(s.size()) > w) return s.substr(0, static_cast<std::size_t>(w));
  return std::string(static_cast<std::size_t>(w) - s.size(), ' ') + s;
}
}  // namespace

std::string format_f(Real39 x, int w, int d) {
  const bool neg = x.negative();
  const Real39 a = abs(x);
  const auto p = power_of_ten(d);
  Real39 t = fla(p ? flm(a, *p) : a, kHalf);
  std::string digits;
  if (t.exponent() > 43) {
    digits = std::string(static_cast<std::size_t>(w), '*');  // beyond 8.8E12: no digits
    return digits.substr(0, static_cast<std::size_t>(w));
  }
  digits = integer_digits(t);
  if (static_cast<int>(digits.size()) < d + 1) digits.insert(0, static_cast<std::size_t>(d + 1) - digits.size(), '0');
  digits.insert(digits.size() - static_cast<std::size_t>(d), ".");
  if (neg) digits.insert(0, "-");
  return fit(digits, w);
}

std::string format_e(Real39 x, int w, int d, std::string* error) {
  const bool neg = x.negative();
  Real39 a = abs(x);
  int p = 0;
  if (!a.is_zero()) {
    // 10^p just above a: estimate from the binary exponent (log10 2 ~ 1233/4096).
    p = (a.exponent() * 1233) >> 12;
    const auto t = power_of_ten(p < 0 ? -p : p);
    a = p >= 0 ? fld(a, *t) : flm(a, *t);
    if (!(a < kOne)) a = fld(a, kTen), ++p;
    const Real39 tenth = fld(kOne, kTen);
    if (a < tenth) a = flm(a, kTen), --p;
  }
  Real39 t = fla(flm(a, *power_of_ten(d)), kHalf);
  std::string digits = integer_digits(t);
  if (static_cast<int>(digits.size()) > d) {  // rounded up to 10^d
    digits.pop_back();
    ++p;
  }
  if (static_cast<int>(digits.size()) < d) digits.insert(0, static_cast<std::size_t>(d) - digits.size(), '0');
  if (a.is_zero()) p = 0;
  int ap = p < 0 ? -p : p;
  if (ap > 99) {
    if (error) *error = "OEXP: exponent beyond 99";
    ap %= 100;
  }
  std::string s = std::string(neg ? "-" : "") + "0." + digits + "E" + (p < 0 ? "-" : " ") +
                  static_cast<char>('0' + ap / 10) + static_cast<char>('0' + ap % 10);
  return fit(s, w);
}

std::string format_i(std::int32_t i, int w) { return fit(std::to_string(i), w); }

std::string octal_words(Real39 x) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%08o %08o", static_cast<unsigned>(x.lo()), static_cast<unsigned>(x.hi()));
  return buf;
}

}  // namespace sds::fortran
