// plots.cpp — the memo's figures drawn on the project's renderer (render/canvas.h).
//
// Example: write_figure("/tmp", Figure{"t", "title", "x", "y", {{{0, 1}, {0, 1}, "line"}}})
// writes /tmp/t.png and /tmp/t.svg.
//
// Known inaccuracies: see plots.h. Text uses Cairo's toy font API ("sans").
#include "model/plots.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "render/canvas.h"

namespace sds::model {
namespace {

// A "nice" tick step for the range (1, 2 or 5 times a power of ten).
double tick_step(double range, int want) {
  double raw = range / want;
  double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

void draw(cairo_t* cr, const Figure& f, double W, double H) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& s : f.series)
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xmin = std::min(xmin, s.x[i]); xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i]); ymax = std::max(ymax, s.y[i]);
    }
  if (xmin > xmax) { xmin = 0; xmax = 1; ymin = 0; ymax = 1; }
  if (xmax - xmin < 1e-12) { xmin -= 1; xmax += 1; }
  if (ymax - ymin < 1e-12) { ymin -= 1; ymax += 1; }
  double ypad = 0.05 * (ymax - ymin);
  ymin -= ypad; ymax += ypad;
  const double L = 90, R = 30, T = 60, B = 70;
  auto sx = [&](double x) { return L + (x - xmin) / (xmax - xmin) * (W - L - R); };
  auto sy = [&](double y) { return H - B - (y - ymin) / (ymax - ymin) * (H - T - B); };
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  // grid and ticks
  cairo_set_line_width(cr, 1);
  cairo_set_font_size(cr, 13);
  char buf[64];
  double xs = tick_step(xmax - xmin, 8), ys = tick_step(ymax - ymin, 8);
  for (double x = std::ceil(xmin / xs) * xs; x <= xmax + 1e-9 * xs; x += xs) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, sx(x), T); cairo_line_to(cr, sx(x), H - B); cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    std::snprintf(buf, sizeof buf, "%g", std::fabs(x) < 1e-12 * xs ? 0.0 : x);
    cairo_text_extents_t te; cairo_text_extents(cr, buf, &te);
    cairo_move_to(cr, sx(x) - te.width / 2, H - B + 20); cairo_show_text(cr, buf);
  }
  for (double y = std::ceil(ymin / ys) * ys; y <= ymax + 1e-9 * ys; y += ys) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, L, sy(y)); cairo_line_to(cr, W - R, sy(y)); cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    std::snprintf(buf, sizeof buf, "%g", std::fabs(y) < 1e-12 * ys ? 0.0 : y);
    cairo_text_extents_t te; cairo_text_extents(cr, buf, &te);
    cairo_move_to(cr, L - te.width - 8, sy(y) + te.height / 2); cairo_show_text(cr, buf);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, L, T, W - L - R, H - T - B);
  cairo_stroke(cr);
  // labels
  cairo_set_font_size(cr, 18);
  cairo_move_to(cr, L, 35); cairo_show_text(cr, f.title.c_str());
  cairo_set_font_size(cr, 14);
  cairo_text_extents_t te; cairo_text_extents(cr, f.xlabel.c_str(), &te);
  cairo_move_to(cr, L + (W - L - R - te.width) / 2, H - 25); cairo_show_text(cr, f.xlabel.c_str());
  cairo_save(cr);
  cairo_text_extents(cr, f.ylabel.c_str(), &te);
  cairo_move_to(cr, 25, T + (H - T - B + te.width) / 2);
  cairo_rotate(cr, -std::numbers::pi / 2);
  cairo_show_text(cr, f.ylabel.c_str());
  cairo_restore(cr);
  // data
  cairo_rectangle(cr, L, T, W - L - R, H - T - B);
  cairo_clip(cr);
  cairo_set_line_width(cr, 1.4);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  double ly = T + 20;
  for (const auto& s : f.series) {
    cairo_set_source_rgb(cr, s.r, s.g, s.b);
    bool pen = false;
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) { pen = false; continue; }
      if (pen) cairo_line_to(cr, sx(s.x[i]), sy(s.y[i]));
      else cairo_move_to(cr, sx(s.x[i]), sy(s.y[i]));
      pen = true;
    }
    cairo_stroke(cr);
    if (!s.label.empty()) {
      cairo_move_to(cr, W - R - 230, ly); cairo_line_to(cr, W - R - 200, ly); cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_move_to(cr, W - R - 192, ly + 5); cairo_show_text(cr, s.label.c_str());
      ly += 22;
    }
  }
  cairo_reset_clip(cr);
}

}  // namespace

void write_figure(const std::string& dir, const Figure& f) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ModelError(dir + ": cannot create the plot directory: " + ec.message());
  const double W = 1000, H = 700;  // pixels (PNG) or points (SVG)
  for (const char* ext : {".png", ".svg"}) {
    render::Canvas c(dir + "/" + f.name + ext, W, H);
    draw(c.cr(), f, W, H);
    std::string e;
    if (!c.finish(e)) throw ModelError(e);
  }
}

std::vector<std::string> write_figures(const std::string& dir, const std::vector<CycleRecord>& cycles,
                                       const Trace& trace, bool idp_start) {
  std::vector<Figure> figs;
  auto per_cycle = [&](auto get) {
    Series s;
    for (const auto& c : cycles) { s.x.push_back(c.cycle); s.y.push_back(get(c)); }
    return s;
  };
  const int last = cycles.empty() ? 0 : cycles.back().cycle;
  auto steps_of = [&](auto pred) {
    std::vector<const StepSample*> v;
    for (const auto& s : trace.steps) if (pred(s)) v.push_back(&s);
    return v;
  };
  auto xy = [](const std::vector<const StepSample*>& v, auto fx, auto fy, std::string label, double r, double g, double b) {
    Series s; s.label = std::move(label); s.r = r; s.g = g; s.b = b;
    for (auto* p : v) { s.x.push_back(fx(*p)); s.y.push_back(fy(*p)); }
    return s;
  };
  if (!idp_start) {
    Series e1 = per_cycle([](const CycleRecord& c) { return c.pdel; });
    e1.label = "PDEL";
    figs.push_back({"E1-delivery-pressure", "Figure E1: delivery pressure build-up", "cycle", "PDEL (psi)", {e1}});
    Series w1 = per_cycle([](const CycleRecord& c) { return std::isfinite(c.wdel) ? c.wdel : NAN; });
    w1.label = "WDEL (from diesel)"; w1.b = 0.8;
    Series w2 = per_cycle([](const CycleRecord& c) { return c.wmean; });
    w2.label = "WMEAN (through nozzle)"; w2.r = 0.8;
    figs.push_back({"E2-mass-flow", "Figure E2: exhaust receiver mass flow rates", "cycle", "lb/s", {w1, w2}});
    Series t1 = per_cycle([](const CycleRecord& c) { return c.tdel; });
    t1.label = "TDEL"; t1.r = 0.8;
    Series t2 = per_cycle([](const CycleRecord& c) { return c.tnew; });
    t2.label = "TNEW (receiver)"; t2.b = 0.8;
    figs.push_back({"E3-delivery-temperature", "E3 (our choice): delivery temperatures", "cycle", "K", {t1, t2}});
    Series r = per_cycle([](const CycleRecord& c) { return c.rpm; });
    r.label = "60/PERIOD";
    figs.push_back({"E4-engine-speed", "Figure E4: engine speed", "cycle", "RPM", {r}});
    auto start = steps_of([](const StepSample& s) { return s.cycle <= 12; });
    figs.push_back({"E5-phase-plane-start", "Figure E5: phase plane, engine starting (cycles 1-12)", "y (in)",
                    "dy/dt (in/s)", {xy(start, [](auto& s) { return s.y; }, [](auto& s) { return s.ydot; }, "", 0, 0, 0.7)}});
  }
  auto lastc = steps_of([&](const StepSample& s) { return s.cycle == last; });
  auto yv = [](const StepSample& s) { return s.y; };
  figs.push_back({"E6-phase-plane-limit-cycle", "Figure E6: phase plane, cycle " + std::to_string(last), "y (in)",
                  "dy/dt (in/s)", {xy(lastc, yv, [](auto& s) { return s.ydot; }, "", 0, 0, 0.7)}});
  figs.push_back({"E7-diesel-pressure", "Figure E7: diesel pressure vs stroke", "y (in)", "PD (psi)",
                  {xy(lastc, yv, [](auto& s) { return s.pd; }, "PD", 0.8, 0, 0)}});
  figs.push_back({"E8-compressor-pressure", "Figure E8: compressor pressure vs stroke", "y (in)", "PC (psi)",
                  {xy(lastc, yv, [](auto& s) { return s.pc; }, "PC", 0, 0.5, 0)}});
  figs.push_back({"E9-bounce-pressure", "Figure E9: bounce pressure vs stroke", "y (in)", "PB (psi)",
                  {xy(lastc, yv, [](auto& s) { return s.pb; }, "PB", 0, 0, 0.8)}});
  figs.push_back({"E10-acceleration", "Figure E10: acceleration vs stroke", "y (in)", "d2y/dt2 (in/s^2)",
                  {xy(lastc, yv, [](auto& s) { return s.yddot; }, "", 0.5, 0, 0.5)}});
  if (idp_start) {
    auto all = steps_of([](const StepSample&) { return true; });
    figs.push_back({"E12-idp-start-diesel-pressure", "Figure E12: diesel pressure during the IDP start", "t (s)",
                    "PD (psi)", {xy(all, [](auto& s) { return s.x; }, [](auto& s) { return s.pd; }, "PD", 0.8, 0, 0)}});
  }
  std::vector<std::string> files;
  for (const auto& f : figs) {
    write_figure(dir, f);
    files.push_back(dir + "/" + f.name + ".png");
    files.push_back(dir + "/" + f.name + ".svg");
  }
  return files;
}

}  // namespace sds::model
