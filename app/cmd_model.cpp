// cmd_model.cpp — `sds920 model ...`: the native model of the free-piston gasifier.
//
//   sds920 model odp --cycles 400 --csv out.csv          # ODP start (memo §5.1), per-cycle CSV
//   sds920 model idp --typeouts                          # the Appendix E procedure, as typed
//   sds920 model odp --integrator adaptive --plots figs  # DP45 with events; Figures E1-E10
//   sds920 model compare --cycles 400 --csv err.csv      # memo method's error per cycle
//   sds920 model compare --float39                       # 39-bit arithmetic minus double
//   sds920 model appendix-f                              # the Appendix F test case
//   sds920 model limit --transient 400                   # the limit cycle by Newton shooting
//   sds920 model sweep --param F1=60:80:5 --param PBREF=50:70:3 --csv s.csv --plots s
//   sds920 model sweep --param F1=60:80:3 --emulated 2     # and 2 points on the emulated 920
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "listings/reproduce.h"
#include "model/analysis.h"
#include "model/appendix_f.h"
#include "model/csv.h"
#include "model/limit_cycle.h"
#include "model/number39.h"
#include "model/plots.h"
#include "model/run.h"
#include "model/sweep.h"

namespace sds::app {
namespace {

struct ModelArgs {
  int cycles = 0;  // 0: 400 for odp, 1 for idp
  std::string deck;  // default: model/data/appendix-e.deck of the data root
  double weight = 0;
  std::string csv, plots, integrator = "pmc";
  bool typeouts = false, float39 = false;
};

void add_common(CLI::App* c, ModelArgs& a) {
  c->add_option("--cycles", a.cycles, "engine cycles to run")->check(CLI::Range(1, 1000000));
  c->add_option("--deck", a.deck, "parameter deck (statement 105's layout; default: model/data/appendix-e.deck)");
  c->add_option("--weight", a.weight, "piston weight W in lb (overrides the deck)")->check(CLI::PositiveNumber);
  c->add_option("--csv", a.csv, "write the per-cycle values to this CSV file");
}

// Writes `path` through `write`; a directory, a path that cannot be created or a full
// disk (/dev/full) throws ModelError naming the file, never a truncated file taken for
// success.
template <class F>
void write_csv(const std::string& path, F write, const char* what = "the CSV file") {
  const auto fail = [&](const char* why) {
    throw sds::model::ModelError(path + ": cannot write " + what + " (" + why + ")");
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail("it is a directory");
  errno = 0;
  std::ofstream f(path);
  if (!f) fail(errno ? std::strerror(errno) : "cannot create it");
  write(f);
  errno = 0;
  f.close();
  if (!f) fail(errno ? std::strerror(errno) : "write failed");
}

std::string deck_file(const ModelArgs& a) {
  return a.deck.empty() ? (data_root() / "model" / "data" / "appendix-e.deck").string() : a.deck;
}

int run_start(const ModelArgs& a, bool idp) {
  using namespace sds::model;
  Deck deck = read_deck_file(deck_file(a));
  if (a.weight > 0) deck.W = a.weight;
  RunOptions o;
  o.cycles = a.cycles ? a.cycles : (idp ? 1 : 400);
  // `idp` is the memo's typed procedure: it always types (switches 2 and 3 set).
  const bool typeouts = a.typeouts || idp;
  o.typeouts = typeouts;
  o.echo = typeouts ? &std::cout : nullptr;
  o.integrator = a.integrator == "adaptive" ? Integrator::kAdaptive : Integrator::kPmc;
  Trace trace;
  // The figures keep every integration step (some 65 kB a cycle): bounded (docs/LIMITS.md).
  constexpr int kMaxPlotCycles = 2000;
  if (!a.plots.empty() && o.cycles > kMaxPlotCycles)
    throw ModelError("--plots draws at most " + std::to_string(kMaxPlotCycles) +
                     " cycles (the limit kMaxPlotCycles, docs/LIMITS.md); --cycles " + std::to_string(o.cycles));
  if (!a.plots.empty()) o.on_step = trace.recorder();
  auto t0 = std::chrono::steady_clock::now();
  RunResult r;
  if (a.float39) {
    if (o.integrator != Integrator::kPmc) throw ModelError("model: --float39 runs the memo's method (--integrator pmc)");
    r = idp ? run_idp_start<sds::fortran::Real39>(deck, o) : run_odp_start<sds::fortran::Real39>(deck, o);
  } else {
    r = idp ? run_idp_start<double>(deck, o) : run_odp_start<double>(deck, o);
  }
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.csv.empty()) {
    write_csv(a.csv, [&](std::ostream& f) { write_cycles_csv(f, r.cycles); });
  }
  if (!a.plots.empty()) {
    auto files = write_figures(a.plots, r.cycles, trace, idp);
    std::fprintf(stderr, "wrote %zu picture files in %s\n", files.size(), a.plots.c_str());
  }
  if (!typeouts) {
    std::printf("%-6s %9s %9s %9s %9s %9s %9s %9s\n", "cycle", "y_idp", "y_odp", "rpm", "pdel", "tnew", "ghp", "pb_odp");
    size_t n = r.cycles.size();
    for (size_t i = n > 5 ? n - 5 : 0; i < n; ++i) {
      const auto& c = r.cycles[i];
      std::printf("%-6d %9.4f %9.4f %9.1f %9.3f %9.2f %9.3f %9.3f\n", c.cycle, c.y_idp, c.y_odp, c.rpm, c.pdel, c.tnew,
                  c.ghp, c.pb_odp);
    }
  }
  std::fprintf(stderr, "%zu cycles, %ld integration steps, %.3f s (%.0f cycles/s)\n", r.cycles.size(), r.steps, secs,
               secs > 0 ? r.cycles.size() / secs : 0.0);
  return 0;
}


// ---- model limit ---------------------------------------------------------------------

struct LimitArgs {
  std::string deck;  // default: model/data/appendix-e.deck of the data root
  double weight = 0;
  std::string integrator = "pmc", csv;
  int warmup = 5, transient = 0;
  bool section_only = false;
};

std::string multiplier_text(const std::complex<double>& m) {
  char buf[64];
  if (std::fabs(m.imag()) < 5e-7) std::snprintf(buf, sizeof buf, "%.6f", m.real());
  else std::snprintf(buf, sizeof buf, "%.6f%+.6fi", m.real(), m.imag());
  return buf;
}

sds::model::LimitCycleOptions limit_options(const std::string& integrator, int warmup, bool section_only) {
  sds::model::LimitCycleOptions o;
  o.integrator = integrator == "adaptive" ? sds::model::Integrator::kAdaptive : sds::model::Integrator::kPmc;
  o.warmup_cycles = warmup;
  o.program_map = !section_only;
  return o;
}

int run_limit(const LimitArgs& a) {
  using namespace sds::model;
  Deck deck = read_deck_file(a.deck.empty() ? (data_root() / "model" / "data" / "appendix-e.deck").string() : a.deck);
  if (a.weight > 0) deck.W = a.weight;
  SweepOptions so;
  so.limit = limit_options(a.integrator, a.warmup, a.section_only);
  SweepPoint pt = run_point(deck, so);
  if (!pt.ok) throw ModelError(pt.error);
  const LimitCycle& lc = pt.limit;
  const CycleRecord& c = lc.cycle;
  const bool pmc = so.limit.integrator == Integrator::kPmc;
  std::printf("limit cycle, %s, %s (W = %s lb, F1 = %s, PBREF = %s psi, H = %s s)\n",
              pmc ? "the memo's method (PMC)" : "adaptive DP45", deck.source.c_str(), csv_double(deck.W).c_str(),
              csv_double(deck.C[27]).c_str(), csv_double(deck.C[12]).c_str(), csv_double(deck.C[26]).c_str());
  std::printf("  fixed point of the %s: %s, residual %.1e\n",
              lc.map == CycleMap::Kind::kProgram ? "program's own cycle map (where its ODP start ends)" : "section map",
              lc.message.c_str(), lc.residual);
  std::printf("  RPM    %-22s (60/PERIOD, PERIOD = %s s)\n", csv_double(c.rpm).c_str(), csv_double(c.period).c_str());
  std::printf("  PDEL   %-22s psi\n", csv_double(c.pdel).c_str());
  std::printf("  TDEL   %-22s K (TNEW %s K)\n", csv_double(c.tdel).c_str(), csv_double(c.tnew).c_str());
  std::printf("  GHP    %-22s hp\n", csv_double(c.ghp).c_str());
  std::printf("  SFC    %-22s lb/(hp h)\n", csv_double(c.sfc).c_str());
  std::printf("  IDP    y = %s in\n", csv_double(c.y_idp).c_str());
  std::printf("  ODP    y = %s in, PB = %s psi\n", csv_double(c.y_odp).c_str(), csv_double(c.pb_odp).c_str());
  std::printf("  Floquet multipliers:");
  for (const auto& m : lc.multipliers) std::printf(" %s", multiplier_text(m).c_str());
  std::printf("\n  spectral radius %.6f: %s\n", lc.spectral_radius, lc.spectral_radius < 1 ? "stable" : "unstable");
  if (pmc && lc.map == CycleMap::Kind::kProgram)
    std::printf("  section map's fixed point: RPM %s, PDEL %s psi, TNEW %s K (residual %.1e)\n",
                csv_double(lc.section_cycle.rpm).c_str(), csv_double(lc.section_cycle.pdel).c_str(),
                csv_double(lc.section_cycle.tnew).c_str(), lc.section_residual);
  std::printf("  %ld cycle evaluations (warm-up %d), %.1f ms\n", lc.evaluations, lc.warmup, pt.seconds * 1e3);
  if (a.transient > 0) {
    // The ODP start beside it: its last cycle and how far that still is from the start's
    // own limit, estimated from its last k = 100 cycles (fewer for a short start) as a
    // geometric tail with the slowest multiplier mu: max_j |x(N) - x(j)| mu^k / (1 - mu^k)
    // (tests/model/limit_cycle_test.cpp says why this window).
    RunOptions ro;
    ro.cycles = a.transient;
    ro.integrator = so.limit.integrator;
    ro.tolerance = so.limit.tolerance;
    const auto t0 = std::chrono::steady_clock::now();
    auto r = run_odp_start<double>(deck, ro);
    const double ts = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const size_t n = r.cycles.size(), k = std::min<size_t>(100, n / 4 ? n / 4 : 1);
    const CycleRecord& t = r.cycles.back();
    const double mu = lc.spectral_radius, muk = std::pow(mu, static_cast<double>(k));
    const double tail = mu < 1 ? muk / (1 - muk) : NAN;
    std::printf("\n%d-cycle ODP start, last cycle against the limit cycle (its convergence: how much it still "
                "moves over its last %zu cycles x %.3f)\n", a.transient, k, tail);
    std::printf("  %-6s %-22s %-22s %-12s %-12s\n", "", "start, last cycle", "limit cycle", "difference", "convergence");
    auto row = [&](const char* name, double CycleRecord::*field) {
      const double x = t.*field, l = c.*field;
      double moves = 0;
      for (size_t j = n - 1 - k; j < n - 1; ++j) moves = std::max(moves, std::fabs(x - r.cycles[j].*field));
      std::printf("  %-6s %-22s %-22s %-12.3e %-12.3e\n", name, csv_double(x).c_str(), csv_double(l).c_str(), x - l,
                  moves * tail);
    };
    row("RPM", &CycleRecord::rpm);
    row("PDEL", &CycleRecord::pdel);
    row("TDEL", &CycleRecord::tdel);
    row("TNEW", &CycleRecord::tnew);
    row("GHP", &CycleRecord::ghp);
    row("SFC", &CycleRecord::sfc);
    row("y_idp", &CycleRecord::y_idp);
    row("y_odp", &CycleRecord::y_odp);
    row("pb_odp", &CycleRecord::pb_odp);
    std::printf("  time: limit cycle %.1f ms (%ld cycles), %d-cycle start %.1f ms: %.0f %%\n", pt.seconds * 1e3,
                lc.evaluations, a.transient, ts * 1e3, 100 * pt.seconds / ts);
  }
  if (!a.csv.empty()) {
    SweepResult r;
    r.integrator = so.limit.integrator;
    r.points.push_back(pt);
    write_csv(a.csv, [&](std::ostream& f) { write_sweep_csv(f, r); });
  }
  return lc.converged ? 0 : 2;
}

// ---- model sweep ---------------------------------------------------------------------

struct SweepArgs {
  std::string deck;  // default: model/data/appendix-e.deck of the data root
  double weight = 0;
  std::vector<std::string> params;
  std::string integrator = "pmc", csv = "sweep.csv", plots;
  int cycles = 0, threads = 0, warmup = 5;
  int emulated = 0, emulated_cycles = 40;
  bool section_only = false, quiet = false;
};

// ---- model sweep --emulated: grid points on the emulated 920 -------------------------
// The app layer, so that the model library needs neither emulator nor listings: each
// sampled point's parameters become a card deck for `reproduce odp` (listings/reproduce.h),
// whose typed RPM, ODP stroke and bounce pressure are compared with the native model's
// ODP start over the same cycles (in the 920's 39-bit arithmetic, fortran/float39.h) and
// with the point's limit cycle.

// A card field for F12.6 (statement 505) with the decimal point punched: as many decimals
// as fit in 12 columns.
std::string card_field(double v) {
  char buf[64];
  for (int d = 10; d >= 1; --d) {
    const int n = std::snprintf(buf, sizeof buf, "%.*f", d, v);
    if (n <= 11) return std::string(static_cast<size_t>(12 - n), ' ') + buf;  // a blank between fields
  }
  std::snprintf(buf, sizeof buf, "%12.5E", v);
  return buf;
}

// The 9 cards of statement 105 for `deck`: its 8 (FORMAT 505) and the ninth (K1-K5, MO,
// NUM, NC, N1, N2, J1) of listings/data/appendix-e.dat.
std::string emulated_cards(const sds::model::Deck& d) {
  std::ifstream f(data_root() / "listings" / "data" / "appendix-e.dat");
  std::string line, ninth;
  for (int n = 0; n < 9 && std::getline(f, line); ++n) ninth = line;
  if (ninth.empty()) throw sds::model::ModelError("listings/data/appendix-e.dat: cannot read its ninth card");
  const std::vector<std::vector<double>> cards = {
      {d.C[12]},
      {d.C[15], d.C[16], d.C[17], d.C[18], d.C[19], d.C[20]},
      {d.C[21], d.C[22], d.C[23], d.C[24], d.C[25]},
      {d.C[26], d.C[27], d.C[28], d.C[29], d.C[30], d.C[31]},
      {d.C[32], d.C[33], d.C[34], d.C[35]},
      {d.AB, d.AC, d.AD, d.CYB, d.CYC, d.CYD},
      {d.W, d.YOML, d.VREC},
      {d.XK1, d.XK2, d.XK4, d.XK5}};
  std::string text;
  for (const auto& c : cards) {
    for (double v : c) text += card_field(v);
    text += "\n";
  }
  return text + ninth + "\n";
}

struct EmulatedPoint {
  size_t index;
  bool ok = false;
  std::string error;
  int cycles = 0;
  long mm_920 = 0, mm_model = 0;
  double y_920 = NAN, y_model = NAN, pb_920 = NAN, pb_model = NAN, host_s = 0;
};

// Runs `n` points of the sweep, evenly spread over its grid, one after the other.
std::vector<EmulatedPoint> run_emulated(const sds::model::SweepResult& r, int n, int cycles, const std::string& dir) {
  using namespace sds::model;
  std::vector<size_t> pick;
  const size_t total = r.points.size();
  const size_t want = std::min<size_t>(static_cast<size_t>(n), total);
  for (size_t i = 0; i < want; ++i) pick.push_back(want == 1 ? total / 2 : (i * (total - 1) + (want - 1) / 2) / (want - 1));
  std::vector<EmulatedPoint> out;
  std::filesystem::create_directories(dir);
  for (size_t k : pick) {
    EmulatedPoint e;
    e.index = k;
    const Deck& d = r.points[k].deck;
    const std::string cards = (std::filesystem::path(dir) / ("point-" + std::to_string(k) + ".dat")).string();
    {
      write_csv(cards, [&](std::ostream& f) { f << emulated_cards(d); }, "the deck");
    }
    sds::listings::ReproduceOptions o;
    o.mode = "odp";
    o.cycles = cycles;
    o.root = data_root();
    o.deck = cards;
    std::fprintf(stderr, "emulated 920: point %zu of the grid (%s), %d cycles ...", k, cards.c_str(), cycles);
    const sds::listings::ReproduceResult rr = sds::listings::reproduce(o);
    e.host_s = rr.host_s;
    std::fprintf(stderr, " %.1f s\n", rr.host_s);
    if (!rr.ok || rr.cycles.empty()) {
      e.error = rr.ok ? "no RPM typed" : rr.message;
      out.push_back(e);
      continue;
    }
    const sds::listings::CycleTime& c = rr.cycles.back();
    e.cycles = c.cycle;
    e.mm_920 = c.rpm;
    e.y_920 = c.y_odp;
    e.pb_920 = c.pb_odp;
    RunOptions ro;
    ro.cycles = c.cycle;
    try {
      const CycleRecord m = run_odp_start<sds::fortran::Real39>(d, ro).cycles.back();
      e.mm_model = m.mm;
      e.y_model = m.y_odp;
      e.pb_model = m.pb_odp;
      e.ok = true;
    } catch (const std::exception& ex) {
      e.error = std::string("native model: ") + ex.what();
    }
    out.push_back(e);
  }
  return out;
}

void write_emulated_csv(std::ostream& f, const sds::model::SweepResult& r, const std::vector<EmulatedPoint>& pts) {
  using namespace sds::model;
  CsvRow h;
  for (const auto& p : r.params) h << p.name;
  for (const char* c : {"ok", "status", "cycles", "model_arithmetic", "rpm_920", "rpm_model", "y_odp_920", "y_odp_model",
                        "pb_odp_920", "pb_odp_model", "rpm_limit", "y_odp_limit", "pb_odp_limit", "host_seconds"})
    h << c;
  f << h.str() << "\n";
  const char* arithmetic = "float39";
  for (const EmulatedPoint& e : pts) {
    CsvRow row;
    const SweepPoint& p = r.points[e.index];
    for (double v : p.values) row << v;
    row << e.ok << (e.ok ? std::string("ok") : "error: " + e.error) << e.cycles << arithmetic << e.mm_920 << e.mm_model
        << e.y_920 << e.y_model << e.pb_920 << e.pb_model << (p.ok ? p.cycle.rpm : NAN) << (p.ok ? p.cycle.y_odp : NAN)
        << (p.ok ? p.cycle.pb_odp : NAN) << e.host_s;
    f << row.str() << "\n";
  }
}

// A progress bar on stderr, drawn only when stderr is a terminal.
struct ProgressBar {
  bool on = isatty(2) != 0;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  void operator()(size_t done, size_t total) const {
    if (!on) return;
    const int width = 40, filled = static_cast<int>(width * done / std::max<size_t>(total, 1));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "\r[%s%s] %zu/%zu points, %.1f s", std::string(static_cast<size_t>(filled), '#').c_str(),
                 std::string(static_cast<size_t>(width - filled), '.').c_str(), done, total, s);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }
};

int run_sweep_command(const SweepArgs& a) {
  using namespace sds::model;
  Deck deck = read_deck_file(a.deck.empty() ? (data_root() / "model" / "data" / "appendix-e.deck").string() : a.deck);
  if (a.weight > 0) deck.W = a.weight;
  SweepOptions so;
  for (const auto& p : a.params) so.params.push_back(parse_sweep_param(p));
  so.limit = limit_options(a.integrator, a.warmup, a.section_only);
  so.cycles = a.cycles;
  so.threads = a.threads;
  ProgressBar bar;
  if (!a.quiet) so.progress = [&bar](size_t d, size_t t) { bar(d, t); };
  SweepResult r = run_sweep(deck, so);
  {
    write_csv(a.csv, [&](std::ostream& f) { write_sweep_csv(f, r); });
  }
  if (a.emulated > 0) {
    const std::filesystem::path csv(a.csv);
    const std::string stem = (csv.parent_path() / csv.stem()).string();
    auto pts = run_emulated(r, a.emulated, a.emulated_cycles, stem + "-emulated-decks");
    {
      write_csv(stem + "-emulated.csv", [&](std::ostream& f) { write_emulated_csv(f, r, pts); });
    }
    // The largest differences, emulated 920 minus native model at the same cycle, and
    // emulated 920 minus the limit cycle (which adds how far the start still is from it).
    long d_mm = 0;
    double d_y = 0, d_pb = 0, l_rpm = 0, l_y = 0, l_pb = 0;
    size_t ran = 0;
    for (const auto& e : pts) {
      if (!e.ok) continue;
      ++ran;
      const CycleRecord& lc = r.points[e.index].cycle;
      d_mm = std::max(d_mm, std::labs(e.mm_920 - e.mm_model));
      d_y = std::max(d_y, std::fabs(e.y_920 - e.y_model));
      d_pb = std::max(d_pb, std::fabs(e.pb_920 - e.pb_model));
      if (r.points[e.index].ok) {
        l_rpm = std::max(l_rpm, std::fabs(e.mm_920 - lc.rpm));
        l_y = std::max(l_y, std::fabs(e.y_920 - lc.y_odp));
        l_pb = std::max(l_pb, std::fabs(e.pb_920 - lc.pb_odp));
      }
    }
    std::printf("emulated 920, %zu of %zu sampled points ran %d cycles (%s-emulated.csv):\n", ran, pts.size(),
                a.emulated_cycles, stem.c_str());
    std::printf("  largest |920 - native model| at the same cycle: RPM (typed) %ld, ODP y %.4g in, PB %.4g psi\n",
                d_mm, d_y, d_pb);
    std::printf("  largest |920 - limit cycle|: RPM %.4g, ODP y %.4g in, PB %.4g psi\n", l_rpm, l_y, l_pb);
  }
  size_t failed = 0, unconverged = 0;
  for (const auto& p : r.points) {
    if (!p.ok) ++failed;
    else if (r.cycles == 0 && !p.limit.converged) ++unconverged;
  }
  std::fprintf(stderr, "%zu points on %d thread%s in %.2f s; wrote %s", r.points.size(), r.threads,
               r.threads == 1 ? "" : "s", r.wall_seconds, a.csv.c_str());
  if (!a.plots.empty()) {
    auto files = write_sweep_plots(a.plots, r);
    std::fprintf(stderr, " and %zu picture files in %s", files.size(), a.plots.c_str());
  }
  std::fprintf(stderr, "\n");
  if (failed || unconverged)
    std::fprintf(stderr, "%zu points failed, %zu did not converge (see the status column)\n", failed, unconverged);
  return 0;
}

}  // namespace

void add_model_command(CLI::App& app) {
  auto* model = app.add_subcommand("model", "Native C++ model of the free-piston gasifier (memo §3, App. B, C, E, F)");
  model->require_subcommand(1);
  static ModelArgs odp_a, idp_a, cmp_a;
  for (auto [name, help, args, idp] : {std::tuple{"odp", "start at the outer dead point (memo §5.1)", &odp_a, false},
                                       std::tuple{"idp", "the Appendix E inner-dead-point start, with its typeouts", &idp_a, true}}) {
    auto* c = model->add_subcommand(name, help);
    add_common(c, *args);
    c->add_flag("--typeouts", args->typeouts, "type what the program types with switches 2 and 3 set");
    c->add_option("--integrator", args->integrator, "pmc (the memo's INTRKPMC) or adaptive (DP45 with events)")
        ->check(CLI::IsMember({"pmc", "adaptive"}));
    c->add_option("--plots", args->plots, "write the memo's figures (PNG and SVG) into this directory");
    c->add_flag("--float39", args->float39, "run in the SDS 39-bit arithmetic (fortran/float39.h)");
    ModelArgs* ap = args;
    bool is_idp = idp;
    c->callback([ap, is_idp] {
      try {
        exit_status() = run_start(*ap, is_idp);
      } catch (const std::exception& e) {
        std::cerr << "sds920 model: " << e.what() << "\n";
        exit_status() = 1;
      }
    });
  }
  auto* cmp = model->add_subcommand("compare", "the memo method's error per cycle against the adaptive integrator");
  add_common(cmp, cmp_a);
  cmp->add_flag("--float39", cmp_a.float39, "instead: the SDS 39-bit arithmetic against double, cycle by cycle");
  cmp->callback([] {
    try {
      using namespace sds::model;
      Deck deck = read_deck_file(deck_file(cmp_a));
      if (cmp_a.weight > 0) deck.W = cmp_a.weight;
      const int n = cmp_a.cycles ? cmp_a.cycles : 400;
      auto e = cmp_a.float39 ? float39_difference_per_cycle(deck, n) : pmc_error_per_cycle(deck, n);
      if (!cmp_a.csv.empty()) {
        write_csv(cmp_a.csv, [&](std::ostream& f) { write_errors_csv(f, e); });
      } else {
        write_errors_csv(std::cout, e);
      }
      exit_status() = 0;
    } catch (const std::exception& ex) {
      std::cerr << "sds920 model: " << ex.what() << "\n";
      exit_status() = 1;
    }
  });
  static int f_cycles = 5;
  static bool f_halve = false;
  auto* af = model->add_subcommand("appendix-f", "the Appendix F double-acting piston test case");
  af->add_option("--cycles", f_cycles, "cycles per step size")->check(CLI::Range(1, 10000));
  af->add_flag("--halve", f_halve, "halve the step while the pressure is >= 600 psi (the program's VS rule)");
  af->callback([] {
    try {
      using namespace sds::model;
      AppendixF f;
      std::printf("Appendix F: CL=%.3f in, P0=%.1f psi, Pdmax=%.1f psi, gamma=%.2f, A=%.3f in2, W=%.2f lb\n", f.CL, f.P0,
                  f.Pdmax, f.gamma, f.A, f.W);
      std::printf("analytic y_IDP (F2) = %.6f in, initial speed (F3) = %.4f in/s\n", f.y_idp(), f.v0());
      std::printf("%10s %6s %8s %14s %14s %12s %12s\n", "H", "cycle", "steps", "typed_err", "vertex_err", "pmax", "centre_v");
      for (double h : {1e-4, 5e-5, 2.5e-5, 1.25e-5}) {
        auto r = run_appendix_f(f, h, f_cycles, f_halve);
        for (const auto& c : r.cycles)
          std::printf("%10.2e %6d %8ld %14.3e %14.3e %12.3f %12s\n", h, c.cycle, r.steps, c.typed_error, c.vertex_error,
                      c.pmax, c.centre_speed > 0 ? std::to_string(c.centre_speed).c_str() : "-");
      }
      exit_status() = 0;
    } catch (const std::exception& ex) {
      std::cerr << "sds920 model: " << ex.what() << "\n";
      exit_status() = 1;
    }
  });

  static LimitArgs lim;
  auto* limit = model->add_subcommand("limit", "the limit cycle: Newton on the cycle map's fixed point (docs/MODEL.md)");
  limit->add_option("--deck", lim.deck, "parameter deck (statement 105's layout)");
  limit->add_option("--weight", lim.weight, "piston weight W in lb (overrides the deck)")->check(CLI::PositiveNumber);
  limit->add_option("--integrator", lim.integrator, "pmc (the memo's INTRKPMC) or adaptive (DP45 with events)")
      ->check(CLI::IsMember({"pmc", "adaptive"}));
  limit->add_option("--warmup", lim.warmup, "cycles of the ODP start before Newton")->check(CLI::Range(1, 10000));
  limit->add_flag("--section-only", lim.section_only, "PMC: the section map's fixed point only (no stage 2)");
  limit->add_option("--transient", lim.transient, "also run an N-cycle ODP start and compare its last cycle")
      ->check(CLI::Range(2, 1000000));
  limit->add_option("--csv", lim.csv, "write the result as a one-row sweep CSV");
  limit->callback([] {
    try {
      exit_status() = run_limit(lim);
    } catch (const std::exception& e) {
      std::cerr << "sds920 model limit: " << e.what() << "\n";
      exit_status() = 1;
    }
  });
  static SweepArgs sw;
  auto* sweep = model->add_subcommand("sweep", "the limit cycle over a parameter grid, on all cores (docs/MODEL.md)");
  sweep->add_option("--param", sw.params, "NAME=FROM:TO:STEPS (F1, PBREF, W, H, ...; repeat for a grid)")->required();
  sweep->add_option("--deck", sw.deck, "parameter deck (statement 105's layout)");
  sweep->add_option("--weight", sw.weight, "piston weight W in lb (overrides the deck)")->check(CLI::PositiveNumber);
  sweep->add_option("--integrator", sw.integrator, "pmc (the memo's INTRKPMC) or adaptive (DP45 with events)")
      ->check(CLI::IsMember({"pmc", "adaptive"}));
  sweep->add_option("--cycles", sw.cycles, "instead of the limit cycle: the last cycle of an N-cycle ODP start")
      ->check(CLI::Range(2, 1000000));
  sweep->add_option("--warmup", sw.warmup, "cycles of the ODP start before Newton")->check(CLI::Range(1, 10000));
  sweep->add_flag("--section-only", sw.section_only, "PMC: the section map's fixed point only (no stage 2)");
  sweep->add_option("--threads", sw.threads, "worker threads (default: all cores)")->check(CLI::Range(1, 1024));
  sweep->add_option("--csv", sw.csv, "the CSV file to write")->capture_default_str();
  sweep->add_option("--plots", sw.plots, "write RPM, GHP, PDEL, SFC, TDEL, ODP against the first parameter (PNG, SVG)");
  sweep->add_flag("--quiet", sw.quiet, "no progress bar");
  sweep->add_option("--emulated", sw.emulated, "also run N points of the grid on the emulated 920 (reproduce odp)")
      ->check(CLI::Range(1, 100000));
  sweep->add_option("--emulated-cycles", sw.emulated_cycles, "engine cycles of each emulated run")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sweep->callback([] {
    try {
      exit_status() = run_sweep_command(sw);
    } catch (const std::exception& e) {
      std::cerr << "sds920 model sweep: " << e.what() << "\n";
      exit_status() = 1;
    }
  });
}

}  // namespace sds::app
