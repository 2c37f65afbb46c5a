// go.cpp — see go.h.
#include "fortran/go.h"

#include <algorithm>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "emulator/machine.h"
#include "emulator/operator.h"
#include "fortran/compiler.h"
#include "loader/assembler.h"
#include "loader/image.h"

namespace fs = std::filesystem;

namespace sds::fortran {
namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  if (!f) throw std::runtime_error(p.string() + ": cannot read");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

loader::ObjectUnit assemble_file(const std::string& text, const std::string& name) {
  auto a = loader::assemble(text, name);
  if (!a.ok()) throw std::runtime_error(a.errors());
  return *a.unit;
}

}  // namespace

loader::LinkResult build_program(const std::vector<fs::path>& sources, const fs::path& runtime_dir,
                                 std::size_t memory_words) {
  std::vector<loader::ObjectUnit> units, library;
  for (const fs::path& p : sources) {
    if (p.extension() == ".s") {
      units.push_back(assemble_file(slurp(p), p.string()));
      continue;
    }
    auto c = compile(slurp(p), p.string());
    if (!c.ok()) throw std::runtime_error(c.diagnostics.format());
    for (const CompiledUnit& u : c.units) units.push_back(assemble_file(u.assembly, p.string() + ".s"));
  }
  std::vector<std::string> resident = {"stmt.s", "io.s", "fmt.s", "conv.s", "fp.s", "math.s"};
  std::vector<std::string> decks;
  for (const auto& e : fs::directory_iterator(runtime_dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("math", 0) != 0 || e.path().extension() != ".s" || n == "math.s") continue;
    (slurp(e.path()).find("AORG") != std::string::npos ? resident : decks).push_back(n);
  }
  std::sort(decks.begin(), decks.end());
  for (const std::string& f : resident) units.push_back(assemble_file(slurp(runtime_dir / f), (runtime_dir / f).string()));
  for (const std::string& f : decks) library.push_back(assemble_file(slurp(runtime_dir / f), (runtime_dir / f).string()));
  loader::LinkOptions opt;
  opt.memory_words = memory_words;
  opt.original_loader = true;  // the 1966 FORTRAN loader's map (issue 13): main at 03206
  auto l = loader::link(units, library, opt);
  if (!l.ok()) {
    std::string e;
    for (auto& s : l.errors) e += "link: " + s + "\n";
    throw std::runtime_error(e);
  }
  return l;
}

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
    loader::load_image(l.image, m.cpu());
    auto attach = [&](const std::string& dev, const std::string& file) {
      if (!file.empty() && !m.console().execute("att " + dev + " " + file))
        throw std::runtime_error("cannot attach " + file + " to " + dev);
    };
    attach("cr", o.cards);
    attach("lpt", o.printer.empty() ? std::string("/dev/stdout") : o.printer);
    attach("ptr", o.tape_in);
    attach("ptp", o.tape_out);
    attach("cp", o.punch);
    if (!o.procedure.empty()) {
      Operator op(m, err);
      if (std::string e = op.load(o.procedure); !e.empty()) throw std::runtime_error(e);
      r.status = op.run();
      r.ok = r.status == 0;
    } else {
      std::uint64_t budget = o.max_instructions;
      for (;;) {
        const std::uint64_t before = m.cpu().instructions();
        Stop st = m.cpu().run(budget);
        m.sync();
        budget -= std::min(budget, m.cpu().instructions() - before);
        const std::string& typed = m.typewriter().printed();
        if (typed.find("*STOP*") != std::string::npos) {
          r.ok = true;
          break;
        }
        if (st.reason == StopReason::Halt) {
          const Word next = m.cpu().memory().read(m.cpu().regs().p);
          if ((next & 077700000) == 002000000) {  // PAUSE n: HLT then NOP n
            err << "[go] PAUSE " << (next & 037777) << ": RUN\n";
            continue;
          }
        }
        r.error = m.console().stop_message(st);
        r.status = 1;
        break;
      }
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

}  // namespace sds::fortran
