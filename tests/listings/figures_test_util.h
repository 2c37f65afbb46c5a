// figures_test_util.h — what figures_test.cpp and figures_slow_test.cpp look at in the
// pictures of listings/figures.h: inked pixels of a PNG, the ink's extent in inches, and
// the native model's (model/) integration steps over the same engine cycles.
#pragma once

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "listings/figures.h"
#include "model/deck.h"
#include "model/plots.h"
#include "model/run.h"

namespace fs = std::filesystem;
using sds::listings::FigureResult;
using sds::listings::FiguresOptions;

namespace figures_test {

inline fs::path scratch(const std::string& name) {
  fs::path p = fs::path(SDS_BINARY_DIR) / "test-figures" / name;
  fs::remove_all(p);
  return p;
}

inline FiguresOptions options(const std::string& name) {
  FiguresOptions o;
  o.root = SDS_SOURCE_DIR;
  o.out = scratch(name);
  return o;
}

// Pixels of a PNG that are ink: dark on the plotter's white paper, bright green on the tube.
inline long ink_pixels(const fs::path& png, bool scope) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.string().c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    return -1;
  }
  cairo_surface_flush(s);
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* d = cairo_image_surface_get_data(s);
  long n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = d + y * stride + 4 * x;  // B G R x
      if (scope ? (p[1] > 200 && p[2] < 150) : (p[0] + p[1] + p[2] < 200)) ++n;
    }
  cairo_surface_destroy(s);
  return n;
}

struct Box {
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  std::size_t n = 0;
};
inline Box box(const FigureResult& f) {
  Box b;
  for (const auto& st : f.ink)
    for (const auto& p : st) {
      b.x0 = std::min(b.x0, p.x), b.x1 = std::max(b.x1, p.x);
      b.y0 = std::min(b.y0, p.y), b.y1 = std::max(b.y1, p.y);
      ++b.n;
    }
  return b;
}

// The native model's every integration step over engine cycles first..last of the ODP start.
inline std::vector<sds::model::StepSample> native(int first, int last) {
  sds::model::Trace t;
  sds::model::RunOptions o;
  o.cycles = last;
  o.on_step = t.recorder();
  sds::model::run_odp_start<double>(sds::model::appendix_e_deck(), o);
  std::vector<sds::model::StepSample> v;
  for (const auto& s : t.steps)
    if (s.cycle >= first && s.cycle <= last) v.push_back(s);
  return v;
}

// The annotated picture (figure-En-annotated.png) against the emulated one (figure-En.png):
// how many of the emulated pixels differ from the annotated picture's at f.annotated_at
// (-1: a file unreadable or too small), and how many pixels of the margin are not the
// margin's colour (the caption, the ticks, the axis names).
struct Annotated {
  long differing = -1;
  long margin_ink = 0;
};
inline Annotated compare_annotated(const fs::path& dir, const FigureResult& f) {
  Annotated r;
  cairo_surface_t* e = cairo_image_surface_create_from_png((dir / f.file).string().c_str());
  cairo_surface_t* a = cairo_image_surface_create_from_png((dir / f.annotated).string().c_str());
  if (cairo_surface_status(e) == CAIRO_STATUS_SUCCESS && cairo_surface_status(a) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(e), cairo_surface_flush(a);
    const int ew = cairo_image_surface_get_width(e), eh = cairo_image_surface_get_height(e);
    const int aw = cairo_image_surface_get_width(a), ah = cairo_image_surface_get_height(a);
    const int ox = f.annotated_at.x, oy = f.annotated_at.y;
    if (ox >= 0 && oy >= 0 && ox + ew <= aw && oy + eh <= ah) {
      const int es = cairo_image_surface_get_stride(e), as = cairo_image_surface_get_stride(a);
      const unsigned char* ed = cairo_image_surface_get_data(e);
      const unsigned char* ad = cairo_image_surface_get_data(a);
      r.differing = 0;
      for (int y = 0; y < eh; ++y)
        for (int x = 0; x < ew; ++x)
          for (int c = 0; c < 3; ++c)  // B G R (the fourth byte is unused in RGB24)
            if (ed[y * es + 4 * x + c] != ad[(y + oy) * as + 4 * (x + ox) + c]) {
              ++r.differing;
              break;
            }
      const unsigned char* bg = ad;  // the upper left corner is margin
      for (int y = 0; y < ah; ++y)
        for (int x = 0; x < aw; ++x) {
          if (x >= ox && x < ox + ew && y >= oy && y < oy + eh) continue;
          const unsigned char* p = ad + y * as + 4 * x;
          if (p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2]) ++r.margin_ink;
        }
    }
  }
  cairo_surface_destroy(e), cairo_surface_destroy(a);
  return r;
}

template <class F>
std::pair<double, double> range(const std::vector<sds::model::StepSample>& v, F f) {
  double lo = 1e300, hi = -1e300;
  for (const auto& s : v) lo = std::min(lo, f(s)), hi = std::max(hi, f(s));
  return {lo, hi};
}

}  // namespace figures_test
