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
//
// Known inaccuracies: --float39 needs fortran/float39.h (the 39-bit twin) in the build.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/commands.h"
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
  std::string deck = SDS_SOURCE_DIR "/model/data/appendix-e.deck";
  double weight = 0;
  std::string csv, plots, integrator = "pmc";
  bool typeouts = false, float39 = false;
};

void add_common(CLI::App* c, ModelArgs& a) {
  c->add_option("--cycles", a.cycles, "engine cycles to run")->check(CLI::Range(1, 1000000));
  c->add_option("--deck", a.deck, "parameter deck (statement 105's layout)");
  c->add_option("--weight", a.weight, "piston weight W in lb (overrides the deck)")->check(CLI::PositiveNumber);
  c->add_option("--csv", a.csv, "write the per-cycle values to this CSV file");
}

int run_start(const ModelArgs& a, bool idp) {
  using namespace sds::model;
  Deck deck = read_deck_file(a.deck);
  if (a.weight > 0) deck.W = a.weight;
  RunOptions o;
  o.cycles = a.cycles ? a.cycles : (idp ? 1 : 400);
  // `idp` is the memo's typed procedure: it always types (switches 2 and 3 set).
  const bool typeouts = a.typeouts || idp;
  o.typeouts = typeouts;
  o.echo = typeouts ? &std::cout : nullptr;
  o.integrator = a.integrator == "adaptive" ? Integrator::kAdaptive : Integrator::kPmc;
  Trace trace;
  if (!a.plots.empty()) o.on_step = trace.recorder();
  auto t0 = std::chrono::steady_clock::now();
  RunResult r;
  if (a.float39) {
#if defined(SDS_MODEL_HAVE_FLOAT39) && SDS_MODEL_HAVE_FLOAT39
    if (o.integrator != Integrator::kPmc) throw ModelError("model: --float39 runs the memo's method (--integrator pmc)");
    r = idp ? run_idp_start<sds::fortran::Real39>(deck, o) : run_odp_start<sds::fortran::Real39>(deck, o);
#else
    throw ModelError("model: --float39: this build has no fortran/float39.h");
#endif
  } else {
    r = idp ? run_idp_start<double>(deck, o) : run_odp_start<double>(deck, o);
  }
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.csv.empty()) {
    std::ofstream f(a.csv);
    if (!f) throw ModelError(a.csv + ": cannot write the CSV file");
    write_cycles_csv(f, r.cycles);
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
  std::string deck = SDS_SOURCE_DIR "/model/data/appendix-e.deck";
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
  Deck deck = read_deck_file(a.deck);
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
    std::ofstream f(a.csv);
    if (!f) throw ModelError(a.csv + ": cannot write the CSV file");
    write_sweep_csv(f, r);
  }
  return lc.converged ? 0 : 2;
}

// ---- model sweep ---------------------------------------------------------------------

struct SweepArgs {
  std::string deck = SDS_SOURCE_DIR "/model/data/appendix-e.deck";
  double weight = 0;
  std::vector<std::string> params;
  std::string integrator = "pmc", csv = "sweep.csv", plots;
  int cycles = 0, threads = 0, warmup = 5;
  bool section_only = false, quiet = false;
};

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
  Deck deck = read_deck_file(a.deck);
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
    std::ofstream f(a.csv);
    if (!f) throw ModelError(a.csv + ": cannot write the CSV file");
    write_sweep_csv(f, r);
  }
  size_t failed = 0, unconverged = 0;
  for (const auto& p : r.points) {
    if (!p.ok) ++failed;
    else if (r.cycles == 0 && !p.limit.converged) ++unconverged;
  }
  std::fprintf(stderr, "%zu points on %d threads in %.2f s; wrote %s", r.points.size(), r.threads, r.wall_seconds,
               a.csv.c_str());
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
      Deck deck = read_deck_file(cmp_a.deck);
      if (cmp_a.weight > 0) deck.W = cmp_a.weight;
      const int n = cmp_a.cycles ? cmp_a.cycles : 400;
      auto e = cmp_a.float39 ? float39_difference_per_cycle(deck, n) : pmc_error_per_cycle(deck, n);
      if (!cmp_a.csv.empty()) {
        std::ofstream f(cmp_a.csv);
        if (!f) throw ModelError(cmp_a.csv + ": cannot write the CSV file");
        write_errors_csv(f, e);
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
