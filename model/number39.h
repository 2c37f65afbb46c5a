// number39.h — NumberOps for the SDS 39-bit REAL (fortran/float39.h, the bit-exact twin
// of the FORTRAN II run-time's floating point), so that Program<Real39> runs the memo's
// program in the arithmetic the SDS 920 used.
//
// Example:
//   auto r = run_idp_start<sds::fortran::Real39>(appendix_e_deck(), {.typeouts = true});
//
// Constants go through the original compiler's conversion (compiler_real), card data and
// keyed values through the run-time's (parse_real, 236SYS), each of the shortest decimal
// form of the value, which for the memo's constants and the Appendix E deck is their
// text (keyed values are converted from the characters keyed). ** is 230SYS (pow); SQRT,
// ABS, FIX, FLOAT and the F output are the twin's, as the run-time's.
//
// Known inaccuracies: a card field whose text is not its shortest form (".30" on a card,
// "0.3" here) is converted from the shortest form; 236SYS gives the same words for every
// field of the Appendix E deck.
#pragma once

#include <cstdio>

#include "fortran/float39.h"
#include "model/number.h"

namespace sds::model {

template <>
struct NumberOps<sds::fortran::Real39> {
  using R = sds::fortran::Real39;
  static R decimal(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.15G", x);
    auto r = sds::fortran::parse_real(buf);
    return r ? *r : R(x);
  }
  // A constant of the listing as the original compiler converts it (compiler_real) from
  // its shortest decimal form, which for the memo's constants is their source text.
  static R lit(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.15G", x < 0 ? -x : x);
    auto r = sds::fortran::compiler_real(buf);
    if (!r) return R(x);
    return x < 0 ? -*r : *r;
  }
  static R from_double(double x) { return decimal(x); }
  // What ACCEPT 605 (F12.6) makes of the keyed characters: 236SYS's conversion.
  static R keyed(const std::string& s) {
    auto r = sds::fortran::parse_real(s, 6);
    return r ? *r : decimal(std::stod(s));
  }
  static R from_int(int i) { return sds::fortran::float_int(i); }
  static double to_double(const R& x) { return static_cast<double>(x); }
  static R pow(const R& a, const R& b) { return sds::fortran::pow(a, b); }
  static R sqrt(const R& a) { return sds::fortran::sqrt(a); }
  static R abs(const R& a) { return sds::fortran::abs(a); }
  static R div(const R& a, const R& b) { return a / b; }  // b = 0: overflow indicator, largest value
  static long fix(const R& a) { return sds::fortran::fix(a); }
  static std::string format_f(const R& v, int w, int d) { return sds::fortran::format_f(v, w, d); }
};

}  // namespace sds::model
