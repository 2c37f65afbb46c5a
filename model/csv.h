// csv.h — the model's CSV output: doubles with round-trip precision, one header row.
//
// Example:
//   CsvRow r;  r << 1 << 0.1 << 1.0 / 3 << std::nan("") << "ok, 2";
//   r.str() == "1,0.1,0.3333333333333333,nan,\"ok, 2\""
//   std::stod("0.3333333333333333") == 1.0 / 3        // every double reads back exactly
//
// Why std::to_chars: its shortest form is the fewest digits that read back to the same
// double (so 0.1 stays "0.1", not 0.10000000000000001), without locale, and without the
// 17-digit noise of %.17g. Infinities and NaN print as "inf", "-inf" and "nan", which
// pandas' read_csv and std::strtod both accept. The units of every column are in
// docs/MODEL.md.
//
// Text fields with a comma, a quote or a line break are quoted (RFC 4180), so a model
// error's message can go in a column.
//
// Known inaccuracies: none known.
#pragma once

#include <charconv>
#include <string>
#include <string_view>

namespace sds::model {

// The shortest decimal text that reads back to exactly `v`.
inline std::string csv_double(double v) {
  char buf[40];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A text field, quoted when it must be.
inline std::string csv_text(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + '"';
}

// One CSV line built field by field (commas between fields, no trailing newline).
class CsvRow {
 public:
  CsvRow& operator<<(double v) { return add(csv_double(v)); }
  CsvRow& operator<<(int v) { return add(std::to_string(v)); }
  CsvRow& operator<<(long v) { return add(std::to_string(v)); }
  CsvRow& operator<<(bool v) { return add(v ? "1" : "0"); }
  CsvRow& operator<<(std::string_view s) { return add(csv_text(s)); }
  CsvRow& operator<<(const char* s) { return add(csv_text(s)); }
  const std::string& str() const { return line_; }

 private:
  CsvRow& add(const std::string& field) {
    if (!first_) line_ += ',';
    first_ = false;
    line_ += field;
    return *this;
  }
  std::string line_;
  bool first_ = true;
};

}  // namespace sds::model
