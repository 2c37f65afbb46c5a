// timing_probe.cpp — see timing_probe.h.
#include "listings/timing_probe.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "emulator/operator.h"
#include "listings/session.h"
#include "toolchain/build_program.h"

namespace fs = std::filesystem;

namespace sds::listings {
namespace {

// Loop k (k = 0 the empty one) lies between PAUSE k+1 and PAUSE k+2.
std::string probe_source(const ProbeOptions& o) {
  std::ostringstream s;
  s << "C     TIMING PROBE OF SDS920 TIMING-PROBE\n"
       "      X=1.5\n      Y=2.3\n      Z=0.0\n      J=3\n      K=5\n      PAUSE 1\n";
  for (std::size_t k = 0; k <= o.statements.size(); ++k) {
    const int label = 10 * static_cast<int>(k + 1);
    s << "      DO " << label << " I=1," << o.iterations << "\n";
    if (k > 0) s << "      " << o.statements[k - 1] << "\n";
    char line[16];
    std::snprintf(line, sizeof line, "%5d", label);
    s << line << " CONTINUE\n      PAUSE " << k + 2 << "\n";
  }
  s << "      STOP\n      END\n";
  return s.str();
}

// Plays procedures/timing-probe.op: RUN at every PAUSE, the 920's clock marked at each,
// to the run-time's STOP (a HLT that is not a PAUSE). The clock at PAUSE n, by n.
std::map<int, double> clock_at_pauses(Session& s, const char* system) {
  const Played p = s.play("timing-probe.op");
  if (p.ending != Operator::Ending::Stopped)
    throw std::runtime_error(std::string(system) + ": no STOP within an hour of 920 time, at P " +
                             std::to_string(s.m.cpu().regs().p));
  std::map<int, double> at;
  for (const Operator::Mark& mk : p.marks) at[mk.pause] = mk.seconds;
  return at;
}

// A console command that must work; the console's complaint otherwise.
void must(Session& s, const std::string& cmd) {
  if (!s.m.console().execute(cmd)) throw std::runtime_error("console: " + cmd + ": " + s.messages());
}

std::map<int, double> run_ours(const ProbeOptions& o, const fs::path& src) {
  loader::LinkResult l = toolchain::build_program({src}, o.root / "fortran/runtime");
  Session s(o.root, nullptr);
  s.m.cpu().memory().resize(8192);  // as build_program linked it
  toolchain::load_program(l, s.m);
  return clock_at_pauses(s, "our run-time");
}

// The Digitek system as its operator ran it (sds-software golden S2 and S3): compile
// from cards, punch the object deck; then FILL the loader, the deck, the library, the
// two-card loader and the run-time; RUN at 1; RUN past LOADING COMPLETE.
std::map<int, double> run_digitek(const ProbeOptions& o, const fs::path& src, const fs::path& dir) {
  const fs::path decks = o.shared / "sds-software/decks/fortran";
  for (const char* d : {"fort", "fldr", "flib_corrected", "ldr_2crd", "frun.bo"})
    if (!fs::exists(decks / d)) throw std::runtime_error((decks / d).string() + ": no such deck");
  const fs::path bo = dir / "probe.bo";
  {
    Session s(o.root, nullptr);
    must(s, "att cr " + (decks / "fort").string() + "," + src.string());
    must(s, "att -n cp " + bo.string());
    for (int n = 1; n <= 4; ++n) s.m.cpu().set_breakpoint_switch(n, false);  // punch the deck, list the source
    must(s, "boot cr");                           // SET PAPER / COMPILER READY
    must(s, "c");                                 // compiles the unit, halts for the next
    must(s, "det cp");
    if (s.paper().find("THE END") == std::string::npos && s.paper().find("SUBPROGRAMS") == std::string::npos)
      throw std::runtime_error("Digitek compiler: no allocation typed:\n" + s.paper());
  }
  Session s(o.root, nullptr);
  must(s, "att cr " + (decks / "fldr").string() + "," + bo.string() + "," +
              (decks / "flib_corrected").string() + "," + (decks / "ldr_2crd").string() + "," +
              (decks / "frun.bo").string());
  must(s, "boot cr");  // LOAD MAIN PROGRAM.
  must(s, "c");        // loads; the two-card loader halts at 4 after the run-time
  must(s, "dep p 1");
  must(s, "c");  // LOADING COMPLETE
  if (s.paper().find("LOADING COMPLETE") == std::string::npos)
    throw std::runtime_error("Digitek loader: no LOADING COMPLETE:\n" + s.paper());
  return clock_at_pauses(s, "Digitek run-time");
}

}  // namespace

ProbeResult run_timing_probe(const ProbeOptions& o) {
  ProbeResult r;
  r.source = probe_source(o);
  const fs::path dir = fs::temp_directory_path() / ("sds920-probe-" + std::to_string(::getpid()));
  try {
    fs::create_directories(dir);
    const fs::path src = dir / "probe.f";
    std::ofstream(src) << r.source;
    const auto ours = run_ours(o, src);
    const auto dig = run_digitek(o, src, dir);
    const std::size_t n = o.statements.size();
    for (const auto* at : {&ours, &dig})
      for (std::size_t k = 1; k <= n + 2; ++k)
        if (!at->count(static_cast<int>(k)))
          throw std::runtime_error(std::string(at == &ours ? "our" : "Digitek") +
                                   " run: no PAUSE " + std::to_string(k));
    auto per_pass = [&](const std::map<int, double>& at, std::size_t k) {  // loop k
      return (at.at(static_cast<int>(k + 2)) - at.at(static_cast<int>(k + 1))) * 1e6 / o.iterations;
    };
    r.empty_loop_ours_us = per_pass(ours, 0);
    r.empty_loop_digitek_us = per_pass(dig, 0);
    for (std::size_t k = 1; k <= n; ++k)
      r.rows.push_back({o.statements[k - 1], per_pass(ours, k) - r.empty_loop_ours_us,
                        per_pass(dig, k) - r.empty_loop_digitek_us});
    r.ok = true;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return r;
}

std::string format_probe(const ProbeResult& r) {
  std::ostringstream s;
  char line[128];
  s << "µs of 920 time per statement (loop overhead subtracted), same emulated CPU\n";
  std::snprintf(line, sizeof line, "%-12s %10s %12s %7s\n", "statement", "ours", "Digitek 1965",
                "ratio");
  s << line;
  for (const ProbeRow& row : r.rows) {
    std::snprintf(line, sizeof line, "%-12s %10.0f %12.0f %7.2f\n", row.statement.c_str(),
                  row.ours_us, row.digitek_us,
                  row.digitek_us > 0 ? row.ours_us / row.digitek_us : 0.0);
    s << line;
  }
  std::snprintf(line, sizeof line, "%-12s %10.0f %12.0f\n", "(empty loop)", r.empty_loop_ours_us,
                r.empty_loop_digitek_us);
  s << line;
  return s.str();
}

}  // namespace sds::listings
