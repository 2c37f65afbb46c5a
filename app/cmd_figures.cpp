// cmd_figures.cpp — `sds920 figures [--out DIR] [--cycles N] [--only E7]`: the memo's
// Appendix E figures drawn by the emulated 920's plotter and oscilloscope
// (listings/figures.h); figure-E*.png and figures.md in DIR, progress on stderr.
#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "listings/figures.h"

namespace sds::app {

void add_figures_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("figures", "Draw the memo's Figures E1-E12 with the emulated 920's plotter and "
                                            "oscilloscope (docs/FIGURES.md)");
  static listings::FiguresOptions o;
  static int cycles = 0;
  o.out = "figures";
  cmd->add_option("--out", o.out, "directory for figure-E*.png, figures.md and the punched decks");
  cmd->add_option("--cycles", cycles,
                  "engine cycles before a steady-state figure is taken, and shown by a starting figure "
                  "(default 40 and 24)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--only", o.only, "make only these figures (E1 ... E12; repeatable)");
  cmd->add_option("--idp-pd", o.idp_pd, "E12: the diesel pressure PD = PDMAX entered at the IDP start (psi)")
      ->check(CLI::Range(20.0, 3000.0));
  cmd->add_option("--root", o.root, "the folder holding listings/ and fortran/runtime/ (default: the data root)");
  cmd->callback([] {
    if (o.root.empty()) o.root = data_root();
    if (cycles > 0) o.settle_cycles = o.start_cycles = cycles;
    o.progress = &std::cerr;
    const listings::FiguresResult r = listings::make_figures(o);
    if (!r.ok) {
      std::cerr << "sds920 figures: " << r.message << '\n';
      exit_status() = 1;
      return;
    }
    int made = 0;
    for (const auto& f : r.figures) {
      if (f.made) {
        ++made;
        std::printf("%-4s %s  %s\n", f.number.c_str(), (o.out / f.file).string().c_str(), f.caption.c_str());
      } else {
        std::printf("%-4s not made: %s\n", f.number.c_str(), f.why_not.c_str());
      }
    }
    std::printf("%d figures in %s (figures.md); host %.1f s\n", made, o.out.string().c_str(), r.host_s);
  });
}

}  // namespace sds::app
