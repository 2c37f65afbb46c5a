// canvas.cpp — see canvas.h.
#include "render/canvas.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <utility>

namespace sds::render {
namespace {

bool ends_with(const std::string& s, const char* e) {
  const std::string x(e);
  return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

}  // namespace

Format format_of(const std::string& path) {
  if (ends_with(path, ".svg")) return Format::Svg;
  if (ends_with(path, ".pdf")) return Format::Pdf;
  return Format::Png;
}

bool is_picture_file(const std::string& path) {
  return ends_with(path, ".png") || ends_with(path, ".svg") || ends_with(path, ".pdf");
}

Canvas::Canvas(std::string path, double width, double height)
    : path_(std::move(path)), format_(format_of(path_)), width_(width), height_(height) {
  switch (format_) {
    case Format::Png:
      surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(width), static_cast<int>(height));
      break;
    case Format::Svg: surface_ = cairo_svg_surface_create(path_.c_str(), width, height); break;
    case Format::Pdf: surface_ = cairo_pdf_surface_create(path_.c_str(), width, height); break;
  }
  cr_ = cairo_create(surface_);
}

Canvas Canvas::inches(std::string path, double width_in, double height_in) {
  const double per_inch = format_of(path) == Format::Png ? 100.0 : 72.0;
  Canvas c(std::move(path), width_in * per_inch, height_in * per_inch);
  c.scale_ = per_inch;
  return c;
}

Canvas::Canvas(Canvas&& o) noexcept
    : path_(std::move(o.path_)), format_(o.format_), width_(o.width_), height_(o.height_), scale_(o.scale_),
      surface_(std::exchange(o.surface_, nullptr)), cr_(std::exchange(o.cr_, nullptr)) {}

Canvas::~Canvas() { release(); }

void Canvas::release() {
  if (cr_) cairo_destroy(std::exchange(cr_, nullptr));
  if (surface_) cairo_surface_destroy(std::exchange(surface_, nullptr));
}

bool Canvas::finish(std::string& error) {
  if (!surface_) {
    error = path_ + ": cannot write picture (already finished)";
    return false;
  }
  cairo_destroy(std::exchange(cr_, nullptr));
  cairo_surface_flush(surface_);
  cairo_status_t st = cairo_surface_status(surface_);
  if (st == CAIRO_STATUS_SUCCESS && format_ == Format::Png) st = cairo_surface_write_to_png(surface_, path_.c_str());
  cairo_surface_finish(surface_);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surface_);
  release();
  if (st != CAIRO_STATUS_SUCCESS) error = path_ + ": cannot write picture (" + cairo_status_to_string(st) + ")";
  return st == CAIRO_STATUS_SUCCESS;
}

}  // namespace sds::render
