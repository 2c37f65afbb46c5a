// build_program.cpp — see build_program.h.
#include "toolchain/build_program.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fortran/compiler.h"
#include "loader/assembler.h"
#include "loader/image.h"
#include "loader/object_file.h"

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

std::vector<loader::ObjectUnit> object_units(const std::vector<fs::path>& sources) {
  std::vector<loader::ObjectUnit> units;
  for (const fs::path& p : sources) {
    if (p.extension() == ".s") {
      units.push_back(assemble_file(slurp(p), p.string()));
    } else if (p.extension() == ".f") {
      auto c = fortran::compile(slurp(p), p.string());
      if (!c.ok()) throw std::runtime_error(c.diagnostics.format());
      for (const fortran::CompiledUnit& u : c.units) units.push_back(assemble_file(u.assembly, p.string() + ".s"));
    } else {
      std::ifstream f(p, std::ios::binary);
      if (!f) throw std::runtime_error(p.string() + ": cannot read");
      const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
      std::vector<Diagnostic> errors;
      loader::read_object_bytes(bytes, p.string(), units, errors);
      if (!errors.empty()) {
        std::string e;
        for (const Diagnostic& x : errors) e += x.str();
        throw std::runtime_error(e);
      }
    }
  }
  return units;
}

loader::LinkResult link_with_runtime(std::vector<loader::ObjectUnit> units, std::vector<loader::ObjectUnit> library,
                                     const fs::path& runtime_dir, std::size_t memory_words) {
  std::vector<std::string> resident = {"stmt.s", "io.s", "fmt.s", "conv.s", "fp.s", "math.s"};
  std::vector<std::string> decks;
  std::error_code ec;
  if (!fs::is_directory(runtime_dir, ec)) throw std::runtime_error(runtime_dir.string() + ": no run-time folder");
  for (const auto& e : fs::directory_iterator(runtime_dir)) {
    const std::string n = e.path().filename().string();
    const bool deck = n.rfind("math", 0) == 0 || n.rfind("lib", 0) == 0;  // mathsqrt.s, libexit.s
    if (!deck || e.path().extension() != ".s" || n == "math.s") continue;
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
    // IBM 704 FORTRAN II names the SDS library did not have (fortran2.md §3.8), and its own.
    static const std::pair<const char*, const char*> kIbmNames[] = {
        {"LOGF", "ALOGF"}, {"XFIXF", "IFIXF"}, {"FIXF", "IFIXF"}, {"XABSF", "IABSF"}, {"XSIGNF", "ISIGNF"}};
    std::string e;
    for (const Diagnostic& d : l.diagnostics) {
      std::string line = d.str();
      for (auto [ibm, sds] : kIbmNames)
        if (line.find("undefined external " + std::string(ibm) + " ") != std::string::npos && !line.empty() &&
            line.back() == '\n')
          line.insert(line.size() - 1, std::string(" -- an IBM 704 name; the SDS library's is ") + sds);
      e += "link: " + line;
    }
    throw std::runtime_error(e);
  }
  return l;
}

loader::LinkResult build_program(const std::vector<fs::path>& sources, const fs::path& runtime_dir,
                                 std::size_t memory_words) {
  return link_with_runtime(object_units(sources), {}, runtime_dir, memory_words);
}

void load_program(const loader::LinkResult& l, Machine& m) { loader::load_image(l.image, m.cpu()); }

}  // namespace sds::toolchain
