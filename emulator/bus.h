// bus.h — the narrow interface between the CPU and everything outside it.
//
//   class Typewriter : public IoBus { ... };       // devices implement IoBus (io/)
//   cpu.attach(&io);                               // the CPU only ever sees IoBus
//   EOM 02641  -> bus.eom(00202641, now)           // connect typewriter output to W
//   MIW 310    -> bus.miw(Channel::W, M[310], now) // Wait{until} stalls the CPU clock
//
// The CPU calls these for EOM/EOD, SKS, MIW/WIM (W buffer), MIY/YIM (Y buffer), POT and
// PIN. The CPU decodes the system words (EOM/SKS mode 2) itself: ROV, REO, EIR/DIR, OVT,
// IET/IDT and the breakpoint-switch tests BPT1-4 never reach the bus; of a system SKS the
// bus is asked each buffer test alone (BETW, BETY, BRTW, BRTY: `SKS 21000`), and the CPU
// combines the answers (CpuConfig::sks_rule); of a system EOM it gets what is left after
// the CPU's codes (AIR, the clock). Devices depend on this header; the CPU never includes a
// device, and the bus never sees the CPU.
//
// Time: `now` is the CPU's cycle counter when the instruction executes. A device that is
// not ready answers Wait with the cycle at which to try again; the CPU advances its clock
// to that cycle and re-executes the instruction, so a program that waits for a device
// spends emulated time as it did in 1965 (sds920-timing.md §5).
#pragma once

#include <string>

#include "emulator/word.h"

namespace sds {

enum class Channel : unsigned char { W, Y };

struct IoStatus {
  enum Kind : unsigned char {
    Done,      // the operation completed
    Wait,      // not ready: retry the instruction at cycle `until`
    Stall,     // will never become ready (nothing connected, reader empty...): stop
    Error,     // invalid for this device: stop with `message`
  } kind = Done;
  Cycle until = 0;
  std::string message;

  static IoStatus done() { return {}; }
  static IoStatus wait(Cycle until) { return {Wait, until, {}}; }
  static IoStatus stall(std::string why) { return {Stall, 0, std::move(why)}; }
  static IoStatus error(std::string why) { return {Error, 0, std::move(why)}; }
};

class IoBus {
 public:
  virtual ~IoBus() = default;
  // EOM (opcode 02) or EOD (06): `inst` is the whole instruction word.
  virtual IoStatus eom(Word inst, Cycle now) = 0;
  // SKS (opcode 40): set `skip` when the tested condition calls for a skip.
  virtual IoStatus sks(Word inst, Cycle now, bool& skip) = 0;
  // MIW/MIY: memory word into the buffer, when the buffer is empty.
  virtual IoStatus to_buffer(Channel ch, Word value, Cycle now) = 0;
  // WIM/YIM: buffer word into memory, when the buffer is full.
  virtual IoStatus from_buffer(Channel ch, Word& value, Cycle now) = 0;
  // POT / PIN: 24 bits in parallel to / from the alerted device.
  virtual IoStatus pot(Word value, Cycle now) = 0;
  virtual IoStatus pin(Word& value, Cycle now) = 0;
  // The first cycle after `now` at which the bus, left alone (no I/O instruction), changes:
  // until then every buffer test of a system SKS answers as it did at `now` and advances
  // nothing, so the CPU may run a loop that only polls such a test up to that cycle at
  // once (Cpu, run_decoded). The default, `now`, promises nothing.
  virtual Cycle quiet_until(Cycle now) const { return now; }
  // The CPU's memory cycle in microseconds: told when the bus is attached and whenever the
  // CPU is configured, for devices timed in seconds.
  virtual void set_cycle_time(double cycle_us) { (void)cycle_us; }
};

// The bus of a bare CPU: no devices at all. Every operation stops the machine with a
// message naming the instruction, so a program that expects I/O is told so.
class EmptyBus final : public IoBus {
 public:
  IoStatus eom(Word inst, Cycle) override { return none("EOM", inst); }
  IoStatus sks(Word inst, Cycle, bool&) override { return none("SKS", inst); }
  IoStatus to_buffer(Channel, Word, Cycle) override { return none("MIW", 0); }
  IoStatus from_buffer(Channel, Word&, Cycle) override { return none("WIM", 0); }
  IoStatus pot(Word, Cycle) override { return none("POT", 0); }
  IoStatus pin(Word&, Cycle) override { return none("PIN", 0); }

 private:
  static IoStatus none(const char* what, Word inst) {
    return IoStatus::error(std::string("no such device: ") + what + " " + octal(inst & kAddrMask, 5));
  }
};

}  // namespace sds
