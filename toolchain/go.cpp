// go.cpp — see go.h.
#include "toolchain/go.h"

#include <algorithm>
#include <fstream>
#include <ostream>
#include <stdexcept>

#include "emulator/machine.h"
#include "emulator/operator.h"
#include "toolchain/build_program.h"

namespace {
// listings/procedures/go.op
constexpr const char* kGoProcedure =
#include "toolchain/go_procedure.inc"
    ;
}  // namespace

namespace sds::toolchain {

GoResult go(const GoOptions& o, std::ostream& typewriter, std::ostream& err) {
  GoResult r;
  try {
    loader::LinkResult l = build_program(o.sources, o.runtime_dir, o.memory_words);
    r.map = l.map;
    std::ofstream tty_file;
    if (!o.typewriter.empty()) {
      tty_file.open(o.typewriter);
      if (!tty_file) throw std::runtime_error(o.typewriter + ": cannot write");
    }
    Machine m(o.typewriter.empty() ? typewriter : tty_file, err,
              o.model == "930" ? CpuConfig::sds930() : CpuConfig::sds920());
    m.cpu().memory().resize(o.memory_words);
    load_program(l, m);
    auto attach = [&](const std::string& dev, const std::string& file) {
      if (!file.empty() && !m.console().execute("att " + dev + " " + file))
        throw std::runtime_error("cannot attach " + file + " to " + dev);
    };
    attach("cr", o.cards);
    attach("lpt", o.printer.empty() ? std::string("/dev/stdout") : o.printer);
    attach("ptr", o.tape_in);
    attach("ptp", o.tape_out);
    attach("cp", o.punch);
    // The operator: the procedure given, or go.op's plain one (RUN at every PAUSE, the
    // end at *STOP*).
    Operator op(m, err);
    const std::string e = o.procedure.empty() ? op.parse(kGoProcedure, "go.op") : op.load(o.procedure);
    if (!e.empty()) throw std::runtime_error(e);
    if (o.procedure.empty()) op.limits().instructions = o.max_instructions;
    r.status = op.run();
    r.ok = r.status == 0 && (!o.procedure.empty() || op.ending() == Operator::Ending::Stopped);
    if (!r.ok) {
      r.status = 1;
      if (o.procedure.empty()) r.error = m.console().stop_message(op.last_stop());
    }
    m.sync();
    r.typed = m.typewriter().printed();
    r.emulated_s = m.cpu().seconds();
    m.console().execute("det all");
  } catch (const std::exception& e) {
    r.error = e.what();
    r.status = 1;
  }
  return r;
}

}  // namespace sds::toolchain
