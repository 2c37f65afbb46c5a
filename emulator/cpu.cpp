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

void Cpu::store_state(Word a, Word b, Word x, Word p, bool ov, Cycle clock) {
  r_.a = a, r_.b = b, r_.x = x, r_.p = p, r_.ov = ov;
  cycles_ = clock;
}

Cpu::Exec Cpu::buffer_in(Channel ch, Word ea, Word loc) {
  Word v = 0;
  IoStatus st = bus_->from_buffer(ch, v, cycles_);
  if (st.kind == IoStatus::Done) mem_.write(ea, v);
  return io_wait(st, loc);
}

Cpu::Exec Cpu::parallel_in(Word ea, Word loc) {
  Word v = 0;
  IoStatus st = bus_->pin(v, cycles_);
  if (st.kind == IoStatus::Done) mem_.write(ea, v);
  return io_wait(st, loc);
}

namespace {

// The register-only operations take and return values, so that the run loop's registers
// stay in host registers (a reference to them passed out of line would pin them to memory).
struct Regs3 {
  Word a, b, x;
  bool ov;
};

[[gnu::always_inline]] inline void register_change(Word inst, Word& ra, Word& rb, Word& rx) {
  const Word f = inst & 01777;  // bits 9-13 ignored: SYMBOL's 910-compatible words
  const Word a = ra, b = rb, x = rx;
  const bool exponent_only = f & 0100;
  if (f & (01 | 010 | 0200 | 01000)) {
    Word n = ((f & 01000) ? negate(a) : 0) | ((f & 0200) ? x : 0) | ((f & 010) ? b : 0);
    ra = exponent_only ? ((a & ~Word{0777}) | (n & 0777)) : n;
  }
  if (f & (02 | 04 | 040)) {
    Word n = ((f & 040) ? x : 0) | ((f & 04) ? a : 0);
    rb = exponent_only ? ((b & ~Word{0777}) | (n & 0777)) : n;
  }
  if ((inst & kIndexBit) || (f & (0400 | 020))) {
    Word n = ((f & 0400) ? a : 0) | ((f & 020) ? b : 0);
    rx = exponent_only ? sext9(n) : n;
  }
}

[[gnu::always_inline]] inline Regs3 shift_right(Regs3 r, Word ea) {
  const Word sub = (ea >> 11) & 7;
  unsigned n = ea & kShiftCountMask;
  std::uint64_t ab = (std::uint64_t{r.a} << 24) | r.b;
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
  r.a = static_cast<Word>(ab >> 24);
  r.b = static_cast<Word>(ab & kWordMask);
  return r;
}

[[gnu::always_inline]] inline Regs3 shift_left(Regs3 r, Word ea) {
  const Word sub = (ea >> 11) & 7;
  unsigned n = ea & kShiftCountMask;
  std::uint64_t ab = (std::uint64_t{r.a} << 24) | r.b;
  if (sub == 4) {  // LCY
    n %= 48;
    if (n) ab = ((ab << n) | (ab >> (48 - n))) & kAbMask;
  } else if (sub == 2 || sub == 6) {  // NOD: normalize, X counts the shifts down
    // Sub-op 6 (930 diagnostics) rotates: B bit 23 takes the old A bit 0.
    const std::uint64_t fill = sub == 6 ? 1 : 0;
    unsigned done = 0;
    while (done < n && !(((ab >> 47) ^ (ab >> 46)) & 1))
      ab = ((ab << 1) | (fill & (ab >> 47))) & kAbMask, ++done;
    r.x = (r.x - done) & kWordMask;
  } else {  // LSH: OV if bit 0 ever differs from the original sign
    if (n > 48) n = 48;
    if (n) {
      const std::uint64_t lost = n == 48 ? ab : ab >> (47 - n);  // sign + the bits that pass it
      const std::uint64_t width_mask = n == 48 ? kAbMask : ((std::uint64_t{1} << (n + 1)) - 1);
      if (n == 48 ? ab != 0 : (lost != 0 && lost != width_mask)) r.ov = true;
      ab = n == 48 ? 0 : (ab << n) & kAbMask;
    }
  }
  r.a = static_cast<Word>(ab >> 24);
  r.b = static_cast<Word>(ab & kWordMask);
  return r;
}

}  // namespace

// The hot loop: fetch, effective address (sds920.md §2.2, §2.3) and execute, a jump
// through a table on the P bit and opcode. kDebug adds breakpoints, history and the
// profile; both check the instruction budget, the cycle limit (one compare per
// instruction, so that a program can be run in slices of emulated time at full speed)
// and, once per chunk, the host's stop request. `instructions` counts fetches from P: an
// EXU and its target count as one.
//
// A, B, X, P, OV and the clock live in locals for the whole run so that the compiler keeps
// them in host registers: as members they were stored and reloaded around every core
// write (a Word store may alias them). They go back to r_/cycles_ (SDS_SAVE) before
// anything that reads or changes the members — bus calls (a device may test or clear OV),
// stop(), the system EOM/SKS codes — and are reloaded after (SDS_LOAD).
template <bool kDebug>
Stop Cpu::run_loop(std::uint64_t budget, Cycle cycle_limit) {
  constexpr std::uint64_t kChunk = 4096;
  stop_ = Stop{};
  if (!cycle_limit) cycle_limit = ~Cycle{0};

  // The configuration cannot change during a run; locals are not reloaded after stores.
  const int indirect_limit = cfg_.indirect_limit;
  const bool carry_into_x0 = cfg_.carry_into_x0;
  const bool is930 = (cfg_.model & k930) != 0;
  const unsigned brx_no_branch_extra = cfg_.brx_no_branch_extra;
  const double shift_per_position = cfg_.shift_cycles_per_position;
  const bool unassigned_stops = cfg_.unassigned_stops;
  const Word em_bits = cfg_.em_bits_in_marks ? 03200000 : 0;

  Word a, b, x, p, last_ea = last_ea_;
  bool ov;
  Cycle clock;
  // Out of line: scalar stores here would let the vectorizer pack A, B, X, P into a
  // vector register on every instruction, ready for the rare save.
#define SDS_SAVE() store_state(a, b, x, p, ov, clock)
#define SDS_LOAD() (a = r_.a, b = r_.b, x = r_.x, p = r_.p, ov = r_.ov, clock = cycles_)
  SDS_LOAD();

#define RD(e) mem_.fetch(e)
#define WR(e, v) mem_.write((e), (v))
#define SKIP() (p = (p + 1) & kAddrMask)
#define MARK(loc) ((ov ? kSign : 0) | em_bits | ((loc) & kAddrMask))
  // An instruction that stops ends the run after the debug loop's bookkeeping.
#define SDS_STOP(...)          \
  do {                         \
    SDS_SAVE();                \
    stop(__VA_ARGS__);         \
    SDS_LOAD();                \
    goto stopped;              \
  } while (0)
  // An out-of-line operation on the members.
#define SDS_SLOW(expr)                 \
  do {                                 \
    SDS_SAVE();                        \
    const Exec e_ = (expr);            \
    SDS_LOAD();                        \
    if (e_ == Exec::Stopped) goto stopped; \
  } while (0)
  // Effective address: index before indirect, at every level; one cycle per level.
#define SDS_EA()                                                        \
  do {                                                                  \
    ea = inst & kAddrMask;                                              \
    if (inst & kIndexBit) ea = (ea + x) & kAddrMask;                    \
    if (inst & kIndirectBit) [[unlikely]] {                             \
      Word w_ = inst;                                                   \
      for (int level_ = 0; w_ & kIndirectBit; ++level_) {               \
        if (level_ >= indirect_limit) SDS_STOP(StopReason::IndirectLimit, loc); \
        charge(clock, 1);                                               \
        w_ = RD(ea);                                                    \
        ea = w_ & kAddrMask;                                            \
        if (w_ & kIndexBit) ea = (ea + x) & kAddrMask;                  \
      }                                                                 \
    }                                                                   \
    last_ea = ea;                                                       \
  } while (0)

  // Threaded dispatch: every handler ends in its own copy of the fetch and the indirect
  // jump (SDS_NEXT), so the host predicts each jump from the instruction before it rather
  // than sharing one jump for all. The debug loop goes back through `executed` instead.
  static const void* const kOps[128] = {
      &&op_000, &&op_001, &&op_002, &&unassigned, &&unassigned, &&unassigned, &&op_006, &&unassigned,  // 000
      &&op_010, &&unassigned, &&op_012, &&op_013, &&op_014, &&unassigned, &&op_016, &&op_017,  // 010
      &&op_020, &&unassigned, &&unassigned, &&op_023, &&unassigned, &&unassigned, &&unassigned, &&unassigned,  // 020
      &&op_030, &&unassigned, &&op_032, &&op_033, &&unassigned, &&op_035, &&op_036, &&op_037,  // 030
      &&op_040, &&op_041, &&unassigned, &&op_043, &&unassigned, &&unassigned, &&op_046, &&unassigned,  // 040
      &&op_050, &&op_051, &&op_052, &&op_053, &&op_054, &&op_055, &&op_056, &&op_057,  // 050
      &&op_060, &&op_061, &&op_062, &&op_063, &&op_064, &&op_065, &&op_066, &&op_067,  // 060
      &&op_070, &&op_071, &&op_072, &&op_073, &&op_074, &&op_075, &&op_076, &&op_077,  // 070
      &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop,  // 100-177
      &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop,
      &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop,
      &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop,
      &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop,
      &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop,
      &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop,
      &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop, &&op_pop,
  };
  // The next instruction, as at the top of the loop: budget, cycle limit, fetch, charge.
#define SDS_NEXT()                                                   \
  do {                                                               \
    if constexpr (!kDebug) {                                         \
      if (left && clock < cycle_limit) [[likely]] {                  \
        loc = p;                                                     \
        inst = fetched = RD(loc);                                    \
        p = (loc + 1) & kAddrMask;                                   \
        --left;                                                      \
        op7 = (inst >> 15) & 0177;                                   \
        charge(clock, base_cycles_[op7]);                            \
        goto* kOps[op7];                                             \
      }                                                              \
    }                                                                \
    goto executed;                                                   \
  } while (0)

  Word loc = 0, fetched = 0, inst = 0, op7 = 0, ea = 0;
  [[maybe_unused]] Registers before;  // the debug loop's record
  [[maybe_unused]] Cycle c0 = 0, w0 = 0;
  while (budget) {
    if (interrupt_requested_) {
      SDS_SAVE();
      stop(StopReason::Interrupted, p);
      goto out;
    }
    const std::uint64_t chunk = budget < kChunk ? budget : kChunk;
    std::uint64_t left = chunk;
    while (left) {
      loc = p;
      if constexpr (kDebug) {  // a breakpoint before the time limit
        if (!breakpoints_[loc]) {
          break_pending_ = kNoBreak;
        } else if (loc != break_pending_) {
          // The breakpoint the last run stopped at is executed (SIMH's continue), and
          // stays passed as long as P stays on it (as SIMH).
          break_pending_ = loc;
          instructions_ += chunk - left;
          SDS_SAVE();
          stop(StopReason::Breakpoint, loc);
          goto out;
        }
      }
      if (clock >= cycle_limit) {
        instructions_ += chunk - left;
        SDS_SAVE();
        stop(StopReason::CycleLimit, loc);
        goto out;
      }
      inst = fetched = RD(loc);
      p = (loc + 1) & kAddrMask;
      --left;
      if constexpr (kDebug) before = {a, b, x, p, ov}, c0 = clock, w0 = waited_;
    dispatch:  // P bit + opcode
      op7 = (inst >> 15) & 0177;
      charge(clock, base_cycles_[op7]);
      goto* kOps[op7];
    {
        op_000:  // HLT: P stays on the next word
          SDS_STOP(StopReason::Halt, p);
        op_001: SDS_EA(); p = ea; SDS_NEXT();  // BRU
        op_002: SDS_SLOW(system_eom(inst, loc)); SDS_NEXT();  // EOM
        op_006:  // EOD (930)
          if (!is930) goto unassigned;
          SDS_SLOW(io_wait(bus_->eom(inst, cycles_), loc));
          SDS_NEXT();
        op_010:  // MIY
        op_012:  // MIW
          SDS_EA();
          SDS_SLOW(io_wait(bus_->to_buffer(op7 == 012 ? Channel::W : Channel::Y, RD(ea), cycles_), loc));
          SDS_NEXT();
        op_013: SDS_EA(); SDS_SLOW(io_wait(bus_->pot(RD(ea), cycles_), loc)); SDS_NEXT();  // POT
        op_014: SDS_EA(); a &= RD(ea); SDS_NEXT();  // ETR
        op_016: SDS_EA(); a |= RD(ea); SDS_NEXT();  // MRG
        op_017: SDS_EA(); a ^= RD(ea); SDS_NEXT();  // EOR
        op_020: SDS_NEXT();                          // NOP
        op_023:  // EXU: execute M[EA] as if it stood here (at loc); a chain of EXUs
                   // is followed here, so the target's dispatch needs no depth count
          for (int depth = 0;; ++depth) {
            SDS_EA();
            if (depth >= indirect_limit) SDS_STOP(StopReason::IndirectLimit, loc);
            inst = RD(ea);
            if (((inst >> 15) & 0177) != 023) break;
            charge(clock, base_cycles_[023]);
          }
          goto dispatch;
        op_030:  // YIM
        op_032:  // WIM
          SDS_EA();
          SDS_SLOW(buffer_in(op7 == 032 ? Channel::W : Channel::Y, ea, loc));
          SDS_NEXT();
        op_033: SDS_EA(); SDS_SLOW(parallel_in(ea, loc)); SDS_NEXT();  // PIN
        op_035: SDS_EA(); WR(ea, a); SDS_NEXT();  // STA
        op_036: SDS_EA(); WR(ea, b); SDS_NEXT();  // STB
        op_037: SDS_EA(); WR(ea, x); SDS_NEXT();  // STX
        op_040: SDS_SLOW(system_sks(inst, loc)); SDS_NEXT();  // SKS
        op_041:  // BRX: X+1; branch if bit 9 of the new X is set
          SDS_EA();
          x = (x + 1) & kWordMask;
          if (x & kIndirectBit) p = ea;
          else charge(clock, brx_no_branch_extra);
          SDS_NEXT();
        op_043:  // BRM
          SDS_EA();
          WR(ea, MARK(loc));
          p = (ea + 1) & kAddrMask;
          SDS_NEXT();
        op_046: register_change(inst, a, b, x); SDS_NEXT();  // RCH
        op_050: SDS_EA(); if (a == RD(ea)) SKIP(); SDS_NEXT();  // SKE
        op_051: {  // BRR
          SDS_EA();
          const Word m = RD(ea);
          p = (m + 1) & kAddrMask;
          if (m & kSign) ov = true;
          SDS_NEXT();
        }
        op_052: SDS_EA(); if (!(b & RD(ea))) SKIP(); SDS_NEXT();     // SKB
        op_053: SDS_EA(); if (RD(ea) & kSign) SKIP(); SDS_NEXT();    // SKN
        op_055: {  // ADD, on its own: the frequent one
          SDS_EA();
          const Word m = RD(ea);
          const std::uint32_t t = a + m;
          const Word sum = t & kWordMask;
          if (overflowed(a, m, sum)) ov = true;
          if (carry_into_x0) x = (t > kWordMask) ? (x | kSign) : (x & ~kSign);
          a = sum;
          SDS_NEXT();
        }
        op_054:    // SUB
        op_056:    // SUC
        op_057: {  // ADC
          SDS_EA();
          const Word m = (op7 == 054 || op7 == 056) ? (~RD(ea) & kWordMask) : RD(ea);
          const bool with_carry = op7 >= 056;
          Word carry_in = op7 == 054 ? 1 : 0;
          if (with_carry) carry_in = (x & kSign) ? 1 : 0, ov = false;  // ADC/SUC clear OV
          const std::uint32_t t = a + m + carry_in;
          const Word sum = t & kWordMask;
          if (overflowed(a, m, sum)) ov = true;
          if (with_carry || carry_into_x0) x = (t > kWordMask) ? (x | kSign) : (x & ~kSign);
          a = sum;
          SDS_NEXT();
        }
        op_060: {  // SKR: M-1, skip if negative
          SDS_EA();
          const Word m = RD(ea), t = (m + kWordMask) & kWordMask;
          if (overflowed(m, kWordMask, t)) ov = true;
          WR(ea, t);
          if (t & kSign) SKIP();
          SDS_NEXT();
        }
        op_061: {  // MIN
          SDS_EA();
          const Word m = RD(ea), t = (m + 1) & kWordMask;
          if (overflowed(m, 1, t)) ov = true;
          WR(ea, t);
          SDS_NEXT();
        }
        op_062: {  // XMA
          SDS_EA();
          const Word m = RD(ea);
          WR(ea, a);
          a = m;
          SDS_NEXT();
        }
        op_063: {  // ADM
          SDS_EA();
          const Word m = RD(ea), t = (m + a) & kWordMask;
          if (overflowed(m, a, t)) ov = true;
          WR(ea, t);
          SDS_NEXT();
        }
        op_064: {  // MUL (arith.h, tested bit for bit)
          SDS_EA();
          const AB r = multiply(a, RD(ea));
          a = r.a, b = r.b;
          if (r.overflow) ov = true;
          SDS_NEXT();
        }
        op_065: {  // DIV
          SDS_EA();
          const AB r = divide(a, b, RD(ea));
          a = r.a, b = r.b;
          if (r.overflow) ov = true;
          SDS_NEXT();
        }
        op_066:    // RSH, RCY, LRSH
        op_067: {  // LSH, LCY, NOD
          // Shift address, sds920.md §2.3: the last (direct) level indexes only the count.
          Word w = inst;
          ea = w & kAddrMask;
          for (int level = 0; w & kIndirectBit; ++level) {
            if (level >= indirect_limit) SDS_STOP(StopReason::IndirectLimit, loc);
            if (w & kIndexBit) ea = (ea + x) & kAddrMask;
            charge(clock, 1);
            w = RD(ea);
            ea = w & kAddrMask;
          }
          if (w & kIndexBit) ea = (ea & ~kShiftCountMask) | ((ea + x) & kShiftCountMask);
          last_ea = ea;
          const Word sub = (ea >> 11) & 7;
          const bool valid = op7 == 066 ? (sub == 0 || sub == 4 || sub == 5)
                                        : (sub == 0 || sub == 2 || sub == 4 || (sub == 6 && is930));
          if (!valid) goto unassigned;
          if (shift_per_position > 0)
            charge(clock, static_cast<unsigned>(std::ceil((ea & kShiftCountMask) * shift_per_position)));
          const Regs3 r = op7 == 066 ? shift_right({a, b, x, ov}, ea) : shift_left({a, b, x, ov}, ea);
          a = r.a, b = r.b, x = r.x, ov = r.ov;
          SDS_NEXT();
        }
        op_070: SDS_EA(); if (!((a ^ RD(ea)) & b)) SKIP(); SDS_NEXT();  // SKM
        op_071: SDS_EA(); x = RD(ea); SDS_NEXT();                       // LDX
        op_072: SDS_EA(); if (!(a & RD(ea))) SKIP(); SDS_NEXT();        // SKA
        op_073:  // SKG: signed A > M
          SDS_EA();
          if (to_signed(a) > to_signed(RD(ea))) SKIP();
          SDS_NEXT();
        op_074: {  // SKD: compare exponents (bits 15-23); X gets the difference of the whole
                     // words, as SIMH does (sds_diag #37: "SKD sets all 24b of X")
          SDS_EA();
          const Word m = RD(ea);
          if (to_signed(sext9(b)) < to_signed(sext9(m))) {
            x = (m - b) & kWordMask;
            SKIP();
          } else {
            x = (b - m) & kWordMask;
          }
          SDS_NEXT();
        }
        op_075: SDS_EA(); b = RD(ea); SDS_NEXT();  // LDB
        op_076: SDS_EA(); a = RD(ea); SDS_NEXT();  // LDA
        op_077:  // EAX: X bits 10-23 <- EA, bits 0-9 kept (SIMH; 920 open)
          SDS_EA();
          x = (x & ~kAddrMask) | ea;
          SDS_NEXT();
        op_pop:  // programmed operator: mark in 0, OV off, go to 0100+op
          WR(0, MARK(loc) | kIndirectBit);
          ov = false;
          p = 0100 | (op7 & 077);
          SDS_NEXT();
    }
    unassigned:  // an unassigned opcode (or an invalid shift/EOD on this model)
      if (unassigned_stops) SDS_STOP(StopReason::Unassigned, loc);
      SDS_NEXT();
#define SDS_RECORD()                                                                       \
  if constexpr (kDebug) {                                                                  \
    if (profiler_) profiler_->charge(loc, clock - c0, waited_ - w0);                       \
    if (!history_.empty()) {                                                               \
      history_[history_next_] = {loc, fetched, before.a, before.b, before.x, last_ea, before.ov}; \
      history_next_ = (history_next_ + 1) % history_.size();                               \
      history_filled_ = std::min(history_filled_ + 1, history_.size());                    \
    }                                                                                      \
  }
    executed:
      SDS_RECORD();
      continue;
    stopped:  // the instruction stopped the machine; stop_ is set
      SDS_RECORD();
      instructions_ += chunk - left;
      SDS_SAVE();
      goto out;
#undef SDS_RECORD
    }
    instructions_ += chunk;
    budget -= chunk;
  }
  SDS_SAVE();
  stop_ = Stop{StopReason::StepDone, p, {}};
out:
  last_ea_ = last_ea;
  return stop_;
#undef SDS_NEXT
#undef SDS_EA
#undef SDS_SLOW
#undef SDS_STOP
#undef MARK
#undef SKIP
#undef WR
#undef RD
#undef SDS_LOAD
#undef SDS_SAVE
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
