// The one ISA table: decoding, look-ups and the disassembler/symbolic-deposit round trip.
#include <gtest/gtest.h>

#include <set>

#include "emulator/disasm.h"
#include "emulator/isa.h"

using namespace sds;

TEST(Isa, PrimaryOpcodesAreUniqueAndMatchTheirWords) {
  std::set<Word> seen;
  for (const Instruction& in : isa::kTable) {
    EXPECT_EQ(in.word & ~in.mask, 0u) << in.mnemonic;
    if (in.primary()) {
      EXPECT_TRUE(seen.insert(in.opcode()).second) << in.mnemonic;
    }
    EXPECT_TRUE(in.grade == 'A' || in.grade == 'B' || in.grade == 'C' || in.grade == 'U') << in.mnemonic;
  }
  EXPECT_EQ(seen.size(), 44u);  // + opcodes 66, 67 described by their shift rows
  EXPECT_EQ(isa::primary(066)->mnemonic, "RSH");
  EXPECT_EQ(isa::primary(067)->mnemonic, "LSH");
}

TEST(Isa, MnemonicsAreUnique) {
  std::set<std::string_view> names;
  for (const Instruction& in : isa::kTable) EXPECT_TRUE(names.insert(in.mnemonic).second) << in.mnemonic;
}

TEST(Isa, CyclesFromTheTimingReference) {
  EXPECT_EQ(isa::opcode_cycles(055), 2);  // ADD 16 us
  EXPECT_EQ(isa::opcode_cycles(064), 4);  // MUL 32 us
  EXPECT_EQ(isa::opcode_cycles(001), 1);  // BRU
  EXPECT_EQ(isa::opcode_cycles(043), 2);  // BRM
  EXPECT_EQ(isa::opcode_cycles(061), 3);  // MIN read-modify-write
  EXPECT_EQ(isa::opcode_cycles(003), 0);  // unassigned
}

TEST(Isa, ModelAvailability) {
  EXPECT_FALSE(isa::assigned(006, k920));  // EOD is 930-only
  EXPECT_TRUE(isa::assigned(006, k930));
  for (Word op : {003u, 004u, 005u, 007u, 011u, 015u, 021u, 022u, 024u, 031u, 034u, 042u, 044u, 045u, 047u})
    EXPECT_FALSE(isa::assigned(op, k930)) << op;
}

TEST(Isa, DecodePrefersTheMostSpecificRow) {
  EXPECT_EQ(isa::decode(04020400)->mnemonic, "BPT1");
  EXPECT_EQ(isa::decode(04021000)->mnemonic, "BRTW");
  EXPECT_EQ(isa::decode(04012006)->mnemonic, "SKS");
  EXPECT_EQ(isa::decode(06624007)->mnemonic, "LRSH");
  EXPECT_EQ(isa::decode(06600004)->mnemonic, "RSH");
  EXPECT_EQ(isa::decode(04600014)->mnemonic, "XAB");
  EXPECT_EQ(isa::decode(04600017)->mnemonic, "RCH");
  EXPECT_EQ(isa::decode(00300000), nullptr);
  EXPECT_EQ(isa::find("lda")->word, 07600000u);
}

TEST(Disasm, SimhSpellings) {
  EXPECT_EQ(disassemble(07600200), "LDA 200");
  EXPECT_EQ(disassemble(027600200), "LDA 200,2");
  EXPECT_EQ(disassemble(07640200), "LDA* 200");
  EXPECT_EQ(disassemble(020140100), "BRU* 100,2");
  EXPECT_EQ(disassemble(015300600), "POP 53,600");
  EXPECT_EQ(disassemble(0), "HLT");
  EXPECT_EQ(disassemble(06600004), "RSH 4");
  EXPECT_EQ(disassemble(026600004), "RSH 4,2");
  EXPECT_EQ(disassemble(06710003), "NOD 3");
  EXPECT_EQ(disassemble(00202641), "EOM 2641");
  EXPECT_EQ(disassemble(04600001), "CLA");
  EXPECT_EQ(disassemble(024600000), "CLX");
  EXPECT_EQ(disassemble(00300000), "00300000");
  EXPECT_EQ(disassemble(047603407), "LDA 3407");  // relocation bit 0 ignored
}

TEST(Disasm, RoundTripOverEveryRow) {
  for (const Instruction& in : isa::kTable) {
    Word w = in.word;
    if (in.form == Form::Memory) w |= 01234;
    if (in.form == Form::Shift) w |= 017;
    if (in.form == Form::Io || in.form == Form::RegChange) w |= in.primary() ? 012 : 0;
    std::string text = disassemble(w, k930);
    ParsedInstruction p = assemble_instruction(text, k930);
    ASSERT_TRUE(p.word) << text << ": " << p.error;
    EXPECT_EQ(*p.word, w) << text;
  }
  EXPECT_EQ(*assemble_instruction("LDA* 200,2").word, 027640200u);
  EXPECT_EQ(*assemble_instruction("pop 53,600").word, 015300600u);
  EXPECT_FALSE(assemble_instruction("LDA 200000").word);
  EXPECT_FALSE(assemble_instruction("FOO 1").word);
  EXPECT_FALSE(assemble_instruction("EOD 1", k920).word);
  EXPECT_FALSE(assemble_instruction("CLA 5").word);
}
