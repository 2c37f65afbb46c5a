// typeout.h — the FORTRAN II output editing the memo's typeouts use (Fw.d, Iw), and the
// console typewriter "paper" that collects the typed records.
//
// Example:
//   fmt_f(-0.1079, 10, 4)  == "   -0.1079"     (F10.4, right-justified, leading zero)
//   fmt_i(1666, 5) + " RPM" == " 1666 RPM"     (FORMAT(/I5$ RPM$), statement 570)
//   Typewriter tw; tw.type({"ODP" + ...});     // a FORMAT that starts with '/' first
//                                              // types an empty record (fortran2.md §3.5)
//
// Known inaccuracies: rounding of the last digit is the host's (round to nearest); the
// 1965 run-time's output conversion was never observed (fortran2.md, header). A number
// too wide for its field is typed as w asterisks here; the SDS run-time dropped the
// characters that did not fit.
#pragma once

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "model/number.h"

namespace sds::model {

inline std::string fmt_f(double v, int w, int d) {
  char buf[64];
  if (!(v == v) || v > 1e30 || v < -1e30) return std::string(static_cast<size_t>(w), '*');
  int n = std::snprintf(buf, sizeof buf, "%*.*f", w, d, v);
  std::string s(buf, static_cast<size_t>(n));
  if (s == std::string(static_cast<size_t>(w - d - 3), ' ') + "-0." + std::string(static_cast<size_t>(d), '0'))
    s = std::string(static_cast<size_t>(w - d - 2), ' ') + "0." + std::string(static_cast<size_t>(d), '0');
  if (static_cast<int>(s.size()) > w) return std::string(static_cast<size_t>(w), '*');
  return s;
}

inline std::string fmt_i(long v, int w) {
  char buf[64];
  int n = std::snprintf(buf, sizeof buf, "%*ld", w, v);
  std::string s(buf, static_cast<size_t>(n));
  if (static_cast<int>(s.size()) > w) return std::string(static_cast<size_t>(w), '*');
  return s;
}

template <class T>
std::string NumberOps<T>::format_f(const T& v, int w, int d) {
  return fmt_f(to_double(v), w, d);
}
inline std::string NumberOps<double>::format_f(double v, int w, int d) { return fmt_f(v, w, d); }

// The typewriter paper. Program typeouts and the operator's keyed entries both land on
// it, in order, one record per line, as on the memo's Appendix E transcript.
class Typewriter {
 public:
  bool enabled = false;        // when off, nothing is formatted (fast runs)
  std::ostream* echo = nullptr;  // if set, each record is also written here as it is typed

  // One TYPE statement whose FORMAT starts with '/': an empty record, then the lines.
  void type(const std::vector<std::string>& records, bool leading_slash = true) {
    if (!enabled) return;
    if (leading_slash) put("");
    for (const auto& r : records) put(r);
  }
  void operator_keys(const std::string& entry) { if (enabled) put(entry); }
  const std::vector<std::string>& paper() const { return lines_; }
  void clear() { lines_.clear(); }

 private:
  void put(const std::string& s) {
    lines_.push_back(s);
    if (echo) *echo << s << '\n';
  }
  std::vector<std::string> lines_;
};

}  // namespace sds::model
