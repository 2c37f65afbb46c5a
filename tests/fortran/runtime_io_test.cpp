// runtime_io_test.cpp — the run-time's I/O and statement half (fortran/runtime/io.s, fmt.s,
// conv.s, stmt.s) on the emulated 920 with its typewriter, tape and card devices.
//
//   IoRun r(" BRM* 0214\n DATA F1\n BRM* 0223\n HLT\nF1 BRU *+3\n BCD 8,[$HI$]\n");
//   r.typed == "HI\r\n"
//
// Each test is a small assembly program written as the compiler writes it (fortran2.md
// §5.4: `BRM* 0214; <FORMAT address>; XIO I; FIO X; BRM* 0223`), linked with the run-time
// units and the arithmetic POPs (fp.s), run on sds::Machine; what the devices received
// is compared with the text the memo's typeouts and fortran/float39.cpp's format_f /
// format_e / format_i / parse_real give. Numbers in the programs are rendered from
// Real39 so the test and the twin cannot disagree about a constant.
//
// Known inaccuracies: the programs are hand-written in the compiler's patterns rather
// than compiled, so a change of code generation is not caught here.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "emulator/machine.h"
#include "fortran/float39.h"
#include "loader/assembler.h"
#include "loader/image.h"
#include "loader/linker.h"

namespace sds::fortran {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// "DATA lo,hi" of a REAL constant, low word (exponent) first as memory holds it.
std::string real_data(Real39 v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " DATA 0%o,0%o\n", static_cast<unsigned>(v.lo()), static_cast<unsigned>(v.hi()));
  return buf;
}

struct IoRun {
  std::ostringstream out, err;
  Machine m{out, err};
  std::string typed;
  Stop stop;
  loader::LinkResult link;
  double seconds = 0;

  explicit IoRun(const std::string& program, const std::string& keys = {},
                 std::uint64_t max_instructions = 2000000) {
    std::vector<loader::ObjectUnit> units;
    for (const char* f : {"stmt.s", "io.s", "fmt.s", "conv.s", "fp.s"}) {
      const std::string path = std::string(SDS_SOURCE_DIR) + "/fortran/runtime/" + f;
      auto r = loader::assemble(slurp(path), path);
      if (!r.ok()) throw std::runtime_error(r.errors());
      units.push_back(*r.unit);
    }
    std::string src = " IDENT MAIN\nXIO POPD 0120\nFIO POPD 0121\nFFA POPD 0115\nXFA POPD 0114\n"
                      "XNA POPD 0116\nFNA POPD 0117\nXSD POPD 0100\nFSD POPD 0101\nDOX POPD 0110\n"
                      "AGX POPD 0112\nALX POPD 0150\nSTART NOP\n" +
                      program + " END START\n";
    auto r = loader::assemble(src, "test.s");
    if (!r.ok()) throw std::runtime_error(r.errors());
    units.insert(units.begin(), *r.unit);
    link = loader::link(units, {});
    for (const std::string& e : link.errors) throw std::runtime_error("link: " + e);
    loader::load_image(link.image, m.cpu());
    m.set_echo_typewriter(false);
    if (!keys.empty()) {
      std::string e;
      if (!m.typewriter().type(keys, m.cpu().cycles(), e)) throw std::runtime_error(e);
    }
    stop = m.cpu().run(max_instructions);
    m.sync();
    typed = m.typewriter().printed();
    seconds = m.cpu().seconds();
  }
  Word cell(const std::string& name) {
    auto it = link.entries.find(name);
    if (it == link.entries.end()) throw std::runtime_error(name + " not defined");
    return m.cpu().memory().read(it->second);
  }
  // Continue after a halt (the operator presses RUN).
  void resume() {
    stop = m.cpu().run(2000000);
    m.sync();
    typed = m.typewriter().printed();
  }
};

// TYPE 10,I,X with 10 FORMAT ($I=$I3,F12.6)
std::string type_ix(const std::string& fmt, int i, Real39 x) {
  return " BRM* 0214\n DATA F1\n XIO I\n FIO X\n BRM* 0223\n HLT\nF1 BRU F1E\n BCD " +
         std::to_string(fmt.size()) + "," + fmt + "\nF1E HLT\nI DATA " + std::to_string(i) + "\nX" +
         real_data(x);
}

TEST(RuntimeIo, TypeIntegerAndFixedAsTheMemo) {
  IoRun r(type_ix("[$I=$I3,F12.6]", 3, Real39(60.0)));
  EXPECT_EQ(r.stop.reason, StopReason::Halt) << r.stop.message << r.err.str();
  EXPECT_EQ(r.typed, "I=  3   60.000000\r\n");
}

}  // namespace
}  // namespace sds::fortran
