// build_program.cpp — see build_program.h.
#include "toolchain/build_program.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fortran/compiler.h"
#include "loader/assembler.h"
#include "loader/image.h"

namespace fs = std::filesystem;

namespace sds::toolchain {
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
    auto c = fortran::compile(slurp(p), p.string());
    if (!c.ok()) throw std::runtime_error(c.diagnostics.format());
    for (const fortran::CompiledUnit& u : c.units) units.push_back(assemble_file(u.assembly, p.string() + ".s"));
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
  auto l = loader::link(units, library, opt);
  if (!l.ok()) {
    std::string e;
    for (auto& s : l.errors) e += "link: " + s + "\n";
    throw std::runtime_error(e);
  }
  return l;
}

void load_program(const loader::LinkResult& l, Machine& m) { loader::load_image(l.image, m.cpu()); }

}  // namespace sds::toolchain
