// float39.h — the SDS 920 FORTRAN II REAL, bit-exact twin of the run-time's POPs and
// library functions, which are those of the surviving 1965 system: the 1963 run-time's
// POPs (frun.bo, "RT63", repaired as ../shared/reference/rt63-arithmetic.md says) and the
// 1965-66 library's functions (flib_corrected).
//
//   Real39 x = 1.5;                       // words {01, 030000000}: low (exponent) first
//   Real39 y = Real39::from_words(02, 024000000);         // 2.5
//   (x * y).words()  == {00000002, 036000000}            // 3.75 (exact, so no bits lost)
//   (Real39(1.0) - Real39(3.0)).words() == {01, 040000000}  // -2.0 as -1.0 * 2^1 (NOD)
//   parse_real("1.0E-5")->hi() == 024761326              // fortran2.md §4.2, truncated
//   (Real39(1.0) / Real39(3.0)).words() == {025252777, 025252525}  // truncated 1/3
//   format_f(Real39(60.0), 12, 6)  == "   60.000000"     // the memo's typeouts (App. E)
//   sqrt(Real39(2.0)).words() == {046376001, 026501171}  // the 1965 library's SQRT
//
// Format (fortran2.md §4.2): a 39-bit two's-complement fraction F (binary point after the
// sign) and a 9-bit two's-complement exponent E, value F * 2^E. The HIGH word (sign + 23
// fraction bits) is register A and memory word n+1; the LOW word (fraction bits 24-38 in
// its bits 0-14, E in bits 15-23) is register B and memory word n. Zero is all bits 0.
// Results are normalised as the 920's NOD leaves them: 0.5 <= F < 1, or -1 <= F < -0.5,
// so a negative power of two comes out as a fraction of -1.0 (-0.5 is -1.0 * 2^-1) where
// the compiler writes -0.5 * 2^e (Real39(double)); both forms are the same value.
//
// THE POPS (tests/fortran/original_test.cpp holds fortran/runtime/fp.s to RT63's on
// 100,000 operand pairs each; runtime_test.cpp holds this twin to fp.s). P = a 48-bit A:B
// image (the fraction * 2^9, exponent field clear), e the exponent:
//   FLA/FLS  a zero operand is one whose high word is 0. The image of the operand with the
//     smaller exponent is shifted right by the difference (39 places for 64 or more), its
//     bits below 2^-38 cleared (towards minus infinity); the sum or difference with the
//     other image is exact. If it overflowed 48 bits it is halved with its true sign and
//     e + 1; otherwise NOD (up to 38 places; zero gets exponent 0). FLS subtracts after
//     the alignment, so x - y is not x + (-y).
//   FLM  P = MUL(XH, YH) + 4 * (A(MUL(XL', YH)) + A(MUL(YL', XH))): XL', YL' the low
//     fraction words shifted right 2 logically ("FORCE +"), A() the high word of the 920's
//     product; XL*YL dropped. e = ex + ey, NOD up to 4 places. A product high word of 0 or
//     -1.0 with no low fraction bits is not normalised: 0 as it is, -1.0 rotated right 1.
//   FLD  Q, R = DIV((X's image)/4, YH) (a DIV overflow, y = 0 among them: OVERFLOW with
//     the quotient's sign); q2 = DIV(R/2 - Q*YL' double length, YH); P = Q*2^24 + 4*q2,
//     e = ex - ey + 2, NOD 4.
//   FLN  exact; -(-1.0 * 2^e) = 0.5 * 2^(e+1). FLOAT: NOD up to 23 from exponent 23 (-2^k
//     gives a fraction of -1.0). FIX: the magnitude (by FLN) shifted right 23 - e, the
//     sign put back; e < 0 or e > 23 gives 0, no indicator.
//   RANGE after NOD (FLM, FLD, FLN: e > 255 or e < -256; FLA/FLS: e < -256, or e + 1 > 255
//     for a halved sum): the exponent's low 9 bits are what decides: a field of -256..-2
//     is OVERFLOW (indicator 017 = 040000000; the largest magnitude of the sign: F = 1 -
//     2^-38, or F = -1.0, E = 255), any other 0 (so a quotient exponent of 511 or more
//     comes out 0).
//   DPM  A:B times a memory pair as 48-bit fractions, the high 48 bits (as FLM's formula,
//     without the exponents); XMP the low 24 bits of the product; XDV the 920's DIV of A
//     (by zero: its overflow result, OV on).
//
// THE LIBRARY (fortran/runtime/math*.s; each function's comment in float39.cpp): SQRT,
// EXP, ALOG, SIN, COS, ATAN and ** (230SYS) in fixed point on MUL, DIV and DPM, step for
// step the 1965-66 decks (a register model, Regs in float39.cpp, executes each step as
// the 920 does). Errors type a message (library_errors()) and go on: SQRT of a negative
// gives SQRT(-x); ALOG of x <= 0 gives 0; EXP beyond 2^255 the largest value; 0**0 1.0;
// a negative base with a non-integral exponent (-x)**y. None sets the indicator.
//
// DECIMAL CONVERSION (parse_real, format_f, format_e: the run-time's 236SYS and the F, E
// output of conv.s) is this project's own, built on the POPs above: the 1965-66 run-time's
// conversions are lost (its deck is truncated; RT63's I/O does not fit the 1965 library).
//   Decimal input: digits accumulate as v = v*10 + FLOAT(digit) (exact up to 11
//     significant digits; later digits only move the decimal exponent); then v * 10^p or
//     v / 10^-p by FLM/FLD, 10^n being the FLM product of the table 10^1, 10^2, 10^4, ...,
//     10^64 (truncated words, exact up to 10^16) over the bits of n, in increasing order.
//     So a keyed 725.1699 is FLD(7251699.0, 10^4), truncated: 0.9744 units of bit 39
//     below 725.1699 (words 064417012 026522557), where the original compiler's constant
//     (compiler_real: 48 bits, a tenth 4.1e-14 high per place) is one unit more, 0.0256
//     above (064420012 026522557); fortran/runtime/README.md.
//   F output: t = |x| * 10^d + 0.5; hi = FIX(t / 10^6); lo = FIX(t - FLOAT(hi)*10^6)
//     (lo >= 10^6 -> lo -= 10^6, hi += 1); the digits of hi and lo (6 digits), the point
//     inserted d digits from the right, at least one digit before it, '-' if x < 0,
//     right-justified in w. E output: |x| = m * 10^p, 0.1 <= m < 1 (p estimated from the
//     binary exponent, then corrected by one FLM/FLD by 10), t = m * 10^d + 0.5 (10^d
//     -> p += 1), then `0.` d digits, `E`, blank or `-`, two digits.
//
// Known inaccuracies:
//  - the operands are assumed normalised (every POP and function leaves them so; a word
//    pair from an EQUIVALENCEd integer is not): the 1965 routines index their tables by
//    fraction bits, and with an unnormalised argument ALOG's would run off its table (the
//    twin gives up after 64 steps where the 920 would go on with whatever it finds);
//  - FIX of |x| >= 2^23 is 0, as in RT63 (no overflow indicator);
//  - F output of a value whose scaled form |x|*10^d exceeds 8.8E12 prints asterisks;
//  - a field too narrow for a number keeps its leftmost w characters (fortran2.md §11 #1);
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
// x * 2^n by exponent arithmetic (exact; out of range: the largest value with the
// indicator set, or 0).
Real39 scale(Real39 x, int n);
// DPM: A:B times the memory pair (low word mlo, high mhi) as 48-bit fractions, the high 48
// bits as {A, B} (the 1965 library's EXP, ALOG, SIN, COS and ATAN work with it).
std::array<Word39, 2> dpm(Word39 a, Word39 b, Word39 mlo, Word39 mhi);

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
Real39 pow(Real39 x, Real39 y);  // ** (230SYS): EXP(y * ALOG(x)); y = 2.0: x*x; x < 0, x = 0: see .cpp
Real39 atan_yx(Real39 y, Real39 x);  // ATQA, the two-argument ATAN of the 1965 deck
// The IFIX deck's AINT (FLOAT of IFIX: beyond the 24-bit integers, what FIX makes of x),
// the AMOD deck's -(FLOAT(IFIX(x/y))*y - x) (y = 0: x, the indicator set by FLD) and the
// DIM deck's x - y, 0 when negative, each the 1965-66 deck's sequence of POPs.
Real39 aint(Real39 x);
Real39 amod(Real39 x, Real39 y);
Real39 dim(Real39 x, Real39 y);
Real39 abs(Real39 x);
Real39 sign(Real39 a, Real39 b);  // SIGN: |a| with the sign of b
std::int32_t ipow(std::int32_t i, std::int32_t j);  // I**J (230SYS): repeated XMP
inline Real39 fabs(Real39 x) { return abs(x); }

// The library functions' error messages since the last clear, as the run-time types them
// (ERR code, then the function goes on): "SQRT", "LOG", "EXP", "0**N", "N**F", blank-separated.
const std::string& library_errors();
void clear_library_errors();

// 10^n (0 <= n <= 127) as the conversions form it; nullopt beyond.
std::optional<Real39> power_of_ten(int n);

// Decimal input conversion of one field (236SYS): sign, digits, point, exponent (`E`,
// or a sign alone: `1.5-3`); blanks ignored; empty = 0. `implied_decimals` is FORMAT's d
// for a field without a point. On a bad character: nullopt and `error` names it.
std::optional<Real39> parse_real(std::string_view text, int implied_decimals = 0,
                                 std::string* error = nullptr);
std::optional<std::int32_t> parse_int(std::string_view text, std::string* error = nullptr);

// A REAL constant as written in a FORTRAN statement ("1.E-5", ".25E+2", "386.4", "12"),
// unsigned, as the original Digitek compiler converts it (its own algorithm, not
// 236SYS's: usually the truncated value, now and then one unit of bit 39 above it, e.g.
// 0.4 is 031463777 031463146 where parse_real gives one unit less). nullopt when out of
// range or not a number. The compiler (fortran/codegen.cpp) and the native model's
// constants (model/number39.h) both use it.
std::optional<Real39> compiler_real(std::string_view text);

// Output conversion as the run-time's FORMAT F, E and I do it (ASCII characters; the
// run-time types the same characters in SDS code). `error` receives OEXP.
std::string format_f(Real39 x, int w, int d);
std::string format_e(Real39 x, int w, int d, std::string* error = nullptr);
std::string format_i(std::int32_t i, int w);

// The octal image "00000001 20000000" (low word first, as memory holds it).
std::string octal_words(Real39 x);

}  // namespace sds::fortran
