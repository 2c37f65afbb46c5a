// disasm.cpp — see disasm.h.
#include "emulator/disasm.h"

#include "emulator/text.h"

#include <cctype>
#include <charconv>

namespace sds {
namespace {

std::string oct(Word v) { return text::octal_digits(v); }
using text::trim;
using text::upper;

bool parse_octal(std::string_view s, Word& v) {
  const auto r = text::parse_octal(s);
  if (!r || *r > 0xFFFFFFFFu) return false;
  v = static_cast<Word>(*r);
  return true;
}

}  // namespace

std::string disassemble(Word w, Model model) {
  w &= kWordMask;
  const Word body = w & ~kSign;  // bit 0: the loader's relocation mark, ignored by the CPU
  if (body & kPopBit) {
    std::string s = (body & kIndirectBit) ? "POP* " : "POP ";
    s += oct((body >> 15) & 077);
    s += ",";
    s += oct(body & kAddrMask);
    if (body & kIndexBit) s += ",2";
    return s;
  }
  const Instruction* in = isa::decode(body, model);
  if (!in) return octal(w);
  std::string s(in->mnemonic);
  switch (in->form) {
    case Form::Fixed: return s;
    case Form::NoAddress:
      // SIMH shows the address and the tag when there are any: "NOP 0,2", "NOP 1003,2"
      // (the FORTRAN loader's and run-time's halts in the sds-software goldens).
      if ((body & kAddrMask) || (body & kIndexBit)) s += " " + oct(body & kAddrMask);
      if (body & kIndexBit) s += ",2";
      return s;
    case Form::Io:
    case Form::RegChange:
      s += " " + oct(body & kAddrMask);
      if (body & kIndexBit) s += ",2";
      return s;
    case Form::Shift:
    case Form::Memory: {
      const Word addr = in->form == Form::Shift ? (body & 0777) : (body & kAddrMask);
      if (body & kIndirectBit) s += "*";
      s += " " + oct(addr);
      if (body & kIndexBit) s += ",2";
      return s;
    }
  }
  return s;
}

ParsedInstruction assemble_instruction(std::string_view text, Model model) {
  text = trim(text);
  std::size_t sp = 0;
  while (sp < text.size() && !std::isspace(static_cast<unsigned char>(text[sp]))) ++sp;
  std::string mnem = upper(text.substr(0, sp));
  std::string_view operand = trim(text.substr(sp));
  bool indirect = false;
  if (!mnem.empty() && mnem.back() == '*') indirect = true, mnem.pop_back();
  bool indexed = false;
  if (auto c = operand.rfind(','); c != std::string_view::npos && trim(operand.substr(c + 1)) == "2" &&
                                   mnem != "POP") {
    indexed = true;
    operand = trim(operand.substr(0, c));
  }
  if (mnem == "POP") {  // POP op,addr
    auto c = operand.find(',');
    Word op = 0, addr = 0;
    if (c == std::string_view::npos || !parse_octal(trim(operand.substr(0, c)), op) || op > 077)
      return {std::nullopt, "POP needs op,address"};
    std::string_view rest = trim(operand.substr(c + 1));
    if (auto c2 = rest.find(','); c2 != std::string_view::npos) {
      if (trim(rest.substr(c2 + 1)) != "2") return {std::nullopt, "bad index tag"};
      indexed = true;
      rest = trim(rest.substr(0, c2));
    }
    if (!parse_octal(rest, addr) || addr > kAddrMask) return {std::nullopt, "bad address"};
    return {kPopBit | (op << 15) | (indexed ? kIndexBit : 0) | (indirect ? kIndirectBit : 0) | addr, {}};
  }
  const Instruction* in = isa::find(mnem);
  if (!in || !(in->models & model)) return {std::nullopt, "unknown mnemonic " + mnem};
  Word addr = 0;
  if (!operand.empty() && !parse_octal(operand, addr)) return {std::nullopt, "bad octal operand"};
  switch (in->form) {
    case Form::Fixed:
      if (!operand.empty() || indirect || indexed) return {std::nullopt, mnem + " takes no operand"};
      return {in->word, {}};
    case Form::NoAddress:
      if (indirect || indexed) return {std::nullopt, mnem + " takes no tag"};
      if (addr > kAddrMask) return {std::nullopt, "address too large"};
      return {in->word | addr, {}};
    case Form::Shift:
      if (addr > 0777) return {std::nullopt, "shift count too large"};
      break;
    case Form::Io:
    case Form::RegChange:
    case Form::Memory:
      if (addr > kAddrMask) return {std::nullopt, "address too large"};
      break;
  }
  if (in->form != Form::Memory && in->form != Form::Shift && operand.empty())
    return {std::nullopt, mnem + " needs an operand"};
  return {in->word | addr | (indexed ? kIndexBit : 0) | (indirect ? kIndirectBit : 0), {}};
}

}  // namespace sds
