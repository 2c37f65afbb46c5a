// figures.h — the memo's Appendix E figures, drawn by the emulated 920's XY plotter and
// memory oscilloscope while it runs the memo's program (listings/main.f) as the memo's
// operator ran it.
//
//   FiguresOptions o;  o.out = "figures";  o.only = {"E7"};
//   FiguresResult r = make_figures(o);
//   // figures/figure-E7.png: the oscilloscope's storage tube after 40 engine cycles of
//   // an ODP start (memo §5.1), the output mode changed to 1 and K1..K5 = 7 3 3 2 8
//   // entered at PAUSE 8, erased, two more cycles stored: P_d against stroke at the
//   // memo's 200 psi per inch; r.figures[0].ink holds the dots in inches;
//   // figures/figures.md has one line per figure of memo App. E.
//
// How each figure is made (docs/FIGURES.md has the table):
//  * starting figures E1, E3, E5: an ODP start from cards whose integer card (statement
//    105: K1..K5, MO) and scale-factor cards (104: CS) were punched for the figure,
//    output mode 1 (TIMEPLOT strip chart on the plotter, channels 4, 5, 6 on the
//    oscilloscope), run for `start_cycles` engine cycles;
//  * steady-state figures E6-E10: one ODP start from the Appendix E deck as it is
//    (MO = 2), `settle_cycles` cycles, then §5.1's procedures through S SW 1: "change
//    output mode" to 1, then for each figure "change variables displayed" (PAUSE 8),
//    the storage tube erased, `record_cycles` cycles stored;
//  * E11: an ODP start in output mode 1 with its own scale cards, after `settle_cycles`
//    the strip chart's paper changed when the pen returns to the left edge, one strip;
//  * E12: an inner-dead-point start (§5.2: PAUSE 15, then at PAUSE 3 the entries PB, PC,
//    PD = PDMAX = `idp_pd`, Y), the App. E deck as it is (K1..K5 = 7 3 3 2 8, MO = 2):
//    time and P_d on the plotter, until the pen reaches the paper's right edge (.1 s).
//  * E2 (mass flow rates) and E4 (engine speed): the D-A block (statements 380-403) can
//    only put C(1)..C(11) on a channel, and W_del, W_mean and the RPM are not among them,
//    so the memo's author plotted them from the typeouts; these are drawn from the
//    emulated typewriter's ("3/" and "nnnn RPM" lines of an ODP start with S SW 2 and 3
//    SET, `start_cycles` cycles) against the engine cycle, device "typewriter", `ink`
//    holding (cycle, value) pairs, not inches.
// E3 and E11 have no caption in the memo's OCR; the choices are this project's (stroke
// against time, during the start and at steady state).
//
// The oscilloscope pictures are the emulator's storage tube in XY mode (io::scope_xy_dots,
// io::render_scope_xy; `set dac scope=xy`): channel 6 horizontal, channels 4 and 5
// vertical (the axes the program draws at 416-425), 1 V = 1 inch, so SC = C·.5/CS gives
// the memo's scales (NOTES.md P7); one trace a figure, from the erase to the end of the
// recording. The plotter pictures are the emulator's own rendering (io::render_plot) of
// the pen's strokes.
//
// Known inaccuracies: the reconstructed TIMEPLOT takes CS itself as units per inch (the
// D-A path CS/5), so the strip-chart figures use scale cards punched for them; the
// oscilloscope's position controls (where zero is on the screen) are chosen per figure;
// mode 1 has no block-3 combustion line, so the constant-volume combustion shows as a
// gap of the dots, as on the memo's storage tube before block 3 was written (§4.4.4).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "emulator/io/dac.h"
#include "render/annotate.h"

namespace sds::listings {

struct FiguresOptions {
  std::filesystem::path out;       // figure-E*.png, figures.md, decks/ (required)
  std::filesystem::path root;      // the source tree (listings/, fortran/runtime/)
  int start_cycles = 24;           // E1, E3: cycles of the start on the strip (E5: the first 8)
  int settle_cycles = 40;          // E6-E11: cycles before the tube is erased / paper changed
  int record_cycles = 2;           // E6-E10: cycles stored on the tube after the erase
  double idp_pd = 1000;            // E12: PD = PDMAX entered at the IDP start (psi)
  int idp_cycles = 4;              // E12: at most this many RPM typeouts (the paper ends first)
  std::vector<std::string> only;   // figure numbers ("E7"); empty = every figure
  std::ostream* progress = nullptr;  // a line per run and per figure
};

struct FigureResult {
  std::string number;   // "E7"
  std::string caption;  // the memo's (or ours, for E3 and E11)
  bool made = false;
  std::string why_not;  // when !made
  std::string file;     // "figure-E7.png": the emulated picture as the device made it
  std::string annotated;        // "figure-E7-annotated.png": the same pixels, caption and axes around them
  render::Origin annotated_at;  // where file's pixels sit in annotated
  std::string device;   // "plotter", "oscilloscope" or "typewriter" (E2, E4: typed values)
  int mo = 0;           // output mode
  int k[5] = {0, 0, 0, 0, 0};  // K1..K5
  std::string how;      // the procedure, for figures.md
  std::string scale;    // e.g. "x 1 in/in (Y(1)), y 200 psi/in (PD)"
  double x_per_inch = 0, y_per_inch = 0;  // the displayed variables' units per inch
  double origin_x = 0, origin_y = 0;      // where both variables are zero, inches from lower left
  int first_cycle = 0, last_cycle = 0;    // engine cycles shown (1 = the first after the start)
  // The ink: pen strokes (plotter) or stored dots (oscilloscope), inches from the lower
  // left corner of the 10 x 10 inch picture.
  // (typewriter figures: the typed series, x = engine cycle, y = the value)
  std::vector<std::vector<io::PlotPoint>> ink;
  double emulated_s = 0, host_s = 0;  // of the run that made it
};

struct FiguresResult {
  bool ok = false;
  std::string message;  // why not
  std::vector<FigureResult> figures;  // in the memo's order, the ones asked for
  double host_s = 0;
};

// The memo's figure numbers E1..E12 (E3, E11 included: captions ours).
std::vector<std::string> figure_numbers();

// What a figure's annotated picture says: the memo's caption (App. E; ours for E3 and
// E11) and its axes, what the D-A scaling SC = C·.5/CS with 1.0 = 10 in makes of an inch
// of paper or tube (NOTES.md P5, P7). E2 and E4 are charts of typed values with axes of
// their own: their axes carry names, no scale.
struct FigureLegend {
  std::string number, caption;
  bool memo_caption = true;  // false: E3, E11 (the memo's OCR has none)
  render::Axis x, y;
};
std::vector<FigureLegend> figure_legends();

// Runs the emulated 920 for the figures asked for; writes them (figure-E*.png as the
// device drew them, figure-E*-annotated.png with caption and axes) and figures.md into
// o.out. An unknown figure in o.only gives ok = false and the message, and runs nothing.
FiguresResult make_figures(const FiguresOptions& o);

}  // namespace sds::listings
