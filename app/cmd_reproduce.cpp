// cmd_reproduce.cpp — `sds920 reproduce idp|odp`: the 1965 run, end to end
// (listings/reproduce.h): the memory map, the operator's procedure on the emulated 920,
// the transcript, pictures, timing.json and the comparison with the native model.
#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/data_paths.h"
#include "listings/reproduce.h"

namespace sds::app {

void add_reproduce_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("reproduce", "Reproduce the memo's 1965 run on the emulated SDS 920");
  static listings::ReproduceOptions o;
  static bool quiet = false;
  cmd->add_option("mode", o.mode, "idp (Appendix E transcript) or odp (outer-dead-point start, §5.1)")
      ->required()
      ->check(CLI::IsMember({"idp", "odp"}));
  cmd->add_option("--cycles", o.cycles, "odp: engine cycles to run")->check(CLI::Range(1, 100000));
  cmd->add_option("--out", o.out, "directory for map.txt, typewriter.txt, timing.json, pictures");
  cmd->add_option("--root", o.root, "the folder holding listings/ and fortran/runtime/ (default: the data root)");
  cmd->add_option("--deck", o.deck, "parameter cards for statement 105 (default listings/data/appendix-e.dat)");
  cmd->add_flag("--quiet", quiet, "do not echo the typewriter or print the map (it is in OUT/map.txt)");
  cmd->add_flag("--profile", o.profile, "charge the 920's time to what it was spent on (profile.txt)");
  static bool fast = false;
  cmd->add_flag("--interactive,-i", o.interactive,
                "be the operator yourself: typewriter on this terminal; ^B n switch, ^R RUN, ^E HALT, ^Q quit");
  cmd->add_flag("--fast", fast, "interactive: do not slow emulated time to the wall clock");
  cmd->add_option("--max-seconds", o.max_seconds,
                  "stop the run at this much 920 time, in seconds (0: no limit; default 600 per engine cycle, "
                  "idp 3600)");
  cmd->add_option("--max-instructions", o.max_instructions, "stop the run after this many instructions (0: no limit)")
      ->capture_default_str();
  cmd->add_flag("--figures", o.figures, "also draw the memo's Figures E1-E12 into OUT/figures (about 20 s)");
  cmd->callback([] {
    if (o.root.empty()) o.root = data_root();
    if (o.out.empty()) o.out = "reproduce-" + o.mode;
    if (!quiet) o.typewriter = &std::cout;
    o.real_time = !fast;
    o.progress = &std::cerr;
    listings::ReproduceResult r = listings::reproduce(o);
    if (!r.ok) {
      std::cerr << "sds920 reproduce: " << r.message << '\n';
      exit_status() = 1;
      return;
    }
    if (!quiet) std::cout << "\n" << r.map << "\n";
    if (o.profile) std::cout << r.profile << "\n";
    std::printf("920 time %.1f s (%.2f min)", r.emulated_s, r.emulated_s / 60);
    if (r.cycles.size() >= 2) {
      const double per = (r.cycles.back().emulated_s - r.cycles.front().emulated_s) / (r.cycles.size() - 1);
      std::printf(", %.1f s = %.2f min per engine cycle (memo: about 2.5 min with type-outs)", per, per / 60);
    }
    if (r.breakpoint_typeout_s > 0)
      std::printf(", %.1f s per breakpoint typeout (memo: 3 to 4 s)", r.breakpoint_typeout_s);
    std::printf("; host %.2f s", r.host_s);
    if (r.cycles.size() >= 2) {
      const double per = (r.cycles.back().host_s - r.cycles.front().host_s) / (r.cycles.size() - 1);
      std::printf(", %.1f ms per engine cycle", 1e3 * per);
    }
    std::printf("; %d run-time error halts answered with RUN; results in %s\n", r.error_halts,
                o.out.string().c_str());
    if (o.figures) std::printf("%zu of the memo's Figures E1-E12 in %s/figures (figures.md)\n", r.figures.size(),
                               o.out.string().c_str());
  });
}

}  // namespace sds::app
