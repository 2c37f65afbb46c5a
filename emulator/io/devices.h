// devices.h — the 920's standard peripherals, each attachable to host files.
//
//   Typewriter tty;                 // units 01 (keyboard) / 041 (printer), 12.5 char/s
//   tty.set_printer([](const std::string& s) { std::cout << s; });
//   CardReader cr;                  // unit 06; decks stacked: cr.attach({"fort", "hello.cbn"})
//   CardPunch cp;                   // unit 046, writes SIMH CBN
//   PaperTapeReader ptr; PaperTapePunch ptp;   // units 04 / 044, odd parity in 0100
//   LinePrinter lpt;                // unit 060, a text file with SIMH's habits
//
// Speeds (emulated time; each a `set DEV ...` parameter, see docs/IO.md):
//  - typewriter out 12.5 char/s (80 ms a character): the memo's breakpoint typeout of
//    about 45 characters then takes 3.6 s, inside the memo's "3-4 seconds"
//    (fortran2.md §7; sds920-timing.md §4.1 has no 920 figure);
//  - paper-tape reader 300 frames/s, punch 60 frames/s (sds920-timing.md §4.2, the 930's
//    figures; the punch has no source);
//  - card reader 400 cards/min: 50 ms feed, 80 columns in 100 ms (1.25 ms a column; a
//    binary column's two characters 0.625 ms apart), trailing edge half a column after
//    column 80 — the end-of-record then disconnects W (sds920-timing.md §4.3: unknown);
//  - card punch 100 cards/min, punched row by row: 12 connects a card, 50 ms each;
//  - line printer 600 lines/min: characters into its buffer at 10 us, 100 ms a line.
//
// Formats: CBN = 160 bytes a card, column n in bytes 2n-2 (rows 12,11,0,1,2,3) and
// 2n-1 (rows 4-9), odd parity in bit 6, card mark in bit 7 of byte 0 (sds-software
// README §3.1); a text deck = one ASCII line a card, IBM 026 FORTRAN punches (§3.3).
// Paper tape = one byte a frame, 0100 = parity, 0 = blank (leader/gap).
//
// Known inaccuracies: device speeds are inferred (see above); the keyboard has no
// case shift; the card punch ignores the real punch's row timing within a card and
// the reader never reports a rate error (see io_system.h).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "emulator/io/io_system.h"

namespace sds::io {

// ---- card decks ----------------------------------------------------------------------

struct Card {
  std::array<std::uint16_t, 80> col{};  // Hollerith, bit 11 = row 12 ... bit 0 = row 9
  std::string origin;                   // "file:card" for messages
};

// Reads a deck file: CBN column binary or an ASCII text deck (chosen by content: a
// file of printable ASCII lines is text). Throws std::runtime_error with file:card or
// file:line:column on bad input (truncated card, bad parity, unpunchable character).
std::vector<Card> read_deck(const std::string& path);
std::vector<Card> text_to_cards(const std::string& text, const std::string& name);
std::vector<Card> cbn_to_cards(const std::vector<std::uint8_t>& bytes, const std::string& name);
std::vector<std::uint8_t> cards_to_cbn(const std::vector<Card>& cards);
// The 40 binary words of a card (README §3.2).
std::array<Word, 40> card_words(const Card& c);

// ---- typewriter ----------------------------------------------------------------------

class Typewriter final : public Device {
 public:
  Typewriter();
  bool has_unit(unsigned u) const override { return u == 001 || u == 041; }
  IoStatus connect(unsigned unit, Word inst, Cycle now) override;
  void disconnect(Cycle now) override;
  Input next_input(Cycle now) override;
  void take_input(Cycle at) override;
  Cycle output_ready() const override { return ready_; }
  IoStatus output(unsigned ch, Cycle at) override;
  void flush() override;
  void reset() override;

  // Where printed text goes (ASCII, CR as "\r\n", as SIMH writes it).
  void set_printer(std::function<void(const std::string&)> f) { printer_ = std::move(f); }
  // Every printed character also goes to these (expect matching, operator procedures).
  void add_listener(std::function<void(const std::string&)> f) { listeners_.push_back(std::move(f)); }
  bool attach_transcript(const std::string& path, std::string& error);
  void detach_transcript();
  // Where the printed text goes could not take it (the Machine's console stream): the
  // next character stops the machine with this as the I/O error.
  void output_failed(const std::string& what);
  // The operator types: characters queue up, one each `key_seconds` of emulated time.
  // Returns false (and a message) for a character that has no key.
  bool type(const std::string& text, Cycle now, std::string& error);
  std::size_t pending_keys() const { return keys_.size(); }
  // W is connected to the keyboard (unit 01): the program reads keys.
  bool keyboard_connected() const { return input_connected_; }
  const std::string& printed() const { return printed_; }  // all output so far

  double char_seconds = 0.080;  // 12.5 char/s
  double key_seconds = 0.200;   // the operator's typing, 5 keys a second

 private:
  void print(const std::string& s);
  Cycle ready_ = 0;
  bool input_connected_ = false;
  std::deque<std::pair<unsigned, Cycle>> keys_;  // code, time it is struck
  std::function<void(const std::string&)> printer_;
  std::vector<std::function<void(const std::string&)>> listeners_;
  std::ofstream transcript_;
  std::string transcript_name_;
  std::string printed_;
};

// ---- paper tape ----------------------------------------------------------------------

// A text tape (printable ASCII lines, one record each) as frames: leader, the characters
// in internal code with odd parity, CR after each line, trailer. nullopt and
// "file:line: ..." for a character with no code.
std::optional<std::vector<std::uint8_t>> text_to_tape(const std::string& text, const std::string& name,
                                                      std::string& error);

// Attaching a file reads it as frames (SIMH .ptp), or, if it is printable ASCII lines,
// as a text tape (text_to_tape).
class PaperTapeReader final : public Device {
 public:
  PaperTapeReader() : Device("PTR") {}
  bool has_unit(unsigned u) const override { return u == 004; }
  IoStatus connect(unsigned unit, Word inst, Cycle now) override;
  void disconnect(Cycle now) override;
  Input next_input(Cycle now) override;
  void take_input(Cycle at) override;
  void reset() override { connected_ = false; }

  bool attach(const std::string& path, std::string& error);
  void attach_bytes(std::vector<std::uint8_t> tape, std::string name);
  void detach();
  bool attached() const { return !name_.empty(); }
  std::size_t position() const { return pos_; }
  std::string describe() const;

  double frame_seconds = 1.0 / 300;

 private:
  std::vector<std::uint8_t> tape_;
  std::string name_;
  std::size_t pos_ = 0, pending_ = 0;
  bool connected_ = false, start_of_record_ = false;
  Cycle due_ = 0;
};

class PaperTapePunch final : public Device {
 public:
  PaperTapePunch() : Device("PTP") {}
  bool has_unit(unsigned u) const override { return u == 044; }
  IoStatus connect(unsigned unit, Word inst, Cycle now) override;
  void disconnect(Cycle) override {}
  Cycle output_ready() const override { return ready_; }
  IoStatus output(unsigned ch, Cycle at) override;
  void flush() override;
  bool attach(const std::string& path, std::string& error);
  void detach();
  bool attached() const { return out_.is_open(); }
  std::uint64_t frames() const { return frames_; }

  double frame_seconds = 1.0 / 60;

 private:
  std::ofstream out_;
  std::string name_;
  Cycle ready_ = 0;
  std::uint64_t frames_ = 0;
};

// ---- cards ---------------------------------------------------------------------------

class CardReader final : public Device {
 public:
  CardReader() : Device("CR") {}
  bool has_unit(unsigned u) const override { return u == 006; }
  IoStatus connect(unsigned unit, Word inst, Cycle now) override;
  void disconnect(Cycle now) override;
  IoStatus command(Word inst, Cycle now) override;
  IoStatus test(Word inst, unsigned cond, Cycle now, bool& skip) override;
  Input next_input(Cycle now) override;
  void take_input(Cycle at) override;
  void reset() override;

  // Stacks the files in order (SIMH `att cr A,B,C`); replaces what was in the hopper.
  bool attach(const std::vector<std::string>& files, std::string& error);
  void attach_cards(std::vector<Card> cards, std::vector<std::string> names);
  void detach();
  bool attached() const { return !names_.empty(); }
  std::size_t hopper() const { return cards_.size() - next_; }
  std::size_t cards_read() const { return next_; }
  std::string describe() const;

  double feed_seconds = 0.050;
  double column_seconds = 0.00125;

 private:
  enum class State { Idle, Feeding, Reading };
  bool ready() const { return state_ == State::Idle && hopper() > 0; }
  void not_ready_notice();
  std::vector<Card> cards_;
  std::vector<std::string> names_;
  std::size_t next_ = 0;
  State state_ = State::Idle;
  const Card* card_ = nullptr;
  bool binary_ = false;
  unsigned col_ = 0, half_ = 0, chars_ = 0;
  Cycle due_ = 0;
  bool empty_noticed_ = false;
};

class CardPunch final : public Device {
 public:
  CardPunch() : Device("CP") {}
  bool has_unit(unsigned u) const override { return u == 046; }
  IoStatus connect(unsigned unit, Word inst, Cycle now) override;
  void disconnect(Cycle now) override;
  IoStatus command(Word, Cycle) override { return IoStatus::done(); }
  IoStatus test(Word inst, unsigned cond, Cycle now, bool& skip) override;
  Cycle output_ready() const override { return ready_; }
  IoStatus output(unsigned ch, Cycle at) override;
  void flush() override;
  void finish() override;
  void reset() override {}

  bool attach(const std::string& path, std::string& error);
  void detach();
  bool attached() const { return out_.is_open(); }
  std::uint64_t cards() const { return cards_; }
  std::string describe() const;

  double row_seconds = 0.050;
  double char_seconds = 10e-6;

 private:
  void punch();
  std::ofstream out_;
  std::string name_;
  Card buf_;
  bool in_punch_ = false, binary_ = false;
  unsigned pos_ = 0, chars_ = 0, rows_ = 0;
  Cycle ready_ = 0;
  std::uint64_t cards_ = 0;
};

// ---- line printer --------------------------------------------------------------------

class LinePrinter final : public Device {
 public:
  LinePrinter() : Device("LPT") {}
  bool has_unit(unsigned u) const override { return u == 060; }
  IoStatus connect(unsigned unit, Word inst, Cycle now) override;
  void disconnect(Cycle now) override;
  IoStatus command(Word inst, Cycle now) override;
  IoStatus test(Word inst, unsigned cond, Cycle now, bool& skip) override;
  Cycle output_ready() const override { return ready_; }
  IoStatus output(unsigned ch, Cycle at) override;
  void flush() override;
  void reset() override { line_.clear(); }

  bool attach(const std::string& path, std::string& error);
  // Prints into `out` (not owned) instead of a file: `sds920 go` gives the typewriter's
  // stream, so that printer and typewriter lines stay in the order they were printed.
  void attach_stream(std::ostream& out, const std::string& name);
  void detach();
  bool attached() const { return sink_ != nullptr; }
  std::uint64_t lines() const { return lines_; }

  static constexpr std::size_t kWidth = 132;
  double char_seconds = 10e-6;
  double line_seconds = 0.100;

 private:
  std::ofstream out_;
  std::ostream* sink_ = nullptr;  // &out_, or the stream of attach_stream
  std::string name_, line_;
  bool error_ = false;
  Cycle ready_ = 0;
  std::uint64_t lines_ = 0;
};

}  // namespace sds::io
