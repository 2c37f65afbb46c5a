// pictures.cpp — see pictures.h.
#include "render/pictures.h"

#include <cairo.h>

#include <cmath>

#include "render/canvas.h"

namespace sds::render {

bool write_plot(const std::vector<std::vector<io::PlotPoint>>& strokes, const std::string& path,
                std::string& error) {
  Canvas c = Canvas::inches(path, 10, 10);
  cairo_t* cr = c.cr();
  const double scale = c.scale();
  cairo_set_source_rgb(cr, 1, 1, 1);  // paper
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0.05, 0.05, 0.25);  // blue-black ink
  cairo_set_line_width(cr, 0.02 * scale);      // a 0.5 mm pen
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const double side = 10 * scale;
  for (const auto& st : strokes) {
    if (st.empty()) continue;
    cairo_move_to(cr, st[0].x * side, side - st[0].y * side);  // zero at the lower left
    if (st.size() == 1) cairo_line_to(cr, st[0].x * side, side - st[0].y * side);  // a dot
    for (std::size_t i = 1; i < st.size(); ++i) cairo_line_to(cr, st[i].x * side, side - st[i].y * side);
    cairo_stroke(cr);
  }
  return c.finish(error);
}

bool write_scope(const std::vector<io::DaSample>& samples, const std::string& path, std::string& error) {
  Canvas c = Canvas::inches(path, 8, 6);  // a 10 x 8 division storage tube, 0.8 in a division
  cairo_t* cr = c.cr();
  const double scale = c.scale();
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_paint(cr);
  const double W = c.width(), H = c.height();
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
  for (const io::DaSample& d : samples) {
    const double bright = d.channel >= 4 ? 1.0 : 0.45;  // 4-6: the scope's own traces
    cairo_set_source_rgb(cr, 0.2 * bright, bright, 0.3 * bright);
    const double x = (d.seconds - t0) / (t1 - t0) * W;
    const double y = H / 2 - d.volts / 10.0 * (H / 2);
    cairo_arc(cr, x, y, r, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  return c.finish(error);
}

bool write_scope_xy(const std::vector<std::vector<io::PlotPoint>>& traces, double origin_y,
                    const std::string& path, std::string& error) {
  Canvas c = Canvas::inches(path, 10, 10);
  cairo_t* cr = c.cr();
  const double scale = c.scale();
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_paint(cr);
  const double side = 10 * scale;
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
    for (const io::PlotPoint& p : t) {
      cairo_arc(cr, p.x * scale, side - p.y * scale, 0.016 * scale, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  return c.finish(error);
}

namespace {

class CairoPictures final : public io::PictureWriter {
 public:
  bool plot(const std::vector<std::vector<io::PlotPoint>>& strokes, const std::string& path,
            std::string& error) const override {
    return write_plot(strokes, path, error);
  }
  bool scope(const std::vector<io::DaSample>& samples, const std::string& path, std::string& error) const override {
    return write_scope(samples, path, error);
  }
  bool scope_xy(const std::vector<std::vector<io::PlotPoint>>& traces, double origin_y, const std::string& path,
                std::string& error) const override {
    return write_scope_xy(traces, origin_y, path, error);
  }
};

}  // namespace

void install_pictures() {
  static const CairoPictures pictures;
  io::set_picture_writer(&pictures);
}

}  // namespace sds::render
