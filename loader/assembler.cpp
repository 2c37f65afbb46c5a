// assembler.cpp — see assembler.h; the language is docs/ASSEMBLY.md.
#include "loader/assembler.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <sstream>

#include "emulator/isa.h"
#include "emulator/text.h"
#include "loader/charset.h"

namespace sds::loader {

std::string AssembleResult::errors() const {
  std::string s;
  for (const Diagnostic& d : diagnostics) s += d.str();
  return s;
}

namespace {

enum class Kind : std::uint8_t { Abs, Rel, Common, Ext };

struct Value {
  std::int64_t v = 0;
  Kind kind = Kind::Abs;
  std::string ext;
  bool known = true;
};

struct Symbol {
  Value val;
  int line = 0;
  bool defined = false;
  bool is_ref = false;
};

struct Emitted {
  bool abs;
  Word loc;
  Word word;
  Reloc reloc;
};

struct Line {
  int no = 0;
  std::string text;
  std::string label;
  int label_col = 1;
  std::string op;  // upper case
  int op_col = 0;
  std::string operand;
  int operand_col = 0;
  bool blank = true;  // comment or empty
  // pass-1 results
  bool abs = false;
  Word loc = 0;
  int literal = -1;  // index in the literal pool
  std::vector<Emitted> out;
  bool overlap_reported = false;  // pass 2: one message per line
};

using text::upper;

bool is_blank(char c) { return c == ' ' || c == '\t'; }
bool is_alpha(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool is_alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

// SYMBOL keeps 8 significant characters of a symbol.
std::string symbol_name(std::string_view s) { return upper(s.substr(0, 8)); }

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Abs: return "absolute";
    case Kind::Rel: return "relocatable";
    case Kind::Common: return "COMMON";
    case Kind::Ext: return "external";
  }
  return "?";
}

class Assembler {
 public:
  Assembler(std::string_view src, std::string file) : file_(std::move(file)) { split_lines(src); }

  AssembleResult run() {
    pass1();
    resolve_pending();
    pass2();
    AssembleResult r;
    std::stable_sort(diags_.begin(), diags_.end(),
                     [](const Diagnostic& a, const Diagnostic& b) { return a.pos.line < b.pos.line; });
    r.diagnostics = diags_;
    r.listing = listing();
    if (diags_.empty()) r.unit = std::move(unit_);
    return r;
  }

 private:
  // ---------------------------------------------------------------- diagnostics
  void error(const Line& l, int col, const std::string& msg) {
    if (soft_) return;
    diags_.push_back({file_, {l.no, col < 1 ? 1 : col}, msg, l.text, ""});
  }

  // ---------------------------------------------------------------- line splitting
  void split_lines(std::string_view src) {
    std::size_t pos = 0;
    int no = 0;
    while (pos < src.size()) {
      std::size_t nl = src.find('\n', pos);
      std::string_view t = src.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
      pos = nl == std::string_view::npos ? src.size() : nl + 1;
      if (!t.empty() && t.back() == '\r') t.remove_suffix(1);
      Line l;
      l.no = ++no;
      l.text = std::string(t);
      fields(l);
      lines_.push_back(std::move(l));
    }
  }

  // Label in column 1, then opcode, then operand (a blank outside quotes ends it).
  static void fields(Line& l) {
    const std::string& t = l.text;
    if (t.empty() || t[0] == '*') return;
    std::size_t i = 0;
    while (i < t.size() && !is_blank(t[i])) ++i;
    l.label = t.substr(0, i);
    while (i < t.size() && is_blank(t[i])) ++i;
    if (i >= t.size() && l.label.empty()) return;
    l.blank = false;
    std::size_t j = i;
    while (j < t.size() && !is_blank(t[j])) ++j;
    l.op = upper(t.substr(i, j - i));
    l.op_col = static_cast<int>(i) + 1;
    i = j;
    while (i < t.size() && is_blank(t[i])) ++i;
    l.operand_col = static_cast<int>(i) + 1;
    j = i;
    bool quote = false;
    while (j < t.size() && (quote || !is_blank(t[j]))) {
      if (t[j] == '\'') quote = !quote;
      ++j;
    }
    l.operand = t.substr(i, j - i);
  }

  // ---------------------------------------------------------------- expressions
  struct Cursor {
    const Line& line;
    std::string_view s;
    std::size_t i;
    int col0;  // column of s[0]
    int col() const { return col0 + static_cast<int>(i); }
  };

  Value fail(Cursor& c, const std::string& msg) {
    error(c.line, c.col(), msg);
    Value v;
    v.known = false;
    return v;
  }

  Value term(Cursor& c, Word here, bool here_abs) {
    if (c.i >= c.s.size()) return fail(c, "missing term");
    const char ch = c.s[c.i];
    if (ch == '+' || ch == '-') {
      const std::size_t at = c.i++;
      Value v = term(c, here, here_abs);
      if (ch == '-') {
        if (v.kind != Kind::Abs && v.known) {
          c.i = at;
          Value e = fail(c, "cannot negate a " + std::string(kind_name(v.kind)) + " value");
          c.i = c.s.size();
          return e;
        }
        v.v = -v.v;
      }
      return v;
    }
    if (ch == '*') {
      ++c.i;
      Value v;
      v.v = here;
      v.kind = here_abs ? Kind::Abs : Kind::Rel;
      return v;
    }
    if (std::isdigit(static_cast<unsigned char>(ch))) {
      const std::size_t start = c.i;
      while (c.i < c.s.size() && is_alnum(c.s[c.i])) ++c.i;
      std::string_view digits = c.s.substr(start, c.i - start);
      const bool oct = digits.size() > 1 && digits[0] == '0';
      std::int64_t v = 0;
      for (char d : digits) {
        if (!std::isdigit(static_cast<unsigned char>(d)) || (oct && d > '7')) {
          c.i = start;
          return fail(c, oct ? "bad octal number " + std::string(digits) : "bad number " + std::string(digits));
        }
        v = v * (oct ? 8 : 10) + (d - '0');
        if (v > 0777777777) {
          c.i = start;
          return fail(c, "number too large: " + std::string(digits));
        }
      }
      Value r;
      r.v = v;
      return r;
    }
    if (ch == '\'') {
      const std::size_t start = c.i++;
      std::int64_t v = 0;
      int n = 0;
      while (c.i < c.s.size() && c.s[c.i] != '\'') {
        auto code = to_sds(c.s[c.i]);
        if (!code) return fail(c, std::string("character '") + c.s[c.i] + "' has no SDS code");
        v = (v << 6) | *code;
        ++n, ++c.i;
      }
      if (c.i >= c.s.size()) {
        c.i = start;
        return fail(c, "unterminated character constant");
      }
      ++c.i;
      if (n == 0 || n > 4) {
        c.i = start;
        return fail(c, "a character constant holds 1 to 4 characters");
      }
      Value r;
      r.v = v;
      return r;
    }
    if (is_alpha(ch)) {
      const std::size_t start = c.i;
      while (c.i < c.s.size() && is_alnum(c.s[c.i])) ++c.i;
      const std::string name = symbol_name(c.s.substr(start, c.i - start));
      auto it = symbols_.find(name);
      if (it != symbols_.end() && it->second.is_ref) {
        Value v;
        v.kind = Kind::Ext;
        v.ext = name;
        return v;
      }
      if (it == symbols_.end() || !it->second.defined) {
        c.i = start;
        Value v = fail(c, "undefined symbol " + name);
        c.i = start + name.size();
        while (c.i < c.s.size() && is_alnum(c.s[c.i])) ++c.i;
        return v;
      }
      return it->second.val;
    }
    return fail(c, std::string("unexpected '") + ch + "' in expression");
  }

  Value combine(Cursor& c, int op_col, char op, Value a, const Value& b) {
    Value r;
    r.known = a.known && b.known;
    if (!r.known) return r;
    auto bad = [&](const std::string& m) {
      error(c.line, op_col, m);
      Value v;
      v.known = false;
      return v;
    };
    if (op == '*' || op == '/') {
      if (a.kind != Kind::Abs || b.kind != Kind::Abs)
        return bad(std::string("'") + op + "' needs absolute terms");
      if (op == '/' && b.v == 0) return bad("division by zero");
      r.v = op == '*' ? a.v * b.v : a.v / b.v;
      if (r.v > 0777777777 || r.v < -0777777777) return bad("value too large");
      return r;
    }
    if (op == '+') {
      if (b.kind == Kind::Abs) {
        r = a, r.v = a.v + b.v;
        return r;
      }
      if (a.kind == Kind::Abs) {
        r = b, r.v = a.v + b.v;
        return r;
      }
      return bad("cannot add two " + std::string(kind_name(a.kind)) + "/" + kind_name(b.kind) + " values");
    }
    // '-'
    if (b.kind == Kind::Abs) {
      r = a, r.v = a.v - b.v;
      return r;
    }
    if (a.kind == b.kind && (a.kind == Kind::Rel || a.kind == Kind::Common)) {
      r.kind = Kind::Abs, r.v = a.v - b.v;
      return r;
    }
    return bad("cannot subtract a " + std::string(kind_name(b.kind)) + " value from a " + kind_name(a.kind) + " one");
  }

  // term {*|/ term}
  Value product(Cursor& c, Word here, bool here_abs) {
    Value v = term(c, here, here_abs);
    while (c.i < c.s.size() && (c.s[c.i] == '*' || c.s[c.i] == '/')) {
      const char op = c.s[c.i];
      const int col = c.col();
      ++c.i;
      Value t = term(c, here, here_abs);
      v = combine(c, col, op, v, t);
    }
    return v;
  }

  // Whole expression `s` starting at column col0; errors are located.
  Value expr(const Line& l, std::string_view s, int col0, Word here, bool here_abs) {
    Cursor c{l, s, 0, col0};
    if (s.empty()) return fail(c, "missing expression");
    Value v = product(c, here, here_abs);
    while (c.i < c.s.size() && (c.s[c.i] == '+' || c.s[c.i] == '-')) {
      const char op = c.s[c.i];
      const int col = c.col();
      ++c.i;
      Value t = product(c, here, here_abs);
      v = combine(c, col, op, v, t);
    }
    if (c.i < c.s.size()) return fail(c, std::string("unexpected '") + c.s[c.i] + "' in expression");
    return v;
  }

  // Pass-1 evaluation: no messages, unknown when something is undefined.
  Value soft_expr(const Line& l, std::string_view s, int col0, Word here, bool here_abs) {
    const bool was = soft_;
    soft_ = true;
    const std::size_t before = diags_.size();
    Value v = expr(l, s, col0, here, here_abs);
    diags_.resize(before);
    soft_ = was;
    return v;
  }

  // Top-level comma split (not inside quotes), with the column of each piece.
  static std::vector<std::pair<std::string_view, int>> commas(std::string_view s, int col0) {
    std::vector<std::pair<std::string_view, int>> out;
    std::size_t start = 0;
    bool quote = false;
    for (std::size_t i = 0; i <= s.size(); ++i) {
      if (i < s.size() && s[i] == '\'') quote = !quote;
      if (i == s.size() || (s[i] == ',' && !quote)) {
        out.push_back({s.substr(start, i - start), col0 + static_cast<int>(start)});
        start = i + 1;
      }
    }
    return out;
  }

  // ---------------------------------------------------------------- symbols
  void define(const Line& l, const std::string& raw, int col, Value v) {
    if (raw.empty()) return;
    if (!is_alpha(raw[0]) || !std::all_of(raw.begin(), raw.end(), is_alnum)) {
      error(l, col, "bad label " + raw + " (a letter, then letters and digits)");
      return;
    }
    const std::string name = symbol_name(raw);
    Symbol& s = symbols_[name];
    if (s.is_ref) {
      error(l, col, "symbol " + name + " is declared REF and cannot be defined here");
      return;
    }
    if (s.defined) {
      error(l, col, "duplicate symbol " + name + " (first defined on line " + std::to_string(s.line) + ")");
      return;
    }
    s.defined = true;
    s.line = l.no;
    s.val = v;
  }

  Value here_value() const {
    Value v;
    v.v = abs_ ? abs_loc_ : rel_loc_;
    v.kind = abs_ ? Kind::Abs : Kind::Rel;
    return v;
  }
  Word here() const { return abs_ ? abs_loc_ : rel_loc_; }

  void advance(Word n) {
    if (abs_) abs_loc_ += n;
    else rel_loc_ += n, rel_max_ = std::max(rel_max_, rel_loc_);
  }

  // ---------------------------------------------------------------- directives
  // One entry per directive: what pass 1 does (symbols, sizes), what pass 2 does (words;
  // none for the ones that only define), and whether the listing prints the location.
  struct Directive {
    const char* name;
    void (Assembler::*pass1)(Line&);
    void (Assembler::*pass2)(Line&);
    bool listed_location;
  };
  static const Directive* find_directive(const std::string& op) {
    using A = Assembler;
    static const Directive kDirectives[] = {
        {"IDENT", &A::ident1, nullptr, false},  {"AORG", &A::aorg1, &A::origin2, true},
        {"ORG", &A::org1, &A::origin2, true},     {"EQU", &A::equ1, nullptr, false},
        {"CEQU", &A::cequ1, nullptr, false},     {"COMMON", &A::common1, nullptr, false},
        {"BSS", &A::bss1, &A::bss2, true},        {"DATA", &A::data1, &A::data2, true},
        {"BCD", &A::bcd1, &A::bcd, true},         {"POPD", &A::popd1, nullptr, false},
        {"DEF", &A::ref_def1, nullptr, false},   // DEF is checked in finish_unit()
        {"REF", &A::ref_def1, nullptr, false},    {"END", &A::end1, &A::end2, true},
    };
    for (const Directive& d : kDirectives)
      if (op == d.name) return &d;
    return nullptr;
  }
  bool is_directive(const std::string& op) const { return find_directive(op) != nullptr; }

  // A known absolute value in pass 1 (origins, BSS, POPD, COMMON counts).
  bool pass1_abs(Line& l, std::int64_t& out, std::int64_t lo, std::int64_t hi, const char* what) {
    Value v = soft_expr(l, l.operand, l.operand_col, here(), abs_);
    if (!v.known) {
      const std::size_t before = diags_.size();
      expr(l, l.operand, l.operand_col, here(), abs_);  // syntax errors, if any
      diags_.resize(before);
      error(l, l.operand_col, std::string(what) + " must be known when it is first read (no forward references)");
      return false;
    }
    if (v.kind != Kind::Abs) {
      error(l, l.operand_col, std::string(what) + " must be absolute, not " + kind_name(v.kind));
      return false;
    }
    if (v.v < lo || v.v > hi) {
      error(l, l.operand_col, std::string(what) + " " + std::to_string(v.v) + " out of range " + octal_text(lo) + "-" + octal_text(hi));
      return false;
    }
    out = v.v;
    return true;
  }

  static std::string octal_text(std::int64_t v) { return text::octal_number(v); }

  // Literal key: the value if it is known in pass 1, else the text.
  std::string literal_key(const Line& l, std::string_view text, int col) {
    Value v = soft_expr(l, text, col, here(), abs_);
    if (v.known) return std::to_string(static_cast<int>(v.kind)) + ":" + std::to_string(v.v) + ":" + v.ext;
    return "T:" + upper(text);
  }

  // ---------------------------------------------------------------- pass 1
  // Locations and symbols: each line's directive (directive table) or one instruction
  // word; then the literal pool's place.
  void pass1() {
    for (Line& l : lines_) {
      if (l.blank) continue;
      if (ended_) {
        error(l, l.label.empty() ? l.op_col : 1, "statement after END");
        continue;
      }
      l.abs = abs_;
      l.loc = here();
      if (l.op.empty()) {
        error(l, static_cast<int>(l.label.size()) + 1, "missing opcode after label " + l.label);
        continue;
      }
      if (const Directive* d = find_directive(l.op)) (this->*d->pass1)(l);
      else instruction1(l);
    }
    pass1_end();
  }

  // label EQU e
  void equ1(Line& l) {
    Value v = soft_expr(l, l.operand, l.operand_col, here(), abs_);
    if (l.label.empty()) error(l, l.op_col, "EQU needs a label");
    else if (v.known) define(l, l.label, 1, v);
    else pending_.push_back(&l);
  }

  // label CEQU a   (a COMMON address, 0-077777)
  void cequ1(Line& l) {
    std::int64_t v = 0;
    if (l.label.empty()) error(l, l.op_col, "CEQU needs a label");
    else if (pass1_abs(l, v, 0, 077777, "COMMON address")) {
      Value val;
      val.v = v;
      val.kind = Kind::Common;
      define(l, l.label, 1, val);
      unit_.common_names.push_back({symbol_name(l.label), static_cast<Word>(v)});
    }
  }

  // mnemonic POPD code   (a programmed operator, 0100-0177)
  void popd1(Line& l) {
    std::int64_t v = 0;
    if (l.label.empty()) error(l, l.op_col, "POPD needs a label (the new mnemonic)");
    else if (pass1_abs(l, v, 0100, 0177, "programmed operator")) {
      const std::string name = upper(l.label);
      if (pops_.count(name)) error(l, 1, "programmed operator " + name + " defined twice");
      else if (isa::find(name) || is_directive(name)) error(l, 1, name + " is already a mnemonic or directive");
      else pops_[name] = static_cast<Word>(v);
    }
  }

  // REF a,b,...      DEF a,b,...
  void ref_def1(Line& l) {
    const std::string& op = l.op;
    if (!l.label.empty()) error(l, 1, op + " takes no label");
    for (auto [name, col] : commas(l.operand, l.operand_col)) {
      if (name.empty() || !is_alpha(name[0]) || !std::all_of(name.begin(), name.end(), is_alnum)) {
        error(l, col, "bad name '" + std::string(name) + "' in " + op);
        continue;
      }
      const std::string n = symbol_name(name);
      if (op == "DEF") {
        if (std::find(defs_.begin(), defs_.end(), n) == defs_.end()) defs_.push_back(n);
        def_where_[n] = {&l, col};
        continue;
      }
      Symbol& s = symbols_[n];
      if (s.defined) error(l, col, "REF " + n + " is defined in this unit (line " + std::to_string(s.line) + ")");
      else if (!s.is_ref) s.is_ref = true, unit_.refs.push_back(n);
    }
  }

  // IDENT name
  void ident1(Line& l) {
    if (!l.label.empty()) error(l, 1, "IDENT takes no label");
    if (ident_seen_) error(l, l.op_col, "second IDENT in one unit");
    else if (l.operand.empty()) error(l, l.op_col, "IDENT needs a name");
    else unit_.name = upper(l.operand.substr(0, 8));
    ident_seen_ = true;
  }

  // [label] END [start]
  void end1(Line& l) {
    if (!l.label.empty()) define(l, l.label, 1, here_value());
    ended_ = true;
    pool_abs_ = abs_;
    pool_start_ = here();
  }

  // [label] AORG a   (the absolute section from a)
  void aorg1(Line& l) {
    std::int64_t v = 0;
    if (pass1_abs(l, v, 0, 037777, "origin")) {
      abs_ = true;
      abs_loc_ = static_cast<Word>(v);
    }
    l.abs = abs_, l.loc = here();
    define(l, l.label, 1, here_value());
  }

  // [label] ORG a   (in the current section; a relocatable a returns to that section)
  void org1(Line& l) {
    Value v = soft_expr(l, l.operand, l.operand_col, here(), abs_);
    if (!v.known) {
      Value e = expr(l, l.operand, l.operand_col, here(), abs_);
      if (e.known) error(l, l.operand_col, "origin must be known when it is first read");
    } else if (v.kind == Kind::Rel) {
      abs_ = false;  // back to the relocatable section (an extension, docs/ASSEMBLY.md)
      rel_loc_ = static_cast<Word>(v.v);
    } else if (v.kind != Kind::Abs) {
      error(l, l.operand_col, std::string("origin cannot be ") + kind_name(v.kind));
    } else if (v.v < 0 || v.v > 037777) {
      error(l, l.operand_col, "origin out of range 0-037777");
    } else if (abs_) {
      abs_loc_ = static_cast<Word>(v.v);
    } else {
      rel_loc_ = static_cast<Word>(v.v);
    }
    rel_max_ = std::max(rel_max_, rel_loc_);
    l.abs = abs_, l.loc = here();
    define(l, l.label, 1, here_value());
  }

  // COMMON n   (words of COMMON this unit uses)
  void common1(Line& l) {
    std::int64_t v = 0;
    if (!l.label.empty()) error(l, 1, "COMMON takes no label");
    if (pass1_abs(l, v, 0, 037777, "COMMON size")) unit_.common = std::max<Word>(unit_.common, static_cast<Word>(v));
  }

  // [label] BSS n
  void bss1(Line& l) {
    define(l, l.label, 1, here_value());
    std::int64_t v = 0;
    if (pass1_abs(l, v, 0, 037777, "BSS count")) advance(static_cast<Word>(v));
  }

  // [label] DATA e1,e2,...
  void data1(Line& l) {
    define(l, l.label, 1, here_value());
    advance(static_cast<Word>(commas(l.operand, l.operand_col).size()));
  }

  // [label] BCD n,text
  void bcd1(Line& l) {
    define(l, l.label, 1, here_value());
    int n = bcd_count(l, false);
    advance(static_cast<Word>((std::max(n, 0) + 3) / 4));
  }

  // [label] instruction: one word. A literal operand gets its pool slot now.
  void instruction1(Line& l) {
    define(l, l.label, 1, here_value());
    std::string_view operand = l.operand;
    if (!operand.empty() && operand[0] == '=') {
      auto parts = commas(operand, l.operand_col);
      std::string_view lit = parts[0].first.substr(1);
      std::string key = literal_key(l, lit, parts[0].second + 1);
      auto [it, fresh] = literal_index_.try_emplace(key, static_cast<int>(literals_.size()));
      if (fresh) literals_.push_back({});
      l.literal = it->second;
    }
    advance(1);
  }

  // A missing END; the literal pool follows the last word, in the section current at END.
  void pass1_end() {
    if (!ended_) {
      Line end;
      end.no = static_cast<int>(lines_.size());
      end.text = lines_.empty() ? "" : lines_.back().text;
      soft_ = false;
      diags_.push_back({file_, {end.no < 1 ? 1 : end.no, 1}, "missing END", end.text, ""});
      pool_abs_ = abs_;
      pool_start_ = here();
    }
    abs_ = pool_abs_;
    if (abs_) abs_loc_ = pool_start_;
    else rel_loc_ = pool_start_;
    advance(static_cast<Word>(literals_.size()));
  }

  // `BCD n,text`: the count; the text is the n characters after the comma in the raw line.
  int bcd_count(const Line& l, bool report) {
    const std::string& t = l.text;
    std::size_t i = static_cast<std::size_t>(l.operand_col - 1);
    std::size_t start = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
    if (i == start || i >= t.size() || t[i] != ',') {
      if (report) error(l, static_cast<int>(i) + 1, "BCD needs a decimal count, a comma and the text");
      return -1;
    }
    int n = std::stoi(t.substr(start, i - start));
    if (n < 1 || n > 400) {
      if (report) error(l, static_cast<int>(start) + 1, "BCD count must be 1-400");
      return -1;
    }
    return n;
  }

  void resolve_pending() {
    bool progress = true;
    while (progress && !pending_.empty()) {
      progress = false;
      for (auto it = pending_.begin(); it != pending_.end();) {
        Line& l = **it;
        Value v = soft_expr(l, l.operand, l.operand_col, l.loc, l.abs);
        if (v.known) {
          define(l, l.label, 1, v);
          it = pending_.erase(it);
          progress = true;
        } else {
          ++it;
        }
      }
    }
    for (Line* l : pending_) expr(*l, l->operand, l->operand_col, l->loc, l->abs);  // the messages
  }

  // ---------------------------------------------------------------- pass 2
  void emit(Line& l, Word w, Reloc r, const std::string& ext = {}) {
    // A word past 037777 exists in no 920 (16K at most) and in no object file: refused
    // here, on the first line that places one, rather than by the linker.
    if (here() > kAddrMask && !past_memory_reported_) {
      past_memory_reported_ = true;
      const std::string what = l.no > 0 ? "this word" : "the literal pool";
      error(l.no > 0 ? l : lines_.back(), 1,
            "location " + octal(here(), 6) + " is past 037777: " + what + " would lie beyond the largest 920 memory (16K)");
    }
    // A word placed twice (an ORG or AORG back over words already placed): the linker
    // would refuse the unit as overlapping itself, so the assembler refuses the line.
    if (here() <= kAddrMask) {
      int& first = (abs_ ? abs_placed_ : rel_placed_)[here()];
      if (first && !l.overlap_reported) {
        l.overlap_reported = true;
        error(l.no > 0 ? l : lines_.back(), 1,
              "location " + octal(here(), 5) + (abs_ ? "" : " (relocatable)") + " already holds a word (line " +
                  std::to_string(first) + ")");
      }
      if (!first) first = l.no > 0 ? l.no : static_cast<int>(lines_.size());
    }
    ObjectWord ow;
    ow.section = abs_ ? Section::Absolute : Section::Relocatable;
    ow.location = here();
    ow.value = w & kWordMask;
    ow.reloc = r;
    ow.external = ext;
    l.out.push_back({abs_, here(), ow.value, r});
    unit_.words.push_back(std::move(ow));
    advance(1);
  }

  // A value as a 14-bit address field with its relocation.
  bool address_field(const Line& l, int col, const Value& v, Word& field, Reloc& r, std::string& ext) {
    field = static_cast<Word>(v.v) & kAddrMask;
    ext = v.ext;
    switch (v.kind) {
      case Kind::Abs:
        if (v.v < -040000 || v.v > 037777) {
          error(l, col, "address " + octal_text(v.v) + " out of range (14 bits)");
          return false;
        }
        r = Reloc::None;
        return true;
      case Kind::Rel: r = Reloc::Relative; return true;
      case Kind::Common: r = Reloc::Common; return true;
      case Kind::Ext: r = Reloc::External; return true;
    }
    return false;
  }

  // One DATA word (or literal value).
  void data_word(Line& l, int col, const Value& v) {
    if (!v.known) return emit(l, 0, Reloc::None);
    if (v.kind == Kind::Abs) {
      if (v.v < -040000000 || v.v > 077777777) {
        error(l, col, "value " + octal_text(v.v) + " does not fit in 24 bits");
        return emit(l, 0, Reloc::None);
      }
      return emit(l, from_signed(v.v), Reloc::None);
    }
    Word field;
    Reloc r;
    std::string ext;
    address_field(l, col, v, field, r, ext);
    // bits 0-8 written in the value stay (DATA 04000000+END: a compiled unit's link
    // word); a negative offset is only the field (DATA A-1), a COMMON address too
    const Word high = v.v > 0 && r != Reloc::Common ? static_cast<Word>(v.v) & 077700000 : 0;
    emit(l, high | field, r, ext);
  }

  void pass2() {
    abs_ = false;
    abs_loc_ = rel_loc_ = 0;
    ended_ = false;
    for (auto& lit : literals_) lit = Value{};
    for (Line& l : lines_) {
      if (l.blank || ended_ || l.op.empty()) continue;
      if (const Directive* d = find_directive(l.op)) {
        if (d->pass2) (this->*d->pass2)(l);
        continue;
      }
      instruction(l);
    }
    // Literal pool.
    abs_ = pool_abs_;
    if (abs_) abs_loc_ = pool_start_;
    else rel_loc_ = pool_start_;
    Line pool;
    pool.no = 0;
    for (const Value& v : literals_) {
      if (!v.known) {
        emit(pool, 0, Reloc::None);
        continue;
      }
      if (v.kind == Kind::Abs) emit(pool, from_signed(v.v), Reloc::None);
      else {
        Word field = static_cast<Word>(v.v) & kAddrMask;
        emit(pool, field, v.kind == Kind::Rel ? Reloc::Relative : v.kind == Kind::Common ? Reloc::Common : Reloc::External, v.ext);
      }
    }
    pool_lines_ = pool.out;
    finish_unit();
  }

  // AORG, ORG: the section and location pass 1 found
  void origin2(Line& l) {
    abs_ = l.abs;
    if (abs_) abs_loc_ = l.loc;
    else rel_loc_ = l.loc;
  }

  // END [start]
  void end2(Line& l) {
    ended_ = true;
    if (l.operand.empty()) return;
    Value v = expr(l, l.operand, l.operand_col, here(), abs_);
    if (!v.known) return;
    if (v.kind == Kind::Common) error(l, l.operand_col, "a start address cannot be COMMON");
    else if (v.v < -040000 || v.v > 037777) error(l, l.operand_col, "start address out of range");
    else
      unit_.start = StartAddress{v.kind == Kind::Abs ? Reloc::None : v.kind == Kind::Rel ? Reloc::Relative : Reloc::External,
                                 static_cast<Word>(v.v) & kAddrMask, v.ext};
  }

  // BSS n: n zero words
  void bss2(Line& l) {
    for (Word n = 0, c = static_cast<Word>(std::max<std::int64_t>(0, bss_count(l))); n < c; ++n) emit(l, 0, Reloc::None);
  }

  // DATA e1,e2,...
  void data2(Line& l) {
    for (auto [item, col] : commas(l.operand, l.operand_col)) {
      if (item.empty()) {
        error(l, col, "empty DATA item");
        emit(l, 0, Reloc::None);
        continue;
      }
      data_word(l, col, expr(l, item, col, here(), abs_));
    }
  }

  std::int64_t bss_count(Line& l) {
    std::int64_t v = 0;
    const bool was = soft_;
    soft_ = true;  // reported in pass 1
    bool ok = pass1_abs(l, v, 0, 037777, "BSS count");
    soft_ = was;
    return ok ? v : 0;
  }

  void bcd(Line& l) {
    const int n = bcd_count(l, true);
    if (n < 0) return;
    const std::string& t = l.text;
    std::size_t i = t.find(',', static_cast<std::size_t>(l.operand_col - 1)) + 1;
    Word w = 0;
    int k = 0;
    for (int c = 0; c < n; ++c, ++i) {
      char ch = i < t.size() ? t[i] : ' ';
      auto code = to_sds(ch);
      if (!code) {
        error(l, static_cast<int>(i) + 1, std::string("character '") + ch + "' has no SDS code");
        code = 060;
      }
      w = (w << 6) | *code;
      if (++k == 4) emit(l, w, Reloc::None), w = 0, k = 0;
    }
    if (k) {
      while (k++ < 4) w = (w << 6) | 060;
      emit(l, w, Reloc::None);
    }
  }

  void instruction(Line& l) {
    std::string mnem = l.op;
    bool indirect = false;
    if (mnem.size() > 1 && mnem.back() == '*') indirect = true, mnem.pop_back();
    const Instruction* in = nullptr;
    std::optional<Word> pop;
    if (auto p = pops_.find(mnem); p != pops_.end()) pop = p->second;
    else in = isa::find(mnem);
    if (!in && !pop) {
      error(l, l.op_col, is_directive(mnem) ? mnem + " cannot take '*'" : "unknown opcode " + mnem);
      return emit(l, 0, Reloc::None);
    }
    if (in && in->form == Form::Fixed) {
      // The rest of the line is commentary: these words take no operand.
      if (indirect) error(l, l.op_col, mnem + " cannot be indirect");
      return emit(l, in->word, Reloc::None);
    }
    // Operand: expr | expr,2 | =literal[,2]
    std::string_view operand = l.operand;
    int col = l.operand_col;
    bool indexed = false;
    auto parts = commas(operand, col);
    if (parts.size() > 2) {
      error(l, parts[2].second - 1, "too many fields in operand");
      return emit(l, 0, Reloc::None);
    }
    if (parts.size() == 2) {
      if (parts[1].first != "2") {
        error(l, parts[1].second, "the only tag is ,2 (index register)");
        return emit(l, 0, Reloc::None);
      }
      indexed = true;
      operand = parts[0].first;
    }
    Value v;
    v.v = 0;
    bool have = !operand.empty();
    if (have && operand[0] == '=') {
      Value lit = expr(l, operand.substr(1), col + 1, here(), abs_);
      if (lit.known && lit.kind == Kind::Abs && (lit.v < -040000000 || lit.v > 077777777))
        error(l, col + 1, "literal does not fit in 24 bits");
      if (l.literal >= 0) literals_[static_cast<std::size_t>(l.literal)] = lit;
      v.v = pool_start_ + static_cast<Word>(std::max(l.literal, 0));
      v.kind = pool_abs_ ? Kind::Abs : Kind::Rel;
    } else if (have) {
      v = expr(l, operand, col, here(), abs_);
    }
    if (!v.known) return emit(l, 0, Reloc::None);
    const Word tags = (indexed ? kIndexBit : 0) | (indirect ? kIndirectBit : 0);
    if (pop || in->form == Form::Memory) {
      Word field = 0;
      Reloc r = Reloc::None;
      std::string ext;
      if (!address_field(l, col, v, field, r, ext)) return emit(l, 0, Reloc::None);
      const Word base = pop ? (*pop << 15) : in->word;
      return emit(l, base | tags | field, r, ext);
    }
    // Every other form wants an absolute number.
    if (v.kind != Kind::Abs) {
      error(l, col, mnem + " needs an absolute operand, not a " + kind_name(v.kind) + " one");
      return emit(l, 0, Reloc::None);
    }
    if (indirect) {
      error(l, l.op_col, mnem + " cannot be indirect");
      return emit(l, 0, Reloc::None);
    }
    std::int64_t max = in->form == Form::Shift ? 0777 : 037777;
    if (v.v < 0 || v.v > max) {
      error(l, col, std::string(in->form == Form::Shift ? "shift count " : "operand ") + octal_text(v.v) +
                        " out of range 0-" + octal_text(max));
      return emit(l, 0, Reloc::None);
    }
    if (in->form == Form::NoAddress && indexed) {
      error(l, col, mnem + " takes no index tag");
      return emit(l, 0, Reloc::None);
    }
    if ((in->form == Form::Io || in->form == Form::RegChange) && !have) {
      error(l, l.op_col, mnem + " needs an operand");
      return emit(l, 0, Reloc::None);
    }
    emit(l, in->word | tags | static_cast<Word>(v.v), Reloc::None);
  }

  void finish_unit() {
    unit_.source = file_;
    unit_.size = rel_max_;
    for (const std::string& n : defs_) {
      auto [line, col] = def_where_[n];
      auto it = symbols_.find(n);
      if (it == symbols_.end() || !it->second.defined) {
        error(*line, col, "DEF " + n + " is not defined in this unit");
        continue;
      }
      const Value& v = it->second.val;
      if (v.kind != Kind::Abs && v.kind != Kind::Rel) {
        error(*line, col, "DEF " + n + " must be an address in this unit, not " + kind_name(v.kind));
        continue;
      }
      unit_.defs.push_back({n, static_cast<Word>(v.v) & kAddrMask, v.kind == Kind::Rel});
    }
    // BASE, else ZZBASE (the compiler's name for it: ZZ names are the compiler's own)
    for (const char* b : {"BASE", "ZZBASE"})
      if (auto it = symbols_.find(b); !unit_.base && it != symbols_.end() && it->second.defined &&
                                      it->second.val.kind == Kind::Rel)
        unit_.base = static_cast<Word>(it->second.val.v);
    for (const auto& [name, sym] : symbols_)
      if (sym.defined && !sym.is_ref && sym.val.kind == Kind::Rel)
        unit_.labels.push_back({name, static_cast<Word>(sym.val.v) & kAddrMask, true});
  }

  // ---------------------------------------------------------------- listing
  std::string listing() const {
    std::ostringstream o;
    o << "SDS 920 ASSEMBLY  " << file_ << "  " << (unit_.name.empty() ? "(no IDENT)" : unit_.name) << "\n\n";
    o << " LINE  LOC    WORD         SOURCE\n";
    auto word_text = [](const Emitted& e) {
      const char mark = e.reloc == Reloc::Relative ? 'R' : e.reloc == Reloc::Common ? 'C' : e.reloc == Reloc::External ? 'X' : ' ';
      return octal(e.loc, 5) + (e.abs ? "A" : " ") + " " + octal(e.word) + " " + mark;
    };
    char buf[16];
    for (const Line& l : lines_) {
      std::snprintf(buf, sizeof buf, "%5d  ", l.no);
      o << buf;
      if (l.out.empty()) {
        const Directive* d = find_directive(l.op);
        const bool show_loc = !l.blank && !l.op.empty() && (!d || d->listed_location);
        o << (show_loc ? octal(l.loc, 5) + (l.abs ? "A" : " ") + "           " : std::string(17, ' '));
      } else {
        o << word_text(l.out[0]);
      }
      o << "  " << l.text << "\n";
      for (std::size_t i = 1; i < l.out.size(); ++i) o << "       " << word_text(l.out[i]) << "\n";
    }
    if (!pool_lines_.empty()) {
      o << "\n LITERALS\n";
      for (const Emitted& e : pool_lines_) o << "       " << word_text(e) << "\n";
    }
    o << "\n SYMBOLS\n";
    int n = 0;
    for (const auto& [name, s] : symbols_) {
      std::string val = s.is_ref ? "  EXT   " : s.defined ? octal(static_cast<Word>(s.val.v) & (s.val.kind == Kind::Common ? 077777 : kAddrMask), s.val.kind == Kind::Common ? 6 : 5) : "UNDEF";
      const char* k = s.is_ref ? "" : s.val.kind == Kind::Rel ? " R" : s.val.kind == Kind::Common ? " C" : "";
      std::snprintf(buf, sizeof buf, "%-8s ", name.c_str());
      o << " " << buf << val << k << ((++n % 4) ? "\t" : "\n");
    }
    if (n % 4) o << "\n";
    return o.str();
  }

  std::string file_;
  std::vector<Line> lines_;
  std::vector<Diagnostic> diags_;
  std::map<std::string, Symbol> symbols_;
  std::map<std::string, Word> pops_;
  std::vector<std::string> defs_;
  std::map<std::string, std::pair<const Line*, int>> def_where_;
  std::vector<Line*> pending_;
  std::map<std::string, int> literal_index_;
  std::vector<Value> literals_;
  std::vector<Emitted> pool_lines_;
  ObjectUnit unit_;
  bool soft_ = false;
  bool abs_ = false;
  bool ended_ = false;
  bool ident_seen_ = false;
  Word rel_loc_ = 0, rel_max_ = 0, abs_loc_ = 0;
  bool past_memory_reported_ = false;
  // the line that placed each word, per section (0: none yet)
  std::vector<int> abs_placed_ = std::vector<int>(kAddrMask + 1, 0), rel_placed_ = std::vector<int>(kAddrMask + 1, 0);
  bool pool_abs_ = false;
  Word pool_start_ = 0;
};

}  // namespace

AssembleResult assemble(std::string_view source, std::string filename) {
  return Assembler(source, std::move(filename)).run();
}

}  // namespace sds::loader
