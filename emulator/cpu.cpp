// cpu.cpp — fetch, effective address, execute. See cpu.h for the model and its limits.
#include "emulator/cpu.h"

#include "emulator/arith.h"

#include <algorithm>
#include <cmath>

namespace sds {
namespace {

constexpr Word kShiftCountMask = 0777;  // bits 15-23
constexpr std::uint64_t kAbMask = (std::uint64_t{1} << 48) - 1;
constexpr std::uint64_t kAbSign = std::uint64_t{1} << 47;

constexpr bool overflowed(Word s1, Word s2, Word sum) {
  return ((~(s1 ^ s2) & (s1 ^ sum)) & kSign) != 0;  // same-sign operands, other-sign sum
}
constexpr Word sext9(Word w) { return (w & 0400) ? (w | ~Word{0777}) & kWordMask : w & 0777; }

}  // namespace

Cpu::Cpu(CpuConfig cfg) { configure(cfg); }

void Cpu::configure(const CpuConfig& cfg) {
  cfg_ = cfg;
  // Base cost of every opcode from the ISA table, with the configurable guesses applied.
  for (Word op = 0; op < 64; ++op) base_cycles_[op] = isa::opcode_cycles(op);
  if (cfg_.mul_cycles) base_cycles_[064] = cfg_.mul_cycles;
  if (cfg_.div_cycles) base_cycles_[065] = cfg_.div_cycles;
  if (cfg_.shift_cycles) base_cycles_[066] = base_cycles_[067] = cfg_.shift_cycles;
  for (Word op = 64; op < 128; ++op) base_cycles_[op] = cfg_.pop_cycles;
}

void Cpu::reset() {
  r_ = Registers{};
  interrupts_enabled_ = false;
}

void Cpu::set_breakpoint(Word addr, bool on) {
  auto& b = breakpoints_[addr & kAddrMask];
  if (b != on) breakpoint_count_ += on ? 1 : -1;
  b = on;
}

void Cpu::clear_breakpoints() {
  std::fill(breakpoints_.begin(), breakpoints_.end(), 0);
  breakpoint_count_ = 0;
}

std::vector<Word> Cpu::breakpoints() const {
  std::vector<Word> v;
  for (Word a = 0; a < breakpoints_.size(); ++a)
    if (breakpoints_[a]) v.push_back(a);
  return v;
}

void Cpu::set_history(std::size_t n) {
  history_.assign(n, HistoryEntry{});
  history_next_ = history_filled_ = 0;
}

std::vector<HistoryEntry> Cpu::history(std::size_t n) const {
  n = std::min(n, history_filled_);
  std::vector<HistoryEntry> v;
  v.reserve(n);
  for (std::size_t i = n; i > 0; --i)
    v.push_back(history_[(history_next_ + history_.size() - i) % history_.size()]);
  return v;
}

Stop Cpu::run(std::uint64_t max_instructions, Cycle cycle_limit) {
  interrupt_requested_ = false;
  if (breakpoint_count_ || !history_.empty() || profiler_)
    return run_loop<true>(max_instructions, cycle_limit);
  return run_loop<false>(max_instructions, cycle_limit);
}

Stop Cpu::step(std::uint64_t n) {
  Stop s = run(n);
  return s;
}

Cpu::Exec Cpu::stop(StopReason why, Word p, std::string message) {
  // An instruction that cannot execute leaves P on itself, so the operator sees it and
  // RUN retries it (SIMH does the same); HLT leaves P on the next word.
  if (why != StopReason::Halt) r_.p = p;
  stop_ = Stop{why, p, std::move(message)};
  return Exec::Stopped;
}

// Effective address, sds920.md §2.2: index before indirect, at every level.
bool Cpu::effective(Word w, Word& ea) {
  Word e = w & kAddrMask;
  if (w & kIndexBit) e = (e + r_.x) & kAddrMask;
  for (int level = 0; w & kIndirectBit; ++level) {
    if (level >= cfg_.indirect_limit) return false;
    charge(1);  // one memory cycle per indirect level (timing grade C)
    w = mem_.read(e);
    e = w & kAddrMask;
    if (w & kIndexBit) e = (e + r_.x) & kAddrMask;
  }
  ea = e;
  return true;
}

// Shift address, sds920.md §2.3: the last (direct) level indexes only the count field.
bool Cpu::effective_shift(Word w, Word& ea) {
  Word e = w & kAddrMask;
  for (int level = 0; w & kIndirectBit; ++level) {
    if (level >= cfg_.indirect_limit) return false;
    if (w & kIndexBit) e = (e + r_.x) & kAddrMask;
    charge(1);
    w = mem_.read(e);
    e = w & kAddrMask;
  }
  if (w & kIndexBit) e = (e & ~kShiftCountMask) | ((e + r_.x) & kShiftCountMask);
  ea = e;
  return true;
}

Word Cpu::mark(Word loc) const {
  return (r_.ov ? kSign : 0) | (cfg_.em_bits_in_marks ? 03200000 : 0) | (loc & kAddrMask);
}

Cpu::Exec Cpu::io_wait(const IoStatus& st, Word loc) {
  switch (st.kind) {
    case IoStatus::Done:
      // A device may ask for a stop (the console's EXPECT matched a typed character):
      // honour it at once, not at the end of the run loop's chunk.
      if (interrupt_requested_) return stop(StopReason::Interrupted, r_.p);
      return Exec::Next;
    case IoStatus::Wait:
      // Interlocked buffer instruction: the CPU stands still until the device is ready,
      // then executes the instruction again.
      wait_until(st.until);
      r_.p = loc;
      if (interrupt_requested_) return stop(StopReason::Interrupted, loc);
      return Exec::Next;
    case IoStatus::Stall: return stop(StopReason::IoStall, loc, st.message);
    case IoStatus::Error: return stop(StopReason::IoError, loc, st.message);
  }
  return Exec::Next;
}

[[gnu::always_inline]] inline Cpu::Exec Cpu::execute(Word inst, Word loc, int exu_depth) {
  const Word op7 = (inst >> 15) & 0177;  // P bit + opcode
  charge(base_cycles_[op7]);
  Word ea = 0;

#define SDS_EA()                                                                 \
  do {                                                                           \
    if (!effective(inst, ea)) return stop(StopReason::IndirectLimit, loc);       \
    last_ea_ = ea;                                                               \
  } while (0)

  switch (op7) {
    case 000:  // HLT
      return stop(StopReason::Halt, r_.p);
    case 001:  // BRU
      SDS_EA();
      r_.p = ea;
      return Exec::Next;
    case 002:  // EOM
      return system_eom(inst, loc);
    case 006:  // EOD (930)
      if (!(cfg_.model & k930)) break;
      return io_wait(bus_->eom(inst, cycles_), loc);
    case 010:  // MIY
    case 012:  // MIW
      SDS_EA();
      return io_wait(bus_->to_buffer(op7 == 012 ? Channel::W : Channel::Y, mem_.read(ea), cycles_),
                     loc);
    case 013: {  // POT
      SDS_EA();
      return io_wait(bus_->pot(mem_.read(ea), cycles_), loc);
    }
    case 014: SDS_EA(); r_.a &= mem_.read(ea); return Exec::Next;  // ETR
    case 016: SDS_EA(); r_.a |= mem_.read(ea); return Exec::Next;  // MRG
    case 017: SDS_EA(); r_.a ^= mem_.read(ea); return Exec::Next;  // EOR
    case 020: return Exec::Next;                                   // NOP
    case 023:  // EXU: execute M[EA] as if it stood here
      SDS_EA();
      if (exu_depth >= cfg_.indirect_limit) return stop(StopReason::IndirectLimit, loc);
      return execute_target(mem_.read(ea), loc, exu_depth + 1);
    case 030:  // YIM
    case 032: {  // WIM
      SDS_EA();
      Word v = 0;
      IoStatus st = bus_->from_buffer(op7 == 032 ? Channel::W : Channel::Y, v, cycles_);
      if (st.kind == IoStatus::Done) mem_.write(ea, v);
      return io_wait(st, loc);
    }
    case 033: {  // PIN
      SDS_EA();
      Word v = 0;
      IoStatus st = bus_->pin(v, cycles_);
      if (st.kind == IoStatus::Done) mem_.write(ea, v);
      return io_wait(st, loc);
    }
    case 035: SDS_EA(); mem_.write(ea, r_.a); return Exec::Next;  // STA
    case 036: SDS_EA(); mem_.write(ea, r_.b); return Exec::Next;  // STB
    case 037: SDS_EA(); mem_.write(ea, r_.x); return Exec::Next;  // STX
    case 040:  // SKS
      return system_sks(inst, loc);
    case 041:  // BRX: X+1; branch if bit 9 of the new X is set
      SDS_EA();
      r_.x = (r_.x + 1) & kWordMask;
      if (r_.x & kIndirectBit) r_.p = ea;
      else charge(cfg_.brx_no_branch_extra);
      return Exec::Next;
    case 043:  // BRM
      SDS_EA();
      mem_.write(ea, mark(loc));
      r_.p = (ea + 1) & kAddrMask;
      return Exec::Next;
    case 046:  // RCH
      register_change(inst);
      return Exec::Next;
    case 050: SDS_EA(); if (r_.a == mem_.read(ea)) r_.p = (r_.p + 1) & kAddrMask; return Exec::Next;  // SKE
    case 051: {  // BRR
      SDS_EA();
      Word m = mem_.read(ea);
      r_.p = (m + 1) & kAddrMask;
      if (m & kSign) r_.ov = true;
      return Exec::Next;
    }
    case 052: SDS_EA(); if (!(r_.b & mem_.read(ea))) r_.p = (r_.p + 1) & kAddrMask; return Exec::Next;  // SKB
    case 053: SDS_EA(); if (mem_.read(ea) & kSign) r_.p = (r_.p + 1) & kAddrMask; return Exec::Next;  // SKN
    case 054:    // SUB
    case 055:    // ADD
    case 056:    // SUC
    case 057: {  // ADC
      SDS_EA();
      const Word m = (op7 == 054 || op7 == 056) ? (~mem_.read(ea) & kWordMask) : mem_.read(ea);
      const bool with_carry = op7 >= 056;
      Word carry_in = op7 == 054 ? 1 : 0;
      if (with_carry) carry_in = (r_.x & kSign) ? 1 : 0, r_.ov = false;  // ADC/SUC clear OV
      const std::uint32_t t = r_.a + m + carry_in;
      const Word sum = t & kWordMask;
      if (overflowed(r_.a, m, sum)) r_.ov = true;
      if (with_carry || cfg_.carry_into_x0)
        r_.x = (t > kWordMask) ? (r_.x | kSign) : (r_.x & ~kSign);
      r_.a = sum;
      return Exec::Next;
    }
    case 060: {  // SKR: M-1, skip if negative
      SDS_EA();
      const Word m = mem_.read(ea), t = (m + kWordMask) & kWordMask;
      if (overflowed(m, kWordMask, t)) r_.ov = true;
      mem_.write(ea, t);
      if (t & kSign) r_.p = (r_.p + 1) & kAddrMask;
      return Exec::Next;
    }
    case 061: {  // MIN
      SDS_EA();
      const Word m = mem_.read(ea), t = (m + 1) & kWordMask;
      if (overflowed(m, 1, t)) r_.ov = true;
      mem_.write(ea, t);
      return Exec::Next;
    }
    case 062: {  // XMA
      SDS_EA();
      const Word m = mem_.read(ea);
      mem_.write(ea, r_.a);
      r_.a = m;
      return Exec::Next;
    }
    case 063: {  // ADM
      SDS_EA();
      const Word m = mem_.read(ea), t = (m + r_.a) & kWordMask;
      if (overflowed(m, r_.a, t)) r_.ov = true;
      mem_.write(ea, t);
      return Exec::Next;
    }
    case 064: SDS_EA(); multiply(mem_.read(ea)); return Exec::Next;  // MUL
    case 065: SDS_EA(); divide(mem_.read(ea)); return Exec::Next;    // DIV
    case 066:    // RSH, RCY, LRSH
    case 067: {  // LSH, LCY, NOD
      if (!effective_shift(inst, ea)) return stop(StopReason::IndirectLimit, loc);
      last_ea_ = ea;
      const Word sub = (ea >> 11) & 7;
      const bool valid = op7 == 066 ? (sub == 0 || sub == 4 || sub == 5)
                                    : (sub == 0 || sub == 2 || sub == 4 || (sub == 6 && (cfg_.model & k930)));
      if (!valid) break;
      if (cfg_.shift_cycles_per_position > 0)
        charge(static_cast<unsigned>(std::ceil((ea & kShiftCountMask) * cfg_.shift_cycles_per_position)));
      if (op7 == 066) shift_right(inst, ea);
      else shift_left(inst, ea);
      return Exec::Next;
    }
    case 070: SDS_EA(); if (!((r_.a ^ mem_.read(ea)) & r_.b)) r_.p = (r_.p + 1) & kAddrMask; return Exec::Next;  // SKM
    case 071: SDS_EA(); r_.x = mem_.read(ea); return Exec::Next;  // LDX
    case 072: SDS_EA(); if (!(r_.a & mem_.read(ea))) r_.p = (r_.p + 1) & kAddrMask; return Exec::Next;  // SKA
    case 073:  // SKG: signed A > M
      SDS_EA();
      if (to_signed(r_.a) > to_signed(mem_.read(ea))) r_.p = (r_.p + 1) & kAddrMask;
      return Exec::Next;
    case 074: {  // SKD: compare exponents (bits 15-23); X gets the difference of the whole
                 // words, as SIMH does (sds_diag #37: "SKD sets all 24b of X")
      SDS_EA();
      const Word m = mem_.read(ea);
      if (to_signed(sext9(r_.b)) < to_signed(sext9(m))) {
        r_.x = (m - r_.b) & kWordMask;
        r_.p = (r_.p + 1) & kAddrMask;
      } else {
        r_.x = (r_.b - m) & kWordMask;
      }
      return Exec::Next;
    }
    case 075: SDS_EA(); r_.b = mem_.read(ea); return Exec::Next;  // LDB
    case 076: SDS_EA(); r_.a = mem_.read(ea); return Exec::Next;  // LDA
    case 077:  // EAX: X bits 10-23 <- EA, bits 0-9 kept (SIMH; 920 open)
      SDS_EA();
      r_.x = (r_.x & ~kAddrMask) | ea;
      return Exec::Next;
    default:
      if (op7 >= 0100) {  // programmed operator: mark in 0, OV off, go to 0100+op
        mem_.write(0, mark(loc) | kIndirectBit);
        r_.ov = false;
        r_.p = 0100 | (op7 & 077);
        return Exec::Next;
      }
      break;
  }
#undef SDS_EA
  // Unassigned opcode (or an invalid shift/EOD on this model).
  if (!cfg_.unassigned_stops) return Exec::Next;
  return stop(StopReason::Unassigned, loc);
}

Cpu::Exec Cpu::execute_target(Word inst, Word loc, int exu_depth) {
  return execute(inst, loc, exu_depth);
}

// The hot loop. kDebug adds breakpoints, history and the profile; both loops check the
// instruction budget, the cycle limit (one compare per instruction, so that a program
// can be run in slices of emulated time at full speed) and, once per chunk, the host's
// stop request. `instructions` counts fetches from P: an EXU and its target count as one.
template <bool kDebug>
Stop Cpu::run_loop(std::uint64_t budget, Cycle cycle_limit) {
  constexpr std::uint64_t kChunk = 4096;
  stop_ = Stop{};
  if (!cycle_limit) cycle_limit = ~Cycle{0};
  bool first = true;  // a run that starts on a breakpoint executes it (as SIMH does)
  while (budget) {
    if (interrupt_requested_) return stop(StopReason::Interrupted, r_.p), stop_;
    const std::uint64_t chunk = budget < kChunk ? budget : kChunk;
    std::uint64_t left = chunk;
    while (left) {
      const Word loc = r_.p;
      if constexpr (kDebug) {  // a breakpoint before the time limit, as before
        if (!first && breakpoints_[loc]) {
          instructions_ += chunk - left;
          return stop(StopReason::Breakpoint, loc), stop_;
        }
        first = false;
      }
      if (cycles_ >= cycle_limit) {
        instructions_ += chunk - left;
        return stop(StopReason::CycleLimit, loc), stop_;
      }
      const Word inst = mem_.read(loc);
      r_.p = (loc + 1) & kAddrMask;
      --left;
      Exec e;
      if constexpr (kDebug) {
        const Registers before = r_;
        const Cycle c0 = cycles_, w0 = waited_;
        e = execute(inst, loc, 0);
        if (profiler_) profiler_->charge(loc, cycles_ - c0, waited_ - w0);
        if (!history_.empty()) {
          history_[history_next_] = {loc, inst, before.a, before.b, before.x, last_ea_, before.ov};
          history_next_ = (history_next_ + 1) % history_.size();
          history_filled_ = std::min(history_filled_ + 1, history_.size());
        }
      } else {
        e = execute(inst, loc, 0);
      }
      if (e == Exec::Stopped) {
        instructions_ += chunk - left;
        return stop_;
      }
    }
    instructions_ += chunk;
    budget -= chunk;
  }
  stop_ = Stop{StopReason::StepDone, r_.p, {}};
  return stop_;
}

void Cpu::register_change(Word inst) {
  const Word f = inst & 01777;  // bits 9-13 ignored: SYMBOL's 910-compatible words
  const Word a = r_.a, b = r_.b, x = r_.x;
  const bool exponent_only = f & 0100;
  if (f & (01 | 010 | 0200 | 01000)) {
    Word n = ((f & 01000) ? negate(a) : 0) | ((f & 0200) ? x : 0) | ((f & 010) ? b : 0);
    r_.a = exponent_only ? ((a & ~Word{0777}) | (n & 0777)) : n;
  }
  if (f & (02 | 04 | 040)) {
    Word n = ((f & 040) ? x : 0) | ((f & 04) ? a : 0);
    r_.b = exponent_only ? ((b & ~Word{0777}) | (n & 0777)) : n;
  }
  if ((inst & kIndexBit) || (f & (0400 | 020))) {
    Word n = ((f & 0400) ? a : 0) | ((f & 020) ? b : 0);
    r_.x = exponent_only ? sext9(n) : n;
  }
}

void Cpu::shift_right(Word, Word ea) {
  const Word sub = (ea >> 11) & 7;
  unsigned n = ea & kShiftCountMask;
  std::uint64_t ab = (std::uint64_t{r_.a} << 24) | r_.b;
  if (sub == 4) {  // RCY: rotate, count mod 48 (sds_diag #16)
    n %= 48;
    if (n) ab = ((ab >> n) | (ab << (48 - n))) & kAbMask;
  } else if (sub == 5) {  // LRSH
    ab = n >= 48 ? 0 : ab >> n;
  } else {  // RSH: arithmetic
    const bool neg = ab & kAbSign;
    if (n >= 48) ab = neg ? kAbMask : 0;
    else if (n) ab = ((ab >> n) | (neg ? (kAbMask << (48 - n)) : 0)) & kAbMask;
  }
  r_.a = static_cast<Word>(ab >> 24);
  r_.b = static_cast<Word>(ab & kWordMask);
}

void Cpu::shift_left(Word, Word ea) {
  const Word sub = (ea >> 11) & 7;
  unsigned n = ea & kShiftCountMask;
  std::uint64_t ab = (std::uint64_t{r_.a} << 24) | r_.b;
  if (sub == 4) {  // LCY
    n %= 48;
    if (n) ab = ((ab << n) | (ab >> (48 - n))) & kAbMask;
  } else if (sub == 2 || sub == 6) {  // NOD: normalize, X counts the shifts down
    // Sub-op 6 (930 diagnostics) rotates: B bit 23 takes the old A bit 0.
    const std::uint64_t fill = sub == 6 ? 1 : 0;
    unsigned done = 0;
    while (done < n && !(((ab >> 47) ^ (ab >> 46)) & 1))
      ab = ((ab << 1) | (fill & (ab >> 47))) & kAbMask, ++done;
    r_.x = (r_.x - done) & kWordMask;
  } else {  // LSH: OV if bit 0 ever differs from the original sign
    if (n > 48) n = 48;
    if (n) {
      const std::uint64_t lost = n == 48 ? ab : ab >> (47 - n);  // sign + the bits that pass it
      const std::uint64_t width_mask = n == 48 ? kAbMask : ((std::uint64_t{1} << (n + 1)) - 1);
      if (n == 48 ? ab != 0 : (lost != 0 && lost != width_mask)) r_.ov = true;
      ab = n == 48 ? 0 : (ab << n) & kAbMask;
    }
  }
  r_.a = static_cast<Word>(ab >> 24);
  r_.b = static_cast<Word>(ab & kWordMask);
}

// MUL and DIV live in arith.h, where they are tested bit for bit.
void Cpu::multiply(Word m) {
  const AB r = sds::multiply(r_.a, m);
  r_.a = r.a, r_.b = r.b;
  if (r.overflow) r_.ov = true;
}

void Cpu::divide(Word m) {
  const AB r = sds::divide(r_.a, r_.b, m);
  r_.a = r.a, r_.b = r.b;
  if (r.overflow) r_.ov = true;
}

// EOM mode 2 (sds920.md §4.11, §7.2): the CPU's own system codes.
Cpu::Exec Cpu::system_eom(Word inst, Word loc) {
  const Word f = inst & kAddrMask;
  const bool system = ((f >> 12) & 3) == 2 && !(inst & kIndexBit) && !(f & 0100);
  if (!system) return io_wait(bus_->eom(inst, cycles_), loc);
  if (f & 01) r_.ov = false;                      // ROV
  if (f & 02) interrupts_enabled_ = true;         // EIR
  if (f & 04) interrupts_enabled_ = false;        // DIR
  if (f & 010) {                                  // REO: X bits 14, 15 differ
    if (((r_.x >> 9) ^ (r_.x >> 8)) & 1) r_.ov = true;
  }
  if (f & ~Word{020017}) return io_wait(bus_->eom(inst, cycles_), loc);  // clock etc.
  return Exec::Next;
}

// SKS mode 2: overflow, interrupt and breakpoint-switch tests; the rest go to the bus.
// Several tested signals: skip only if every one of them calls for a skip.
Cpu::Exec Cpu::system_sks(Word inst, Word loc) {
  const Word f = inst & kAddrMask;
  const bool system = ((f >> 12) & 3) == 2 && !(inst & kIndexBit) && !(f & 0100) && !(f & 03030);
  if (!system) {
    bool skip = false;
    IoStatus st = bus_->sks(inst, cycles_, skip);
    if (st.kind == IoStatus::Done && skip) r_.p = (r_.p + 1) & kAddrMask;
    return io_wait(st, loc);
  }
  bool skip = true;
  if (f & 01) skip = skip && !r_.ov, r_.ov = false;  // OVT
  if (f & 02) skip = skip && !interrupts_enabled_;   // IDT
  if (f & 04) skip = skip && interrupts_enabled_;    // IET
  for (int n = 1; n <= 4; ++n)
    if (f & (0400 >> (n - 1))) skip = skip && !breakpoint_switch(n);
  if (skip) r_.p = (r_.p + 1) & kAddrMask;
  return Exec::Next;
}

}  // namespace sds
