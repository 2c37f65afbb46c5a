// cpu_ops.h — what each SDS 920 instruction does: one small function per opcode, over the
// registers the run loops keep in host registers, and the list of them (SDS_CPU_OPS) that
// cpu.cpp expands into its dispatch tables and its handlers.
//
//   Regs e{a, b, x, ov, cpu, configuration};   // memory through the Cpu
//   Go g = LDA(e, 0200, loc);         // e.a = M[200]; g.kind == Go::Next
//   Go s = SKE(e, 0200, loc);         // s.kind == Go::Skip when A == M[200]
//   Go j = BRM(e, 0522, 01517);       // M[522] = mark of 1517; j == jump(523)
//   register_change(e, isa::row("XAB").word);   // a constant word folds to A <-> B
//
// Internal to the CPU: only cpu.cpp includes it. Every function is forced inline so that
// the run loops' registers stay in host registers (a body called out of line would pin
// them to memory); semantics and sources as in cpu.h, ../shared/reference/sds920.md §4.
#pragma once

#include <bit>
#include <cstdint>

#include "emulator/arith.h"
#include "emulator/cpu.h"
#include "emulator/isa.h"
#include "emulator/memory.h"
#include "emulator/word.h"

#define SDS_OP [[gnu::always_inline]] inline

namespace sds::ops {

// The run's registers and what an instruction may touch. A run loop makes one of these in
// a local, so that the compiler keeps A, B, X and OV in host registers for the whole run.
struct Regs {
  Word a, b, x;
  Word ov;  // 0 or 1 (a full register: the compiler keeps it in one)
  Cpu& cpu;  // its core memory and pre-decoded instructions
  // The configuration a body needs (constant during a run).
  bool carry_into_x0;
  Word mark_extension;    // memory-extension bits of BRM/POP marks (930: isa::kMarkExtension930)
  std::uint8_t brx_no_branch_extra;

  Word read(Word ea) const { return cpu.mem_.words()[ea]; }  // ea < 040000
  // A write to an installed word; its pre-decoded instruction is decoded again if it runs.
  void write(Word ea, Word v) {
    if (ea < cpu.mem_.size()) cpu.mem_.words()[ea] = v, cpu.handler_[ea] = cpu.decode_label_;
  }
  Word mark(Word loc) const { return (ov ? kSign : 0) | mark_extension | (loc & kAddrMask); }
};

// Where control goes after an instruction, and the cycles it took beyond the table's, in
// one scalar (so that the loops' registers stay registers): the jump target in bits 0-13,
// the kind in bits 14-15, the extra cycles in bits 16-23.
using Go = std::uint32_t;
enum GoKind : Word { kNext = 0, kSkip = 1, kJump = 2 };
SDS_OP constexpr Go next(std::uint8_t extra = 0) { return Go{extra} << 16; }
SDS_OP constexpr Go skip_if(bool c) { return c ? Go{kSkip} << 14 : Go{kNext}; }
SDS_OP constexpr Go jump(Word p) { return (Go{kJump} << 14) | (p & kAddrMask); }
SDS_OP constexpr GoKind kind(Go g) { return static_cast<GoKind>((g >> 14) & 3); }
SDS_OP constexpr Word target(Go g) { return g & kAddrMask; }
SDS_OP constexpr unsigned extra(Go g) { return (g >> 16) & 0377; }

SDS_OP constexpr bool overflowed(Word s1, Word s2, Word sum) {
  return ((~(s1 ^ s2) & (s1 ^ sum)) & kSign) != 0;  // same-sign operands, other-sign sum
}
SDS_OP constexpr Word sext9(Word w) { return (w & 0400) ? (w | ~Word{0777}) & kWordMask : w & 0777; }

// ---- Memory-reference instructions: (registers, effective address, own location) --------

// Loads, stores, exchange.
SDS_OP Go LDA(Regs& e, Word ea, Word) { e.a = e.read(ea); return next(); }
SDS_OP Go LDB(Regs& e, Word ea, Word) { e.b = e.read(ea); return next(); }
SDS_OP Go LDX(Regs& e, Word ea, Word) { e.x = e.read(ea); return next(); }
SDS_OP Go STA(Regs& e, Word ea, Word) { e.write(ea, e.a); return next(); }
SDS_OP Go STB(Regs& e, Word ea, Word) { e.write(ea, e.b); return next(); }
SDS_OP Go STX(Regs& e, Word ea, Word) { e.write(ea, e.x); return next(); }
SDS_OP Go XMA(Regs& e, Word ea, Word) {
  const Word m = e.read(ea);
  e.write(ea, e.a);
  e.a = m;
  return next();
}
// EAX: X bits 10-23 <- EA, bits 0-9 kept (SIMH; 920 open).
SDS_OP Go EAX(Regs& e, Word ea, Word) { e.x = (e.x & ~kAddrMask) | ea; return next(); }

// Logic.
SDS_OP Go ETR(Regs& e, Word ea, Word) { e.a &= e.read(ea); return next(); }
SDS_OP Go MRG(Regs& e, Word ea, Word) { e.a |= e.read(ea); return next(); }
SDS_OP Go EOR(Regs& e, Word ea, Word) { e.a ^= e.read(ea); return next(); }

// Arithmetic. ADD/SUB carry into X bit 0 when configured (920 and 930, cpu.h); ADC/SUC
// take their carry from X bit 0, clear OV first and always set the carry.
SDS_OP void add_into_a(Regs& e, Word m, Word carry_in, bool set_carry) {
  const std::uint32_t t = e.a + m + carry_in;
  const Word sum = t & kWordMask;
  if (overflowed(e.a, m, sum)) e.ov = true;
  if (set_carry) e.x = (t > kWordMask) ? (e.x | kSign) : (e.x & ~kSign);
  e.a = sum;
}
SDS_OP Go ADD(Regs& e, Word ea, Word) { add_into_a(e, e.read(ea), 0, e.carry_into_x0); return next(); }
SDS_OP Go SUB(Regs& e, Word ea, Word) { add_into_a(e, ~e.read(ea) & kWordMask, 1, e.carry_into_x0); return next(); }
SDS_OP Go ADC(Regs& e, Word ea, Word) {
  const Word c = (e.x & kSign) ? 1 : 0;
  e.ov = false;
  add_into_a(e, e.read(ea), c, true);
  return next();
}
SDS_OP Go SUC(Regs& e, Word ea, Word) {
  const Word c = (e.x & kSign) ? 1 : 0;
  e.ov = false;
  add_into_a(e, ~e.read(ea) & kWordMask, c, true);
  return next();
}
SDS_OP Go MIN(Regs& e, Word ea, Word) {
  const Word m = e.read(ea), t = (m + 1) & kWordMask;
  if (overflowed(m, 1, t)) e.ov = true;
  e.write(ea, t);
  return next();
}
SDS_OP Go ADM(Regs& e, Word ea, Word) {
  const Word m = e.read(ea), t = (m + e.a) & kWordMask;
  if (overflowed(m, e.a, t)) e.ov = true;
  e.write(ea, t);
  return next();
}
// MUL and DIV: arith.h, bit-exact and tested against the manual's algorithm.
SDS_OP Go MUL(Regs& e, Word ea, Word) {
  const AB r = multiply(e.a, e.read(ea));
  e.a = r.a, e.b = r.b;
  if (r.overflow) e.ov = true;
  return next();
}
SDS_OP Go DIV(Regs& e, Word ea, Word) {
  const AB r = divide(e.a, e.b, e.read(ea));
  e.a = r.a, e.b = r.b;
  if (r.overflow) e.ov = true;
  return next();
}

// Skips.
SDS_OP Go SKE(Regs& e, Word ea, Word) { return skip_if(e.a == e.read(ea)); }
SDS_OP Go SKB(Regs& e, Word ea, Word) { return skip_if(!(e.b & e.read(ea))); }
SDS_OP Go SKN(Regs& e, Word ea, Word) { return skip_if(e.read(ea) & kSign); }
SDS_OP Go SKM(Regs& e, Word ea, Word) { return skip_if(!((e.a ^ e.read(ea)) & e.b)); }
SDS_OP Go SKA(Regs& e, Word ea, Word) { return skip_if(!(e.a & e.read(ea))); }
SDS_OP Go SKG(Regs& e, Word ea, Word) { return skip_if(to_signed(e.a) > to_signed(e.read(ea))); }
// SKR: M-1, skip if negative.
SDS_OP Go SKR(Regs& e, Word ea, Word) {
  const Word m = e.read(ea), t = (m + kWordMask) & kWordMask;
  if (overflowed(m, kWordMask, t)) e.ov = true;
  e.write(ea, t);
  return skip_if(t & kSign);
}
// SKD: compare exponents (bits 15-23); X gets the difference of the whole words, as SIMH
// does (sds_diag #37: "SKD sets all 24b of X").
SDS_OP Go SKD(Regs& e, Word ea, Word) {
  const Word m = e.read(ea);
  const bool less = to_signed(sext9(e.b)) < to_signed(sext9(m));
  e.x = (less ? m - e.b : e.b - m) & kWordMask;
  return skip_if(less);
}

// Branches.
SDS_OP Go BRU(Regs&, Word ea, Word) { return jump(ea); }
// BRX: X+1; branch if bit 9 of the new X is set; one more cycle when it does not.
SDS_OP Go BRX(Regs& e, Word ea, Word) {
  e.x = (e.x + 1) & kWordMask;
  if (e.x & kIndirectBit) return jump(ea);
  return next(e.brx_no_branch_extra);
}
// BRM: the mark (OV, memory extension, own location) into M, continue at M+1.
SDS_OP Go BRM(Regs& e, Word ea, Word loc) {
  e.write(ea, e.mark(loc));
  return jump(ea + 1);
}
// BRR: continue at M+1; OV <- OV or M bit 0.
SDS_OP Go BRR(Regs& e, Word ea, Word) {
  const Word m = e.read(ea);
  if (m & kSign) e.ov = true;
  return jump(m + 1);
}

// Programmed operator (sds920.md §5): mark in location 0 (indirect bit set, so that
// `EAX* 0` and `LDA* 0` reach the operand), OV off, continue at 0100 + op.
SDS_OP Go POP(Regs& e, Word op, Word loc) {
  e.write(0, e.mark(loc) | kIndirectBit);
  e.ov = false;
  return jump(0100 | (op & 077));
}

// ---- Shifts (sds920.md §4.8): the count is the effective address's bits 15-23 ------------

constexpr Word kShiftCountMask = 0777;
constexpr std::uint64_t kAbMask = (std::uint64_t{1} << 48) - 1;
constexpr std::uint64_t kAbSign = std::uint64_t{1} << 47;

SDS_OP std::uint64_t ab(const Regs& e) { return (std::uint64_t{e.a} << 24) | e.b; }
SDS_OP void set_ab(Regs& e, std::uint64_t v) {
  e.a = static_cast<Word>(v >> 24);
  e.b = static_cast<Word>(v & kWordMask);
}
// RSH: arithmetic right; 48 or more fill A and B with the sign (SIMH 3.8-1 leaves B = 0).
SDS_OP void RSH(Regs& e, unsigned n) {
  const std::uint64_t v = ab(e);
  const bool neg = v & kAbSign;
  if (n >= 48) set_ab(e, neg ? kAbMask : 0);
  else if (n) set_ab(e, ((v >> n) | (neg ? (kAbMask << (48 - n)) : 0)) & kAbMask);
}
// RCY: rotate right, count mod 48 (sds_diag #16).
SDS_OP void RCY(Regs& e, unsigned n) {
  n %= 48;
  if (n) set_ab(e, ((ab(e) >> n) | (ab(e) << (48 - n))) & kAbMask);
}
SDS_OP void LRSH(Regs& e, unsigned n) { set_ab(e, n >= 48 ? 0 : ab(e) >> n); }
SDS_OP void LCY(Regs& e, unsigned n) {
  n %= 48;
  if (n) set_ab(e, ((ab(e) << n) | (ab(e) >> (48 - n))) & kAbMask);
}
// LSH: OV if bit 0 ever differs from the original sign.
SDS_OP void LSH(Regs& e, unsigned n) {
  if (n > 48) n = 48;
  if (!n) return;
  const std::uint64_t v = ab(e);
  const std::uint64_t lost = n == 48 ? v : v >> (47 - n);  // sign + the bits that pass it
  const std::uint64_t width_mask = n == 48 ? kAbMask : ((std::uint64_t{1} << (n + 1)) - 1);
  if (n == 48 ? v != 0 : (lost != 0 && lost != width_mask)) e.ov = true;
  set_ab(e, n == 48 ? 0 : (v << n) & kAbMask);
}
// NOD: normalize, X counts the shifts down. NODC (930 diagnostics) rotates: B bit 23 takes
// the old A bit 0.
SDS_OP void normalize(Regs& e, unsigned n, std::uint64_t fill) {
  std::uint64_t v = ab(e);
  unsigned done = 0;
  while (done < n && !(((v >> 47) ^ (v >> 46)) & 1)) v = ((v << 1) | (fill & (v >> 47))) & kAbMask, ++done;
  set_ab(e, v);
  e.x = (e.x - done) & kWordMask;
}
// NOD in one step: it shifts while bits 0 and 1 of AB agree, that is up to the first pair of
// neighbouring bits that differ, counted from the top (bit j of `differ`: AB bits j and j-1,
// bit 0: AB bit 47 against the zero shifted in); AB = 0 shifts all n times.
SDS_OP void NOD(Regs& e, unsigned n) {
  const std::uint64_t v = ab(e);
  const std::uint64_t differ = (v ^ (v << 1)) & kAbMask;
  const unsigned agree = differ ? static_cast<unsigned>(std::countl_zero(differ << 16)) : n;
  const unsigned done = agree < n ? agree : n;
  set_ab(e, done >= 48 ? 0 : (v << done) & kAbMask);
  e.x = (e.x - done) & kWordMask;
}
SDS_OP void NODC(Regs& e, unsigned n) { normalize(e, n, 1); }

// The sub-operation (address bits 10-12) of a shift word, and whether it names a row.
SDS_OP constexpr Word shift_sub(Word ea) { return (ea >> 11) & 7; }

// ---- Register change (sds920.md §4.9): micro-operations in the address field -------------
// Bits 9-13 are ignored (SYMBOL's 910-compatible words); the index bit clears X. A word
// known at compile time (a named row) folds to its few moves.
SDS_OP void register_change(Regs& e, Word inst) {
  const Word f = inst & 01777;
  const Word a = e.a, b = e.b, x = e.x;
  const bool exponent_only = f & 0100;
  if (f & (01 | 010 | 0200 | 01000)) {
    const Word n = ((f & 01000) ? negate(a) : 0) | ((f & 0200) ? x : 0) | ((f & 010) ? b : 0);
    e.a = exponent_only ? ((a & ~Word{0777}) | (n & 0777)) : n;
  }
  if (f & (02 | 04 | 040)) {
    const Word n = ((f & 040) ? x : 0) | ((f & 04) ? a : 0);
    e.b = exponent_only ? ((b & ~Word{0777}) | (n & 0777)) : n;
  }
  if ((inst & kIndexBit) || (f & (0400 | 020))) {
    const Word n = ((f & 0400) ? a : 0) | ((f & 020) ? b : 0);
    e.x = exponent_only ? sext9(n) : n;
  }
}

// ---- System EOM codes (sds920.md §4.11, §7.2): the CPU's, in a mode-2 word's address bits --

constexpr Word kModeMask = 030000;
constexpr Word kSystemMode = isa::code("ROV") & kModeMask;  // EOM/SKS 2xxxx
constexpr Word kEomCpuCodes =
    (isa::code("ROV") | isa::code("EIR") | isa::code("DIR") | isa::code("REO")) & ~kModeMask;

// ROV, EIR, DIR, REO, any combination; a word known at compile time folds (ROV: OV off).
SDS_OP void system_eom(Regs& e, bool& interrupts_enabled, Word f) {
  if (f & isa::code("ROV") & ~kModeMask) e.ov = false;
  if (f & isa::code("EIR") & ~kModeMask) interrupts_enabled = true;
  if (f & isa::code("DIR") & ~kModeMask) interrupts_enabled = false;
  if ((f & isa::code("REO") & ~kModeMask) && (((e.x >> 9) ^ (e.x >> 8)) & 1)) e.ov = true;  // X bits 14, 15 differ
}

// ---- System SKS words (sds920.md §7.2): the CPU's signals, in a mode-2 word's address bits --

// A word without the index bit (the 930's channel bit) in system mode.
SDS_OP constexpr bool is_system(Word inst) { return (inst & kModeMask) == kSystemMode && !(inst & kIndexBit); }
constexpr Word kSksOvt = isa::code("OVT") & ~kModeMask, kSksIdt = isa::code("IDT") & ~kModeMask,
               kSksIet = isa::code("IET") & ~kModeMask;
constexpr Word kSksBpt[5] = {0, isa::code("BPT1") & ~kModeMask, isa::code("BPT2") & ~kModeMask,
                             isa::code("BPT3") & ~kModeMask, isa::code("BPT4") & ~kModeMask};
// The W/Y buffer tests, which only the bus can answer.
constexpr Word kSksChannelTests[] = {isa::code("BETW") & ~kModeMask, isa::code("BETY") & ~kModeMask,
                                     isa::code("BRTW") & ~kModeMask, isa::code("BRTY") & ~kModeMask};
constexpr Word kSksChannelCodes = kSksChannelTests[0] | kSksChannelTests[1] | kSksChannelTests[2] | kSksChannelTests[3];

// Whether a system SKS with test bits `f` skips, given what its buffer tests answered (`any`:
// some calls for a skip, `all`: every one does; true, true when it has none), and the CPU's
// signals: OV (which OVT resets in any case), the interrupt enable, the breakpoint switches
// (bit n-1: switch n). CpuConfig::sks_rule combines them (cpu.h SksRule).
SDS_OP bool system_sks(Regs& e, Word f, bool interrupts_enabled, unsigned switches, SksRule rule, bool any, bool all) {
  auto tested = [&](bool skip) { any = any || skip, all = all && skip; };
  const bool ov = e.ov;
  if (f & kSksOvt) tested(!ov), e.ov = false;
  if (f & kSksIdt) tested(!interrupts_enabled);
  if (f & kSksIet) tested(interrupts_enabled);
  for (int n = 1; n <= 4; ++n)
    if (f & kSksBpt[n]) tested(!((switches >> (n - 1)) & 1));
  return rule == SksRule::Simh ? ((f & kSksOvt) ? !ov : any) : all;
}

}  // namespace sds::ops

// ---- The handler list ----------------------------------------------------------------------
// One entry per primary row of isa::kTable (the shift opcodes by their sub-operation-0 rows,
// RSH and LSH), in opcode order, with how the run loops call it:
//   Memory    effective address, then the body above: Go OP(regs, ea, loc)
//   Shift     the shift address rule, then the body for the sub-operation
//   Register  RCH: register_change(regs, word)
//   Io        out of line through the bus: EOM, EOD, SKS (code in the address), MIW, MIY,
//             WIM, YIM, POT, PIN (effective address), see Cpu::io_*
//   Special   HLT, NOP, EXU: written in the loops
// cpu.cpp checks at compile time that the list and the table name the same opcodes.
#define SDS_CPU_OPS(X)                                                                      \
  X(HLT, Special) X(BRU, Memory) X(EOM, Io) X(EOD, Io) X(MIY, Io) X(MIW, Io) X(POT, Io)      \
  X(ETR, Memory) X(MRG, Memory) X(EOR, Memory) X(NOP, Special) X(EXU, Special) X(YIM, Io)    \
  X(WIM, Io) X(PIN, Io) X(STA, Memory) X(STB, Memory) X(STX, Memory) X(SKS, Io)              \
  X(BRX, Memory) X(BRM, Memory) X(RCH, Register) X(SKE, Memory) X(BRR, Memory)               \
  X(SKB, Memory) X(SKN, Memory) X(SUB, Memory) X(ADD, Memory) X(SUC, Memory) X(ADC, Memory)  \
  X(SKR, Memory) X(MIN, Memory) X(XMA, Memory) X(ADM, Memory) X(MUL, Memory) X(DIV, Memory)  \
  X(RSH, Shift) X(LSH, Shift) X(SKM, Memory) X(LDX, Memory) X(SKA, Memory) X(SKG, Memory)    \
  X(SKD, Memory) X(LDB, Memory) X(LDA, Memory) X(EAX, Memory)

// Named shift rows (isa::kTable, Form::Shift) and named register-change rows (Form::Fixed in
// opcode 046): the pre-decoded loop gives each its own handler, its body folded from the
// row's word.
#define SDS_CPU_SHIFTS(X) X(RSH) X(RCY) X(LRSH) X(LSH) X(NOD) X(LCY) X(NODC)
// Named system words the pre-decoded loop runs in line (the rest go out through io_EOM; a
// system SKS without buffer tests runs in line too, sks_cpu).
#define SDS_CPU_SYSTEM_EOMS(X) X(ROV)
#define SDS_CPU_REGISTER_CHANGES(X)                                                          \
  X(CLA) X(CLB) X(CLR) X(CAB) X(ABC) X(CBA) X(BAC) X(XAB) X(CBX) X(CXB) X(XXB) X(STE) X(LDE) \
  X(XEE) X(CXA) X(CAX) X(XXA) X(CNA) X(CLX)
// Register-change words that are no named row but that the FORTRAN run-time executes often
// (measured in `reproduce odp`: 04600022 clears B after copying it to X, 04600501 puts A's
// exponent in X and clears A, ...): each gets its own handler too, its body folded from the
// word, instead of the general one's tests of every micro-operation bit.
#define SDS_CPU_REGISTER_CHANGE_WORDS(X) \
  X(04600022) X(04600222) X(04600501) X(04600401) X(24600140) X(04600061) X(04600102) X(04600450) X(04600101) X(04600202)
