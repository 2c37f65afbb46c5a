// isa.h — the one SDS 920/930 instruction table.
//
//   const Instruction* lda = isa::find("LDA");     // {076, "LDA", Form::Memory, 2 cycles}
//   lda->word                     == 07600000
//   isa::decode(07640200)->mnemonic == "LDA"     // LDA* 200
//   isa::decode(04020400)->mnemonic == "BPT1"    // a named SKS word wins over "SKS"
//   isa::opcode_cycles(064)        == 4          // MUL, BR900 brochure, 32 us
//
// Everything that knows an opcode, a mnemonic or a cycle count reads it from kTable below:
// the CPU's decoder and clock, the disassembler, the console's symbolic deposit and the
// assembler. There is no second list anywhere (docs/ARCHITECTURE.md).
//
// A row is either a *primary* opcode (mask 017700000: the P bit and opcode bits 3-8) or a
// *named word*: a fixed bit pattern inside a primary opcode that SYMBOL gives its own
// mnemonic (shift sub-operations, register changes, EOM/SKS system codes). Decoding prefers
// the row with the most mask bits, so `SKS 20400` disassembles as BPT1.
//
// Sources: opcodes and semantics ../shared/reference/sds920.md §3-§5; cycles
// ../shared/reference/sds920-timing.md §3.1 (grades A/B/C/U are that file's). Cycle counts
// include the instruction fetch, assume direct addressing, and add one per indirect level.
//
// Known inaccuracies: only HLT, NOP, EXU, BRU, BRX, BRM (manual) and ADD, MUL (brochure)
// have 920 timing evidence; every other count is the fetch + operand-access rule. Shift,
// MUL and DIV costs are configurable in CpuConfig because they are guesses.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "emulator/word.h"

namespace sds {

// How the address field of an instruction is written and used.
enum class Form : std::uint8_t {
  Memory,     // `LDA* 200,2`: address, indirect *, index ,2
  NoAddress,  // HLT, NOP: the address field is ignored (PAUSE n puts n in a NOP)
  Shift,      // `RSH 4`: count in bits 15-23, indexable by the shift rule (sds920.md §2.3)
  RegChange,  // `RCH 14`: micro-operation bits in the address field (sds920.md §4.9)
  Io,         // `EOM 2641`, `SKS 20400`: function/unit code in the address field
  Fixed,      // a complete word with its own mnemonic: CLA, OVT, BPT1, ROV
};

// Which machines decode a row. The 920 lacks only the 930's EOD (sds920.md §3, §10).
enum Model : std::uint8_t { k920 = 1, k930 = 2, kBoth = 3 };

struct Instruction {
  std::string_view mnemonic;
  Word word;             // the bits that identify the row (opcode, sub-op, fixed code)
  Word mask;             // which bits of `word` must match
  Form form;
  std::uint8_t cycles;   // memory cycles incl. fetch, direct addressing
  std::uint8_t models;   // Model bits
  char grade;            // timing grade of sds920-timing.md: A, B, C or U
  std::string_view note; // what is inferred, in a few words
  constexpr Word opcode() const { return (word >> 15) & 077; }
  constexpr bool primary() const { return mask == kPrimaryMask; }
  static constexpr Word kPrimaryMask = 017700000;
};

namespace isa {

// clang-format off
// Laid out like the opcode map: primary opcodes in octal order, then the named words.
inline constexpr auto kTable = std::to_array<Instruction>({
//  mnemonic  word       mask       form              cyc models gr note
  {"HLT",  000000000, 017700000, Form::NoAddress, 1, kBoth, 'A', "manual: Timing 1"},
  {"BRU",  000100000, 017700000, Form::Memory,    1, kBoth, 'A', "manual: Timing 1"},
  {"EOM",  000200000, 017700000, Form::Io,        1, kBoth, 'C', "no operand access"},
  {"EOD",  000600000, 017700000, Form::Io,        1, k930,  'C', "930 direct-access channels; absent on 920 (INF)"},
  {"MIY",  001000000, 017700000, Form::Memory,    2, kBoth, 'C', "+ wait until Y empty"},
  {"MIW",  001200000, 017700000, Form::Memory,    2, kBoth, 'C', "+ wait until W empty"},
  {"POT",  001300000, 017700000, Form::Memory,    2, kBoth, 'C', "+ device handshake"},
  {"ETR",  001400000, 017700000, Form::Memory,    2, kBoth, 'B', "as ADD"},
  {"MRG",  001600000, 017700000, Form::Memory,    2, kBoth, 'B', "as ADD"},
  {"EOR",  001700000, 017700000, Form::Memory,    2, kBoth, 'B', "as ADD"},
  {"NOP",  002000000, 017700000, Form::NoAddress, 1, kBoth, 'A', "manual: Timing 1"},
  {"EXU",  002300000, 017700000, Form::Memory,    1, kBoth, 'A', "manual: 1 + the executed instruction"},
  {"YIM",  003000000, 017700000, Form::Memory,    2, kBoth, 'C', "+ wait until Y full"},
  {"WIM",  003200000, 017700000, Form::Memory,    2, kBoth, 'C', "+ wait until W full"},
  {"PIN",  003300000, 017700000, Form::Memory,    2, kBoth, 'C', "+ device handshake"},
  {"STA",  003500000, 017700000, Form::Memory,    2, kBoth, 'B', "fetch + store, as BRM"},
  {"STB",  003600000, 017700000, Form::Memory,    2, kBoth, 'B', "fetch + store"},
  {"STX",  003700000, 017700000, Form::Memory,    2, kBoth, 'B', "fetch + store"},
  {"SKS",  004000000, 017700000, Form::Io,        1, kBoth, 'C', "no operand access; several tests: skip if none set (INF)"},
  {"BRX",  004100000, 017700000, Form::Memory,    1, kBoth, 'A', "manual: 1 if branch, 2 if not (CpuConfig)"},
  {"BRM",  004300000, 017700000, Form::Memory,    2, kBoth, 'A', "manual: Timing 2"},
  {"RCH",  004600000, 017700000, Form::RegChange, 1, kBoth, 'C', "register-only"},
  {"SKE",  005000000, 017700000, Form::Memory,    2, kBoth, 'C', "930 instruction, 920 presence INF"},
  {"BRR",  005100000, 017700000, Form::Memory,    2, kBoth, 'B', "fetch + read"},
  {"SKB",  005200000, 017700000, Form::Memory,    2, kBoth, 'C', "930 instruction, 920 presence INF"},
  {"SKN",  005300000, 017700000, Form::Memory,    2, kBoth, 'B', "fetch + read"},
  {"SUB",  005400000, 017700000, Form::Memory,    2, kBoth, 'B', "as ADD"},
  {"ADD",  005500000, 017700000, Form::Memory,    2, kBoth, 'A', "BR900: 16 us"},
  {"SUC",  005600000, 017700000, Form::Memory,    2, kBoth, 'C', "carry in X bit 0; 920 presence INF"},
  {"ADC",  005700000, 017700000, Form::Memory,    2, kBoth, 'C', "carry in X bit 0; 920 presence INF"},
  {"SKR",  006000000, 017700000, Form::Memory,    3, kBoth, 'C', "read-modify-write"},
  {"MIN",  006100000, 017700000, Form::Memory,    3, kBoth, 'C', "read-modify-write"},
  {"XMA",  006200000, 017700000, Form::Memory,    3, kBoth, 'C', "read-modify-write"},
  {"ADM",  006300000, 017700000, Form::Memory,    3, kBoth, 'C', "read-modify-write"},
  {"MUL",  006400000, 017700000, Form::Memory,    4, kBoth, 'A', "BR900: 32 us (WP: 128 us)"},
  {"DIV",  006500000, 017700000, Form::Memory,   10, kBoth, 'U', "930 ratio to MUL; no 920 figure"},
  {"RSH",  006600000, 017734000, Form::Shift,     2, kBoth, 'U', "flat; per-position cost unknown"},
  {"RCY",  006620000, 017734000, Form::Shift,     2, kBoth, 'U', "flat"},
  {"LRSH", 006624000, 017734000, Form::Shift,     2, kBoth, 'U', "930 instruction, 920 presence INF"},
  {"LSH",  006700000, 017734000, Form::Shift,     2, kBoth, 'U', "flat"},
  {"NOD",  006710000, 017734000, Form::Shift,     2, kBoth, 'U', "flat"},
  {"LCY",  006720000, 017734000, Form::Shift,     2, kBoth, 'U', "flat"},
  {"NODC", 006730000, 017734000, Form::Shift,     2, k930,  'U', "undocumented cyclic NOD of the 930 diagnostics (SIMH)"},
  {"SKM",  007000000, 017700000, Form::Memory,    2, kBoth, 'B', "fetch + read"},
  {"LDX",  007100000, 017700000, Form::Memory,    2, kBoth, 'B', "fetch + read"},
  {"SKA",  007200000, 017700000, Form::Memory,    2, kBoth, 'B', "fetch + read"},
  {"SKG",  007300000, 017700000, Form::Memory,    2, kBoth, 'B', "fetch + read"},
  {"SKD",  007400000, 017700000, Form::Memory,    2, kBoth, 'C', "930 instruction, 920 presence INF"},
  {"LDB",  007500000, 017700000, Form::Memory,    2, kBoth, 'B', "fetch + read"},
  {"LDA",  007600000, 017700000, Form::Memory,    2, kBoth, 'B', "fetch + read"},
  {"EAX",  007700000, 017700000, Form::Memory,    1, kBoth, 'C', "no operand read at the last level"},

  // Register changes (opcode 46), sds920.md §4.9. SYMBOL's combined 910/930 words.
  {"CLA",  004600001, 037777777, Form::Fixed, 1, kBoth, 'C', "clear A"},
  {"CLB",  004600002, 037777777, Form::Fixed, 1, kBoth, 'C', "clear B"},
  {"CLR",  004630003, 037777777, Form::Fixed, 1, kBoth, 'C', "clear A and B"},
  {"CAB",  004600004, 037777777, Form::Fixed, 1, kBoth, 'C', "copy A to B"},
  {"ABC",  004620005, 037777777, Form::Fixed, 1, kBoth, 'C', "A to B, clear A"},
  {"CBA",  004600010, 037777777, Form::Fixed, 1, kBoth, 'C', "copy B to A"},
  {"BAC",  004610012, 037777777, Form::Fixed, 1, kBoth, 'C', "B to A, clear B"},
  {"XAB",  004600014, 037777777, Form::Fixed, 1, kBoth, 'C', "exchange A and B"},
  {"CBX",  004600020, 037777777, Form::Fixed, 1, kBoth, 'C', "copy B to X"},
  {"CXB",  004600040, 037777777, Form::Fixed, 1, kBoth, 'C', "copy X to B"},
  {"XXB",  004600060, 037777777, Form::Fixed, 1, kBoth, 'C', "exchange X and B"},
  {"STE",  004600122, 037777777, Form::Fixed, 1, kBoth, 'C', "B exponent (bits 15-23) to X, clear it in B"},
  {"LDE",  004600140, 037777777, Form::Fixed, 1, kBoth, 'C', "X bits 15-23 into B exponent"},
  {"XEE",  004600160, 037777777, Form::Fixed, 1, kBoth, 'C', "exchange exponents"},
  {"CXA",  004600200, 037777777, Form::Fixed, 1, kBoth, 'C', "copy X to A"},
  {"CAX",  004600400, 037777777, Form::Fixed, 1, kBoth, 'C', "copy A to X"},
  {"XXA",  004600600, 037777777, Form::Fixed, 1, kBoth, 'C', "exchange X and A"},
  {"CNA",  004601000, 037777777, Form::Fixed, 1, kBoth, 'C', "A = -A"},
  {"CLX",  024600000, 037777777, Form::Fixed, 1, kBoth, 'C', "clear X"},

  // System EOM/SKS codes (mode 2), sds920.md §4.11, §7.2. Channel tests for W. SKS is
  // "skip if signal not set" (SDS 910/920/930 manuals, sds920.md §3 and §7.2); they give the
  // tests one word each and say nothing of a word that selects several. We read the
  // selected test lines as one signal: such a word skips only if none of the tested signals
  // is set (inferred; CpuConfig::sks_rule; SIMH 3.8-1 skips if any test would, and lets
  // OVT alone decide when bit 01 is set).
  {"ROV",  000220001, 037777777, Form::Fixed, 1, kBoth, 'C', "reset overflow"},
  {"EIR",  000220002, 037777777, Form::Fixed, 1, kBoth, 'C', "enable interrupts"},
  {"DIR",  000220004, 037777777, Form::Fixed, 1, kBoth, 'C', "disable interrupts"},
  {"REO",  000220010, 037777777, Form::Fixed, 1, kBoth, 'C', "record exponent overflow"},
  {"TOPW", 000214000, 037777777, Form::Fixed, 1, kBoth, 'C', "terminate output on W"},
  {"DSC",  000200000, 037777777, Form::Fixed, 1, kBoth, 'C', "disconnect W"},
  {"OVT",  004020001, 037777777, Form::Fixed, 1, kBoth, 'C', "skip if no overflow, reset OV"},
  {"IDT",  004020002, 037777777, Form::Fixed, 1, kBoth, 'C', "skip if interrupts disabled"},
  {"IET",  004020004, 037777777, Form::Fixed, 1, kBoth, 'C', "skip if interrupts enabled"},
  {"BETW", 004020010, 037777777, Form::Fixed, 1, kBoth, 'C', "skip if no W buffer error"},
  {"BETY", 004020020, 037777777, Form::Fixed, 1, kBoth, 'C', "skip if no Y buffer error"},
  {"BPT4", 004020040, 037777777, Form::Fixed, 1, kBoth, 'C', "skip if breakpoint switch 4 off"},
  {"BPT3", 004020100, 037777777, Form::Fixed, 1, kBoth, 'C', "skip if breakpoint switch 3 off"},
  {"BPT2", 004020200, 037777777, Form::Fixed, 1, kBoth, 'C', "skip if breakpoint switch 2 off"},
  {"BPT1", 004020400, 037777777, Form::Fixed, 1, kBoth, 'C', "skip if breakpoint switch 1 off"},
  {"BRTW", 004021000, 037777777, Form::Fixed, 1, kBoth, 'C', "skip if W buffer not busy"},
  {"BRTY", 004022000, 037777777, Form::Fixed, 1, kBoth, 'C', "skip if Y buffer not busy"},
});
// clang-format on

// The row of `mnemonic` (spelled as in the table) at compile time: a name that is not in
// the table does not compile. isa::row("BPT1").word == 04020400.
consteval const Instruction& row(std::string_view mnemonic) {
  for (const Instruction& in : kTable)
    if (in.mnemonic == mnemonic) return in;
  throw "isa::row: no such mnemonic in kTable";
}
// The address-field bits of a named system word: isa::code("ROV") == 020001.
consteval Word code(std::string_view mnemonic) { return row(mnemonic).word & kAddrMask; }

// The memory-extension field a 930 (SIMH's normal mode) puts into BRM and POP marks: EM3 = 3
// in bits 3-5, EM2 = 2 in bits 6-8, the registers' power-on values (sds920.md §10 item 1).
inline constexpr Word kMarkExtension930 = (Word{3} << 18) | (Word{2} << 15);

// The row that describes `w` best (most mask bits), or nullptr for an unassigned opcode.
// POP words (bit 2 set) have no row: they are decoded by the CPU as programmed operators.
const Instruction* decode(Word w, Model model = k930);
// Row by mnemonic (case-insensitive), or nullptr.
const Instruction* find(std::string_view mnemonic);
// The primary row of a 6-bit opcode, or nullptr if unassigned.
const Instruction* primary(Word opcode);
// Cycles of the primary row of `opcode` (0 if unassigned).
std::uint8_t opcode_cycles(Word opcode);
// Whether the 6-bit opcode is an instruction on `model`.
bool assigned(Word opcode, Model model);

}  // namespace isa
}  // namespace sds
