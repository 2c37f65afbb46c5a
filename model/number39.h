// number39.h — NumberOps for the SDS 39-bit REAL (fortran/float39.h, the bit-exact twin
// of the FORTRAN II run-time's floating point), so that Program<Real39> runs the memo's
// program in the arithmetic the SDS 920 used.
//
// Example:
//   auto r = run_idp_start<sds::fortran::Real39>(appendix_e_deck(), {.typeouts = true});
//
// Constants and card data go through the run-time's decimal conversion (parse_real,
// truncating as 236SYS and the compiler do) of the shortest decimal form of the value,
// which for the memo's constants is their source text. ** is 230SYS (pow), SQRT, ABS,
// FIX, F output are the twin's.
//
// Known inaccuracies: the compiler's constant conversion is taken to equal the
// run-time's (fortran2.md §3.2 says both truncate); the typeouts use the twin's F
// output conversion, whose rounding of the 1965 run-time was never observed.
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
    std::snprintf(buf, sizeof buf, "%.15g", x);
    auto r = sds::fortran::parse_real(buf);
    return r ? *r : R(x);
  }
  static R lit(double x) { return decimal(x); }
  static R from_double(double x) { return decimal(x); }
  static double to_double(const R& x) { return static_cast<double>(x); }
  static R pow(const R& a, const R& b) { return sds::fortran::pow(a, b); }
  static R sqrt(const R& a) { return sds::fortran::sqrt(a); }
  static R abs(const R& a) { return sds::fortran::abs(a); }
  static R div(const R& a, const R& b) { return a / b; }  // b = 0: overflow indicator, largest value
  static long fix(const R& a) { return sds::fortran::fix(a); }
  static std::string format_f(const R& v, int w, int d) { return sds::fortran::format_f(v, w, d); }
};

}  // namespace sds::model
