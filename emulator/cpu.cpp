// cpu.cpp — dispatch from the ISA table, the run loops, the I/O instructions. See cpu.h for
// the model and its limits, cpu_ops.h for what each instruction does.
#include "emulator/cpu.h"

#include <algorithm>
#include <cmath>

#include "emulator/cpu_ops.h"

namespace sds {
namespace {

// ---- Dispatch, generated from isa::kTable --------------------------------------------------

// The handlers, numbered in SDS_CPU_OPS order, then the two every loop adds.
enum Op : std::uint8_t {
#define SDS_ENUM(M, KIND) k##M,
  SDS_CPU_OPS(SDS_ENUM)
#undef SDS_ENUM
  kPOP,
  kUnassigned,
};
constexpr std::string_view kOpName[] = {
#define SDS_NAME(M, KIND) #M,
    SDS_CPU_OPS(SDS_NAME)
#undef SDS_NAME
};

// The rows that stand for a whole opcode: the primary rows, and for the shift opcodes (which
// have none) their sub-operation-0 rows RSH and LSH.
constexpr bool stands_for_opcode(const Instruction& in) {
  return in.primary() || (in.form == Form::Shift && (in.word & 034000) == 0);
}

constexpr Op op_named(std::string_view mnemonic) {
  for (std::size_t i = 0; i < std::size(kOpName); ++i)
    if (kOpName[i] == mnemonic) return static_cast<Op>(i);
  throw "a primary row of isa::kTable has no handler in SDS_CPU_OPS (cpu_ops.h)";
}

// Handler by the P bit and opcode (instruction bits 2-8) on one model: each row that stands
// for an opcode on that model to the handler of its mnemonic, POP words to POP, the rest
// unassigned.
constexpr std::array<Op, 128> dispatch_for(Model model) {
  std::array<Op, 128> t{};
  t.fill(kUnassigned);
  for (const Instruction& in : isa::kTable)
    if (stands_for_opcode(in) && (in.models & model)) t[in.opcode()] = op_named(in.mnemonic);
  for (Word op = 0100; op < 0200; ++op) t[op] = kPOP;
  return t;
}
constexpr std::array<Op, 128> kDispatch920 = dispatch_for(k920), kDispatch930 = dispatch_for(k930);

constexpr bool every_handler_has_its_row() {
  for (std::string_view name : kOpName) {
    bool found = false;
    for (const Instruction& in : isa::kTable) found = found || (stands_for_opcode(in) && in.mnemonic == name);
    if (!found) return false;
  }
  return true;
}
static_assert(every_handler_has_its_row(), "SDS_CPU_OPS names an opcode that isa::kTable does not have");

// The shift rows (Form::Shift) by opcode bit 8 and sub-operation (address bits 10-12), on one
// model; kNoShift where the table has none.
enum Shift : std::uint8_t {
#define SDS_ENUM(M) kShift##M,
  SDS_CPU_SHIFTS(SDS_ENUM)
#undef SDS_ENUM
  kNoShift,
};
constexpr std::string_view kShiftName[] = {
#define SDS_NAME(M) #M,
    SDS_CPU_SHIFTS(SDS_NAME)
#undef SDS_NAME
};
constexpr std::array<Shift, 16> shifts_for(Model model) {
  std::array<Shift, 16> t{};
  t.fill(kNoShift);
  for (const Instruction& in : isa::kTable) {
    if (in.form != Form::Shift || !(in.models & model)) continue;
    Shift id = kNoShift;
    for (std::size_t i = 0; i < std::size(kShiftName); ++i)
      if (kShiftName[i] == in.mnemonic) id = static_cast<Shift>(i);
    if (id == kNoShift) throw "a shift row of isa::kTable has no handler in SDS_CPU_SHIFTS (cpu_ops.h)";
    t[(in.opcode() & 1) * 8 + ops::shift_sub(in.word)] = id;
  }
  return t;
}
constexpr std::array<Shift, 16> kShifts920 = shifts_for(k920), kShifts930 = shifts_for(k930);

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
  bus_->set_cycle_time(cfg_.cycle_us);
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
    return run_plain<true>(max_instructions, cycle_limit);
  return run_plain<false>(max_instructions, cycle_limit);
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

// ---- The plain loop ------------------------------------------------------------------------
// Fetch, effective address (sds920.md §2.2, §2.3), execute: threaded dispatch through the
// table above, every handler ending in its own copy of the fetch and the jump (SDS_NEXT), so
// the host predicts each jump from the instruction before it. kDebug adds breakpoints,
// history and the profile, and goes back through `executed` after every instruction. Both
// check the instruction budget and the cycle limit per instruction and the host's stop
// request once per chunk. `instructions` counts fetches from P: an EXU and its target count
// as one.
//
// A, B, X, OV live in the local `e` and P and the clock in locals for the whole run, so that
// the compiler keeps them in host registers. They go back to r_/cycles_ (SDS_SAVE) before
// anything that reads or changes the members (bus calls, stop()) and are reloaded after.

// Out of line: scalar stores here would let the vectorizer pack A, B, X, P into a vector
// register on every instruction, ready for the rare save.
#define SDS_SAVE() store_state(e.a, e.b, e.x, p, e.ov, clock)
#define SDS_LOAD() (e.a = r_.a, e.b = r_.b, e.x = r_.x, p = r_.p, e.ov = r_.ov, clock = cycles_)
// An instruction that stops ends the run after the debug loop's bookkeeping.
#define SDS_STOP(...)  \
  do {                 \
    SDS_SAVE();        \
    stop(__VA_ARGS__); \
    SDS_LOAD();        \
    goto stopped;      \
  } while (0)
// An out-of-line operation on the members.
#define SDS_SLOW(expr)                     \
  do {                                     \
    SDS_SAVE();                            \
    const Exec e_ = (expr);                \
    SDS_LOAD();                            \
    if (e_ == Exec::Stopped) goto stopped; \
  } while (0)
// Effective address: index before indirect, at every level; one cycle per level.
#define SDS_EA()                                                                    \
  do {                                                                              \
    ea = inst & kAddrMask;                                                          \
    if (inst & kIndexBit) ea = (ea + e.x) & kAddrMask;                              \
    if (inst & kIndirectBit) [[unlikely]] {                                         \
      Word w_ = inst;                                                               \
      for (int level_ = 0; w_ & kIndirectBit; ++level_) {                           \
        if (level_ >= indirect_limit) SDS_STOP(StopReason::IndirectLimit, loc);     \
        charge(clock, 1);                                                           \
        w_ = e.read(ea);                                                            \
        ea = w_ & kAddrMask;                                                        \
        if (w_ & kIndexBit) ea = (ea + e.x) & kAddrMask;                            \
      }                                                                             \
    }                                                                               \
    if constexpr (kDebug) last_ea = ea;                                             \
  } while (0)
// Shift address (sds920.md §2.3): indexing at the indirect levels as above, but the last,
// direct level indexes only the count.
#define SDS_SHIFT_EA()                                                                   \
  do {                                                                                   \
    Word w_ = inst;                                                                      \
    ea = w_ & kAddrMask;                                                                 \
    for (int level_ = 0; w_ & kIndirectBit; ++level_) {                                  \
      if (level_ >= indirect_limit) SDS_STOP(StopReason::IndirectLimit, loc);            \
      if (w_ & kIndexBit) ea = (ea + e.x) & kAddrMask;                                   \
      charge(clock, 1);                                                                  \
      w_ = e.read(ea);                                                                   \
      ea = w_ & kAddrMask;                                                               \
    }                                                                                    \
    if (w_ & kIndexBit) ea = (ea & ~ops::kShiftCountMask) | ((ea + e.x) & ops::kShiftCountMask); \
    if constexpr (kDebug) last_ea = ea;                                                  \
  } while (0)
// Where an instruction's Go sends control, then the next instruction.
#define SDS_FOLLOW(go)                                        \
  do {                                                        \
    const ops::Go g_ = (go);                                  \
    charge(clock, g_.extra);                                  \
    if (g_.kind == ops::Go::Skip) p = (p + 1) & kAddrMask;    \
    else if (g_.kind == ops::Go::Jump) p = g_.target;         \
    SDS_NEXT();                                               \
  } while (0)
// The next instruction, as at the top of the loop: budget, cycle limit, fetch, charge.
#define SDS_NEXT()                                  \
  do {                                              \
    if constexpr (!kDebug) {                        \
      if (left && clock < cycle_limit) [[likely]] { \
        loc = p;                                    \
        inst = fetched = e.read(loc);               \
        p = (loc + 1) & kAddrMask;                  \
        --left;                                     \
        op7 = (inst >> 15) & 0177;                  \
        charge(clock, base_cycles_[op7]);           \
        goto* kLabel[optable[op7]];                \
      }                                             \
    }                                               \
    goto executed;                                  \
  } while (0)
// The handler of each kind of SDS_CPU_OPS entry (cpu_ops.h).
#define SDS_HANDLER(M, KIND) SDS_HANDLER_##KIND(M)
#define SDS_HANDLER_Memory(M) \
  M : SDS_EA();               \
  SDS_FOLLOW(ops::M(e, ea, loc));
#define SDS_HANDLER_Shift(M)                                                              \
  M : SDS_SHIFT_EA();                                                                     \
  switch (shifts[(op7 & 1) * 8 + ops::shift_sub(ea)]) {                                   \
    SDS_CPU_SHIFTS(SDS_SHIFT_CASE)                                                        \
    default: goto unassigned;                                                             \
  }                                                                                       \
  if (shift_per_position > 0)                                                             \
    charge(clock, static_cast<unsigned>(std::ceil((ea & ops::kShiftCountMask) * shift_per_position))); \
  SDS_NEXT();
#define SDS_SHIFT_CASE(S) \
  case kShift##S: ops::S(e, ea & ops::kShiftCountMask); break;
#define SDS_HANDLER_Register(M)         \
  M : ops::register_change(e, inst);    \
  SDS_NEXT();
#define SDS_HANDLER_Io(M)                                                \
  M : if constexpr (isa::row(#M).form == Form::Memory) SDS_EA();         \
  SDS_SLOW(io_##M(inst, ea, loc));                                       \
  SDS_NEXT();
#define SDS_HANDLER_Special(M)
#define SDS_LABEL(M, KIND) &&M,

template <bool kDebug>
Stop Cpu::run_plain(std::uint64_t budget, Cycle cycle_limit) {
  constexpr std::uint64_t kChunk = 4096;
  static const void* const kLabel[] = {SDS_CPU_OPS(SDS_LABEL) &&POP, &&unassigned};
  const Op* const optable = cfg_.model == k920 ? kDispatch920.data() : kDispatch930.data();
  const Shift* const shifts = cfg_.model == k920 ? kShifts920.data() : kShifts930.data();
  const int indirect_limit = cfg_.indirect_limit;
  const double shift_per_position = cfg_.shift_cycles_per_position;
  ops::Regs e{0, 0, 0, false, mem_, cfg_.carry_into_x0, cfg_.em_bits_in_marks ? isa::kMarkExtension930 : 0,
              cfg_.brx_no_branch_extra};
  Word p, loc = 0, fetched = 0, inst = 0, op7 = 0, ea = 0, last_ea = last_ea_;
  Cycle clock;
  SDS_LOAD();
  stop_ = Stop{};
  if (!cycle_limit) cycle_limit = ~Cycle{0};
  bool first = true;  // a run that starts on a breakpoint executes it (as SIMH does)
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
        if (!first && breakpoints_[loc]) {
          instructions_ += chunk - left;
          SDS_SAVE();
          stop(StopReason::Breakpoint, loc);
          goto out;
        }
        first = false;
      }
      if (clock >= cycle_limit) {
        instructions_ += chunk - left;
        SDS_SAVE();
        stop(StopReason::CycleLimit, loc);
        goto out;
      }
      inst = fetched = e.read(loc);
      p = (loc + 1) & kAddrMask;
      --left;
      if constexpr (kDebug) before = {e.a, e.b, e.x, p, e.ov}, c0 = clock, w0 = waited_;
    dispatch:  // P bit + opcode
      op7 = (inst >> 15) & 0177;
      charge(clock, base_cycles_[op7]);
      goto* kLabel[optable[op7]];
      SDS_CPU_OPS(SDS_HANDLER)
    HLT:  // P stays on the next word
      SDS_STOP(StopReason::Halt, p);
    NOP:
      SDS_NEXT();
    EXU:  // execute M[EA] as if it stood here (at loc); a chain of EXUs is followed here, so
          // the target's dispatch needs no depth count
      for (int depth = 0;; ++depth) {
        SDS_EA();
        if (depth >= indirect_limit) SDS_STOP(StopReason::IndirectLimit, loc);
        inst = e.read(ea);
        if (((inst >> 15) & 0177) != 023) break;
        charge(clock, base_cycles_[023]);
      }
      goto dispatch;
    POP:
      SDS_FOLLOW(ops::POP(e, op7, loc));
    unassigned:  // an unassigned opcode (or an invalid shift on this model)
      if (cfg_.unassigned_stops) SDS_STOP(StopReason::Unassigned, loc);
      SDS_NEXT();
    executed:
      if constexpr (kDebug) record(loc, fetched, before, last_ea, clock - c0, waited_ - w0);
      continue;
    stopped:  // the instruction stopped the machine; stop_ is set
      if constexpr (kDebug) record(loc, fetched, before, last_ea, clock - c0, waited_ - w0);
      instructions_ += chunk - left;
      SDS_SAVE();
      goto out;
    }
    instructions_ += chunk;
    budget -= chunk;
  }
  SDS_SAVE();
  stop_ = Stop{StopReason::StepDone, p, {}};
out:
  last_ea_ = last_ea;
  return stop_;
}

#undef SDS_LABEL
#undef SDS_HANDLER_Special
#undef SDS_HANDLER_Io
#undef SDS_HANDLER_Register
#undef SDS_SHIFT_CASE
#undef SDS_HANDLER_Shift
#undef SDS_HANDLER_Memory
#undef SDS_HANDLER
#undef SDS_NEXT
#undef SDS_FOLLOW
#undef SDS_SHIFT_EA
#undef SDS_EA
#undef SDS_SLOW
#undef SDS_STOP
#undef SDS_LOAD
#undef SDS_SAVE

// The debug loop's record of one instruction: the profile and the history.
void Cpu::record(Word loc, Word inst, const Registers& before, Word ea, Cycle cycles, Cycle waited) {
  if (profiler_) profiler_->charge(loc, cycles, waited);
  if (!history_.empty()) {
    history_[history_next_] = {loc, inst, before.a, before.b, before.x, ea, before.ov};
    history_next_ = (history_next_ + 1) % history_.size();
    history_filled_ = std::min(history_filled_ + 1, history_.size());
  }
}

// ---- I/O instructions ------------------------------------------------------------------

// System words: EOM/SKS mode 2 without the 930 channel bit (sds920.md §4.11, §7.2). The
// CPU decodes them here, with the codes from the ISA table's rows; the bus sees only what
// belongs to a device or the W buffer channel.
namespace {
constexpr Word kModeMask = 030000, kSystemMode = isa::code("ROV") & kModeMask;  // 020000
constexpr Word kEomCpuCodes = (isa::code("ROV") | isa::code("EIR") | isa::code("DIR") | isa::code("REO")) & ~kModeMask;
constexpr Word kBpt[5] = {0, isa::code("BPT1") & ~kModeMask, isa::code("BPT2") & ~kModeMask,
                          isa::code("BPT3") & ~kModeMask, isa::code("BPT4") & ~kModeMask};
constexpr Word kOvt = isa::code("OVT") & ~kModeMask, kIdt = isa::code("IDT") & ~kModeMask,
               kIet = isa::code("IET") & ~kModeMask;
constexpr Word kChannelTests[] = {isa::code("BETW") & ~kModeMask, isa::code("BETY") & ~kModeMask,
                                  isa::code("BRTW") & ~kModeMask, isa::code("BRTY") & ~kModeMask};
constexpr bool is_system(Word inst) { return (inst & kModeMask) == kSystemMode && !(inst & kIndexBit); }
}  // namespace

// EOM: ROV, EIR, DIR, REO act on the CPU; what else a system word asks (AIR, the clock)
// goes to the bus without them, and every other EOM is the bus's.
Cpu::Exec Cpu::io_EOM(Word inst, Word, Word loc) {
  if (!is_system(inst)) return io_wait(bus_->eom(inst, cycles_), loc);
  const Word f = inst & ~kModeMask & kAddrMask;
  if (f & isa::code("ROV") & kEomCpuCodes) r_.ov = false;
  if (f & isa::code("EIR") & kEomCpuCodes) interrupts_enabled_ = true;
  if (f & isa::code("DIR") & kEomCpuCodes) interrupts_enabled_ = false;
  if ((f & isa::code("REO") & kEomCpuCodes) && (((r_.x >> 9) ^ (r_.x >> 8)) & 1)) r_.ov = true;  // X bits 14, 15 differ
  if (const Word rest = f & ~kEomCpuCodes) return io_wait(bus_->eom((inst & ~kAddrMask) | kSystemMode | rest, cycles_), loc);
  return Exec::Next;
}

Cpu::Exec Cpu::io_EOD(Word inst, Word, Word loc) { return io_wait(bus_->eom(inst, cycles_), loc); }

// SKS: a system word tests the CPU's signals (OV, interrupt enable, breakpoint switches)
// here and asks the bus about each W/Y buffer signal alone; the answers combine by
// CpuConfig::sks_rule. Every other SKS (device and 930 channel tests) is the bus's.
Cpu::Exec Cpu::io_SKS(Word inst, Word, Word loc) {
  if (!is_system(inst)) {
    bool skip = false;
    IoStatus st = bus_->sks(inst, cycles_, skip);
    if (st.kind == IoStatus::Done && skip) r_.p = (r_.p + 1) & kAddrMask;
    return io_wait(st, loc);
  }
  const Word f = inst & ~kModeMask & kAddrMask;
  bool any = false, all = true;  // some / every tested condition calls for a skip
  auto tested = [&](bool skip) { any = any || skip, all = all && skip; };
  for (Word t : kChannelTests) {
    if (!(f & t)) continue;
    bool skip = false;
    const IoStatus st = bus_->sks((inst & ~kAddrMask) | kSystemMode | t, cycles_, skip);
    if (st.kind != IoStatus::Done) return io_wait(st, loc);
    tested(skip);
  }
  const bool ov = r_.ov;
  if (f & kOvt) tested(!ov), r_.ov = false;  // OVT resets OV in any case
  if (f & kIdt) tested(!interrupts_enabled_);
  if (f & kIet) tested(interrupts_enabled_);
  for (int n = 1; n <= 4; ++n)
    if (f & kBpt[n]) tested(!breakpoint_switch(n));
  const bool skip = cfg_.sks_rule == SksRule::Simh ? ((f & kOvt) ? !ov : any) : all;
  if (skip) r_.p = (r_.p + 1) & kAddrMask;
  return Exec::Next;
}

Cpu::Exec Cpu::io_MIW(Word, Word ea, Word loc) {
  return io_wait(bus_->to_buffer(Channel::W, mem_.fetch(ea), cycles_), loc);
}
Cpu::Exec Cpu::io_MIY(Word, Word ea, Word loc) {
  return io_wait(bus_->to_buffer(Channel::Y, mem_.fetch(ea), cycles_), loc);
}
Cpu::Exec Cpu::io_POT(Word, Word ea, Word loc) { return io_wait(bus_->pot(mem_.fetch(ea), cycles_), loc); }

Cpu::Exec Cpu::io_WIM(Word, Word ea, Word loc) { return buffer_in(Channel::W, ea, loc); }
Cpu::Exec Cpu::io_YIM(Word, Word ea, Word loc) { return buffer_in(Channel::Y, ea, loc); }

Cpu::Exec Cpu::buffer_in(Channel ch, Word ea, Word loc) {
  Word v = 0;
  IoStatus st = bus_->from_buffer(ch, v, cycles_);
  if (st.kind == IoStatus::Done) mem_.write(ea, v);
  return io_wait(st, loc);
}

Cpu::Exec Cpu::io_PIN(Word, Word ea, Word loc) {
  Word v = 0;
  IoStatus st = bus_->pin(v, cycles_);
  if (st.kind == IoStatus::Done) mem_.write(ea, v);
  return io_wait(st, loc);
}

}  // namespace sds
