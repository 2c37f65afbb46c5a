// canvas.h — one Cairo picture: the surface and its drawing context owned together, and
// written as PNG, SVG or PDF (by the file's extension) when finished.
//
//   Canvas c = Canvas::inches("paper.png", 10, 10);   // 1000 x 1000 pixels, 100 an inch
//   cairo_t* cr = c.cr();                             // SVG, PDF: 72 points an inch
//   cairo_move_to(cr, 0, 0);  cairo_line_to(cr, 5 * c.scale(), 5 * c.scale());  cairo_stroke(cr);
//   std::string e;
//   if (!c.finish(e)) ...                 // e == "paper.png: cannot write picture (...)"
//   Canvas plot("fig.svg", 1000, 700);    // sizes in the device's units: pixels or points
//
// The one renderer of the project: the D-A converter's plotter and oscilloscope
// pictures (render/pictures.h) and the native model's plots (model/plots.h) draw on it.
// A canvas destroyed without finish() writes nothing.
//
// Known inaccuracies: PNG is 24-bit RGB without an alpha channel; text uses Cairo's toy
// font API.
#pragma once

#include <string>

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace sds::render {

enum class Format { Png, Svg, Pdf };

// By the file's extension: .svg, .pdf, anything else PNG.
Format format_of(const std::string& path);
// Whether the file's extension is one of .png, .svg, .pdf.
bool is_picture_file(const std::string& path);

class Canvas {
 public:
  // width x height in the device's units: pixels (PNG) or points (SVG, PDF).
  Canvas(std::string path, double width, double height);
  // width x height inches at 100 pixels (PNG) or 72 points (SVG, PDF) an inch.
  static Canvas inches(std::string path, double width_in, double height_in);
  ~Canvas();
  Canvas(Canvas&& o) noexcept;
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  Canvas& operator=(Canvas&&) = delete;

  cairo_t* cr() const { return cr_; }
  double scale() const { return scale_; }  // device units an inch (1 unless inches())
  double width() const { return width_; }
  double height() const { return height_; }
  Format format() const { return format_; }
  const std::string& path() const { return path_; }

  // Ends the drawing and writes the file; false with `error` when Cairo could not.
  bool finish(std::string& error);

 private:
  void release();
  std::string path_;
  Format format_;
  double width_, height_, scale_ = 1;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

}  // namespace sds::render
