// reproduce.cpp — see reproduce.h.
#include "listings/reproduce.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "emulator/machine.h"
#include "emulator/operator.h"
#include "emulator/profile.h"
#include "fortran/runtime_abi.h"
#include "listings/figures.h"
#include "listings/session.h"
#include "loader/linker.h"
#include "model/run.h"
#include "render/pictures.h"
#include "emulator/host_stop.h"
#include "toolchain/build_program.h"
#include "toolchain/files.h"
#include "toolchain/locate.h"

namespace fs = std::filesystem;

namespace sds::listings {
namespace {

std::vector<double> numbers(const std::string& line) {
  std::vector<double> v;
  std::istringstream in(line);
  for (std::string w; in >> w;) {
    char* end = nullptr;
    double d = std::strtod(w.c_str(), &end);
    if (end && *end == 0) v.push_back(d);
  }
  return v;
}

// A result file, complete or reported: a full disk or an unwritable path is an error.
void write(const fs::path& p, const std::string& text) {
  if (std::string e = toolchain::write_file(p, text); !e.empty()) throw std::runtime_error(e);
}

// The inner-dead-point start of memo Appendix E, played by the operator from
// procedures/idp-start.op (idp-start.txt's steps in its comments).
void run_idp(Session& s, ReproduceResult& r, const std::string& cards) {
  const Played p = s.play("idp-start.op", {{"CARDS", cards}});
  r.error_halts += static_cast<int>(p.halts - p.pauses);
  if (p.ending != Operator::Ending::Stopped)
    throw std::runtime_error("the procedure did not reach the RPM typeout (920 time " +
                             std::to_string(s.m.cpu().seconds()) + " s)");
}

// The outer-dead-point start of memo §5.1 (procedures/odp-start.op: cards, S SW 3 for
// the parameter typeout, S SW 2 for the dead-point typeouts, S SW 4 reset for the ODP
// start), `cycles` engine cycles: the procedure marks every RPM line, and each mark is
// a cycle, with the ODP line typed before it.
void run_odp(Session& s, ReproduceResult& r, const std::string& cards, int cycles, std::ostream* progress,
             const std::chrono::steady_clock::time_point t0, Profiler* prof) {
  std::size_t scanned = 0, seen = 0;
  double last_y = 0, last_pb = 0;
  int last_rpm = 0;
  auto look = [&](const Operator& op) {
    const std::string& o = s.paper();
    for (; seen < op.marks().size(); ++seen) {
      const Operator::Mark& mk = op.marks()[seen];
      for (std::size_t nl; scanned < mk.paper && (nl = o.find('\n', scanned)) != std::string::npos; scanned = nl + 1) {
        const std::string line = o.substr(scanned, nl - scanned);
        if (line.find("ODP") != std::string::npos) {
          auto v = numbers(line.substr(line.find("ODP") + 3));
          if (v.size() >= 3) last_y = v[0], last_pb = v[2];
        }
        if (auto p = line.find("RPM"); p != std::string::npos) {
          auto v = numbers(line.substr(0, p));
          last_rpm = v.empty() ? 0 : static_cast<int>(v[0]);
        }
      }
      CycleTime c{static_cast<int>(r.cycles.size()) + 1, mk.seconds,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), last_rpm, last_y,
                  last_pb};
      r.cycles.push_back(c);
      if (prof && r.cycles.size() == 1) prof->clear();  // profile whole cycles only
      if (progress)
        *progress << "[reproduce] cycle " << c.cycle << ": " << c.rpm << " RPM, 920 time " << c.emulated_s
                  << " s, host " << c.host_s << " s\n";
      if (static_cast<int>(r.cycles.size()) >= cycles) return false;
    }
    return true;
  };
  const Played p = s.play("odp-start.op", {{"CARDS", cards}}, look, [](Operator& op) { op.limits().seconds = 0; });
  r.error_halts += static_cast<int>(p.halts - p.pauses);
  if (static_cast<int>(r.cycles.size()) < cycles)
    throw std::runtime_error("the machine stopped after " + std::to_string(r.cycles.size()) +
                             " engine cycles: " + s.m.console().stop_message(p.last_stop));
}

// ---------------------------------------------------------------- where the time goes
// The regions of the profile (emulator/profile.h): every compiled unit a caller, the main
// program cut into its sections at the statement labels that begin them (the compiler's
// ZZLnnn), the library functions as functions, the run-time decks and the POP vector
// as leaves.
struct Sections {
  std::vector<int> program;  // kProgram regions, in address order
  std::vector<int> functions;
  int fp = -1, pops = -1, stmt = -1;
  std::vector<int> io;  // IO FMT CONV: formatting and the typewriter's buffer
  std::vector<std::pair<std::string, Word>> entries;  // the functions' first words
};

Sections profile_regions(Profiler& p, const loader::LinkResult& l) {
  Sections s;
  s.pops = p.add_region("POP vector", fortran::abi::kPopVectorFirst, fortran::abi::kPopVectorLast, Profiler::kLeaf);
  for (const loader::PlacedUnit& u : l.units) {
    if (!u.size) continue;
    const Word last = u.origin + u.size - 1;
    const std::string& n = u.name;
    if (n == "FP" || n == "MATH") {
      const int id = p.add_region(n, u.origin, last, Profiler::kLeaf);
      if (n == "FP") s.fp = id;
      else s.functions.push_back(id);  // helpers the functions share
    } else if (n == "STMT") {
      s.stmt = p.add_region(n, u.origin, last, Profiler::kLeaf);
    } else if (n == "IO" || n == "FMT" || n == "CONV") {
      s.io.push_back(p.add_region(n, u.origin, last, Profiler::kLeaf));
    } else if (u.from_library || fs::path(u.source).filename().string().rfind("math", 0) == 0) {
      s.functions.push_back(p.add_region(n, u.origin, last, Profiler::kFunction));
      s.entries.emplace_back(n, u.origin);
    } else if (n == fortran::abi::kMainName) {  // the compiled main program
      // memo Appendix B's order: read-in (100-128), compression stroke (129-172), IDP
      // (173-184), power stroke (185-225), ODP (229-250), subsections (301-).
      const std::pair<const char*, const char*> cuts[] = {
          {"", "MAIN read-in"},
          {"ZZL129", "MAIN compression stroke"},
          {"ZZL173", "MAIN IDP calculations"},
          {"ZZL185", "MAIN power stroke"},
          {"ZZL229", "MAIN ODP calculations"},
          {"ZZL301", "MAIN operator subsections, output"}};
      const Word end = u.base ? *u.base : last + 1;  // code ends where the variables begin
      std::vector<std::pair<Word, std::string>> at;
      for (const auto& [label, name] : cuts) {
        auto it = u.labels.find(label);
        if (*label && it == u.labels.end()) throw std::runtime_error(std::string("MAIN has no label ") + label);
        at.emplace_back(*label ? it->second : u.origin, name);
      }
      for (std::size_t i = 0; i < at.size(); ++i) {
        const Word to = i + 1 < at.size() ? at[i + 1].first : end;
        if (to > at[i].first) s.program.push_back(p.add_region(at[i].second, at[i].first, to - 1, Profiler::kProgram));
      }
    } else {
      s.program.push_back(p.add_region(n, u.origin, last, Profiler::kProgram));
    }
  }
  return s;
}

std::string profile_report(const Profiler& p, const Sections& sec, double cycle_us, int engine_cycles,
                           std::vector<TimeShare>& ran) {
  const auto& regs = p.regions();
  const int nr = static_cast<int>(regs.size());
  const double total = static_cast<double>(p.total());
  const double per = engine_cycles > 0 ? engine_cycles : 1;
  auto secs = [&](double c) { return c * cycle_us * 1e-6; };
  std::ostringstream o;
  char line[160];
  bool by_what_ran = false;
  auto row = [&](const std::string& what, double c) {
    if (engine_cycles > 0)
      std::snprintf(line, sizeof line, "  %-48s %9.1f s %6.1f %%  %8.2f s\n", what.c_str(), secs(c),
                    total > 0 ? 100 * c / total : 0, secs(c) / per);
    else
      std::snprintf(line, sizeof line, "  %-48s %9.1f s %6.1f %%\n", what.c_str(), secs(c), total > 0 ? 100 * c / total : 0);
    o << line;
    if (by_what_ran) ran.push_back({what, secs(c)});
  };
  std::snprintf(line, sizeof line, "920 TIME, %s (%.1f s in all)\n\n", engine_cycles > 0
                ? (std::to_string(engine_cycles) + " engine cycles after the first").c_str() : "the whole run",
                secs(total));
  o << line;
  o << "BY WHAT THE PROGRAM WAS DOING (each part with the run-time it called)\n";
  o << "                                                     920 time   share" << (engine_cycles > 0 ? "   per cycle" : "") << "\n";
  for (int c = 0; c < nr; ++c) {
    double sum = 0;
    for (int f = 0; f < nr; ++f)
      for (int r = 0; r < nr; ++r) sum += static_cast<double>(p.cycles(c, f, r));
    if (sum > 0) row(c == 0 ? "(before the program ran)" : regs[c].name, sum);
  }
  // By what ran: the functions inclusive of the POPs they executed, the rest by region.
  double fp = 0, pops = 0, stmt = 0, fmt = 0, wait = 0, code = 0, other = 0;
  std::map<std::string, double> functions;
  auto is = [](const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); };
  for (int c = 0; c < nr; ++c)
    for (int f = 0; f < nr; ++f)
      for (int r = 0; r < nr; ++r) {
        const Profiler::Site& s = p.cell(c, f, r);
        if (!s.cycles) continue;
        const double cy = static_cast<double>(s.cycles), w = static_cast<double>(s.waited);
        wait += w;
        if (f != 0) {
          const std::string& n = regs[f].name;
          functions[n == "POWER" || n == "EXP" || n == "ALOG" ? "** (POWER, EXP, ALOG)" : n] += cy - w;
        } else if (r == sec.fp) fp += cy - w;
        else if (r == sec.pops) pops += cy - w;
        else if (r == sec.stmt) stmt += cy - w;
        else if (is(sec.io, r)) fmt += cy - w;
        else if (is(sec.program, r)) code += cy - w;
        else other += cy - w;
      }
  o << "\nBY WHAT RAN (a function with the POPs it executed)\n";
  by_what_ran = true;
  row("floating-point POPs (FP; called by the program)", fp);
  row("POP vector words (the BRU of every POP)", pops);
  for (const auto& [n, c] : functions) row(n, c);
  o << (engine_cycles > 0 ? "  calls per engine cycle:" : "  calls:");
  for (const auto& [n, at] : sec.entries)  // BRM stores the mark in the first word, enters the second
    if (const std::uint64_t k = p.at(at + 1).count) o << ' ' << n << ' ' << static_cast<std::uint64_t>(k / per);
  o << "\n";
  row("typewriter: waiting for the W buffer", wait);
  row("typewriter: FORMAT and conversions (IO FMT CONV)", fmt);
  row("statement run-time (STMT: calls, DO, IF, PAUSE)", stmt);
  row("compiled code of the program units", code);
  if (other > 0) row("other", other);
  by_what_ran = false;
  o << (engine_cycles > 0 ? "\nPOPS EXECUTED (per engine cycle)\n" : "\nPOPS EXECUTED\n");
  int k = 0;
  for (const fortran::abi::Pop& pop : fortran::abi::kPops) {
    const std::uint64_t n = p.at(static_cast<Word>(pop.code)).count;
    if (!n) continue;
    std::snprintf(line, sizeof line, "  %s %9.0f%s", std::string(pop.name).c_str(), static_cast<double>(n) / per,
                  (++k % 5) ? "" : "\n");
    o << line;
  }
  if (k % 5) o << "\n";
  return o.str();
}

// A double as the shortest text that reads back as the same double.
std::string exact(double v) {
  char b[32];
  const auto end = std::to_chars(b, b + sizeof b, v).ptr;
  return std::string(b, end);
}

std::string timing_json(const ReproduceOptions& o, const ReproduceResult& r, double typeout_s) {
  std::ostringstream j;
  j << "{\n  \"mode\": \"" << o.mode << "\",\n  \"machine\": \"SDS 920, 8K, 8.0 us memory cycle\",\n"
    << "  \"emulated_seconds_total\": " << exact(r.emulated_s) << ",\n  \"host_seconds_total\": " << exact(r.host_s)
    << ",\n  \"run_time_error_halts\": " << r.error_halts << ",\n  \"instructions\": " << r.instructions << ",\n";
  double per_cycle = 0;
  if (r.cycles.size() >= 2)
    per_cycle = (r.cycles.back().emulated_s - r.cycles.front().emulated_s) / double(r.cycles.size() - 1);
  j << "  \"engine_cycles\": " << r.cycles.size() << ",\n  \"emulated_seconds_per_cycle\": " << exact(per_cycle)
    << ",\n  \"emulated_minutes_per_cycle\": " << exact(per_cycle / 60) << ",\n"
    << "  \"memo_minutes_per_cycle\": 2.5,\n  \"emulated_seconds_per_breakpoint_typeout\": " << exact(typeout_s)
    << ",\n  \"memo_seconds_per_breakpoint_typeout\": \"3 to 4\",\n  \"cycle_times\": [";
  for (std::size_t i = 0; i < r.cycles.size(); ++i)
    j << (i ? ", " : "") << "{\"cycle\": " << r.cycles[i].cycle << ", \"emulated_s\": " << exact(r.cycles[i].emulated_s)
      << ", \"host_s\": " << exact(r.cycles[i].host_s) << ", \"rpm\": " << r.cycles[i].rpm << "}";
  j << "]\n}\n";
  return j.str();
}

// The native model's deck from the emulated run's cards: statement 105's first eight
// (the ninth, K1..J1 MO NUM NC N1 N2 J1, sets the display and the unmonitored run).
model::Deck model_deck(const fs::path& cards) {
  std::ifstream f(cards);
  std::string text, line;
  for (int n = 0; n < 8 && std::getline(f, line); ++n) text += line + "\n";
  return model::parse_deck(text, cards.string());
}

}  // namespace

ReproduceResult reproduce(const ReproduceOptions& o) {
  ReproduceResult r;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (o.mode != "idp" && o.mode != "odp") throw std::runtime_error("mode must be idp or odp");
    const fs::path root = o.root.empty() ? fs::path(".") : o.root;
    loader::LinkResult l = build_memo_program(root);
    r.map = l.map;
    Session s(root, o.typewriter, o.mode == "idp" ? o.progress : nullptr);
    toolchain::load_program(l, s.m);
    if (!o.interactive) {
      const double secs = o.max_seconds >= 0 ? o.max_seconds : o.mode == "odp" ? 600.0 * (o.cycles + 1) : 3600.0;
      s.m.set_limits({secs, o.max_instructions});
      s.m.set_locator(toolchain::locator(l));
    }
    Profiler prof;
    Sections sections;
    if (o.profile) sections = profile_regions(prof, l), s.m.cpu().set_profiler(&prof);
    if (!o.out.empty()) {
      render::install_pictures();
      std::error_code ec;
      fs::create_directories(o.out, ec);
      if (ec || !fs::is_directory(o.out)) throw std::runtime_error(o.out.string() + ": cannot make the folder (" +
                                                                   (ec ? ec.message() : "not a folder") + ")");
      write(o.out / "map.txt", r.map);  // before the run: it is complete already
      for (const char* a : {"plot plotter.png", "scope oscilloscope.png"}) {
        const std::string dev = std::string(a).substr(0, std::string(a).find(' '));
        const std::string file = (o.out / std::string(a).substr(dev.size() + 1)).string();
        if (!s.m.console().execute("att " + dev + " " + file))
          throw std::runtime_error("cannot attach " + file + ": " + s.messages());
      }
    }
    // The parameter cards read at statement 105: listings/data/appendix-e.dat unless --deck.
    const fs::path data = root / "listings" / "data";
    const fs::path deck = o.deck.empty() ? data / "appendix-e.dat" : o.deck;
    if (!fs::exists(deck)) throw std::runtime_error(deck.string() + ": no such deck");
    const std::string cards = (data / "scale-factors.dat").string() + "," + deck.string();
    // The run. The host's stop request (SIGINT, SIGTERM) ends it early: what was done up
    // to then is written below all the same, and the result says it was stopped.
    std::string stopped;
    try {
      if (o.interactive) {
        // The user is the operator: the same decks, S SW 4 SET for the card read-in (§5.1).
        if (!s.m.console().execute("att cr " + cards))
          throw std::runtime_error("cannot attach the data decks: " + s.messages());
        s.m.cpu().set_breakpoint_switch(4, true);
        Operator op(s.m, o.progress ? *o.progress : std::cerr);
        const int status = op.interactive(o.real_time);
        if (status == 2) throw std::runtime_error("--interactive needs a terminal on standard input");
      } else if (o.mode == "idp") {
        run_idp(s, r, cards);
      } else {
        run_odp(s, r, cards, o.cycles, o.progress, t0, o.profile ? &prof : nullptr);
      }
    } catch (const std::exception& e) {
      if (!host_stop_signal()) throw;
      stopped = e.what();
    }
    if (const int sig = host_stop_signal())
      stopped = std::string("stopped by ") + (sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "the host") +
                " at 920 time " + std::to_string(s.m.cpu().seconds()) + " s after " + std::to_string(r.cycles.size()) +
                " engine cycles; the results up to then are written";
    r.transcript = s.paper();
    r.emulated_s = s.m.cpu().seconds();
    r.instructions = s.m.cpu().instructions();
    if (o.profile)
      r.profile = profile_report(prof, sections, s.m.cpu().config().cycle_us,
                                 o.mode == "odp" ? static_cast<int>(r.cycles.size()) - 1 : 0, r.time_by_what_ran);
    r.profiled_s = static_cast<double>(prof.total()) * s.m.cpu().config().cycle_us * 1e-6;
    s.m.console().execute("det all");
    if (std::string e = s.m.output_error(); !e.empty()) throw std::runtime_error("output lost: " + e);
    r.host_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    {  // the breakpoint typeouts (S SW 3, T2) at the typewriter's rate
      std::size_t chars = 0, lines = 0;
      std::istringstream in(r.transcript);
      for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        for (const char* t2 : {"COMP INL", "EX CL", "PB=PBREF,Y", "3/", "COMP OUTL", "EX OP"})
          if (line.rfind(t2, 0) == 0) chars += line.size() + 2, ++lines;
      }
      r.breakpoint_typeout_s = lines ? chars * s.m.typewriter().char_seconds / double(lines) : 0;
    }
    if (!o.out.empty()) {
      write(o.out / "typewriter.txt", r.transcript);
      if (o.profile) write(o.out / "profile.txt", r.profile);
      write(o.out / "timing.json", timing_json(o, r, r.breakpoint_typeout_s));
      if (o.mode == "odp") {  // the native model, cycle by cycle
        model::RunOptions mo;
        mo.cycles = static_cast<int>(r.cycles.size());
        model::RunResult native;
        if (mo.cycles > 0)
          native = model::run_odp_start<double>(o.deck.empty() ? model::appendix_e_deck() : model_deck(deck), mo);
        // Engine speed as typed (I5, rev/min), the ODP stroke Y(1) (in) and the bounce
        // pressure PB (psi) at the ODP; the model's at full precision.
        std::ostringstream csv;
        csv << "cycle,rpm_emulated_rev_per_min,rpm_model_rev_per_min,y_odp_emulated_in,y_odp_model_in,"
               "pb_odp_emulated_psi,pb_odp_model_psi\n";
        for (std::size_t i = 0; i < r.cycles.size() && i < native.cycles.size(); ++i)
          csv << r.cycles[i].cycle << ',' << r.cycles[i].rpm << ',' << native.cycles[i].mm << ','
              << exact(r.cycles[i].y_odp) << ',' << exact(native.cycles[i].y_odp) << ','
              << exact(r.cycles[i].pb_odp) << ',' << exact(native.cycles[i].pb_odp) << '\n';
        write(o.out / "comparison.csv", csv.str());
      }
    }
    if (!stopped.empty()) {
      r.message = stopped;
      return r;
    }
    if (o.figures) {  // memo App. E Figures E1-E12, each from its own run (figures.h)
      FiguresOptions fo;
      fo.root = root;
      fo.out = (o.out.empty() ? fs::path("figures") : o.out / "figures");
      fo.progress = o.progress;
      FiguresResult f = make_figures(fo);
      if (!f.ok) throw std::runtime_error("figures: " + f.message);
      for (const FigureResult& g : f.figures)
        if (g.made) r.figures.push_back(fo.out / g.file);
    }
    r.ok = true;
  } catch (const std::exception& e) {
    r.message = e.what();
    r.host_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return r;
}

}  // namespace sds::listings
