// go.cpp — see go.h.
#include "toolchain/go.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <ostream>
#include <stdexcept>

#include "emulator/machine.h"
#include "emulator/input_file.h"
#include "emulator/operator.h"
#include "toolchain/build_program.h"
#include "toolchain/locate.h"

namespace {
// listings/procedures/go.op
constexpr const char* kGoProcedure =
#include "toolchain/go_procedure.inc"
    ;
}  // namespace

namespace sds::toolchain {
namespace {

// The run-time's STOP (203SYS, fortran/runtime/stmt.s): the HLT of the routine at the
// entry STOP, after it has typed *STOP*.
bool stop_halt(const loader::LinkResult& l, Machine& m, const Stop& s) {
  const auto it = l.entries.find("STOP");
  if (s.reason != StopReason::Halt || it == l.entries.end() || s.p == 0) return false;
  const Word hlt = s.p - 1;
  return hlt > it->second && hlt < it->second + 16 && m.cpu().memory().read(hlt) == 0;
}

}  // namespace

GoResult go(const GoOptions& o, std::ostream& out, std::ostream& err) {
  GoResult r;
  try {
    loader::LinkResult l = build_program(o.sources, o.runtime_dir, o.memory_words);
    r.map = l.map;
    Machine m(out, err, o.model == "930" ? CpuConfig::sds930() : CpuConfig::sds920());
    m.cpu().memory().resize(o.memory_words);
    load_program(l, m);
    m.set_locator(locator(l));
    m.set_limits({o.max_seconds, o.max_instructions});
    auto attach = [&](const std::string& dev, const std::string& file) {
      if (!file.empty() && !m.console().execute("att " + dev + " " + file))
        throw std::runtime_error("cannot attach " + file + " to " + dev);
    };
    // A typewriter file is the typewriter's transcript (its write errors name the file).
    if (!o.typewriter.empty()) {
      m.set_echo_typewriter(false);
      attach("tty", o.typewriter);
    }
    attach("cr", o.cards);
    // The printer shares `out` with the typewriter unless it has a file: one stream, so
    // their lines keep the order they were printed in.
    if (o.printer.empty()) m.printer().attach_stream(out, "standard output");
    else attach("lpt", o.printer);
    attach("ptr", o.tape_in);
    attach("ptp", o.tape_out);
    attach("cp", o.punch);
    // The operator: the procedure given, or go.op's plain one (RUN at every PAUSE, the
    // end at *STOP*).
    Operator op(m, err);
    const std::string e = o.procedure.empty() ? op.parse(kGoProcedure, "go.op") : op.load(o.procedure);
    if (!e.empty()) throw std::runtime_error(e);
    std::ifstream keys_file;
    if (!o.keyboard.empty()) {
      std::istream* keys = &std::cin;
      if (o.keyboard != "-") {
        keys_file.open(o.keyboard);
        if (!keys_file) throw std::runtime_error(o.keyboard + ": cannot read the keyboard's lines");
        keys = &keys_file;
      }
      op.on_keyboard([keys, &err, name = o.keyboard](std::string& line) {
        const LineRead got = read_line_limited(*keys, line);
        if (got == LineRead::TooLong)
          err << name << ": a keyboard line longer than " << kMaxLineBytes << " characters (the limit "
              << "kMaxLineBytes, docs/LIMITS.md): no more lines are typed\n";
        if (got != LineRead::Ok) return false;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        return true;
      });
    }
    r.status = op.run();
    const Stop& last = op.last_stop();
    const bool stopped = stop_halt(l, m, last);
    r.ok = (r.status == 0 && (!o.procedure.empty() || op.ending() == Operator::Ending::Stopped)) ||
           (op.ending() == Operator::Ending::Unanswered && stopped);
    m.sync();
    r.emulated_s = m.cpu().seconds();
    r.instructions = m.cpu().instructions();
    r.typed = m.typewriter().printed();
    m.console().execute("det all");
    m.finish();
    char clock[96];
    std::snprintf(clock, sizeof clock, "; 920 time %.3f s, %llu instructions", r.emulated_s,
                  static_cast<unsigned long long>(r.instructions));
    if (std::string oe = m.output_error(); !oe.empty()) {
      r.ok = false;
      r.error = "output lost: " + oe + clock;
    } else if (!m.limit_reached().empty()) {
      r.error = m.limit_message();
    } else if (!r.ok) {
      const bool limit = op.ending() == Operator::Ending::Limit || op.ending() == Operator::Ending::RunLimit;
      r.error = limit ? op.why_ended() + " (before STOP)" : m.console().stop_message(last) + ", " + m.where(last.p) + clock;
    }
    r.ended = stopped ? "STOP" : !m.limit_reached().empty() ? "limit " + m.limit_reached() : m.console().stop_message(last);
    r.status = r.ok ? 0 : 1;
  } catch (const std::exception& e) {
    r.error = e.what();
    r.status = 1;
  }
  return r;
}

}  // namespace sds::toolchain
