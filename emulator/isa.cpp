// isa.cpp — look-ups over the one instruction table (isa.h).
#include "emulator/isa.h"

#include <algorithm>
#include <bit>
#include <cctype>

namespace sds {

std::string octal(std::uint64_t v, int digits) {
  std::string s(static_cast<std::size_t>(digits), '0');
  for (int i = digits - 1; i >= 0; --i, v >>= 3) s[static_cast<std::size_t>(i)] = char('0' + (v & 7));
  return s;
}

namespace isa {
namespace {

struct PrimaryIndex {
  std::array<const Instruction*, 64> row{};
  constexpr PrimaryIndex() {
    // Shift opcodes 66/67 have no primary row; their sub-operation-0 rows (RSH, LSH)
    // stand for the opcode.
    for (const Instruction& in : kTable)
      if (in.primary() || (in.form == Form::Shift && (in.word & 034000) == 0)) row[in.opcode()] = &in;
  }
};
constexpr PrimaryIndex kPrimary;

bool equal_nocase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::toupper(static_cast<unsigned char>(x)) ==
                  std::toupper(static_cast<unsigned char>(y));
         });
}

}  // namespace

const Instruction* primary(Word opcode) { return kPrimary.row[opcode & 077]; }

std::uint8_t opcode_cycles(Word opcode) {
  const Instruction* in = primary(opcode);
  return in ? in->cycles : 0;
}

bool assigned(Word opcode, Model model) {
  const Instruction* in = primary(opcode);
  return in && (in->models & model);
}

const Instruction* decode(Word w, Model model) {
  w &= kWordMask;
  if (w & kPopBit) return nullptr;
  const Instruction* best = nullptr;
  int best_bits = -1;
  for (const Instruction& in : kTable) {
    if (!(in.models & model) || (w & in.mask) != in.word) continue;
    int bits = std::popcount(in.mask);
    if (bits > best_bits) best = &in, best_bits = bits;
  }
  return best;
}

const Instruction* find(std::string_view mnemonic) {
  for (const Instruction& in : kTable)
    if (equal_nocase(in.mnemonic, mnemonic)) return &in;
  return nullptr;
}

}  // namespace isa
}  // namespace sds
