// dac.cpp — D-A converter, plotter, oscilloscope and their Cairo pictures. See dac.h
// and docs/DA-CONVERTER.md.
#include "emulator/io/dac.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace sds::io {
namespace {

// A double as the shortest text that reads back as the same double (the sample file's
// seconds and volts, for anyone comparing runs).
std::string shortest(double v) {
  char b[32];
#if defined(__cpp_lib_to_chars)
  return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
#else
  // A library without floating-point std::to_chars (Emscripten's libc++, the web page):
  // the fewest of 15 to 17 significant digits that read back as v.
  for (int digits = 15;; ++digits) {
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    if (digits == 17 || std::strtod(b, nullptr) == v) return b;
  }
#endif
}

}  // namespace

// ---- plotter -------------------------------------------------------------------------

void Plotter::clear() {
  strokes_.clear();
  points_ = 0;
  pos_ = target_ = {0, 0};
  t_ = 0;
  down_ = pen_pending_ = false;
}

// Moves the pen straight towards the target at the slew speed until time t.
void Plotter::step_to(double t) {
  if (t <= t_) return;
  const double speed = inches_per_second / paper_inches;  // full scale per second
  const double dx = target_.x - pos_.x, dy = target_.y - pos_.y;
  const double dist = std::max(std::fabs(dx), std::fabs(dy));
  if (dist > 0) {
    const double need = dist / speed;
    const double f = std::min(1.0, (t - t_) / need);
    pos_ = f >= 1.0 ? target_ : PlotPoint{pos_.x + dx * f, pos_.y + dy * f};
    // The pen moves in a straight line between target changes, so a stroke needs a
    // point only where the pen arrives or turns (a polling program asks often).
    if (f >= 1.0) mark();
  }
  t_ = t;
}

void Plotter::mark() {
  if (!down_ || strokes_.empty()) return;
  auto& st = strokes_.back();
  if (st.empty() || st.back().x != pos_.x || st.back().y != pos_.y) st.push_back(pos_), ++points_;
}

void Plotter::advance(double t) {
  if (pen_pending_ && pen_at_ <= t) {
    step_to(pen_at_);
    pen_pending_ = false;
    mark();  // where the pen lifts
    if (pen_next_ && !down_) strokes_.push_back({pos_}), ++points_;
    down_ = pen_next_;
  }
  step_to(t);
}

void Plotter::move_to(double t, double x, double y) {
  advance(t);
  mark();  // where the pen turns towards the new target
  target_ = {std::clamp(x, 0.0, 1.0), std::clamp(y, 0.0, 1.0)};  // the pen stops at the paper edge
}

void Plotter::pen(double t, bool down) {
  advance(t);
  if (pen_pending_) advance(pen_at_);
  pen_pending_ = true;
  pen_next_ = down;
  pen_at_ = t + pen_seconds;
}

double Plotter::ready_time() const {
  const double speed = inches_per_second / paper_inches;
  const double dist = std::max(std::fabs(target_.x - pos_.x), std::fabs(target_.y - pos_.y));
  double r = t_ + dist / speed;
  if (pen_pending_) r = std::max(r, pen_at_);
  return r;
}

bool Plotter::ready(double t) {
  advance(t);
  return !pen_pending_ && pos_.x == target_.x && pos_.y == target_.y;
}

void Plotter::complete() {
  advance(ready_time() + 1e-9);
  mark();
}

// ---- D-A converter -----------------------------------------------------------------

double DaConverter::fraction(Word w) {
  int v = static_cast<int>((w >> 12) & 07777);
  if (v & 04000) v -= 010000;
  return v / 2048.0;
}

IoStatus DaConverter::connect(unsigned unit, Word inst, Cycle) {
  (void)unit;
  return IoStatus::error("EOM " + octal(inst & kAddrMask, 5) +
                         ": the D-A converter is not a buffer device (use EOM 01007n and POT)");
}

IoStatus DaConverter::command(Word inst, Cycle now) {
  const unsigned unit = inst & 077;
  const Word f = inst & kAddrMask;
  if (unit >= 071 && unit <= 076) {
    channel_ = static_cast<int>(unit - 070);
    io_->set_alert(this);
    return IoStatus::done();
  }
  // unit 077: the plotter's pen
  if ((f & 06000) == 04000) {
    plotter_.pen(seconds(now), true);
    return IoStatus::done();
  }
  if ((f & 06000) == 02000) {
    plotter_.pen(seconds(now), false);
    return IoStatus::done();
  }
  return IoStatus::error("EOM " + octal(f, 5) + ": no such plotter function (014077 pen down, 012077 pen up)");
}

IoStatus DaConverter::test(Word inst, unsigned, Cycle now, bool& skip) {
  const unsigned unit = inst & 077;
  const Word f = inst & kAddrMask;
  if (!(f & 04000)) return IoStatus::error("SKS " + octal(f, 5) + ": no such D-A test (0140nn = ready)");
  if (unit == 077) skip = plotter_.ready(seconds(now));
  else skip = now >= settled_[unit - 070];
  return IoStatus::done();
}

IoStatus DaConverter::pot(Word value, Cycle now) {
  if (channel_ < 1 || channel_ > 6) return IoStatus::error("POT: no D-A channel alerted");
  if (now < settled_[static_cast<std::size_t>(channel_)]) return IoStatus::wait(settled_[static_cast<std::size_t>(channel_)]);
  if (samples_.size() >= kMaxDaSamples)
    return IoStatus::error("DAC: " + std::to_string(kMaxDaSamples) +
                           " D-A samples kept in this run, the limit (kMaxDaSamples, docs/LIMITS.md)");
  if (plotter_.points() >= kMaxPlotPoints)
    return IoStatus::error("DAC: " + std::to_string(kMaxPlotPoints) +
                           " points of ink on the plotter's paper, the limit (kMaxPlotPoints, docs/LIMITS.md)");
  const double fr = fraction(value), t = seconds(now);
  volts_[static_cast<std::size_t>(channel_)] = 10.0 * fr;
  settled_[static_cast<std::size_t>(channel_)] = now + cycles(settle_seconds);
  samples_.push_back({t, channel_, 10.0 * fr, value & kWordMask});
  if (csv_.is_open()) {
    csv_ << shortest(t) << ',' << channel_ << ',' << shortest(10.0 * fr) << ',' << octal(value & kWordMask) << '\n';
    if (!wrote(csv_, csv_path_)) return IoStatus::error(write_error_);
  }
  if (channel_ == 1) x_latch_ = fr;
  if (channel_ == 2) plotter_.move_to(t, x_latch_, fr);
  last_now_ = now;
  return IoStatus::done();
}

bool DaConverter::attach_csv(const std::string& path, std::string& error) {
  detach_csv();
  csv_.open(path, std::ios::trunc);
  if (!csv_) {
    error = path + ": cannot create D-A sample file (" + std::strerror(errno) + ")";
    return false;
  }
  csv_path_ = path;
  csv_ << "seconds,channel,volts,word\n";
  return true;
}

namespace {

const PictureWriter* g_picture_writer = nullptr;

bool known_picture(const std::string& p) {
  auto ends = [&](const char* e) {
    const std::string s(e);
    return p.size() >= s.size() && p.compare(p.size() - s.size(), s.size(), s) == 0;
  };
  return ends(".png") || ends(".svg") || ends(".pdf");
}

bool pictures_available(const std::string& path, std::string& error) {
  if (g_picture_writer) return true;
  error = path + ": pictures are not available in this build (no picture writer installed)";
  return false;
}

}  // namespace

const PictureWriter* picture_writer() { return g_picture_writer; }
void set_picture_writer(const PictureWriter* writer) { g_picture_writer = writer; }

bool DaConverter::attach_plot(const std::string& path, std::string& error) {
  if (!known_picture(path)) {
    error = path + ": plot file must end in .png, .svg or .pdf";
    return false;
  }
  if (!pictures_available(path, error)) return false;
  plot_path_ = path;
  return render(&error);
}
bool DaConverter::attach_scope(const std::string& path, std::string& error) {
  if (!known_picture(path)) {
    error = path + ": oscilloscope file must end in .png, .svg or .pdf";
    return false;
  }
  if (!pictures_available(path, error)) return false;
  scope_path_ = path;
  return render(&error);
}
void DaConverter::detach_csv() {
  if (!csv_.is_open()) return;
  csv_.close();
  wrote(csv_, csv_path_);
}
void DaConverter::detach_plot() {
  if (plot_path_.empty()) return;
  rendered(render_one(true));
  plot_path_.clear();
}
void DaConverter::detach_scope() {
  if (scope_path_.empty()) return;
  rendered(render_one(false));
  scope_path_.clear();
}

void DaConverter::rendered(const std::string& e) {
  if (!e.empty() && write_error_.empty()) write_error_ = "DAC: " + e;
}

// One picture (the plotter's or the oscilloscope's) into its file; "" or the error.
std::string DaConverter::render_one(bool plot) const {
  const std::string& path = plot ? plot_path_ : scope_path_;
  std::string e;
  const PictureWriter* w = g_picture_writer;
  if (!w) {
    pictures_available(path, e);
    return e;
  }
  bool ok = true;
  if (plot) {
    Plotter copy = plotter_;
    copy.complete();  // the pen finishes its travel on paper
    ok = w->plot(copy.strokes(), path, e);
  } else if (scope_mode == ScopeMode::XY) {
    const std::size_t n = samples_.size();
    ok = w->scope_xy({scope_xy_dots(samples_, scope_from_, n, 4, scope_origin_y),
                      scope_xy_dots(samples_, scope_from_, n, 5, scope_origin_y)},
                     scope_origin_y, path, e);
  } else {
    const std::vector<DaSample> shown(samples_.begin() + static_cast<std::ptrdiff_t>(scope_from_), samples_.end());
    ok = w->scope(shown, path, e);
  }
  return ok ? std::string() : (e.empty() ? path + ": cannot write picture" : e);
}

bool DaConverter::render(std::string* error) {
  std::string e;
  if (!plot_path_.empty()) e = render_one(true);
  if (!scope_path_.empty() && e.empty()) e = render_one(false);
  if (!e.empty() && error) *error = e;
  return e.empty();
}

void DaConverter::flush() {
  if (csv_.is_open()) wrote(csv_.flush(), csv_path_);
  if (!plot_path_.empty() || !scope_path_.empty()) {
    std::string e;
    if (!render(&e)) rendered(e);
  }
}
void DaConverter::finish() { flush(); }

std::string DaConverter::describe() const {
  std::string s = "DAC     channels 1-6 (units 071-076), plotter unit 077, " + std::to_string(samples_.size()) + " samples";
  for (int c = 1; c <= 6; ++c) s += (c == 1 ? "\n        volts:" : "") + std::string(" ") + std::to_string(volts_[static_cast<std::size_t>(c)]);
  s += std::string("\n        pen ") + (plotter_.pen_down() ? "down" : "up") + " at (" + std::to_string(plotter_.position().x) +
       ", " + std::to_string(plotter_.position().y) + ")";
  return s;
}

std::vector<PlotPoint> scope_xy_dots(const std::vector<DaSample>& samples, std::size_t from, std::size_t to,
                                     int vertical_channel, double origin_y) {
  std::vector<PlotPoint> dots;
  double v[7] = {0, 0, 0, 0, 0, 0, 0};
  for (std::size_t i = from; i < samples.size() && i < to; ++i) {
    const DaSample& d = samples[i];
    if (d.channel < 1 || d.channel > 6) continue;
    v[d.channel] = d.volts;
    if (d.channel != 6) continue;  // the beam is unblanked as the horizontal is set
    const PlotPoint p{v[6], origin_y + v[vertical_channel]};
    if (p.x >= 0 && p.x <= 10 && p.y >= 0 && p.y <= 10) dots.push_back(p);
  }
  return dots;
}

}  // namespace sds::io
