// parser.cpp — phase 3 of the FORTRAN compiler: statements to the tree of ast.h.
//
//   "      DO 420, I=1,200" -> Stmt Do {do_end 420, do_var I, m1 1, m2 200}
//
// Known inaccuracies: as parser.h (tape statements not checked against the original).
#include "fortran/parser.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <vector>

#include "fortran/lexer.h"
#include "loader/charset.h"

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

  // the statement forms (a table: forms()), one function each
  struct Form;
  static const std::vector<Form>& forms();
  bool matches(const Form& f, int label) const;
  void format_stmt(Stmt& out, const Form& f);
  void format_unclosed(Stmt& out, const Form& f);
  void do_stmt(Stmt& out, const Form& f);
  void assignment(Stmt& out, const Form& f);
  void machine_if(Stmt& out, const Form& f);
  void if_sense(Stmt& out, const Form& f);
  void arithmetic_if(Stmt& out, const Form& f);
  void sense_light(Stmt& out, const Form& f);
  void go_to(Stmt& out, const Form& f);
  void assign_label(Stmt& out, const Form& f);
  void keyword_only(Stmt& out, const Form& f);
  void pause_stop(Stmt& out, const Form& f);
  void dimension(Stmt& out, const Form& f);
  void common(Stmt& out, const Form& f);
  void equivalence(Stmt& out, const Form& f);
  void frequency(Stmt& out, const Form& f);
  void subprogram(Stmt& out, const Form& f);
  void call(Stmt& out, const Form& f);
  void tape_control(Stmt& out, const Form& f);
  void io(Stmt& out, const Form& f);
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

// ---------------------------------------------------------------- statement forms
// One function per statement. A form is recognised by its keyword at the start of the
// squeezed text (blanks out), or by its shape (FORMAT, DO, the assignment); the table is
// searched in order, longer keywords before the ones they start with.

struct StmtParser::Form {
  const char* keyword;
  void (StmtParser::*parse)(Stmt&, const Form&);
  enum class Match { Prefix, Exact, Format, FormatUnclosed, Do, Assignment } match = Match::Prefix;
  IoKind io = IoKind::Read;  // the I/O forms: which, with a unit, with a FORMAT
  bool unit = false, format = false;
};

const std::vector<StmtParser::Form>& StmtParser::forms() {
  using M = Form::Match;
  using P = StmtParser;
  static const std::vector<Form> kForms = {
      {"FORMAT(", &P::format_stmt, M::Format},  // first: its text may hold '=' and parentheses
      {"FORMAT(", &P::format_unclosed, M::FormatUnclosed},
      {"DO", &P::do_stmt, M::Do},
      {"", &P::assignment, M::Assignment},
      {"IFACCUMULATOROVERFLOW", &P::machine_if},
      {"IFQUOTIENTOVERFLOW", &P::machine_if},
      {"IFDIVIDECHECK", &P::machine_if},
      {"IF(ACCUMULATOROVERFLOW", &P::machine_if},
      {"IF(QUOTIENTOVERFLOW", &P::machine_if},
      {"IF(DIVIDECHECK", &P::machine_if},
      {"IF(SENSESWITCH", &P::if_sense},
      {"IF(SENSELIGHT", &P::if_sense},
      {"IF(", &P::arithmetic_if},
      {"SENSELIGHT", &P::sense_light},
      {"GOTO", &P::go_to},
      {"ASSIGN", &P::assign_label},
      {"CONTINUE", &P::keyword_only, M::Exact},
      {"RETURN", &P::keyword_only, M::Exact},
      {"END", &P::keyword_only, M::Exact},
      {"PAUSE", &P::pause_stop},
      {"STOP", &P::pause_stop},
      {"DIMENSION", &P::dimension},
      {"COMMON", &P::common},
      {"EQUIVALENCE", &P::equivalence},
      {"FREQUENCY", &P::frequency},
      {"SUBROUTINE", &P::subprogram},
      {"FUNCTION", &P::subprogram},
      {"CALL", &P::call},
      {"REWIND", &P::tape_control},
      {"BACKSPACE", &P::tape_control},
      {"ENDFILE", &P::tape_control},
      // I/O: keyword, [unit,] [format,] list (§3.3, §3.6)
      {"READINPUTTAPE", &P::io, M::Prefix, IoKind::ReadInputTape, true, true},
      {"WRITEOUTPUTTAPE", &P::io, M::Prefix, IoKind::WriteOutputTape, true, true},
      {"READTAPE", &P::io, M::Prefix, IoKind::ReadTape, true, false},
      {"WRITETAPE", &P::io, M::Prefix, IoKind::WriteTape, true, false},
      {"ACCEPTTAPE", &P::io, M::Prefix, IoKind::AcceptTape, false, true},
      {"PUNCHTAPE", &P::io, M::Prefix, IoKind::PunchTape, false, true},
      {"ACCEPT", &P::io, M::Prefix, IoKind::Accept, false, true},
      {"PUNCH", &P::io, M::Prefix, IoKind::Punch, false, true},
      {"PRINT", &P::io, M::Prefix, IoKind::Print, false, true},
      {"TYPE", &P::io, M::Prefix, IoKind::Type, false, true},
      {"READ", &P::io, M::Prefix, IoKind::Read, false, true},
  };
  return kForms;
}

bool StmtParser::matches(const Form& f, int label) const {
  using M = Form::Match;
  switch (f.match) {
    case M::Prefix: return starts(f.keyword);
    case M::Exact: return q_.s == f.keyword;
    case M::Format: return starts(f.keyword) && q_.s.back() == ')';
    case M::FormatUnclosed: return starts(f.keyword) && label != 0 && top_level_equals() < 0;
    case M::Do: return do_form() != std::string::npos;
    case M::Assignment: return top_level_equals() >= 0;
  }
  return false;
}

Stmt StmtParser::parse() {
  Stmt out;
  out.label = st_.label;
  out.card = st_.card;
  out.pos = q_.at(0);
  if (q_.s.empty()) fail({st_.line, 7}, "empty statement");
  for (const Form& f : forms())
    if (matches(f, out.label)) {
      (this->*f.parse)(out, f);
      return out;
    }
  fail(out.pos, "SYNTAX: not a FORTRAN II statement");
}

// The ')' that closes the FORMAT's '(' at `open`, counting parentheses outside nH fields
// (without one, the last ')'). The original sizes the FORMAT's text area from it but stores
// the characters up to the last ')': a card that breaks an nH field at column 72 counts
// that column's blank, so 6HL, / C(L)) is 6HL, C(L, the closing ')' and one ')' more,
// kept where the area has room for it.
std::size_t format_close(const std::string& text, std::size_t open) {
  int depth = 0;
  for (std::size_t k = open; k < text.size(); ++k) {
    const char c = text[k];
    if (c == '(') ++depth;
    if (c == ')' && --depth == 0) return k;
    const char before = k > open ? text[k - 1] : '(';
    if (std::isdigit(static_cast<unsigned char>(c)) && !std::isalnum(static_cast<unsigned char>(before)) && before != '.') {
      std::size_t j = k, n = 0;
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) n = std::min<std::size_t>(n * 10 + static_cast<std::size_t>(text[j++] - '0'), text.size());
      if (j < text.size() && text[j] == 'H') k = std::min(j + n, text.size() - 1);
      else k = j - 1;
    }
  }
  return text.rfind(')');
}

// n FORMAT (specifications)
void StmtParser::format_stmt(Stmt& out, const Form&) {
  out.kind = Stmt::Kind::Format;
  // the raw text from the '(' after FORMAT to the last ')', blanks kept (§3.5); a card
  // that is continued keeps its blanks up to column 72, as the card image has them
  std::string text;
  std::vector<SourcePos> where;  // each character's card and column
  for (std::size_t c = 0; c < st_.cards.size(); ++c) {
    std::string body = st_.cards[c].second.size() > 6 ? st_.cards[c].second.substr(6) : std::string();
    if (c + 1 < st_.cards.size()) body.resize(66, ' ');
    for (std::size_t j = 0; j < body.size(); ++j) where.push_back({st_.cards[c].first, static_cast<int>(7 + j)});
    text += body;
  }
  std::size_t letters = 0, i = 0;
  for (; i < text.size() && letters < 6; ++i)
    if (text[i] != ' ') ++letters;
  std::size_t open = text.find('(', i);
  std::size_t close = text.rfind(')');
  out.format_text = text.substr(open, close - open + 1);
  const std::size_t closing = format_close(text, open);
  out.format_span = closing - open + 1;
  out.format_cards = static_cast<int>(std::min<std::size_t>(closing / 66, st_.cards.size() - 1)) + 1;
  // The FORMAT's text goes into the object as SDS characters: one with no SDS code
  // (a lower-case letter, '~', '{') is the user's mistake on this card.
  for (std::size_t k = open; k <= close; ++k)
    if (text[k] != ' ' && text[k] != '(' && text[k] != ')' && !loader::to_sds(text[k]))
      fail(where[k], std::string("character '") + text[k] + "' has no SDS code (the 920 cannot print it)");
  if (out.label == 0) fail(out.pos, "FORMAT statement without a statement number");
}

// n FORMAT (specifications   -- without its closing ')'
void StmtParser::format_unclosed(Stmt&, const Form&) {
  fail(q_.at(q_.s.size() - 1), "FORMAT does not end with ')' (columns 73-80 are not read; continue on the next card)");
}

// DO n i = m1, m2 [, m3]
void StmtParser::do_stmt(Stmt& out, const Form&) {
  const std::string& s = q_.s;
  out.kind = Stmt::Kind::Do;
  std::size_t i = 2;
  int n = 0;
  while (std::isdigit(static_cast<unsigned char>(s[i]))) n = std::min(n * 10 + (s[i++] - '0'), 1000000);  // > 99999: refused
  out.do_end = n;
  out.label_pos.push_back(q_.at(2));
  if (n == 0 || n > 99999) fail(q_.at(2), "DO needs a statement number 1 to 99999");
  lex(do_form());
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
}

// v = e   (a statement function f(a, b) = e when f is not an array: sema.cpp decides)
void StmtParser::assignment(Stmt& out, const Form&) {
  out.kind = Stmt::Kind::Assign;
  lex(0);
  out.lhs = ref_or_const();
  if (out.lhs->kind != Expr::Kind::Ref) fail(out.lhs->pos, "the left side of '=' must be a variable");
  expect(Tok::Equals, "'=' after the variable");
  out.rhs = expr();
  expect_end();
}

// IF ACCUMULATOR OVERFLOW n1, n2 (and QUOTIENT OVERFLOW, DIVIDE CHECK): not this machine's
void StmtParser::machine_if(Stmt& out, const Form&) {
  fail(out.pos, "SYNTAX: IF ACCUMULATOR OVERFLOW, IF QUOTIENT OVERFLOW and IF DIVIDE CHECK are not "
                "part of SDS 900 FORTRAN II");
}

// IF (SENSE SWITCH i) n1, n2      IF (SENSE LIGHT i) n1, n2
void StmtParser::if_sense(Stmt& out, const Form& f) {
  const bool sw = starts("IF(SENSESWITCH");
  out.kind = sw ? Stmt::Kind::IfSenseSwitch : Stmt::Kind::IfSenseLight;
  lex(len(f.keyword));
  Token n = expect(Tok::Int, sw ? "the sense switch number" : "the sense light number");
  out.number = n.ivalue;
  if (sw && (n.ivalue < 1 || n.ivalue > 4)) fail(n.pos, "the SDS 920 has sense (breakpoint) switches 1 to 4 only");
  if (!sw && (n.ivalue < 1 || n.ivalue > 24)) fail(n.pos, "IF (SENSE LIGHT n) needs n from 1 to 24");
  expect(Tok::RParen, "')'");
  label_token(out.labels, out.label_pos);
  expect(Tok::Comma, "','");
  label_token(out.labels, out.label_pos);
  expect_end();
}

// IF (e) n1, n2, n3
void StmtParser::arithmetic_if(Stmt& out, const Form&) {
  out.kind = Stmt::Kind::ArithIf;
  lex(2);
  expect(Tok::LParen, "'('");
  out.rhs = expr();
  expect(Tok::RParen, "')'");
  for (int j = 0; j < 3; ++j) {
    if (j) expect(Tok::Comma, "',' (IF needs three statement numbers)");
    label_token(out.labels, out.label_pos);
  }
  expect_end();
}

// SENSE LIGHT i
void StmtParser::sense_light(Stmt& out, const Form& f) {
  out.kind = Stmt::Kind::SenseLight;
  lex(len(f.keyword));
  Token n = expect(Tok::Int, "the sense light number");
  if (n.ivalue > 24) fail(n.pos, "SENSE LIGHT n needs n from 0 to 24");
  out.number = n.ivalue;
  expect_end();
}

// GO TO n      GO TO (n1, n2, ..., nm), i      GO TO i, (n1, n2, ..., nm)
void StmtParser::go_to(Stmt& out, const Form&) {
  lex(4);
  if (at(Tok::Int)) {
    out.kind = Stmt::Kind::Goto;
    label_token(out.labels, out.label_pos);
    expect_end();
    return;
  }
  if (at(Tok::LParen)) {
    out.kind = Stmt::Kind::ComputedGoto;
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
    return;
  }
  out.kind = Stmt::Kind::AssignedGoto;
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
}

// ASSIGN n TO i
void StmtParser::assign_label(Stmt& out, const Form&) {
  const std::string& s = q_.s;
  out.kind = Stmt::Kind::AssignLabel;
  std::size_t i = 6, j = i;
  while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
  if (j == i || s.compare(j, 2, "TO") != 0) fail(q_.at(i), "expected ASSIGN n TO variable");
  int n = 0;
  for (std::size_t x = i; x < j; ++x) n = std::min(n * 10 + (s[x] - '0'), 1000000);
  if (n == 0 || n > 99999) fail(q_.at(i), "ASSIGN needs a statement number 1 to 99999");
  out.labels.push_back(n);
  out.label_pos.push_back(q_.at(i));
  lex(j + 2);
  out.rhs = ref_or_const();
  if (out.rhs->kind != Expr::Kind::Ref || out.rhs->has_args) fail(out.rhs->pos, "ASSIGN needs a simple variable");
  expect_end();
}

// CONTINUE      RETURN      END
void StmtParser::keyword_only(Stmt& out, const Form& f) {
  const std::string k = f.keyword;
  out.kind = k == "CONTINUE" ? Stmt::Kind::Continue : k == "RETURN" ? Stmt::Kind::Return : Stmt::Kind::End;
}

// PAUSE [n]      STOP [n]
void StmtParser::pause_stop(Stmt& out, const Form& f) {
  const bool pause = starts("PAUSE");
  out.kind = pause ? Stmt::Kind::Pause : Stmt::Kind::Stop;
  lex(len(f.keyword));
  if (at(Tok::Int)) {
    Token n = take();
    out.number = n.ivalue;
    // PAUSE n puts n in the 14-bit address of the NOP after the HLT (fortran2.md §3.7)
    if (pause && n.ivalue > 037777) fail(n.pos, "PAUSE number must be 0 to 16383 (the NOP's address field)");
  }
  expect_end();
}

// DIMENSION a(d1[, d2[, d3]]), b(...), ...
void StmtParser::dimension(Stmt& out, const Form& f) {
  out.kind = Stmt::Kind::Dimension;
  lex(len(f.keyword));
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
}

// COMMON a, b, c, ...
void StmtParser::common(Stmt& out, const Form& f) {
  out.kind = Stmt::Kind::Common;
  lex(len(f.keyword));
  for (;;) {
    Token n = expect(Tok::Name, "a variable name");
    if (at(Tok::LParen)) fail(peek().pos, "SYNTAX: dimensions are not allowed in COMMON; give them in DIMENSION");
    out.names.push_back({significant(n.text), n.pos});
    if (at(Tok::End)) break;
    expect(Tok::Comma, "','");
  }
}

// EQUIVALENCE (a, b(k), ...), (c, d, ...), ...
void StmtParser::equivalence(Stmt& out, const Form& f) {
  out.kind = Stmt::Kind::Equivalence;
  lex(len(f.keyword));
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
}

// FREQUENCY n (i, j, k), ...   (accepted, ignored)
void StmtParser::frequency(Stmt& out, const Form&) { out.kind = Stmt::Kind::Frequency; }

// SUBROUTINE s [(a, b, ...)]      FUNCTION f (a, b, ...)
void StmtParser::subprogram(Stmt& out, const Form& f) {
  const bool sub = starts("SUBROUTINE");
  out.kind = sub ? Stmt::Kind::Subroutine : Stmt::Kind::Function;
  lex(len(f.keyword));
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
}

// CALL s [(e1, e2, ...)]
void StmtParser::call(Stmt& out, const Form& f) {
  out.kind = Stmt::Kind::Call;
  lex(len(f.keyword));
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
}

// REWIND i      BACKSPACE i      END FILE i
void StmtParser::tape_control(Stmt& out, const Form& f) {
  const std::string k = f.keyword;
  out.kind = k == "REWIND" ? Stmt::Kind::Rewind : k == "BACKSPACE" ? Stmt::Kind::Backspace : Stmt::Kind::EndFile;
  lex(len(f.keyword));
  out.rhs = ref_or_const();
  if (out.rhs->has_args) fail(out.rhs->pos, "the tape unit is a constant or a variable");
  expect_end();
}

// READ n, list   PUNCH n, list   PRINT n, list   TYPE n, list   ACCEPT n, list
// ACCEPT TAPE n, list   PUNCH TAPE n, list   READ INPUT TAPE i, n, list
// WRITE OUTPUT TAPE i, n, list   READ TAPE i, list   WRITE TAPE i, list
void StmtParser::io(Stmt& out, const Form& w) {
  out.kind = Stmt::Kind::Io;
  out.io = w.io;
  lex(len(w.keyword));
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
