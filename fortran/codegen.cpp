// codegen.cpp — phase 5 of the FORTRAN compiler: analysed unit to assembly text.
//
//   "      Y(I)=Y(I)+H*T" -> LDP H / FLM T / LDX I / FLA Y-2,2 / LDX I / STD Y-2,2
//
// Known inaccuracies: as codegen.h (temporary-area rule inferred; IF and multi-term
// chains are same-length reconstructions).
#include "fortran/codegen.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "emulator/isa.h"
#include "fortran/runtime_abi.h"

namespace sds::fortran {

bool real_words(long double value, std::uint32_t& low, std::uint32_t& high) {
  if (value == 0) {
    low = high = 0;
    return true;
  }
  int e = 0;
  long double m = std::frexp(value, &e);  // value = m * 2^e, 0.5 <= m < 1
  if (e > 255 || e < -256) return false;
  // 39-bit fraction: sign + 38 bits, truncated (no rounding), fortran2.md §3.2, §4.2
  auto frac = static_cast<std::uint64_t>(std::ldexp(m, 38));
  high = static_cast<std::uint32_t>(frac >> 15) & 077777777;
  low = static_cast<std::uint32_t>(((frac & 077777) << 9) | (static_cast<std::uint32_t>(e) & 0777));
  return true;
}

namespace {

using K = Stmt::Kind;
using RK = Expr::RefKind;

std::string oct(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0%o", v);
  return b;
}

ExprPtr clone(const Expr& e) {
  auto c = std::make_unique<Expr>();
  c->kind = e.kind;
  c->pos = e.pos;
  c->ival = e.ival;
  c->rval = e.rval;
  c->text = e.text;
  c->name = e.name;
  c->has_args = e.has_args;
  for (const auto& a : e.args) c->args.push_back(clone(*a));
  c->op = e.op;
  if (e.lhs) c->lhs = clone(*e.lhs);
  if (e.rhs) c->rhs = clone(*e.rhs);
  c->type = e.type;
  c->ref = e.ref;
  c->sym = e.sym;
  c->sf_index = e.sf_index;
  return c;
}

ExprPtr int_const(int v) {
  auto c = std::make_unique<Expr>();
  c->kind = Expr::Kind::Int;
  c->ival = v;
  c->type = Type::Int;
  return c;
}
ExprPtr bin(char op, ExprPtr l, ExprPtr r) {
  auto b = std::make_unique<Expr>();
  b->kind = Expr::Kind::Bin;
  b->op = op;
  b->type = Type::Int;
  b->lhs = std::move(l);
  b->rhs = std::move(r);
  return b;
}

struct Line {
  std::string label, op, operand, comment;
  int words = 1;
};

// An addressable memory operand: `setup` runs just before the instruction (LDX ...);
// `clobbers` says whether the setup uses A/B (then the operand cannot be used while a
// value is being accumulated).
struct Operand {
  std::string addr;
  bool indirect = false;
  bool indexed = false;
  std::vector<Line> setup;
  bool clobbers = false;
  Type type = Type::Real;
  std::string note;
};

class Gen {
 public:
  Gen(const Sema& s, Diagnostics& d) : s_(s), d_(d) {}
  CodeGen run();

 private:
  const Sema& s_;
  Diagnostics& d_;
  const Stmt* cur_ = nullptr;
  std::vector<Line> code_;
  std::string p_;  // prefix of generated names, chosen to avoid every FORTRAN name
  int gen_ = 0;
  std::map<std::pair<int, std::string>, std::string> consts_;  // (kind, value) -> label
  std::vector<Line> pool_;
  std::set<std::string> pops_used_;
  std::map<const Symbol*, std::string> names_;
  std::string entry_;

  void err(SourcePos p, const std::string& m) { d_.error(p, m, cur_ ? cur_->card : std::string{}); }

  void emit(std::string op, std::string operand = {}, std::string comment = {}, std::string label = {}) {
    if (abi::find_pop(op) || (op.back() == '*' && abi::find_pop(op.substr(0, op.size() - 1))))
      pops_used_.insert(op.back() == '*' ? op.substr(0, op.size() - 1) : op);
    code_.push_back({std::move(label), std::move(op), std::move(operand), std::move(comment), 1});
  }
  void emit_lines(const std::vector<Line>& ls) {
    for (const Line& l : ls) emit(l.op, l.operand, l.comment, l.label);
  }
  void define(const std::string& label) { code_.push_back({label, "EQU", "*", {}, 0}); }
  std::string fresh() { return p_ + "G" + std::to_string(++gen_); }
  std::string stmt_label(int n) const { return p_ + "L" + std::to_string(n); }
  std::string base() const { return p_ + "BASE"; }
  std::string tv(const Symbol* ext) const {
    for (std::size_t i = 0; i < s_.externals.size(); ++i)
      if (s_.externals[i] == ext) return base() + (i ? "+" + std::to_string(i) : "");
    return base();
  }
  static std::string sys(std::uint32_t slot) { return oct(slot); }
  std::string name(const Symbol* s) const { return names_.at(s); }
  std::string sf_slot(const Expr& e) const;
  std::string sf_link(const Symbol* f) const;

  // Temporaries: first fit, released in reverse order (free_temp counts words: 2 per
  // real, 1 per integer), subscript ones (keep) at the statement's end. Reals and
  // integers have separate areas and an integer temporary takes a 2-word slot; a unit
  // that uses ** reserves 4 more words. That rule reproduces the original's temporary
  // areas for all six units we could check (goldens S1, S2, S4 and the memo's main
  // program: 2, 0, 6, 6, 0, 0 and 8 words); its reason is not known (fortran2.md §5.1).
  struct Pool {
    std::vector<bool> used;
    int max = 0;
    int take(int words) {
      int at = 0;
      for (;; ++at) {
        bool fits = true;
        for (int i = at; i < at + words && fits; ++i)
          fits = i >= static_cast<int>(used.size()) || !used[static_cast<std::size_t>(i)];
        if (fits) break;
      }
      if (static_cast<int>(used.size()) < at + words) used.resize(static_cast<std::size_t>(at + words), false);
      for (int i = at; i < at + words; ++i) used[static_cast<std::size_t>(i)] = true;
      max = std::max(max, at + words);
      return at;
    }
    void give(int at, int words) {
      for (int i = at; i < at + words; ++i) used[static_cast<std::size_t>(i)] = false;
    }
  };
  static constexpr int kIntHandle = 100000;  // temp(t) >= this: the integer area
  Pool real_pool_, int_pool_;
  bool uses_power_ = false;
  struct Held { bool integer; int at; };
  std::vector<Held> stack_;
  int alloc_temp(int words, bool keep = false) {
    bool integer = words == 1;
    int at = integer ? int_pool_.take(2) : real_pool_.take(2);
    if (!keep) stack_.push_back({integer, at});
    return integer ? kIntHandle + at : at;
  }
  void free_temp(int words) {
    while (words > 0 && !stack_.empty()) {
      Held h = stack_.back();
      stack_.pop_back();
      (h.integer ? int_pool_ : real_pool_).give(h.at, 2);
      words -= h.integer ? 1 : 2;
    }
  }
  void reset_temps() {
    real_pool_.used.clear();
    int_pool_.used.clear();
    stack_.clear();
  }
  int temp_words() const { return real_pool_.max + int_pool_.max + (uses_power_ ? 4 : 0); }
  std::string temp(int t) const {
    if (t >= kIntHandle) return p_ + "TI" + (t > kIntHandle ? "+" + std::to_string(t - kIntHandle) : "");
    return p_ + "T" + (t ? "+" + std::to_string(t) : "");
  }

  std::string int_k(std::int32_t v) {
    auto key = std::make_pair(0, std::to_string(v));
    auto it = consts_.find(key);
    if (it != consts_.end()) return it->second;
    std::string l = p_ + "K" + std::to_string(consts_.size() + 1);
    consts_[key] = l;
    pool_.push_back({l, "DATA", std::to_string(v), "integer constant", 1});
    return l;
  }
  std::string real_k(long double v, SourcePos pos) {
    std::uint32_t lo = 0, hi = 0;
    if (!real_words(v, lo, hi)) err(pos, "real constant out of range (about 4.3E-78 to 5.8E76)");
    auto key = std::make_pair(1, oct(lo) + "," + oct(hi));
    auto it = consts_.find(key);
    if (it != consts_.end()) return it->second;
    std::string l = p_ + "K" + std::to_string(consts_.size() + 1);
    consts_[key] = l;
    char note[64];
    std::snprintf(note, sizeof note, "%.12Lg", v);
    pool_.push_back({l, "DATA", key.second, std::string("real ") + note + ", low word first", 2});
    return l;
  }

  // operands
  bool subscript_simple(const Expr& sub) const {
    return sub.kind == Expr::Kind::Int ||
           (sub.kind == Expr::Kind::Ref && sub.ref == RK::Scalar && sub.type == Type::Int);
  }
  std::optional<Operand> operand(const Expr& e, Type ctx, bool allow_clobber);
  Operand element(const Expr& e, bool allow_clobber, bool& ok);
  Operand whole_array(const Expr& e);
  bool direct(const Expr& e, Type ctx) { return operand(e, ctx, false).has_value(); }
  void index_to_x(const Expr& e, std::vector<Line>& out, int adjust);

  // expressions
  void load(const Expr& e, Type want);
  void load_int(const Expr& e);
  void load_real(const Expr& e);
  void apply(char op, const Operand& o, Type mode);
  struct Term { const Expr* e; bool neg; };
  void flatten_sum(const Expr& e, bool neg, Type mode, std::vector<Term>& out);
  void flatten_product(const Expr& e, bool div, std::vector<Term>& out);
  void chain(const std::vector<Term>& terms, bool sum, Type mode);
  void power(const Expr& e);
  struct Arg { Operand o; Type type; };
  void call_args(const std::vector<ExprPtr>& args, std::vector<Arg>& out, int& temp_words);
  void pass(const std::vector<Arg>& args);
  void call(const Expr& e);
  void store(const Expr& target, Type value_type, int pre_index_temp);

  // statements
  void statement(const Stmt& st);
  void io(const Stmt& st);
  void io_items(const std::vector<IoItem>& items);
  struct Loop { int end; std::string incr, exit; };
  std::vector<Loop> loops_;
  void loop_head(const Expr& var, const Expr& m1, const Expr& m2, const Expr* m3, Loop& lp);
  void stmt_func(const StmtFunc& f);

  std::string simple_operand_text(const Operand& o) const {
    return o.addr + (o.indexed ? ",2" : "");
  }
  std::string op_with(const std::string& op, const Operand& o) const { return op + (o.indirect ? "*" : ""); }
};

std::string Gen::sf_slot(const Expr& e) const {
  for (const StmtFunc& f : s_.stmt_funcs)
    if (f.stmt == cur_) return p_ + "D" + std::to_string(f.first_slot + e.sf_index);
  return base();
}

std::string Gen::sf_link(const Symbol* f) const {
  for (std::size_t i = 0; i < s_.stmt_funcs.size(); ++i)
    if (s_.stmt_funcs[i].sym == f) return p_ + "F" + std::to_string(i + 1);
  return base();
}

void Gen::index_to_x(const Expr& e, std::vector<Line>& out, int adjust) {
  // linear subscript i + d1*j + d1*d2*k, computed in A at run time (even for constants,
  // fortran2.md §5.2), then copied to X; `adjust` is subtracted for dummy arrays.
  const Symbol* s = e.sym;
  ExprPtr lin = clone(*e.args[0]);
  int mul = 1;
  for (std::size_t i = 1; i < e.args.size(); ++i) {
    mul *= s->dims[i - 1];
    lin = bin('+', bin('*', int_const(mul), clone(*e.args[i])), std::move(lin));
  }
  if (adjust) lin = bin('-', std::move(lin), int_const(adjust));
  std::vector<Line> saved;
  saved.swap(code_);
  load_int(*lin);
  // the original goes through a temporary (U(I)=U(I+1) is 7 words in its map)
  int t = alloc_temp(1, true);
  emit("STA", temp(t), "subscript");
  emit("LDX", temp(t));
  saved.swap(code_);
  for (Line& l : saved) out.push_back(std::move(l));
}

Operand Gen::element(const Expr& e, bool allow_clobber, bool& ok) {
  Operand o;
  const Symbol* s = e.sym;
  o.type = s->type;
  o.indexed = true;
  o.note = e.name + "(...)";
  int k = 1, mul = 1;
  for (std::size_t i = 1; i < s->dims.size(); ++i) {
    mul *= s->dims[i - 1];
    k += mul;
  }
  const int w = s->elem_words();
  bool simple = e.args.size() == 1 && subscript_simple(*e.args[0]);
  if (s->dummy) {
    // the slot's second word holds the actual address with the index tag (§5.3): the
    // instruction goes indirect through it unindexed, X applies at the tagged word
    o.addr = name(s) + "+1";
    o.indirect = true;
    o.indexed = false;
    if (simple) {
      const Expr& sub = *e.args[0];
      if (sub.kind == Expr::Kind::Int) {
        o.setup.push_back({"", "LDX", int_k(sub.ival - 1), "subscript - 1", 1});
      } else {
        o.setup.push_back({"", sub.sym->dummy ? "LDX*" : "LDX", name(sub.sym), "", 1});
        o.setup.push_back({"", "EAX", "-1,2", "X = subscript - 1", 1});
      }
    } else {
      if (!allow_clobber) {
        ok = false;
        return o;
      }
      index_to_x(e, o.setup, k);
      o.clobbers = true;
    }
    return o;
  }
  o.addr = name(s) + "-" + std::to_string(w * k);
  if (simple) {
    const Expr& sub = *e.args[0];
    if (sub.kind == Expr::Kind::Int)
      o.setup.push_back({"", "LDX", int_k(sub.ival), "", 1});
    else
      o.setup.push_back({"", sub.sym->dummy ? "LDX*" : "LDX", name(sub.sym), "", 1});
    return o;
  }
  if (!allow_clobber) {
    ok = false;
    return o;
  }
  index_to_x(e, o.setup, 0);
  o.clobbers = true;
  return o;
}

Operand Gen::whole_array(const Expr& e) {
  Operand o;
  o.type = e.sym->type;
  if (e.sym->dummy) {
    o.addr = name(e.sym);
    o.indirect = true;
  } else {
    o.addr = name(e.sym);
  }
  return o;
}

std::optional<Operand> Gen::operand(const Expr& e, Type ctx, bool allow_clobber) {
  Operand o;
  switch (e.kind) {
    case Expr::Kind::Int:
      if (ctx == Type::Real) {
        o.addr = real_k(static_cast<long double>(e.ival), e.pos);
        o.type = Type::Real;
      } else {
        o.addr = int_k(e.ival);
        o.type = Type::Int;
      }
      return o;
    case Expr::Kind::Real:
      o.addr = real_k(e.rval, e.pos);
      o.type = Type::Real;
      return o;
    case Expr::Kind::Ref:
      switch (e.ref) {
        case RK::Scalar:
          o.addr = name(e.sym);
          o.indirect = e.sym->dummy;
          o.type = e.sym->type;
          return o;
        case RK::SfDummy:
          o.addr = sf_slot(e);
          o.indirect = true;
          o.type = e.type;
          return o;
        case RK::Element: {
          bool ok = true;
          Operand el = element(e, allow_clobber, ok);
          if (!ok) return std::nullopt;
          return el;
        }
        default: return std::nullopt;
      }
    default: return std::nullopt;
  }
}

// A chain of + and - (or, for reals, * and /) is compiled as the original did
// (fortran2.md §3.4 "operand order may be rearranged"; sizes checked against the memo's
// INTRKPMC label map, golden S4): the complex terms are computed from the last to the
// first, all but the leftmost parked in temporaries; the leftmost stays in the
// accumulator, the temporaries are combined into it, then the simple terms are applied
// straight from memory in their written order. A subtracted accumulator is negated (FLN)
// before the simple terms: X - Y*Z gives  LDP Y; FLM Z; FLN; FLA X.
void Gen::flatten_sum(const Expr& e, bool neg, Type mode, std::vector<Term>& out) {
  if (e.type == mode && e.kind == Expr::Kind::Bin && (e.op == '+' || e.op == '-')) {
    flatten_sum(*e.lhs, neg, mode, out);
    flatten_sum(*e.rhs, e.op == '-' ? !neg : neg, mode, out);
    return;
  }
  if (e.type == mode && e.kind == Expr::Kind::Neg) {
    flatten_sum(*e.lhs, !neg, mode, out);
    return;
  }
  out.push_back({&e, neg});
}

void Gen::flatten_product(const Expr& e, bool div, std::vector<Term>& out) {
  if (e.type == Type::Real && e.kind == Expr::Kind::Bin && (e.op == '*' || (e.op == '/' && !div))) {
    flatten_product(*e.lhs, div, out);
    if (e.op == '*') flatten_product(*e.rhs, div, out);
    else out.push_back({e.rhs.get(), true});
    return;
  }
  out.push_back({&e, div});
}

void Gen::chain(const std::vector<Term>& terms, bool sum, Type mode) {
  std::vector<bool> simple(terms.size());
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const Expr& x = *terms[i].e;
    // an integer subexpression in a real chain is computed and floated first
    simple[i] = direct(x, mode) && !(mode == Type::Real && x.type == Type::Int && x.kind != Expr::Kind::Int &&
                                     x.kind != Expr::Kind::Ref);
  }
  // the accumulator term: the leftmost complex one that may sit in A:B (a divisor may not)
  int acc = -1;
  for (std::size_t i = 0; i < terms.size(); ++i)
    if (!simple[i] && (sum || !terms[i].neg)) {
      acc = static_cast<int>(i);
      break;
    }
  const int w = mode == Type::Real ? 2 : 1;
  std::vector<std::pair<std::size_t, int>> parked;  // term, temporary
  for (std::size_t k = terms.size(); k-- > 0;) {
    if (simple[k] || static_cast<int>(k) == acc) continue;
    load(*terms[k].e, mode);
    int t = alloc_temp(w);
    emit(mode == Type::Real ? "STD" : "STA", temp(t), "temporary");
    parked.push_back({k, t});
  }
  bool acc_neg = false;
  std::size_t first_simple = terms.size();
  if (acc >= 0) {
    load(*terms[static_cast<std::size_t>(acc)].e, mode);
    acc_neg = sum && terms[static_cast<std::size_t>(acc)].neg;
  } else {
    for (std::size_t i = 0; i < terms.size(); ++i)
      if (simple[i]) {
        first_simple = i;
        break;
      }
    load(*terms[first_simple].e, mode);
    acc_neg = terms[first_simple].neg;  // a product chain starts with a multiplier
  }
  auto op_for = [&](bool neg) -> char {
    if (sum) return neg == acc_neg ? '+' : '-';
    return neg ? '/' : '*';
  };
  // temporaries in written order
  std::sort(parked.begin(), parked.end());
  for (const auto& [k, t] : parked) {
    Operand to;
    to.addr = temp(t);
    to.type = mode;
    apply(op_for(terms[k].neg), to, mode);
  }
  for (std::size_t i = parked.size(); i-- > 0;) free_temp(w);
  if (acc_neg) {
    emit(mode == Type::Real ? "FLN" : "CNA", "", "negate");
    acc_neg = false;
  }
  for (std::size_t i = 0; i < terms.size(); ++i) {
    if (!simple[i] || i == first_simple) continue;
    auto o = *operand(*terms[i].e, mode, false);
    apply(sum ? (terms[i].neg ? '-' : '+') : (terms[i].neg ? '/' : '*'), o, mode);
  }
}

void Gen::load(const Expr& e, Type want) {
  if (want == Type::Real) {
    load_real(e);
  } else {
    load_int(e);
  }
}

void Gen::apply(char op, const Operand& o, Type mode) {
  emit_lines(o.setup);
  std::string m;
  if (mode == Type::Int) {
    m = op == '+' ? "ADD" : op == '-' ? "SUB" : op == '*' ? "XMP" : "XDV";
  } else if (o.type == Type::Int) {
    m = op == '+' ? "FTA" : op == '-' ? "FTS" : op == '*' ? "FTM" : "FTD";  // float memory integer first
  } else {
    m = op == '+' ? "FLA" : op == '-' ? "FLS" : op == '*' ? "FLM" : "FLD";
  }
  emit(op_with(m, o), simple_operand_text(o), o.note);
}

void Gen::load_int(const Expr& e) {
  if (auto o = operand(e, Type::Int, true)) {
    emit_lines(o->setup);
    emit(op_with("LDA", *o), simple_operand_text(*o), o->note);
    return;
  }
  switch (e.kind) {
    case Expr::Kind::Neg:
      load_int(*e.lhs);
      emit("CNA", "", "negate");
      return;
    case Expr::Kind::Bin: {
      if (e.op == '^') {
        power(e);
        return;
      }
      if (e.op == '+' || e.op == '-') {
        std::vector<Term> terms;
        flatten_sum(e, false, Type::Int, terms);
        chain(terms, true, Type::Int);
        return;
      }
      // integer * and / keep their written order: reordering would change truncation
      bool commutative = e.op == '*';
      auto r = operand(*e.rhs, Type::Int, false);
      if (r) {
        load_int(*e.lhs);
        apply(e.op, *r, Type::Int);
        return;
      }
      auto l = operand(*e.lhs, Type::Int, false);
      if (l && commutative) {
        load_int(*e.rhs);
        apply(e.op, *l, Type::Int);
        return;
      }
      load_int(*e.rhs);
      int t = alloc_temp(1);
      emit("STA", temp(t), "temporary");
      load_int(*e.lhs);
      Operand to;
      to.addr = temp(t);
      to.type = Type::Int;
      apply(e.op, to, Type::Int);
      free_temp(1);
      return;
    }
    case Expr::Kind::Ref:
      if (e.ref == RK::FunctionCall || e.ref == RK::StmtFuncCall) {
        call(e);
        return;
      }
      break;
    default: break;
  }
  err(e.pos, "cannot compute this expression");
}

void Gen::load_real(const Expr& e) {
  if (auto o = operand(e, Type::Real, true)) {
    emit_lines(o->setup);
    emit(op_with(o->type == Type::Int ? "LTF" : "LDP", *o), simple_operand_text(*o), o->note);
    return;
  }
  if (e.type == Type::Int) {
    // an integer subexpression in a real context: compute it, then float it (§3.4)
    load_int(e);
    int t = alloc_temp(1);
    emit("STA", temp(t), "temporary");
    emit("LTF", temp(t), "float it");
    free_temp(1);
    return;
  }
  switch (e.kind) {
    case Expr::Kind::Neg:
      load_real(*e.lhs);
      emit("FLN", "", "negate");
      return;
    case Expr::Kind::Bin: {
      if (e.op == '^') {
        power(e);
        return;
      }
      std::vector<Term> terms;
      bool sum = e.op == '+' || e.op == '-';
      if (sum) flatten_sum(e, false, Type::Real, terms);
      else flatten_product(e, false, terms);
      chain(terms, sum, Type::Real);
      return;
    }
    case Expr::Kind::Ref:
      if (e.ref == RK::FunctionCall || e.ref == RK::StmtFuncCall) {
        call(e);
        return;
      }
      break;
    default: break;
  }
  err(e.pos, "cannot compute this expression");
}

// x**y: always 230SYS through slot 0230 (fortran2.md §3.4): FFA x; FNA y; BRM* 0230.
// In a real expression an integer exponent (or base) is passed as a real.
void Gen::power(const Expr& e) {
  uses_power_ = true;
  Type mode = e.type;
  std::vector<Arg> args;
  int temps = 0;
  for (const Expr* x : {e.lhs.get(), e.rhs.get()}) {
    Arg a;
    a.type = mode;
    std::optional<Operand> o;
    if (x->type == mode || x->kind == Expr::Kind::Int) o = operand(*x, mode, true);
    if (o && o->type == mode) {
      a.o = *o;
    } else {
      load(*x, mode);
      int t = alloc_temp(mode == Type::Real ? 2 : 1);
      temps += mode == Type::Real ? 2 : 1;
      emit(mode == Type::Real ? "STD" : "STA", temp(t), "temporary");
      a.o.addr = temp(t);
      a.o.type = mode;
    }
    args.push_back(a);
  }
  pass(args);
  emit("BRM*", sys(abi::kSysPower), "230SYS: **");
  free_temp(temps);
}

void Gen::call_args(const std::vector<ExprPtr>& args, std::vector<Arg>& out, int& temp_words) {
  for (const auto& ap : args) {
    const Expr& a = *ap;
    Arg g;
    g.type = a.type;
    if (a.kind == Expr::Kind::Ref && a.ref == RK::WholeArray) {
      g.o = whole_array(a);
    } else if (auto o = operand(a, a.type, true)) {
      g.o = *o;
    } else {
      load(a, a.type);
      int w = a.type == Type::Real ? 2 : 1;
      int t = alloc_temp(w);
      temp_words += w;
      emit(a.type == Type::Real ? "STD" : "STA", temp(t), "argument value");
      g.o.addr = temp(t);
    }
    out.push_back(std::move(g));
  }
}

void Gen::pass(const std::vector<Arg>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const Arg& a = args[i];
    emit_lines(a.o.setup);
    std::string m = a.type == Type::Real ? (i ? "FNA" : "FFA") : (i ? "XNA" : "XFA");
    emit(op_with(m, a.o), simple_operand_text(a.o), a.o.note);
  }
}

void Gen::call(const Expr& e) {
  std::vector<Arg> args;
  int temps = 0;
  call_args(e.args, args, temps);
  pass(args);
  if (e.ref == RK::StmtFuncCall) {
    emit("BRM", sf_link(e.sym), "statement function " + e.name);
  } else {
    emit("BRM*", tv(e.sym), e.name);
  }
  free_temp(temps);
}

// Stores A (integer) or A:B (real) of type `value_type` into `target`.
void Gen::store(const Expr& target, Type value_type, int pre_index_temp) {
  Operand o;
  if (target.ref == RK::Element && pre_index_temp >= 0) {
    o.addr = target.sym->dummy ? name(target.sym) + "+1" : name(target.sym);
    // address part of element(): recompute the folded offset
    bool ok = true;
    Operand el = element(target, true, ok);
    o = el;
    o.setup.clear();
    o.setup.push_back({"", "LDX", temp(pre_index_temp), "saved subscript", 1});
  } else {
    auto op = operand(target, target.type, false);
    o = *op;
  }
  emit_lines(o.setup);
  std::string m;
  if (target.type == Type::Int) m = value_type == Type::Int ? "STA" : "XST";
  else m = value_type == Type::Real ? "STD" : "FST";
  emit(op_with(m, o), simple_operand_text(o), target.name);
}

void Gen::loop_head(const Expr& var, const Expr& m1, const Expr& m2, const Expr* m3, Loop& lp) {
  // DO, FORTRAN II one-trip (§5.4): I = m1; BRU body; incr: ...; body ...; BRU incr; exit
  auto v = *operand(var, Type::Int, false);
  load_int(m1);
  emit("STA", simple_operand_text(v), var.name);
  std::string body = fresh();
  lp.incr = fresh();
  lp.exit = fresh();
  emit("BRU", body);
  auto lim = *operand(m2, Type::Int, false);
  bool unit_step = !m3 || (m3->kind == Expr::Kind::Int && m3->ival == 1);
  if (unit_step) {
    emit("MIN", simple_operand_text(v), var.name + " + 1", lp.incr);
    emit(op_with("LDA", lim), simple_operand_text(lim), "limit");
    emit("ADD", oct(abi::kConstOne), "+1 (run-time constant 1)");
    emit("SKG", simple_operand_text(v), "limit+1 > " + var.name + ": go on");
    emit("BRU", lp.exit);
  } else {
    auto step = *operand(*m3, Type::Int, false);
    emit(op_with("LDA", step), simple_operand_text(step), "step", lp.incr);
    emit(op_with("DOX", lim), simple_operand_text(lim), "add step, test limit");
    emit("DATA", v.addr, "address of " + var.name);
    emit("BRU", lp.exit);
  }
  define(body);
}

void Gen::io_items(const std::vector<IoItem>& items) {
  for (const IoItem& it : items) {
    if (it.is_do) {
      Loop lp;
      loop_head(*it.var, *it.m1, *it.m2, it.m3.get(), lp);
      io_items(it.items);
      emit("BRU", lp.incr);
      define(lp.exit);
      continue;
    }
    const Expr& e = *it.ref;
    if (e.ref == RK::WholeArray) {
      // whole array: first element, element count, 233SYS (§5.4 TYPE pattern)
      // the original addresses the first element as A(1): LDX =1; FFA A-2,2 (§5.4)
      Operand o = whole_array(e);
      int n = 1;
      for (int d : e.sym->dims) n *= d;
      if (!e.sym->dummy) {
        emit("LDX", int_k(1), "first element");
        o.addr = name(e.sym) + "-" + std::to_string(e.sym->elem_words());
        o.indexed = true;
      }
      emit(op_with(e.type == Type::Real ? "FFA" : "XFA", o), simple_operand_text(o), e.name);
      emit("XNA", std::to_string(n), "element count (the address field is the count, as the original's)");
      emit("BRM*", sys(abi::kSysArrayItem), "233SYS: whole array");
      continue;
    }
    auto o = operand(e, e.type, true);
    if (!o) {
      err(e.pos, "not a variable");
      continue;
    }
    emit_lines(o->setup);
    emit(op_with(e.type == Type::Real ? "FIO" : "XIO", *o), simple_operand_text(*o), e.name);
  }
}

void Gen::io(const Stmt& st) {
  static const std::map<IoKind, std::uint32_t> slot = {
      {IoKind::Read, abi::kSysRead},           {IoKind::Punch, abi::kSysPunch},
      {IoKind::Print, abi::kSysPrint},         {IoKind::Type, abi::kSysType},
      {IoKind::Accept, abi::kSysAccept},       {IoKind::AcceptTape, abi::kSysAcceptTape},
      {IoKind::PunchTape, abi::kSysPunchTape}, {IoKind::ReadInputTape, abi::kSysReadInputTape},
      {IoKind::WriteOutputTape, abi::kSysWriteOutputTape}, {IoKind::ReadTape, abi::kSysReadTape},
      {IoKind::WriteTape, abi::kSysWriteTape}};
  std::uint32_t sl = slot.at(st.io);
  if (st.rhs) load_int(*st.rhs);
  emit("BRM*", sys(sl), abi::sys_routine_name(sl));
  if (st.format_label) emit("DATA", stmt_label(st.format_label), "FORMAT " + std::to_string(st.format_label));
  io_items(st.items);
  emit("BRM*", sys(abi::kSysEndOfList), "223SYS: end of list");
}

void Gen::stmt_func(const StmtFunc& f) {
  // BRU over; link: 0; BRM* 0201; FSD slot..; BRM* 0202; body; BRR link (§5.4)
  std::string over = fresh();
  std::string link = sf_link(f.sym);
  emit("BRU", over, "around statement function " + f.sym->name);
  emit("DATA", "0", "return link", link);
  emit("BRM*", sys(abi::kSysPrologue), "201SYS: start argument fetch");
  for (std::size_t i = 0; i < f.dummies.size(); ++i) {
    Expr d;
    d.sf_index = static_cast<int>(i);
    emit(f.dummy_types[i] == Type::Real ? "FSD" : "XSD", sf_slot(d), f.dummies[i]);
  }
  emit("BRM*", sys(abi::kSysArgCheck), "202SYS: all arguments used");
  load(*f.stmt->rhs, f.sym->type);
  emit("BRR", link, "return");
  define(over);
}

void Gen::statement(const Stmt& st) {
  cur_ = &st;
  reset_temps();
  if (st.label && st.kind != K::Format) define(stmt_label(st.label));
  switch (st.kind) {
    case K::Assign: {
      const Expr& t = *st.lhs;
      int pre = -1;
      if (t.ref == RK::Element && !direct(t, t.type)) {
        // the subscript needs A: compute it before the value and keep it (§5.4)
        bool ok = true;
        Operand el = element(t, true, ok);
        emit_lines(el.setup);
        pre = alloc_temp(1, true);
        emit("STX", temp(pre), "subscript of " + t.name);
      }
      Type vt = st.rhs->type;
      load(*st.rhs, vt);
      store(t, vt, pre);
      break;
    }
    case K::StmtFunc:
      for (const StmtFunc& f : s_.stmt_funcs)
        if (f.stmt == &st) stmt_func(f);
      break;
    case K::Goto: emit("BRU", stmt_label(st.labels[0])); break;
    case K::ComputedGoto: {
      auto o = *operand(*st.rhs, Type::Int, false);
      emit(op_with("LDA", o), simple_operand_text(o), st.rhs->name);
      emit("BRM*", sys(abi::kSysComputedGoTo), "206SYS: computed GO TO");
      emit("DATA", std::to_string(st.labels.size()), "number of branches");
      for (int l : st.labels) emit("BRU", stmt_label(l));
      break;
    }
    case K::AssignedGoto: {
      auto o = *operand(*st.rhs, st.rhs->type, false);
      emit(op_with(st.rhs->type == Type::Int ? "AGX" : "AGF", o), simple_operand_text(o), "assigned GO TO");
      break;
    }
    case K::AssignLabel: {
      auto o = *operand(*st.rhs, st.rhs->type, false);
      emit(op_with(st.rhs->type == Type::Int ? "ALX" : "ALF", o), simple_operand_text(o), "ASSIGN");
      emit("BRU", stmt_label(st.labels[0]), "the label assigned");
      break;
    }
    case K::ArithIf: {
      load(*st.rhs, st.rhs->type);
      // the sign and zero-ness of A decide for integers and (normalised) reals alike
      std::string n1 = stmt_label(st.labels[0]), n2 = stmt_label(st.labels[1]), n3 = stmt_label(st.labels[2]);
      // always five words, whatever labels coincide (INTRKPMC's label map, golden S4)
      emit("SKA", oct(abi::kConstSignBit), "A >= 0 ?");
      emit("BRU", n1, "negative");
      emit("SKG", oct(abi::kConstZero), "A > 0 ?");
      emit("BRU", n2, "zero");
      emit("BRU", n3, "positive");
      break;
    }
    case K::IfSenseSwitch:
    case K::IfSenseLight: {
      bool sw = st.kind == K::IfSenseSwitch;
      emit("LDA", int_k(st.number), sw ? "switch number" : "light number");
      std::uint32_t sl = sw ? abi::kSysIfSenseSwitch : abi::kSysIfSenseLight;
      emit("BRM*", sys(sl), abi::sys_routine_name(sl));
      emit("BRU", stmt_label(st.labels[0]), sw ? "set" : "on");
      emit("BRU", stmt_label(st.labels[1]), sw ? "reset" : "off");
      break;
    }
    case K::SenseLight:
      emit("LDA", int_k(st.number), "light number");
      emit("BRM*", sys(abi::kSysSenseLight), "227SYS: SENSE LIGHT");
      break;
    case K::Do: {
      Loop lp;
      lp.end = st.do_end;
      loop_head(*st.do_var, *st.m1, *st.m2, st.m3.get(), lp);
      loops_.push_back(lp);
      break;
    }
    case K::Pause:
      emit("HLT", "", "PAUSE");
      emit("NOP", std::to_string(st.number), "PAUSE number, shown at the halt");
      break;
    case K::Stop:
    case K::End:
      emit("BRM*", sys(abi::kSysStop), st.kind == K::Stop ? "203SYS: STOP" : "203SYS: END");
      break;
    case K::Return: {
      const Symbol* self = s_.find(s_.ast->name);
      emit(self->type == Type::Real ? "LDP" : "LDA", name(self), "value of " + self->name);
      emit("BRR", entry_, "RETURN");
      break;
    }
    case K::Format: {
      std::string over = fresh();
      std::string text = st.format_text;
      for (char& c : text) {
        if (c == '(') c = '[';
        else if (c == ')') c = ']';
      }
      emit("BRU", over, "FORMAT", stmt_label(st.label));
      code_.push_back({"", "BCD", std::to_string(text.size()) + "," + text, {},
                       static_cast<int>((text.size() + 3) / 4)});
      define(over);
      break;
    }
    case K::Io: io(st); break;
    case K::Rewind:
    case K::Backspace:
    case K::EndFile: {
      load_int(*st.rhs);
      std::uint32_t sl = st.kind == K::Rewind ? abi::kSysRewind : st.kind == K::Backspace ? abi::kSysBackspace : abi::kSysEndFile;
      emit("BRM*", sys(sl), abi::sys_routine_name(sl));
      break;
    }
    case K::Call: {
      std::vector<Arg> args;
      int temps = 0;
      call_args(st.args, args, temps);
      pass(args);
      emit("BRM*", tv(s_.find(st.name)), "CALL " + st.name);
      free_temp(temps);
      break;
    }
    default: break;  // declarations, CONTINUE, FREQUENCY: no code
  }
  // DO ranges ending here, innermost first
  if (st.label) {
    while (!loops_.empty() && loops_.back().end == st.label) {
      emit("BRU", loops_.back().incr, "DO " + std::to_string(st.label));
      define(loops_.back().exit);
      loops_.pop_back();
    }
  }
}

CodeGen Gen::run() {
  const UnitAst& ast = *s_.ast;
  // a prefix no FORTRAN name of this unit starts with
  for (const char* cand : {"ZZ", "ZQ", "QZ", "XZ", "ZX", "QQ", "XX", "QX", "XQ", "ZY"}) {
    bool clash = false;
    for (const auto& [n, sym] : s_.symbols)
      if (n.rfind(cand, 0) == 0) clash = true;
    if (!clash) {
      p_ = cand;
      break;
    }
  }
  if (p_.empty()) p_ = "ZW";
  int vn = 0;
  for (const auto& [n, sym] : s_.symbols) {
    bool reserved = sym->kind != Symbol::Kind::External && (abi::find_pop(n) || sym->is_unit_name || n == ast.name);
    names_[sym.get()] = reserved ? p_ + "V" + std::to_string(++vn) : n;
  }
  bool main = ast.kind == UnitAst::Kind::Main;
  entry_ = main ? p_ + "GO" : ast.name;

  if (!main) {
    emit("DATA", "0", "entry: return link", entry_);
    emit("BRM*", sys(abi::kSysPrologue), "201SYS: start argument fetch");
    for (const Symbol* d : s_.dummies)
      emit(d->type == Type::Real ? "FSD" : "XSD", name(d), "dummy " + d->name);
    emit("BRM*", sys(abi::kSysArgCheck), "202SYS: argument count");
  } else {
    define(entry_);
  }
  for (const Stmt& st : ast.stmts) statement(st);
  cur_ = nullptr;

  CodeGen out;
  out.temp_words = temp_words();
  out.layout = layout(s_, out.temp_words);
  const Layout& l = out.layout;

  // assemble the unit text
  std::vector<Line> u;
  auto add = [&](std::string label, std::string op, std::string operand, std::string comment, int words) {
    u.push_back({std::move(label), std::move(op), std::move(operand), std::move(comment), words});
  };
  std::string title = main ? std::string(abi::kMainName) : ast.name;
  add("", "IDENT", main ? "MAIN" : ast.name, main ? "the main program, $$$$$$$$" : "", 0);
  for (const auto& p : pops_used_) add(p, "POPD", oct(abi::find_pop(p)->code), std::string(abi::find_pop(p)->meaning), 0);
  for (const Symbol* x : s_.externals) add("", "REF", x->name, x->called ? "subroutine" : "function", 0);
  if (!main) add("", "DEF", ast.name, "", 0);
  if (s_.common_low <= abi::kCommonTop)
    add("", "COMMON", oct(abi::kCommonTop + 1 - s_.common_low), "words of COMMON used", 0);
  for (const Symbol* c : s_.common_listing) add(name(c), "CEQU", oct(c->common_addr), "COMMON", 0);
  // header, §5.1
  add(p_ + "ORG", "DATA", oct((main ? abi::kUnitMain : abi::kUnitSubprogram) << 18) + "+" + p_ + "END",
      main ? "main program; origin of the next unit" : "subprogram; origin of the next unit", 1);
  std::string nm = title;
  nm.resize(8, ' ');
  add("", "BCD", "8," + nm, "name", 2);
  add("", "DATA", base(), "BASE", 1);
  add("", "DATA", base() + "+" + std::to_string(l.tv), "temporaries", 1);
  add("", "DATA", base() + "+" + std::to_string(l.arrays), "arrays", 1);
  add("", "DATA", base() + "+" + std::to_string(l.ints), "integer scalars", 1);
  add("", "DATA", base() + "+" + std::to_string(l.reals), "real scalars", 1);
  for (Line& c : code_) u.push_back(std::move(c));
  for (Line& c : pool_) u.push_back(std::move(c));
  // data area
  for (std::size_t i = 0; i < s_.externals.size(); ++i)
    add(i ? "" : base(), "DATA", s_.externals[i]->name, "transfer vector: " + s_.externals[i]->name, 1);
  if (s_.externals.empty()) add(base(), "EQU", "*", "", 0);
  add(p_ + "T", "EQU", base() + "+" + std::to_string(l.tv), "temporaries: reals", 0);
  add(p_ + "TI", "EQU", base() + "+" + std::to_string(l.tv + real_pool_.max), "temporaries: integers", 0);
  for (const auto& [sym, a] : l.addr) add(name(sym), "EQU", base() + "+" + std::to_string(a), sym->name, 0);
  for (const StmtFunc& f : s_.stmt_funcs)
    for (std::size_t i = 0; i < f.dummies.size(); ++i) {
      int k = f.first_slot + static_cast<int>(i);
      add(p_ + "D" + std::to_string(k), "EQU", base() + "+" + std::to_string(l.slots + 2 * k),
          "slot of " + f.dummies[i] + " in " + f.sym->name, 0);
    }
  if (l.size - l.tv > 0) add("", "BSS", std::to_string(l.size - l.tv), "temporaries, slots, variables", l.size - l.tv);
  add(p_ + "END", "EQU", "*", "", 0);
  add("", "END", main ? entry_ : "", "", 0);

  int words = 0, code_words = 0;
  bool in_data = false;
  const std::string lab = p_ + "L";
  for (const Line& x : u) {
    if (x.label == base()) in_data = true;
    if (x.label.rfind(lab, 0) == 0 && x.label.size() > lab.size() &&
        x.label.find_first_not_of("0123456789", lab.size()) == std::string::npos)
      out.labels[std::stoi(x.label.substr(lab.size()))] = words;
    words += x.words;
    if (!in_data) code_words += x.words;
  }
  out.words = words;
  out.code_words = code_words;
  for (const Line& x : u) {
    std::string line = x.label;
    line.resize(std::max<std::size_t>(9, line.size() + 1), ' ');
    line += x.op;
    if (!x.operand.empty()) {
      line.resize(std::max<std::size_t>(16, line.size() + 1), ' ');
      line += x.operand;
    }
    // a line without an operand carries no comment: the assembler would read it as one
    if (!x.comment.empty() && !x.operand.empty()) {
      line.resize(std::max<std::size_t>(34, line.size() + 1), ' ');
      line += x.comment;
    }
    out.assembly += line + "\n";
  }
  return out;
}

}  // namespace

CodeGen generate(const Sema& sema, Diagnostics& diags) {
  Gen g(sema, diags);
  return g.run();
}

}  // namespace sds::fortran
