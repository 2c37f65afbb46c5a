// assembler_test.cpp — the language of docs/ASSEMBLY.md: every form, directive,
// expression rule and error, and assemble -> disassemble -> assemble round trips over
// the whole ISA table.
#include <gtest/gtest.h>

#include <cctype>
#include <map>

#include "emulator/disasm.h"
#include "emulator/isa.h"
#include "loader/assembler.h"
#include "loader/charset.h"
#include "test_util.h"

namespace sds::loader {
namespace {

using test::must_assemble;
using test::rel_words;

TEST(Assembler, InstructionFormsFromTheIsaTable) {
  auto u = must_assemble(
      "         IDENT  FORMS\n"
      "A        LDA*   B,2          indirect and indexed\n"
      "B        STA    B\n"
      "         RSH    4\n"
      "         NOD    23,2         decimal count, indexed\n"
      "         EOM    02641\n"
      "         SKS    012006\n"
      "         CLA                 fixed words take no operand: this is comment\n"
      "         XAB\n"
      "         HLT\n"
      "         NOP    7\n"
      "         BPT1\n"
      "         RCH    0401\n"
      "         BRU    *+2\n"
      "         END\n");
  EXPECT_EQ(u.name, "FORMS");
  std::vector<Word> want = {027640001, 03500001, 06600004, 026710027, 00202641, 04012006, 04600001,
                            04600014,  0,        02000007, 04020400, 04600401, 00100016};
  EXPECT_EQ(rel_words(u), want);
  EXPECT_EQ(u.words[0].reloc, Reloc::Relative);
  EXPECT_EQ(u.words[2].reloc, Reloc::None);
  EXPECT_EQ(u.size, 13u);
}

TEST(Assembler, ExpressionsNumbersAndCharacters) {
  auto u = must_assemble(
      "X        EQU    10\n"
      "Y        EQU    X*3+2\n"
      "Z        EQU    Y/5-1\n"
      "O        EQU    0777\n"
      "         DATA   X,Y,Z,O,-1,'A','ABCD',L2-L1,*\n"
      "L1       DATA   0\n"
      "L2       DATA   -X+1\n"
      "         END\n");
  auto w = rel_words(u);
  ASSERT_EQ(w.size(), 11u);
  EXPECT_EQ(w[0], 10u);
  EXPECT_EQ(w[1], 32u);
  EXPECT_EQ(w[2], 5u);
  EXPECT_EQ(w[3], 0777u);
  EXPECT_EQ(w[4], 077777777u);
  EXPECT_EQ(w[5], 021u);
  EXPECT_EQ(w[6], 021222324u);
  EXPECT_EQ(w[7], 1u);
  EXPECT_EQ(w[8], 8u);  // * is the location of this word
  EXPECT_EQ(u.words[8].reloc, Reloc::Relative);
  EXPECT_EQ(w[10], from_signed(-9));
}

TEST(Assembler, LiteralsArePooledOnceEachAfterEnd) {
  auto u = must_assemble(
      "         LDA    =5\n"
      "         ADD    =5\n"
      "         SUB    =4+1\n"
      "         LDA    =-1,2\n"
      "         SKE    ='ABCD'\n"
      "         LDA    =LATER\n"
      "LATER    HLT\n"
      "         END\n");
  auto w = rel_words(u);
  ASSERT_EQ(u.size, 11u);  // 7 words + literals 5, -1, 'ABCD', LATER
  EXPECT_EQ(w[0], 07600007u);
  EXPECT_EQ(w[1], 05500007u);
  EXPECT_EQ(w[2], 05400007u);
  EXPECT_EQ(w[3], 027600010u);
  EXPECT_EQ(w[4], 05000011u);
  EXPECT_EQ(w[5], 07600012u);
  EXPECT_EQ(w[7], 5u);
  EXPECT_EQ(w[8], 077777777u);
  EXPECT_EQ(w[9], 021222324u);
  EXPECT_EQ(w[10], 6u);  // the address of LATER, relocatable
  EXPECT_EQ(u.words.back().reloc, Reloc::Relative);
}

TEST(Assembler, PopdDefinesProgrammedOperators) {
  auto u = must_assemble(
      "FLA      POPD   0131\n"
      "FLN      POPD   0147\n"
      "X        EQU    0200\n"
      "         FLA    X,2\n"
      "         FLA*   5\n"
      "         FLN\n"
      "         END\n");
  auto w = rel_words(u);
  EXPECT_EQ(w, (std::vector<Word>{033100200, 013140005, 014700000}));
  EXPECT_EQ(disassemble(w[0]), "POP 31,200,2");
}

TEST(Assembler, RelocatableDataKeepsTheBitsAboveTheAddress) {
  // a compiled unit's link word: its kind in the top bits, the next unit's origin
  auto u = must_assemble(
      "         IDENT  T\n"
      "         REF    EXT\n"
      "ORG      DATA   04000000+END,02000000+END,END-1,EXT+1,010000000+EXT\n"
      "END      EQU    *\n"
      "         END\n");
  auto w = rel_words(u);
  ASSERT_EQ(w.size(), 5u);
  EXPECT_EQ(w[0], 04000005u);
  EXPECT_EQ(w[1], 02000005u);
  EXPECT_EQ(w[2], 4u);  // a negative offset is the field alone
  EXPECT_EQ(w[3], 1u);
  EXPECT_EQ(w[4], 010000000u);
  EXPECT_EQ(u.words[4].reloc, Reloc::External);
}

TEST(Assembler, CommonDefRefAndExternalOffsets) {
  auto u = must_assemble(
      "         IDENT  MAIN\n"
      "         DEF    ENTRY,DATUM\n"
      "         REF    SQRT,TABLE\n"
      "C        CEQU   077610\n"
      "D        CEQU   077560\n"
      "         COMMON 0144\n"
      "ENTRY    LDA    C+2\n"
      "         STA    D,2\n"
      "         BRM    SQRT\n"
      "         LDA    TABLE+3\n"
      "DATUM    DATA   SQRT,C,TABLE-1\n"
      "         END    ENTRY\n");
  EXPECT_EQ(u.common, 0144u);
  ASSERT_EQ(u.common_names.size(), 2u);
  EXPECT_EQ(u.common_names[1].name, "D");
  EXPECT_EQ(u.common_names[1].address, 077560u);
  ASSERT_EQ(u.defs.size(), 2u);
  EXPECT_EQ(u.defs[1].name, "DATUM");
  EXPECT_EQ(u.defs[1].value, 4u);
  EXPECT_TRUE(u.defs[1].relocatable);
  EXPECT_EQ(u.refs, (std::vector<std::string>{"SQRT", "TABLE"}));
  auto w = rel_words(u);
  EXPECT_EQ(w[0], 07637612u);
  EXPECT_EQ(u.words[0].reloc, Reloc::Common);
  EXPECT_EQ(w[1], 023537560u);
  EXPECT_EQ(w[2], 04300000u);
  EXPECT_EQ(u.words[2].external, "SQRT");
  EXPECT_EQ(w[3], 07600003u);
  EXPECT_EQ(u.words[3].external, "TABLE");
  ASSERT_EQ(w.size(), 7u);
  EXPECT_EQ(w[4], 0u);
  EXPECT_EQ(u.words[4].external, "SQRT");
  EXPECT_EQ(w[5], 037610u);
  EXPECT_EQ(u.words[5].reloc, Reloc::Common);
  EXPECT_EQ(w[6], 037777u);  // TABLE-1: offset -1 modulo the address field
  ASSERT_TRUE(u.start);
  EXPECT_EQ(u.start->reloc, Reloc::Relative);
}

TEST(Assembler, AorgOrgBssAndBcd) {
  auto u = must_assemble(
      "         IDENT  ABS\n"
      "         AORG   0100\n"
      "         BRU    0200\n"
      "L        DATA   L\n"
      "         ORG    0110\n"
      "H        DATA   *\n"
      "         BSS    2\n"
      "T        BCD    6,AB C.D\n"
      "         END    L\n");
  EXPECT_EQ(u.size, 0u);
  std::map<Word, Word> m;
  for (auto& w : u.words) {
    EXPECT_EQ(w.section, Section::Absolute);
    EXPECT_EQ(w.reloc, Reloc::None);
    m[w.location] = w.value;
  }
  EXPECT_EQ(m.at(0100), 00100200u);
  EXPECT_EQ(m.at(0101), 0101u);
  EXPECT_EQ(m.at(0110), 0110u);
  EXPECT_EQ(m.at(0111), 0u);
  EXPECT_EQ(m.at(0112), 0u);
  EXPECT_EQ(m.at(0113), 021226023u);  // A B blank C
  EXPECT_EQ(m.at(0114), 033246060u);  // . D, padded with 060 blanks
  EXPECT_EQ(u.start->value, 0101u);
  EXPECT_EQ(u.start->reloc, Reloc::None);
}

TEST(Assembler, OrgBackToTheRelocatableSection) {
  auto u = must_assemble(
      "R1       DATA   1\n"
      "         AORG   0300\n"
      "         DATA   2\n"
      "         ORG    R1+1\n"
      "R2       DATA   3\n"
      "         END\n");
  EXPECT_EQ(u.size, 2u);
  EXPECT_EQ(rel_words(u), (std::vector<Word>{1, 3}));
}

TEST(Assembler, ForwardEquAndLowerCase) {
  auto u = must_assemble(
      "a        equ    b+1\n"
      "b        equ    c*2\n"
      "c        equ    3\n"
      "         lda    a\n"
      "         end\n");
  EXPECT_EQ(rel_words(u)[0], 07600007u);
}

TEST(Assembler, SymbolsKeepEightCharacters) {
  auto u = must_assemble(
      "LONGNAME1 DATA  1\n"
      "         DATA   LONGNAME\n"
      "         END\n");
  EXPECT_EQ(rel_words(u)[1], 0u);
}

TEST(Assembler, ListingShowsLocationWordAndSource) {
  auto r = assemble(" IDENT DEMO\nSTART LDA =5\n ADD X\n HLT\nX DATA 3\n END START\n", "demo.s");
  ASSERT_TRUE(r.ok()) << r.errors();
  EXPECT_EQ(r.unit->size, 5u);
  EXPECT_EQ(r.unit->words[0].value, 07600004u);
  EXPECT_NE(r.listing.find("    2  00000  07600004 R  START LDA =5\n"), std::string::npos) << r.listing;
  EXPECT_NE(r.listing.find("    5  00003  00000003    X DATA 3\n"), std::string::npos) << r.listing;
  EXPECT_NE(r.listing.find("LITERALS\n       00004  00000005"), std::string::npos) << r.listing;
  EXPECT_NE(r.listing.find("START    00000 R"), std::string::npos) << r.listing;
}

// ---------------------------------------------------------------------------- errors

struct BadCase {
  const char* source;
  int line, col;
  const char* message;
};

class AssemblerErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(AssemblerErrors, AreLocatedAndStopTheObject) {
  const BadCase& c = GetParam();
  auto r = assemble(c.source, "bad.s");
  EXPECT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty()) << c.source;
  const Diagnostic& d = r.diagnostics.front();
  EXPECT_EQ(d.pos.line, c.line) << r.errors();
  EXPECT_EQ(d.pos.col, c.col) << r.errors();
  EXPECT_NE(d.message.find(c.message), std::string::npos) << r.errors();
  EXPECT_EQ(d.str().rfind("bad.s:" + std::to_string(c.line) + ":" + std::to_string(c.col) + ": ", 0), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, AssemblerErrors,
    ::testing::Values(
        BadCase{" LDA NOWHERE\n END\n", 1, 6, "undefined symbol NOWHERE"},
        BadCase{" FROB 1\n END\n", 1, 2, "unknown opcode FROB"},
        BadCase{"A DATA 1\nA DATA 2\n END\n", 2, 1, "duplicate symbol A (first defined on line 1)"},
        BadCase{" LDA 0789\n END\n", 1, 6, "bad octal number 0789"},
        BadCase{" LDA 12X\n END\n", 1, 6, "bad number 12X"},
        BadCase{" LDA 040000\n END\n", 1, 6, "out of range"},
        BadCase{" RSH 01000\n END\n", 1, 6, "shift count"},
        BadCase{" LDA 5,3\n END\n", 1, 8, "the only tag is ,2"},
        BadCase{" LDA 5,2,2\n END\n", 1, 9, "too many fields"},
        BadCase{" REF X\nX DATA 1\n END\n", 2, 1, "declared REF"},
        BadCase{" DEF Y\n DATA 1\n END\n", 1, 6, "DEF Y is not defined"},
        BadCase{" DATA 1\n", 1, 1, "missing END"},
        BadCase{"L DATA L*2\n END\n", 1, 9, "needs absolute terms"},
        BadCase{"L DATA 0\nM DATA L+M\n END\n", 2, 9, "cannot add"},
        BadCase{" REF E\n DATA 1-E\n END\n", 2, 8, "cannot subtract"},
        BadCase{" DATA 5/0\n END\n", 1, 8, "division by zero"},
        BadCase{" END\n DATA 1\n", 2, 2, "statement after END"},
        BadCase{"1AB DATA 0\n END\n", 1, 1, "bad label"},
        BadCase{" BSS N\nN EQU 3\n END\n", 1, 6, "must be known when it is first read"},
        BadCase{" DATA 'ABCDE'\n END\n", 1, 7, "1 to 4 characters"},
        BadCase{" DATA 'AB\n END\n", 1, 7, "unterminated"},
        BadCase{" DATA '?'\n END\n", 1, 8, "has no SDS code"},
        BadCase{" CLA*\n END\n", 1, 2, "cannot be indirect"},
        BadCase{"F POPD 077\n END\n", 1, 8, "out of range"},
        BadCase{"LDA POPD 0131\n END\n", 1, 1, "already a mnemonic"},
        BadCase{" EOM X\nX DATA 0\n END\n", 1, 6, "needs an absolute operand"},
        BadCase{" RSH* 3\n END\n", 1, 2, "cannot be indirect"},
        BadCase{" HLT 5,2\n END\n", 1, 6, "takes no index tag"},
        BadCase{" EQU 5\n END\n", 1, 2, "EQU needs a label"},
        BadCase{"A EQU B\nB EQU A\n END\n", 1, 7, "undefined symbol B"},
        BadCase{" DATA 1,,2\n END\n", 1, 9, "empty DATA item"},
        BadCase{" BCD X,AB\n END\n", 1, 6, "BCD needs a decimal count"},
        BadCase{" DATA 0100000000\n END\n", 1, 7, "does not fit in 24 bits"},
        BadCase{" DATA 07777777777\n END\n", 1, 7, "number too large"},
        BadCase{" AORG 050000\n END\n", 1, 7, "origin"},
        BadCase{" IDENT A\n IDENT B\n END\n", 2, 2, "second IDENT"},
        BadCase{" C CEQU 5\n END\n", 1, 2, "unknown opcode C"},
        BadCase{"C CEQU 5\n DATA -C\n END\n", 2, 7, "cannot negate"},
        BadCase{" LDA (5)\n END\n", 1, 6, "unexpected '('"},
        BadCase{" END 077610\n", 1, 6, "start address out of range"},
        // a word past 037777: no 920 has it, no object file can hold it (link refused it)
        BadCase{" BSS 037777\n DATA 1\n DATA 2\n END\n", 3, 1, "location 040000 is past 037777"},
        BadCase{" AORG 037777\n NOP\n NOP\n END\n", 3, 1, "past 037777"},
        BadCase{" BSS 037777\n LDA =5\n END\n", 3, 1, "the literal pool would lie beyond"},
        // a word placed twice: link refused the unit as overlapping itself
        BadCase{" AORG 0100\n DATA 1,2\n AORG 0101\n DATA 3\n END\n", 4, 1, "location 00101 already holds a word (line 2)"},
        BadCase{" DATA 1,2\n ORG 1\n DATA 3\n END\n", 3, 1, "(relocatable) already holds a word"}));

TEST(Assembler, ReportsEveryErrorOfAUnitWithCaret) {
  auto r = assemble("A LDA B\n FROB\nA DATA 1\n LDA 5,7\n END\n", "many.s");
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.diagnostics.size(), 4u) << r.errors();
  EXPECT_EQ(r.diagnostics[0].pos.line, 1);
  EXPECT_EQ(r.diagnostics[1].pos.line, 2);
  EXPECT_EQ(r.diagnostics[2].pos.line, 3);
  EXPECT_EQ(r.diagnostics[3].pos.line, 4);
  EXPECT_EQ(r.diagnostics[0].str(), "many.s:1:7: undefined symbol B\nA LDA B\n      ^\n");
}

// ---------------------------------------------------------------------------- round trips

// The disassembler writes octal without a leading 0; this language wants it.
std::string to_source(const std::string& dis) {
  std::string out;
  std::size_t sp = dis.find(' ');
  if (sp == std::string::npos) return " " + dis;
  out = " " + dis.substr(0, sp) + " ";
  std::string rest = dis.substr(sp + 1);
  for (std::size_t i = 0; i < rest.size();) {
    if (std::isdigit(static_cast<unsigned char>(rest[i])) && !(i > 0 && rest[i - 1] == ',')) {
      out += '0';
      while (i < rest.size() && std::isdigit(static_cast<unsigned char>(rest[i]))) out += rest[i++];
    } else {
      out += rest[i++];
    }
  }
  return out;
}

TEST(Assembler, RoundTripsEveryIsaRowThroughTheDisassembler) {
  std::string src;
  std::vector<Word> want;
  for (const Instruction& in : isa::kTable) {
    Word w = in.word;
    switch (in.form) {
      case Form::Memory: w |= kIndirectBit | kIndexBit | 01234; break;
      case Form::Shift: w |= kIndexBit | 027; break;
      case Form::NoAddress: w |= 7; break;
      case Form::Io: w |= 02641; break;
      case Form::RegChange: w |= 0401; break;
      case Form::Fixed: break;
    }
    const std::string dis = disassemble(w, k930);
    ASSERT_EQ(isa::decode(w, k930), &in) << dis;
    src += to_source(dis) + "\n";
    want.push_back(w);
  }
  auto u = must_assemble(src + " END\n");
  EXPECT_EQ(rel_words(u), want) << src;
  // And back: every word disassembles to the line it came from.
  std::size_t i = 0;
  for (Word w : rel_words(u)) EXPECT_EQ(disassemble(w, k930), disassemble(want[i++], k930));
}

TEST(Assembler, RoundTripsAssembledProgramThroughConsoleSyntax) {
  auto u = must_assemble(
      " LDX 0200\nL LDA* 0201,2\n ADD 0202\n STA 0201\n BRX L\n SKR 0203\n BRU 0\n HLT\n"
      " MUL 05\n DIV 06,2\n LCY 3\n CXA\n OVT\n END\n");
  for (Word w : rel_words(u)) {
    auto back = assemble_instruction(disassemble(w));
    ASSERT_TRUE(back.word) << disassemble(w) << ": " << back.error;
    EXPECT_EQ(*back.word, w) << disassemble(w);
  }
}

TEST(Charset, InternalCodeTable) {
  EXPECT_EQ(*to_sds('A'), 021u);
  EXPECT_EQ(*to_sds('0'), 0u);
  EXPECT_EQ(*to_sds('S'), 062u);
  EXPECT_EQ(*to_sds(' '), 060u);
  EXPECT_EQ(*to_sds('-'), 040u);
  EXPECT_FALSE(to_sds('?'));
  EXPECT_EQ(from_sds(071), 'Z');
  EXPECT_EQ(unpack_name(02030062, 070626060), "230SYS");
  auto p = pack_name("SQRT");
  EXPECT_EQ(unpack_name(p[0], p[1]), "SQRT");
}

}  // namespace
}  // namespace sds::loader
