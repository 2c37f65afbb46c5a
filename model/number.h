// number.h — the number type the model is templated on, and the FORTRAN II library
// functions it needs (** , SQRT, ABS) for that type.
//
// Example:
//   using Ops = sds::model::NumberOps<double>;
//   double p = Ops::pow(3.27, 1.33);        // 4.8345…, as EXP(1.33*ALOG(3.27))
//   double v = Ops::to_double(Ops::lit(0.5));
//
// Why: the memo's program ran in the SDS 39-bit floating point of the FORTRAN II
// run-time. The model is written once, as a template on the number type T, so that the
// C++ twin of that format (fortran/float39.h, another engineer's work) can be plugged in
// by specialising NumberOps<T> — then the model predicts the emulated typeouts.
// A type T needs + - * / and comparison; NumberOps supplies the rest.
//
// Known inaccuracies: for double, x**y is exp(y*log(x)) as the FORTRAN II library
// routine 230SYS computes it (fortran2.md §3.4), which can differ from std::pow in the
// last bit; decimal constants are converted by the C++ compiler (round to nearest),
// whereas the SDS compiler truncates (fortran2.md §3.2); NumberOps<Real39>
// (number39.h) converts them as the original compiler does.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace sds::model {

// Raised for any condition the 1965 program would have died on (log of a negative
// number, a stroke that never ends, a deck that does not parse); carries a location.
struct ModelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class T>
struct NumberOps {
  static T lit(double x) { return T(x); }             // a FORTRAN constant such as 1.13
  static T from_double(double x) { return T(x); }     // data read from a card
  static T keyed(const std::string& s) { return T(std::stod(s)); }  // a value the operator keys
  static T from_int(int i) { return T(static_cast<double>(i)); }  // FLOAT(I) (LTF)
  static double to_double(const T& x) { return static_cast<double>(x); }
  // A**B for real A, B: FORTRAN II calls 230SYS = EXP(B*ALOG(A)); A must be > 0.
  static T pow(const T& a, const T& b) { return T(std::exp(static_cast<double>(b) * std::log(static_cast<double>(a)))); }
  static T sqrt(const T& a) { return T(std::sqrt(static_cast<double>(a))); }
  static T abs(const T& a) { return a < T(0) ? -a : a; }
  // a/b where b may be 0 (the memo divides by PERIOD = 0 on an IDP start, A11).
  static T div(const T& a, const T& b) { return a / b; }
  static long fix(const T& a) { return static_cast<long>(static_cast<double>(a)); }
  static std::string format_f(const T& v, int w, int d);  // defined in typeout.h
};

template <>
struct NumberOps<double> {
  static double lit(double x) { return x; }
  static double from_double(double x) { return x; }
  static double keyed(const std::string& s) { return std::stod(s); }
  static double from_int(int i) { return i; }
  static double to_double(double x) { return x; }
  static double pow(double a, double b) { return std::exp(b * std::log(a)); }
  static double sqrt(double a) { return std::sqrt(a); }
  static double abs(double a) { return std::fabs(a); }
  static double div(double a, double b) { return a / b; }  // IEEE: ±Inf for b = 0
  static long fix(double a) {
    if (!(a == a) || a > 2e9 || a < -2e9) return 0;
    return static_cast<long>(a);
  }
  static std::string format_f(double v, int w, int d);  // defined in typeout.h
};

}  // namespace sds::model
