// float39.cpp — the FORTRAN II REAL arithmetic, conversions and library functions; the
// algorithms are stated in float39.h and mirrored instruction for instruction by
// fortran/runtime/fp.s.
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

namespace sds::fortran {
namespace {

constexpr std::int64_t kF1 = std::int64_t{1} << 38;   // fraction 1.0 in units 2^-38
constexpr std::int64_t kFHalf = std::int64_t{1} << 37;
constexpr std::int64_t kP46 = std::int64_t{1} << 46;
constexpr int kExpMax = 255, kExpMin = -256;

thread_local bool g_overflow = false;

Real39 pack(std::int64_t f, int e) {
  const std::uint64_t u = static_cast<std::uint64_t>(f) & ((std::uint64_t{1} << 39) - 1);
  return Real39::from_words(static_cast<Word39>(((u & 077777) << 9) | (static_cast<unsigned>(e) & 0777)),
                            static_cast<Word39>(u >> 15));
}

Real39 overflow_result(bool neg) {
  g_overflow = true;
  return pack(neg ? -(kF1 - 1) : kF1 - 1, kExpMax);
}

// NORMALISE (float39.h): P is a 48-bit signed value (the A:B image, exponent cleared).
Real39 normalise(std::int64_t p, int e) {
  if (p == 0) return {};
  while (p >= -kP46 && p < kP46) p *= 2, --e;  // NOD
  std::int64_t f = p >> 9;                      // clear the exponent field (floor)
  if (f == -kF1) f = -kFHalf, ++e;              // -1.0 -> -0.5 * 2^(e+1)
  if (e > kExpMax) return overflow_result(f < 0);
  if (e < kExpMin) return {};
  return pack(f, e);
}

// The 920's MUL of two non-negative words: the high word of the 48-bit product 2*a*m.
constexpr std::int64_t mul_high(std::int64_t a, std::int64_t m) { return (a * m) >> 23; }

// The low fraction bits of a (non-negative) value as a positive word in bits 1-15.
std::int64_t low_word(Real39 x) { return static_cast<std::int64_t>(x.lo() >> 9) << 8; }

#include "fortran/float39_constants.inc"

}  // namespace

std::int64_t Real39::fraction() const {
  std::int64_t f = (static_cast<std::int64_t>(hi_) << 15) | (lo_ >> 9);
  if (f & (std::int64_t{1} << 38)) f -= std::int64_t{1} << 39;
  return f;
}

int Real39::exponent() const {
  const int e = static_cast<int>(lo_ & 0777);
  return (e & 0400) ? e - 01000 : e;
}

long double Real39::to_long_double() const {
  if (is_zero()) return 0.0L;
  return std::ldexp(static_cast<long double>(fraction()), exponent() - 38);
}

Real39 Real39::from_long_double(long double v) {
  if (v == 0 || std::isnan(v)) return {};
  const bool neg = v < 0;
  int e = 0;
  const long double m = std::frexp(neg ? -v : v, &e);  // [0.5, 1)
  if (std::isinf(v) || e > kExpMax) return overflow_result(neg);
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

Real39 fln(Real39 x) {
  if (x.is_zero()) return x;
  return pack(-x.fraction(), x.exponent());
}

Real39 fla(Real39 x, Real39 y) {
  if (y.is_zero()) return x;
  if (x.is_zero()) return y;
  if (x.exponent() < y.exponent()) std::swap(x, y);
  const int d = std::min(x.exponent() - y.exponent(), 48);
  // Both 48-bit forms halved (exact), y's shifted right d more (RSH: the bits that leave
  // bit 47 are lost, a negative y leaves ones), added double-length, then truncated once.
  const std::int64_t p = x.fraction() * 256 + ((y.fraction() * 256) >> d);
  return normalise(p, x.exponent() + 1);
}

Real39 fls(Real39 x, Real39 y) { return fla(x, fln(y)); }

Real39 flm(Real39 x, Real39 y) {
  if (x.is_zero() || y.is_zero()) return {};
  const bool neg = x.negative() != y.negative();
  if (x.negative()) x = fln(x);
  if (y.negative()) y = fln(y);
  const std::int64_t xh = x.hi(), yh = y.hi(), xl = low_word(x), yl = low_word(y);
  const std::int64_t p = 2 * xh * yh + 2 * (mul_high(xh, yl) + mul_high(xl, yh));
  const Real39 r = normalise(p, x.exponent() + y.exponent());
  return neg ? fln(r) : r;
}

Real39 fld(Real39 x, Real39 y) {
  if (y.is_zero()) return overflow_result(x.negative());
  if (x.is_zero()) return {};
  const bool neg = x.negative() != y.negative();
  if (x.negative()) x = fln(x);
  if (y.negative()) y = fln(y);
  const std::int64_t yh = y.hi(), yl = low_word(y);
  const std::int64_t n = x.fraction() << 7;   // the halved dividend as DIV sees it
  const std::int64_t q = n / yh, r = n % yh;  // DIV: quotient, remainder
  const std::int64_t t = r - mul_high(q, yl);  // in (-2^23, 2^23)
  const std::int64_t q2 = (t * (std::int64_t{1} << 22)) / yh;  // DIV of (t:0)/2, truncating
  const Real39 res = normalise(q * (std::int64_t{1} << 24) + 4 * q2, x.exponent() - y.exponent() + 1);
  return neg ? fln(res) : res;
}

Real39 float_int(std::int32_t i) {
  return normalise(static_cast<std::int64_t>(i) * (std::int64_t{1} << 24), 23);
}

std::int32_t fix(Real39 x) {
  if (x.is_zero() || x.exponent() <= 0) return 0;
  const bool neg = x.negative();
  if (x.exponent() > 23) {
    g_overflow = true;
    return neg ? -(1 << 23) : (1 << 23) - 1;
  }
  const std::int64_t m = neg ? -x.fraction() : x.fraction();
  const auto v = static_cast<std::int32_t>(m >> (38 - x.exponent()));
  return neg ? -v : v;
}

Real39 scale(Real39 x, int n) {
  if (x.is_zero()) return x;
  const int e = x.exponent() + n;
  if (e > kExpMax) return overflow_result(x.negative());
  if (e < kExpMin) return {};
  return pack(x.fraction(), e);
}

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
// Library functions. Each is a fixed sequence of the POPs above, so the run-time's
// assembly version (same constants, same order) gives the same bits.

namespace {
// Horner: c[n-1]*w^(n-1) + ... + c[0], evaluated as s = s*w + c[k].
template <std::size_t N>
Real39 horner(const std::array<Real39, N>& c, Real39 w) {
  Real39 s = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) s = fla(flm(s, w), c[k]);
  return s;
}
// x with its exponent replaced by 0: the fraction as a value in [0.5, 1) or (-1, -0.5].
Real39 mantissa(Real39 x) { return scale(x, -x.exponent()); }
// Round to the nearest integer (halves away from zero), FIX(t +- 0.5).
std::int32_t nearest(Real39 t) { return fix(t.negative() ? fls(t, kHalf) : fla(t, kHalf)); }
}  // namespace

// SQRT: x = m * 2^(2k), m in [0.25, 1); y = a + b*m (a = 17/48, b = 2/3: 4.2 %), three
// Newton steps y = (y + m/y) / 2 (the halving is exact), one last-bit correction (y + u,
// u = the unit of y's 39th bit, if (y + u)^2 <= m: truncation leaves Newton 1 unit low),
// then y * 2^k.
Real39 sqrt(Real39 x) {
  if (x.is_zero()) return x;
  if (x.negative()) set_overflow_indicator(), x = fln(x);
  int e = x.exponent();
  Real39 m = mantissa(x);
  if (e & 1) m = scale(m, -1), ++e;
  Real39 y = fla(kSqrtA, flm(kSqrtB, m));
  for (int i = 0; i < 3; ++i) y = scale(fla(y, fld(m, y)), -1);
  const Real39 up = fla(y, scale(kHalf, y.exponent() - 37));
  if (!(m < flm(up, up))) y = up;
  return scale(y, e / 2);
}

// The 920's registers for the fixed-point cores of EXP and ALOG (float39.h): words are
// signed 24-bit values, A:B pairs signed 48-bit ones; each helper is one instruction.
namespace fx {
using i64 = std::int64_t;
constexpr i64 kWord = i64{1} << 24;
constexpr i64 word(i64 v) { v &= kWord - 1; return v >= kWord / 2 ? v - kWord : v; }  // mod 2^24
constexpr i64 pair(i64 v) {  // mod 2^48
  v &= (i64{1} << 48) - 1;
  return v >= (i64{1} << 47) ? v - (i64{1} << 48) : v;
}
constexpr i64 mul(i64 a, i64 m) { return 2 * a * m; }  // MUL: A:B = 2am exactly
constexpr i64 high(i64 ab) { return ab >> 24; }          // A of A:B
constexpr i64 low(i64 ab) { return ab & (kWord - 1); }  // B of A:B, unsigned
constexpr i64 join(i64 h, i64 l, int s) { return pair(h * kWord + l * (i64{1} << s)); }  // LDA l; CLB; RSH 24-s; ADD h
}  // namespace fx

// EXP in fixed point (float39.h): x*2^47 mod 2^48 minus n*ln2*2^47 mod 2^48 is r*2^47
// exactly enough (|r| < 0.35), so no multiple-length subtraction carries; r as a pair
// (H, L) = H*2^-23 + L*2^-44; exp(r)/2 by an economized degree-8 polynomial (Horner; the
// two highest levels single words scaled by 2^16, 2^13, the rest pairs: three MULs a
// level); times 2^(n+1).
Real39 exp(Real39 x) {
  using namespace fx;
  if (x.is_zero()) return kOne;
  const int e = x.exponent();
  if (e > 8) {  // |x| >= 256
    if (x.negative()) return {};
    return overflow_result(false);
  }
  const i64 p = x.fraction() * 512;  // the A:B image, exponent field cleared
  i64 r = 0, n = 0;
  if (e <= -2) {
    r = p >> std::min(-e, 48);  // |x| < 1/4: n = 0, r = x
  } else {
    const i64 xh = high(p >> (8 - e));  // x * 2^15
    n = (high(mul(xh, kExpL2e)) + (1 << 13)) >> 14;  // nearest(x log2 e), to 1.1E-4
    r = e >= 0 ? pair(p << e) : p >> 1;
  }
  i64 rh = high(r), rl = low(r) >> 3;
  rh = word(rh - low(mul(n, kExpG2) >> 1));  // n*G2*2^24 mod 2^48: the low word of n*G2
  const i64 gw = mul(n, kExpGW);
  rh = word(rh - high(gw));
  rl = word(rl - (low(gw) >> 3) - (high(mul(n, kExpG0)) >> 3));
  const i64 q7 = word(high(mul(rh, kExpQ8) >> 3) + kExpQ7);
  const i64 p6 = mul(q7, rh) >> 13;
  i64 qh = word(high(p6) + kExpQ6H), ql = word((low(p6) >> 3) + kExpQ6L);
  static constexpr std::array<i64, 6> kH = {kExpQ5H, kExpQ4H, kExpQ3H, kExpQ2H, kExpQ1H, kExpQ0H};
  static constexpr std::array<i64, 6> kL = {kExpQ5L, kExpQ4L, kExpQ3L, kExpQ2L, kExpQ1L, kExpQ0L};
  for (std::size_t k = 0; k < 6; ++k) {
    const i64 t = high(mul(qh, rl)) + high(mul(ql, rh)) + kL[k];
    const i64 hh = mul(qh, rh);
    qh = word(high(hh) + kH[k]);
    ql = word((low(hh) >> 3) + t);
  }
  i64 q = join(qh, ql, 3);  // exp(r)/2 * 2^47, in [0.35, 0.71), rounded (kExpQ0L)
  int ex = static_cast<int>(n) + 1;
  if (q < (i64{1} << 46)) q *= 2, --ex;
  if (ex > kExpMax) return overflow_result(false);
  if (ex < kExpMin) return {};
  return pack(q >> 9, ex);
}

// ALOG in fixed point (float39.h): x = m * 2^e; y = m - 1 or 2m - 1 (then e - 1) exactly,
// in [-0.293, 0.414]; y normalised (y = Y * 2^-k) keeps z = y/(2+y) to 40 bits however
// near 1 x is: zq = (Y/4)/((2+y)/4) = z * 2^k by two DIVs (FLD's Q + (R - Q*ML)/MH);
// W = 32 z^2; T = s1 w + ... + s5 w^5 by Horner in W (levels 5, 4 scaled words, 3..1
// pairs); ln m = 2z(1 + T) = (zq + zq*T) * 2^(1-k); plus e*ln2 (a pair) at the scale of
// e, both as word pairs (no carries), normalised once.
Real39 log(Real39 x) {
  using namespace fx;
  if (x.is_zero() || x.negative()) return overflow_result(true);
  int e = x.exponent();
  const i64 p = x.fraction() * 512;
  i64 y = 0;
  if (high(p) > kLogSqh) {
    y = p - (i64{1} << 47);
  } else {
    y = (p - (i64{1} << 46)) * 2;
    --e;
  }
  i64 lmh = 0, lml = 0;
  int k = 1;
  if (y != 0) {
    const i64 d4 = (y >> 2) + (i64{1} << 46);  // (2 + y)/4
    const i64 dh = high(d4), dl = low(d4) >> 1;
    k = 0;
    while (y >= -(i64{1} << 46) && y < (i64{1} << 46)) y *= 2, ++k;  // NOD
    const i64 n1 = (y >> 2) >> 1;  // DIV's dividend: A:B without B's last bit
    const i64 q1 = n1 / dh, r1 = n1 % dh;
    const i64 t = word(r1 - high(mul(q1, dl)));
    const i64 q2 = (t * (i64{1} << 21)) / dh;  // (t:0)/4 over the divisor's high word
    const i64 z2 = mul(q1, q1);
    const i64 w = (join(high(z2), word((low(z2) >> 3) + 2 * high(mul(q1, q2))), 3) >> std::min(2 * k - 2, 48)) << 3;
    const i64 wh = high(w), wl = low(w) >> 3;
    const i64 v4 = word(high(mul(wh, kLogV5) >> 5) + kLogV4);
    const i64 p3 = mul(v4, wh) >> 23;
    i64 vh = word(high(p3) + kLogV3H), vl = word((low(p3) >> 3) + kLogV3L);
    static constexpr std::array<i64, 3> kH = {kLogV2H, kLogV1H, 0}, kL = {kLogV2L, kLogV1L, 0};
    for (std::size_t j = 0; j < 3; ++j) {
      const i64 s = high(mul(vh, wl)) + high(mul(vl, wh)) + kL[j];
      const i64 hh = mul(vh, wh);
      vh = word(high(hh) + kH[j]);
      vl = word((low(hh) >> 3) + s);
    }
    const i64 hh = mul(q1, vh);  // zq * T
    lmh = word(q1 + high(hh));
    lml = word(q2 + (low(hh) >> 3) + high(mul(q1, vl)) + high(mul(q2, vh)));
  }
  if (e == 0) return normalise(join(lmh, lml, 3), 1 - k);
  int c = 0;  // NOD of e in a word: e * 2^c in [2^22, 2^23) or [-2^23, -2^22)
  i64 ew = e;
  while (ew >= -(i64{1} << 22) && ew < (i64{1} << 22)) ew *= 2, ++c;
  ew >>= 1;
  const int b = 24 - c;  // |e * ln2 + ln m| * 2^-b < 1
  const i64 e1 = mul(ew, kLogLn2H);
  const i64 ls = join(lmh, lml, 3) >> std::min(k + b - 1, 48);
  const i64 rh = word(high(e1) + high(ls));
  const i64 rl = word((low(e1) >> 3) + high(mul(ew, kLogLn2L)) + (low(ls) >> 3));
  return normalise(join(rh, rl, 3), b);
}

namespace {
// sin or cos of x through the quadrant of n = nearest(x * 2/pi): r = x - n*pi/2 in three
// parts; quadrant q of sin is (n + 0), of cos (n + 1): 0 sin r, 1 cos r, 2 -sin r, 3 -cos r.
Real39 sincos(Real39 x, int add_quadrant) {
  if (x.exponent() > 22 && !x.is_zero()) {  // |x| >= 2^22: no digits left
    set_overflow_indicator();
    return {};
  }
  const std::int32_t n = nearest(flm(x, kTwoOverPi));
  const Real39 fn = float_int(n);
  const Real39 r = fls(fls(fls(x, flm(fn, kHalfPi1)), flm(fn, kHalfPi2)), flm(fn, kHalfPi3));
  const Real39 w = flm(r, r);
  static constexpr std::array<Real39, 8> kS = {kSinC0, kSinC1, kSinC2, kSinC3,
                                               kSinC4, kSinC5, kSinC6, kSinC7};
  static constexpr std::array<Real39, 9> kC = {kCosC0, kCosC1, kCosC2, kCosC3, kCosC4,
                                               kCosC5, kCosC6, kCosC7, kCosC8};
  const int q = (n + add_quadrant) & 3;
  const Real39 v = (q & 1) ? horner(kC, w) : flm(r, horner(kS, w));
  return (q & 2) ? fln(v) : v;
}
}  // namespace

Real39 sin(Real39 x) { return sincos(x, 0); }
Real39 cos(Real39 x) { return sincos(x, 1); }

// ATAN: a = |x|; a > 1 -> 1/a (result pi/2 - .); a > tan 15deg -> (a*sqrt3 - 1)/(a + sqrt3)
// (result pi/6 + .); series a(1 - w/3 + ... + w^10/21), w = a*a; sign of x.
Real39 atan(Real39 x) {
  if (x.is_zero()) return x;
  const bool neg = x.negative();
  Real39 a = neg ? fln(x) : x;
  const bool inv = a > kOne;
  if (inv) a = fld(kOne, a);
  const bool shifted = a > kTan15;
  if (shifted) a = fld(fls(flm(a, kSqrt3), kOne), fla(a, kSqrt3));
  static constexpr std::array<Real39, 11> kC = {kAtanC0, kAtanC1, kAtanC2, kAtanC3, kAtanC4, kAtanC5,
                                                kAtanC6, kAtanC7, kAtanC8, kAtanC9, kAtanC10};
  Real39 r = flm(a, horner(kC, flm(a, a)));
  if (shifted) r = fla(kPiOver6, r);
  if (inv) r = fls(kPiOver2, r);
  return neg ? fln(r) : r;
}

// ** (230SYS): 0**y = 0 for y > 0; otherwise EXP(y * ALOG(x)).
Real39 pow(Real39 x, Real39 y) {
  // An integral y below 2^23 (exponent 1..23, FIX and FLOAT give it back) is an INTEGER
  // exponent, as in mathpow.s and the 1965 library; y = 0 is n = 0.
  if (y.is_zero()) return powi(x, 0);
  if (y.exponent() > 0 && y.exponent() <= 23) {
    const std::int32_t n = fix(y);
    if (float_int(n) == y) return powi(x, n);
  }
  if (x.is_zero()) return y.is_zero() || y.negative() ? overflow_result(false) : Real39{};
  return exp(flm(y, log(x)));
}

// 230SYS with an INTEGER exponent (mathpow.s PWINT): r = 1; for m = |n| (unsigned, so
// -2^23 works): r *= x when m is odd; m /= 2; x *= x while m > 0. A negative n: 1/r.
Real39 powi(Real39 x, std::int32_t n) {
  if (x.is_zero()) return n > 0 ? Real39{} : overflow_result(false);
  std::uint32_t m = static_cast<std::uint32_t>(n < 0 ? -static_cast<std::int64_t>(n) : n) & 077777777;
  Real39 r = Real39(1.0);
  for (;;) {
    if (m & 1) r = flm(r, x);
    m >>= 1;
    if (m == 0) break;
    x = flm(x, x);
  }
  return n < 0 ? fld(Real39(1.0), r) : r;
}

std::int32_t ipow(std::int32_t i, std::int32_t j) { return nearest(powi(float_int(i), j)); }

Real39 abs(Real39 x) { return x.negative() ? fln(x) : x; }
Real39 sign(Real39 a, Real39 b) { return b.negative() ? fln(abs(a)) : abs(a); }

// ---------------------------------------------------------------------------------------
// Conversions.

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
