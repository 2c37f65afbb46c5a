// cmd_model.cpp — `sds920 model ...`: the native model of the free-piston gasifier.
//
//   sds920 model odp --cycles 400 --csv out.csv          # ODP start (memo §5.1), per-cycle CSV
//   sds920 model idp --typeouts                          # the Appendix E procedure, as typed
//   sds920 model odp --integrator adaptive --plots figs  # DP45 with events; Figures E1-E10
//   sds920 model compare --cycles 400 --csv err.csv      # memo method's error per cycle
//   sds920 model compare --float39                       # 39-bit arithmetic minus double
//   sds920 model appendix-f                              # the Appendix F test case
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "model/analysis.h"
#include "model/appendix_f.h"
#include "model/number39.h"
#include "model/plots.h"
#include "model/run.h"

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
}

}  // namespace sds::app
