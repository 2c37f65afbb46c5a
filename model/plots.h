// plots.h — the memo's Figures E1–E10 (and E12) drawn with Cairo, as PNG and SVG.
//
// Example:
//   Trace t;  RunOptions o; o.cycles = 400; o.on_step = t.recorder();
//   auto r = run_odp_start<double>(deck, o);
//   write_figures("plots/", r.cycles, t);   // plots/E1-delivery-pressure.png, .svg, ...
//
// Figures (memo App. E): E1 delivery pressure build-up, E2 exhaust-receiver mass flow
// rates, E3 delivery temperatures (the memo's E3 is not in the OCR; our choice), E4 engine
// speed, E5 phase plane of the start, E6 phase plane of the limit cycle, E7–E9 diesel,
// compressor and bounce pressure against stroke, E10 acceleration against stroke (the
// last cycle), and for an IDP start E12, diesel pressure against time.
//
// Known inaccuracies: the memo's scales (e.g. 400 in/s per inch) are replaced by
// automatic axes; the plotter's pen-up/down and the oscilloscope are not imitated.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "model/program.h"

namespace sds::model {

// Every integration step of a run (the optional output block's samples).
struct Trace {
  std::vector<StepSample> steps;
  std::function<void(const StepSample&)> recorder() {
    return [this](const StepSample& s) { steps.push_back(s); };
  }
};

struct Series {
  std::vector<double> x, y;
  std::string label;
  double r = 0, g = 0, b = 0;  // colour
};

struct Figure {
  std::string name;    // file stem, e.g. "E1-delivery-pressure"
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
};

// Writes DIR/<name>.png (1000×700) and DIR/<name>.svg; throws ModelError on failure.
void write_figure(const std::string& dir, const Figure& f);

// The memo's figures for an ODP start (idp_start = false) or an IDP start; returns the
// files written.
std::vector<std::string> write_figures(const std::string& dir, const std::vector<CycleRecord>& cycles,
                                       const Trace& trace, bool idp_start = false);

}  // namespace sds::model
