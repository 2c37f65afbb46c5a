// annotate.cpp — see annotate.h.
#include "render/annotate.h"

#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "render/canvas.h"

namespace sds::render {
namespace {

constexpr int kLeft = 150, kTop = 130, kRight = 70, kBottom = 120, kNoteLine = 20;

// The lines of `text` no wider than `width` at the current font.
std::vector<std::string> wrap(cairo_t* cr, const std::string& text, double width) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  for (std::string w; in >> w;) {
    const std::string t = line.empty() ? w : line + " " + w;
    cairo_text_extents_t te;
    cairo_text_extents(cr, t.c_str(), &te);
    if (te.x_advance > width && !line.empty()) {
      lines.push_back(line);
      line = w;
    } else {
      line = t;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", std::fabs(v) < 1e-9 ? 0.0 : v);
  return b;
}

std::string axis_title(const Axis& a) {
  std::string t = a.name;
  if (!a.unit.empty()) t += " (" + a.unit + ")";
  if (a.per_inch != 0) t += ", " + number(a.per_inch) + " " + a.unit + " per inch";
  return t;
}

// Ticks every inch outside the picture's edges, labelled with the variable's value.
void draw_axes(cairo_t* cr, const Annotation& a, double w, double h) {
  const double per_in = w / a.inches;
  const int nx = static_cast<int>(std::lround(a.inches)), ny = static_cast<int>(std::lround(h / per_in));
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, kLeft - 1.5, kTop - 1.5, w + 3, h + 3);  // a frame just outside the picture
  cairo_stroke(cr);
  cairo_set_font_size(cr, 14);
  cairo_text_extents_t te;
  for (int i = 0; i <= nx && a.x.per_inch != 0; ++i) {
    const double px = kLeft + i * per_in;
    cairo_move_to(cr, px, kTop + h + 2), cairo_line_to(cr, px, kTop + h + (i % 5 ? 8 : 14));
    cairo_stroke(cr);
    const std::string s = number((i - a.x.zero_in) * a.x.per_inch);
    cairo_text_extents(cr, s.c_str(), &te);
    cairo_move_to(cr, px - te.width / 2, kTop + h + 32), cairo_show_text(cr, s.c_str());
  }
  for (int i = 0; i <= ny && a.y.per_inch != 0; ++i) {
    const double py = kTop + h - i * per_in;
    cairo_move_to(cr, kLeft - 2, py), cairo_line_to(cr, kLeft - (i % 5 ? 8 : 14), py);
    cairo_stroke(cr);
    const std::string s = number((i - a.y.zero_in) * a.y.per_inch);
    cairo_text_extents(cr, s.c_str(), &te);
    cairo_move_to(cr, kLeft - 20 - te.x_advance, py + te.height / 2), cairo_show_text(cr, s.c_str());
  }
  cairo_set_font_size(cr, 16);
  const std::string xt = axis_title(a.x), yt = axis_title(a.y);
  cairo_text_extents(cr, xt.c_str(), &te);
  cairo_move_to(cr, kLeft + (w - te.width) / 2, kTop + h + 60), cairo_show_text(cr, xt.c_str());
  cairo_text_extents(cr, yt.c_str(), &te);
  cairo_save(cr);
  cairo_move_to(cr, 40, kTop + (h + te.width) / 2);
  cairo_rotate(cr, -M_PI / 2);
  cairo_show_text(cr, yt.c_str());
  cairo_restore(cr);
}

}  // namespace

bool annotate_picture(const std::string& emulated, const Annotation& a, const std::string& annotated,
                      std::string& error, Origin* at) {
  cairo_surface_t* img = cairo_image_surface_create_from_png(emulated.c_str());
  if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
    error = emulated + ": cannot read picture (" + cairo_status_to_string(cairo_surface_status(img)) + ")";
    cairo_surface_destroy(img);
    return false;
  }
  const double w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
  const double width = kLeft + w + kRight;
  // The notes' height depends on their wrapping: measured on a scratch surface first.
  cairo_surface_t* scratch = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
  cairo_t* m = cairo_create(scratch);
  cairo_select_font_face(m, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(m, 14);
  std::vector<std::string> notes;
  for (const std::string& n : a.notes)
    for (std::string& l : wrap(m, n, width - 80)) notes.push_back(std::move(l));
  cairo_select_font_face(m, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(m, 20);
  const std::vector<std::string> caption = wrap(m, a.title + ". " + a.caption, width - 80);
  cairo_destroy(m);
  cairo_surface_destroy(scratch);
  const int top = kTop + 26 * static_cast<int>(caption.size() > 2 ? caption.size() - 2 : 0);
  if (at) *at = {kLeft, top};
  Canvas c(annotated, width, top + h + kBottom + kNoteLine * static_cast<double>(notes.size()));
  cairo_t* cr = c.cr();
  cairo_set_source_rgb(cr, 0.97, 0.96, 0.92);  // the margin: a mount around the photograph
  cairo_paint(cr);
  // The caption first, above the picture.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 20);
  for (std::size_t i = 0; i < caption.size(); ++i)
    cairo_move_to(cr, 40, 40 + 26.0 * static_cast<double>(i)), cairo_show_text(cr, caption[i].c_str());
  cairo_translate(cr, 0, top - kTop);
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  draw_axes(cr, a, w, h);
  cairo_set_font_size(cr, 14);
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  for (std::size_t i = 0; i < notes.size(); ++i)
    cairo_move_to(cr, 40, kTop + h + 95 + kNoteLine * static_cast<double>(i)), cairo_show_text(cr, notes[i].c_str());
  // The emulated pixels, copied as they are: no scaling, an integer offset, no blending.
  cairo_identity_matrix(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
  cairo_set_source_surface(cr, img, kLeft, top);
  cairo_rectangle(cr, kLeft, top, w, h);
  cairo_fill(cr);
  cairo_surface_destroy(img);
  return c.finish(error);
}

}  // namespace sds::render
