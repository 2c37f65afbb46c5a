// dac.cpp — D-A converter, plotter, oscilloscope and their Cairo pictures. See dac.h
// and docs/DA-CONVERTER.md.
#include "emulator/io/dac.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>

namespace sds::io {

// ---- plotter -------------------------------------------------------------------------

void Plotter::clear() {
  strokes_.clear();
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
  if (st.empty() || st.back().x != pos_.x || st.back().y != pos_.y) st.push_back(pos_);
}

void Plotter::advance(double t) {
  if (pen_pending_ && pen_at_ <= t) {
    step_to(pen_at_);
    pen_pending_ = false;
    mark();  // where the pen lifts
    if (pen_next_ && !down_) strokes_.push_back({pos_});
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
  const double fr = fraction(value), t = seconds(now);
  volts_[static_cast<std::size_t>(channel_)] = 10.0 * fr;
  settled_[static_cast<std::size_t>(channel_)] = now + cycles(settle_seconds);
  samples_.push_back({t, channel_, 10.0 * fr, value & kWordMask});
  if (csv_.is_open())
    csv_ << t << ',' << channel_ << ',' << 10.0 * fr << ',' << octal(value & kWordMask) << '\n';
  if (channel_ == 1) x_latch_ = fr;
  if (channel_ == 2) plotter_.move_to(t, x_latch_, fr);
  last_now_ = now;
  return IoStatus::done();
}

bool DaConverter::attach_csv(const std::string& path, std::string& error) {
  csv_.close();
  csv_.open(path, std::ios::trunc);
  if (!csv_) {
    error = path + ": cannot create D-A sample file";
    return false;
  }
  csv_.precision(9);
  csv_ << "seconds,channel,volts,word\n";
  return true;
}

static bool known_picture(const std::string& p) {
  auto ends = [&](const char* e) {
    const std::string s(e);
    return p.size() >= s.size() && p.compare(p.size() - s.size(), s.size(), s) == 0;
  };
  return ends(".png") || ends(".svg") || ends(".pdf");
}

bool DaConverter::attach_plot(const std::string& path, std::string& error) {
  if (!known_picture(path)) {
    error = path + ": plot file must end in .png, .svg or .pdf";
    return false;
  }
  plot_path_ = path;
  return render(&error);
}
bool DaConverter::attach_scope(const std::string& path, std::string& error) {
  if (!known_picture(path)) {
    error = path + ": oscilloscope file must end in .png, .svg or .pdf";
    return false;
  }
  scope_path_ = path;
  return render(&error);
}
void DaConverter::detach_csv() { csv_.close(); }
void DaConverter::detach_plot() {
  render();
  plot_path_.clear();
}
void DaConverter::detach_scope() {
  render();
  scope_path_.clear();
}

bool DaConverter::render(std::string* error) {
  std::string e;
  bool ok = true;
  if (!plot_path_.empty()) {
    Plotter copy = plotter_;
    copy.complete();  // the pen finishes its travel on paper
    ok = render_plot(copy.strokes(), plot_path_, e) && ok;
  }
  if (!scope_path_.empty()) {
    if (scope_mode == ScopeMode::XY) {
      const std::size_t n = samples_.size();
      ok = render_scope_xy({scope_xy_dots(samples_, scope_from_, n, 4, scope_origin_y),
                            scope_xy_dots(samples_, scope_from_, n, 5, scope_origin_y)},
                           scope_origin_y, scope_path_, e) &&
           ok;
    } else {
      const std::vector<DaSample> shown(samples_.begin() + static_cast<std::ptrdiff_t>(scope_from_), samples_.end());
      ok = render_scope(shown, scope_path_, e) && ok;
    }
  }
  if (!ok && error) *error = e;
  return ok;
}

void DaConverter::flush() {
  if (csv_.is_open()) csv_.flush();
  if (!plot_path_.empty() || !scope_path_.empty()) {
    std::string e;
    if (!render(&e)) notice("DAC: " + e);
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

// ---- pictures ----------------------------------------------------------------------

namespace {

enum class Kind { Png, Svg, Pdf };
Kind kind_of(const std::string& p) {
  if (p.size() >= 4 && p.compare(p.size() - 4, 4, ".svg") == 0) return Kind::Svg;
  if (p.size() >= 4 && p.compare(p.size() - 4, 4, ".pdf") == 0) return Kind::Pdf;
  return Kind::Png;
}

// Opens a surface of w x h units: pixels for PNG (100 per inch), points otherwise.
cairo_surface_t* open_surface(const std::string& path, Kind k, double w_in, double h_in, double& scale) {
  if (k == Kind::Png) {
    scale = 100.0;
    return cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(w_in * 100), static_cast<int>(h_in * 100));
  }
  scale = 72.0;
  if (k == Kind::Svg) return cairo_svg_surface_create(path.c_str(), w_in * 72, h_in * 72);
  return cairo_pdf_surface_create(path.c_str(), w_in * 72, h_in * 72);
}

bool close_surface(cairo_surface_t* s, cairo_t* cr, const std::string& path, Kind k, std::string& error) {
  cairo_destroy(cr);
  cairo_surface_flush(s);
  bool ok = cairo_surface_status(s) == CAIRO_STATUS_SUCCESS;
  if (ok && k == Kind::Png) ok = cairo_surface_write_to_png(s, path.c_str()) == CAIRO_STATUS_SUCCESS;
  cairo_surface_finish(s);
  ok = ok && cairo_surface_status(s) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(s);
  if (!ok) error = path + ": cannot write picture";
  return ok;
}

}  // namespace

bool render_plot(const std::vector<std::vector<PlotPoint>>& strokes, const std::string& path, std::string& error) {
  const Kind k = kind_of(path);
  double scale = 0;
  const double in = 10.0;
  cairo_surface_t* s = open_surface(path, k, in, in, scale);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);  // paper
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.25);  // blue-black ink
  cairo_set_line_width(cr, 0.02 * scale);      // a 0.5 mm pen
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const double side = in * scale;
  for (const auto& st : strokes) {
    if (st.empty()) continue;
    cairo_move_to(cr, st[0].x * side, side - st[0].y * side);  // zero at the lower left
    if (st.size() == 1) cairo_line_to(cr, st[0].x * side, side - st[0].y * side);  // a dot
    for (std::size_t i = 1; i < st.size(); ++i) cairo_line_to(cr, st[i].x * side, side - st[i].y * side);
    cairo_stroke(cr);
  }
  return close_surface(s, cr, path, k, error);
}

bool render_scope(const std::vector<DaSample>& samples, const std::string& path, std::string& error) {
  const Kind k = kind_of(path);
  double scale = 0;
  const double w_in = 8.0, h_in = 6.0;  // a 10 x 8 division storage tube, 0.8 in a division
  cairo_surface_t* s = open_surface(path, k, w_in, h_in, scale);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_paint(cr);
  const double W = w_in * scale, H = h_in * scale;
  cairo_set_source_rgb(cr, 0.12, 0.25, 0.12);  // graticule
  cairo_set_line_width(cr, 0.01 * scale);
  for (int i = 0; i <= 10; ++i) cairo_move_to(cr, W * i / 10, 0), cairo_line_to(cr, W * i / 10, H);
  for (int i = 0; i <= 8; ++i) cairo_move_to(cr, 0, H * i / 8), cairo_line_to(cr, W, H * i / 8);
  cairo_stroke(cr);
  double t0 = 0, t1 = 1;
  if (!samples.empty()) {
    t0 = samples.front().seconds;
    t1 = samples.back().seconds;
    if (t1 <= t0) t1 = t0 + 1;
  }
  const double r = 0.015 * scale;
  for (const DaSample& d : samples) {
    const double bright = d.channel >= 4 ? 1.0 : 0.45;  // 4-6: the scope's own traces
    cairo_set_source_rgb(cr, 0.2 * bright, bright, 0.3 * bright);
    const double x = (d.seconds - t0) / (t1 - t0) * W;
    const double y = H / 2 - d.volts / 10.0 * (H / 2);
    cairo_arc(cr, x, y, r, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  return close_surface(s, cr, path, k, error);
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

bool render_scope_xy(const std::vector<std::vector<PlotPoint>>& traces, double origin_y, const std::string& path,
                     std::string& error) {
  const Kind k = kind_of(path);
  double scale = 0;
  const double in = 10.0;
  cairo_surface_t* s = open_surface(path, k, in, in, scale);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_paint(cr);
  const double side = in * scale;
  cairo_set_source_rgb(cr, 0.12, 0.25, 0.12);  // graticule, an inch a division
  cairo_set_line_width(cr, 0.01 * scale);
  for (int i = 0; i <= 10; ++i) {
    cairo_move_to(cr, i * scale, 0), cairo_line_to(cr, i * scale, side);
    cairo_move_to(cr, 0, i * scale), cairo_line_to(cr, side, i * scale);
  }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.2, 0.45, 0.2);  // the zero line of the position control
  cairo_set_line_width(cr, 0.02 * scale);
  cairo_move_to(cr, 0, side - origin_y * scale), cairo_line_to(cr, side, side - origin_y * scale);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.3, 1.0, 0.4);  // P31 green
  for (const auto& t : traces)
    for (const PlotPoint& p : t) {
      cairo_arc(cr, p.x * scale, side - p.y * scale, 0.016 * scale, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  return close_surface(s, cr, path, k, error);
}

}  // namespace sds::io
