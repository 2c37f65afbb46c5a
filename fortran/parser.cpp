// parser.cpp — phase 3 of the FORTRAN compiler: statements to the tree of ast.h.
//
//   "      DO 420, I=1,200" -> Stmt Do {do_end 420, do_var I, m1 1, m2 200}
//
// Known inaccuracies: as parser.h (tape statements not checked against the original).
#include "fortran/parser.h"

#include <cctype>
#include <optional>

#include "fortran/lexer.h"

namespace sds::fortran {

namespace {

std::string significant(const std::string& name) { return name.size() > 8 ? name.substr(0, 8) : name; }

struct Failure {};  // thrown after a diagnostic to abandon the current statement

class StmtParser {
 public:
  StmtParser(const Statement& st, Diagnostics& d) : st_(st), d_(d), q_(squeeze(st)) {}

  Stmt parse();

 private:
  const Statement& st_;
  Diagnostics& d_;
  Squeezed q_;
  std::vector<Token> toks_;
  std::size_t k_ = 0;

  [[noreturn]] void fail(SourcePos p, const std::string& msg) {
    d_.error(p, msg, st_.card_of(p));
    throw Failure{};
  }
  bool starts(const char* kw) const { return q_.s.rfind(kw, 0) == 0; }
  std::size_t len(const char* kw) const { return std::char_traits<char>::length(kw); }

  // token stream over q_.s[from, end)
  void lex(std::size_t from) {
    std::size_t before = d_.count();
    toks_ = tokenize(q_, from, q_.s.size(), d_, st_.card);
    k_ = 0;
    if (d_.count() != before) throw Failure{};
  }
  const Token& peek(std::size_t ahead = 0) const {
    return toks_[std::min(k_ + ahead, toks_.size() - 1)];
  }
  bool at(Tok t) const { return peek().kind == t; }
  Token take() {
    Token t = peek();
    if (k_ < toks_.size() - 1) ++k_;
    return t;
  }
  Token expect(Tok t, const char* what) {
    if (!at(t)) fail(peek().pos, std::string("expected ") + what + ", found " + describe(peek()));
    return take();
  }
  static std::string describe(const Token& t) {
    if (t.kind == Tok::Name || t.kind == Tok::Int || t.kind == Tok::Real) return "'" + t.text + "'";
    return tok_name(t.kind);
  }
  void expect_end() {
    if (!at(Tok::End)) fail(peek().pos, "unexpected " + describe(peek()) + " at the end of the statement");
  }
  int label_token(std::vector<int>& labels, std::vector<SourcePos>& where) {
    Token t = expect(Tok::Int, "a statement number");
    if (t.ivalue <= 0 || t.ivalue > 99999) fail(t.pos, "statement number must be 1 to 99999");
    labels.push_back(t.ivalue);
    where.push_back(t.pos);
    return t.ivalue;
  }

  // expressions (§3.4): + - at the lowest level, * /, then ** ; unary minus on a term
  ExprPtr expr();
  ExprPtr term();
  ExprPtr factor();
  ExprPtr primary();
  ExprPtr ref_or_const();
  void io_list(std::vector<IoItem>& items);
  IoItem io_item();

  // s[from..] as DOn[,]v=...: position of v, or npos
  std::size_t do_form() const;
  int top_level_equals() const;
};

int StmtParser::top_level_equals() const {
  int depth = 0;
  for (std::size_t i = 0; i < q_.s.size(); ++i) {
    char c = q_.s[i];
    if (c == '(') ++depth;
    else if (c == ')') --depth;
    else if (c == '=' && depth == 0) return static_cast<int>(i);
  }
  return -1;
}

std::size_t StmtParser::do_form() const {
  const std::string& s = q_.s;
  if (!starts("DO")) return std::string::npos;
  std::size_t i = 2;
  if (i >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i]))) return std::string::npos;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  if (i < s.size() && s[i] == ',') ++i;
  std::size_t v = i;
  if (v >= s.size() || !std::isalpha(static_cast<unsigned char>(s[v]))) return std::string::npos;
  std::size_t eq = s.find('=', v);
  if (eq == std::string::npos) return std::string::npos;
  // DO needs a comma after '=' at parenthesis depth 0 (DO10I=1.5 is an assignment)
  int depth = 0;
  for (std::size_t j = eq; j < s.size(); ++j) {
    if (s[j] == '(') ++depth;
    else if (s[j] == ')') --depth;
    else if (s[j] == ',' && depth == 0) return v;
  }
  return std::string::npos;
}

ExprPtr StmtParser::expr() {
  ExprPtr e;
  if (at(Tok::Plus) || at(Tok::Minus)) {
    Token sign = take();
    ExprPtr t = term();
    if (sign.kind == Tok::Minus) {
      auto n = std::make_unique<Expr>();
      n->kind = Expr::Kind::Neg;
      n->pos = sign.pos;
      n->lhs = std::move(t);
      e = std::move(n);
    } else {
      e = std::move(t);
    }
  } else {
    e = term();
  }
  while (at(Tok::Plus) || at(Tok::Minus)) {
    Token op = take();
    auto b = std::make_unique<Expr>();
    b->kind = Expr::Kind::Bin;
    b->op = op.kind == Tok::Plus ? '+' : '-';
    b->pos = op.pos;
    b->lhs = std::move(e);
    b->rhs = term();
    e = std::move(b);
  }
  return e;
}

ExprPtr StmtParser::term() {
  ExprPtr e = factor();
  while (at(Tok::Star) || at(Tok::Slash)) {
    Token op = take();
    auto b = std::make_unique<Expr>();
    b->kind = Expr::Kind::Bin;
    b->op = op.kind == Tok::Star ? '*' : '/';
    b->pos = op.pos;
    b->lhs = std::move(e);
    b->rhs = factor();
    e = std::move(b);
  }
  return e;
}

ExprPtr StmtParser::factor() {
  ExprPtr e = primary();
  if (at(Tok::Power)) {
    Token op = take();
    auto b = std::make_unique<Expr>();
    b->kind = Expr::Kind::Bin;
    b->op = '^';
    b->pos = op.pos;
    b->lhs = std::move(e);
    b->rhs = primary();
    if (at(Tok::Power)) fail(peek().pos, "A**B**C is ambiguous; write (A**B)**C or A**(B**C)");
    e = std::move(b);
  }
  return e;
}

ExprPtr StmtParser::primary() {
  if (at(Tok::LParen)) {
    take();
    ExprPtr e = expr();
    expect(Tok::RParen, "')'");
    e->paren = true;  // the code generator keeps a parenthesised operand whole
    return e;
  }
  if (at(Tok::Plus) || at(Tok::Minus))
    fail(peek().pos, "two operators in a row; put the signed operand in parentheses");
  return ref_or_const();
}

ExprPtr StmtParser::ref_or_const() {
  const Token& t = peek();
  auto e = std::make_unique<Expr>();
  e->pos = t.pos;
  e->text = t.text;
  if (t.kind == Tok::Int) {
    e->kind = Expr::Kind::Int;
    e->ival = t.ivalue;
    take();
    return e;
  }
  if (t.kind == Tok::Real) {
    e->kind = Expr::Kind::Real;
    e->rval = t.rvalue;
    take();
    return e;
  }
  if (t.kind != Tok::Name) fail(t.pos, "expected a name or a constant, found " + describe(t));
  e->kind = Expr::Kind::Ref;
  e->name = significant(t.text);
  take();
  if (at(Tok::LParen)) {
    take();
    e->has_args = true;
    e->args.push_back(expr());
    while (at(Tok::Comma)) {
      take();
      e->args.push_back(expr());
    }
    expect(Tok::RParen, "')' or ','");
  }
  return e;
}

IoItem StmtParser::io_item() {
  IoItem it;
  it.pos = peek().pos;
  if (at(Tok::LParen)) {
    // implied DO: ( items , v = m1 , m2 [, m3] )  — or a parenthesised list
    take();
    it.is_do = true;
    for (;;) {
      if (at(Tok::Name) && peek(1).kind == Tok::Equals) {
        it.var = ref_or_const();
        expect(Tok::Equals, "'='");
        it.m1 = ref_or_const();
        expect(Tok::Comma, "','");
        it.m2 = ref_or_const();
        if (at(Tok::Comma)) {
          take();
          it.m3 = ref_or_const();
        }
        expect(Tok::RParen, "')' closing the implied DO");
        return it;
      }
      IoItem sub = io_item();
      if (!sub.is_do && !sub.ref) {  // a plain parenthesised list inside: splice it
        for (auto& x : sub.items) it.items.push_back(std::move(x));
      } else {
        it.items.push_back(std::move(sub));
      }
      if (at(Tok::RParen)) {
        take();
        it.is_do = false;  // plain parenthesised list: splice its items
        return it;
      }
      expect(Tok::Comma, "','");
    }
  }
  it.ref = ref_or_const();
  return it;
}

void StmtParser::io_list(std::vector<IoItem>& items) {
  if (at(Tok::End)) return;
  for (;;) {
    IoItem it = io_item();
    if (!it.is_do && !it.ref) {
      for (auto& x : it.items) items.push_back(std::move(x));
    } else {
      items.push_back(std::move(it));
    }
    if (at(Tok::End)) return;
    expect(Tok::Comma, "',' between list items");
  }
}

Stmt StmtParser::parse() {
  Stmt out;
  out.label = st_.label;
  out.card = st_.card;
  out.pos = q_.at(0);
  const std::string& s = q_.s;
  using K = Stmt::Kind;
  if (s.empty()) fail({st_.line, 7}, "empty statement");

  // FORMAT is recognised first: its text may hold '=' and unbalanced parentheses.
  if (starts("FORMAT(") && s.back() == ')') {
    out.kind = K::Format;
    // the raw text from the '(' after FORMAT to the last ')', blanks kept (§3.5); a card
    // that is continued keeps its blanks up to column 72, as the card image has them
    std::string text;
    for (std::size_t c = 0; c < st_.cards.size(); ++c) {
      std::string body = st_.cards[c].second.size() > 6 ? st_.cards[c].second.substr(6) : std::string();
      if (c + 1 < st_.cards.size()) body.resize(66, ' ');
      text += body;
    }
    std::size_t letters = 0, i = 0;
    for (; i < text.size() && letters < 6; ++i)
      if (text[i] != ' ') ++letters;
    std::size_t open = text.find('(', i);
    std::size_t close = text.rfind(')');
    out.format_text = text.substr(open, close - open + 1);
    out.format_cards = static_cast<int>(st_.cards.size());
    if (out.label == 0) fail(out.pos, "FORMAT statement without a statement number");
    return out;
  }

  if (starts("FORMAT(") && out.label != 0 && top_level_equals() < 0)
    fail(q_.at(s.size() - 1), "FORMAT does not end with ')' (columns 73-80 are not read; continue on the next card)");

  int eq = top_level_equals();
  std::size_t dov = do_form();
  if (dov != std::string::npos) {
    out.kind = K::Do;
    std::size_t i = 2;
    int n = 0;
    while (std::isdigit(static_cast<unsigned char>(s[i]))) n = n * 10 + (s[i++] - '0');
    out.do_end = n;
    out.label_pos.push_back(q_.at(2));
    if (n == 0 || n > 99999) fail(q_.at(2), "DO needs a statement number 1 to 99999");
    lex(dov);
    out.do_var = ref_or_const();
    expect(Tok::Equals, "'='");
    out.m1 = ref_or_const();
    expect(Tok::Comma, "','");
    out.m2 = ref_or_const();
    if (at(Tok::Comma)) {
      take();
      out.m3 = ref_or_const();
    }
    expect_end();
    return out;
  }
  if (eq >= 0) {
    out.kind = K::Assign;
    lex(0);
    out.lhs = ref_or_const();
    if (out.lhs->kind != Expr::Kind::Ref) fail(out.lhs->pos, "the left side of '=' must be a variable");
    expect(Tok::Equals, "'=' after the variable");
    out.rhs = expr();
    expect_end();
    return out;
  }

  // Keyword statements. Longer keywords first where one is a prefix of another.
  if (starts("IFACCUMULATOROVERFLOW") || starts("IFQUOTIENTOVERFLOW") || starts("IFDIVIDECHECK") ||
      starts("IF(ACCUMULATOROVERFLOW") || starts("IF(QUOTIENTOVERFLOW") || starts("IF(DIVIDECHECK"))
    fail(out.pos, "SYNTAX: IF ACCUMULATOR OVERFLOW, IF QUOTIENT OVERFLOW and IF DIVIDE CHECK are not "
                  "part of SDS 900 FORTRAN II");
  if (starts("IF(SENSESWITCH") || starts("IF(SENSELIGHT")) {
    bool sw = starts("IF(SENSESWITCH");
    out.kind = sw ? K::IfSenseSwitch : K::IfSenseLight;
    lex(len(sw ? "IF(SENSESWITCH" : "IF(SENSELIGHT"));
    Token n = expect(Tok::Int, sw ? "the sense switch number" : "the sense light number");
    out.number = n.ivalue;
    if (sw && (n.ivalue < 1 || n.ivalue > 4))
      fail(n.pos, "the SDS 920 has sense (breakpoint) switches 1 to 4 only");
    if (!sw && (n.ivalue < 1 || n.ivalue > 24)) fail(n.pos, "IF (SENSE LIGHT n) needs n from 1 to 24");
    expect(Tok::RParen, "')'");
    label_token(out.labels, out.label_pos);
    expect(Tok::Comma, "','");
    label_token(out.labels, out.label_pos);
    expect_end();
    return out;
  }
  if (starts("IF(")) {
    out.kind = K::ArithIf;
    lex(2);
    expect(Tok::LParen, "'('");
    out.rhs = expr();
    expect(Tok::RParen, "')'");
    for (int j = 0; j < 3; ++j) {
      if (j) expect(Tok::Comma, "',' (IF needs three statement numbers)");
      label_token(out.labels, out.label_pos);
    }
    expect_end();
    return out;
  }
  if (starts("SENSELIGHT")) {
    out.kind = K::SenseLight;
    lex(len("SENSELIGHT"));
    Token n = expect(Tok::Int, "the sense light number");
    if (n.ivalue > 24) fail(n.pos, "SENSE LIGHT n needs n from 0 to 24");
    out.number = n.ivalue;
    expect_end();
    return out;
  }
  if (starts("GOTO")) {
    lex(4);
    if (at(Tok::Int)) {
      out.kind = K::Goto;
      label_token(out.labels, out.label_pos);
      expect_end();
      return out;
    }
    if (at(Tok::LParen)) {
      out.kind = K::ComputedGoto;
      take();
      label_token(out.labels, out.label_pos);
      while (at(Tok::Comma)) {
        take();
        label_token(out.labels, out.label_pos);
      }
      expect(Tok::RParen, "')' or ','");
      if (at(Tok::Comma)) take();  // the comma is optional (the memo's ACCEL has none)
      out.rhs = ref_or_const();
      if (out.rhs->kind != Expr::Kind::Ref || out.rhs->has_args)
        fail(out.rhs->pos, "computed GO TO needs an integer variable");
      expect_end();
      return out;
    }
    out.kind = K::AssignedGoto;
    out.rhs = ref_or_const();
    if (out.rhs->kind != Expr::Kind::Ref || out.rhs->has_args)
      fail(out.rhs->pos, "GO TO needs a statement number, a list or a variable");
    if (at(Tok::Comma)) {
      take();
      expect(Tok::LParen, "'('");
      label_token(out.labels, out.label_pos);
      while (at(Tok::Comma)) {
        take();
        label_token(out.labels, out.label_pos);
      }
      expect(Tok::RParen, "')'");
    }
    expect_end();
    return out;
  }
  if (starts("ASSIGN")) {
    out.kind = K::AssignLabel;
    std::size_t i = 6, j = i;
    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
    if (j == i || s.compare(j, 2, "TO") != 0) fail(q_.at(i), "expected ASSIGN n TO variable");
    int n = 0;
    for (std::size_t x = i; x < j; ++x) n = n * 10 + (s[x] - '0');
    out.labels.push_back(n);
    out.label_pos.push_back(q_.at(i));
    lex(j + 2);
    out.rhs = ref_or_const();
    if (out.rhs->kind != Expr::Kind::Ref || out.rhs->has_args)
      fail(out.rhs->pos, "ASSIGN needs a simple variable");
    expect_end();
    return out;
  }
  if (s == "CONTINUE") { out.kind = K::Continue; return out; }
  if (s == "RETURN") { out.kind = K::Return; return out; }
  if (s == "END") { out.kind = K::End; return out; }
  if (starts("PAUSE") || starts("STOP")) {
    bool pause = starts("PAUSE");
    out.kind = pause ? K::Pause : K::Stop;
    lex(pause ? 5 : 4);
    if (at(Tok::Int)) {
      Token n = take();
      out.number = n.ivalue;
      // PAUSE n puts n in the 14-bit address of the NOP after the HLT (fortran2.md §3.7)
      if (pause && n.ivalue > 037777) fail(n.pos, "PAUSE number must be 0 to 16383 (the NOP's address field)");
    }
    expect_end();
    return out;
  }
  if (starts("DIMENSION")) {
    out.kind = K::Dimension;
    lex(9);
    for (;;) {
      Token n = expect(Tok::Name, "an array name");
      Stmt::ArrayDecl a{significant(n.text), {}, n.pos};
      expect(Tok::LParen, "'(' and the dimensions");
      for (;;) {
        Token d = expect(Tok::Int, "an integer constant dimension");
        if (d.ivalue < 1) fail(d.pos, "a dimension must be at least 1");
        a.dims.push_back(d.ivalue);
        if (!at(Tok::Comma)) break;
        take();
      }
      expect(Tok::RParen, "')'");
      if (a.dims.size() > 3) fail(a.pos, "an array has at most three subscripts");
      out.arrays.push_back(std::move(a));
      if (at(Tok::End)) break;
      expect(Tok::Comma, "','");
    }
    return out;
  }
  if (starts("COMMON")) {
    out.kind = K::Common;
    lex(6);
    for (;;) {
      Token n = expect(Tok::Name, "a variable name");
      if (at(Tok::LParen))
        fail(peek().pos, "SYNTAX: dimensions are not allowed in COMMON; give them in DIMENSION");
      out.names.push_back({significant(n.text), n.pos});
      if (at(Tok::End)) break;
      expect(Tok::Comma, "','");
    }
    return out;
  }
  if (starts("EQUIVALENCE")) {
    out.kind = K::Equivalence;
    lex(11);
    for (;;) {
      expect(Tok::LParen, "'(' starting an equivalence group");
      std::vector<ExprPtr> g;
      g.push_back(ref_or_const());
      while (at(Tok::Comma)) {
        take();
        g.push_back(ref_or_const());
      }
      expect(Tok::RParen, "')'");
      for (auto& e : g)
        if (e->kind != Expr::Kind::Ref) fail(e->pos, "EQUIVALENCE lists variables");
      if (g.size() < 2) fail(g[0]->pos, "an equivalence group needs two names");
      out.groups.push_back(std::move(g));
      if (at(Tok::End)) break;
      expect(Tok::Comma, "','");
    }
    return out;
  }
  if (starts("FREQUENCY")) { out.kind = K::Frequency; return out; }  // accepted, ignored
  if (starts("SUBROUTINE") || starts("FUNCTION")) {
    bool sub = starts("SUBROUTINE");
    out.kind = sub ? K::Subroutine : K::Function;
    lex(sub ? 10 : 8);
    Token n = expect(Tok::Name, "the subprogram name");
    out.name = significant(n.text);
    out.name_pos = n.pos;
    if (at(Tok::LParen)) {
      take();
      for (;;) {
        Token p = expect(Tok::Name, "a dummy argument name");
        out.params.push_back({significant(p.text), p.pos});
        if (!at(Tok::Comma)) break;
        take();
      }
      expect(Tok::RParen, "')'");
    }
    if (!sub && out.params.empty()) fail(n.pos, "a FUNCTION needs at least one argument");
    expect_end();
    return out;
  }
  if (starts("CALL")) {
    out.kind = K::Call;
    lex(4);
    Token n = expect(Tok::Name, "the subroutine name");
    out.name = significant(n.text);
    out.name_pos = n.pos;
    if (at(Tok::LParen)) {
      take();
      out.args.push_back(expr());
      while (at(Tok::Comma)) {
        take();
        out.args.push_back(expr());
      }
      expect(Tok::RParen, "')'");
    }
    expect_end();
    return out;
  }
  if (starts("REWIND") || starts("BACKSPACE") || starts("ENDFILE")) {
    out.kind = starts("REWIND") ? K::Rewind : starts("BACKSPACE") ? K::Backspace : K::EndFile;
    lex(starts("REWIND") ? 6 : starts("BACKSPACE") ? 9 : 7);
    out.rhs = ref_or_const();
    if (out.rhs->has_args) fail(out.rhs->pos, "the tape unit is a constant or a variable");
    expect_end();
    return out;
  }
  // I/O statements: keyword, [unit,] [format,] list (§3.3, §3.6)
  struct IoWord { const char* kw; IoKind kind; bool unit; bool format; };
  static const IoWord kIo[] = {
      {"READINPUTTAPE", IoKind::ReadInputTape, true, true},
      {"WRITEOUTPUTTAPE", IoKind::WriteOutputTape, true, true},
      {"READTAPE", IoKind::ReadTape, true, false},
      {"WRITETAPE", IoKind::WriteTape, true, false},
      {"ACCEPTTAPE", IoKind::AcceptTape, false, true},
      {"PUNCHTAPE", IoKind::PunchTape, false, true},
      {"ACCEPT", IoKind::Accept, false, true},
      {"PUNCH", IoKind::Punch, false, true},
      {"PRINT", IoKind::Print, false, true},
      {"TYPE", IoKind::Type, false, true},
      {"READ", IoKind::Read, false, true},
  };
  for (const IoWord& w : kIo) {
    if (!starts(w.kw)) continue;
    out.kind = K::Io;
    out.io = w.kind;
    lex(len(w.kw));
    if (w.unit) {
      out.rhs = ref_or_const();
      if (out.rhs->has_args) fail(out.rhs->pos, "the tape unit is a constant or a variable");
      if (w.format || !at(Tok::End)) expect(Tok::Comma, "','");
    }
    if (w.format) {
      out.format_pos = peek().pos;
      std::vector<int> l;
      std::vector<SourcePos> p;
      out.format_label = label_token(l, p);
      if (!at(Tok::End)) expect(Tok::Comma, "',' before the list");
    }
    io_list(out.items);
    expect_end();
    return out;
  }
  fail(out.pos, "SYNTAX: not a FORTRAN II statement");
}

}  // namespace

UnitAst parse_unit(const UnitCards& unit, Diagnostics& diags) {
  UnitAst ast;
  bool first = true;
  for (const Statement& st : unit.statements) {
    StmtParser p(st, diags);
    try {
      Stmt s = p.parse();
      if (s.kind == Stmt::Kind::Subroutine || s.kind == Stmt::Kind::Function) {
        if (!first) {
          diags.error(s.pos, s.kind == Stmt::Kind::Subroutine ? "SUBROUTINE must be the first statement"
                                                              : "FUNCTION must be the first statement",
                      st.card);
          continue;
        }
        ast.kind = s.kind == Stmt::Kind::Subroutine ? UnitAst::Kind::Subroutine : UnitAst::Kind::Function;
        ast.name = s.name;
      }
      ast.stmts.push_back(std::move(s));
    } catch (const Failure&) {
    }
    first = false;
  }
  return ast;
}

}  // namespace sds::fortran
