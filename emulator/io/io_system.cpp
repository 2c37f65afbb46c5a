// io_system.cpp — the W buffer channel. See io_system.h.
#include "emulator/io/io_system.h"

#include "emulator/isa.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <iostream>

namespace sds::io {

// ---- Device defaults ---------------------------------------------------------------

IoStatus Device::command(Word inst, Cycle) {
  return IoStatus::error(name_ + " has no EOM function " + octal(inst & kAddrMask, 5));
}
IoStatus Device::test(Word inst, unsigned, Cycle, bool&) {
  return IoStatus::error(name_ + " has no SKS test " + octal(inst & kAddrMask, 5));
}
IoStatus Device::pot(Word, Cycle) { return IoStatus::error(name_ + " takes no POT"); }

Cycle Device::cycles(double s) const {
  const double us = io_ ? io_->cycle_us() : 8.0;
  return static_cast<Cycle>(std::llround(s * 1e6 / us));
}
double Device::seconds(Cycle c) const { return static_cast<double>(c) * (io_ ? io_->cycle_us() : 8.0) * 1e-6; }
bool Device::wrote(const std::ostream& f, const std::string& path) {
  if (f.good()) return true;
  if (write_error_.empty())
    write_error_ = name_ + ": " + path + ": cannot write (" + (errno ? std::strerror(errno) : "write failed") + ")";
  return false;
}

void Device::notice(const std::string& text) const {
  if (io_) io_->notice(text);
}

// ---- IoSystem ----------------------------------------------------------------------

void IoSystem::add(Device* d) {
  d->io_ = this;
  devices_.push_back(d);
}

void IoSystem::notice(const std::string& text) const {
  if (notice_) notice_(text);
  else std::cerr << text << '\n';
}

Device* IoSystem::find(unsigned unit) const {
  for (Device* d : devices_)
    if (d->has_unit(unit)) return d;
  return nullptr;
}

std::string IoSystem::inst_text(const char* what, Word inst) {
  return std::string(what) + " " + octal(inst & kAddrMask, 5);
}

void IoSystem::disconnect(Cycle now) {
  Device* d = dev_;
  dev_ = nullptr;
  w_.unit = 0;
  w_.top_pending = false;
  if (d) d->disconnect(now);
}

void IoSystem::reset() {
  dev_ = nullptr;
  w_ = WState{};
  alerted_ = nullptr;
  room_since_ = 0;
  held_ = false;
  for (Device* d : devices_) d->reset();
}

void IoSystem::flush_all() {
  for (Device* d : devices_) d->flush();
}
void IoSystem::finish_all() {
  for (Device* d : devices_) d->finish();
}

// Moves characters between W and the connected device, in time order, up to `now`.
void IoSystem::advance(Cycle now) {
  if (held_) return;
  for (int guard = 0; dev_ && guard < 1000000; ++guard) {
    if (!connected_output()) {
      if (w_.count > w_.cpw) return;  // W full: the device waits for the WIM
      Device::Input in = dev_->next_input(now);
      if (in.kind == Device::Input::None) return;
      const Cycle t = std::max(in.at, room_since_);
      if (t > now) return;
      dev_->take_input(t);
      if (in.kind == Device::Input::Char) {
        w_.war = ((w_.war << 6) | (in.ch & 077)) & kWordMask;
        ++w_.count;
        if (in.bad) w_.error = true;
        continue;
      }
      // End of record (or a device error): the channel fills the word out to the left
      // and disconnects (SIMH chan_read/chan_flush_war, compatible mode).
      if (in.kind == Device::Input::Error) {
        w_.error = true;
        if (!in.why.empty()) notice(in.why);
      }
      const unsigned missing = w_.cpw + 1 - w_.count;
      w_.war = missing >= 4 ? 0 : (w_.war << (6 * missing)) & kWordMask;
      w_.count = w_.cpw + 1;
      room_since_ = t;
      disconnect(t);
      return;
    }
    // Output: the device takes characters from the left of W.
    if (w_.count == 0) {
      if (w_.top_pending) disconnect(std::max(room_since_, Cycle{0}));
      return;
    }
    const Cycle t = std::max(dev_->output_ready(), room_since_);
    if (t > now) return;
    const unsigned ch = (w_.war >> 18) & 077;
    w_.war = (w_.war << 6) & kWordMask;
    --w_.count;
    IoStatus st = dev_->output(ch, t);
    if (st.kind == IoStatus::Error || st.kind == IoStatus::Stall) {
      w_.error = true;
      notice(st.message);
      disconnect(t);
      return;
    }
    if (w_.count == 0) {
      room_since_ = t;
      if (w_.top_pending) {
        disconnect(t);
        return;
      }
    }
  }
}

Cycle IoSystem::quiet_until(Cycle now) const {
  constexpr Cycle kNever = ~Cycle{0};
  if (held_) return now;
  if (!dev_) return kNever;
  if (!connected_output()) return now;
  if (w_.count == 0) return w_.top_pending ? now : kNever;
  return std::max({dev_->output_ready(), room_since_, now});
}

Cycle IoSystem::drain_output(Cycle now) {
  advance(now);
  Cycle t = now;
  for (int guard = 0; guard < 64 && dev_ && connected_output() && w_.count > 0; ++guard) {
    t = std::max(t, next_transfer(t, nullptr));
    advance(t);
  }
  return t;
}

Cycle IoSystem::next_transfer(Cycle now, std::string* why) {
  if (!dev_) {
    if (why) *why = "no device is connected to the W buffer";
    return 0;
  }
  if (connected_output()) return std::max({dev_->output_ready(), room_since_, now + 1});
  Device::Input in = dev_->next_input(now);
  if (in.kind == Device::Input::None) {
    if (why) *why = in.why;
    return 0;
  }
  return std::max({in.at, room_since_, now + 1});
}

IoStatus IoSystem::eom(Word inst, Cycle now) {
  advance(now);
  const Word f = inst & kAddrMask;
  const unsigned mode = (f >> 12) & 3;
  const unsigned unit = f & 077;
  if (inst & kIndexBit) return IoStatus::error(inst_text("EOD/EOM to a 930 channel", inst) + ": not on the 920");
  const bool y = (f & 0100) != 0;
  alerted_ = nullptr;
  switch (mode) {
    case 0: {
      if (y) return IoStatus::error(inst_text("EOM", inst) + ": no Y buffer on this machine");
      if (unit == 0) {
        disconnect(now);
        return IoStatus::done();
      }
      Device* d = find(unit);
      if (!d) return IoStatus::error(inst_text("EOM", inst) + ": no device with unit " + octal(unit, 2));
      // A connect while W is still connected is an error (SIMH sds_io.c does the same;
      // the 920's behaviour is not documented).
      if (dev_)
        return IoStatus::error(inst_text("EOM", inst) + ": W buffer busy (connected to " + dev_->name() + ")");
      w_.war = 0;
      w_.count = 0;
      w_.error = false;
      w_.top_pending = false;
      w_.cpw = (f >> 7) & 3;
      if (IoStatus st = d->connect(unit, inst, now); st.kind != IoStatus::Done) return st;
      dev_ = d;
      w_.unit = unit;
      room_since_ = now;
      return IoStatus::done();
    }
    case 1: {
      if (unit != 0) {
        Device* d = find(unit);
        if (!d) return IoStatus::error(inst_text("EOM", inst) + ": no device with unit " + octal(unit, 2));
        IoStatus st = d->command(inst, now);
        advance(now);
        return st;
      }
      if (f & 04000) {  // TOP: terminate output
        if (dev_ && connected_output()) {
          if (w_.count) w_.top_pending = true;
          else disconnect(now);
        }
        return IoStatus::done();
      }
      return IoStatus::done();  // alert address / data chain: 930 channel features, ignored
    }
    case 2:
      // System codes the CPU left to the bus: AIR, clock arm/disarm — nothing on this
      // machine answers them; accepted so that programs that set them up still run.
      return IoStatus::done();
    default:
      return IoStatus::error(inst_text("EOM", inst) + ": no special (mode 3) device");
  }
}

IoStatus IoSystem::sks(Word inst, Cycle now, bool& skip) {
  advance(now);
  const Word f = inst & kAddrMask;
  const unsigned mode = (f >> 12) & 3;
  const unsigned unit = f & 077;
  skip = false;
  if (mode == 2) {
    // A buffer test of a system word, one at a time (the CPU decodes the rest and combines
    // the answers): skip when the signal is not set.
    switch (f) {
      case isa::code("BETW"): skip = !w_.error; break;  // no W buffer error
      case isa::code("BETY"): skip = true; break;       // no Y buffer here: never an error
      case isa::code("BRTW"): skip = w_.unit == 0; break;  // W not busy
      case isa::code("BRTY"): skip = true; break;       // nor busy
      default: return IoStatus::error(inst_text("SKS", inst) + ": not a buffer test");
    }
    return IoStatus::done();
  }
  if (mode == 1) {
    if (inst & kIndexBit) return IoStatus::error(inst_text("SKS", inst) + ": no 930 channels on this machine");
    if (unit == 0) {  // channel tests CAT, CZT, CET, CIT
      skip = ((f & 04000) && w_.unit == 0) || (f & 02000) || ((f & 01000) && !w_.error);
      return IoStatus::done();
    }
    Device* d = find(unit);
    if (!d) return IoStatus::error(inst_text("SKS", inst) + ": no device with unit " + octal(unit, 2));
    return d->test(inst, (f >> 7) & 037, now, skip);
  }
  return IoStatus::error(inst_text("SKS", inst) + ": no such test");
}

IoStatus IoSystem::to_buffer(Channel ch, Word value, Cycle now) {
  if (ch == Channel::Y) return IoStatus::error("MIY: no Y buffer on this machine");
  advance(now);
  if (w_.count != 0) {
    if (dev_ && !connected_output())
      return IoStatus::error("MIW while the W buffer is connected to input device " + dev_->name());
    std::string why;
    const Cycle t = next_transfer(now, &why);
    if (!t) return IoStatus::error("MIW: W buffer full and " + why);
    return IoStatus::wait(t);
  }
  if (!dev_) return IoStatus::error("MIW: no device is connected to the W buffer");
  if (!connected_output()) return IoStatus::error("MIW while the W buffer is connected to input device " + dev_->name());
  w_.war = value & kWordMask;
  w_.count = w_.cpw + 1;
  room_since_ = now;
  advance(now);
  return IoStatus::done();
}

IoStatus IoSystem::from_buffer(Channel ch, Word& value, Cycle now) {
  if (ch == Channel::Y) return IoStatus::error("YIM: no Y buffer on this machine");
  advance(now);
  if (w_.count > w_.cpw) {
    value = w_.war;
    w_.war = 0;
    w_.count = 0;
    room_since_ = now;
    advance(now);
    return IoStatus::done();
  }
  if (!dev_) return IoStatus::error("WIM: no device is connected to the W buffer");
  if (connected_output()) return IoStatus::error("WIM while the W buffer is connected to output device " + dev_->name());
  std::string why;
  const Cycle t = next_transfer(now, &why);
  if (!t) return IoStatus::stall(why);
  return IoStatus::wait(t);
}

IoStatus IoSystem::pot(Word value, Cycle now) {
  advance(now);
  if (!alerted_) return IoStatus::error("POT with no device alerted (EOM 01007n selects a D-A channel)");
  return alerted_->pot(value, now);
}

IoStatus IoSystem::pin(Word&, Cycle now) {
  advance(now);
  return IoStatus::error("PIN: no parallel input device on this machine");
}

std::string IoSystem::describe_w() const {
  std::string s = "W buffer: ";
  if (w_.unit) s += "connected to unit " + octal(w_.unit, 2) + " (" + (dev_ ? dev_->name() : "?") + ")";
  else s += "not connected";
  s += ", " + std::to_string(w_.cpw + 1) + " char/word, " + std::to_string(w_.count) + " in W, WAR " + octal(w_.war);
  if (w_.error) s += ", error";
  if (w_.top_pending) s += ", TOP pending";
  return s;
}

}  // namespace sds::io
