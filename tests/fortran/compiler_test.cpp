// compiler_test.cpp — the FORTRAN II compiler, phase by phase, against the original's
// goldens, and over the one-feature corpus in corpus/*.f.
//
//   ctest -R Fortran     (the golden tests read ../shared/sds-software: tests/common/shared.h)
//
// Golden allocation tests parse the original compiler's typewriter output (golden S1, S2,
// S4 typewriter.txt) at run time and compare it with our listing of the same sources.
// Known inaccuracies: the corpus' expected outputs (corpus/*.out) are checked here only
// for presence; tests/fortran/runtime_io_test.cpp runs them on the emulator.
#include <gtest/gtest.h>
#include "tests/common/shared.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "fortran/cards.h"
#include "fortran/codegen.h"
#include "fortran/compiler.h"
#include "fortran/lexer.h"
#include "fortran/parser.h"
#include "fortran/runtime_abi.h"
#include "fortran/sema.h"
#include "loader/assembler.h"

namespace fs = std::filesystem;
using namespace sds::fortran;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CompileResult must_compile(const std::string& src, const std::string& name = "t.f") {
  CompileResult r = compile(src, name);
  EXPECT_TRUE(r.ok()) << r.diagnostics.format();
  return r;
}

// "      X" — a statement card
std::string deck(std::initializer_list<const char*> lines) {
  std::string s;
  for (const char* l : lines) s += std::string(l) + "\n";
  return s;
}

// the generated instruction lines "OP OPERAND" of a unit, without labels and comments
std::vector<std::string> code_of(const std::string& assembly) {
  std::vector<std::string> out;
  std::istringstream in(assembly);
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 10) continue;
    std::istringstream f(line.substr(9));
    std::string op, operand;
    f >> op;
    if (op == "EQU" || op == "POPD" || op == "CEQU" || op == "REF" || op == "DEF" || op == "IDENT") continue;
    std::getline(f, operand);
    auto b = operand.find_first_not_of(' ');
    operand = b == std::string::npos ? "" : operand.substr(b);
    operand = operand.substr(0, operand.find(' '));
    out.push_back(operand.empty() ? op : op + " " + operand);
  }
  return out;
}

bool contains_sequence(const std::vector<std::string>& code, const std::vector<std::string>& seq) {
  for (std::size_t i = 0; i + seq.size() <= code.size(); ++i) {
    bool ok = true;
    for (std::size_t j = 0; j < seq.size() && ok; ++j) {
      const std::string& w = seq[j];  // "FLM ZZK*" matches any constant
      ok = w.back() == '*' && w.size() > 1 && w[w.size() - 2] != ' ' && w.find("* ") == std::string::npos &&
                   w.rfind("BRM*", 0) != 0
               ? code[i + j].rfind(w.substr(0, w.size() - 1), 0) == 0
               : code[i + j] == w;
    }
    if (ok) return true;
  }
  return false;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

}  // namespace

// ---------------------------------------------------------------- phase 1: cards

TEST(FortranCards, LabelContinuationCommentsAndIdentification) {
  Diagnostics d("c.f");
  std::string cont = "     1 0.5 * B/A";
  cont.resize(72, ' ');
  Deck k = read_cards("C COMMENT\n  15  R = 0.0 -\n" + cont + "XXXXXXXX\n      END\n", d);
  ASSERT_FALSE(d.any()) << d.format();
  ASSERT_EQ(k.units.size(), 1u);
  ASSERT_EQ(k.units[0].statements.size(), 2u);
  const Statement& s = k.units[0].statements[0];
  EXPECT_EQ(s.label, 15);
  EXPECT_EQ(squeeze(s).s, "R=0.0-0.5*B/A");  // columns 73-80 dropped, blanks squeezed
  EXPECT_EQ(k.units[0].cards.size(), 4u);     // the comment is listed too
  EXPECT_EQ(squeeze(s).pos[7].line, 3);       // '0' of 0.5 came from the continuation card
}

TEST(FortranCards, SplitsUnitsAtEndAndReportsMissingEnd) {
  Diagnostics d("c.f");
  Deck k = read_cards("      X = 1\n      END\n      SUBROUTINE S\n      RETURN\n", d);
  EXPECT_EQ(k.units.size(), 2u);
  ASSERT_EQ(d.count(), 1u);
  EXPECT_NE(d.list()[0].message.find("without an END"), std::string::npos);
  EXPECT_EQ(d.list()[0].pos.line, 4);
}

// The original compiler takes 9 continuation cards and types OVERFLOW at the 10th
// (sds920 fortran --digitek); ours says so at the 10th card's column 6, once.
TEST(FortranCards, AtMostNineContinuationCards) {
  auto deck = [](int continuations) {
    std::string src = "      X = 1.0\n";
    for (int i = 0; i < continuations; ++i) src += "     1+1.0\n";
    return src + "      END\n";
  };
  Diagnostics ok("c.f");
  read_cards(deck(9), ok);
  EXPECT_EQ(ok.count(), 0u);
  Diagnostics d("c.f");
  read_cards(deck(30), d);
  ASSERT_EQ(d.count(), 1u);
  EXPECT_NE(d.list()[0].message.find("more than 9 continuation cards"), std::string::npos);
  EXPECT_EQ(d.list()[0].pos.line, 11);
  EXPECT_EQ(d.list()[0].pos.col, 6);
}

// Parentheses 4,000 deep on 61 continuation cards: refused at the card limit, not a
// stack overflow in the recursive parser.
TEST(FortranCards, DeepNestingStopsAtTheCardLimit) {
  std::string src = "      X = " + std::string(60, '(') + "\n";
  for (int i = 0; i < 60; ++i) src += "     1" + std::string(66, '(') + "\n";
  src += "     11.0\n      END\n";
  CompileResult r = compile(src, "deep.f");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.diagnostics.format().find("more than 9 continuation cards"), std::string::npos);
}

TEST(FortranCards, BadLabelFieldIsLocated) {
  Diagnostics d("c.f");
  read_cards("  1A  X = 1\n      END\n", d);
  ASSERT_EQ(d.count(), 1u);
  EXPECT_EQ(d.list()[0].pos.col, 4);
}

// ---------------------------------------------------------------- phase 2: lexer

TEST(FortranLexer, ConstantsOperatorsAndNames) {
  Diagnostics d("l.f");
  Statement st;
  st.text = "Y = 1.E-5 + .5E+2 * A**2 - 25";
  for (std::size_t i = 0; i < st.text.size(); ++i) st.pos.push_back({1, static_cast<int>(i + 7)});
  Squeezed q = squeeze(st);
  auto t = tokenize(q, 0, q.s.size(), d, "");
  ASSERT_FALSE(d.any());
  std::vector<Tok> kinds;
  for (auto& x : t) kinds.push_back(x.kind);
  std::vector<Tok> want = {Tok::Name, Tok::Equals, Tok::Real, Tok::Plus, Tok::Real, Tok::Star, Tok::Name,
                           Tok::Power, Tok::Int, Tok::Minus, Tok::Int, Tok::End};
  EXPECT_EQ(kinds, want);
  EXPECT_DOUBLE_EQ(static_cast<double>(t[4].rvalue), 50.0);
  EXPECT_EQ(t[10].ivalue, 25);
  EXPECT_EQ(t[2].pos.col, 11);  // "1.E-5" starts in column 11
}

TEST(FortranLexer, IntegerTooLarge) {
  Diagnostics d("l.f");
  Statement st;
  st.text = "8388608";
  for (std::size_t i = 0; i < st.text.size(); ++i) st.pos.push_back({1, static_cast<int>(i + 7)});
  Squeezed q = squeeze(st);
  tokenize(q, 0, q.s.size(), d, "");
  EXPECT_TRUE(d.any());
}

// ---------------------------------------------------------------- phase 3: parser

namespace {
UnitAst parse_text(const std::string& src, Diagnostics& d) {
  Deck k = read_cards(src, d);
  return parse_unit(k.units.at(0), d);
}
}  // namespace

TEST(FortranParser, ClassifiesTheMemosStatements) {
  Diagnostics d("p.f");
  UnitAst a = parse_text(deck({"      GO TO (11,12,13) JB", "      IF (SENSE SWITCH 3) 146,148",
                               "      DO=PDEL*(CYD+YEXH)**G2", "      DO 420, I=1,200", "      DO10I=1.5",
                               "      IF(J-1)102,102,103", "      ASSIGN 60 TO M", "      SENSE LIGHT 0",
                               "      TYPE 538,X,Y,Z(2)", "      PAUSE 15", "      END"}),
                          d);
  ASSERT_FALSE(d.any()) << d.format();
  using K = Stmt::Kind;
  std::vector<K> kinds;
  for (auto& s : a.stmts) kinds.push_back(s.kind);
  std::vector<K> want = {K::ComputedGoto, K::IfSenseSwitch, K::Assign, K::Do, K::Assign, K::ArithIf,
                         K::AssignLabel, K::SenseLight, K::Io, K::Pause, K::End};
  EXPECT_EQ(kinds, want);
  EXPECT_EQ(a.stmts[0].labels, (std::vector<int>{11, 12, 13}));
  EXPECT_EQ(a.stmts[2].lhs->name, "DO");
  EXPECT_EQ(a.stmts[3].do_end, 420);
  EXPECT_EQ(a.stmts[4].lhs->name, "DO10I");
  EXPECT_EQ(a.stmts[9].number, 15);
  EXPECT_EQ(a.stmts[8].items.size(), 3u);
}

TEST(FortranParser, ImpliedDoAndFormatText) {
  Diagnostics d("p.f");
  UnitAst a = parse_text(deck({"      READ 10, N, (C(I), I = 1, N)", "   10 FORMAT(/$L,C(1)$ 3F12.5 )", "      END"}), d);
  ASSERT_FALSE(d.any()) << d.format();
  ASSERT_EQ(a.stmts[0].items.size(), 2u);
  EXPECT_TRUE(a.stmts[0].items[1].is_do);
  EXPECT_EQ(a.stmts[0].items[1].var->name, "I");
  EXPECT_EQ(a.stmts[1].format_text, "(/$L,C(1)$ 3F12.5 )");
}

TEST(FortranParser, ParenthesisedListsInsideAnImpliedDoAreSpliced) {
  // found by fuzzing: ((K(I)), I = 1, 4) once left an empty item behind
  auto r = must_compile(deck({"      DIMENSION K(4)", "      TYPE 10, ((K(I)), I = 1, 4)", "   10 FORMAT(4I5)",
                              "      END"}));
  EXPECT_NE(r.assembly.find("XIO"), std::string::npos);
}

TEST(FortranParser, OperatorPrecedence) {
  Diagnostics d("p.f");
  UnitAst a = parse_text(deck({"      X = -A + B*C**2/D", "      END"}), d);
  ASSERT_FALSE(d.any());
  const Expr& e = *a.stmts[0].rhs;  // (-A) + ((B*(C**2))/D)
  ASSERT_EQ(e.op, '+');
  EXPECT_EQ(e.lhs->kind, Expr::Kind::Neg);
  EXPECT_EQ(e.rhs->op, '/');
  EXPECT_EQ(e.rhs->lhs->op, '*');
  EXPECT_EQ(e.rhs->lhs->rhs->op, '^');
}

// ---------------------------------------------------------------- phase 4: sema

TEST(FortranSema, TypesCommonEquivalenceAndOrder) {
  Diagnostics d("s.f");
  UnitAst a = parse_text(deck({"      SUBROUTINE INTRKPMC(M,JB,JC,JD)", "      DIMENSION C(60),U(5),A(4)",
                               "      COMMON C,A", "      EQUIVALENCE (Y(1),C(8)),(H,C(26))",
                               "      DIMENSION Y(2)", "      L = IABS(M)", "      U(1) = H*Y(2)", "      RETURN",
                               "      END"}),
                          d);
  auto s = analyze(a, d);
  ASSERT_FALSE(d.any()) << d.format();
  EXPECT_EQ(s->find("C")->common_addr, 077610u);
  EXPECT_EQ(s->find("A")->common_addr, 077600u);
  EXPECT_EQ(s->find("H")->common_addr, 077672u);
  EXPECT_TRUE(s->find("Y")->in_common);
  EXPECT_EQ(s->find("L")->type, Type::Int);
  EXPECT_EQ(s->find("H")->type, Type::Real);
  ASSERT_EQ(s->externals.size(), 1u);
  EXPECT_EQ(s->externals[0]->name, "IABS");
  Layout l = layout(*s, 0);
  // TV(1), 4 dummy slots of 2 words, then U (10 words), then INTRKPMC, L
  EXPECT_EQ(l.addr.at(s->find("U")), 9);
  EXPECT_EQ(l.addr.at(s->find("INTRKPMC")), 19);
  EXPECT_EQ(l.addr.at(s->find("L")), 20);
}

TEST(FortranSema, StatementFunctionMustPrecedeExecutables) {
  Diagnostics d("s.f");
  UnitAst a = parse_text(deck({"      X = 1.", "      F(Q) = Q*Q", "      END"}), d);
  analyze(a, d);
  ASSERT_TRUE(d.any());
  EXPECT_NE(d.list()[0].message.find("SYNTAX"), std::string::npos);
}

// ---------------------------------------------------------------- phase 5: codegen

TEST(FortranCodegen, RealConstantsAsTheOriginalStoresThem) {
  // fortran2.md §4.2 table: (word n, word n+1) = (low, high)
  struct C { long double v; std::uint32_t lo, hi; };
  for (C c : {C{0.5L, 0, 020000000}, C{1.0L, 1, 020000000}, C{1.5L, 1, 030000000}, C{2.5L, 2, 024000000},
              C{50.0L, 6, 031000000}, C{2500.0L, 014, 023420000}, C{1.0E-5L, 010706760, 024761326}}) {
    std::uint32_t lo = 0, hi = 0;
    ASSERT_TRUE(real_words(c.v, lo, hi));
    EXPECT_EQ(lo, c.lo) << static_cast<double>(c.v);
    EXPECT_EQ(hi, c.hi) << static_cast<double>(c.v);
  }
}

TEST(FortranCodegen, StatementPatternsOfTheOriginal) {
  // fortran2.md §5.4
  auto r = must_compile(deck({"      DIMENSION A(5)", "      K = Y", "      A(I) = X*Y", "      Y = X + I*2.5/2.",
                              "      SENSE LIGHT 3", "      IF (SENSE SWITCH 1) 40,50", "   40 PAUSE 7",
                              "   50 GO TO (40,50),I", "      CALL SUB(X,A(2),I)", "      END"}));
  auto c = code_of(r.assembly);
  EXPECT_TRUE(contains_sequence(c, {"LDP Y", "XST K"})) << join(c);
  EXPECT_TRUE(contains_sequence(c, {"LDP X", "FLM Y", "LDX I", "STD A-2,2"})) << join(c);
  EXPECT_TRUE(contains_sequence(c, {"LTF I", "FLM ZZK*", "FLD ZZK*", "FLA X", "STD Y"})) << join(c);
  EXPECT_TRUE(contains_sequence(c, {"BRM* 0227"}));
  EXPECT_TRUE(contains_sequence(c, {"BRM* 0204", "BRU ZZL40", "BRU ZZL50"}));
  EXPECT_TRUE(contains_sequence(c, {"HLT", "NOP 7"}));
  EXPECT_TRUE(contains_sequence(c, {"LDA I", "BRM* 0206", "DATA 2", "BRU ZZL40", "BRU ZZL50"}));
  EXPECT_TRUE(contains_sequence(c, {"FFA X", "LDX ZZK*", "FNA A-2,2", "XNA I", "BRM* ZZBASE"})) << join(c);
  EXPECT_TRUE(contains_sequence(c, {"BRM* 0203"}));
  EXPECT_TRUE(std::regex_search(r.assembly, std::regex("\nFLA +POPD +0131")));
}

TEST(FortranCodegen, DoLoopAndIoList) {
  auto r = must_compile(deck({"      DIMENSION A(5)", "      DO 10 J=1,5", "   10 CONTINUE", "      TYPE 100,I,X,A",
                              "  100 FORMAT(I5,F10.4,5F6.2)", "      END"}));
  auto c = code_of(r.assembly);
  EXPECT_TRUE(contains_sequence(c, {"STA J", "BRU ZZG1", "MIN J"})) << join(c);
  EXPECT_TRUE(contains_sequence(c, {"ADD 024", "SKG J", "BRU ZZG3"})) << join(c);
  // the element count in the XNA's address field, as the original compiler punches it
  EXPECT_TRUE(contains_sequence(c, {"BRM* 0214", "DATA ZZL100", "XIO I", "FIO X", "LDX ZZK*", "FFA A-2,2", "XNA 5", "BRM* 0233"})) << join(c);
  EXPECT_TRUE(contains_sequence(c, {"BRM* 0233", "BRM* 0223"}));
  // FORMAT text inline with ( ) as [ ]
  EXPECT_NE(r.assembly.find("BCD    16,[I5,F10.4,5F6.2]"), std::string::npos) << r.assembly;
}

TEST(FortranCodegen, HeaderAndSizesOfTheGoldenHelpers) {
  // The original loader's map (golden S4): FMATH1 21 words, the driver main 20 words.
  SDS_REQUIRE_SHARED("sds-software/golden", "sds-software/programs", "sds-software/decks/fortran");
  const std::string shared = sds::test::shared_dir().string();
  auto fm = must_compile(slurp(shared + "/sds-software/programs/fmath1.f"));
  ASSERT_EQ(fm.units.size(), 1u);
  EXPECT_EQ(fm.units[0].words, 21);
  auto drv = must_compile(slurp(shared + "/sds-software/programs/drvmain.f"));
  EXPECT_EQ(drv.units[0].words, 20);
  EXPECT_NE(drv.assembly.find("BCD    8,$$$$$$$$"), std::string::npos);
}

// ---------------------------------------------------------------- golden allocations

namespace {

struct GoldenUnit {
  std::vector<std::string> common, program, subprograms;
};

std::vector<std::string> entries(const std::string& text) {
  std::vector<std::string> out;
  std::regex re("(\\d{5}|DUMMY) ([A-Z0-9$]+)");
  for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it)
    out.push_back((*it)[1].str() + " " + (*it)[2].str());
  return out;
}

// The original compiler's tables, unit by unit, from a typewriter capture.
std::vector<GoldenUnit> golden_units(const std::string& typewriter) {
  std::vector<GoldenUnit> out;
  std::size_t at = 0;
  for (;;) {
    std::size_t alloc = typewriter.find("PROGRAM ALLOCATION", at);
    if (alloc == std::string::npos) break;
    std::size_t unit_start = typewriter.rfind("COMPILER READY", alloc);
    std::size_t end = typewriter.find("THE END", alloc);
    GoldenUnit g;
    std::size_t common = typewriter.find("COMMON ALLOCATION", unit_start);
    if (common != std::string::npos && common < alloc) g.common = entries(typewriter.substr(common, alloc - common));
    std::size_t sub = typewriter.find("SUBPROGRAMS REQUIRED", alloc);
    std::size_t prog_end = (sub != std::string::npos && sub < end) ? sub : end;
    g.program = entries(typewriter.substr(alloc, prog_end - alloc));
    if (sub != std::string::npos && sub < end) {
      std::istringstream in(typewriter.substr(sub + 20, end - sub - 20));
      std::string w;
      while (in >> w) g.subprograms.push_back(w);
    }
    out.push_back(g);
    at = end;
  }
  return out;
}

GoldenUnit ours(const CompiledUnit& u) {
  GoldenUnit g;
  char b[16];
  for (const auto& e : u.common) {
    std::snprintf(b, sizeof b, "%05o", e.address);
    g.common.push_back(std::string(b) + " " + e.name);
  }
  for (const auto& e : u.program) {
    std::snprintf(b, sizeof b, "%05o", e.address);
    g.program.push_back((e.dummy ? std::string("DUMMY") : std::string(b)) + " " + e.name);
  }
  g.subprograms = u.subprograms;
  return g;
}

void expect_same(const GoldenUnit& want, const GoldenUnit& got, const std::string& what) {
  EXPECT_EQ(join(want.common), join(got.common)) << what << " COMMON ALLOCATION";
  EXPECT_EQ(join(want.program), join(got.program)) << what << " PROGRAM ALLOCATION";
  EXPECT_EQ(join(want.subprograms), join(got.subprograms)) << what << " SUBPROGRAMS REQUIRED";
}

}  // namespace

TEST(FortranGolden, S1FiiexampleAllocation) {
  SDS_REQUIRE_SHARED("sds-software/golden", "sds-software/programs", "sds-software/decks/fortran");
  const std::string shared = sds::test::shared_dir().string();
  auto g = golden_units(slurp(shared + "/sds-software/golden/S1-compile-fiiexample/typewriter.txt"));
  ASSERT_EQ(g.size(), 1u);
  auto r = must_compile(slurp(shared + "/sds-software/decks/fortran/fiiexample.f"));
  ASSERT_EQ(r.units.size(), 1u);
  expect_same(g[0], ours(r.units[0]), "fiiexample");
  EXPECT_EQ(g[0].program.size(), 9u);  // the parser of the golden found the table
}

TEST(FortranGolden, S2HelloAllocation) {
  SDS_REQUIRE_SHARED("sds-software/golden", "sds-software/programs", "sds-software/decks/fortran");
  const std::string shared = sds::test::shared_dir().string();
  auto g = golden_units(slurp(shared + "/sds-software/golden/S2-compile-hello/typewriter.txt"));
  ASSERT_EQ(g.size(), 1u);
  auto r = must_compile(slurp(shared + "/sds-software/decks/fortran/hello.f"));
  expect_same(g[0], ours(r.units[0]), "hello");
}

// "00126 INTRKPMC" -> "00120 INTRKPMC": addresses moved by `delta` words (DUMMY lines kept)
std::vector<std::string> shifted(const std::vector<std::string>& v, int delta) {
  std::vector<std::string> out;
  for (const std::string& e : v) {
    if (e.rfind("DUMMY", 0) == 0) {
      out.push_back(e);
      continue;
    }
    char b[16];
    std::snprintf(b, sizeof b, "%05o", static_cast<unsigned>(std::stoi(e.substr(0, 5), nullptr, 8) + delta));
    out.push_back(b + e.substr(5));
  }
  return out;
}

TEST(FortranGolden, S4MemoSubprogramsAndHelpers) {
  SDS_REQUIRE_SHARED("sds-software/golden", "sds-software/programs", "sds-software/decks/fortran");
  const std::string shared = sds::test::shared_dir().string();
  auto g = golden_units(slurp(shared + "/sds-software/golden/S4-intrkpmc-accel/typewriter.txt"));
  ASSERT_EQ(g.size(), 4u);
  const char* files[] = {"intrkpmc.f", "accel.f", "drvmain.f", "fmath1.f"};
  for (int i = 0; i < 4; ++i) {
    auto r = must_compile(slurp(shared + "/sds-software/programs/" + files[i]), files[i]);
    ASSERT_EQ(r.units.size(), 1u);
    expect_same(g[static_cast<std::size_t>(i)], ours(r.units[0]), files[i]);
  }
}

namespace {
// The original loader's map (golden S4/S3 typewriter): "NAME ENTRY ORIGIN LAST SIZE/10
// COMMON BASE" and, above each unit's line, its label map "=  label  address".
struct MapUnit { unsigned origin = 0, last = 0, base = 0; std::map<int, unsigned> labels; };
std::map<std::string, MapUnit> loader_map(const std::string& text) {
  std::map<std::string, MapUnit> out;
  std::map<int, unsigned> pending;
  std::istringstream in(text);
  std::string line;
  std::regex lab("^=\\s+(\\d+)\\s+([0-7]{5})\\s*$");
  std::regex unit("^([A-Z0-9$]{1,8})\\s+([0-7]{5})\\s+([0-7]{5})\\s+([0-7]{5})\\s+\\d+(\\s+[0-7]{5})?\\s+([0-7]{5})\\s*$");
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, lab)) {
      pending[std::stoi(m[1])] = static_cast<unsigned>(std::stoul(m[2], nullptr, 8));
    } else if (std::regex_match(line, m, unit)) {
      MapUnit u;
      u.origin = static_cast<unsigned>(std::stoul(m[3], nullptr, 8));
      u.last = static_cast<unsigned>(std::stoul(m[4], nullptr, 8));
      u.base = static_cast<unsigned>(std::stoul(m[6], nullptr, 8));
      u.labels = pending;
      pending.clear();
      out[m[1]] = u;
    }
  }
  return out;
}

void expect_map(const MapUnit& want, const CompiledUnit& got, const std::string& what) {
  EXPECT_EQ(static_cast<unsigned>(got.words), want.last - want.origin + 1) << what << " size";
  EXPECT_EQ(static_cast<unsigned>(got.code_words), want.base - want.origin) << what << " BASE - ORIGIN";
  for (const auto& [label, addr] : want.labels) {
    auto it = got.labels.find(label);
    ASSERT_NE(it, got.labels.end()) << what << " label " << label;
    EXPECT_EQ(static_cast<unsigned>(it->second), addr - want.origin) << what << " label " << label;
  }
}
}  // namespace

TEST(FortranGolden, S4UnitSizesAndLabelAddressesAsTheOriginalLoaderMap) {
  SDS_REQUIRE_SHARED("sds-software/golden", "sds-software/programs", "sds-software/decks/fortran");
  const std::string shared = sds::test::shared_dir().string();
  auto map = loader_map(slurp(shared + "/sds-software/golden/S4-intrkpmc-accel/typewriter.txt"));
  ASSERT_EQ(map.count("INTRKPMC"), 1u);
  ASSERT_EQ(map.count("ACCEL"), 1u);
  EXPECT_EQ(map["INTRKPMC"].labels.size(), 11u);
  auto intr = must_compile(slurp(shared + "/sds-software/programs/intrkpmc.f"));
  auto acc = must_compile(slurp(shared + "/sds-software/programs/accel.f"));
  auto drv = must_compile(slurp(shared + "/sds-software/programs/drvmain.f"));
  auto fm = must_compile(slurp(shared + "/sds-software/programs/fmath1.f"));
  expect_map(map["INTRKPMC"], intr.units[0], "INTRKPMC");
  expect_map(map["ACCEL"], acc.units[0], "ACCEL");
  expect_map(map["$$$$$$$$"], drv.units[0], "driver");
  expect_map(map["FMATH1"], fm.units[0], "FMATH1");
  EXPECT_EQ(intr.units[0].words, 465);  // the memo's map (fortran2.md §1)
  EXPECT_EQ(acc.units[0].words, 151);
}

namespace {
// "=  nnnn  card" lines of the original compiler's typeout, one vector per unit (the
// loader's "=  label  address" lines of the same capture come after LOAD MAIN PROGRAM)
std::vector<std::vector<std::string>> golden_cards(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(text.substr(0, text.find("LOAD MAIN PROGRAM")));
  std::string line;
  bool open = false;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (line.rfind("=", 0) != 0) {
      if (line.find("ALLOCATION") != std::string::npos) open = false;
      continue;
    }
    if (!open) out.emplace_back();
    open = true;
    out.back().push_back(line);
  }
  return out;
}
std::vector<std::string> our_cards(const std::string& listing) {
  std::vector<std::string> out;
  std::istringstream in(listing);
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (line.rfind("=", 0) == 0) out.push_back(line);
  }
  return out;
}
}  // namespace

TEST(FortranGolden, CardListingIsTheOriginalsLineForLine) {
  SDS_REQUIRE_SHARED("sds-software/golden", "sds-software/programs", "sds-software/decks/fortran");
  const std::string shared = sds::test::shared_dir().string();
  auto s1 = golden_cards(slurp(shared + "/sds-software/golden/S1-compile-fiiexample/typewriter.txt"));
  ASSERT_EQ(s1.size(), 1u);
  EXPECT_EQ(join(s1[0]), join(our_cards(must_compile(slurp(shared + "/sds-software/decks/fortran/fiiexample.f")).listing)));
  auto s4 = golden_cards(slurp(shared + "/sds-software/golden/S4-intrkpmc-accel/typewriter.txt"));
  ASSERT_EQ(s4.size(), 4u);
  const char* files[] = {"intrkpmc.f", "accel.f", "drvmain.f", "fmath1.f"};
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(join(s4[static_cast<std::size_t>(i)]),
              join(our_cards(must_compile(slurp(shared + "/sds-software/programs/" + files[i])).listing)))
        << files[i];
}

TEST(FortranGolden, S3HelloSizeAndLabel) {
  SDS_REQUIRE_SHARED("sds-software/golden", "sds-software/programs", "sds-software/decks/fortran");
  const std::string shared = sds::test::shared_dir().string();
  auto map = loader_map(slurp(shared + "/sds-software/golden/S3-load-run-hello/typewriter.txt"));
  ASSERT_EQ(map.count("$$$$$$$$"), 1u);
  auto r = must_compile(slurp(shared + "/sds-software/decks/fortran/hello.f"));
  expect_map(map["$$$$$$$$"], r.units[0], "hello");
}

TEST(FortranGolden, MemoMainProgramGetsTheMemosTemporaries) {
  // fortran2.md §5.1: the memo's main has 10 externals and 8 temporaries, CS at 00022
  auto r = must_compile(slurp(std::string(SDS_SOURCE_DIR) + "/listings/main.f"), "main.f");
  ASSERT_EQ(r.units.size(), 1u);
  EXPECT_EQ(r.units[0].subprograms.size(), 10u);
  EXPECT_EQ(r.units[0].temp_words, 8);
  ASSERT_FALSE(r.units[0].program.empty());
  EXPECT_EQ(r.units[0].program[0].name, "CS");
  EXPECT_EQ(r.units[0].program[0].address, 022u);
}

// ---------------------------------------------------------------- diagnostics

TEST(FortranDiagnostics, LocatedSeveralPerRunNothingEmitted) {
  auto r = compile(deck({"      X = (1. + 2.", "      GO TO 99", "      IF ACCUMULATOR OVERFLOW 1,2",
                         "      COMMON CA(5)", "      I = 3 +* 4", "      CALL", "      END"}),
                   "bad.f");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.assembly.empty());
  std::string all = r.diagnostics.format();
  EXPECT_NE(all.find("bad.f:1:"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.f:2:13: error: statement number 99 is not defined"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.f:3:7: error: SYNTAX: IF ACCUMULATOR OVERFLOW"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.f:4:16: error: SYNTAX: dimensions are not allowed in COMMON"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.f:5:"), std::string::npos) << all;
  EXPECT_NE(all.find("bad.f:6:"), std::string::npos) << all;
  EXPECT_GE(r.diagnostics.count(), 6u);
  // the card and a caret under the column
  EXPECT_NE(all.find("      GO TO 99\n            ^\n"), std::string::npos) << all;
}

TEST(FortranDiagnostics, EveryKindOfMalformedProgram) {
  struct Case { const char* src; const char* message; int line; };
  const Case cases[] = {
      {"      DO 10 I=1,5\n      END\n", "does not follow the DO", 1},
      {"   10 X = 1.\n   10 Y = 2.\n      END\n", "defined twice", 2},
      {"      TYPE 10, X\n   10 X = 1.\n      END\n", "is not a FORMAT", 1},
      {"      GO TO 10\n   10 FORMAT(I5)\n      END\n", "cannot jump to FORMAT", 1},
      {"      DIMENSION A(2)\n      X = A\n      END\n", "needs subscripts", 2},
      {"      DIMENSION A(2,2)\n      X = A(1)\n      END\n", "subscript", 2},
      {"      X = 1.\n      RETURN\n      END\n", "RETURN in a main program", 2},
      {"      FUNCTION F(X)\n      RETURN\n      END\n", "never assigns", 1},
      {"      IF (SENSE SWITCH 5) 1,2\n    1 CONTINUE\n    2 CONTINUE\n      END\n", "switches 1 to 4", 1},
      {"      SENSE LIGHT 25\n      END\n", "0 to 24", 1},
      {"      FORMAT(I5)\n      END\n", "without a statement number", 1},
      {"      X = 1.\n", "without an END", 1},
      {"      X = Y(1)\n      Y = 2.\n      END\n", "Y is a function", 2},
      {"      HELLO THERE\n      END\n", "not a FORTRAN II statement", 1},
      {"      DO 20 I=1,2\n      DO 10 J=1,2\n   20 CONTINUE\n   10 CONTINUE\n      END\n", "overlap", 1},
      {"      X = 1.E999\n      END\n", "out of range", 1},
      {"      I = 2 ** 3 ** 2\n      END\n", "ambiguous", 1},
      {"   10 FORMAT(I5,F10.4\n      END\n", "does not end with ')'", 1},
      {"      PAUSE 20000\n      END\n", "0 to 16383", 1},
      {"      CALL S(1,\n      END\n", "expected", 1},
      {"      X = SQRT(2.) + SQRT\n      END\n", "needs its arguments", 1},
      {"      READ 10, 3\n   10 FORMAT(I5)\n      END\n", "variables only", 1},
      // numbers of any length are refused, not overflowed (issue 16, found by fuzz_fortran)
      {"      I = 55555555555555555555\n      END\n", "larger than 8388607", 1},
      {"      ASSIGN 99999999999 TO I\n      END\n", "1 to 99999", 1},
      {"      DO 99999999999 I=1,2\n      END\n", "1 to 99999", 1},
      {"      X = 1.0E99999\n      END\n", "out of range", 1},
      {"      X = 1.0E99999999999999\n      END\n", "out of range", 1},
  };
  for (const Case& c : cases) {
    auto r = compile(c.src, "m.f");
    EXPECT_FALSE(r.ok()) << c.src;
    std::string all = r.diagnostics.format();
    EXPECT_NE(all.find(c.message), std::string::npos) << c.src << "\n" << all;
    EXPECT_NE(all.find("m.f:" + std::to_string(c.line) + ":"), std::string::npos) << c.src << "\n" << all;
    EXPECT_TRUE(r.assembly.empty());
  }
}

// Errors the source holds are reported by the compiler at their card and column, never
// by the assembler in code the user never wrote (issue 16 item 3): what compiles assembles.
TEST(FortranDiagnostics, WhatTheAssemblerWouldRefuseIsTheCompilersErrorAtItsCard) {
  struct Case { const char* src; const char* message; int line, col; };
  const Case cases[] = {
      {"      PRINT 1\n    1 FORMAT(5HA~BCD)\n      END\n", "character '~' has no SDS code", 2, 17},
      {"      PRINT 1\n    1 FORMAT(3HAB ,\n     1 3HA{C)\n      END\n", "character '{' has no SDS code", 3, 11},
      {"      DIMENSION A(20000)\n      A(1) = 1.\n      END\n", "A needs 40000 words", 1, 17},
      {"      DIMENSION K(100000,100000)\n      K(1,1) = 1\n      END\n", "more than the largest 920 memory", 1, 17},
      {"      DIMENSION A(8000),B(8000)\n      COMMON A,B\n      END\n", "COMMON needs 32000 words up to B", 2, 16},
      {"      DIMENSION A(8000),B(8000)\n      A(1) = B(1)\n      END\n", "this unit needs", 3, 7},
  };
  for (const Case& c : cases) {
    auto r = compile(c.src, "m.f");
    EXPECT_FALSE(r.ok()) << c.src;
    std::string all = r.diagnostics.format();
    EXPECT_NE(all.find(c.message), std::string::npos) << c.src << "\n" << all;
    EXPECT_NE(all.find("m.f:" + std::to_string(c.line) + ":" + std::to_string(c.col) + ":"), std::string::npos)
        << c.src << "\n" << all;
    EXPECT_TRUE(r.assembly.empty());
  }
  // the largest array that fits compiles, and its code assembles
  auto r = compile("      DIMENSION A(8000)\n      A(8000) = 1.\n      END\n", "m.f");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format();
  for (const auto& u : r.units) EXPECT_TRUE(sds::loader::assemble(u.assembly, "m.s").ok());
}

// ---------------------------------------------------------------- listing

TEST(FortranListing, CardsNumberedLikeTheOriginal) {
  auto r = must_compile(deck({"      PRINT 13", "   13 FORMAT(12H0HELLO WORLD)", "      END"}));
  EXPECT_NE(r.listing.find("=     2     13 FORMAT[12H0HELLO WORLD]\n"), std::string::npos) << r.listing;
  EXPECT_NE(r.listing.find("PROGRAM ALLOCATION"), std::string::npos);
  EXPECT_NE(r.listing.find("THE END"), std::string::npos);
}

// ---------------------------------------------------------------- corpus

TEST(FortranCorpus, EveryProgramCompilesAndHasItsExpectedOutput) {
  fs::path dir = fs::path(SDS_SOURCE_DIR) / "tests/fortran/corpus";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".f") continue;
    ++n;
    auto r = compile(slurp(e.path()), e.path().filename().string());
    EXPECT_TRUE(r.ok()) << e.path() << "\n" << r.diagnostics.format();
    fs::path out = e.path();
    out.replace_extension(".out");
    ASSERT_TRUE(fs::exists(out)) << out;
    std::string expect = slurp(out);
    EXPECT_NE(expect.find(" => "), std::string::npos) << out;
    // each unit assembles with the project's assembler
    std::string text = r.assembly;
    std::size_t at = 0;
    while ((at = text.find("IDENT", at)) != std::string::npos) {
      std::size_t line_start = text.rfind('\n', at);
      line_start = line_start == std::string::npos ? 0 : line_start + 1;
      std::size_t next = text.find("IDENT", at + 5);
      std::size_t next_start = next == std::string::npos ? text.size() : text.rfind('\n', next) + 1;
      auto a = sds::loader::assemble(text.substr(line_start, next_start - line_start), e.path().filename().string() + ".s");
      EXPECT_TRUE(a.ok()) << e.path() << "\n" << a.errors();
      at = next == std::string::npos ? text.size() : next;
    }
  }
  EXPECT_GE(n, 40);
}
