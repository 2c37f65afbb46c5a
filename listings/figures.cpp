// figures.cpp — see figures.h. Numbers in the comments: memo sections, main.f's
// statement labels, NOTES.md items.
#include "listings/figures.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "emulator/operator.h"
#include "emulator/text.h"
#include "listings/session.h"
#include "loader/linker.h"
#include "model/plots.h"
#include "render/pictures.h"
#include "toolchain/build_program.h"
#include "toolchain/files.h"

namespace fs = std::filesystem;

namespace sds::listings {
namespace {

using Clock = std::chrono::steady_clock;
using Strokes = std::vector<std::vector<io::PlotPoint>>;

// The C(L) the D-A block can show (statement 381: SC(I)=C(I)*.5/CS(I), I = 1..12) in
// the memo's words (App. A), for figures.md.
const char* variable(int l) {
  static const char* const names[] = {"",      "PB",   "PC",   "PD",   "VB",   "VC",  "VD",
                                      "X (time)", "Y(1) (stroke)", "Y(2) (velocity)",
                                      "Z(1) (velocity)", "Z(2) (acceleration)", "PBREF"};
  return l >= 1 && l <= 12 ? names[l] : "?";
}

// What a figure needs of the emulated run.
enum class Run { Start, StartStroke, Steady, SteadyStrip, Idp, Typed, None };

struct Spec {
  const char* number;
  const char* caption;
  Run run;
  int k[5];          // K1..K5 (statement 105 / PAUSE 8)
  int mo;            // output mode
  const char* device;
  int channel;       // oscilloscope: the vertical channel (4 or 5) the figure is
  double origin_y;   // oscilloscope: the position control, inches above the bottom
  double x_per_inch, y_per_inch;
  const char* scale;
  const char* why_not;  // Run::None
  render::Axis x, y;    // names, units; per_inch and zero from x_per_inch, y_per_inch, origin_y
};

// Memo App. E, "FIGURE E1" ... "FIGURE E12" (l. 1548-1753 of the OCR). The scales are the
// captions' (E5-E10) or, where the memo gives none, what the cards give.
const Spec kSpecs[] = {
    {"E1", "Delivery Pressure Build-up", Run::Start, {7, 3, 9, 10, 8}, 1, "plotter", 0, 0, 0.1, 200,
     "x .1 s/in (X), y 200 psi/in (PD); TIMEPLOT, scale cards CS(3) = 200, CS(7) = .1", nullptr, {"time X", "s"}, {"diesel pressure P_d", "psi"}},
    // E2, E4: W_del, W_mean (1898-1899, "3/") and the RPM (235) are not in C(1)..C(11),
    // the only variables the D-A block (380-403) can put on a channel, so the memo's
    // author plotted them from the typeouts; so do we, from the emulated typewriter's.
    {"E2", "Exhaust Receiver Mass Flow Rates", Run::Typed, {7, 3, 3, 2, 8}, 2, "typewriter", 0, 0, 1, 0,
     "x engine cycle, y lb/s: W_del and W_mean as typed in the \"3/\" line (FORMAT 551)", nullptr, {"engine cycle", ""}, {"mass flow rates W_del, W_mean", "lb/s"}},
    {"E3", "Piston Displacement During Starting (no caption in the OCR; this project's choice)", Run::StartStroke,
     {7, 8, 9, 10, 8}, 1, "plotter", 0, 0, 0.1, 0.5,
     "x .1 s/in (X), y .5 in/in (Y(1)); TIMEPLOT, scale cards CS(7) = .1, CS(8) = .5", nullptr, {"time X", "s"}, {"stroke Y(1)", "in"}},
    {"E4", "Engine Speed", Run::Typed, {7, 3, 3, 2, 8}, 2, "typewriter", 0, 0, 1, 0,
     "x engine cycle, y RPM as typed at every ODP (statement 235, FORMAT 570)", nullptr, {"engine cycle", ""}, {"engine speed", "RPM"}},
    {"E5", "Phase Plane Plot of Engine Starting (Scale: 400 in./sec. per inch)", Run::Start, {7, 3, 9, 10, 8}, 1,
     "oscilloscope", 4, 5, 1, 400, "x 1 in/in (Y(1), channel 6), y 400 in/s per in (Y(2), channel 4)", nullptr, {"stroke Y(1)", "in"}, {"piston velocity Y(2)", "in/s"}},
    {"E6", "Phase Plane Plot Limit Cycle (Scale: 400 in./sec. per inch)", Run::Steady, {7, 3, 9, 10, 8}, 1,
     "oscilloscope", 4, 5, 1, 400, "x 1 in/in (Y(1), channel 6), y 400 in/s per in (Y(2), channel 4)", nullptr, {"stroke Y(1)", "in"}, {"piston velocity Y(2)", "in/s"}},
    {"E7", "Diesel Pressure (P_d) vs. Stroke (Scale: 200 p.s.i. per inch)", Run::Steady, {7, 3, 3, 2, 8}, 1,
     "oscilloscope", 4, 0, 1, 200, "x 1 in/in (Y(1), channel 6), y 200 psi/in (PD, channel 4)", nullptr, {"stroke Y(1)", "in"}, {"diesel pressure P_d", "psi"}},
    {"E8", "Compressor Pressure (P_c) vs. Stroke (Scale: 20 p.s.i. per inch)", Run::Steady, {7, 3, 3, 2, 8}, 1,
     "oscilloscope", 5, 0, 1, 20, "x 1 in/in (Y(1), channel 6), y 20 psi/in (PC, channel 5)", nullptr, {"stroke Y(1)", "in"}, {"compressor pressure P_c", "psi"}},
    {"E9", "Bounce Pressure (P_b) Variation (Scale: 100 p.s.i. per inch)", Run::Steady, {7, 3, 1, 11, 8}, 1,
     "oscilloscope", 4, 0, 1, 100, "x 1 in/in (Y(1), channel 6), y 100 psi/in (PB, channel 4)", nullptr, {"stroke Y(1)", "in"}, {"bounce pressure P_b", "psi"}},
    {"E10", "Acceleration vs. Stroke (Scale: 50,000 in./sec.^2 per inch)", Run::Steady, {7, 3, 1, 11, 8}, 1,
     "oscilloscope", 5, 5, 1, 50000, "x 1 in/in (Y(1), channel 6), y 50,000 in/s^2 per in (Z(2), channel 5)",
     nullptr, {"stroke Y(1)", "in"}, {"piston acceleration Z(2)", "in/s^2"}},
    {"E11", "Piston Displacement vs. Time, steady state (no caption in the OCR; this project's choice; "
     "TIME (Scale: .01 sec. per inch))", Run::SteadyStrip, {7, 8, 9, 10, 8}, 1, "plotter", 0, 0, 0.01, 0.5,
     "x .01 s/in (X), y .5 in/in (Y(1)); TIMEPLOT, scale cards CS(7) = .01, CS(8) = .5", nullptr, {"time X from the strip's left edge", "s"}, {"stroke Y(1)", "in"}},
    {"E12", "Delivery Pressure (P_d) During Inner Dead Point Starting", Run::Idp, {7, 3, 3, 2, 8}, 2, "plotter", 0,
     0, 0.01, 200, "x .01 s/in (X, channel 1), y 200 psi/in (PD, channel 2); the deck's CS", nullptr, {"time X", "s"}, {"diesel pressure P_d", "psi"}},
};

// ------------------------------------------------------------------ the cards
// Statement 104 READ 500,CS: FORMAT (9F8.2/6F8.2); the decimal point is punched, so a
// field is any 8 columns holding the number (data/README.md).
std::string field8(double v) {
  for (const char* f : {"%8.2f", "%8.1f", "%8.0f"}) {
    char b[32];
    std::snprintf(b, sizeof b, f, v);
    if (std::string(b).size() == 8) return b;
  }
  throw std::runtime_error("scale factor " + std::to_string(v) + " does not fit an F8.2 field");
}

// A whole file, or the error naming it (a full disk, a directory, a missing folder).
void write_text(const fs::path& p, const std::string& text) {
  if (std::string e = toolchain::write_file(p, text); !e.empty()) throw std::runtime_error(e);
}

std::vector<std::string> read_cards(const fs::path& p) {
  std::ifstream f(p);
  if (!f) throw std::runtime_error("cannot read " + p.string());
  std::vector<std::string> cards;
  for (std::string l; std::getline(f, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    cards.push_back(l);
  }
  return cards;
}

void write_cards(const fs::path& p, const std::vector<std::string>& cards) {
  std::string text;
  for (const std::string& c : cards) text += c + '\n';
  write_text(p, text);
}

// The scale-factor cards with CS(i) = v for the given (i, v).
std::vector<std::string> scale_cards(std::vector<std::string> cards, const std::map<int, double>& cs) {
  for (const auto& [i, v] : cs) {
    const std::size_t card = i <= 9 ? 0 : 1, col = 8 * static_cast<std::size_t>(i <= 9 ? i - 1 : i - 10);
    std::string& c = cards.at(card);
    if (c.size() < col + 8) c.resize(col + 8, ' ');
    c.replace(col, 8, field8(v));
  }
  return cards;
}

// The parameter deck with its last card (statement 105's 11I5: K1..K5, MO, NUM, NC, N1,
// N2, J1) punched for K and MO.
std::vector<std::string> parameter_cards(std::vector<std::string> cards, const int (&k)[5], int mo) {
  std::string& c = cards.back();
  if (c.size() < 55) c.resize(55, ' ');
  for (int i = 0; i < 6; ++i) {
    char b[8];
    std::snprintf(b, sizeof b, "%5d", i < 5 ? k[i] : mo);
    c.replace(static_cast<std::size_t>(5 * i), 5, b);
  }
  return cards;
}

// ------------------------------------------------------------------ the runs
// One run of the program on the emulated 920. Its operator plays the memo's procedures
// from listings/procedures (odp-start, change-output-mode, change-variables,
// idp-start-entries, keep-running), one after another as the memo's author asked for
// them; at each of the operator's looks the run counts the engine cycles on the paper
// ("nnnn RPM", typed at every ODP: statement 235) and ends a phase after its cycles.
class FigureRun {
 public:
  FigureRun(const fs::path& root, const loader::LinkResult& l) : s_(root, nullptr) {
    toolchain::load_program(l, s_.m);
  }

  Session& session() { return s_; }
  Machine& m() { return s_.m; }
  int cycles() const { return rpm_; }
  int error_halts() const { return error_halts_; }

  // §5.1's outer-dead-point start from these decks (odp-start.txt), then `n` engine
  // cycles; S SW 3 at PAUSE 7 for the breakpoint typeouts as `breakpoints` says.
  void odp_start(const fs::path& scale, const fs::path& params, bool breakpoints, int n) {
    play("odp-start.op",
         {{"CARDS", scale.string() + "," + params.string()}, {"BREAKPOINTS", breakpoints ? "on" : "off"}}, n);
  }
  // Runs until `n` more engine cycles are complete; `look` is called at every look (and
  // may end the run early by returning false).
  void run_cycles(int n, const std::function<bool()>& look = {}) { play("keep-running.op", {}, n, look); }
  // §5.1 "to change output mode" (change-output-mode.op).
  void change_output_mode(int mo) { play("change-output-mode.op", {{"MO", std::to_string(mo)}}, 0); }
  // §5.1 "to change variables displayed" (change-variables.op).
  void change_variables(const int (&kk)[5]) {
    std::string k;  // FORMAT 640 (5I3), each field ended by its comma (NOTES.md I1)
    for (int v : kk) k += std::to_string(v) + ",";
    play("change-variables.op", {{"K", k}}, 0);
  }
  // §5.2's inner-dead-point start with PD = PDMAX = pd (idp-start-entries.op).
  void idp_start(const fs::path& scale, const fs::path& params, const std::string& pd) {
    play("idp-start-entries.op", {{"CARDS", scale.string() + "," + params.string()}, {"PD", pd}}, 0);
  }

 private:
  // Plays a procedure to its end (n = 0) or for `n` more engine cycles.
  void play(const std::string& procedure, const std::map<std::string, std::string>& params, int n,
            const std::function<bool()>& look = {}) {
    const int target = rpm_ + n;
    auto count = [&](const Operator&) {
      const std::string& o = s_.paper();
      for (std::size_t p; (p = o.find("RPM", scanned_)) != std::string::npos; scanned_ = p + 3)
        ++rpm_, last_rpm_s_ = s_.m.cpu().seconds();
      if (o.size() > 2) scanned_ = std::max(scanned_, o.size() - 2);
      // An engine cycle takes 200-500 s of 920 time: 5000 s without one is a machine that
      // waits for something that will not come.
      if (s_.m.cpu().seconds() - last_rpm_s_ > kCycleTimeout)
        throw std::runtime_error("no RPM typed for " + std::to_string(static_cast<int>(kCycleTimeout)) +
                                 " s of 920 time (at " + std::to_string(static_cast<long>(s_.m.cpu().seconds())) +
                                 " s)");
      return n <= 0 || (rpm_ < target && (!look || look()));
    };
    const Played p = s_.play(procedure, params, count, [](Operator& op) { op.limits().seconds = 0; });
    error_halts_ += static_cast<int>(p.halts - p.pauses);
    const Operator::Ending want = n > 0 ? Operator::Ending::Look : Operator::Ending::Stopped;
    if (p.ending != want)
      throw std::runtime_error(procedure + " ended at " + s_.m.console().stop_message(p.last_stop) +
                               (n > 0 ? " before its engine cycles" : " before its end"));
  }

  static constexpr double kCycleTimeout = 5000;
  Session s_;
  int rpm_ = 0;
  double last_rpm_s_ = 0;
  std::size_t scanned_ = 0;
  int error_halts_ = 0;
};

// ------------------------------------------------------------------ the pictures
// The plotter's strokes (fractions of full scale) after the pen has finished its travel.
Strokes plotter_ink(Machine& m, std::size_t from = 0, std::size_t to = SIZE_MAX) {
  io::Plotter copy = m.dac().plotter();
  copy.complete();
  Strokes out;
  const auto& st = copy.strokes();
  for (std::size_t i = from; i < st.size() && i < to; ++i) out.push_back(st[i]);
  return out;
}

Strokes to_inches(Strokes s, double paper) {
  for (auto& st : s)
    for (auto& p : st) p.x *= paper, p.y *= paper;
  return s;
}

// The memory oscilloscope in XY: every D-A update of channel 6 (the last channel of
// DACON(4,5,6,...) at 390, of DACON(4,6,...)/(5,6,...) at 475/490, and of the axes at
// 416-425) writes a dot at (channel 6, channel `ch`), 1 V = 1 inch from the origin set
// by the position control (x = 0 at the left edge, y = origin_y).
std::vector<io::PlotPoint> scope_dots(const std::vector<io::DaSample>& samples, std::size_t from, std::size_t to,
                                      int ch, double origin_y) {
  return io::scope_xy_dots(samples, from, to, ch, origin_y);
}

void render_scope_xy(const std::vector<io::PlotPoint>& dots, double origin_y, const fs::path& path) {
  std::string e;
  if (!render::write_scope_xy({dots}, origin_y, path.string(), e)) throw std::runtime_error(e);
}

void render_paper(const Strokes& fractions, const fs::path& path) {
  std::string e;
  if (!render::write_plot(fractions, path.string(), e)) throw std::runtime_error(e);
}

std::string k_text(const int (&k)[5]) {
  std::ostringstream o;
  for (int i = 0; i < 5; ++i) o << (i ? " " : "") << k[i];
  return o.str();
}

const Spec& spec(const std::string& n) {
  for (const Spec& s : kSpecs)
    if (n == s.number) return s;
  throw std::logic_error(n);
}

// The plotter's and the tube's axes are scaled by the inch of paper; a typewriter
// figure's chart has its own.
FigureLegend legend(const Spec& s) {
  const bool inches = std::string(s.device) != "typewriter";
  FigureLegend l;
  l.number = s.number, l.caption = s.caption;
  l.memo_caption = l.caption.find("no caption in the OCR") == std::string::npos;
  l.x = {s.x.name, s.x.unit, inches ? s.x_per_inch : 0, 0};
  l.y = {s.y.name, s.y.unit, inches ? s.y_per_inch : 0, inches ? s.origin_y : 0};
  return l;
}

// figure-En-annotated.png: the emulated picture inside a margin with the caption, the
// axes and how it was made.
void annotate(FigureResult& f, const fs::path& dir) {
  const FigureLegend l = legend(spec(f.number));
  render::Annotation a;
  a.title = "Figure " + f.number;
  a.caption = f.caption;
  a.x = l.x, a.y = l.y;
  a.notes = {"Drawn by the emulated SDS 920's " + f.device + " (" + f.file +
                 ", its pixels unchanged inside the frame); engine cycles " + std::to_string(f.first_cycle) + "-" +
                 std::to_string(f.last_cycle) + "; output mode " + std::to_string(f.mo) + ", K1..K5 " + k_text(f.k) +
                 ".",
             "Scale: " + f.scale + "."};
  f.annotated = "figure-" + f.number + "-annotated.png";
  std::string e;
  if (!render::annotate_picture((dir / f.file).string(), a, (dir / f.annotated).string(), e, &f.annotated_at))
    throw std::runtime_error(e);
}

// ------------------------------------------------------------------ making them
// What the runs share: the options, the program, the decks as read, the figures asked
// for (filled in as they are made) and the progress lines.
struct Figures {
  Figures(const FiguresOptions& opt, fs::path r) : o(opt), root(std::move(r)), progress(opt.progress) {}
  const FiguresOptions& o;
  fs::path root;
  loader::LinkResult link;
  std::vector<std::string> scale0, params0;  // listings/data's scale-factor and parameter cards
  std::map<std::string, FigureResult> made;
  std::ostream* progress;

  void say(const std::string& line) const {
    if (progress) *progress << "[figures] " << line << '\n' << std::flush;
  }

  // The decks of a run: the scale cards and the integer card as the operator punched them.
  std::pair<fs::path, fs::path> decks(const std::string& name, const std::map<int, double>& cs, const int (&k)[5],
                                      int mo) const {
    const fs::path a = o.out / "decks" / (name + "-scale-factors.dat");
    const fs::path b = o.out / "decks" / (name + "-parameters.dat");
    write_cards(a, scale_cards(scale0, cs));
    write_cards(b, parameter_cards(params0, k, mo));
    return {a, b};
  }

  // A figure is made: its run's typewriter paper beside the decks, a progress line.
  void finish(FigureResult& f, FigureRun& run, const Clock::time_point t) const {
    write_text(o.out / "decks" / (f.number + "-typewriter.txt"), run.session().paper());
    annotate(f, o.out);
    f.made = true;
    f.emulated_s = run.m().cpu().seconds();
    f.host_s = std::chrono::duration<double>(Clock::now() - t).count();
    std::size_t n = 0;
    for (const auto& st : f.ink) n += st.size();
    char b[200];
    std::snprintf(b, sizeof b, "%s: %zu points, cycles %d-%d, 920 time %.0f s, host %.1f s%s", f.number.c_str(), n,
                  f.first_cycle, f.last_cycle, f.emulated_s, f.host_s,
                  run.error_halts() ? (", " + std::to_string(run.error_halts()) + " ERR halts answered with RUN").c_str()
                                    : "");
    say(b);
  }
};

// E1, E5: the start, PD on the strip chart, the phase plane on the tube.
void start_run(Figures& fs_) {
  const FiguresOptions& o = fs_.o;
  const auto t = Clock::now();
  const auto [a, b] = fs_.decks("start", {{3, 200.0}, {7, 0.1}}, spec("E1").k, 1);
  fs_.say("start run: MO 1, K " + k_text(spec("E1").k) + ", " + std::to_string(o.start_cycles) + " cycles");
  FigureRun run(fs_.root, fs_.link);
  const int e5 = std::min(o.start_cycles, 8);  // the phase plane of the first cycles
  run.odp_start(a, b, false, e5);
  const std::size_t e5_end = run.m().dac().samples().size();
  if (o.start_cycles > e5) run.run_cycles(o.start_cycles - e5);
  if (fs_.made.count("E1")) {
    FigureResult& f = fs_.made["E1"];
    const Strokes ink = plotter_ink(run.m());
    render_paper(ink, o.out / f.file);
    f.ink = to_inches(ink, 10), f.first_cycle = 1, f.last_cycle = run.cycles();
    f.how = "ODP start from cards (S SW 4 SET, PAUSE 7: S SW 2 SET); integer card K " + k_text(f.k) +
            ", MO 1; plotter ink of the whole run (XYAXES at 115-120, TIMEPLOT at 390)";
    fs_.finish(f, run, t);
  }
  if (fs_.made.count("E5")) {
    FigureResult& f = fs_.made["E5"];
    f.ink = {scope_dots(run.m().dac().samples(), 0, e5_end, spec("E5").channel, f.origin_y)};
    render_scope_xy(f.ink[0], f.origin_y, o.out / f.file);
    f.first_cycle = 1, f.last_cycle = e5;
    f.how = "the same run as E1: the storage tube photographed at the " + std::to_string(e5) +
            "th RPM typeout (axes of 416-425 included)";
    fs_.finish(f, run, t);
  }
}

// E3: the start, stroke on the strip chart.
void start_stroke_run(Figures& fs_) {
  const FiguresOptions& o = fs_.o;
  const auto t = Clock::now();
  FigureResult& f = fs_.made["E3"];
  const auto [a, b] = fs_.decks("start-stroke", {{7, 0.1}, {8, 0.5}}, f.k, 1);
  fs_.say("start run: MO 1, K " + k_text(f.k) + ", " + std::to_string(o.start_cycles) + " cycles");
  FigureRun run(fs_.root, fs_.link);
  run.odp_start(a, b, false, o.start_cycles);
  const Strokes ink = plotter_ink(run.m());
  render_paper(ink, o.out / f.file);
  f.ink = to_inches(ink, 10), f.first_cycle = 1, f.last_cycle = run.cycles();
  f.how = "ODP start from cards; integer card K " + k_text(f.k) + ", MO 1; plotter ink of the whole run";
  fs_.finish(f, run, t);
}

// E6-E10: one start with the App. E deck as it is, then §5.1's procedures: the output
// mode changed to 1, and for each set of K the variables changed, the tube erased and
// `record_cycles` cycles stored.
void steady_run(Figures& fs_) {
  const FiguresOptions& o = fs_.o;
  const auto t = Clock::now();
  const auto [a, b] = fs_.decks("steady", {}, spec("E7").k, 2);  // = the App. E deck
  fs_.say("steady-state run: App. E deck (MO 2, K 7 3 3 2 8), " + std::to_string(o.settle_cycles) + " cycles");
  FigureRun run(fs_.root, fs_.link);
  run.odp_start(a, b, false, o.settle_cycles);
  run.change_output_mode(1);
  fs_.say("S SW 1: output mode changed to 1 at cycle " + std::to_string(run.cycles() + 1));
  // The K sets in the memo's order; one erase-and-record for each (E7/E8 and E9/E10
  // are the two traces, channels 4 and 5, of one recording).
  for (const char* group : {"E6", "E7", "E9"}) {
    std::vector<std::string> figs;
    for (const char* n : {"E6", "E7", "E8", "E9", "E10"})
      if (fs_.made.count(n) && fs_.made[n].device == "oscilloscope" &&
          std::equal(std::begin(spec(n).k), std::end(spec(n).k), spec(group).k))
        figs.push_back(n);
    if (figs.empty()) continue;
    run.change_variables(spec(group).k);
    const std::size_t from = run.m().dac().samples().size();  // the tube erased
    const int c0 = run.cycles() + 1;
    run.run_cycles(o.record_cycles);
    const std::size_t to = run.m().dac().samples().size();
    fs_.say("S SW 1, PAUSE 8: K " + k_text(spec(group).k) + ", tube erased, cycles " + std::to_string(c0) + "-" +
            std::to_string(run.cycles()) + " stored");
    for (const std::string& n : figs) {
      FigureResult& f = fs_.made[n];
      f.ink = {scope_dots(run.m().dac().samples(), from, to, spec(n).channel, f.origin_y)};
      render_scope_xy(f.ink[0], f.origin_y, o.out / f.file);
      f.first_cycle = c0, f.last_cycle = run.cycles();
      f.how = "ODP start with the App. E deck (MO 2, K 7 3 3 2 8), " + std::to_string(o.settle_cycles) +
              " cycles; S SW 1, PAUSE 2: change output mode to 1; S SW 1, PAUSE 8: K " + k_text(f.k) +
              "; tube erased, " + std::to_string(o.record_cycles) + " cycles stored, channel " +
              std::to_string(spec(n).channel) + " against channel 6";
      fs_.finish(f, run, t);
    }
  }
}

// E11: steady state on the strip chart, one strip from the left edge.
void steady_strip_run(Figures& fs_) {
  const FiguresOptions& o = fs_.o;
  const auto t = Clock::now();
  FigureResult& f = fs_.made["E11"];
  const auto [a, b] = fs_.decks("steady-strip", {{7, 0.01}, {8, 0.5}}, f.k, 1);
  fs_.say("steady-state strip: MO 1, K " + k_text(f.k) + ", " + std::to_string(o.settle_cycles) + " cycles");
  FigureRun run(fs_.root, fs_.link);
  run.odp_start(a, b, false, o.settle_cycles);
  // TIMEPLOT starts a new strip at the right edge (PENUP, CONPLOT1(0.,W)): channel 1
  // comes back from 10 in to 0. The operator changes the paper during that return and
  // takes it off at the next one.
  const auto& sm = run.m().dac().samples();
  std::size_t seen = sm.size();
  bool armed = false;
  int returns = 0;
  std::size_t first = 0, last = 0;
  int c0 = 0;
  auto look = [&] {
    for (; seen < sm.size(); ++seen) {
      if (sm[seen].channel != 1) continue;
      if (sm[seen].volts > 9.5) armed = true;
      if (armed && sm[seen].volts < 0.5) {
        armed = false;
        const std::size_t n = plotter_ink(run.m()).size();  // pen up: the last strip is ended
        if (++returns == 1) {
          first = n, c0 = run.cycles() + 1;
        } else {
          last = n;
          return false;
        }
      }
    }
    return true;
  };
  run.run_cycles(1000, look);
  if (returns < 2) throw std::runtime_error("E11: the strip chart did not come round twice");
  const Strokes ink = plotter_ink(run.m(), first, last);
  render_paper(ink, o.out / f.file);
  f.ink = to_inches(ink, 10), f.first_cycle = c0, f.last_cycle = run.cycles() + 1;
  f.how = "ODP start from cards; integer card K " + k_text(f.k) + ", MO 1; after " + std::to_string(o.settle_cycles) +
          " cycles the paper changed as the pen returned to the left edge, taken off at its next return (one "
          "10-inch strip)";
  fs_.finish(f, run, t);
}

// E12: an inner-dead-point start (§5.2) with the App. E deck as it is (MO 2, K1 = 7,
// K2 = 3: time and PD on the plotter, channels 1 and 2), until the pen reaches the right
// edge (X = .1 s: SC(7) = X*.5/.05 = 1.0).
void idp_run(Figures& fs_) {
  const FiguresOptions& o = fs_.o;
  const auto t = Clock::now();
  FigureResult& f = fs_.made["E12"];
  const auto [a, b] = fs_.decks("idp", {}, f.k, 2);  // = the App. E deck
  char pd[32];
  std::snprintf(pd, sizeof pd, "%g.", o.idp_pd);
  const std::vector<std::string> entries = {"1,60.,", "2,14.12,", std::string("3,") + pd + ",",
                                            std::string("30,") + pd + ",", "8,.30,"};  // idp-start-entries.op's
  fs_.say(std::string("IDP start: App. E deck (MO 2, K 7 3 3 2 8); at PAUSE 3: PD = PDMAX = ") + pd);
  FigureRun run(fs_.root, fs_.link);
  run.idp_start(a, b, pd);
  const auto& sm = run.m().dac().samples();
  std::size_t seen = sm.size();
  bool edge = false;
  run.run_cycles(o.idp_cycles, [&] {
    for (; seen < sm.size(); ++seen)
      if (sm[seen].channel == 1 && sm[seen].volts >= 9.99) edge = true;
    return !edge;
  });
  const Strokes ink = plotter_ink(run.m());
  render_paper(ink, o.out / f.file);
  f.ink = to_inches(ink, 10), f.first_cycle = 1, f.last_cycle = run.cycles() + (edge ? 1 : 0);
  std::string keyed;
  for (const std::string& e : entries) keyed += (keyed.empty() ? "" : " ") + e;
  f.how = "IDP start (§5.2) from the App. E deck as it is; PAUSE 7: S SW 4 left SET; PAUSE 15: S SW 4 RESET, "
          "S SW 1 SET; at PAUSE 3 the entries " + keyed + " (F1 = 70 from the deck), S SW 1 reset before the "
          "last; plotter ink of the whole run, " + (edge ? "stopped when the pen reached the right edge (X = .1 s)"
                                                          : "stopped at the last RPM typeout");
  fs_.finish(f, run, t);
}

// E2, E4: the typed values of an ODP start with the App. E deck, S SW 2 and 3 SET (the
// dead-point and breakpoint typeouts, as `sds920 reproduce odp`), drawn against the
// engine cycle the way the memo's author plotted them by hand.
void typed_run(Figures& fs_) {
  const FiguresOptions& o = fs_.o;
  const auto t = Clock::now();
  const auto [a, b] = fs_.decks("typed", {}, spec("E4").k, 2);  // = the App. E deck
  fs_.say("typed run: App. E deck (MO 2), S SW 2 and 3 SET, " + std::to_string(o.start_cycles) + " cycles");
  FigureRun run(fs_.root, fs_.link);
  run.odp_start(a, b, true, o.start_cycles);
  std::vector<io::PlotPoint> rpm, wdel, wmean;
  std::istringstream paper(run.session().paper());
  for (std::string line; std::getline(paper, line);) {
    std::istringstream in(line);
    std::vector<double> v;
    std::string w;
    while (in >> w) {
      char* end = nullptr;
      const double d = std::strtod(w.c_str(), &end);
      if (end && *end == 0) v.push_back(d);
    }
    const double cycle = static_cast<double>(rpm.size() + 1);
    if (line.rfind("3/", 0) == 0 && v.size() >= 2) wdel.push_back({cycle, v[0]}), wmean.push_back({cycle, v[1]});
    if (line.find(" RPM") != std::string::npos && !v.empty()) rpm.push_back({cycle, v[0]});
  }
  auto series = [](const std::vector<io::PlotPoint>& p, const char* label, double r, double g, double bl) {
    model::Series s{{}, {}, label, r, g, bl};
    for (const io::PlotPoint& q : p) s.x.push_back(q.x), s.y.push_back(q.y);
    return s;
  };
  for (const char* n : {"E2", "E4"}) {
    if (!fs_.made.count(n)) continue;
    FigureResult& f = fs_.made[n];
    model::Figure fig;
    fig.name = std::string("figure-") + n;
    fig.title = std::string("Figure ") + n + ": " + f.caption + " (typed by the emulated 920)";
    fig.xlabel = "engine cycle";
    if (f.number == "E2") {
      fig.ylabel = "lb/s";
      fig.series = {series(wdel, "W_del (diesel)", 0.1, 0.1, 0.5), series(wmean, "W_mean (nozzle)", 0.7, 0.1, 0.1)};
      f.ink = {wdel, wmean};
    } else {
      fig.ylabel = "RPM";
      fig.series = {series(rpm, "engine speed", 0.1, 0.1, 0.5)};
      f.ink = {rpm};
    }
    if (f.ink[0].empty()) throw std::runtime_error(f.number + ": nothing typed to plot");
    model::write_figure(o.out.string(), fig);
    f.first_cycle = 1, f.last_cycle = run.cycles();
    f.how = "ODP start with the App. E deck (MO 2); PAUSE 7: S SW 2 and S SW 3 SET; the typewriter's " +
            std::string(f.number == "E2" ? "\"3/\" lines (W_del, W_mean)" : "\"nnnn RPM\" lines") +
            " plotted against the engine cycle (model/plots.h)";
    fs_.finish(f, run, t);
  }
}

// figures.md: one line per figure of memo App. E.
std::string figures_md(const FiguresOptions& o, const std::vector<FigureResult>& figures, double host_s) {
  std::ostringstream md;
  md << "# Memo Appendix E figures from the emulated SDS 920\n\n"
     << "Made by `sds920 figures` (listings/figures.h; docs/FIGURES.md). One line per figure: number, memo "
        "caption, what the emulated run plotted (output mode, K1..K5, cycles, scale).\n\n";
  for (const FigureResult& f : figures) {
    md << "* **" << f.number << "** — " << f.caption << " — ";
    if (!f.made) {
      md << "not made: " << f.why_not << ".\n";
      continue;
    }
    md << "`" << f.file << "` (annotated: `" << f.annotated << "`), " << f.device << "; MO " << f.mo << ", K1..K5 " << k_text(f.k) << " ("
       << variable(f.k[0]) << ", " << variable(f.k[1]) << ", " << variable(f.k[2]) << ", " << variable(f.k[3])
       << ", " << variable(f.k[4]) << "); engine cycles " << f.first_cycle << "-" << f.last_cycle << "; " << f.scale
       << "; " << f.how << "; 920 time " << static_cast<long>(f.emulated_s) << " s, host " << std::fixed
       << std::setprecision(1) << f.host_s << std::defaultfloat << " s for the run so far.\n";
  }
  md << "\nHost time for all of them: " << std::fixed << std::setprecision(1) << host_s << " s (start_cycles "
     << o.start_cycles << ", settle_cycles " << o.settle_cycles << ", record_cycles " << o.record_cycles << ").\n";
  return md.str();
}

}  // namespace

std::vector<std::string> figure_numbers() {
  std::vector<std::string> v;
  for (const Spec& s : kSpecs) v.push_back(s.number);
  return v;
}

std::vector<FigureLegend> figure_legends() {
  std::vector<FigureLegend> v;
  for (const Spec& s : kSpecs) v.push_back(legend(s));
  return v;
}

FiguresResult make_figures(const FiguresOptions& o) {
  FiguresResult r;
  const auto t0 = Clock::now();
  try {
    std::set<std::string> wanted;
    const std::vector<std::string> all = figure_numbers();
    for (const std::string& n : o.only) {
      const std::string u = text::upper(n);
      if (std::find(all.begin(), all.end(), u) == all.end())
        throw std::invalid_argument("unknown figure " + n + " (the memo has E1 to E12)");
      wanted.insert(u);
    }
    if (wanted.empty()) wanted.insert(all.begin(), all.end());
    if (o.out.empty()) throw std::invalid_argument("no output directory");
    if (o.start_cycles < 1 || o.settle_cycles < 1 || o.record_cycles < 1)
      throw std::invalid_argument("cycle counts must be at least 1");
    Figures fs_(o, o.root.empty() ? fs::path(".") : o.root);
    std::error_code ec;
    fs::create_directories(o.out / "decks", ec);
    if (ec) throw std::runtime_error(o.out.string() + ": cannot make the folder (" + ec.message() + ")");

    std::set<Run> runs;
    for (const Spec& s : kSpecs) {
      if (!wanted.count(s.number)) continue;
      FigureResult f;
      f.number = s.number, f.caption = s.caption;
      if (s.run == Run::None) {
        f.why_not = s.why_not;
      } else {
        f.file = std::string("figure-") + s.number + ".png";
        f.device = s.device, f.mo = s.mo, f.scale = s.scale;
        std::copy(std::begin(s.k), std::end(s.k), f.k);
        f.x_per_inch = s.x_per_inch, f.y_per_inch = s.y_per_inch, f.origin_y = s.origin_y;
        runs.insert(s.run);
      }
      fs_.made[s.number] = f;
    }
    // The memo's program as the map of App. D lists it (session.h), and its decks.
    if (!runs.empty()) {
      fs_.link = build_memo_program(fs_.root);
      fs_.say("program built (memo App. D map)");
    }
    const fs::path data = fs_.root / "listings" / "data";
    fs_.scale0 = read_cards(data / "scale-factors.dat");
    fs_.params0 = read_cards(data / "appendix-e.dat");

    if (runs.count(Run::Start)) start_run(fs_);
    if (runs.count(Run::StartStroke)) start_stroke_run(fs_);
    if (runs.count(Run::Steady)) steady_run(fs_);
    if (runs.count(Run::SteadyStrip)) steady_strip_run(fs_);
    if (runs.count(Run::Idp)) idp_run(fs_);
    if (runs.count(Run::Typed)) typed_run(fs_);

    for (const std::string& n : all)
      if (fs_.made.count(n)) r.figures.push_back(fs_.made[n]);
    write_text(o.out / "figures.md", figures_md(o, r.figures, std::chrono::duration<double>(Clock::now() - t0).count()));
    r.ok = true;
  } catch (const std::exception& e) {
    r.message = e.what();
  }
  r.host_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace sds::listings
