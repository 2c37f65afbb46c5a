// codegen.cpp — phase 5 of the FORTRAN compiler: analysed unit to code (codegen.h).
//
//   "      Y(I)=Y(I)+H*T" -> LDP H / FLM T / LDX I / FLA Y-2,2 / LDX I / STD Y-2,2
//
// Known inaccuracies: those the differential tests against the original compiler still
// report (tests/fortran/digitek_diff_test.cpp).
#include "fortran/codegen.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "emulator/arith.h"
#include "emulator/isa.h"
#include "emulator/text.h"
#include "fortran/float39.h"
#include "fortran/runtime_abi.h"
#include "loader/charset.h"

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

bool digitek_real(std::string_view text, std::uint32_t& low, std::uint32_t& high) {
  const std::optional<Real39> r = compiler_real(text);
  if (!r) return false;
  low = r->lo();
  high = r->hi();
  return true;
}

namespace {

using K = Stmt::Kind;
using RK = Expr::RefKind;
using loader::DigitekArea;

std::string oct(std::uint32_t v) { return "0" + text::octal_digits(v); }  // as C's "0%o": 0 is 00

ExprPtr clone(const Expr& e) {
  auto c = std::make_unique<Expr>();
  c->kind = e.kind;
  c->pos = e.pos;
  c->ival = e.ival;
  c->rval = e.rval;
  c->text = e.text;
  c->name = e.name;
  c->has_args = e.has_args;
  c->paren = e.paren;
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

// What an instruction's address field names; read off twice, for the deck's symbolic
// address and for the assembly operand.
struct Target {
  enum class Kind : std::uint8_t { None, Abs, Scalar, Elem, IntConst, RealConst, Label, Temp, Slot, Transfer };
  Kind kind = Kind::None;
  const Symbol* sym = nullptr;  // Scalar (not a dummy), Elem (the element base of a local or COMMON array)
  int n = 0;                    // Abs: the value; a constant's place; a label key; a word offset; a TV entry
  std::string text;             // Abs: as the assembly writes it
};
Target abs_target(std::uint32_t v, std::string text) { return {Target::Kind::Abs, nullptr, static_cast<int>(v), std::move(text)}; }
Target label_target(int key) { return {Target::Kind::Label, nullptr, key, {}}; }

// One line of generated code.
struct Line {
  enum class Kind : std::uint8_t { Insn, Words, Define, StmtLabel };
  Kind kind = Kind::Insn;
  std::string op;            // Insn: ISA mnemonic, POP name, or DATA (a word holding the target)
  bool ind = false, idx = false;
  Target t;
  std::vector<Word> words;   // Words: literal words (FORMAT text)
  std::string text;          // Words: the characters they hold
  std::string comment;
  int label = 0;             // Define, StmtLabel: the label key
};

// An addressable memory operand: `setup` runs just before the instruction (LDX ...);
// `clobbers` says whether the setup uses A (then the operand cannot be used while a value
// is being accumulated).
struct Operand {
  Target t;
  bool ind = false, idx = false;
  std::vector<Line> setup;
  bool clobbers = false;
  Type type = Type::Real;
  std::string note;
};

Line insn(std::string op, Target t = {}, bool ind = false, bool idx = false, std::string comment = {}) {
  Line l;
  l.op = std::move(op);
  l.t = std::move(t);
  l.ind = ind;
  l.idx = idx;
  l.comment = std::move(comment);
  return l;
}

// The SDS code of a FORMAT character as the original stores it: ( ) as [ ] (fortran2.md
// §1 item 8), blank as the typewriter space 012.
Word format_char(char c) {
  if (c == '(') return 035;
  if (c == ')') return 055;
  if (c == ' ') return 012;
  return loader::to_sds(c).value_or(012);
}

class Gen {
 public:
  Gen(const Sema& s, Diagnostics& d) : s_(s), d_(d) {}
  CodeGen run();

 private:
  const Sema& s_;
  Diagnostics& d_;
  const Stmt* cur_ = nullptr;
  const StmtFunc* cur_sf_ = nullptr;
  std::vector<Line> code_;
  std::string p_;  // prefix of generated names, chosen to avoid every FORTRAN name
  std::map<const Symbol*, std::string> names_;
  bool main_ = true;

  void err(SourcePos p, const std::string& m) { d_.error(p, m, cur_ ? cur_->card : std::string{}); }

  // ---- labels: statement numbers (key n > 0) and internal ones (key < 0), each with the
  // deck's code given at its first reference or definition.
  int internals_ = 0;
  std::map<int, int> label_code_;
  int new_label() { return -(++internals_); }
  void touch(int key) { label_code_.try_emplace(key, static_cast<int>(label_code_.size())); }
  std::string label_name(int key) const {
    if (key == entry_ && !main_) return entry_name_;  // a subprogram's entry is its DEF
    return p_ + (key > 0 ? "L" : "G") + std::to_string(key > 0 ? key : -key);
  }

  // ---- the constant pool: integers, then reals, each in the order first met.
  std::vector<std::int32_t> ints_;
  std::vector<std::pair<Word, Word>> reals_;  // (low, high)
  std::vector<long double> real_values_;
  std::map<std::int32_t, int> int_at_;
  std::map<std::pair<Word, Word>, int> real_at_;
  std::map<std::pair<int, int>, std::string> const_name_;  // (0 int / 1 real, place) -> ZZKn
  int int_k(std::int32_t v) {
    auto [it, fresh] = int_at_.try_emplace(v, static_cast<int>(ints_.size()));
    if (fresh) {
      ints_.push_back(v);
      const_name_[{0, it->second}] = p_ + "K" + std::to_string(const_name_.size() + 1);
    }
    return it->second;
  }
  int real_k(const Expr& c) {
    std::uint32_t lo = 0, hi = 0;
    const std::string text = c.kind == Expr::Kind::Int ? std::to_string(c.ival) : c.text;
    if (!digitek_real(text, lo, hi)) err(c.pos, "real constant out of range (about 4.3E-78 to 5.8E76)");
    auto [it, fresh] = real_at_.try_emplace({lo, hi}, static_cast<int>(reals_.size()));
    if (fresh) {
      reals_.push_back({lo, hi});
      real_values_.push_back(c.kind == Expr::Kind::Int ? static_cast<long double>(c.ival) : c.rval);
      const_name_[{1, it->second}] = p_ + "K" + std::to_string(const_name_.size() + 1);
    }
    return it->second;
  }
  Target int_t(std::int32_t v) { return {Target::Kind::IntConst, nullptr, int_k(v), {}}; }
  Target real_t(const Expr& c) { return {Target::Kind::RealConst, nullptr, real_k(c), {}}; }
  void prepool(const Stmt& st);

  // ---- scalar codes (order of first appearance in the code), arrays (DIMENSION order),
  // dummy slots (word offsets).
  std::map<const Symbol*, int> scalar_code_;
  std::vector<const Symbol*> int_order_, real_order_;
  std::vector<const Symbol*> arrays_;
  std::map<const Symbol*, int> array_at_;
  std::map<const Symbol*, int> slot_;                       // unit dummies
  std::map<std::pair<const StmtFunc*, int>, int> sf_slot_;  // statement-function dummies
  int slot_words_ = 0;
  void note_scalar(const Symbol* s) {
    if (!s || s->kind != Symbol::Kind::Variable || s->array() || scalar_code_.count(s)) return;
    auto& order = s->type == Type::Int ? int_order_ : real_order_;
    scalar_code_[s] = static_cast<int>(order.size());
    order.push_back(s);
  }
  void scan_codes();
  void leftover_codes();
  void plan_slots();
  int dummy_slot(const Symbol* s) const { return slot_.at(s); }

  // ---- temporaries: 2-word cells, integers and reals alike, a new one for each value a
  // statement parks (the original does not reuse them within a statement)
  int temps_now_ = 0;
  int temp_max_ = 0;
  int temp_base_ = 0;  // cells the statement functions keep (their bodies' temporaries)
  int alloc_temp() {
    temp_max_ = std::max(temp_max_, temps_now_ + 1);
    return 2 * temps_now_++;
  }
  void reset_temps() { temps_now_ = temp_base_; }
  static Target temp_t(int off) { return {Target::Kind::Temp, nullptr, off, {}}; }

  // ---- emission
  void emit(Line l) {
    if (l.t.kind == Target::Kind::Label) touch(l.t.n);
    code_.push_back(std::move(l));
  }
  void emit(std::string op, Target t = {}, bool ind = false, bool idx = false, std::string comment = {}) {
    emit(insn(std::move(op), std::move(t), ind, idx, std::move(comment)));
  }
  void emit_op(const std::string& op, const Operand& o) {
    emit_lines(o.setup);
    emit(op, o.t, o.ind, o.idx, o.note);
  }
  void emit_lines(const std::vector<Line>& ls) {
    for (const Line& l : ls) emit(l);
  }
  void define(int key) {
    touch(key);
    Line l;
    l.kind = Line::Kind::Define;
    l.label = key;
    code_.push_back(std::move(l));
  }
  void sys(std::uint32_t slot) { emit("BRM", abs_target(slot, oct(slot)), true, false, abi::sys_routine_name(slot)); }

  // ---- operands
  bool subscript_simple(const Expr& sub) const {
    return sub.kind == Expr::Kind::Int ||
           (sub.kind == Expr::Kind::Ref && (sub.ref == RK::Scalar || sub.ref == RK::SfDummy) && sub.type == Type::Int);
  }
  int displacement(const Symbol* s) const {  // 1 + d1 + d1*d2 ...: the linear subscript of the first element
    int k = 1, mul = 1;
    for (std::size_t i = 1; i < s->dims.size(); ++i) {
      mul *= s->dims[i - 1];
      k += mul;
    }
    return k;
  }
  Target scalar_t(const Symbol* s, bool& ind) const {
    if (s->dummy) {
      ind = true;
      return {Target::Kind::Slot, s, dummy_slot(s), {}};
    }
    ind = false;
    return {Target::Kind::Scalar, s, 0, {}};
  }
  // The element base of an array: X holds the linear subscript (doubled by real POPs).
  void element_base(Operand& o, const Symbol* s) {
    if (s->dummy) {
      // the slot's second word: the actual's address with the index tag (§5.3)
      o.t = {Target::Kind::Slot, s, dummy_slot(s) + 1, {}};
      o.ind = true;
      o.idx = false;
    } else {
      o.t = {Target::Kind::Elem, s, 0, {}};
      o.idx = true;
    }
  }
  void index_to_x(const Expr& e, std::vector<Line>& out, int* kept_temp);
  void index_into(const Expr& e, std::vector<Line>& out, int t);
  std::optional<Operand> operand(const Expr& e, Type ctx, bool allow_clobber);
  std::optional<Operand> element(const Expr& e, bool allow_clobber);
  std::map<const Expr*, int> subscript_temp_;  // elements whose subscript a temporary holds
  void precompute_subscripts(const std::vector<const Expr*>& roots);
  Operand first_element(const Symbol* s);
  // Whether e is an operand from memory (no A needed) — without pooling anything: the
  // original pools a converted constant when it emits the instruction that uses it.
  bool direct(const Expr& e, Type) const {
    switch (e.kind) {
      case Expr::Kind::Int:
      case Expr::Kind::Real: return true;
      case Expr::Kind::Ref:
        if (e.ref == RK::Scalar || e.ref == RK::SfDummy) return true;
        if (e.ref == RK::Element)
          return (e.args.size() == 1 && subscript_simple(*e.args[0])) || subscript_temp_.count(&e);
        return false;
      default: return false;
    }
  }

  // ---- expressions: load_value leaves the value or its negation in A (A:B) and says
  // which; load negates when needed
  void load(const Expr& e, Type want);
  bool load_value(const Expr& e, Type want);
  void load_int(const Expr& e) { load(e, Type::Int); }
  void apply(char op, const Operand& o, Type mode);
  struct Term {
    const Expr* e;
    bool neg;
  };
  void flatten_sum(const Expr& e, bool neg, Type mode, std::vector<Term>& out, bool top = true);
  void flatten_product(const Expr& e, std::vector<Term>& out, bool& sign, bool top = true);
  void flatten_product_factor(const Expr& e, std::vector<Term>& out, bool& sign);
  bool chain(const std::vector<Term>& terms, bool sum, Type mode);
  bool fold(const std::vector<Term>& terms, const std::vector<bool>& simple, std::size_t i, bool sum, Type mode);
  void power(const Expr& e, Type mode);
  struct Arg {
    Operand o;
    Type type;
  };
  void call_args(const std::vector<ExprPtr>& args, std::vector<Arg>& out);
  void pass(const std::vector<Arg>& args);
  void call(const Expr& e);
  void store(const Expr& target, Type value_type, int kept_temp);

  // ---- statements
  void statement(const Stmt& st);
  void io(const Stmt& st);
  void io_items(const std::vector<IoItem>& items);
  struct Loop {
    int end = 0, incr = 0, exit = 0;
  };
  std::vector<Loop> loops_;
  std::vector<int> sf_link_;  // label key of each statement function's link word
  int entry_ = 0;             // label key of a subprogram's entry (its return link)
  std::string entry_name_;
  void loop_head(const Expr& var, const Expr& m1, const Expr& m2, const Expr* m3, Loop& lp);
  void stmt_func(const StmtFunc& f);
  void format(const Stmt& st);

  // ---- output
  std::string operand_text(const Line& l) const;
  Word item(const Line& l) const;
  Word digitek_address(const Target& t) const;
};

// ------------------------------------------------------------------ codes, slots, pool

// Source order: the name, then its subscripts or arguments; operands left to right.
void walk(const Expr& e, const std::function<void(const Expr&)>& f) {
  f(e);
  for (const auto& a : e.args) walk(*a, f);
  if (e.lhs) walk(*e.lhs, f);
  if (e.rhs) walk(*e.rhs, f);
}
void walk_items(const std::vector<IoItem>& items, const std::function<void(const Expr&)>& f) {
  for (const IoItem& it : items) {
    if (it.is_do) {
      walk_items(it.items, f);
      for (const Expr* x : {it.var.get(), it.m1.get(), it.m2.get(), it.m3.get()})
        if (x) walk(*x, f);
    } else if (it.ref) {
      walk(*it.ref, f);
    }
  }
}
// Every expression of a statement in the order it is written.
void walk_stmt(const Stmt& st, const std::function<void(const Expr&)>& f) {
  switch (st.kind) {
    case K::Assign:
    case K::StmtFunc:
      if (st.kind == K::Assign) walk(*st.lhs, f);
      walk(*st.rhs, f);
      break;
    case K::Do:
      for (const Expr* x : {st.do_var.get(), st.m1.get(), st.m2.get(), st.m3.get()})
        if (x) walk(*x, f);
      break;
    case K::Io:
      if (st.rhs) walk(*st.rhs, f);
      walk_items(st.items, f);
      break;
    case K::Call:
      for (const auto& a : st.args) walk(*a, f);
      break;
    default:
      if (st.rhs) walk(*st.rhs, f);
      break;
  }
}

void Gen::scan_codes() {
  const Symbol* self = main_ ? nullptr : s_.find(s_.ast->name);
  if (self) note_scalar(self);  // the unit's name first; its dummies where the code names them
  for (const Stmt& st : s_.ast->stmts) {
    walk_stmt(st, [&](const Expr& e) {
      if (e.kind == Expr::Kind::Ref && e.sym && (e.ref == RK::Scalar || e.ref == RK::Unresolved)) note_scalar(e.sym);
    });
    if (st.kind == K::Dimension)
      for (const auto& a : st.arrays)
        if (const Symbol* s = s_.find(a.name); s && s->array() && !array_at_.count(s)) {
          array_at_[s] = static_cast<int>(arrays_.size());
          arrays_.push_back(s);
        }
  }
}

// Names that are in COMMON or EQUIVALENCE but not in the code get their codes after
// the others (the original's tables end with them): the EQUIVALENCE statements' names
// that it puts in COMMON, then the COMMON statements' names, then the EQUIVALENCE
// statements' local names, each in statement order. (ACCEL's EQUIVALENCE into C;
// generator seed 11 program 48: COMMON Y,MY,IK5ZO,ER751 with EQUIVALENCE (Y(2),H) gives
// H before ER751; seeds 15 and 19: a local EQUIVALENCE name after the COMMON ones.)
void Gen::leftover_codes() {
  auto equivalenced = [&](bool in_common) {
    for (const Stmt& st : s_.ast->stmts)
      if (st.kind == K::Equivalence)
        for (const auto& g : st.groups)
          for (const auto& e : g)
            if (const Symbol* s = s_.find(e->name); s && s->in_common == in_common) note_scalar(s);
  };
  equivalenced(true);
  for (const Stmt& st : s_.ast->stmts)
    if (st.kind == K::Common)
      for (const auto& [name, pos] : st.names) note_scalar(s_.find(name));
  equivalenced(false);
}

// The slot area after the transfer vector (observed; codegen.h). The original reads a
// parenthesised list of names with the routine that sets up dummies, and every name it
// takes gets a 2-word slot there: in SUBROUTINE, FUNCTION and statement-function headers
// (their dummies), in an EQUIVALENCE statement's first group, in a CALL's arguments and
// in IF (SENSE SWITCH n) / IF (SENSE LIGHT n) ("SENSESWITCHn" read as a name). The area
// is as large as these have made it when the first executable statement has been read
// (that statement's own names counted); later statements add nothing. The routine takes
// the names of plain-name items up to the first item that is not one (a constant, an
// operator first, or a name followed by something other than a comma, which it takes and
// stops). A name it has already taken ends the list too, untaken: CALL S(B,B,C) gets
// one slot, CALL S(B,C,C,D) two.
namespace {
const Expr* leading(const Expr& e) {
  if (e.paren) return nullptr;
  switch (e.kind) {
    case Expr::Kind::Ref: return &e;
    case Expr::Kind::Bin: return leading(*e.lhs);
    default: return nullptr;
  }
}
int listed_names(const std::vector<const Expr*>& items) {
  std::vector<std::string> names;
  for (const Expr* e : items) {
    const Expr* first = leading(*e);
    if (!first) break;
    if (std::find(names.begin(), names.end(), first->name) != names.end()) break;
    names.push_back(first->name);
    if (first != e || e->has_args) break;
  }
  return static_cast<int>(names.size());
}
}  // namespace

void Gen::plan_slots() {
  int at = 0;
  for (const Symbol* d : s_.dummies) {
    slot_[d] = at;
    at += 2;
  }
  for (const Stmt& st : s_.ast->stmts) {
    if (st.kind == K::Equivalence && !st.groups.empty()) {
      std::vector<const Expr*> g;
      for (const auto& e : st.groups[0]) g.push_back(e.get());
      at += 2 * listed_names(g);
    }
    if (st.kind == K::StmtFunc)
      for (const StmtFunc& f : s_.stmt_funcs)
        if (f.stmt == &st)
          for (std::size_t k = 0; k < f.dummies.size(); ++k) {
            sf_slot_[{&f, static_cast<int>(k)}] = at;
            at += 2;
          }
    if (!st.executable() || st.kind == K::End) continue;
    if (st.kind == K::Call) {
      std::vector<const Expr*> args;
      for (const auto& a : st.args) args.push_back(a.get());
      at += 2 * listed_names(args);
    }
    if (st.kind == K::IfSenseSwitch || st.kind == K::IfSenseLight) at += 2;
    break;  // the first executable statement fixes the area
  }
  slot_words_ = at;
}

// The original pools a statement's constants as it reads it, in written order.
void Gen::prepool(const Stmt& st) {
  switch (st.kind) {
    case K::Dimension:
      // the multipliers of a subscript's linear form (d1, d2)
      for (const auto& a : st.arrays)
        for (std::size_t i = 0; i + 1 < a.dims.size(); ++i) int_k(a.dims[i]);
      return;
    case K::IfSenseSwitch:
    case K::IfSenseLight:
    case K::SenseLight: int_k(st.number); return;
    case K::Pause:
    case K::Stop:
    case K::Equivalence:
    case K::Common:
    case K::Format:
      return;
    default: walk_stmt(st, [&](const Expr& x) {
      if (x.kind == Expr::Kind::Int) int_k(x.ival);
      else if (x.kind == Expr::Kind::Real) real_k(x);
      else if (x.kind == Expr::Kind::Ref && x.ref == RK::WholeArray) int_k(displacement(x.sym));  // its first element
    });
  }
}

// ------------------------------------------------------------------ operands

// The linear subscript i + d1*(j + d2*k), in Horner's order from the last subscript, into
// A at run time (even for constants, fortran2.md §5.2), then a temporary and X; a dummy
// array's X is then moved back by the first element's subscript (EAX).
void Gen::index_to_x(const Expr& e, std::vector<Line>& out, int* kept_temp) {
  const int t = alloc_temp();  // the subscript's cell is taken before its expression's
  index_into(e, out, t);
  if (kept_temp) *kept_temp = t;
  else out.push_back(insn("LDX", temp_t(t)));
}

// The linear subscript into temporary cell t.
void Gen::index_into(const Expr& e, std::vector<Line>& out, int t) {
  const Symbol* s = e.sym;
  const std::size_t n = e.args.size();
  ExprPtr lin = clone(*e.args[n - 1]);
  for (std::size_t i = n - 1; i-- > 0;) lin = bin('+', bin('*', std::move(lin), int_const(s->dims[i])), clone(*e.args[i]));
  std::vector<Line> saved;
  saved.swap(code_);
  load_int(*lin);
  emit("STA", temp_t(t), false, false, "subscript");
  saved.swap(code_);
  for (Line& l : saved) out.push_back(std::move(l));
}

std::optional<Operand> Gen::element(const Expr& e, bool allow_clobber) {
  Operand o;
  const Symbol* s = e.sym;
  o.type = s->type;
  o.note = e.name + "(...)";
  const bool simple = e.args.size() == 1 && subscript_simple(*e.args[0]);
  if (simple) {
    const Expr& sub = *e.args[0];
    if (sub.kind == Expr::Kind::Int) {
      o.setup.push_back(insn("LDX", int_t(sub.ival)));
    } else if (sub.ref == RK::SfDummy) {
      o.setup.push_back(insn("LDX", {Target::Kind::Slot, nullptr, sf_slot_.at({cur_sf_, sub.sf_index}), {}}, true));
    } else {
      bool ind = false;
      Target t = scalar_t(sub.sym, ind);
      o.setup.push_back(insn("LDX", t, ind));
    }
  } else if (auto it = subscript_temp_.find(&e); it != subscript_temp_.end()) {
    o.setup.push_back(insn("LDX", temp_t(it->second), false, false, "the subscript"));
  } else {
    if (!allow_clobber) return std::nullopt;
    index_to_x(e, o.setup, nullptr);
    o.clobbers = true;
  }
  if (s->dummy)
    o.setup.push_back(insn("EAX", abs_target(static_cast<Word>(-displacement(s)) & kAddrMask,
                                             std::to_string(-displacement(s))),
                           false, true, "X = subscript - first"));
  element_base(o, s);
  return o;
}

// The original computes the subscripts an expression needs A for before the expression,
// left to right, each into a temporary of its own; the elements are then operands like
// any other (LDX temporary; op A-k,2): X = B(1,2) + B(2,3) is both subscripts, then
// LDX T0; LDP B-6,2; LDX T2; FLA B-6,2.
void Gen::precompute_subscripts(const std::vector<const Expr*>& roots) {
  // the cells first, one per element in written order; then their subscripts, whose own
  // parked values come after all of those cells
  std::vector<const Expr*> elements;
  std::function<void(const Expr&)> find = [&](const Expr& e) {
    if (e.kind == Expr::Kind::Ref && e.ref == RK::Element && !(e.args.size() == 1 && subscript_simple(*e.args[0]))) {
      if (!subscript_temp_.count(&e) && std::find(elements.begin(), elements.end(), &e) == elements.end())
        elements.push_back(&e);
      return;
    }
    for (const auto& a : e.args) find(*a);
    if (e.lhs) find(*e.lhs);
    if (e.rhs) find(*e.rhs);
  };
  for (const Expr* r : roots) find(*r);
  std::vector<int> cells;
  for (std::size_t i = 0; i < elements.size(); ++i) cells.push_back(alloc_temp());
  for (std::size_t i = 0; i < elements.size(); ++i) {
    std::vector<Line> setup;
    index_into(*elements[i], setup, cells[i]);
    emit_lines(setup);
    subscript_temp_[elements[i]] = cells[i];
  }
}

// A whole array as an actual argument or list item: its first element, A(1,1,1).
Operand Gen::first_element(const Symbol* s) {
  Operand o;
  o.type = s->type;
  o.note = s->name;
  const int k = displacement(s);
  o.setup.push_back(insn("LDX", int_t(k), false, false, "first element"));
  if (s->dummy)
    o.setup.push_back(insn("EAX", abs_target(static_cast<Word>(-k) & kAddrMask, std::to_string(-k)), false, true));
  element_base(o, s);
  return o;
}

std::optional<Operand> Gen::operand(const Expr& e, Type ctx, bool allow_clobber) {
  Operand o;
  switch (e.kind) {
    case Expr::Kind::Int:
      if (ctx == Type::Real) {
        int_k(e.ival);
        o.t = real_t(e);
        o.type = Type::Real;
      } else {
        o.t = int_t(e.ival);
        o.type = Type::Int;
      }
      return o;
    case Expr::Kind::Real:
      o.t = real_t(e);
      o.type = Type::Real;
      return o;
    case Expr::Kind::Ref:
      switch (e.ref) {
        case RK::Scalar:
          o.t = scalar_t(e.sym, o.ind);
          o.type = e.sym->type;
          o.note = e.sym->name;
          return o;
        case RK::SfDummy:
          o.t = {Target::Kind::Slot, nullptr, sf_slot_.at({cur_sf_, e.sf_index}), {}};
          o.ind = true;
          o.type = e.type;
          return o;
        case RK::Element: return element(e, allow_clobber);
        default: return std::nullopt;
      }
    default: return std::nullopt;
  }
}

// ------------------------------------------------------------------ expressions

// A chain of + and - (or, for reals, of *) along the left spine of the tree — a
// parenthesised right operand is one term, a quotient x/y one term — is compiled as the
// original does (fortran2.md §3.4 "operand order may be rearranged"; observed on its
// decks) by folding it from the right: t1 op (t2 op (... tn)). A part made of simple
// operands only is loaded from its first and done left to right; a simple term before
// the rest is applied after it; a complex term before a complex rest waits for the rest
// in a temporary:
//   R = 0.0 - 0.5*B/A              LDP .5; FLM B; FLD A; FLS 0.0; FLN      (golden S1)
//   PN=U(4)+U(2)-U(1)+H*H*1.25*(W(4)+0.4*W(3)+W(2))
//        .4*W(3), +W(2), +W(4), *1.25, *H, *H, -U(1), +U(2), +U(4)        (golden S4)
//   Q(I)=B(J)*Q(I)+3.*T-D(J)*Z(I)  D*Z to T0; 3.*T, FLS T0 to T2; B*Q, FLA T2
// A negation is not done where it is written: the accumulator carries a sign, sums turn
// their operations, and one FLN (CNA) is done where the value is used (`load`).
// A parenthesised operation is one term; a parenthesised negated operand is the operand.
bool grouped(const Expr& e) {
  if (!e.paren) return false;
  const Expr* x = &e;
  while (x->kind == Expr::Kind::Neg) x = x->lhs.get();
  return x->kind == Expr::Kind::Bin;
}

// In a real expression every operation is real, an integer operand's too (the original
// floats each integer where it is used: Y+I/J is LTF I; FTD J; FLA Y), so the chains
// go through integer nodes; an integer expression stays integer.
void Gen::flatten_sum(const Expr& e, bool neg, Type mode, std::vector<Term>& out, bool top) {
  const bool chains = mode == Type::Real || e.type == Type::Int;
  if (!top && grouped(e)) {  // (A+B), (-A*B) are one term, (-A) a signed A
    out.push_back({&e, neg});
    return;
  }
  if (chains && e.kind == Expr::Kind::Bin && (e.op == '+' || e.op == '-')) {
    flatten_sum(*e.lhs, neg, mode, out, false);
    // a right operand (-X) is X with the sign turned
    bool rneg = e.op == '-' ? !neg : neg;
    const Expr* r = e.rhs.get();
    while (r->kind == Expr::Kind::Neg && (mode == Type::Real || r->type == Type::Int)) {
      rneg = !rneg;
      r = r->lhs.get();
    }
    out.push_back({r, rneg});
    return;
  }
  if (chains && e.kind == Expr::Kind::Neg) {
    flatten_sum(*e.lhs, !neg, mode, out, false);
    return;
  }
  out.push_back({&e, neg});
}

// Factors of a real product along its left spine; a negated factor turns `sign`.
void Gen::flatten_product(const Expr& e, std::vector<Term>& out, bool& sign, bool top) {
  if (!top && grouped(e)) {
    out.push_back({&e, false});
    return;
  }
  if (e.kind == Expr::Kind::Neg) {
    sign = !sign;
    flatten_product(*e.lhs, out, sign, false);
    return;
  }
  if (e.kind == Expr::Kind::Bin && e.op == '*') {
    flatten_product(*e.lhs, out, sign, false);
    flatten_product_factor(*e.rhs, out, sign);
    return;
  }
  out.push_back({&e, false});
}
void Gen::flatten_product_factor(const Expr& e, std::vector<Term>& out, bool& sign) {
  const Expr* x = &e;
  while (x->kind == Expr::Kind::Neg) {
    sign = !sign;
    x = x->lhs.get();
  }
  out.push_back({x, false});
}

bool Gen::chain(const std::vector<Term>& terms, bool sum, Type mode) {
  std::vector<bool> simple(terms.size());
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const Expr& x = *terms[i].e;
    // an integer subexpression in a real chain is computed and floated first
    simple[i] = direct(x, mode) && !(mode == Type::Real && x.type == Type::Int && x.kind != Expr::Kind::Int &&
                                     x.kind != Expr::Kind::Ref);
  }
  return fold(terms, simple, 0, sum, mode);
}

// terms[i..]: A = +-(their signed sum or product); returns whether A holds the negation.
bool Gen::fold(const std::vector<Term>& terms, const std::vector<bool>& simple, std::size_t i, bool sum, Type mode) {
  const std::size_t n = terms.size();
  auto all_simple = [&](std::size_t from) {
    for (std::size_t j = from; j < n; ++j)
      if (!simple[j]) return false;
    return true;
  };
  auto apply_term = [&](std::size_t j, bool neg) {
    auto o = *operand(*terms[j].e, mode, false);
    apply(sum ? (terms[j].neg == neg ? '+' : '-') : '*', o, mode);
  };
  auto value = [&](std::size_t j) {  // A = +-(term j's signed value)
    if (simple[j]) {
      auto o = *operand(*terms[j].e, mode, false);
      emit_op(mode == Type::Int ? "LDA" : o.type == Type::Int ? "LTF" : "LDP", o);
      return sum && terms[j].neg;
    }
    bool neg = load_value(*terms[j].e, mode);
    return sum ? neg != terms[j].neg : neg;
  };
  if (all_simple(i)) {
    bool neg = value(i);
    for (std::size_t j = i + 1; j < n; ++j) apply_term(j, neg);
    return neg;
  }
  if (simple[i]) {
    bool neg = fold(terms, simple, i + 1, sum, mode);
    apply_term(i, neg);
    return neg;
  }
  if (i + 1 == n || all_simple(i + 1)) {
    bool neg = value(i);
    for (std::size_t j = i + 1; j < n; ++j) apply_term(j, neg);
    return neg;
  }
  const bool rest_neg = fold(terms, simple, i + 1, sum, mode);
  const int t = alloc_temp();
  emit(mode == Type::Real ? "STD" : "STA", temp_t(t), false, false, "temporary");
  bool neg = value(i);
  Operand to;
  to.t = temp_t(t);
  to.type = mode;
  if (sum) {
    apply(rest_neg == neg ? '+' : '-', to, mode);
  } else {
    apply('*', to, mode);
    neg = neg != rest_neg;
  }
  return neg;
}

void Gen::apply(char op, const Operand& o, Type mode) {
  std::string m;
  if (mode == Type::Int) {
    m = op == '+' ? "ADD" : op == '-' ? "SUB" : op == '*' ? "XMP" : "XDV";
  } else if (o.type == Type::Int) {
    m = op == '+' ? "FTA" : op == '-' ? "FTS" : op == '*' ? "FTM" : "FTD";  // float memory integer first
  } else {
    m = op == '+' ? "FLA" : op == '-' ? "FLS" : op == '*' ? "FLM" : "FLD";
  }
  emit_op(m, o);
}

void Gen::load(const Expr& e, Type want) {
  if (load_value(e, want)) emit(want == Type::Real ? "FLN" : "CNA", {}, false, false, "negate");
}

bool Gen::load_value(const Expr& e, Type want) {
  if (want == Type::Int) {
    if (auto o = operand(e, Type::Int, true)) {
      emit_op("LDA", *o);
      return false;
    }
  } else if (auto o = operand(e, Type::Real, true)) {
    emit_op(o->type == Type::Int ? "LTF" : "LDP", *o);
    return false;
  }
  if (want == Type::Real && e.type == Type::Int && e.kind == Expr::Kind::Ref) {
    // an integer function's value in a real expression: float it (§3.4)
    load(e, Type::Int);
    int t = alloc_temp();
    emit("STA", temp_t(t), false, false, "temporary");
    emit("LTF", temp_t(t), false, false, "float it");
    return false;
  }
  switch (e.kind) {
    case Expr::Kind::Neg: return !load_value(*e.lhs, want);
    case Expr::Kind::Bin: {
      if (e.op == '+' || e.op == '-') {
        std::vector<Term> terms;
        flatten_sum(e, false, want, terms);
        return chain(terms, true, want);
      }
      if (e.op == '^') {
        power(e, want);
        return false;
      }
      if (e.op == '*') {
        std::vector<Term> terms;
        bool sign = false;
        flatten_product(e, terms, sign);
        return chain(terms, false, want) != sign;
      }
      {
        // x / y: a simple divisor after x; a complex one first, into a temporary
        const Expr* y = e.rhs.get();
        bool yneg = false;
        while (y->kind == Expr::Kind::Neg) {
          yneg = !yneg;
          y = y->lhs.get();
        }
        if (auto o = operand(*y, want, false); o && !(want == Type::Real && y->type == Type::Int && y->kind == Expr::Kind::Bin)) {
          bool neg = load_value(*e.lhs, want);
          apply('/', *o, want);
          return neg != yneg;
        }
        yneg = yneg != load_value(*y, want);
        const int t = alloc_temp();
        emit(want == Type::Real ? "STD" : "STA", temp_t(t), false, false, "temporary");
        bool neg = load_value(*e.lhs, want);
        Operand to;
        to.t = temp_t(t);
        to.type = want;
        apply('/', to, want);
        return neg != yneg;
      }
    }
    case Expr::Kind::Ref:
      if (e.ref == RK::FunctionCall || e.ref == RK::StmtFuncCall) {
        call(e);
        return false;
      }
      break;
    default: break;
  }
  err(e.pos, "cannot compute this expression");
  return false;
}

// x**y: always 230SYS through slot 0230 (fortran2.md §3.4): FFA x; FNA y; BRM* 0230.
// In a real expression an integer exponent (or base) is passed as a real.
void Gen::power(const Expr& e, Type mode) {
  // the exponent first, then the base (the original's order when both need computing)
  std::vector<Arg> args(2);
  const Expr* xs[] = {e.lhs.get(), e.rhs.get()};
  for (int k = 1; k >= 0; --k) {
    const Expr* x = xs[k];
    while (x->kind == Expr::Kind::Neg && x->lhs->kind == Expr::Kind::Neg) x = x->lhs->lhs.get();  // -(-y) is y
    Arg& a = args[static_cast<std::size_t>(k)];
    a.type = mode;
    std::optional<Operand> o;
    if ((x->type == mode || x->kind == Expr::Kind::Int) && direct(*x, mode)) o = operand(*x, mode, true);
    if (o && o->type == mode) {
      a.o = *o;
    } else {
      const Expr* bare = x;
      while (bare->kind == Expr::Kind::Neg) bare = bare->lhs.get();
      if (mode == Type::Real && x->type == Type::Int && !direct(*bare, mode)) {
        // an integer expression: computed as one, floated by 232SYS (the original's)
        load(*x, Type::Int);
        sys(abi::kSysFloatA);
      } else {
        load(*x, mode);
      }
      int t = alloc_temp();
      emit(mode == Type::Real ? "STD" : "STA", temp_t(t), false, false, "temporary");
      a.o.t = temp_t(t);
      a.o.type = mode;
    }
  }
  pass(args);
  sys(abi::kSysPower);
}

void Gen::call_args(const std::vector<ExprPtr>& args, std::vector<Arg>& out) {
  for (const auto& ap : args) {
    const Expr* x = ap.get();
    while (x->kind == Expr::Kind::Neg && x->lhs->kind == Expr::Kind::Neg) x = x->lhs->lhs.get();  // -(-y) is y
    const Expr& a = *x;
    Arg g;
    g.type = a.type;
    if (a.kind == Expr::Kind::Ref && a.ref == RK::WholeArray) {
      g.o = first_element(a.sym);
    } else if (auto o = operand(a, a.type, true)) {
      g.o = *o;
    } else {
      load(a, a.type);
      int t = alloc_temp();
      emit(a.type == Type::Real ? "STD" : "STA", temp_t(t), false, false, "argument value");
      g.o.t = temp_t(t);
    }
    out.push_back(std::move(g));
  }
}

void Gen::pass(const std::vector<Arg>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const Arg& a = args[i];
    emit_op(a.type == Type::Real ? (i ? "FNA" : "FFA") : (i ? "XNA" : "XFA"), a.o);
  }
}

void Gen::call(const Expr& e) {
  std::vector<Arg> args;
  call_args(e.args, args);
  pass(args);
  if (e.ref == RK::StmtFuncCall) {
    for (std::size_t i = 0; i < s_.stmt_funcs.size(); ++i)
      if (s_.stmt_funcs[i].sym == e.sym)
        emit("BRM", label_target(sf_link_[i]), false, false, "statement function " + e.name);
  } else {
    for (std::size_t i = 0; i < s_.externals.size(); ++i)
      if (s_.externals[i] == e.sym) emit("BRM", {Target::Kind::Transfer, nullptr, static_cast<int>(i), {}}, true, false, e.name);
  }
}

// Stores A (integer) or A:B (real) of type `value_type` into `target`.
void Gen::store(const Expr& target, Type value_type, int kept_temp) {
  Operand o;
  if (kept_temp >= 0) {
    o.type = target.sym->type;
    o.setup.push_back(insn("LDX", temp_t(kept_temp), false, false, "the subscript"));
    if (target.sym->dummy) {
      const int k = displacement(target.sym);
      o.setup.push_back(insn("EAX", abs_target(static_cast<Word>(-k) & kAddrMask, std::to_string(-k)), false, true));
    }
    element_base(o, target.sym);
  } else {
    o = *operand(target, target.type, false);
  }
  std::string m;
  if (target.type == Type::Int) m = value_type == Type::Int ? "STA" : "XST";
  else m = value_type == Type::Real ? "STD" : "FST";
  o.note = target.name;
  emit_op(m, o);
}

// ------------------------------------------------------------------ statements

void Gen::loop_head(const Expr& var, const Expr& m1, const Expr& m2, const Expr* m3, Loop& lp) {
  // DO, FORTRAN II one-trip (§5.4): I = m1; BRU body; incr: ...; body ...; BRU incr; exit
  auto v = *operand(var, Type::Int, false);
  load_int(m1);
  emit("STA", v.t, v.ind, false, var.name);
  const int body = new_label();
  lp.incr = new_label();
  lp.exit = new_label();
  emit("BRU", label_target(body));
  auto lim = *operand(m2, Type::Int, false);
  const bool unit_step = !m3;  // a written step, 1 too, goes through DOX (the original)
  if (unit_step) {
    define(lp.incr);
    emit("MIN", v.t, v.ind, false, var.name + " + 1");
    emit_op("LDA", lim);
    emit("ADD", abs_target(abi::kConstOne, oct(abi::kConstOne)), false, false, "+1 (run-time constant 1)");
    emit("SKG", v.t, v.ind, false, "limit+1 > " + var.name + ": go on");
    emit("BRU", label_target(lp.exit));
  } else {
    auto step = *operand(*m3, Type::Int, false);
    define(lp.incr);
    emit_op("LDA", step);
    emit_op("DOX", lim);
    emit("DATA", v.t, false, false, "address of " + var.name);
    emit("BRU", label_target(lp.exit));
  }
  define(body);
}

void Gen::io_items(const std::vector<IoItem>& items) {
  for (const IoItem& it : items) {
    if (it.is_do) {
      Loop lp;
      loop_head(*it.var, *it.m1, *it.m2, it.m3.get(), lp);
      io_items(it.items);
      emit("BRU", label_target(lp.incr));
      define(lp.exit);
      continue;
    }
    const Expr& e = *it.ref;
    if (e.ref == RK::WholeArray) {
      // whole array: first element, element count, 233SYS (§5.4 TYPE pattern); the count
      // is the address of the XNA, as the original has it
      Operand o = first_element(e.sym);
      int n = 1;
      for (int d : e.sym->dims) n *= d;
      emit_op(e.type == Type::Real ? "FFA" : "XFA", o);
      emit("XNA", abs_target(static_cast<Word>(n), std::to_string(n)), false, false, "element count");
      sys(abi::kSysArrayItem);
      continue;
    }
    auto o = operand(e, e.type, true);
    if (!o) {
      err(e.pos, "not a variable");
      continue;
    }
    emit_op(e.type == Type::Real ? "FIO" : "XIO", *o);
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
  if (st.rhs) load_int(*st.rhs);
  sys(slot.at(st.io));
  if (st.format_label) emit("DATA", label_target(st.format_label), false, false, "FORMAT " + std::to_string(st.format_label));
  io_items(st.items);
  sys(abi::kSysEndOfList);
}

void Gen::stmt_func(const StmtFunc& f) {
  // BRU over; link: 0; BRM* 0201; FSD slot..; BRM* 0202; body; BRR link (§5.4)
  const int over = new_label();
  std::size_t index = 0;
  while (&s_.stmt_funcs[index] != &f) ++index;
  const int link = sf_link_[index];
  emit("BRU", label_target(over), false, false, "around statement function " + f.sym->name);
  define(link);
  emit("DATA", abs_target(0, "0"), false, false, "return link");
  sys(abi::kSysPrologue);
  cur_sf_ = &f;
  for (std::size_t i = 0; i < f.dummies.size(); ++i)
    emit(f.dummy_types[i] == Type::Real ? "FSD" : "XSD",
         {Target::Kind::Slot, nullptr, sf_slot_.at({&f, static_cast<int>(i)}), {}}, false, false, f.dummies[i]);
  sys(abi::kSysArgCheck);
  precompute_subscripts({f.stmt->rhs.get()});
  // the body in its own mode; a value of the other type is converted by 231SYS / 232SYS
  // (an operand alone, or negated, is loaded in the function's mode: LTF I, LTX X)
  const Expr* bare = f.stmt->rhs.get();
  while (bare->kind == Expr::Kind::Neg) bare = bare->lhs.get();
  const Type body = direct(*bare, f.sym->type) ? f.sym->type : f.stmt->rhs->type;
  load(*f.stmt->rhs, body);
  if (body != f.sym->type) sys(f.sym->type == Type::Int ? abi::kSysFixA : abi::kSysFloatA);
  cur_sf_ = nullptr;
  temp_base_ = temps_now_;  // a statement function's temporaries stay its own
  emit("BRR", label_target(link), false, false, "return");
  define(over);
}

void Gen::format(const Stmt& st) {
  // BRU over; the text, 4 characters a word; over. The original's text area is one
  // character longer than the text, and 7 more for every card continued, rounded up to
  // words; blanks fill the rest (observed: 10 characters take 3 words, 16 take 5, 73 on
  // two cards 21, 68 on two cards 19). The text it counts ends at the ')' that closes the
  // first '(', on the card that holds it (parser.cpp format_close).
  const std::string& text = st.format_text;
  const std::size_t length = st.format_span + 1 + 7 * static_cast<std::size_t>(st.format_cards - 1);
  const std::size_t words = (length + 3) / 4;
  Line l;
  l.kind = Line::Kind::Words;
  l.text = text;
  for (std::size_t w = 0; w < words; ++w) {
    Word v = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const std::size_t i = 4 * w + k;
      v = (v << 6) | (i < text.size() ? format_char(text[i]) : 012);
    }
    l.words.push_back(v);
  }
  const int over = new_label();
  emit("BRU", label_target(over), false, false, "FORMAT");
  code_.push_back(std::move(l));
  define(over);
}

void Gen::statement(const Stmt& st) {
  cur_ = &st;
  reset_temps();
  subscript_temp_.clear();
  prepool(st);
  if (st.label) {
    define(st.label);
    Line l;
    l.kind = Line::Kind::StmtLabel;
    l.label = st.label;
    code_.push_back(std::move(l));
  }
  if (st.kind == K::Do) touch(st.do_end);  // the loop's end is named before its code
  switch (st.kind) {
    case K::Assign: {
      // the subscripts that need A first, the target's included (§5.4)
      precompute_subscripts({st.lhs.get(), st.rhs.get()});
      Type vt = st.rhs->type;
      load(*st.rhs, vt);
      store(*st.lhs, vt, -1);
      break;
    }
    case K::StmtFunc:
      for (const StmtFunc& f : s_.stmt_funcs)
        if (f.stmt == &st) stmt_func(f);
      break;
    case K::Goto: emit("BRU", label_target(st.labels[0])); break;
    case K::ComputedGoto: {
      auto o = *operand(*st.rhs, Type::Int, false);
      emit_op("LDA", o);
      sys(abi::kSysComputedGoTo);
      emit("DATA", abs_target(static_cast<Word>(st.labels.size()), std::to_string(st.labels.size())), false, false,
           "number of branches");
      for (int l : st.labels) emit("BRU", label_target(l));
      break;
    }
    case K::AssignedGoto: {
      for (int l : st.labels) touch(l);  // its list names the labels, though no code needs them
      auto o = *operand(*st.rhs, st.rhs->type, false);
      emit_op(st.rhs->type == Type::Int ? "AGX" : "AGF", o);
      break;
    }
    case K::AssignLabel: {
      auto o = *operand(*st.rhs, st.rhs->type, false);
      emit_op(st.rhs->type == Type::Int ? "ALX" : "ALF", o);
      emit("BRU", label_target(st.labels[0]), false, false, "the label assigned");
      break;
    }
    case K::ArithIf: {
      precompute_subscripts({st.rhs.get()});
      load(*st.rhs, st.rhs->type);
      // the sign and zero-ness of A decide for integers and (normalised) reals alike;
      // always five words, whatever labels coincide
      emit("SKA", abs_target(abi::kConstSignBit, oct(abi::kConstSignBit)), false, false, "A >= 0 ?");
      emit("BRU", label_target(st.labels[0]), false, false, "negative");
      emit("SKG", abs_target(abi::kConstZero, oct(abi::kConstZero)), false, false, "A > 0 ?");
      emit("BRU", label_target(st.labels[1]), false, false, "zero");
      emit("BRU", label_target(st.labels[2]), false, false, "positive");
      break;
    }
    case K::IfSenseSwitch:
    case K::IfSenseLight: {
      bool sw = st.kind == K::IfSenseSwitch;
      emit("LDA", int_t(st.number), false, false, sw ? "switch number" : "light number");
      sys(sw ? abi::kSysIfSenseSwitch : abi::kSysIfSenseLight);
      emit("BRU", label_target(st.labels[0]), false, false, sw ? "set" : "on");
      emit("BRU", label_target(st.labels[1]), false, false, sw ? "reset" : "off");
      break;
    }
    case K::SenseLight:
      emit("LDA", int_t(st.number), false, false, "light number");
      sys(abi::kSysSenseLight);
      break;
    case K::Do: {
      Loop lp;
      lp.end = st.do_end;
      loop_head(*st.do_var, *st.m1, *st.m2, st.m3.get(), lp);
      loops_.push_back(lp);
      break;
    }
    case K::Pause:
      emit("HLT", {}, false, false, "PAUSE");
      emit("NOP", abs_target(static_cast<Word>(st.number), std::to_string(st.number)), false, false,
           "PAUSE number, shown at the halt");
      break;
    case K::Stop:
    case K::End: sys(abi::kSysStop); break;
    case K::Return: {
      const Symbol* self = s_.find(s_.ast->name);
      bool ind = false;
      Target t = scalar_t(self, ind);
      emit(self->type == Type::Real ? "LDP" : "LDA", t, ind, false, "value of " + self->name);
      emit("BRR", label_target(entry_), false, false, "RETURN");
      break;
    }
    case K::Format: format(st); break;
    case K::Io: io(st); break;
    case K::Rewind:
    case K::Backspace:
    case K::EndFile:
      load_int(*st.rhs);
      sys(st.kind == K::Rewind ? abi::kSysRewind : st.kind == K::Backspace ? abi::kSysBackspace : abi::kSysEndFile);
      break;
    case K::Call: {
      {
        std::vector<const Expr*> roots;
        for (const auto& a : st.args) roots.push_back(a.get());
        precompute_subscripts(roots);
      }
      std::vector<Arg> args;
      call_args(st.args, args);
      pass(args);
      const Symbol* f = s_.find(st.name);
      for (std::size_t i = 0; i < s_.externals.size(); ++i)
        if (s_.externals[i] == f)
          emit("BRM", {Target::Kind::Transfer, nullptr, static_cast<int>(i), {}}, true, false, "CALL " + st.name);
      break;
    }
    default: break;  // declarations, CONTINUE, FREQUENCY: no code
  }
  // DO ranges ending here, innermost first
  if (st.label) {
    while (!loops_.empty() && loops_.back().end == st.label) {
      emit("BRU", label_target(loops_.back().incr), false, false, "DO " + std::to_string(st.label));
      define(loops_.back().exit);
      loops_.pop_back();
    }
  }
}

// ------------------------------------------------------------------ output

// The deck's symbolic address of a target (loader/digitek_deck.h).
Word Gen::digitek_address(const Target& t) const {
  using loader::digitek_address;
  switch (t.kind) {
    case Target::Kind::Scalar:
      return digitek_address(t.sym->type == Type::Int ? DigitekArea::Int : DigitekArea::Real,
                             static_cast<Word>(2 * scalar_code_.at(t.sym)));
    case Target::Kind::Elem: return digitek_address(DigitekArea::Array, static_cast<Word>(5 * array_at_.at(t.sym)));
    case Target::Kind::IntConst: return digitek_address(DigitekArea::IntConst, static_cast<Word>(t.n));
    case Target::Kind::RealConst: return digitek_address(DigitekArea::RealConst, static_cast<Word>(2 * t.n));
    case Target::Kind::Label: return digitek_address(DigitekArea::Label, static_cast<Word>(label_code_.at(t.n)));
    case Target::Kind::Temp: return digitek_address(DigitekArea::Temp, static_cast<Word>(t.n));
    case Target::Kind::Slot: return digitek_address(DigitekArea::Slot, static_cast<Word>(t.n));
    case Target::Kind::Transfer: return digitek_address(DigitekArea::Transfer, static_cast<Word>(2 * t.n));
    default: return 0;
  }
}

// The machine word or the deck's item of an instruction line.
Word Gen::item(const Line& l) const {
  Word w = 0;
  bool pop = false;
  if (l.op == "DATA") {
    w = 0;
  } else if (const abi::Pop* p = abi::find_pop(l.op)) {
    w = p->code << 15;
    pop = true;
  } else {
    for (const Instruction& in : isa::kTable)
      if (in.mnemonic == l.op) {
        w = in.word;
        break;
      }
  }
  const bool symbolic = l.t.kind != Target::Kind::None && l.t.kind != Target::Kind::Abs;
  if (symbolic && !pop) {
    // the integer partners of LDP, STD, FLA, FLS are punched as POPs 0124, 0106, 0130, 0134
    static const std::pair<const char*, Word> pseudo[] = {{"LDA", 0124}, {"STA", 0106}, {"ADD", 0130}, {"SUB", 0134}};
    for (const auto& [m, code] : pseudo)
      if (l.op == m) w = code << 15;
  }
  if (l.op == "CNA") w = 0146u << 15;  // the integer partner of FLN, punched as POP 0146
  if (l.ind) w |= kIndirectBit;
  if (l.idx) w |= kIndexBit;
  if (l.t.kind == Target::Kind::Abs) w |= static_cast<Word>(l.t.n) & kAddrMask;
  else if (symbolic) w |= loader::kDigitekMark | digitek_address(l.t);
  return w & kWordMask;
}

std::string Gen::operand_text(const Line& l) const {
  const Target& t = l.t;
  std::string s;
  switch (t.kind) {
    case Target::Kind::None: return {};
    case Target::Kind::Abs: s = t.text; break;
    case Target::Kind::Scalar: s = names_.at(t.sym); break;
    case Target::Kind::Elem: {
      const int k = t.sym->elem_words() * displacement(t.sym);
      s = names_.at(t.sym) + "-" + std::to_string(k);
      break;
    }
    case Target::Kind::IntConst: s = const_name_.at({0, t.n}); break;
    case Target::Kind::RealConst: s = const_name_.at({1, t.n}); break;
    case Target::Kind::Label: s = label_name(t.n); break;
    case Target::Kind::Temp: s = p_ + "T" + (t.n ? "+" + std::to_string(t.n) : ""); break;
    case Target::Kind::Slot:
      if (t.sym) s = names_.at(t.sym) + (t.n % 2 ? "+1" : "");
      else s = p_ + "S+" + std::to_string(t.n);
      break;
    case Target::Kind::Transfer: s = p_ + "BASE" + (t.n ? "+" + std::to_string(t.n) : ""); break;
  }
  return s + (l.idx ? ",2" : "");
}

CodeGen Gen::run() {
  const UnitAst& ast = *s_.ast;
  main_ = ast.kind == UnitAst::Kind::Main;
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
  scan_codes();
  plan_slots();
  for (std::size_t i = 0; i < s_.stmt_funcs.size(); ++i) sf_link_.push_back(0);

  if (!main_) {
    entry_ = new_label();
    entry_name_ = ast.name;
    define(entry_);
    emit("DATA", abs_target(0, "0"), false, false, "entry: return link");
    if (!s_.dummies.empty()) {
      sys(abi::kSysPrologue);
      for (const Symbol* d : s_.dummies)
        emit(d->type == Type::Real ? "FSD" : "XSD", {Target::Kind::Slot, d, dummy_slot(d), {}}, false, false,
             "dummy " + d->name);
      sys(abi::kSysArgCheck);
    }
  }
  for (const Stmt& st : ast.stmts) {
    if (st.kind == K::StmtFunc)
      for (std::size_t i = 0; i < s_.stmt_funcs.size(); ++i)
        if (s_.stmt_funcs[i].stmt == &st) sf_link_[i] = new_label();
    statement(st);
  }
  cur_ = nullptr;
  leftover_codes();

  CodeGen out;
  out.temp_words = slot_words_ - 2 * static_cast<int>(s_.dummies.size()) + 2 * temp_max_;
  std::vector<const Symbol*> scalars = int_order_;
  scalars.insert(scalars.end(), real_order_.begin(), real_order_.end());
  out.layout = layout(s_, out.temp_words, &scalars);
  const Layout& l = out.layout;
  // PROGRAM ALLOCATION: the local names EQUIVALENCE mentions (in its order), the other
  // local arrays (DIMENSION order), the integer and the real scalars in code order
  {
    std::set<const Symbol*> seen;
    auto add = [&](const Symbol* s) {
      if (s && s->kind == Symbol::Kind::Variable && !s->in_common && seen.insert(s).second)
        out.program_allocation.push_back(s);
    };
    for (const Stmt& st : ast.stmts)
      if (st.kind == K::Equivalence)
        for (const auto& g : st.groups)
          for (const auto& e : g) add(s_.find(e->name));
    for (const Symbol* a : arrays_) add(a);
    for (const Symbol* x : int_order_) add(x);
    for (const Symbol* x : real_order_) add(x);
  }

  // ---- the deck (loader/digitek_deck.h)
  loader::DigitekUnit& dk = out.deck;
  dk.main = main_;
  dk.name = main_ ? std::string(abi::kMainName) : ast.name;
  for (const Line& x : code_) {
    switch (x.kind) {
      case Line::Kind::Define:
        dk.code.push_back(loader::kDigitekMark | (0403u << 15) | digitek_address(label_target(x.label)));
        break;
      case Line::Kind::StmtLabel: dk.code.push_back((0160u << 15) | static_cast<Word>(x.label)); break;
      case Line::Kind::Words:
        dk.code.push_back((011u << 15) | static_cast<Word>(x.words.size()));
        dk.code.insert(dk.code.end(), x.words.begin(), x.words.end());
        break;
      case Line::Kind::Insn:
        if (x.op == "BRM" && x.ind && x.t.kind == Target::Kind::Abs && !x.idx)
          dk.code.push_back((005u << 15) | static_cast<Word>(x.t.n));  // BRM* 0nnn: the routine nnnSYS
        else
          dk.code.push_back(item(x));
        break;
    }
  }
  std::vector<Word> pool;
  for (std::int32_t v : ints_) pool.push_back(static_cast<Word>(v) & kWordMask);
  for (const auto& [lo, hi] : reals_) pool.insert(pool.end(), {lo, hi});
  dk.code.push_back((011u << 15) | static_cast<Word>(pool.size()));
  dk.code.insert(dk.code.end(), pool.begin(), pool.end());
  for (const Symbol* a : arrays_) {
    const int k = a->elem_words() * displacement(a);
    if (a->dummy) dk.arrays.push_back(0);
    else if (a->in_common) dk.arrays.push_back(loader::kDigitekMark | ((a->common_addr - static_cast<Word>(k)) & kAddrMask));
    else dk.arrays.push_back(static_cast<Word>(l.addr.at(a) - k) & kAddrMask);
  }
  std::set<const Symbol*> roots;
  for (const auto& [n, sym] : s_.symbols)
    if (sym->equiv_root) roots.insert(sym->equiv_root);
  auto where = [&](const Symbol* s) -> std::optional<Word> {
    if (s->dummy) return Word{0};
    if (s->in_common) return Word{077700000} | (s->common_addr & 077777);
    if (s->equiv_root || roots.count(s)) return static_cast<Word>(l.addr.at(s));
    return std::nullopt;
  };
  for (std::size_t i = 0; i < int_order_.size(); ++i)
    if (auto w = where(int_order_[i])) dk.ints.push_back({static_cast<Word>(i), *w});
  for (std::size_t i = 0; i < real_order_.size(); ++i)
    if (auto w = where(real_order_[i])) dk.reals.push_back({static_cast<Word>(2 * i), *w});
  dk.int_consts = static_cast<Word>(ints_.size());
  dk.real_const_words = static_cast<Word>(2 * reals_.size());
  dk.tv = 0;
  dk.slots = static_cast<Word>(l.tv);
  dk.temps = static_cast<Word>(l.tv + slot_words_);
  dk.arrays_at = static_cast<Word>(l.arrays);
  dk.ints_at = static_cast<Word>(l.ints);
  dk.reals_at = static_cast<Word>(l.reals);
  dk.end = static_cast<Word>(l.size);
  dk.common = s_.common_low <= abi::kCommonTop ? abi::kCommonTop + 1 - s_.common_low : 0;
  for (const Symbol* x : s_.externals) dk.externals.push_back(x->name);

  // ---- the assembly text
  struct Text {
    std::string label, op, operand, comment;
    int words = 1;
  };
  std::vector<Text> u;
  auto add = [&](std::string label, std::string op, std::string operand, std::string comment, int words) {
    u.push_back({std::move(label), std::move(op), std::move(operand), std::move(comment), words});
  };
  std::string title = main_ ? std::string(abi::kMainName) : ast.name;
  add("", "IDENT", title, main_ ? "the main program (the original names it so)" : "", 0);
  std::set<std::string> pops;
  for (const Line& x : code_)
    if (x.kind == Line::Kind::Insn && abi::find_pop(x.op)) pops.insert(x.op);
  for (const auto& p : pops) add(p, "POPD", oct(abi::find_pop(p)->code), std::string(abi::find_pop(p)->meaning), 0);
  for (const Symbol* x : s_.externals) add("", "REF", x->name, x->called ? "subroutine" : "function", 0);
  if (!main_) add("", "DEF", ast.name, "", 0);
  if (s_.common_low <= abi::kCommonTop)
    add("", "COMMON", oct(abi::kCommonTop + 1 - s_.common_low), "words of COMMON used", 0);
  for (const Symbol* c : s_.common_listing) add(names_.at(c), "CEQU", oct(c->common_addr), "COMMON", 0);
  // header, §5.1
  add(p_ + "ORG", "DATA", oct((main_ ? abi::kUnitMain : abi::kUnitSubprogram) << 18) + "+" + p_ + "END",
      main_ ? "main program; origin of the next unit" : "subprogram; origin of the next unit", 1);
  std::string nm = title;
  nm.resize(8, ' ');
  const auto [n0, n1] = loader::digitek_pack_name(title);
  if (title.size() >= 8) add("", "BCD", "8," + nm, "name", 2);
  else add("", "DATA", oct(n0) + "," + oct(n1), "name " + title + " (typewriter blanks)", 2);
  const std::string base = p_ + "BASE";
  add("", "DATA", base, "BASE", 1);
  add("", "DATA", base + "+" + std::to_string(l.tv), "after the transfer vector: dummy slots, temporaries", 1);
  add("", "DATA", base + "+" + std::to_string(l.arrays), "arrays", 1);
  add("", "DATA", base + "+" + std::to_string(l.ints), "integer scalars", 1);
  add("", "DATA", base + "+" + std::to_string(l.reals), "real scalars", 1);
  if (main_) add(p_ + "GO", "EQU", "*", "", 0);
  for (const Line& x : code_) {
    switch (x.kind) {
      case Line::Kind::Define: add(label_name(x.label), "EQU", "*", "", 0); break;
      case Line::Kind::StmtLabel: break;
      case Line::Kind::Words: {
        // BCD for whole words of text without blanks (SYMBOL's BCD blank is 060), DATA for the rest
        std::size_t plain = 0;
        while (4 * (plain + 1) <= x.text.size() && x.text.substr(4 * plain, 4).find(' ') == std::string::npos) ++plain;
        std::string shown;
        for (char c : x.text) shown += c == '(' ? '[' : c == ')' ? ']' : c;
        if (plain) add("", "BCD", std::to_string(4 * plain) + "," + shown.substr(0, 4 * plain), {}, static_cast<int>(plain));
        for (std::size_t w = plain; w < x.words.size(); ++w) {
          std::string part = 4 * w < shown.size() ? shown.substr(4 * w, 4) : std::string();
          add("", "DATA", oct(x.words[w]), part.empty() ? "blanks" : "'" + part + "'", 1);
        }
        break;
      }
      case Line::Kind::Insn: {
        std::string op = x.op + (x.ind ? "*" : "");
        add("", op, operand_text(x), x.comment, 1);
        break;
      }
    }
  }
  for (std::size_t i = 0; i < ints_.size(); ++i)
    add(const_name_.at({0, static_cast<int>(i)}), "DATA", std::to_string(ints_[i]), "integer constant", 1);
  for (std::size_t i = 0; i < reals_.size(); ++i) {
    char note[64];
    std::snprintf(note, sizeof note, "%.12Lg", real_values_[i]);
    add(const_name_.at({1, static_cast<int>(i)}), "DATA", oct(reals_[i].first) + "," + oct(reals_[i].second),
        std::string("real ") + note + ", low word first", 2);
  }
  // data area
  for (std::size_t i = 0; i < s_.externals.size(); ++i)
    add(i ? "" : base, "BRU", s_.externals[i]->name, "transfer vector: the loader's BRU " + s_.externals[i]->name, 1);
  if (s_.externals.empty()) add(base, "EQU", "*", "", 0);
  add(p_ + "S", "EQU", base + "+" + std::to_string(l.tv), "dummy slots", 0);
  add(p_ + "T", "EQU", base + "+" + std::to_string(l.tv + slot_words_), "temporaries", 0);
  for (const auto& [sym, a] : l.addr) add(names_.at(sym), "EQU", base + "+" + std::to_string(a), sym->name, 0);
  if (l.size - l.tv > 0) add("", "BSS", std::to_string(l.size - l.tv), "slots, temporaries, variables", l.size - l.tv);
  add(p_ + "END", "EQU", "*", "", 0);
  add("", "END", main_ ? p_ + "GO" : "", "", 0);

  int words = 0, code_words = 0;
  bool in_data = false;
  const std::string lab = p_ + "L";
  for (const Text& x : u) {
    if (x.label == base) in_data = true;
    if (x.label.rfind(lab, 0) == 0 && x.label.size() > lab.size() &&
        x.label.find_first_not_of("0123456789", lab.size()) == std::string::npos)
      out.labels[std::stoi(x.label.substr(lab.size()))] = words;
    words += x.words;
    if (!in_data) code_words += x.words;
  }
  out.words = words;
  out.code_words = code_words;
  for (const Text& x : u) {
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
