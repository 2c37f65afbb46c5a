// deck.cpp — reading the statement-105 parameter deck (see deck.h for the layout).
//
// Example: parse_deck("60.\n...", "x.deck") reads eight cards into Deck; a ninth card,
// a letter in a field or a missing card gives "x.deck:N: ..." as a ModelError.
//
// Known inaccuracies: see deck.h.
#include "model/deck.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "model/number.h"
#include "model/typeout.h"
#include "emulator/input_file.h"

namespace sds::model {
namespace {

constexpr int kFieldsPerCard[8] = {1, 6, 5, 6, 4, 6, 3, 4};  // FORMAT 505

// One F12.6 field (blank → 0, no point → six implied decimals).
double convert_field(const std::string& field, const std::string& where, int col) {
  std::string s;
  for (char ch : field)
    if (ch != ' ') s += ch;
  if (s.empty()) return 0.0;
  size_t i = 0;
  double sign = 1;
  if (s[i] == '+' || s[i] == '-') sign = s[i++] == '-' ? -1 : 1;
  double mant = 0;
  int digits = 0, frac = -1;
  for (; i < s.size(); ++i) {
    char ch = s[i];
    if (std::isdigit(static_cast<unsigned char>(ch))) {
      mant = mant * 10 + (ch - '0');
      ++digits;
      if (frac >= 0) ++frac;
    } else if (ch == '.' && frac < 0) {
      frac = 0;
    } else {
      break;
    }
  }
  int exp10 = 0;
  if (i < s.size()) {
    size_t j = i;
    if (s[j] == 'E' || s[j] == 'e') ++j;
    if (j == i && s[j] != '+' && s[j] != '-')
      throw ModelError(where + ": column " + std::to_string(col) + ": bad character '" + s.substr(i, 1) +
                       "' in F12.6 field \"" + field + "\"");
    int esign = 1;
    if (j < s.size() && (s[j] == '+' || s[j] == '-')) esign = s[j++] == '-' ? -1 : 1;
    if (j >= s.size()) throw ModelError(where + ": column " + std::to_string(col) + ": exponent without digits in \"" + field + "\"");
    int e = 0;
    for (; j < s.size(); ++j) {
      if (!std::isdigit(static_cast<unsigned char>(s[j])))
        throw ModelError(where + ": column " + std::to_string(col) + ": bad character '" + s.substr(j, 1) +
                         "' in F12.6 field \"" + field + "\"");
      e = std::min(e * 10 + (s[j] - '0'), 100000);  // far past any double: no overflow of e
    }
    exp10 = esign * e;
  }
  if (digits == 0) throw ModelError(where + ": column " + std::to_string(col) + ": no digits in F12.6 field \"" + field + "\"");
  int scale = (frac < 0 ? 6 : frac) - exp10;  // F12.6: six implied decimals without a point
  // Exact decimal → nearest double: build the decimal string and let strtod round.
  double v = mant;
  if (scale != 0) {
    std::string t = std::to_string(static_cast<long long>(mant)) + "e" + std::to_string(-scale);
    v = std::strtod(t.c_str(), nullptr);
  }
  if (!std::isfinite(v))
    throw ModelError(where + ": column " + std::to_string(col) + ": value out of range in F12.6 field \"" + field + "\"");
  return sign * v;
}

std::vector<double> split_card(const std::string& line, int nfields, const std::string& where) {
  std::vector<double> out;
  size_t pos = 0;
  int col = 1;
  for (int f = 0; f < nfields; ++f) {
    if (pos >= line.size()) {
      out.push_back(0.0);  // short card: the remaining fields are blank
      continue;
    }
    // A field ends after 12 columns or at a comma, whichever comes first.
    size_t end = pos, limit = std::min(line.size(), pos + 12);
    while (end < limit && line[end] != ',') ++end;
    out.push_back(convert_field(line.substr(pos, end - pos), where, col));
    pos = (end < line.size() && line[end] == ',') ? end + 1 : end;
    col = static_cast<int>(pos) + 1;
  }
  std::string rest = pos < line.size() ? line.substr(pos) : "";
  for (char ch : rest)
    if (ch != ' ' && ch != ',' && ch != '\r')
      throw ModelError(where + ": column " + std::to_string(col) + ": more than " + std::to_string(nfields) +
                       " fields on this card (FORMAT 505 wants " + std::to_string(nfields) + ")");
  return out;
}

}  // namespace

Deck parse_deck(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string line;
  std::vector<double> v;
  int card = 0, lineno = 0, last_line = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line[0] == '#') continue;
    if (card == 8) {
      bool blank = line.find_first_not_of(" \t") == std::string::npos;
      if (blank) continue;
      throw ModelError(where + ":" + std::to_string(lineno) + ": extra card: statement 105 reads eight cards");
    }
    if (line.find('\t') != std::string::npos)
      throw ModelError(where + ":" + std::to_string(lineno) + ": tab on a card; use spaces (12-column fields)");
    if (line.size() > 72)
      throw ModelError(where + ":" + std::to_string(lineno) + ": card longer than 72 columns");
    auto f = split_card(line, kFieldsPerCard[card], where + ":" + std::to_string(lineno));
    v.insert(v.end(), f.begin(), f.end());
    ++card;
    last_line = lineno;
  }
  if (card < 8)
    throw ModelError(where + ":" + std::to_string(last_line + 1) + ": only " + std::to_string(card) +
                     " cards; statement 105 reads eight (1,6,5,6,4,6,3,4 fields)");
  Deck d;
  d.source = where;
  size_t k = 0;
  d.C[12] = v[k++];
  for (int i = 15; i <= 35; ++i) d.C[static_cast<size_t>(i)] = v[k++];
  d.AB = v[k++]; d.AC = v[k++]; d.AD = v[k++];
  d.CYB = v[k++]; d.CYC = v[k++]; d.CYD = v[k++];
  d.W = v[k++]; d.YOML = v[k++]; d.VREC = v[k++];
  d.XK1 = v[k++]; d.XK2 = v[k++]; d.XK4 = v[k++]; d.XK5 = v[k++];
  return d;
}

Deck read_deck_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ModelError(path + ":0: cannot open the deck file");
  std::string text, error;
  if (!read_limited(f, path, kMaxSourceBytes, "model deck", text, error)) throw ModelError(error);
  return parse_deck(text, path);
}

Deck appendix_e_deck() {
  // The transcript's "1/" dump (memo App. E), with W = 23.57 (gasifier-notes A3).
  static const char* text =
      "60.\n"
      "3.27        4.48        300.0       19.7        14.12       14.7\n"
      "1.4         1.4         1.33        1.4         1.35\n"
      ".00005      70.0        293.0       200.0       1500.0      0.0\n"
      "0.0         0.0         0.0         0.0\n"
      "7.4315      63.455      9.621       6.257       5.921       0.0\n"
      "23.57       5.25        6912.0\n"
      ".00433      .0216       0.65        4.43\n";
  return parse_deck(text, "appendix-e (built in)");
}

std::vector<std::string> format_deck_dump(const Deck& d) {
  // FORMAT(/$1/$F12.6/6F12.6/5F12.6/6F12.6/4F12.6/6F12.6/3F12.6), statement 510.
  std::vector<double> v;
  v.push_back(d.C[12]);
  for (int i = 15; i <= 35; ++i) v.push_back(d.C[static_cast<size_t>(i)]);
  for (double x : {d.AB, d.AC, d.AD, d.CYB, d.CYC, d.CYD, d.W, d.YOML, d.VREC}) v.push_back(x);
  std::vector<std::string> lines;
  size_t k = 0;
  const int per[7] = {1, 6, 5, 6, 4, 6, 3};
  for (int c = 0; c < 7; ++c) {
    std::string s = c == 0 ? "1/" : "";
    for (int f = 0; f < per[c]; ++f) s += fmt_f(v[k++], 12, 6);
    lines.push_back(s);
  }
  return lines;
}

}  // namespace sds::model
