// disasm.h — instruction words to SYMBOL text and back, from the one ISA table.
//
//   disassemble(07640200)          == "LDA* 200"
//   disassemble(027600200)         == "LDA 200,2"
//   disassemble(015300600)         == "POP 53,600"   // programmed operator 53
//   disassemble(004020400)         == "BPT1"
//   assemble_instruction("LDA* 200,2") == 027640200
//   assemble_instruction("RSH 4")       == 06600004
//
// The console's symbolic deposit/examine (`d 100 LDA 200`, `ex -m 100`) uses these; the
// assembler (loader/) reads the same table for its mnemonics. Numbers are octal.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "emulator/isa.h"

namespace sds {

std::string disassemble(Word w, Model model = k930);

struct ParsedInstruction {
  std::optional<Word> word;
  std::string error;  // what was wrong when word is empty
};
// One instruction in console syntax: MNEMONIC[*] [octal address][,2] or POP op,addr.
ParsedInstruction assemble_instruction(std::string_view text, Model model = k930);

}  // namespace sds
