// io_system.h — the 920's W buffer and its channel, and the device interface.
//
//   Cpu cpu;
//   IoSystem io;  cpu.attach(&io);     // the CPU tells it its cycle time
//   Typewriter tty;  io.add(&tty);     // units 01 (keyboard) and 041 (printer)
//   // program: EOM 02641 / MIW 310 / MIW 311 / EOM 14000 (TOP) / SKS 21000 / BRU *-1
//   // -> the typewriter types "HELLO" + CR at 12.5 char/s, in emulated time: the MIWs
//   //    wait (IoStatus::Wait) until the typewriter has taken the last character.
//
// The W buffer (sds920.md §7.2-§7.3): EOM mode 0 connects unit u with pp+1 characters a
// word (bits 15-16), binary flag 01000, no-leader flag 02000; EOM 0 with u = 0
// disconnects; EOM 14000 (TOP) disconnects an output device once its last character is
// out. MIW loads W when it is empty, WIM takes W when it holds a full word; otherwise
// they answer Wait{t}: t is the cycle of the next character transfer, so the CPU's
// clock jumps there. On input, characters shift in from the right; at end of record
// the channel left-justifies a partial word (a full zero word when nothing is left) and
// disconnects. SKS 21000 (BRTW) skips when W is not connected, 20010 (BETW) when there
// was no error: the CPU asks these one at a time (it decodes the system words itself and
// combines their tests, bus.h). SIMH 4.x (sds_io.c) is the peer these choices were
// compared with.
//
// Time is lazy: the channel and the devices are advanced to the CPU's `now` whenever
// the CPU touches the bus, and at halts (Machine). Events are processed in time order,
// so results do not depend on how often that happens.
//
// Known inaccuracies:
//  - no priority interrupts, no Y buffer, no 930 channels C-H or interlace;
//  - input devices never overrun: a reader whose character finds W still full waits for
//    the WIM (a real card reader would set the rate error), so programs slower than the
//    device still work; the rate-error flag is only set by tape parity errors;
//  - a connect while W is busy stops the machine (as SIMH does); the 920's real
//    behaviour is unknown.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "emulator/bus.h"

namespace sds::io {

class IoSystem;

// One peripheral. A device answers one or more unit codes on the W buffer; it may also
// take EOM mode-1 commands, SKS tests and POTs. Times are CPU cycles.
class Device {
 public:
  explicit Device(std::string name) : name_(std::move(name)) {}
  virtual ~Device() = default;
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  const std::string& name() const { return name_; }
  virtual bool has_unit(unsigned unit) const = 0;

  // EOM mode 0: unit `unit` connected to W (inst is the whole EOM).
  virtual IoStatus connect(unsigned unit, Word inst, Cycle now) = 0;
  // W disconnected from this device (EOM 0, TOP done, end of record, error).
  virtual void disconnect(Cycle now) = 0;
  // EOM mode 1 with this device's unit.
  virtual IoStatus command(Word inst, Cycle now);
  // SKS mode 1 with this device's unit; `cond` = address bits 12-16.
  virtual IoStatus test(Word inst, unsigned cond, Cycle now, bool& skip);
  virtual IoStatus pot(Word value, Cycle now);

  // Input devices: the next thing the device will hand to W.
  struct Input {
    enum Kind : unsigned char { None, Char, EndOfRecord, Error } kind = None;
    Cycle at = 0;       // earliest cycle (the channel may take it later, never earlier)
    unsigned ch = 0;    // the 6-bit character
    bool bad = false;   // parity error on this character (sets the buffer error)
    std::string why;    // None: why nothing is coming; Error: what went wrong
  };
  virtual Input next_input(Cycle now) { (void)now; return {Input::None, 0, 0, false, name_ + " is not an input device"}; }
  // The channel took next_input()'s event at cycle `at`.
  virtual void take_input(Cycle at) { (void)at; }
  // Output devices: earliest cycle the next character can be accepted, and the transfer.
  virtual Cycle output_ready() const { return 0; }
  virtual IoStatus output(unsigned ch, Cycle at) { (void)ch, (void)at; return IoStatus::done(); }

  // Host side: make every file complete (at a halt, an error, SIGINT) ...
  virtual void flush() {}
  // ... and finish what the device has in hand (exit, detach).
  virtual void finish() { flush(); }
  // Console `reset` / `boot`: the device's own state back to idle (files stay attached).
  virtual void reset() {}
  // The first failure to write one of the device's host files ("LPT: out.txt: No space
  // left on device"), "" while there is none. An output that fails stops the machine
  // (the device answers an I/O error); Machine::output_error() collects these.
  const std::string& write_error() const { return write_error_; }

 protected:
  friend class IoSystem;
  IoSystem* io_ = nullptr;
  // Whether `f` is still good after a write; if not, the failure is recorded (the first
  // one, with errno's text) and false returned.
  bool wrote(const std::ostream& f, const std::string& path);
  std::string write_error_;
  // Seconds -> cycles at the CPU's current cycle time.
  Cycle cycles(double seconds) const;
  double seconds(Cycle c) const;
  // A message for the operator ("CR: hopper empty"), shown by the console.
  void notice(const std::string& text) const;

 private:
  std::string name_;
};

class IoSystem final : public IoBus {
 public:
  void add(Device* d);  // not owned; the unit codes of devices must not overlap
  const std::vector<Device*>& devices() const { return devices_; }
  double cycle_us() const { return cycle_us_; }

  // IoBus
  IoStatus eom(Word inst, Cycle now) override;
  IoStatus sks(Word inst, Cycle now, bool& skip) override;
  IoStatus to_buffer(Channel ch, Word value, Cycle now) override;
  IoStatus from_buffer(Channel ch, Word& value, Cycle now) override;
  IoStatus pot(Word value, Cycle now) override;
  IoStatus pin(Word& value, Cycle now) override;
  void set_cycle_time(double cycle_us) override { cycle_us_ = cycle_us; }
  // After advance(now): the next output transfer of W, or never (no device on W, or output
  // with W empty); `now` while held or on input (the input device decides).
  Cycle quiet_until(Cycle now) const override;

  // Bring the channel and every device up to cycle `now`.
  void advance(Cycle now);
  // The machine has stopped: an output device finishes the word(s) in W (the operator
  // takes longer to press RUN than the typewriter takes to finish its line), and a
  // pending TOP disconnects. Input is left as it is. Returns the cycle reached.
  Cycle drain_output(Cycle now);
  // Freeze the channel where it is (the console stops the machine on an EXPECT match:
  // nothing more may be typed); release() when the machine runs again.
  void hold() { held_ = true; }
  void release() { held_ = false; }
  // Power-on/console reset: W disconnected and empty, devices idle.
  void reset();
  void flush_all();
  void finish_all();

  // Alert (EOM mode 1 to a POT device): the next POT goes to `d`.
  void set_alert(Device* d) { alerted_ = d; }
  // Operator messages (device not ready, end of tape...): printed by the Machine.
  void set_notice_sink(std::function<void(const std::string&)> f) { notice_ = std::move(f); }
  void notice(const std::string& text) const;

  // The W buffer, for `show chan w` and tests.
  struct WState {
    unsigned unit = 0;   // connected unit, 0 = not connected
    Word war = 0;        // word assembly register
    unsigned count = 0;  // characters in W
    unsigned cpw = 0;    // characters per word - 1
    bool error = false;
    bool top_pending = false;
  };
  const WState& w() const { return w_; }
  std::string describe_w() const;

 private:
  Device* find(unsigned unit) const;
  bool connected_output() const { return (w_.unit & 040) != 0; }
  void disconnect(Cycle now);
  // The cycle of the next channel transfer, or 0 when none is coming.
  Cycle next_transfer(Cycle now, std::string* why);
  static std::string inst_text(const char* what, Word inst);

  double cycle_us_ = 8.0;  // the CPU's, set when it attaches this bus
  std::vector<Device*> devices_;
  Device* dev_ = nullptr;  // connected to W
  WState w_;
  Cycle room_since_ = 0;   // input: W empty since; output: data in W since
  Device* alerted_ = nullptr;
  bool held_ = false;
  std::function<void(const std::string&)> notice_;
};

}  // namespace sds::io
