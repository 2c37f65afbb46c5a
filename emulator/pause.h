// pause.h — a FORTRAN `PAUSE n` as the machine meets it: the compiled code halts (HLT)
// with the word after it `NOP n`, n in the address field, decimal as in the source
// (fortran2.md §3.7), so the operator reads the number off the console lights.
//
//   is_pause(002000007)     == true   // NOP 7: the halt was PAUSE 7
//   pause_number(002000007) == 7
//   pause_number(002040007) == -1     // NOP* 7 is not what the compiler writes
//
// The one definition of the encoding: the operator (emulator/operator.h) asks it of the
// word at P after a HLT, and fortran/runtime_abi.h refers to it for what compiled code
// holds.
#pragma once

#include "emulator/isa.h"
#include "emulator/word.h"

namespace sds {

namespace pause_detail {
constexpr Word nop_word() {
  for (const Instruction& r : isa::kTable)
    if (r.mnemonic == "NOP") return r.word;
  return kWordMask;  // no NOP in the table: nothing is a PAUSE
}
}  // namespace pause_detail

// Whether `next`, the word after a HLT, is NOP n with nothing but an address: no index,
// indirect or programmed-operator bit.
constexpr bool is_pause(Word next) { return (next & kWordMask & ~kAddrMask) == pause_detail::nop_word(); }
// n of PAUSE n, or -1 when `next` is not a PAUSE's NOP.
constexpr int pause_number(Word next) { return is_pause(next) ? static_cast<int>(next & kAddrMask) : -1; }

static_assert(pause_number(002000007) == 7 && pause_number(002040007) == -1 && pause_number(022000007) == -1);

}  // namespace sds
