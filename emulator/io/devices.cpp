// devices.cpp — typewriter, paper tape, cards, line printer. See devices.h.
#include "emulator/io/devices.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iterator>
#include <stdexcept>

#include "emulator/io/charset.h"
#include "emulator/input_file.h"

namespace sds::io {

// ---- decks ---------------------------------------------------------------------------

std::vector<Card> text_to_cards(const std::string& text, const std::string& name) {
  std::vector<Card> cards;
  std::size_t line = 0, start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string l = text.substr(start, end - start);
    start = end + 1;
    ++line;
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (l.size() > 80)
      throw std::runtime_error(name + ":" + std::to_string(line) + ": line longer than 80 columns (" +
                               std::to_string(l.size()) + ")");
    Card c;
    c.origin = name + ":" + std::to_string(line);
    for (std::size_t i = 0; i < l.size(); ++i) {
      auto h = text_to_hollerith(l[i]);
      if (!h)
        throw std::runtime_error(name + ":" + std::to_string(line) + ":" + std::to_string(i + 1) +
                                 ": character '" + std::string(1, l[i]) + "' has no card punch code");
      c.col[i] = static_cast<std::uint16_t>(*h);
    }
    cards.push_back(c);
  }
  return cards;
}

std::vector<Card> cbn_to_cards(const std::vector<std::uint8_t>& b, const std::string& name) {
  if (b.size() % 160 != 0)
    throw std::runtime_error(name + ": truncated card image: " + std::to_string(b.size()) + " bytes, card " +
                             std::to_string(b.size() / 160 + 1) + " has only " + std::to_string(b.size() % 160) +
                             " of 160");
  std::vector<Card> cards;
  for (std::size_t k = 0; k < b.size() / 160; ++k) {
    Card c;
    c.origin = name + ": card " + std::to_string(k + 1);
    for (unsigned n = 0; n < 80; ++n) {
      const std::uint8_t hi = b[k * 160 + 2 * n], lo = b[k * 160 + 2 * n + 1];
      // Bit 7 is the card mark on byte 0 (absent on some decks, README §3.1); it may
      // appear nowhere else.
      const bool bad_mark = (n == 0 ? false : (hi & 0x80)) || (lo & 0x80);
      if (bad_mark || !cbn_byte_ok(hi) || !cbn_byte_ok(lo))
        throw std::runtime_error(name + ": card " + std::to_string(k + 1) + " column " + std::to_string(n + 1) +
                                 ": not a CBN column (bytes " + octal(hi, 3) + " " + octal(lo, 3) +
                                 ": bad parity or card mark)");
      c.col[n] = static_cast<std::uint16_t>(((hi & 077u) << 6) | (lo & 077u));
    }
    cards.push_back(c);
  }
  return cards;
}

std::vector<std::uint8_t> cards_to_cbn(const std::vector<Card>& cards) {
  std::vector<std::uint8_t> out;
  for (const Card& c : cards)
    for (unsigned n = 0; n < 80; ++n) {
      std::uint8_t hi = cbn_byte((c.col[n] >> 6) & 077);
      if (n == 0) hi |= 0x80;
      out.push_back(hi);
      out.push_back(cbn_byte(c.col[n] & 077));
    }
  return out;
}

std::array<Word, 40> card_words(const Card& c) {
  std::array<Word, 40> w{};
  for (unsigned k = 0; k < 40; ++k) w[k] = (Word{c.col[2 * k]} << 12) | c.col[2 * k + 1];
  return w;
}

std::vector<Card> read_deck(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open card deck");
  std::string text, error;
  if (!read_limited(in, path, kMaxDeckBytes, "card deck", text, error)) throw std::runtime_error(error);
  const std::vector<std::uint8_t> b(text.begin(), text.end());
  if (b.empty()) throw std::runtime_error(path + ": empty card deck");
  // Text deck: printable ASCII lines. A CBN file never holds a newline byte (0x0a has
  // even parity), so a newline plus nothing unprintable means text.
  bool has_newline = false, printable = true;
  for (std::uint8_t c : b) {
    if (c == '\n') has_newline = true;
    else if (c != '\r' && c != '\t' && (c < 0x20 || c > 0x7e)) printable = false;
  }
  if (has_newline && printable) return text_to_cards(std::string(b.begin(), b.end()), path);
  return cbn_to_cards(b, path);
}

// ---- typewriter ----------------------------------------------------------------------

Typewriter::Typewriter() : Device("TTY") {}

IoStatus Typewriter::connect(unsigned unit, Word, Cycle now) {
  // SIMH writes a NUL as leader when the no-leader bit is clear; a typewriter has no
  // leader, so nothing is printed (sds-software README §8).
  if (unit == 001) input_connected_ = true;
  else ready_ = std::max(ready_, now);
  return IoStatus::done();
}

void Typewriter::disconnect(Cycle) { input_connected_ = false; }

void Typewriter::reset() {
  input_connected_ = false;
  ready_ = 0;
}

void Typewriter::print(const std::string& s) {
  printed_ += s;
  if (printer_) printer_(s);
  if (transcript_.is_open()) {
    transcript_ << s;
    wrote(transcript_, transcript_name_);
  }
  for (auto& f : listeners_) f(s);
}

IoStatus Typewriter::output(unsigned ch, Cycle at) {
  if (!write_error_.empty()) return IoStatus::error(write_error_);
  ready_ = at + cycles(char_seconds);
  switch (ch) {
    case kSdsCarriageReturn: print("\r\n"); break;
    case kSdsTab: print("\t"); break;
    case kSdsBackspace: print("\b"); break;
    default: print(std::string(1, sds_to_ascii(ch))); break;
  }
  return IoStatus::done();
}

Device::Input Typewriter::next_input(Cycle) {
  if (keys_.empty()) return {Input::None, 0, 0, false, "TTY: the program waits for the operator to type"};
  return {Input::Char, keys_.front().second, keys_.front().first, false, {}};
}

void Typewriter::take_input(Cycle) {
  const unsigned code = keys_.front().first;
  keys_.pop_front();
  // The typewriter prints what is typed on it (the local copy SIMH echoes).
  if (code == kSdsCarriageReturn) print("\r\n");
  else if (code == kSdsTab) print("\t");
  else if (code == kSdsBackspace) print("\b");
  else print(std::string(1, code == 012 ? ' ' : sds_to_ascii(code)));
}

bool Typewriter::type(const std::string& text, Cycle now, std::string& error) {
  Cycle t = keys_.empty() ? now : std::max(now, keys_.back().second);
  for (char c : text) {
    auto code = ascii_to_sds(c);
    if (!code) {
      error = std::string("no typewriter key for '") + c + "'";
      return false;
    }
    t += cycles(key_seconds);
    keys_.emplace_back(*code, t);
  }
  return true;
}

bool Typewriter::attach_transcript(const std::string& path, std::string& error) {
  transcript_.close();
  transcript_.open(path, std::ios::binary | std::ios::trunc);
  if (!transcript_) {
    error = path + ": cannot create typewriter transcript (" + std::strerror(errno) + ")";
    return false;
  }
  transcript_name_ = path;
  return true;
}
void Typewriter::detach_transcript() {
  if (!transcript_.is_open()) return;
  transcript_.close();
  wrote(transcript_, transcript_name_);
}
void Typewriter::flush() {
  if (transcript_.is_open()) wrote(transcript_.flush(), transcript_name_);
}
void Typewriter::output_failed(const std::string& what) {
  if (write_error_.empty()) write_error_ = "TTY: " + what;
}

// ---- paper-tape reader -----------------------------------------------------------------

bool PaperTapeReader::attach(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open paper tape";
    return false;
  }
  std::string text;
  if (!read_limited(in, path, kMaxDeckBytes, "paper tape", text, error)) return false;
  std::vector<std::uint8_t> b(text.begin(), text.end());
  // A text tape (listings/data/*.ptp): printable ASCII lines, one record each. A frame
  // image never holds a newline byte (0x0a has even parity), so a newline and nothing
  // unprintable means text.
  bool has_newline = false, printable = true;
  for (std::uint8_t c : b) {
    if (c == '\n') has_newline = true;
    else if (c != '\r' && (c < 0x20 || c > 0x7e)) printable = false;
  }
  if (has_newline && printable) {
    auto t = text_to_tape(std::string(b.begin(), b.end()), path, error);
    if (!t) return false;
    b = std::move(*t);
  }
  attach_bytes(std::move(b), path);
  return true;
}

// Punched as the lab's tape tool would (listings/data/README.md): 12 blank frames of
// leader, each character in internal code with odd parity (a space is the tape blank,
// 060), a carriage return (052) ending each line's record, 12 blank frames of trailer.
std::optional<std::vector<std::uint8_t>> text_to_tape(const std::string& text, const std::string& name,
                                                      std::string& error) {
  std::vector<std::uint8_t> t(12, 0);
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\r') continue;
    if (c == '\n') {
      t.push_back(static_cast<std::uint8_t>(odd_parity(kSdsCarriageReturn)));
      ++line;
      continue;
    }
    const std::optional<unsigned> code = c == ' ' ? std::optional<unsigned>(060) : ascii_to_sds(c);
    if (!code) {
      error = name + ":" + std::to_string(line) + ": '" + std::string(1, c) + "' has no SDS tape code";
      return std::nullopt;
    }
    t.push_back(static_cast<std::uint8_t>(odd_parity(*code)));
  }
  if (!text.empty() && text.back() != '\n') t.push_back(static_cast<std::uint8_t>(odd_parity(kSdsCarriageReturn)));
  t.insert(t.end(), 12, 0);
  return t;
}

void PaperTapeReader::attach_bytes(std::vector<std::uint8_t> tape, std::string name) {
  tape_ = std::move(tape);
  name_ = std::move(name);
  pos_ = 0;
}

void PaperTapeReader::detach() {
  tape_.clear();
  name_.clear();
  pos_ = 0;
}

std::string PaperTapeReader::describe() const {
  if (!attached()) return "PTR     not attached";
  return "PTR     attached to " + name_ + ", frame " + std::to_string(pos_) + " of " + std::to_string(tape_.size());
}

IoStatus PaperTapeReader::connect(unsigned, Word, Cycle now) {
  connected_ = true;
  start_of_record_ = true;
  due_ = now + cycles(frame_seconds);
  return IoStatus::done();
}

void PaperTapeReader::disconnect(Cycle) { connected_ = false; }

// The reader streams: leader (blank frames) before a record is skipped, a blank frame
// after data ends the record, the end of the tape stops it with an error (sds920.md
// §7.6; SIMH ptr_svc). Each frame, blank or not, costs one frame time.
Device::Input PaperTapeReader::next_input(Cycle) {
  if (!connected_) return {Input::None, 0, 0, false, "PTR is not connected"};
  if (!attached()) return {Input::Error, due_, 0, false, "PTR: no tape in the reader (not attached)"};
  std::size_t p = pos_;
  Cycle t = due_;
  if (start_of_record_)
    while (p < tape_.size() && (tape_[p] & 0177) == 0) ++p, t += cycles(frame_seconds);
  pending_ = p;
  if (p >= tape_.size()) return {Input::Error, t, 0, false, "PTR: end of tape " + name_ + " at frame " + std::to_string(p)};
  const unsigned f = tape_[p] & 0177;
  if (f == 0) return {Input::EndOfRecord, t, 0, false, {}};
  return {Input::Char, t, f & 077u, f != odd_parity(f & 077), {}};
}

void PaperTapeReader::take_input(Cycle at) {
  pos_ = std::min(pending_ + 1, tape_.size());
  start_of_record_ = false;
  due_ = at + cycles(frame_seconds);
}

// ---- paper-tape punch --------------------------------------------------------------

bool PaperTapePunch::attach(const std::string& path, std::string& error) {
  out_.close();
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) {
    error = path + ": cannot create paper tape (" + std::strerror(errno) + ")";
    return false;
  }
  name_ = path;
  frames_ = 0;
  return true;
}
void PaperTapePunch::detach() {
  if (!out_.is_open()) return;
  out_.close();
  wrote(out_, name_);
}
void PaperTapePunch::flush() {
  if (out_.is_open()) wrote(out_.flush(), name_);
}

IoStatus PaperTapePunch::connect(unsigned, Word inst, Cycle now) {
  if (!attached()) return IoStatus::error("PTP: no tape in the punch (not attached)");
  ready_ = std::max(ready_, now);
  if (!(inst & 02000)) {  // leader: 12 blank frames (SIMH ptp_svc)
    for (int i = 0; i < 12; ++i) out_.put(0);
    if (!wrote(out_, name_)) return IoStatus::error(write_error_);
    frames_ += 12;
    ready_ += 12 * cycles(frame_seconds);
  }
  return IoStatus::done();
}

IoStatus PaperTapePunch::output(unsigned ch, Cycle at) {
  if (!attached()) return IoStatus::error("PTP: no tape in the punch (not attached)");
  out_.put(static_cast<char>(odd_parity(ch)));
  if (!wrote(out_, name_)) return IoStatus::error(write_error_);
  ++frames_;
  ready_ = at + cycles(frame_seconds);
  return IoStatus::done();
}

// ---- card reader -------------------------------------------------------------------

bool CardReader::attach(const std::vector<std::string>& files, std::string& error) {
  std::vector<Card> all;
  try {
    for (const std::string& f : files) {
      std::vector<Card> d = read_deck(f);
      all.insert(all.end(), d.begin(), d.end());
    }
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  attach_cards(std::move(all), files);
  return true;
}

void CardReader::attach_cards(std::vector<Card> cards, std::vector<std::string> names) {
  cards_ = std::move(cards);
  names_ = std::move(names);
  next_ = 0;
  state_ = State::Idle;
  card_ = nullptr;
  empty_noticed_ = false;
}

void CardReader::detach() {
  cards_.clear();
  names_.clear();
  next_ = 0;
  state_ = State::Idle;
  card_ = nullptr;
}

void CardReader::reset() {
  state_ = State::Idle;
  card_ = nullptr;
}

std::string CardReader::describe() const {
  std::string s = "CR      channel=W, CBN format, ";
  const std::size_t n = hopper();
  s += n == 0 ? "hopper empty" : n == 1 ? "1 card in hopper" : std::to_string(n) + " cards in hopper";
  if (!attached()) return s + ", not attached";
  s += "\n        attached to ";
  for (std::size_t i = 0; i < names_.size(); ++i) s += (i ? ", " : "") + names_[i];
  return s + ", read only";
}

void CardReader::not_ready_notice() {
  if (empty_noticed_) return;
  empty_noticed_ = true;
  notice(attached() ? "CR: hopper empty after " + std::to_string(next_) + " cards: reader not ready"
                    : "CR: no deck in the reader (not attached): reader not ready");
}

IoStatus CardReader::connect(unsigned, Word inst, Cycle now) {
  const bool binary = (inst & 01000) != 0;
  if (state_ == State::Idle) {
    binary_ = binary;
    if (hopper() == 0) {
      not_ready_notice();
      return IoStatus::done();  // connected, but no card will come: a WIM stalls
    }
    card_ = &cards_[next_++];
    state_ = State::Feeding;
    col_ = half_ = chars_ = 0;
    due_ = now + cycles(feed_seconds);
    return IoStatus::done();
  }
  // Feeding or reading: only the mode changes; a binary column half read is skipped.
  if (binary != binary_ && binary_ && half_) ++col_, half_ = 0;
  binary_ = binary;
  return IoStatus::done();
}

void CardReader::disconnect(Cycle) {
  // The card is released (SIMH cr_devio IO_DISC): the rest of it is not read.
  state_ = State::Idle;
  card_ = nullptr;
}

IoStatus CardReader::command(Word inst, Cycle now) {
  // 02000: skip the rest of the card — the channel sees the end of record at once.
  if ((inst & 07700) == 02000 && state_ != State::Idle) {
    state_ = State::Reading;
    col_ = 80;
    half_ = 0;
    due_ = now;
  }
  return IoStatus::done();
}

IoStatus CardReader::test(Word inst, unsigned cond, Cycle, bool& skip) {
  switch (cond) {
    case 004:  // CFT, card feed test
    case 010:  // CRT, card reader ready
      skip = ready();
      if (!skip && state_ == State::Idle) not_ready_notice();
      return IoStatus::done();
    case 020:  // FCT, first column test
      skip = state_ == State::Reading && chars_ < (binary_ ? 2u : 1u);
      return IoStatus::done();
    default:
      return IoStatus::error("CR has no SKS test " + octal(inst & kAddrMask, 5));
  }
}

Device::Input CardReader::next_input(Cycle) {
  if (state_ == State::Idle) {
    return {Input::None, 0, 0, false, attached() ? "CR: hopper empty (end of the deck)" : "CR: not attached"};
  }
  if (col_ >= 80) return {Input::EndOfRecord, due_, 0, false, {}};
  const unsigned v = card_->col[col_];
  unsigned ch = 0;
  if (binary_) ch = half_ ? (v & 077) : ((v >> 6) & 077);
  else ch = hollerith_to_sds(v) & 077;  // an illegal punch reads as 077 (SIMH)
  return {Input::Char, due_, ch, false, {}};
}

void CardReader::take_input(Cycle at) {
  if (col_ >= 80) {  // the end of record was taken: the card has left the read station
    state_ = State::Idle;
    card_ = nullptr;
    chars_ = 0;
    col_ = 0;
    return;
  }
  state_ = State::Reading;
  ++chars_;
  if (binary_ && half_ == 0) {
    half_ = 1;
    due_ = at + cycles(column_seconds / 2);
    return;
  }
  half_ = 0;
  ++col_;
  // Trailing edge: half a column after column 80; otherwise the next column.
  due_ = at + cycles(col_ >= 80 ? column_seconds / 2 : (binary_ ? column_seconds / 2 : column_seconds));
}

// ---- card punch --------------------------------------------------------------------

bool CardPunch::attach(const std::string& path, std::string& error) {
  out_.close();
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) {
    error = path + ": cannot create card punch file (" + std::strerror(errno) + ")";
    return false;
  }
  name_ = path;
  cards_ = 0;
  rows_ = 0;
  in_punch_ = false;
  return true;
}

void CardPunch::punch() {
  std::vector<std::uint8_t> b = cards_to_cbn({buf_});
  out_.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  out_.flush();
  wrote(out_, name_);
  ++cards_;
  in_punch_ = false;
  rows_ = 0;
}

void CardPunch::finish() {
  if (out_.is_open() && in_punch_) punch();  // SIMH cp_detach punches a card in the punch
  flush();
}

void CardPunch::detach() {
  if (!out_.is_open()) return;
  finish();
  out_.close();
  wrote(out_, name_);
}
void CardPunch::flush() {
  if (out_.is_open()) wrote(out_.flush(), name_);
}

std::string CardPunch::describe() const {
  std::string s = "CP      channel=W, CBN format, ";
  s += cards_ == 0 ? "stacker empty" : cards_ == 1 ? "1 card in stacker" : std::to_string(cards_) + " cards in stacker";
  if (attached()) s += "\n        attached to " + name_;
  else s += ", not attached";
  return s;
}

// A card is punched in 12 passes, one connect per row; the program sends the card image
// each time and the 12th disconnect punches it (SIMH sds_cp.c).
IoStatus CardPunch::connect(unsigned, Word inst, Cycle now) {
  if (!attached()) return IoStatus::error("CP: no blank cards (punch not attached)");
  if (!write_error_.empty()) return IoStatus::error(write_error_);
  binary_ = (inst & 01000) != 0;
  if (!in_punch_) buf_ = Card{};
  in_punch_ = true;
  pos_ = chars_ = 0;
  ready_ = now + cycles(row_seconds);
  return IoStatus::done();
}

void CardPunch::disconnect(Cycle) {
  if (!write_error_.empty()) return;
  if (!in_punch_) return;
  if (++rows_ >= 12) punch();
}

IoStatus CardPunch::test(Word inst, unsigned cond, Cycle, bool& skip) {
  switch (cond) {
    case 010: skip = true; return IoStatus::done();                          // PBT: buffer empty
    case 020: skip = attached() && !in_punch_; return IoStatus::done();      // CPT: ready
    default: return IoStatus::error("CP has no SKS test " + octal(inst & kAddrMask, 5));
  }
}

IoStatus CardPunch::output(unsigned ch, Cycle at) {
  ready_ = at + cycles(char_seconds);
  if (pos_ >= 80) return IoStatus::done();
  if (binary_) {
    if (chars_ & 1) buf_.col[pos_++] |= static_cast<std::uint16_t>(ch & 077);
    else buf_.col[pos_] = static_cast<std::uint16_t>((ch & 077) << 6);
    ++chars_;
  } else {
    buf_.col[pos_++] = static_cast<std::uint16_t>(sds_to_hollerith(ch));
  }
  return IoStatus::done();
}

// ---- line printer ------------------------------------------------------------------

bool LinePrinter::attach(const std::string& path, std::string& error) {
  detach();
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) {
    error = path + ": cannot create printer file (" + std::strerror(errno) + ")";
    return false;
  }
  sink_ = &out_;
  name_ = path;
  lines_ = 0;
  error_ = false;
  return true;
}
void LinePrinter::attach_stream(std::ostream& out, const std::string& name) {
  detach();
  sink_ = &out;
  name_ = name;
  lines_ = 0;
  error_ = false;
}
void LinePrinter::detach() {
  if (!sink_) return;
  flush();
  if (sink_ == &out_) {
    out_.close();
    wrote(out_, name_);
  }
  sink_ = nullptr;
}
void LinePrinter::flush() {
  if (sink_) wrote(sink_->flush(), name_);
}

IoStatus LinePrinter::connect(unsigned, Word, Cycle now) {
  if (!attached()) {
    error_ = true;
    return IoStatus::error("LPT: printer not attached (no paper)");
  }
  if (!write_error_.empty()) return IoStatus::error(write_error_);
  line_.clear();
  error_ = false;
  ready_ = std::max(ready_, now);
  return IoStatus::done();
}

// The line is printed when the print operation ends (disconnect); its newline comes
// only with the next spacing command (sds-software README §8). A line that fills all
// 132 positions loses its trailing blanks, as in SIMH; shorter lines keep them.
void LinePrinter::disconnect(Cycle now) {
  if (line_.empty() || !attached()) return;
  if (line_.size() >= kWidth)
    while (!line_.empty() && line_.back() == ' ') line_.pop_back();
  *sink_ << line_;
  wrote(*sink_, name_);
  line_.clear();
  ++lines_;
  ready_ = now + cycles(line_seconds);
}

IoStatus LinePrinter::output(unsigned ch, Cycle at) {
  if (line_.size() < kWidth) line_ += sds_to_ascii(ch);
  ready_ = at + cycles(char_seconds);
  return IoStatus::done();
}

// EOM mode 1 with 0400: space. 0200 set: (bits 9-11) lines, 0 = overprint (CR);
// 0200 clear: skip to carriage-control channel n; channel 1 = top of form (FF LF). The
// carriage-control tape has every channel in every line, so other channels skip one
// line.
IoStatus LinePrinter::command(Word inst, Cycle now) {
  if (!(inst & 0400)) return IoStatus::done();
  if (!attached()) {
    error_ = true;
    return IoStatus::error("LPT: printer not attached (no paper)");
  }
  if (!write_error_.empty()) return IoStatus::error(write_error_);
  const unsigned n = (inst >> 9) & 7;
  std::ostream& out = *sink_;
  if (inst & 0200) {
    if (n == 0) out << '\r';
    else out << std::string(n, '\n');
  } else if (n == 1) {
    out << "\f\n";
  } else {
    out << '\n';
  }
  if (!wrote(out, name_)) return IoStatus::error(write_error_);
  ready_ = std::max(ready_, now) + cycles(line_seconds);
  return IoStatus::done();
}

IoStatus LinePrinter::test(Word inst, unsigned cond, Cycle, bool& skip) {
  switch (cond) {
    case 020: skip = false; return IoStatus::done();        // channel 7 punched everywhere
    case 010: skip = attached(); return IoStatus::done();   // on line
    case 004: skip = !error_; return IoStatus::done();      // no error
    default: return IoStatus::error("LPT has no SKS test " + octal(inst & kAddrMask, 5));
  }
}

}  // namespace sds::io
