// program_generator.cpp — see program_generator.h.
#include "program_generator.h"

#include <algorithm>
#include <cstdio>

namespace sds::fortran::test {
namespace {

// Statement keywords and library names a generated name must not start with or be.
const char* const kAvoid[] = {"IF",      "GO",     "DO",      "CALL",  "READ",   "TYPE",    "PRINT",
                              "PUNCH",   "ACCEPT", "PAUSE",   "STOP",  "END",    "FORMAT",  "DIMENS",
                              "COMMON",  "EQUIV",  "SENSE",   "ASSIGN", "RETURN", "CONTIN",  "FUNCT",
                              "SUBROU",  "REWIND", "BACKSP",  "WRITE", "FREQU",  "SQRT",    "ABS",
                              "IABS",    "FLOAT",  "IFIX",    "EXP",   "ALOG",   "SIN",     "COS",
                              "ATAN",    "INT",    "SIGN",    "MOD",   "DIM",    "ZZ",      "LOCF",
                              "AMAX",    "AMIN",   "MAX",     "MIN",   "ELOG",   "EXIT"};

const char* const kRealFunctions[] = {"SQRT", "ABS", "EXP", "ALOG", "SIN", "COS", "ATAN", "SQRTF", "ABSF"};

}  // namespace

std::string ProgramGenerator::fresh_name(bool real, int len) {
  static const char kRealFirst[] = "ABCDEFGHOPQRSTUVWXYZ";
  static const char kIntFirst[] = "IJKLMN";
  static const char kRest[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  for (;;) {
    std::string n;
    n += real ? kRealFirst[pick(20)] : kIntFirst[pick(6)];
    const int l = len ? len : 1 + pick(5);
    while (static_cast<int>(n.size()) < l) n += kRest[pick(36)];
    bool bad = u_->names.count(n) > 0;
    for (const char* a : kAvoid)
      if (n.rfind(a, 0) == 0) bad = true;
    for (const Callee& c : callees_)
      if (c.name == n) bad = true;
    if (!bad) {
      u_->names.insert(n);
      return n;
    }
  }
}

const ProgramGenerator::Var* ProgramGenerator::any_var(bool real, bool scalar, bool array) {
  std::vector<const Var*> c;
  for (const Var& v : u_->vars)
    if (v.real == real && ((scalar && v.dims.empty()) || (array && !v.dims.empty()))) c.push_back(&v);
  if (c.empty()) return nullptr;
  return c[static_cast<std::size_t>(pick(static_cast<int>(c.size())))];
}

std::string ProgramGenerator::int_const() {
  static const int small[] = {1, 2, 3, 4, 5, 7, 10, 12, 100, 0};
  if (chance(85)) return std::to_string(small[pick(10)]);
  return std::to_string(1 + pick(chance(50) ? 999 : 8388606));
}

std::string ProgramGenerator::real_const() {
  static const char* forms[] = {"1.", "2.", ".5", "0.", "1.5", "10.", "3.14159", "2.5E3", "1.E-5", ".25E+2",
                                "100.", "0.001", "4.0", "12.5", "1.E10", "6.02E23", "2.", "1.0", ".1", "386.4"};
  if (chance(80)) return forms[pick(20)];
  char b[32];
  std::snprintf(b, sizeof b, "%d.%d", pick(1000), pick(100));
  return b;
}

// A subscript of an array dimension `bound`: constants and simple variables mostly, an
// expression sometimes (the original allows general integer expressions).
std::string ProgramGenerator::subscript(int bound, int depth) {
  const int r = pick(100);
  if (r < 35) return std::to_string(1 + pick(bound));
  if (r < 75 || depth > 1) {
    if (const Var* v = any_var(false, true, false)) return v->name;
    return std::to_string(1 + pick(bound));
  }
  const Var* v = any_var(false, true, false);
  const std::string x = v ? v->name : "1";
  switch (pick(4)) {
    case 0: return x + "+" + std::to_string(1 + pick(3));
    case 1: return x + "-1";
    case 2: return std::to_string(1 + pick(3)) + "*" + x;
    default: return x + "*" + std::to_string(1 + pick(3)) + "-" + std::to_string(pick(3));
  }
}

std::string ProgramGenerator::element(const Var& v, int depth) {
  std::string s = v.name + "(";
  for (std::size_t i = 0; i < v.dims.size(); ++i) s += (i ? "," : "") + subscript(v.dims[i], depth);
  return s + ")";
}

std::string ProgramGenerator::operand(bool real, int depth) {
  const int r = pick(100);
  if (r < 18) return real && chance(85) ? real_const() : int_const();
  if (r < 62) {
    // a scalar; in a real expression now and then an integer one (mixed mode)
    bool want_real = real ? chance(85) : false;
    if (const Var* v = any_var(want_real, true, false)) return v->name;
    if (const Var* v = any_var(real, true, false)) return v->name;
    return real ? real_const() : int_const();
  }
  if (r < 84) {
    if (const Var* v = any_var(real ? chance(85) : false, false, true)) return element(*v, depth);
    return real ? real_const() : int_const();
  }
  if (depth > 2) return real ? real_const() : int_const();
  // function references
  if (real) {
    const int f = pick(10);
    if (f < 4) return std::string(kRealFunctions[pick(9)]) + "(" + real_expr(depth + 1) + ")";
    if (f < 5) return "FLOAT(" + int_expr(depth + 1) + ")";
    if (f < 8 && !u_->stmt_funcs.empty()) {
      const auto& [name, n] = u_->stmt_funcs[static_cast<std::size_t>(pick(static_cast<int>(u_->stmt_funcs.size())))];
      if (name[0] < 'I' || name[0] > 'N') {
        std::string s = name + "(";
        for (int k = 0; k < n; ++k) s += (k ? "," : "") + real_expr(depth + 1);
        return s + ")";
      }
    }
    for (const Callee& c : callees_)
      if (c.function && c.real && c.name != u_->name && chance(60)) {
        std::string s = c.name + "(";
        for (std::size_t k = 0; k < c.array_param.size(); ++k) {
          s += k ? "," : "";
          const Var* a = c.array_param[k] ? any_var(true, false, true) : nullptr;
          s += a ? (chance(50) ? a->name : element(*a, depth + 1)) : real_expr(depth + 1);
        }
        return s + ")";
      }
    return "ABS(" + real_expr(depth + 1) + ")";
  }
  const int f = pick(4);
  if (f == 0) return "IABS(" + int_expr(depth + 1) + ")";
  if (f == 1) return "IFIX(" + real_expr(depth + 1) + ")";
  for (const Callee& c : callees_)
    if (c.function && !c.real && c.name != u_->name && chance(60)) {
      std::string s = c.name + "(";
      for (std::size_t k = 0; k < c.array_param.size(); ++k) {
        s += k ? "," : "";
        const Var* a = c.array_param[k] ? any_var(false, false, true) : nullptr;
        s += a ? (chance(50) ? a->name : element(*a, depth + 1)) : int_expr(depth + 1);
      }
      return s + ")";
    }
  return "IABS(" + int_expr(depth + 1) + ")";
}

// Expressions: a term is an operand, a parenthesised expression or a power; unary minus
// only where FORTRAN allows it (first in an expression or in parentheses).
std::string ProgramGenerator::real_expr(int depth) {
  std::string s;
  const int terms = depth > 2 ? 1 : 1 + pick(depth ? 3 : 5);
  for (int t = 0; t < terms; ++t) {
    if (t) s += "+-*/"[pick(4)];
    else if (chance(12)) s += "-";
    const int k = pick(100);
    if (k < 12 && depth < 3) s += "(" + real_expr(depth + 1) + ")";
    else if (k < 20 && depth < 3) {
      std::string base = chance(70) ? operand(true, depth + 1) : "(" + real_expr(depth + 1) + ")";
      std::string ex = chance(40) ? std::to_string(1 + pick(3)) : chance(50) ? operand(true, depth + 1)
                                                                             : "(" + real_expr(depth + 1) + ")";
      s += base + "**" + ex;
    } else if (k < 25 && depth < 3) {
      s += "(-" + operand(true, depth + 1) + ")";
    } else {
      s += operand(true, depth);
    }
  }
  return s;
}

std::string ProgramGenerator::int_expr(int depth) {
  std::string s;
  const int terms = depth > 2 ? 1 : 1 + pick(depth ? 2 : 4);
  for (int t = 0; t < terms; ++t) {
    if (t) s += "+-*/"[pick(4)];
    else if (chance(10)) s += "-";
    const int k = pick(100);
    if (k < 12 && depth < 3) s += "(" + int_expr(depth + 1) + ")";
    else if (k < 16 && depth < 3) s += operand(false, depth + 1) + "**" + std::to_string(1 + pick(3));
    else s += operand(false, depth);
  }
  return s;
}

std::string ProgramGenerator::target(bool& real) {
  real = chance(65);
  std::vector<const Var*> c;
  for (const Var& v : u_->vars)
    if (v.real == real) c.push_back(&v);
  if (c.empty()) {
    real = !real;
    for (const Var& v : u_->vars)
      if (v.real == real) c.push_back(&v);
  }
  const Var& v = *c[static_cast<std::size_t>(pick(static_cast<int>(c.size())))];
  return v.dims.empty() ? v.name : element(v, 1);
}

std::string ProgramGenerator::io_list(bool input) {
  std::string s;
  const int n = 1 + pick(4);
  for (int k = 0; k < n; ++k) {
    s += k ? "," : "";
    const int r = pick(100);
    const bool real = chance(60);
    if (r < 45) {
      if (const Var* v = any_var(real, true, false)) {
        s += v->name;
        continue;
      }
    }
    const Var* a = any_var(real, false, true);
    if (!a) a = any_var(!real, false, true);
    if (!a) {
      const Var* v = any_var(real, true, false);
      if (!v) v = any_var(!real, true, false);
      s += v ? v->name : u_->vars.front().name;
      continue;
    }
    if (r < 65) {
      s += element(*a, 2);
    } else if (r < 80) {
      s += a->name;  // the whole array
    } else {
      // implied DO over the first subscript
      const Var* i = any_var(false, true, false);
      if (!i || i->dummy || i->common) {
        s += element(*a, 2);
        continue;
      }
      std::string e = a->name + "(" + i->name;
      for (std::size_t d = 1; d < a->dims.size(); ++d) e += "," + std::to_string(1 + pick(a->dims[d]));
      e += ")";
      s += "(" + e + "," + i->name + "=1," + std::to_string(a->dims[0]) + (chance(30) ? ",1)" : ")");
    }
  }
  (void)input;
  return s;
}

std::string ProgramGenerator::format_text() {
  std::string s = "(";
  const int n = 1 + pick(6);
  for (int k = 0; k < n; ++k) {
    if (k) s += chance(85) ? "," : "/";
    const int r = pick(100);
    if (r < 15) s += (chance(40) ? std::to_string(1 + pick(5)) : "") + "I" + std::to_string(1 + pick(10));
    else if (r < 32) s += (chance(40) ? std::to_string(1 + pick(7)) : "") + "F" + std::to_string(6 + pick(8)) + "." + std::to_string(pick(6));
    else if (r < 42) s += "E" + std::to_string(10 + pick(8)) + "." + std::to_string(1 + pick(8));
    else if (r < 48) s += "A" + std::to_string(1 + pick(8));
    else if (r < 56) s += std::to_string(1 + pick(9)) + "X";
    else if (r < 62) s += std::to_string(pick(3)) + "P" + "F10.4";
    else if (r < 74) {
      static const char* words[] = {"X =", "RPM", "ODP", "COMP OUTL", "L,C(L)", "PD1 GREATER THAN PDMAX", "A B",
                                    "N =", "RESTARTING", "*", "2/"};
      std::string w = words[pick(11)];
      s += std::to_string(w.size()) + "H" + w;
    } else if (r < 88) {
      static const char* words[] = {"X =", "RPM", "/$", "RESTARTING", "L,C(L) ", "N =", " ", "TIME", "2/", "P/"};
      std::string w = words[pick(10)];
      if (w == "/$") w = "T";
      s += "$" + w + "$";
    } else if (r < 94) {
      s += std::to_string(1 + pick(3)) + "(I" + std::to_string(2 + pick(4)) + ",F" + std::to_string(8 + pick(4)) + ".3)";
    } else {
      s += "/";
    }
  }
  return s + ")";
}

// One statement as cards: label in 1-5, the text from column 7, continued on cards with
// 1, 2, ... in column 6 after 66 characters (split at a comma or an operator when it can).
void ProgramGenerator::card(const std::string& text, int label) {
  // at most 9 continuation cards (column 6 holds one digit): a longer statement is dropped
  std::string rest = text.size() > 9 * 60 ? "CONTINUE" : text;
  int cont = 0;
  while (true) {
    std::string head;
    char l[8];
    if (cont == 0) {
      if (label) std::snprintf(l, sizeof l, "%5d ", label);
      else std::snprintf(l, sizeof l, "      ");
    } else {
      std::snprintf(l, sizeof l, "     %d", cont % 10);
    }
    head = l;
    if (rest.size() <= 66) {
      u_->lines.push_back(head + rest);
      return;
    }
    std::size_t cut = 66;
    for (std::size_t k = 66; k > 40; --k)
      if (std::string(",+-*/").find(rest[k - 1]) != std::string::npos) {
        cut = k;
        break;
      }
    u_->lines.push_back(head + rest.substr(0, cut));
    rest = rest.substr(cut);
    ++cont;
  }
}

void ProgramGenerator::declarations() {
  Unit& u = *u_;
  // arrays: locals, and the dummies the unit's header names as arrays
  std::string dim;
  auto declare = [&](Var v) {
    std::string d = v.name + "(";
    for (std::size_t i = 0; i < v.dims.size(); ++i) d += (i ? "," : "") + std::to_string(v.dims[i]);
    dim += (dim.empty() ? "" : ",") + d + ")";
    u.vars.push_back(std::move(v));
  };
  for (Var& v : u.vars)
    if (v.dummy && !v.dims.empty()) {
      std::string d = v.name + "(";
      for (std::size_t i = 0; i < v.dims.size(); ++i) d += (i ? "," : "") + std::to_string(v.dims[i]);
      dim += (dim.empty() ? "" : ",") + d + ")";
    }
  const int arrays = pick(5);
  for (int k = 0; k < arrays; ++k) {
    Var v;
    v.real = chance(60);
    v.name = fresh_name(v.real);
    const int nd = 1 + (chance(60) ? 0 : chance(60) ? 1 : 2);
    for (int d = 0; d < nd; ++d) v.dims.push_back(2 + pick(5));
    declare(v);
  }
  // scalars
  const int scalars = 3 + pick(6);
  for (int k = 0; k < scalars; ++k) {
    Var v;
    v.real = k % 3 != 0;
    v.name = fresh_name(v.real);
    u.vars.push_back(v);
  }
  if (!dim.empty()) card("DIMENSION " + dim);
  // COMMON: some scalars and arrays, names only
  std::vector<Var*> commons;
  if (chance(45)) {
    std::string c;
    for (Var& v : u.vars)
      if (!v.dummy && chance(35)) {
        v.common = true;
        c += (c.empty() ? "" : ",") + v.name;
        commons.push_back(&v);
      }
    if (!c.empty()) card("COMMON " + c);
  }
  // EQUIVALENCE: a local scalar with an element of a local array, sometimes into COMMON
  if (chance(35)) {
    std::string e;
    const int groups = 1 + pick(2);
    for (int g = 0; g < groups; ++g) {
      std::vector<Var*> arrays_;
      for (Var& v : u.vars)
        if (!v.dummy && !v.dims.empty()) arrays_.push_back(&v);
      if (arrays_.empty()) break;
      Var* a = arrays_[static_cast<std::size_t>(pick(static_cast<int>(arrays_.size())))];
      Var s;
      s.real = a->real;
      s.name = fresh_name(s.real);
      s.common = a->common;
      // one subscript: the element's place (the original takes no more)
      int elements = 1;
      for (int d : a->dims) elements *= d;
      const std::string sub = std::to_string(1 + pick(elements));
      e += (e.empty() ? "" : ",") + (chance(70) ? "(" + s.name + "," + a->name + "(" + sub + "))"
                                                 : "(" + a->name + "(" + sub + ")," + s.name + ")");
      u.vars.push_back(s);
    }
    if (!e.empty()) card("EQUIVALENCE " + e);
  }
  // statement functions, before the first executable statement
  const int sfs = chance(40) ? 1 + pick(2) : 0;
  for (int k = 0; k < sfs; ++k) {
    const bool real = chance(75);
    std::string f = fresh_name(real, 3 + pick(3));
    const int n = 1 + pick(3);
    std::vector<std::string> params;
    std::vector<Var> saved = u.vars;
    std::string p;
    for (int i = 0; i < n; ++i) {
      Var d;
      d.real = chance(70);
      d.name = fresh_name(d.real, 1 + pick(2));
      p += (i ? "," : "") + d.name;
      params.push_back(d.name);
      u.vars.push_back(d);
    }
    // the body: its dummies, the unit's scalars, constants
    std::string body = real ? real_expr(1) : int_expr(1);
    u.vars = saved;
    for (const std::string& q : params) u.names.insert(q);
    u.stmt_funcs.push_back({f, n});
    card(f + "(" + p + ")=" + body);
  }
}

void ProgramGenerator::statement_block(int count, std::vector<int>& pending, int loop_depth) {
  Unit& u = *u_;
  auto new_label = [&]() { return u.next_label += 1 + pick(9); };
  // a pending jump target gets its statement now and then
  auto label_here = [&]() -> int {
    if (!pending.empty() && chance(45)) {
      int l = pending.back();
      pending.pop_back();
      return l;
    }
    return chance(8) ? new_label() : 0;
  };
  for (int k = 0; k < count; ++k) {
    int label = label_here();
    const int r = pick(100);
    if (r < 38) {
      bool real = false;
      std::string t = target(real);
      card(t + "=" + (real ? real_expr(0) : int_expr(0)), label);
    } else if (r < 46 && loop_depth < 3) {
      // DO n v = m1, m2 [, m3]: the body, then the terminal statement
      const Var* v = nullptr;
      for (int tries = 0; tries < 8 && (!v || v->dummy || v->common); ++tries) v = any_var(false, true, false);
      if (!v || v->dummy || v->common) {
        card("CONTINUE", label);
        continue;
      }
      const Var* lim = any_var(false, true, false);
      const std::string m2 = lim && chance(30) ? lim->name : std::to_string(1 + pick(20));
      const int end = new_label();
      std::string head = "DO " + std::to_string(end) + (chance(15) ? ", " : " ") + v->name + "=" +
                         std::to_string(1 + pick(3)) + "," + m2;
      if (chance(25)) head += "," + std::to_string(1 + pick(3));
      card(head, label);
      std::vector<int> inner;
      statement_block(1 + pick(3), inner, loop_depth + 1);
      for (int l : inner) card("CONTINUE", l);
      bool real = false;
      if (chance(50)) card("CONTINUE", end);
      else {
        std::string t = target(real);
        card(t + "=" + (real ? real_expr(1) : int_expr(1)), end);
      }
    } else if (r < 54) {
      // arithmetic IF to labels ahead
      const int a = new_label(), b = chance(30) ? a : new_label(), c = chance(30) ? b : new_label();
      for (int l : {a, b, c})
        if (std::find(pending.begin(), pending.end(), l) == pending.end()) pending.insert(pending.begin(), l);
      card("IF(" + (chance(50) ? real_expr(1) : int_expr(1)) + ")" + std::to_string(a) + "," + std::to_string(b) +
               "," + std::to_string(c),
           label);
    } else if (r < 58) {
      const int a = new_label();
      pending.insert(pending.begin(), a);
      card("GO TO " + std::to_string(a), label);
    } else if (r < 62) {
      const Var* i = any_var(false, true, false);
      if (!i) {
        card("CONTINUE", label);
        continue;
      }
      std::vector<int> ls;
      const int n = 2 + pick(3);
      for (int j = 0; j < n; ++j) ls.push_back(j && chance(25) ? ls.back() : new_label());
      std::string list;
      for (int l : ls) {
        list += (list.empty() ? "" : ",") + std::to_string(l);
        if (std::find(pending.begin(), pending.end(), l) == pending.end()) pending.insert(pending.begin(), l);
      }
      card("GO TO (" + list + ")" + (chance(50) ? "," : " ") + i->name, label);
    } else if (r < 65) {
      const Var* i = any_var(false, true, false);
      if (!i || i->dummy) {
        card("CONTINUE", label);
        continue;
      }
      const int a = new_label(), b = new_label();
      pending.insert(pending.begin(), a);
      pending.insert(pending.begin(), b);
      card("ASSIGN " + std::to_string(a) + " TO " + i->name, label);
      card("GO TO " + i->name + (chance(60) ? ",(" + std::to_string(a) + "," + std::to_string(b) + ")" : ""));
    } else if (r < 69) {
      const int a = new_label(), b = new_label();
      pending.insert(pending.begin(), a);
      pending.insert(pending.begin(), b);
      if (chance(50)) card("IF (SENSE SWITCH " + std::to_string(1 + pick(4)) + ") " + std::to_string(a) + "," + std::to_string(b), label);
      else card("IF (SENSE LIGHT " + std::to_string(1 + pick(24)) + ") " + std::to_string(a) + "," + std::to_string(b), label);
    } else if (r < 72) {
      card("SENSE LIGHT " + std::to_string(pick(25)), label);
    } else if (r < 75) {
      card(chance(60) ? "PAUSE " + std::to_string(pick(20)) : "PAUSE", label);
    } else if (r < 88) {
      // I/O with a FORMAT, written after the code
      const int f = new_label();
      u.formats.push_back(f);
      static const char* out[] = {"TYPE", "PRINT", "PUNCH", "PUNCH TAPE", "WRITE OUTPUT TAPE 3,"};
      static const char* in[] = {"ACCEPT", "READ", "ACCEPT TAPE", "READ INPUT TAPE 2,"};
      const bool input = chance(35);
      std::string kw = input ? in[pick(4)] : out[pick(5)];
      const bool unit = kw.back() == ',';
      card(kw + (unit ? "" : " ") + std::to_string(f) + (chance(90) ? "," + io_list(input) : ""), label);
    } else if (r < 94) {
      const Callee* c = nullptr;
      for (const Callee& x : callees_)
        if (!x.function && x.name != u.name) c = &x;
      if (!c) {
        bool real = false;
        std::string t = target(real);
        card(t + "=" + (real ? real_expr(0) : int_expr(0)), label);
        continue;
      }
      std::string s = "CALL " + c->name + "(";
      for (std::size_t k2 = 0; k2 < c->array_param.size(); ++k2) {
        s += k2 ? "," : "";
        const bool real = chance(60);
        const Var* a = c->array_param[k2] ? any_var(real, false, true) : nullptr;
        if (a) s += chance(60) ? a->name : element(*a, 1);
        else s += chance(50) ? operand(real, 1) : (real ? real_expr(1) : int_expr(1));
      }
      card(s + ")", label);
    } else if (r < 96 && loop_depth == 0) {
      card(chance(50) ? "STOP" : "STOP " + std::to_string(pick(100)), label);
    } else {
      card("CONTINUE", label);
    }
  }
}

void ProgramGenerator::unit(Unit& u) {
  u_ = &u;
  for (const Callee& c : callees_) u.names.insert(c.name);
  if (u.kind != Unit::Kind::Main) {
    const Callee* me = nullptr;
    for (const Callee& c : callees_)
      if (c.name == u.name) me = &c;
    std::string p;
    for (std::size_t k = 0; k < me->array_param.size(); ++k) {
      Var d;
      d.real = chance(65);
      d.dummy = true;
      d.name = fresh_name(d.real, 1 + pick(4));
      if (me->array_param[k]) {
        const int nd = 1 + (chance(65) ? 0 : 1);
        for (int i = 0; i < nd; ++i) d.dims.push_back(2 + pick(4));
      }
      p += (k ? "," : "") + d.name;
      u.vars.push_back(d);
    }
    card(std::string(u.kind == Unit::Kind::Subroutine ? "SUBROUTINE " : "FUNCTION ") + u.name + "(" + p + ")");
  }
  declarations();
  std::vector<int> pending;
  if (u.kind == Unit::Kind::Function) {
    std::string v = u.real_function ? real_expr(0) : int_expr(0);
    card(u.name + "=" + v);
  }
  statement_block(6 + pick(18), pending, 0);
  for (int l : pending) card("CONTINUE", l);
  if (u.kind == Unit::Kind::Function) card(u.name + "=" + (u.real_function ? real_expr(0) : int_expr(0)));
  if (u.kind != Unit::Kind::Main) card("RETURN");
  else if (chance(70)) card("STOP");
  for (int f : u.formats) card("FORMAT" + format_text(), f);
  card("END");
}

std::string ProgramGenerator::program() {
  callees_.clear();
  // the subprograms first decided, so that the main program can call them
  const int subs = pick(3);
  std::set<std::string> taken;
  for (int k = 0; k < subs; ++k) {
    Callee c;
    c.function = chance(50);
    c.real = chance(60);
    Unit dummy;
    u_ = &dummy;
    for (const Callee& x : callees_) dummy.names.insert(x.name);
    c.name = fresh_name(c.real, 4 + pick(3));
    const int n = 1 + pick(4);
    for (int i = 0; i < n; ++i) c.array_param.push_back(chance(30));
    callees_.push_back(c);
  }
  std::string deck;
  Unit main;
  unit(main);
  for (const std::string& l : main.lines) deck += l + "\n";
  for (const Callee& c : callees_) {
    Unit s;
    s.kind = c.function ? Unit::Kind::Function : Unit::Kind::Subroutine;
    s.name = c.name;
    s.real_function = c.real;
    s.names.insert(c.name);
    unit(s);
    for (const std::string& l : s.lines) deck += l + "\n";
  }
  return deck;
}

}  // namespace sds::fortran::test
