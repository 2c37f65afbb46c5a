// card_source.cpp — see card_source.h.
#include "card_source.h"

#include <cctype>
#include <sstream>

namespace sds::listings_test {
namespace {

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(' ');
  return s.substr(b, e - b + 1);
}

std::string squeeze(const std::string& s) {
  std::string r;
  for (char c : s)
    if (c != ' ') r += c;
  return r;
}

bool starts(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

// The characters of an 026 key punch as the SDS card reader converts them (fortran2.md
// §3.1, sds-software README §3.4): letters, digits, blank and = + - * / ( ) , . $ '.
bool card_char(char c) {
  if (std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)))
    return true;
  return std::string(" =+-*/(),.$'").find(c) != std::string::npos;
}

// Index of the ')' matching the '(' at s[open], or npos.
size_t match_paren(const std::string& s, size_t open) {
  int depth = 0;
  bool in_text = false;
  for (size_t i = open; i < s.size(); ++i) {
    if (s[i] == '$') in_text = !in_text;
    if (in_text) continue;
    if (s[i] == '(') ++depth;
    if (s[i] == ')' && --depth == 0) return i;
  }
  return std::string::npos;
}

// Splits at depth-0 commas.
std::vector<std::string> split_top(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : s) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

std::string strip_zeros(const std::string& s) {
  size_t i = s.find_first_not_of('0');
  return i == std::string::npos ? "0" : s.substr(i);
}

// Leading digits of s from pos.
std::string digits_at(const std::string& s, size_t pos) {
  std::string d;
  while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) d += s[pos++];
  return d;
}

// Identifiers of an expression in textual order; a number's exponent letter is skipped.
void scan_names(const std::string& s, std::vector<NameUse>& out) {
  size_t i = 0;
  while (i < s.size()) {
    char c = s[i];
    if (std::isalpha(static_cast<unsigned char>(c))) {
      size_t j = i;
      while (j < s.size() && std::isalnum(static_cast<unsigned char>(s[j]))) ++j;
      out.push_back({s.substr(i, j - i), false, j < s.size() && s[j] == '('});
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      size_t j = i;
      while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.')) ++j;
      if (j < s.size() && s[j] == 'E' && j + 1 < s.size() &&
          (std::isdigit(static_cast<unsigned char>(s[j + 1])) || s[j + 1] == '+' ||
           s[j + 1] == '-')) {
        ++j;
        if (s[j] == '+' || s[j] == '-') ++j;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      }
      i = j;
    } else {
      ++i;
    }
  }
}

bool has_top_level(const std::string& s, char what) {
  int depth = 0;
  for (char c : s) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == what && depth == 0) return true;
  }
  return false;
}

// The statement keywords whose operand begins with a FORMAT label (fortran2.md §3.6).
const char* const kIoWords[] = {"ACCEPTTAPE", "PUNCHTAPE", "ACCEPT", "TYPE", "READ", "PRINT",
                                "PUNCH"};

}  // namespace

Deck read_deck(const std::string& text, const std::string& file,
               const std::set<std::string>& idents) {
  Deck deck;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  Unit cur;
  cur.file = file;
  bool have_stmt = false;
  int last_cont = 0;
  auto err = [&](int ln, const std::string& m) {
    deck.errors.push_back(file + ":" + std::to_string(ln) + ": " + m);
  };
  auto flush_unit = [&]() {
    if (cur.statements.empty()) return;
    if (cur.name.empty()) cur.name = "$$$$$$$$";
    deck.units.push_back(cur);
    cur = Unit{};
    cur.file = file;
  };
  auto finish_stmt = [&]() {
    if (!have_stmt) return;
    Statement& s = cur.statements.back();
    s.squeezed = squeeze(s.text);
    const std::string& q = s.squeezed;
    if (starts(q, "FORMAT(")) {
      s.kind = Kind::Format;
    } else if (starts(q, "DIMENSION") || starts(q, "COMMON") || starts(q, "EQUIVALENCE")) {
      s.kind = Kind::Declaration;
    } else if (starts(q, "SUBROUTINE") || starts(q, "FUNCTION")) {
      s.kind = Kind::Header;
      std::string rest = q.substr(starts(q, "SUBROUTINE") ? 10 : 8);
      cur.function = starts(q, "FUNCTION");
      size_t p = rest.find('(');
      cur.name = rest.substr(0, p);
      if (p != std::string::npos) {
        size_t e = match_paren(rest, p);
        for (auto& a : split_top(rest.substr(p + 1, e - p - 1))) cur.dummies.push_back(a);
      }
      if (cur.statements.size() != 1) err(s.line, cur.name + ": SUBROUTINE/FUNCTION is not the first statement");
    } else if (q == "END") {
      s.kind = Kind::End;
    }
    have_stmt = false;
    if (s.kind == Kind::End) flush_unit();
  };

  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() > 80) {
      err(n, "card longer than 80 columns (" + std::to_string(line.size()) + ")");
      continue;
    }
    bool bad = false;
    for (size_t i = 0; i < line.size(); ++i)
      if (!card_char(line[i])) {
        err(n, "column " + std::to_string(i + 1) + ": character '" + std::string(1, line[i]) +
                   "' is not on the card code");
        bad = true;
        break;
      }
    if (bad) continue;
    if (trim(line).empty()) {
      err(n, "blank card");
      continue;
    }
    if (line[0] == 'C') continue;  // comment card
    line.resize(80, ' ');
    std::string lab = line.substr(0, 5), cont = line.substr(5, 1), body = line.substr(6, 66),
                id = trim(line.substr(72, 8));
    if (!id.empty() && !idents.count(id))
      err(n, "columns 73-80 '" + id + "' are not an identification code: statement past column 72?");
    if (!id.empty() && line[72] == ' ')
      err(n, "identification '" + id + "' does not start in column 73");
    std::string tl = trim(lab);
    if (!tl.empty() && !all_digits(tl)) err(n, "label field '" + tl + "' is not numeric");
    if (!tl.empty() && all_digits(tl) && strip_zeros(tl) == "0") err(n, "label 0");
    bool continuation = cont != " " && cont != "0";
    if (continuation) {
      if (!have_stmt) {
        err(n, "continuation card without a statement before it");
        continue;
      }
      if (!tl.empty()) err(n, "continuation card with a label");
      if (!std::isdigit(static_cast<unsigned char>(cont[0])) || cont[0] - '0' != last_cont + 1)
        err(n, "continuation mark '" + cont + "' out of sequence (expected " +
                   std::to_string(last_cont + 1) + ")");
      last_cont = std::isdigit(static_cast<unsigned char>(cont[0])) ? cont[0] - '0' : last_cont + 1;
      cur.statements.back().text += body;
      continue;
    }
    finish_stmt();
    Statement s;
    s.line = n;
    s.label = tl.empty() ? "" : strip_zeros(tl);
    s.text = body;
    s.ident = id;
    if (trim(body).empty()) err(n, "card with no statement");
    cur.statements.push_back(s);
    have_stmt = true;
    last_cont = 0;
  }
  finish_stmt();
  if (!cur.statements.empty()) err(n, (cur.name.empty() ? "main program" : cur.name) + ": no END card");
  return deck;
}

std::vector<LabelRef> label_references(const Unit& u, std::vector<std::string>& errors) {
  std::vector<LabelRef> refs;
  auto err = [&](const Statement& s, const std::string& m) {
    errors.push_back(u.file + ":" + std::to_string(s.line) + ": " + m);
  };
  auto labels_list = [&](const Statement& s, const std::string& list, RefKind k) {
    for (auto& l : split_top(list)) {
      if (!all_digits(l))
        err(s, "'" + l + "' is not a statement label");
      else
        refs.push_back({strip_zeros(l), k, s.line});
    }
  };
  for (const Statement& s : u.statements) {
    if (s.kind != Kind::Executable) continue;
    const std::string& q = s.squeezed;
    if (starts(q, "GOTO")) {
      std::string r = q.substr(4);
      if (!r.empty() && r[0] == '(') {
        size_t e = match_paren(r, 0);
        if (e == std::string::npos) { err(s, "unbalanced parentheses"); continue; }
        labels_list(s, r.substr(1, e - 1), RefKind::Control);
        std::string var = r.substr(e + 1);
        if (!var.empty() && var[0] == ',') var = var.substr(1);
        if (var.empty() || !std::isalpha(static_cast<unsigned char>(var[0])))
          err(s, "computed GO TO without an index variable");
      } else if (all_digits(r)) {
        refs.push_back({strip_zeros(r), RefKind::Control, s.line});
      } else if (r.empty() || !std::isalpha(static_cast<unsigned char>(r[0]))) {
        err(s, "GO TO without a label");
      }
    } else if (starts(q, "IF(")) {
      size_t e = match_paren(q, 2);
      if (e == std::string::npos) { err(s, "unbalanced parentheses"); continue; }
      std::string cond = q.substr(3, e - 3), rest = q.substr(e + 1);
      size_t want = (starts(cond, "SENSESWITCH") || starts(cond, "SENSELIGHT")) ? 2 : 3;
      auto parts = split_top(rest);
      if (parts.size() != want)
        err(s, "IF with " + std::to_string(parts.size()) + " labels, expected " + std::to_string(want));
      labels_list(s, rest, RefKind::Control);
    } else if (starts(q, "DO") && q.size() > 2 && std::isdigit(static_cast<unsigned char>(q[2])) &&
               has_top_level(q, '=') && has_top_level(q, ',')) {
      refs.push_back({strip_zeros(digits_at(q, 2)), RefKind::DoEnd, s.line});
    } else if (starts(q, "ASSIGN")) {
      std::string d = digits_at(q, 6);
      if (d.empty() || q.substr(6 + d.size(), 2) != "TO") err(s, "ASSIGN without 'n TO'");
      else refs.push_back({strip_zeros(d), RefKind::Assign, s.line});
    } else if (starts(q, "CALL") || starts(q, "PAUSE") || starts(q, "STOP") || q == "CONTINUE" ||
               q == "RETURN" || starts(q, "SENSELIGHT")) {
      // no labels
    } else {
      bool io = false;
      for (const char* w : kIoWords)
        if (starts(q, w)) {
          std::string d = digits_at(q, std::string(w).size());
          if (d.empty()) err(s, std::string(w) + " without a FORMAT label");
          else refs.push_back({strip_zeros(d), RefKind::Format, s.line});
          io = true;
          break;
        }
      if (!io && !has_top_level(q, '=')) err(s, "unrecognised statement '" + q + "'");
    }
  }
  return refs;
}

std::vector<NameUse> names_in_order(const Unit& u) {
  std::vector<NameUse> out;
  for (const Statement& s : u.statements) {
    if (s.kind != Kind::Executable) continue;
    const std::string& q = s.squeezed;
    if (starts(q, "CALL")) {
      std::string r = q.substr(4);
      size_t p = r.find('(');
      out.push_back({r.substr(0, p), true, p != std::string::npos});
      if (p != std::string::npos) scan_names(r.substr(p), out);
    } else if (starts(q, "GOTO")) {
      std::string r = q.substr(4);
      if (!r.empty() && r[0] == '(') r = r.substr(match_paren(r, 0) + 1);
      scan_names(r, out);
    } else if (starts(q, "IF(")) {
      std::string cond = q.substr(3, match_paren(q, 2) - 3);
      if (!starts(cond, "SENSESWITCH") && !starts(cond, "SENSELIGHT")) scan_names(cond, out);
    } else if (starts(q, "DO") && q.size() > 2 && std::isdigit(static_cast<unsigned char>(q[2])) &&
               has_top_level(q, ',')) {
      scan_names(q.substr(2 + digits_at(q, 2).size()), out);
    } else if (starts(q, "ASSIGN")) {
      size_t at = 6 + digits_at(q, 6).size() + 2;  // past "ASSIGN n TO"
      if (at < q.size()) scan_names(q.substr(at), out);
    } else if (starts(q, "PAUSE") || starts(q, "STOP") || q == "CONTINUE" || q == "RETURN" ||
               starts(q, "SENSELIGHT")) {
    } else {
      bool io = false;
      for (const char* w : kIoWords)
        if (starts(q, w)) {
          size_t at = std::string(w).size();
          scan_names(q.substr(at + digits_at(q, at).size()), out);
          io = true;
          break;
        }
      if (!io) scan_names(q, out);  // assignment: left side first, as written
    }
  }
  return out;
}

std::vector<std::pair<std::string, int>> dimensions(const Unit& u) {
  std::vector<std::pair<std::string, int>> out;
  for (const Statement& s : u.statements) {
    if (!starts(s.squeezed, "DIMENSION")) continue;
    for (auto& item : split_top(s.squeezed.substr(9))) {
      size_t p = item.find('(');
      if (p == std::string::npos) continue;
      int count = 1;
      for (auto& d : split_top(item.substr(p + 1, item.size() - p - 2))) count *= std::stoi(d);
      out.push_back({item.substr(0, p), count});
    }
  }
  return out;
}

std::vector<std::string> common_names(const Unit& u) {
  std::vector<std::string> out;
  for (const Statement& s : u.statements)
    if (starts(s.squeezed, "COMMON"))
      for (auto& n : split_top(s.squeezed.substr(6))) out.push_back(n);
  return out;
}

std::vector<Equivalence> equivalences(const Unit& u) {
  std::vector<Equivalence> out;
  for (const Statement& s : u.statements) {
    if (!starts(s.squeezed, "EQUIVALENCE")) continue;
    for (auto& grp : split_top(s.squeezed.substr(11))) {
      if (grp.size() < 2 || grp.front() != '(' || grp.back() != ')') continue;
      auto members = split_top(grp.substr(1, grp.size() - 2));
      if (members.size() != 2) continue;
      // (NAME, ARRAY(k)) or (ARRAY(1), ARRAY2(k)): the left one is placed on the right one.
      std::string left = members[0], right = members[1];
      size_t lp = left.find('('), rp = right.find('(');
      if (rp == std::string::npos) continue;
      int k = std::stoi(right.substr(rp + 1));
      int lk = lp == std::string::npos ? 1 : std::stoi(left.substr(lp + 1));
      out.push_back({left.substr(0, lp), right.substr(0, rp), k - (lk - 1)});
    }
  }
  return out;
}

std::vector<std::vector<std::pair<char, int>>> format_records(const std::string& f) {
  std::vector<std::vector<std::pair<char, int>>> recs(1);
  size_t i = 0;
  while (i < f.size()) {
    char c = f[i];
    if (c == '/') {
      recs.emplace_back();
      ++i;
    } else if (c == ',' || c == '(' || c == ')') {
      ++i;
    } else {
      std::string rep = digits_at(f, i);
      i += rep.size();
      if (i >= f.size()) break;
      char code = f[i++];
      std::string w = digits_at(f, i);
      i += w.size();
      if (i < f.size() && f[i] == '.') {
        ++i;
        i += digits_at(f, i).size();
      }
      int r = rep.empty() ? 1 : std::stoi(rep);
      int width = w.empty() ? 1 : std::stoi(w);
      if (code == 'X') {
        recs.back().push_back({'X', r});
        continue;
      }
      for (int k = 0; k < r; ++k) recs.back().push_back({code, width});
    }
  }
  return recs;
}

}  // namespace sds::listings_test
