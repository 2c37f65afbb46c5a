// cpu.cpp — dispatch from the ISA table, the run loops, the I/O instructions. See cpu.h for
// the model and its limits, cpu_ops.h for what each instruction does.
#include "emulator/cpu.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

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


// The pre-decoded loop's handlers (run_decoded), numbered: Cpu::handler_ holds the address
// of one of them per word.
enum Entry : std::uint8_t {
  kEntryDecode,
  kEntryWrap,
#define SDS_E(M, KIND) SDS_E_##KIND(M)
#define SDS_E_Memory(M) kDirect##M, kIndexed##M, kGeneral##M,
#define SDS_E_Io(M) kBus##M,
#define SDS_E_Special(M) kSpecial##M,
#define SDS_E_Shift(M)
#define SDS_E_Register(M)
#define SDS_E_NAMED(M) kNamed##M,
  SDS_CPU_OPS(SDS_E)
  SDS_CPU_SHIFTS(SDS_E_NAMED)
  kShiftGeneral,
  SDS_CPU_REGISTER_CHANGES(SDS_E_NAMED)
#define SDS_E_WORD(W) kRchWord##W,
  SDS_CPU_REGISTER_CHANGE_WORDS(SDS_E_WORD)
  kRchGeneral,
  SDS_CPU_SYSTEM_EOMS(SDS_E_NAMED)
  kEntrySksCpu,
  kEntryPop,
  kEntryPopVector,
  kEntryUnassigned,
  kEntryCount
};
static_assert(kEntryCount <= 256);

// The entry of each primary handler: a memory-reference instruction's direct one (its
// indexed and its general one follow), the others' only one.
constexpr std::array<Entry, kUnassigned + 1> kEntryOf = [] {
  std::array<Entry, kUnassigned + 1> t{};
#define SDS_OF(M, KIND) SDS_OF_##KIND(M)
#define SDS_OF_Memory(M) t[k##M] = kDirect##M;
#define SDS_OF_Io(M) t[k##M] = kBus##M;
#define SDS_OF_Special(M) t[k##M] = kSpecial##M;
#define SDS_OF_Shift(M) t[k##M] = kShiftGeneral;
#define SDS_OF_Register(M) t[k##M] = kRchGeneral;
  SDS_CPU_OPS(SDS_OF)
  t[kPOP] = kEntryPop;
  t[kUnassigned] = kEntryUnassigned;
  return t;
}();
constexpr std::array<bool, kUnassigned + 1> kIsMemory = [] {
  std::array<bool, kUnassigned + 1> t{};
#define SDS_IS(M, KIND) t[k##M] = std::string_view(#KIND) == "Memory";
  SDS_CPU_OPS(SDS_IS)
  return t;
}();

// The named rows with their own entries, by row of isa::kTable; the table's every shift row
// and every register-change word must be among them, and each name must be such a row.
constexpr std::array<Entry, isa::kTable.size()> kNamedEntry = [] {
  std::array<Entry, isa::kTable.size()> t{};
  auto name = [&](std::string_view m, Entry id, bool ok_row(const Instruction&)) {
    for (std::size_t i = 0; i < isa::kTable.size(); ++i)
      if (isa::kTable[i].mnemonic == m) {
        if (!ok_row(isa::kTable[i])) throw "a named handler's row is not of its kind";
        t[i] = id;
        return;
      }
    throw "a named handler (cpu_ops.h) is not a row of isa::kTable";
  };
  auto shift_row = [](const Instruction& in) { return in.form == Form::Shift; };
  auto rch_row = [](const Instruction& in) { return in.form == Form::Fixed && in.opcode() == 046; };
  auto eom_row = [](const Instruction& in) { return in.form == Form::Fixed && in.opcode() == 002; };
#define SDS_NAMED_SHIFT(M) name(#M, kNamed##M, shift_row);
#define SDS_NAMED_RCH(M) name(#M, kNamed##M, rch_row);
#define SDS_NAMED_EOM(M) name(#M, kNamed##M, eom_row);
  SDS_CPU_SHIFTS(SDS_NAMED_SHIFT)
  SDS_CPU_REGISTER_CHANGES(SDS_NAMED_RCH)
  SDS_CPU_SYSTEM_EOMS(SDS_NAMED_EOM)
  for (std::size_t i = 0; i < isa::kTable.size(); ++i)
    if ((shift_row(isa::kTable[i]) || rch_row(isa::kTable[i])) && !t[i])
      throw "a shift or register-change row of isa::kTable has no named handler (cpu_ops.h)";
  return t;
}();
#undef SDS_NAMED_EOM
#undef SDS_NAMED_RCH
#undef SDS_NAMED_SHIFT
#undef SDS_IS
#undef SDS_OF_Register
#undef SDS_OF_Shift
#undef SDS_OF_Special
#undef SDS_OF_Io
#undef SDS_OF_Memory
#undef SDS_OF
#undef SDS_E_WORD
#undef SDS_E_NAMED
#undef SDS_E_Register
#undef SDS_E_Shift
#undef SDS_E_Special
#undef SDS_E_Io
#undef SDS_E_Memory
#undef SDS_E

// The register-change words with their own entries (cpu_ops.h), and those entries.
#define SDS_WORD(W) W,
constexpr Word kRchWords[] = {SDS_CPU_REGISTER_CHANGE_WORDS(SDS_WORD)};
#undef SDS_WORD
#define SDS_WORD(W) kRchWord##W,
constexpr Entry kRchWordEntries[] = {SDS_CPU_REGISTER_CHANGE_WORDS(SDS_WORD)};
#undef SDS_WORD

// The rows whose cycles CpuConfig may change (mul_cycles, div_cycles, shift_cycles): their
// handlers charge the entry's cycles, every other one the ISA table's.
constexpr bool configured_cycles(std::string_view m) { return m == "MUL" || m == "DIV" || m == "RSH" || m == "LSH"; }

// An entry's direct address: 14 bits, which the compiler may rely on (no masking again).
[[gnu::always_inline]] inline Word address_operand(std::uint32_t operand) {
  if (operand > kAddrMask) __builtin_unreachable();
  return operand;
}

// The pre-decoded loop counts instructions in the low bits of its clock (run_decoded).
constexpr unsigned kCountBits = 20;
constexpr Cycle kCountMask = (Cycle{1} << kCountBits) - 1;
constexpr Cycle kCountedClockLimit = Cycle{1} << (64 - kCountBits - 1);

}  // namespace

Cpu::Cpu(CpuConfig cfg) {
  run_decoded(0, 0);  // learns its handlers' addresses (entry_labels_)
  configure(cfg);
}

ops::Regs Cpu::run_regs() {
  return {r_.a, r_.b, r_.x, r_.ov, *this, cfg_.carry_into_x0, cfg_.em_bits_in_marks ? isa::kMarkExtension930 : 0,
          cfg_.brx_no_branch_extra};
}

// Every entry to be decoded (the memory's shadow), the two past 37777 wrapping P.
void Cpu::reset_decoded() {
  decode_label_ = reinterpret_cast<std::uint64_t>(entry_labels_[kEntryDecode]);
  mem_.set_shadow(handler_.data(), 1, decode_label_);
  for (std::size_t a = CoreMemory::kMaxWords; a < handler_.size(); ++a)
    handler_[a] = reinterpret_cast<std::uint64_t>(entry_labels_[kEntryWrap]);
}

// What the pre-decoded loop keeps for an instruction word: its handler (the named row's, for
// shifts, register changes and ROV), what it can know before it runs (the direct address,
// the count), and its cost (base cycles, a direct shift's per-position cost, and the count).
Cpu::Decoded Cpu::decode(Word inst) const {
  const Word op7 = (inst >> 15) & 0177;
  const Op op = (cfg_.model == k920 ? kDispatch920 : kDispatch930)[op7];
  const bool direct = !(inst & (kIndexBit | kIndirectBit));
  unsigned id = kEntryOf[op], cycles = base_cycles_[op7];
  Word operand = 0;
  if (kIsMemory[op]) {
    id += direct ? 0 : (inst & kIndirectBit) ? 2 : 1;  // indexed, general
    operand = inst & kAddrMask;
  } else if (op == kSKS && ops::is_system(inst) && !(inst & ops::kSksChannelCodes)) {
    id = kEntrySksCpu;
    operand = inst & ~ops::kModeMask & kAddrMask;
  } else if (op == kPOP) {
    if (loop_ == Loop::Fused) id = kEntryPopVector;
    operand = op7 & 077;
  } else if (op == kRCH || op == kEOM || op == kRSH || op == kLSH) {
    const Instruction* row = isa::decode(inst, cfg_.model);
    const Entry named = row ? kNamedEntry[static_cast<std::size_t>(row - isa::kTable.data())] : kEntryDecode;
    if (op == kRCH || op == kEOM) {
      if (named) id = named;
      for (std::size_t i = 0; op == kRCH && !named && i < std::size(kRchWords); ++i)
        if (inst == kRchWords[i]) id = kRchWordEntries[i];
    } else {
      const unsigned count = inst & ops::kShiftCountMask;
      const double per = cfg_.shift_cycles_per_position;
      const unsigned with_count = cycles + (per > 0 ? static_cast<unsigned>(std::ceil(count * per)) : 0);
      if (direct && named && with_count < 010000) id = named, cycles = with_count, operand = count;
    }
  }
  return {reinterpret_cast<std::uint64_t>(entry_labels_[id]),
          {operand, static_cast<std::uint32_t>((Cycle{cycles} << kCountBits) | 1)}};
}

void Cpu::configure(const CpuConfig& cfg) {
  cfg_ = cfg;
  // Base cost of every opcode from the ISA table, with the configurable guesses applied.
  for (Word op = 0; op < 64; ++op) base_cycles_[op] = isa::opcode_cycles(op);
  if (cfg_.mul_cycles) base_cycles_[064] = cfg_.mul_cycles;
  if (cfg_.div_cycles) base_cycles_[065] = cfg_.div_cycles;
  if (cfg_.shift_cycles) base_cycles_[066] = base_cycles_[067] = cfg_.shift_cycles;
  for (Word op = 64; op < 128; ++op) base_cycles_[op] = cfg_.pop_cycles;
  reset_decoded();  // the entries hold the old configuration's handlers and cycles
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
  // The pre-decoded loop's clock has 43 bits (years of 920 time); beyond, the plain loop.
  if (loop_ == Loop::Plain || cycles_ >= kCountedClockLimit || cycle_limit >= kCountedClockLimit)
    return run_plain<false>(max_instructions, cycle_limit);
  return run_decoded(max_instructions, cycle_limit);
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
#define SDS_LEVEL() charge(clock, 1)  // an indirect level's cycle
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
        SDS_LEVEL();                                                                \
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
      SDS_LEVEL();                                                                       \
      w_ = e.read(ea);                                                                   \
      ea = w_ & kAddrMask;                                                               \
    }                                                                                    \
    if (w_ & kIndexBit) ea = (ea & ~ops::kShiftCountMask) | ((ea + e.x) & ops::kShiftCountMask); \
    if constexpr (kDebug) last_ea = ea;                                                  \
  } while (0)
// Where an instruction's Go sends control, then the next instruction.
#define SDS_FOLLOW(go)                                           \
  do {                                                           \
    const ops::Go g_ = (go);                                     \
    charge(clock, ops::extra(g_));                               \
    if (ops::kind(g_) == ops::kSkip) p = (p + 1) & kAddrMask;    \
    else if (ops::kind(g_) == ops::kJump) p = ops::target(g_);   \
    SDS_NEXT();                                                  \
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
  ops::Regs e = run_regs();
  Word p, loc = 0, fetched = 0, inst = 0, op7 = 0, ea = 0, last_ea = last_ea_;
  Cycle clock;
  SDS_LOAD();
  stop_ = Stop{};
  if (!cycle_limit) cycle_limit = ~Cycle{0};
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
      inst = fetched = e.read(loc);
      p = (loc + 1) & kAddrMask;
      --left;
      if constexpr (kDebug) before = {e.a, e.b, e.x, p, e.ov != 0}, c0 = clock, w0 = waited_;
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

// ---- The pre-decoded loop -------------------------------------------------------------------
// The same instructions through entries decoded once per core word: handler_[P] is the
// address of the word's handler, with the addressing resolved where it can be (the direct
// address in info_[P]), so that every handler ends in one indirect jump through the next
// P's. A write to a word (by anyone: CoreMemory's shadow) sets its handler back to
// `decode`, which decodes the word again when it is reached, so a program that changes its
// next instruction, an EXU target or a subroutine's mark word runs as in the plain loop.
// EXU goes to the plain loop, one instruction at a time.
//
// `tc` is the clock shifted left by kCountBits with the instructions since the last count
// in the low bits: each handler adds its cycles and one instruction in one addition (a
// constant from the ISA table where no configuration changes it). One compare per
// instruction against `limit` stops at the cycle limit, and at a bound that keeps the count
// within the budget: every instruction costs at least a cycle (an unassigned one taken as
// NOP lowers the bound instead), so the clock reaches the bound before the count passes it.

#undef SDS_SAVE
#undef SDS_LOAD
#undef SDS_NEXT
#undef SDS_FOLLOW
#undef SDS_LEVEL
#define SDS_P() (static_cast<Word>(p) & kAddrMask)
// The instructions counted in tc go to instructions_ and out of the budget.
#define SDS_COUNT() (instructions_ += tc & kCountMask, budget -= tc & kCountMask, tc &= ~kCountMask)
#define SDS_SAVE() (SDS_COUNT(), store_state(e.a, e.b, e.x, SDS_P(), e.ov, tc >> kCountBits))
#define SDS_LOAD() \
  (e.a = r_.a, e.b = r_.b, e.x = r_.x, p = r_.p, e.ov = r_.ov, tc = cycles_ << kCountBits)
#define SDS_LEVEL() (tc += Cycle{1} << kCountBits)  // an indirect level's cycle
#define SDS_NEXT()                                                \
  do {                                                            \
    if (tc < limit) [[likely]]                                    \
      goto* reinterpret_cast<const void*>(handler_[p]);           \
    goto boundary;                                                \
  } while (0)
#define SDS_FOLLOW(go)                                          \
  do {                                                          \
    const ops::Go g_ = (go);                                    \
    tc += Cycle{ops::extra(g_)} << kCountBits;                  \
    if (ops::kind(g_) == ops::kNext) ++p;                       \
    else if (ops::kind(g_) == ops::kSkip) p += 2;               \
    else p = ops::target(g_);                                   \
    SDS_NEXT();                                                 \
  } while (0)
// One instruction of the row named M: its cycles (the table's, or the entry's where the
// configuration decides) and its count.
#define SDS_TICK(M)                                                            \
  if constexpr (configured_cycles(#M)) tc += info_[p].cost;                         \
  else tc += (Cycle{isa::row(#M).cycles} << kCountBits) | 1
// The handlers of each kind of SDS_CPU_OPS entry, and of the named rows.
// After a system SKS of buffer tests only that did not skip, followed by a BRU back to it
// (the run-time's `BRTW; BRU *-1` waiting for the typewriter): the iterations of the two
// whose test would ask the bus before it changes (IoBus::quiet_until) and that start before
// the limit, at once: the same clock and count as running them, none of them different.
#define SDS_POLLS(at)                                                                        \
  do {                                                                                       \
    if (p != std::size_t{at} + 1 || handler_[p] != bru_entry || info_[p].operand != (at) ||  \
        !ops::is_system(inst) ||                                                             \
        (inst & ~ops::kModeMask & kAddrMask & ~ops::kSksChannelCodes))                       \
      break;                                                                                 \
    constexpr Cycle kBru = (Cycle{isa::row("BRU").cycles} << kCountBits) | 1;               \
    constexpr Cycle kSks = (Cycle{isa::row("SKS").cycles} << kCountBits) | 1;               \
    constexpr Cycle kCycles = isa::row("BRU").cycles + isa::row("SKS").cycles;               \
    const Cycle now_ = tc >> kCountBits, quiet_ = bus_->quiet_until(now_);                   \
    if (quiet_ <= now_ + kCycles || limit <= tc + kBru) break;                               \
    const Cycle n_ = std::min((quiet_ - now_ - 1) / kCycles, (limit - tc - kBru - 1) / (kBru + kSks) + 1); \
    tc += n_ * (kBru + kSks);                                                                \
  } while (0)
#define SDS_DECODED(M, KIND) SDS_DECODED_##KIND(M)
#define SDS_DECODED_Memory(M)                                                 \
  direct_##M : SDS_TICK(M);                                                   \
  SDS_FOLLOW(ops::M(e, address_operand(info_[p].operand), SDS_P()));          \
  indexed_##M : SDS_TICK(M);                                                  \
  SDS_FOLLOW(ops::M(e, (info_[p].operand + e.x) & kAddrMask, SDS_P()));       \
  general_##M : {                                      \
    SDS_TICK(M);                                       \
    const Word loc = SDS_P();                          \
    inst = e.read(loc);                                \
    SDS_EA();                                          \
    SDS_FOLLOW(ops::M(e, ea, loc));                    \
  }
#define SDS_DECODED_Io(M)                                                   \
  bus_##M : {                                                               \
    SDS_TICK(M);                                                            \
    const Word loc = SDS_P();                                               \
    inst = e.read(loc);                                                     \
    if constexpr (isa::row(#M).form == Form::Memory) SDS_EA();              \
    ++p;                                                                   \
    SDS_SLOW(io_##M(inst, ea, loc));                                        \
    if constexpr (std::string_view(#M) == "SKS") SDS_POLLS(loc);            \
    SDS_NEXT();                                                             \
  }
#define SDS_DECODED_Special(M)
#define SDS_DECODED_Shift(M)
#define SDS_DECODED_Register(M)
#define SDS_DECODED_SHIFT(S)        \
  shift_##S : tc += info_[p].cost;       \
  ops::S(e, info_[p].operand);           \
  ++p;                             \
  SDS_NEXT();
#define SDS_DECODED_RCH(R)                        \
  rch_##R : SDS_TICK(RCH);                        \
  ops::register_change(e, isa::row(#R).word);     \
  ++p;                                           \
  SDS_NEXT();
#define SDS_DECODED_RCH_WORD(W)                   \
  rch_word_##W : SDS_TICK(RCH);                   \
  ops::register_change(e, W);                     \
  ++p;                                            \
  SDS_NEXT();
#define SDS_DECODED_EOM(S)                                                          \
  sys_##S : SDS_TICK(EOM);                                                          \
  ops::system_eom(e, interrupts_enabled_, isa::code(#S) & ~ops::kModeMask);         \
  ++p;                                                                             \
  SDS_NEXT();
#define SDS_ENTRY(M, KIND) SDS_ENTRY_##KIND(M)
#define SDS_ENTRY_Memory(M) &&direct_##M, &&indexed_##M, &&general_##M,
#define SDS_ENTRY_Io(M) &&bus_##M,
#define SDS_ENTRY_Special(M) &&special_##M,
#define SDS_ENTRY_Shift(M)
#define SDS_ENTRY_Register(M)
#define SDS_ENTRY_SHIFT(S) &&shift_##S,
#define SDS_ENTRY_RCH(R) &&rch_##R,
#define SDS_ENTRY_RCH_WORD(W) &&rch_word_##W,
#define SDS_ENTRY_EOM(S) &&sys_##S,

Stop Cpu::run_decoded(std::uint64_t budget, Cycle cycle_limit) {
  constexpr std::uint64_t kChunk = 4096;  // instructions between looks at the host's stop request
  constexpr bool kDebug = false;          // for SDS_EA
  static const void* const kEntry[] = {
      &&decode, &&wrap, SDS_CPU_OPS(SDS_ENTRY) SDS_CPU_SHIFTS(SDS_ENTRY_SHIFT) &&shift_general,
      SDS_CPU_REGISTER_CHANGES(SDS_ENTRY_RCH) SDS_CPU_REGISTER_CHANGE_WORDS(SDS_ENTRY_RCH_WORD) &&rch_general, SDS_CPU_SYSTEM_EOMS(SDS_ENTRY_EOM) &&sks_cpu, &&pop,
      &&pop_vector, &&unassigned};
  static_assert(std::size(kEntry) == kEntryCount);
  entry_labels_ = kEntry;
  const std::uint64_t bru_entry = reinterpret_cast<std::uint64_t>(&&direct_BRU);
  const Shift* const shifts = cfg_.model == k920 ? kShifts920.data() : kShifts930.data();
  const int indirect_limit = cfg_.indirect_limit;
  const double shift_per_position = cfg_.shift_cycles_per_position;
  const SksRule sks_rule = cfg_.sks_rule;
  ops::Regs e = run_regs();
  std::size_t p;  // P (a host-word index); 040000 and 040001 stand for 0 and 1 until `wrap`
  Cycle tc, limit = 0;  // the first instruction finds the limit at 0 and sets it
  Word inst = 0, ea = 0, op7 = 0;
  [[maybe_unused]] Word last_ea = 0;  // the debug loop's
  SDS_LOAD();
  stop_ = Stop{};
  if (!cycle_limit) cycle_limit = ~Cycle{0} >> kCountBits;
  SDS_NEXT();
decode: {  // an entry not decoded yet, or written since: decode it, then run it
  const Word loc = SDS_P();
  const Decoded decoded = decode(e.read(loc));
  handler_[loc] = decoded.handler, info_[loc] = decoded.info;
  goto* reinterpret_cast<const void*>(handler_[loc]);
}
wrap:  // past 37777: P continues at 0 (or 1 after a skip)
  p -= CoreMemory::kMaxWords;
  SDS_NEXT();
  SDS_CPU_OPS(SDS_DECODED)
  SDS_CPU_SHIFTS(SDS_DECODED_SHIFT)
shift_general: {  // indexed, indirect, invalid, or with a per-position cost too large to keep
  tc += info_[p].cost;
  const Word loc = SDS_P();
  inst = e.read(loc);
  op7 = (inst >> 15) & 0177;
  SDS_SHIFT_EA();
  switch (shifts[(op7 & 1) * 8 + ops::shift_sub(ea)]) {
    SDS_CPU_SHIFTS(SDS_SHIFT_CASE)
    default: goto unassigned_counted;
  }
  if (shift_per_position > 0)
    tc += Cycle{static_cast<unsigned>(std::ceil((ea & ops::kShiftCountMask) * shift_per_position))} << kCountBits;
  ++p;
  SDS_NEXT();
}
  SDS_CPU_REGISTER_CHANGES(SDS_DECODED_RCH)
  SDS_CPU_REGISTER_CHANGE_WORDS(SDS_DECODED_RCH_WORD)
rch_general:
  SDS_TICK(RCH);
  ops::register_change(e, e.read(SDS_P()));
  ++p;
  SDS_NEXT();
  SDS_CPU_SYSTEM_EOMS(SDS_DECODED_EOM)
sks_cpu:  // a system SKS that tests only the CPU's signals (OV, interrupts, breakpoint switches)
  SDS_TICK(SKS);
  p += 1 + ops::system_sks(e, info_[p].operand, interrupts_enabled_, switches_, sks_rule, false, true);
  SDS_NEXT();
pop:
  tc += info_[p].cost;
  SDS_FOLLOW(ops::POP(e, info_[p].operand, SDS_P()));
pop_vector: {  // POP and, in the same step, its vector word's BRU (a superinstruction)
  tc += info_[p].cost;
  const ops::Go g = ops::POP(e, info_[p].operand, SDS_P());
  p = ops::target(g);
  if (handler_[p] == bru_entry && tc < limit) {
    SDS_TICK(BRU);
    p = info_[p].operand;
  }
  SDS_NEXT();
}
special_HLT:  // P stays on the next word
  SDS_TICK(HLT);
  ++p;
  SDS_STOP(StopReason::Halt, SDS_P());
special_NOP:
  SDS_TICK(NOP);
  ++p;
  SDS_NEXT();
special_EXU: {  // the plain loop executes it and its target, and counts it
  SDS_SAVE();
  const std::uint64_t counted = instructions_;
  // Only the reason is kept: a Stop (its message) in scope would bar the jumps out of it.
  const StopReason why = run_plain<false>(1, 0).reason;
  budget -= instructions_ - counted;
  if (why != StopReason::StepDone) goto out;  // the registers are in the members
  SDS_LOAD();
  SDS_NEXT();
}
unassigned:  // the opcode's cycles on another model (EOD), or none: then the bound on the
             // count comes down by one instead
  tc += info_[p].cost;
  if (!(info_[p].cost >> kCountBits)) limit -= Cycle{1} << kCountBits;
unassigned_counted:  // (an invalid shift is charged as a shift)
  if (cfg_.unassigned_stops) SDS_STOP(StopReason::Unassigned, SDS_P());
  ++p;
  SDS_NEXT();
stopped:  // stop_ is set
  SDS_SAVE();
  goto out;
boundary:  // tc reached the limit: the budget, the host's stop request, the cycle limit
  SDS_COUNT();
  if (!budget) {
    SDS_SAVE();
    stop_ = Stop{StopReason::StepDone, SDS_P(), {}};
    goto out;
  }
  if (interrupt_requested_) {
    SDS_SAVE();
    stop(StopReason::Interrupted, SDS_P());
    goto out;
  }
  if ((tc >> kCountBits) >= cycle_limit) {
    SDS_SAVE();
    stop(StopReason::CycleLimit, SDS_P());
    goto out;
  }
  limit = std::min(cycle_limit, (tc >> kCountBits) + std::min(budget, kChunk)) << kCountBits;
  SDS_NEXT();
out:
  return stop_;
}

#undef SDS_ENTRY_EOM
#undef SDS_ENTRY_RCH_WORD
#undef SDS_ENTRY_RCH
#undef SDS_ENTRY_SHIFT
#undef SDS_ENTRY_Register
#undef SDS_ENTRY_Shift
#undef SDS_ENTRY_Special
#undef SDS_ENTRY_Io
#undef SDS_ENTRY_Memory
#undef SDS_ENTRY
#undef SDS_DECODED_EOM
#undef SDS_DECODED_RCH_WORD
#undef SDS_DECODED_RCH
#undef SDS_DECODED_SHIFT
#undef SDS_DECODED_Register
#undef SDS_DECODED_Shift
#undef SDS_DECODED_Special
#undef SDS_DECODED_Io
#undef SDS_DECODED_Memory
#undef SDS_DECODED
#undef SDS_POLLS
#undef SDS_TICK
#undef SDS_LEVEL
#undef SDS_COUNT
#undef SDS_P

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
using ops::is_system, ops::kEomCpuCodes, ops::kModeMask, ops::kSystemMode;
}  // namespace

// EOM: ROV, EIR, DIR, REO act on the CPU; what else a system word asks (AIR, the clock)
// goes to the bus without them, and every other EOM is the bus's.
Cpu::Exec Cpu::io_EOM(Word inst, Word, Word loc) {
  if (!is_system(inst)) return io_wait(bus_->eom(inst, cycles_), loc);
  const Word f = inst & ~kModeMask & kAddrMask;
  ops::Regs e = run_regs();
  ops::system_eom(e, interrupts_enabled_, f);
  r_.ov = e.ov;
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
  bool any = false, all = true;  // some / every buffer test calls for a skip
  for (Word t : ops::kSksChannelTests) {
    if (!(f & t)) continue;
    bool skip = false;
    const IoStatus st = bus_->sks((inst & ~kAddrMask) | kSystemMode | t, cycles_, skip);
    if (st.kind != IoStatus::Done) return io_wait(st, loc);
    any = any || skip, all = all && skip;
  }
  ops::Regs e = run_regs();
  if (ops::system_sks(e, f, interrupts_enabled_, switches_, cfg_.sks_rule, any, all)) r_.p = (r_.p + 1) & kAddrMask;
  r_.ov = e.ov;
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
