// sema.cpp — phase 4 of the FORTRAN compiler: names, types, COMMON, EQUIVALENCE, layout.
//
//   COMMON C,A with C(60), A(4) real -> C at 077610, A at 077600 (fortran2.md §5.2)
//
// Known inaccuracies: as sema.h (local EQUIVALENCE of two arrays placed at the first).
#include "fortran/sema.h"

#include <algorithm>
#include <functional>
#include <set>

#include "emulator/word.h"
#include "fortran/runtime_abi.h"

namespace sds::fortran {

Type implicit_type(const std::string& name) {
  char c = name.empty() ? 'A' : name[0];
  return (c >= 'I' && c <= 'N') ? Type::Int : Type::Real;
}

int Sema::dummy_slots() const {
  int n = static_cast<int>(dummies.size());
  for (const StmtFunc& f : stmt_funcs) n += static_cast<int>(f.dummies.size());
  return n;
}

namespace {

using K = Stmt::Kind;
using RK = Expr::RefKind;

class Analyzer {
 public:
  Analyzer(const UnitAst& ast, Diagnostics& d) : ast_(ast), d_(d), s_(std::make_unique<Sema>()) {
    s_->ast = &ast;
  }
  std::unique_ptr<Sema> run();

 private:
  const UnitAst& ast_;
  Diagnostics& d_;
  std::unique_ptr<Sema> s_;
  const Stmt* cur_ = nullptr;
  const StmtFunc* sf_ = nullptr;  // statement function whose body is being resolved
  bool executable_seen_ = false;
  int uses_ = 0;

  void err(SourcePos p, const std::string& m) { d_.error(p, m, cur_ ? cur_->card : std::string{}); }

  Symbol* get(const std::string& name, SourcePos pos) {
    auto& slot = s_->symbols[name];
    if (!slot) {
      slot = std::make_unique<Symbol>();
      slot->name = name;
      slot->type = implicit_type(name);
      slot->first_use = ++uses_;
      slot->pos = pos;
      s_->order.push_back(slot.get());
    }
    return slot.get();
  }
  Symbol* variable(const std::string& name, SourcePos pos) {
    Symbol* s = get(name, pos);
    if (s->kind != Symbol::Kind::Variable) {
      err(pos, name + (s->kind == Symbol::Kind::External ? " is a subprogram name, not a variable"
                                                         : " is a statement function, not a variable"));
    }
    return s;
  }
  void make_external(Symbol* s, SourcePos pos) {
    if (s->kind == Symbol::Kind::External) return;
    if (s->array() || s->in_common || s->dummy || s->is_unit_name) {
      err(pos, s->name + " is a variable, not a function");
      return;
    }
    s->kind = Symbol::Kind::External;
    s_->externals.push_back(s);
    // externals are not in the allocation order
    s_->order.erase(std::remove(s_->order.begin(), s_->order.end(), s), s_->order.end());
  }

  std::vector<std::pair<int, const Stmt*>> do_stack_;  // open DOs: end label, the DO

  void unit_header();
  void declarations();
  void labels();
  void check_target(int label, SourcePos p, bool format);
  void statements();
  void statement_function(Stmt& st);
  void statement(Stmt& st);
  void close_do_ranges(const Stmt& st);
  void function_value();
  void expr(Expr& e, bool allow_whole_array = false);
  void int_operand(Expr& e, const char* what, bool allow_const = true);
  void io_items(std::vector<IoItem>& items, bool input);
  void declare(const Stmt& st);
  void equivalence();
  int const_offset(const Expr& e, const Symbol* s);
};

int Analyzer::const_offset(const Expr& e, const Symbol* s) {
  if (!e.has_args) return 0;
  if (!s->array()) {
    err(e.pos, e.name + " is not an array");
    return 0;
  }
  // one subscript, the element's place in storage order, whatever the array's
  // dimensions: the original compiler marks a second one SYNTAX
  if (e.args.size() > 1) {
    err(e.args[1]->pos, "SYNTAX: an EQUIVALENCE subscript is one number, the element's place in the array");
    return 0;
  }
  const Expr& a = *e.args[0];
  if (a.kind != Expr::Kind::Int || a.ival < 1) {
    err(a.pos, "an EQUIVALENCE subscript is an integer constant of at least 1");
    return 0;
  }
  int n = 1;
  for (int d : s->dims) n *= d;
  if (a.ival > n) {
    err(a.pos, e.name + " has " + std::to_string(n) + " elements");
    return 0;
  }
  return (a.ival - 1) * s->elem_words();
}

void Analyzer::expr(Expr& e, bool allow_whole_array) {
  switch (e.kind) {
    case Expr::Kind::Int: e.type = Type::Int; return;
    case Expr::Kind::Real: e.type = Type::Real; return;
    case Expr::Kind::Neg:
      expr(*e.lhs);
      e.type = e.lhs->type;
      return;
    case Expr::Kind::Bin:
      expr(*e.lhs);
      expr(*e.rhs);
      e.type = (e.lhs->type == Type::Int && e.rhs->type == Type::Int) ? Type::Int : Type::Real;
      return;
    case Expr::Kind::Ref: break;
  }
  if (sf_) {
    for (std::size_t i = 0; i < sf_->dummies.size(); ++i)
      if (sf_->dummies[i] == e.name && !e.has_args) {
        e.ref = RK::SfDummy;
        e.sf_index = static_cast<int>(i);
        e.type = sf_->dummy_types[i];
        return;
      }
  }
  Symbol* s = get(e.name, e.pos);
  e.sym = s;
  if (e.has_args) {
    if (s->kind == Symbol::Kind::Variable && s->array()) {
      e.ref = RK::Element;
      e.type = s->type;
      if (e.args.size() != s->dims.size())
        err(e.pos, e.name + " is declared with " + std::to_string(s->dims.size()) + " subscript" +
                       (s->dims.size() == 1 ? "" : "s") + ", used with " + std::to_string(e.args.size()));
      for (auto& a : e.args) {
        expr(*a);
        if (a->type != Type::Int) err(a->pos, "a subscript must be an integer expression");
      }
      return;
    }
    if (s->kind == Symbol::Kind::StmtFunc) {
      e.ref = RK::StmtFuncCall;
      e.type = s->type;
      for (const StmtFunc& f : s_->stmt_funcs)
        if (f.sym == s && f.dummies.size() != e.args.size())
          err(e.pos, "statement function " + e.name + " takes " + std::to_string(f.dummies.size()) +
                         " argument" + (f.dummies.size() == 1 ? "" : "s"));
      for (auto& a : e.args) expr(*a, true);
      return;
    }
    if (s->kind == Symbol::Kind::Variable && s->first_use != uses_ && !s->dummy &&
        !s->is_unit_name && !s->in_common) {
      err(e.pos, e.name + " is used as a function or array but is a variable (missing DIMENSION?)");
      return;
    }
    make_external(s, e.pos);
    e.ref = RK::FunctionCall;
    e.type = s->type;
    for (auto& a : e.args) expr(*a, true);
    return;
  }
  if (s->kind == Symbol::Kind::External) {
    err(e.pos, e.name + " is a function; it needs its arguments");
    return;
  }
  if (s->kind == Symbol::Kind::StmtFunc) {
    err(e.pos, e.name + " is a statement function; it needs its arguments");
    return;
  }
  e.type = s->type;
  if (s->array()) {
    e.ref = RK::WholeArray;
    if (!allow_whole_array) err(e.pos, "array " + e.name + " needs subscripts here");
    return;
  }
  e.ref = RK::Scalar;
}

void Analyzer::int_operand(Expr& e, const char* what, bool allow_const) {
  if (e.kind == Expr::Kind::Int && allow_const) {
    e.type = Type::Int;
    if (e.ival < 1) err(e.pos, std::string(what) + " must be at least 1");
    return;
  }
  if (e.kind != Expr::Kind::Ref || e.has_args) {
    err(e.pos, std::string(what) + (allow_const ? " must be an integer constant or variable" : " must be an integer variable"));
    return;
  }
  expr(e);
  if (e.type != Type::Int) err(e.pos, std::string(what) + " must be an integer (I-N) variable");
}

void Analyzer::io_items(std::vector<IoItem>& items, bool input) {
  for (IoItem& it : items) {
    if (it.is_do) {
      io_items(it.items, input);
      int_operand(*it.var, "an implied DO variable", false);
      if (it.var->sym && it.var->sym->dummy) err(it.var->pos, "an implied DO variable cannot be a dummy argument");
      int_operand(*it.m1, "an implied DO parameter");
      int_operand(*it.m2, "an implied DO parameter");
      if (it.m3) int_operand(*it.m3, "an implied DO parameter");
      continue;
    }
    Expr& e = *it.ref;
    if (e.kind != Expr::Kind::Ref) {
      err(e.pos, input ? "an input list holds variables only" : "an output list holds variables, not constants or expressions");
      continue;
    }
    expr(e, true);
    if (e.ref == RK::FunctionCall || e.ref == RK::StmtFuncCall)
      err(e.pos, "an I/O list holds variables, not function references");
  }
}

void Analyzer::declare(const Stmt& st) {
  switch (st.kind) {
    case K::Dimension:
      for (const auto& a : st.arrays) {
        Symbol* s = get(a.name, a.pos);
        if (s->kind != Symbol::Kind::Variable || s->is_unit_name) {
          err(a.pos, a.name + " cannot be an array");
        } else if (s->array()) {
          err(a.pos, a.name + " is dimensioned twice");
        } else {
          s->dims = a.dims;
          if (s->words() > kMaxUnitWords)
            err(a.pos, a.name + " needs " + std::to_string(s->words()) + " words, more than the largest 920 memory (" +
                           std::to_string(kMaxUnitWords) + " words)");
        }
      }
      break;
    case K::Common:
      for (const auto& [name, pos] : st.names) {
        Symbol* s = variable(name, pos);
        if (s->dummy) err(pos, name + " is a dummy argument and cannot be in COMMON");
        else if (s->in_common) err(pos, name + " is in COMMON twice");
        else {
          s->in_common = true;
          s_->common.push_back(s);
        }
      }
      break;
    default: break;
  }
}

void Analyzer::equivalence() {
  // union-find with word offsets: addr(s) = addr(root) + equiv_offset
  std::function<std::pair<Symbol*, int>(Symbol*)> find = [&](Symbol* s) -> std::pair<Symbol*, int> {
    if (!s->equiv_root) return {s, 0};
    auto [r, o] = find(s->equiv_root);
    s->equiv_root = r;
    s->equiv_offset += o;
    return {r, s->equiv_offset};
  };
  std::vector<Symbol*> listing_extra;
  for (const Stmt& st : ast_.stmts) {
    if (st.kind != K::Equivalence) continue;
    cur_ = &st;
    for (const auto& g : st.groups) {
      Symbol* first = nullptr;
      int first_off = 0;
      for (const auto& e : g) {
        Symbol* s = variable(e->name, e->pos);
        if (s->dummy) {
          err(e->pos, e->name + " is a dummy argument and cannot be EQUIVALENCEd");
          continue;
        }
        int off = const_offset(*e, s);
        if (!s->in_common && std::find(listing_extra.begin(), listing_extra.end(), s) == listing_extra.end())
          listing_extra.push_back(s);
        if (!first) {
          first = s;
          first_off = off;
          continue;
        }
        auto [ra, oa] = find(first);
        auto [rb, ob] = find(s);
        // addr(first) + first_off == addr(s) + off
        if (ra == rb) {
          if (oa + first_off != ob + off) err(e->pos, "EQUIVALENCE contradicts an earlier one");
          continue;
        }
        if (ra->in_common && rb->in_common) {
          err(e->pos, "two COMMON variables cannot be EQUIVALENCEd to each other");
          continue;
        }
        if (rb->in_common) {
          // make the COMMON one the root: addr(ra) = addr(rb) + ob + off - first_off - oa
          ra->equiv_root = rb;
          ra->equiv_offset = ob + off - first_off - oa;
        } else {
          rb->equiv_root = ra;
          rb->equiv_offset = oa + first_off - off - ob;
        }
      }
    }
  }
  cur_ = nullptr;
  for (Symbol* s : s_->order) {
    auto [r, o] = find(s);
    if (r != s && r->in_common) {
      s->in_common = true;
      s->common_addr = r->common_addr + static_cast<std::uint32_t>(o);
      if (s->common_addr + static_cast<std::uint32_t>(s->words()) - 1 > abi::kCommonTop)
        d_.error(s->pos, s->name + " is EQUIVALENCEd beyond the top of COMMON (077777)");
      s_->common_low = std::min(s_->common_low, s->common_addr);
    }
  }
  // listed after COMMON's own names by the COMMON name they share storage with, in
  // COMMON's order, then in EQUIVALENCE's (the original's: (X,C(1)),(Y,A(1)) lists Y, X)
  for (Symbol* c : s_->common)
    for (Symbol* s : listing_extra)
      if (s->in_common && find(s).first == c) s_->common_listing.push_back(s);
}

// The phases in order: the unit's header, declarations and COMMON, labels, the
// executable statements and statement functions, a FUNCTION's value.
std::unique_ptr<Sema> Analyzer::run() {
  unit_header();
  declarations();
  labels();
  statements();
  cur_ = nullptr;
  function_value();
  return std::move(s_);
}

// SUBROUTINE/FUNCTION name (args): the unit's name and its dummy arguments.
void Analyzer::unit_header() {
  for (const Stmt& st : ast_.stmts) {
    if (st.kind != K::Subroutine && st.kind != K::Function) continue;
    cur_ = &st;
    Symbol* self = get(st.name, st.name_pos);
    self->is_unit_name = true;
    for (std::size_t i = 0; i < st.params.size(); ++i) {
      const auto& [name, pos] = st.params[i];
      Symbol* p = get(name, pos);
      if (p->dummy || p->is_unit_name) err(pos, name + " appears twice in the argument list");
      p->dummy = true;
      p->dummy_index = static_cast<int>(i);
      s_->dummies.push_back(p);
    }
  }
}

// DIMENSION, COMMON, EQUIVALENCE: declarations, then COMMON addresses (needed by
// EQUIVALENCE), then the equivalence classes.
void Analyzer::declarations() {
  for (const Stmt& st : ast_.stmts) {
    cur_ = &st;
    declare(st);
  }
  std::uint32_t top = abi::kCommonTop + 1;
  int common_words = 0;
  for (Symbol* s : s_->common) {
    common_words += s->words();
    if (common_words > kMaxUnitWords) {
      SourcePos at = s->pos;  // the name in its COMMON statement
      for (const Stmt& st : ast_.stmts)
        if (st.kind == K::Common)
          for (const auto& [name, pos] : st.names)
            if (name == s->name) cur_ = &st, at = pos;
      err(at, "COMMON needs " + std::to_string(common_words) + " words up to " + s->name +
                      ", more than the largest 920 memory (" + std::to_string(kMaxUnitWords) + " words)");
      cur_ = nullptr;
      break;
    }
    top -= static_cast<std::uint32_t>(s->words());
    s->common_addr = top;
    s_->common_listing.push_back(s);
  }
  s_->common_low = top;
  equivalence();
  if (s_->common.empty() && s_->common_low == abi::kCommonTop + 1) s_->common_low = 0100000;
}

// Statement numbers: each defined once.
void Analyzer::labels() {
  for (const Stmt& st : ast_.stmts) {
    if (!st.label) continue;
    if (s_->labels.count(st.label)) {
      d_.error(st.pos, "statement number " + std::to_string(st.label) + " is defined twice", st.card);
      continue;
    }
    s_->labels[st.label] = &st;
  }
}

// A jump's or an I/O statement's statement number: defined, and a FORMAT or not.
void Analyzer::check_target(int label, SourcePos p, bool format) {
  auto it = s_->labels.find(label);
  if (it == s_->labels.end()) {
    err(p, "statement number " + std::to_string(label) + " is not defined");
    return;
  }
  bool is_format = it->second->kind == K::Format;
  if (format && !is_format) err(p, "statement " + std::to_string(label) + " is not a FORMAT");
  if (!format && is_format) err(p, "cannot jump to FORMAT statement " + std::to_string(label));
  if (!format && !it->second->executable()) err(p, "statement " + std::to_string(label) + " is not executable");
}

// The executable statements and statement functions, in order.
void Analyzer::statements() {
  for (const Stmt& cst : ast_.stmts) {
    Stmt& st = const_cast<Stmt&>(cst);
    cur_ = &st;
    if (st.kind == K::Assign && st.lhs->has_args) {
      Symbol* s = s_->find(st.lhs->name);
      bool array = s && s->array();
      if (!array && !(s && (s->kind == Symbol::Kind::External))) {
        statement_function(st);
        continue;
      }
    }
    if (st.executable()) executable_seen_ = true;
    statement(st);
    close_do_ranges(st);
  }
}

// F(A,B) = expression, before the first executable statement.
void Analyzer::statement_function(Stmt& st) {
  if (executable_seen_) {
    err(st.pos, "SYNTAX: " + st.lhs->name +
                    " is not dimensioned, and statement functions must come before the first "
                    "executable statement");
    return;
  }
  st.kind = K::StmtFunc;
  Symbol* f = get(st.lhs->name, st.lhs->pos);
  if (f->dummy || f->in_common || f->is_unit_name) {
    err(st.lhs->pos, st.lhs->name + " cannot be a statement function name");
    return;
  }
  f->kind = Symbol::Kind::StmtFunc;
  s_->order.erase(std::remove(s_->order.begin(), s_->order.end(), f), s_->order.end());
  StmtFunc sf;
  sf.sym = f;
  sf.stmt = &st;
  sf.first_slot = s_->dummy_slots();
  for (auto& a : st.lhs->args) {
    if (a->kind != Expr::Kind::Ref || a->has_args) {
      err(a->pos, "a statement function's arguments are simple names");
      continue;
    }
    sf.dummies.push_back(a->name);
    sf.dummy_types.push_back(implicit_type(a->name));
  }
  s_->stmt_funcs.push_back(sf);
  sf_ = &s_->stmt_funcs.back();
  expr(*st.rhs);
  sf_ = nullptr;
}

// One executable statement: its expressions resolved, its targets checked.
void Analyzer::statement(Stmt& st) {
  switch (st.kind) {
    case K::Assign:
      expr(*st.lhs);
      expr(*st.rhs);
      if (st.lhs->ref != RK::Scalar && st.lhs->ref != RK::Element)
        err(st.lhs->pos, "cannot assign to " + st.lhs->name);
      break;
    case K::Goto:
      check_target(st.labels[0], st.label_pos[0], false);
      break;
    case K::ComputedGoto:
    case K::AssignedGoto:
      expr(*st.rhs);
      if (st.kind == K::ComputedGoto && st.rhs->type != Type::Int)
        err(st.rhs->pos, "the computed GO TO index must be an integer variable");
      for (std::size_t i = 0; i < st.labels.size(); ++i) check_target(st.labels[i], st.label_pos[i], false);
      break;
    case K::AssignLabel:
      expr(*st.rhs);
      check_target(st.labels[0], st.label_pos[0], false);
      break;
    case K::ArithIf:
      expr(*st.rhs);
      for (std::size_t i = 0; i < st.labels.size(); ++i) check_target(st.labels[i], st.label_pos[i], false);
      break;
    case K::IfSenseSwitch:
    case K::IfSenseLight:
      for (std::size_t i = 0; i < st.labels.size(); ++i) check_target(st.labels[i], st.label_pos[i], false);
      break;
    case K::Do: {
      int_operand(*st.do_var, "the DO variable", false);
      if (st.do_var->sym && st.do_var->sym->dummy)
        err(st.do_var->pos, "the DO variable cannot be a dummy argument here; copy it to a local");
      int_operand(*st.m1, "a DO parameter");
      int_operand(*st.m2, "a DO parameter");
      if (st.m3) int_operand(*st.m3, "a DO parameter");
      auto it = s_->labels.find(st.do_end);
      if (it == s_->labels.end() || it->second <= &st)
        err(st.label_pos[0], "DO " + std::to_string(st.do_end) + ": statement " + std::to_string(st.do_end) +
                                 " does not follow the DO");
      else if (!it->second->executable() || it->second->kind == K::Do)
        err(st.label_pos[0], "DO " + std::to_string(st.do_end) + " must end on an executable statement");
      else
        do_stack_.push_back({st.do_end, &st});
      break;
    }
    case K::Io: {
      bool input = st.io == IoKind::Read || st.io == IoKind::Accept || st.io == IoKind::AcceptTape ||
                   st.io == IoKind::ReadInputTape || st.io == IoKind::ReadTape;
      if (st.rhs) {
        expr(*st.rhs);
        if (st.rhs->type != Type::Int) err(st.rhs->pos, "the tape unit must be an integer");
      }
      if (st.format_label) check_target(st.format_label, st.format_pos, true);
      io_items(st.items, input);
      break;
    }
    case K::Rewind:
    case K::Backspace:
    case K::EndFile:
      expr(*st.rhs);
      if (st.rhs->type != Type::Int) err(st.rhs->pos, "the tape unit must be an integer");
      break;
    case K::Call: {
      Symbol* s = get(st.name, st.name_pos);
      if (s->kind == Symbol::Kind::Variable && (s->array() || s->in_common || s->dummy || s->is_unit_name ||
                                                 s->first_use != uses_))
        err(st.name_pos, st.name + " is a variable, not a subroutine");
      else if (s->kind == Symbol::Kind::StmtFunc)
        err(st.name_pos, st.name + " is a statement function; use it in an expression");
      else {
        make_external(s, st.name_pos);
        s->called = true;
      }
      for (auto& a : st.args) expr(*a, true);
      break;
    }
    case K::Return:
      if (ast_.kind == UnitAst::Kind::Main) err(st.pos, "RETURN in a main program");
      break;
    default: break;
  }
}

// DO ranges closing on this statement (innermost first); one left open inside overlaps.
void Analyzer::close_do_ranges(const Stmt& st) {
  if (!st.label) return;
  while (!do_stack_.empty() && do_stack_.back().first == st.label) do_stack_.pop_back();
  for (const auto& [end, dost] : do_stack_)
    if (end == st.label)
      err(dost->label_pos[0], "DO ranges overlap: the DO ending at " + std::to_string(end) +
                                  " contains an unfinished inner DO");
}

// FUNCTION F: F is assigned somewhere.
void Analyzer::function_value() {
  if (ast_.kind != UnitAst::Kind::Function) return;
  Symbol* self = s_->find(ast_.name);
  bool assigned = false;
  for (const Stmt& st : ast_.stmts)
    if (st.kind == K::Assign && st.lhs->sym == self) assigned = true;
  if (!assigned && !ast_.stmts.empty())
    d_.error(ast_.stmts[0].name_pos, "FUNCTION " + ast_.name + " never assigns its value", ast_.stmts[0].card);
}

}  // namespace

std::unique_ptr<Sema> analyze(const UnitAst& ast, Diagnostics& diags) {
  Analyzer a(ast, diags);
  return a.run();
}

Layout layout(const Sema& sema, int scratch_words, const std::vector<const Symbol*>* scalar_order) {
  Layout l;
  l.tv = static_cast<int>(sema.externals.size());
  l.slots = l.tv;
  int at = l.tv;
  for (const Symbol* d : sema.dummies) {
    l.addr[d] = at;
    at += 2;
  }
  l.temps = at;
  at += scratch_words;
  auto local = [](const Symbol* s) {
    return s->kind == Symbol::Kind::Variable && !s->dummy && !s->in_common;
  };
  // EQUIVALENCE classes among locals: allocated at their first member in this order
  std::map<const Symbol*, std::vector<const Symbol*>> classes;
  for (const Symbol* s : sema.order)
    if (local(s)) classes[s->equiv_root ? s->equiv_root : s].push_back(s);
  auto place = [&](const Symbol* s) {
    if (l.addr.count(s)) return;
    const Symbol* root = s->equiv_root ? s->equiv_root : s;
    const auto& members = classes[root];
    int lo = 0, hi = root->words();
    for (const Symbol* m : members) {
      int off = m == root ? 0 : m->equiv_offset;
      lo = std::min(lo, off);
      hi = std::max(hi, off + m->words());
    }
    int root_addr = at - lo;
    l.addr[root] = root_addr;
    for (const Symbol* m : members) l.addr[m] = root_addr + (m == root ? 0 : m->equiv_offset);
    at += hi - lo;
  };
  l.arrays = at;
  // what EQUIVALENCE names first, in its order (their classes whole), then the arrays
  for (const Stmt& st : sema.ast->stmts)
    if (st.kind == Stmt::Kind::Equivalence)
      for (const auto& g : st.groups)
        for (const auto& e : g)
          if (const Symbol* s = sema.find(e->name); s && local(s)) place(s);
  for (const Symbol* s : sema.order)
    if (local(s) && s->array()) place(s);
  const std::vector<Symbol*>& first_use = sema.order;
  std::vector<const Symbol*> order(first_use.begin(), first_use.end());
  if (scalar_order) order = *scalar_order;
  l.ints = at;
  for (const Symbol* s : order)
    if (local(s) && !s->array() && s->type == Type::Int) place(s);
  l.reals = at;
  for (const Symbol* s : order)
    if (local(s) && !s->array() && s->type == Type::Real) place(s);
  for (const Symbol* s : sema.order)  // names no code mentions
    if (local(s) && !s->array()) place(s);
  l.size = at;
  return l;
}

namespace {
std::string oct5(std::uint32_t v) { return octal(v & 077777, 5); }
std::string pad8(const std::string& s) { return s.size() >= 8 ? s : s + std::string(8 - s.size(), ' '); }
void table(std::string& out, const std::vector<std::string>& entries, std::size_t per_line) {
  // `per_line` entries a line, two blanks apart, as the original typed them (goldens S1, S4)
  for (std::size_t i = 0; i < entries.size(); i += per_line) {
    std::string line;
    for (std::size_t j = i; j < entries.size() && j < i + per_line; ++j) line += "  " + entries[j];
    out += line + "\n";
  }
}
}  // namespace

std::vector<const Symbol*> program_allocation_order(const Sema& sema) {
  std::vector<const Symbol*> out;
  auto listed = [](const Symbol* s) { return s->kind == Symbol::Kind::Variable && !s->in_common; };
  for (const Symbol* s : sema.order)
    if (listed(s) && s->array()) out.push_back(s);
  for (const Symbol* s : sema.order)
    if (listed(s) && !s->array() && s->type == Type::Int) out.push_back(s);
  for (const Symbol* s : sema.order)
    if (listed(s) && !s->array() && s->type == Type::Real) out.push_back(s);
  return out;
}

std::string allocation_listing(const Sema& sema, const Layout& l, const std::vector<const Symbol*>& program) {
  std::string out;
  if (!sema.common_listing.empty()) {
    std::vector<std::string> e;
    for (const Symbol* s : sema.common_listing) e.push_back(oct5(s->common_addr) + " " + pad8(s->name));
    out += "COMMON ALLOCATION\n\n";
    table(out, e, 4);
    out += "\n\n";
  }
  out += "PROGRAM ALLOCATION\n\n";
  std::vector<std::string> e;
  for (const Symbol* s : program) {
    if (s->dummy) e.push_back("DUMMY " + pad8(s->name));
    else e.push_back(oct5(static_cast<std::uint32_t>(l.addr.at(s))) + " " + pad8(s->name));
  }
  table(out, e, 4);
  out += "\n";
  if (!sema.externals.empty()) {
    out += "SUBPROGRAMS REQUIRED\n\n";
    std::vector<std::string> x;
    for (const Symbol* s : sema.externals) x.push_back(pad8(s->name));
    table(out, x, 6);  // six names a line (golden S4, the memo's main program)
    out += "\n";
  }
  out += "THE END\n";
  return out;
}

}  // namespace sds::fortran
