// float39.h — the SDS 920 FORTRAN II REAL, bit-exact twin of the run-time's POPs.
//
//   Real39 x = 1.5;                       // words {01, 030000000}: low (exponent) first
//   Real39 y = Real39::from_words(02, 024000000);         // 2.5
//   (x * y).words()  == {00000002, 036000000}            // 3.75 (exact, so no bits lost)
//   parse_real("1.0E-5")->hi() == 024761326              // fortran2.md §4.2, truncated
//   (Real39(1.0) / Real39(3.0)).words() == {025252777, 025252525}  // truncated 1/3
//   format_f(Real39(60.0), 12, 6)  == "   60.000000"     // the memo's typeouts (App. E)
//   format_f(Real39(0.3), 10, 4)   == "    0.3000"
//
// Format (fortran2.md §4.2): a 39-bit two's-complement fraction F (binary point after the
// sign) and a 9-bit two's-complement exponent E, value F * 2^E. The HIGH word (sign + 23
// fraction bits) is register A and memory word n+1; the LOW word (fraction bits 24-38 in
// its bits 0-14, E in bits 15-23) is register B and memory word n. Zero is all bits 0.
// Every non-zero result is normalised: 0.5 <= |F| < 1, so a negative F lies in (-1, -0.5]
// (a fraction of -1.0 is turned into -0.5 * 2^(E+1), as RT63's multiply does).
//
// THE ALGORITHMS (designed once, implemented here and in fortran/runtime/fp.s; each
// step is what one or two 920 instructions compute, so both give identical bits):
//   f  = 39-bit fraction as an integer (units 2^-38), e = exponent; "48-bit form" of f
//   is f * 2^9, the A:B register image with the exponent field cleared.
//   NORMALISE(P, e): P a 48-bit signed value. P == 0 -> zero. Otherwise shift P left
//     while bits 0 and 1 agree (NOD), e -= shifts; f = P >> 9 (the exponent field is
//     cleared, i.e. truncation towards -inf); f == -1.0 -> -0.5, e += 1; e > 255 ->
//     OVERFLOW (indicator 017 set, result = largest magnitude with the sign of f:
//     F = +-(1 - 2^-38), E = 255); e < -256 -> 0 (underflow, silent).
//   FLA  x + y: a zero operand returns the other. Let ex >= ey (swap), d = min(ex-ey,
//     48). Both 48-bit forms are halved (RSH 1, exact: 9 spare bits), y's is shifted
//     right d more (RSH: what leaves bit 47 is lost, a negative y leaves ones), the two
//     are added double-length (the low words' carry by ADD into X bit 0, then ADC, as
//     the 1963 run-time does), NORMALISE(sum, ex + 1). Net effect: the sum to 2^-47 of
//     x's scale, then truncated once, so cancellation (m - 1.0) is exact.
//   FLS  x - y = x + FLN(y).
//   FLN  -x: exact (39-bit two's complement); a normalised value stays normalised.
//   FLM  x * y: on magnitudes, sign applied at the end (truncation towards zero).
//     xh, yh = high words; xl, yl = low fraction bits as positive words (bits 1-15).
//     P = MUL(xh,yh) + 2*(A(MUL(xh,yl)) + A(MUL(xl,yh)))   (A() = the high word of the
//     920's product; the AL*ML product is dropped), NORMALISE(P, ex + ey), negate.
//     (fp.s forms the halved P = xh*yh + A(..) + A(..) with NORMALISE(., ex + ey + 1):
//     the same bits, as P is even.)
//   FLD  x / y: y == 0 -> OVERFLOW (the memo divides by a zero PERIOD and goes on);
//     x == 0 -> 0. On magnitudes: N = 48-bit form of x halved; q,r = DIV(N, yh);
//     t = r - A(MUL(q, yl)), in (-2^23, 2^23); q2 = DIV((t:0)/2, yh) (halved so that DIV
//     cannot overflow); P = q*2^24 + 4*q2 (double-length, borrow/carry into q),
//     NORMALISE(P, ex - ey + 1), negate. This is RT63's Q + (R - Q*ML)/MH.
//   FLOAT i: NORMALISE(i * 2^24, 23) — exact.  FIX x: truncation towards zero; |x| < 1
//     -> 0; E > 23 -> OVERFLOW, result 037777777 or 040000000.
//   Decimal input (parse_real, the run-time's 236SYS): digits accumulate as v = v*10 +
//     FLOAT(digit) (exact up to 11 significant digits; later digits only move the
//     decimal exponent); then v * 10^p or v / 10^-p, 10^n being the FLM product of the
//     table 10^1, 10^2, 10^4, ..., 10^64 (truncated words, exact up to 10^16) over the
//     bits of n, in increasing order.
//   F output: t = |x| * 10^d + 0.5; hi = FIX(t / 10^6); lo = FIX(t - FLOAT(hi)*10^6)
//     (lo >= 10^6 -> lo -= 10^6, hi += 1); the digits of hi and lo (6 digits), the point
//     inserted d digits from the right, at least one digit before it, '-' if x < 0,
//     right-justified in w. E output: |x| = m * 10^p, 0.1 <= m < 1 (p estimated from the
//     binary exponent, then corrected by one FLM/FLD by 10), t = m * 10^d + 0.5 (10^d
//     -> p += 1), then `0.` d digits, `E`, blank or `-`, two digits.
//   SQRT, SIN, COS, ATAN: sequences of the operations above with the constants in
//     float39.cpp (kConst...), see each function's comment there.
//   EXP, ALOG: fixed point on the 920's MUL/DIV, as 1965 libraries were written (FLM and
//     FLA cost ~1.4 and ~1 ms, MUL 32 us). Values are 48-bit A:B fractions or word pairs
//     H*2^-23 + L*2^-44 (L a signed word: pairs add word by word, no carries; LDA L; CLB;
//     RSH 21; ADD H joins one). A pair times a pair is MUL(H,H) exactly plus the high
//     words of the two cross MULs; L of MUL(H,H) is its B shifted right 3 (RCY 3 with B
//     clear: a logical shift). EXP: n = nearest(x log2 e) from x's high word (to 1E-4);
//     r*2^47 = x*2^47 - n*ln2*2^47 modulo 2^48 (exact: the high bits cancel); exp(r)/2
//     by an economized degree-8 polynomial, rounded, * 2^(n+1). ALOG: y = m-1 or 2m-1,
//     normalised, z = y/(2+y) by two DIVs, ln m = 2z(1 + T(z^2)) (T degree 5), + e*ln2 at
//     e's scale, NORMALISE. Step for step in float39.cpp exp()/log(); 230SYS's ** is
//     EXP(y * ALOG(x)) with one FLM.
//
// Known inaccuracies (choices where the 1965 run-time is not known, fortran2.md §11):
//  - the exact instruction sequences of RT63 were not available; these algorithms follow
//    its description (truncation, no AL*ML term, Q + (R-Q*ML)/MH) but may differ in the
//    last bit from the 1965 code; add truncates towards -inf, mul/div towards zero;
//  - FLA of x and a tiny negative y (exponents 39..511 apart) gives x less one unit
//    (the truncated sum), not x;
//  - the function algorithms (Newton SQRT, Cody-Waite reduction + Taylor polynomials,
//    EXP and ALOG in fixed point) are ours, not Digitek's; accuracy: see the table in
//    README.md and fortran/runtime/README.md;
//  - SQRT of a negative, ALOG of x <= 0 set the overflow indicator (SQRT uses |x|,
//    ALOG returns the most negative value); SIN/COS lose accuracy for |x| > 51000;
//  - operands are assumed normalised (every POP leaves them so; a word pair from an
//    EQUIVALENCEd integer is not): an unnormalised divisor makes the 920's DIV overflow
//    in fp.s, which the twin does not model;
//  - F output of a value whose scaled form |x|*10^d exceeds 8.8E12 prints asterisks;
//  - a field too narrow for a number keeps its leftmost w characters (§11 #1);
//    an E exponent beyond 99 reports OEXP and prints its last two digits.
#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace sds::fortran {

using Word39 = std::uint32_t;  // a 24-bit machine word

class Real39 {
 public:
  constexpr Real39() = default;
  // Truncated towards zero to 39 bits, as the compiler stores constants (§3.2).
  Real39(double v);        // NOLINT(google-explicit-constructor): a number type
  Real39(int v);           // NOLINT: exact (FLOAT) for |v| < 2^23
  static Real39 from_long_double(long double v);
  static constexpr Real39 from_words(Word39 lo, Word39 hi) {
    Real39 r;
    r.lo_ = lo & 077777777;
    r.hi_ = hi & 077777777;
    return r;
  }

  constexpr Word39 lo() const { return lo_; }  // memory word n (register B)
  constexpr Word39 hi() const { return hi_; }  // memory word n+1 (register A)
  constexpr std::array<Word39, 2> words() const { return {lo_, hi_}; }

  // The 39-bit fraction (units 2^-38) and the exponent.
  std::int64_t fraction() const;
  int exponent() const;
  bool is_zero() const { return hi_ == 0; }
  bool negative() const { return (hi_ & 040000000) != 0; }

  long double to_long_double() const;
  explicit operator double() const { return static_cast<double>(to_long_double()); }

  friend bool operator==(const Real39& a, const Real39& b) {
    return a.lo_ == b.lo_ && a.hi_ == b.hi_;
  }
  friend std::partial_ordering operator<=>(const Real39& a, const Real39& b) {
    return a.to_long_double() <=> b.to_long_double();
  }

 private:
  Word39 lo_ = 0, hi_ = 0;
};

// The POPs (fortran2.md §4.3). Each may set the overflow indicator (location 017).
Real39 fla(Real39 x, Real39 y);   // FLA
Real39 fls(Real39 x, Real39 y);   // FLS
Real39 flm(Real39 x, Real39 y);   // FLM
Real39 fld(Real39 x, Real39 y);   // FLD
Real39 fln(Real39 x);             // FLN
Real39 float_int(std::int32_t i); // FLOAT / LTF / the FTx forms
std::int32_t fix(Real39 x);       // IFIX / XST / LTX (truncation towards zero)
// x * 2^n by exponent arithmetic (exact; overflow/underflow as NORMALISE).
Real39 scale(Real39 x, int n);

// The overflow indicator (location 017 of the run-time), per thread.
bool overflow_indicator();
void clear_overflow_indicator();
void set_overflow_indicator();

inline Real39 operator+(Real39 a, Real39 b) { return fla(a, b); }
inline Real39 operator-(Real39 a, Real39 b) { return fls(a, b); }
inline Real39 operator*(Real39 a, Real39 b) { return flm(a, b); }
inline Real39 operator/(Real39 a, Real39 b) { return fld(a, b); }
inline Real39 operator-(Real39 a) { return fln(a); }
inline Real39& operator+=(Real39& a, Real39 b) { return a = fla(a, b); }
inline Real39& operator-=(Real39& a, Real39 b) { return a = fls(a, b); }
inline Real39& operator*=(Real39& a, Real39 b) { return a = flm(a, b); }
inline Real39& operator/=(Real39& a, Real39 b) { return a = fld(a, b); }

// Library functions (fortran2.md §3.8), found by ADL so templates can call sqrt(x).
Real39 sqrt(Real39 x);
Real39 exp(Real39 x);
Real39 log(Real39 x);   // ALOG
Real39 sin(Real39 x);
Real39 cos(Real39 x);
Real39 atan(Real39 x);
Real39 pow(Real39 x, Real39 y);  // ** = EXP(y * ALOG(x)), as 230SYS; an integral y: powi
Real39 powi(Real39 x, std::int32_t n);  // ** with an INTEGER exponent: repeated squaring (FLM)
Real39 abs(Real39 x);
Real39 sign(Real39 a, Real39 b);  // SIGN: |a| with the sign of b
std::int32_t ipow(std::int32_t i, std::int32_t j);  // I**J through 230SYS, rounded
inline Real39 fabs(Real39 x) { return abs(x); }

// 10^n (0 <= n <= 127) as the conversions form it; nullopt beyond.
std::optional<Real39> power_of_ten(int n);

// Decimal input conversion of one field (236SYS): sign, digits, point, exponent (`E`,
// or a sign alone: `1.5-3`); blanks ignored; empty = 0. `implied_decimals` is FORMAT's d
// for a field without a point. On a bad character: nullopt and `error` names it.
std::optional<Real39> parse_real(std::string_view text, int implied_decimals = 0,
                                 std::string* error = nullptr);
std::optional<std::int32_t> parse_int(std::string_view text, std::string* error = nullptr);

// Output conversion as the run-time's FORMAT F, E and I do it (ASCII characters; the
// run-time types the same characters in SDS code). `error` receives OEXP.
std::string format_f(Real39 x, int w, int d);
std::string format_e(Real39 x, int w, int d, std::string* error = nullptr);
std::string format_i(std::int32_t i, int w);

// The octal image "00000001 20000000" (low word first, as memory holds it).
std::string octal_words(Real39 x);

}  // namespace sds::fortran
