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

#include <cctype>
#include <fstream>

#include "emulator/text.h"
#include "toolchain/build_program.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <regex>
#include <set>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "emulator/machine.h"
#include "fortran/compiler.h"
#include "fortran/float39.h"
#include "fortran/runtime_abi.h"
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
                      "AGX POPD 0112\nALX POPD 0150\n DEF START\nSTART NOP\n" +
                      program + " END START\n";
    auto r = loader::assemble(src, "test.s");
    if (!r.ok()) throw std::runtime_error(r.errors());
    units.insert(units.begin(), *r.unit);
    link = loader::link(units, {});
    if (!link.ok()) throw std::runtime_error("link: " + link.diagnostics[0].message);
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


// A FORMAT in line, as the compiler stores it: BRU around the text, `(`/`)` as `[`/`]`.
std::string format_at(const std::string& label, const std::string& text) {
  return label + " BRU " + label + "E\n BCD " + std::to_string(text.size()) + "," + text + "\n" + label +
         "E HLT\n";
}

// TYPE with one FORMAT and a list of REAL items: the FORMAT rescans, one value a line.
std::string type_reals(const std::string& fmt, const std::vector<Real39>& v, bool integer = false) {
  std::string s = " BRM* 0214\n DATA F1\n";
  for (std::size_t k = 0; k < v.size(); ++k)
    s += std::string(integer ? " XIO V+" : " FIO V+") + std::to_string(integer ? k : 2 * k) + "\n";
  s += " BRM* 0223\n HLT\n" + format_at("F1", fmt) + "V";
  for (const Real39& x : v) {
    if (integer) s += " DATA " + std::to_string(fix(x)) + "\n";
    else s += real_data(x);
  }
  return s;
}

std::vector<Real39> sample_values() {
  std::vector<Real39> v = {Real39(0.0), Real39(0.3), Real39(-0.3), Real39(60.0), Real39(150.0),
                           Real39(1.0e-5), Real39(0.5), Real39(-1.0), Real39(99999.99995),
                           Real39(0.00004999), Real39(123456.789), Real39(-7.25)};
  unsigned seed = 12345;
  for (int k = 0; k < 60; ++k) {
    seed = seed * 1103515245u + 12345u;
    const double m = static_cast<double>(seed >> 8) / 16777216.0;
    const int e = static_cast<int>((seed >> 3) % 15) - 7;
    double x = m;
    for (int j = 0; j < (e < 0 ? -e : e); ++j) x = e < 0 ? x / 10 : x * 10;
    v.push_back(Real39((seed & 1) ? -x : x));
  }
  return v;
}

std::string expected_lines(const std::vector<Real39>& v, const std::function<std::string(Real39)>& f) {
  std::string s;
  for (const Real39& x : v) s += f(x) + "\r\n";
  return s;
}

TEST(RuntimeIo, FixedOutputIsDigitExactWithTheTwin) {
  const auto v = sample_values();
  IoRun r(type_reals("[F16.6]", v));
  ASSERT_EQ(r.stop.reason, StopReason::Halt) << r.stop.message << r.err.str();
  EXPECT_EQ(r.typed, expected_lines(v, [](Real39 x) { return format_f(x, 16, 6); }));
  IoRun r2(type_reals("[F10.4]", v));
  EXPECT_EQ(r2.typed, expected_lines(v, [](Real39 x) { return format_f(x, 10, 4); }));
}

TEST(RuntimeIo, ExponentOutputIsDigitExactWithTheTwin) {
  auto v = sample_values();
  v.push_back(Real39(1.0e30));
  v.push_back(Real39(-2.5e-40));
  v.push_back(Real39(9.9999999999));
  IoRun r(type_reals("[E16.7]", v));
  ASSERT_EQ(r.stop.reason, StopReason::Halt) << r.stop.message << r.err.str();
  EXPECT_EQ(r.typed, expected_lines(v, [](Real39 x) { return format_e(x, 16, 7); }));
}

TEST(RuntimeIo, WideRangeOutputIsDigitExactWithTheTwin) {
  // 150 values from 1E-75 to 1E75, through E12.4, E16.8, E20.11; then F8.0 and F5.1.
  unsigned seed = 777;
  std::vector<Real39> v;
  for (int k = 0; k < 150; ++k) {
    seed = seed * 1103515245u + 12345u;
    const long double m = 0.1L + 0.9L * static_cast<long double>(seed >> 8) / 16777216.0L;
    const int e = static_cast<int>((seed >> 2) % 151) - 75;
    long double x = m;
    for (int j = 0; j < (e < 0 ? -e : e); ++j) x = e < 0 ? x / 10 : x * 10;
    v.push_back(Real39::from_long_double((seed & 1) ? -x : x));
  }
  for (const auto& [w, d] : {std::pair{12, 4}, std::pair{16, 8}, std::pair{20, 11}}) {
    const std::string fmt = "[E" + std::to_string(w) + "." + std::to_string(d) + "]";
    IoRun r(type_reals(fmt, v), {}, 20000000);
    ASSERT_EQ(r.stop.reason, StopReason::Halt) << r.stop.message;
    std::string want;
    for (const Real39& x : v) {
      std::string err;
      want += format_e(x, w, d, &err) + "\r\n";
    }
    EXPECT_EQ(r.typed, want) << fmt;
  }
  std::vector<Real39> small(v.begin(), v.begin() + 40);
  for (const auto& [w, d] : {std::pair{8, 0}, std::pair{5, 1}}) {
    IoRun r(type_reals("[F" + std::to_string(w) + "." + std::to_string(d) + "]", small), {}, 20000000);
    EXPECT_EQ(r.typed, expected_lines(small, [w = w, d = d](Real39 x) { return format_f(x, w, d); }));
  }
}

TEST(RuntimeIo, IntegerOutputIsDigitExactWithTheTwin) {
  std::vector<Real39> v = {Real39(0), Real39(7), Real39(-7), Real39(1000000), Real39(8388607),
                           Real39(-8388607), Real39(12345), Real39(-100)};
  IoRun r(type_reals("[I9]", v, true));
  ASSERT_EQ(r.stop.reason, StopReason::Halt) << r.stop.message;
  EXPECT_EQ(r.typed, expected_lines(v, [](Real39 x) { return format_i(fix(x), 9); }));
  IoRun narrow(type_reals("[I3]", {Real39(12345)}, true));
  EXPECT_EQ(narrow.typed, "123\r\n");  // too wide: the leftmost w characters (fortran2.md §11 #1)
}

TEST(RuntimeIo, TextSlashGroupsAndRescanAsTheMemo) {
  // (/$2/$7F10.4): an empty line first, then `2/` and the seven values (memo App. E).
  std::vector<Real39> v = {Real39(150.0), Real39(0.3), Real39(1.0), Real39(2.0), Real39(3.0),
                           Real39(4.0), Real39(5.0)};
  IoRun r(type_reals("[/$2/$7F10.4]", v));
  std::string want = "\r\n2/";
  for (const Real39& x : v) want += format_f(x, 10, 4);
  EXPECT_EQ(r.typed, want + "\r\n");
  // Nested groups, H text, X, and a rescan from the last outer group.
  IoRun g(type_reals("[3HAB=,2[I2,1X],$;$]", {Real39(1), Real39(2), Real39(3), Real39(4)}, true));
  EXPECT_EQ(g.typed, "AB= 1  2 ;\r\n 3  4 ;\r\n");
  // Parentheses inside $...$ are stored as [ ] by the compiler and print so.
  IoRun t(type_reals("[$X[1]=$F6.2]", {Real39(2.5)}));
  EXPECT_EQ(t.typed, "X[1]=  2.50\r\n");
}

TEST(RuntimeIo, StopTypesStopAndRunRestartsThroughLocationOne) {
  IoRun r(" BRM* 0203\n");
  EXPECT_EQ(r.stop.reason, StopReason::Halt);
  EXPECT_EQ(r.typed, "\r\n*STOP*\r\n");
  r.resume();  // RUN: location 1 -> SYSINI types LOADING COMPLETE and halts
  EXPECT_EQ(r.typed, "\r\n*STOP*\r\nLOADING COMPLETE\r\n");
  EXPECT_EQ(r.stop.reason, StopReason::Halt);
  // with MAINGO set (the loader's job), the next RUN starts the main program again
  r.m.cpu().memory().write(r.link.entries.at("MAINGO"), r.link.entries.at("START"));
  r.resume();
  EXPECT_EQ(r.typed, "\r\n*STOP*\r\nLOADING COMPLETE\r\n\r\n*STOP*\r\n");
}

TEST(RuntimeIo, DevicesNotReadyAndTooManyArguments) {
  // PRINT with no paper: ERR PRNT 211SYS, halt; RUN after attaching prints the line.
  const std::string dir = std::string(SDS_BINARY_DIR) + "/rtio_";
  IoRun r(" BRM* 0211\n DATA F1\n BRM* 0223\n HLT\n" + format_at("F1", "[$ OK$]"));
  EXPECT_NE(r.typed.find("ERR PRNT 211SYS"), std::string::npos) << r.typed << r.stop.message;
  std::string err;
  ASSERT_TRUE(r.m.printer().attach(dir + "lpt2.txt", err)) << err;
  r.resume();
  r.m.finish();
  EXPECT_EQ(slurp(dir + "lpt2.txt"), "OK\n");
  // 21 actual arguments: the table at 071/072 holds 20
  std::string many = " XFA I\n";
  for (int k = 0; k < 20; ++k) many += " XNA I\n";
  IoRun a(many + " HLT\nI DATA 0\n");
  EXPECT_NE(a.typed.find("ERR SIZE"), std::string::npos) << a.typed;
}

std::string accept_ix(const std::string& fmt, const std::string& slot = "0207") {
  return " DEF I,X\n BRM* " + slot + "\n DATA F1\n XIO I\n FIO X\n BRM* 0223\n HLT\n" + format_at("F1", fmt) +
         "I DATA 077\nX DATA 077,077\n";
}

TEST(RuntimeIo, AcceptCommaEndsAFieldEarly) {
  IoRun r(accept_ix("[I3,F12.6]"), "3,150.,\r");
  ASSERT_EQ(r.stop.reason, StopReason::Halt) << r.stop.message;
  EXPECT_EQ(r.cell("I"), 3u);
  const Real39 want = *parse_real("150.");
  EXPECT_EQ(r.m.cpu().memory().read(r.link.entries.at("X")), want.lo());
  EXPECT_EQ(r.m.cpu().memory().read(r.link.entries.at("X") + 1), want.hi());
  EXPECT_EQ(r.typed, "3,150.,\r\n");  // the keyboard's own copy
}

TEST(RuntimeIo, AcceptCarriageReturnZeroesTheRemainingItems) {
  IoRun r(accept_ix("[I3,F12.6]"), "-42\r");
  EXPECT_EQ(r.cell("I"), static_cast<Word>(-42) & kWordMask);
  EXPECT_EQ(r.m.cpu().memory().read(r.link.entries.at("X") + 1), 0u);
}

TEST(RuntimeIo, DecimalInputIsBitExactWithTheTwin) {
  const char* fields[] = {"1.0E-5", "3.14159265358", "-2.5E3", "1.5-3", "  7 5 . 2 5", "0.1",
                          "123456789012345", "6.02E23", "-0.000001", "1E+2"};
  for (const char* f : fields) {
    IoRun r(accept_ix("[I1,F20.0]"), std::string("0,") + f + "\r");
    // the first field (I) is `0`, the second is the number
    const Real39 want = *parse_real(f);
    const Word a = r.link.entries.at("X");
    EXPECT_EQ(r.m.cpu().memory().read(a), want.lo()) << f;
    EXPECT_EQ(r.m.cpu().memory().read(a + 1), want.hi()) << f;
  }
  // F12.2 with no point: two implied decimals
  IoRun r(accept_ix("[I1,F12.2]"), "1,12345\r");
  const Real39 want = *parse_real("12345", 2);
  EXPECT_EQ(r.m.cpu().memory().read(r.link.entries.at("X") + 1), want.hi());
}

TEST(RuntimeIo, RandomDecimalInputIsBitExactWithTheTwin) {
  // 120 random numbers, one a record: (F24.0) rescans, so each item reads a new line.
  unsigned seed = 4242;
  auto rnd = [&](unsigned n) {
    seed = seed * 1103515245u + 12345u;
    return (seed >> 8) % n;
  };
  std::vector<std::string> texts;
  for (int k = 0; k < 120; ++k) {
    std::string t = rnd(3) == 0 ? "-" : rnd(4) == 0 ? "+" : "";
    const unsigned digits = 1 + rnd(14), point = rnd(digits + 2);
    for (unsigned d = 0; d < digits; ++d) {
      if (d == point) t += '.';
      t += static_cast<char>('0' + rnd(10));
    }
    switch (rnd(4)) {
      case 0: t += "E" + std::string(rnd(2) ? "-" : "") + std::to_string(rnd(40)); break;
      case 1: t += std::string(rnd(2) ? "-" : "+") + std::to_string(rnd(12)); break;
      default: break;
    }
    texts.push_back(t);
  }
  std::string prog = " DEF V\n BRM* 0207\n DATA F1\n", keys;
  for (std::size_t k = 0; k < texts.size(); ++k) {
    prog += " FIO V+" + std::to_string(2 * k) + "\n";
    keys += texts[k] + "\r";
  }
  IoRun r(prog + " BRM* 0223\n HLT\n" + format_at("F1", "[F24.0]") + "V BSS " + std::to_string(2 * texts.size()) + "\n",
          keys, 20000000);
  ASSERT_EQ(r.stop.reason, StopReason::Halt) << r.stop.message;
  const Word v = r.link.entries.at("V");
  for (std::size_t k = 0; k < texts.size(); ++k) {
    const Real39 want = *parse_real(texts[k]);
    EXPECT_EQ(r.m.cpu().memory().read(v + 2 * static_cast<Word>(k)), want.lo()) << texts[k];
    EXPECT_EQ(r.m.cpu().memory().read(v + 2 * static_cast<Word>(k) + 1), want.hi()) << texts[k];
  }
  EXPECT_EQ(r.typed.find("ERR"), std::string::npos) << r.typed;
}

TEST(RuntimeIo, IntegerInputAsTheTwinAndItsOverflow) {
  const std::vector<std::string> texts = {"0", "7", "-7", "+15", " 1 2 3", "8388607", "-8388608", "0042", "-0"};
  std::string prog = " DEF V\n BRM* 0207\n DATA F1\n", keys;
  for (std::size_t k = 0; k < texts.size(); ++k) {
    prog += " XIO V+" + std::to_string(k) + "\n";
    keys += texts[k] + "\r";
  }
  IoRun r(prog + " BRM* 0223\n HLT\n" + format_at("F1", "[I10]") + "V BSS 9\n", keys);
  for (std::size_t k = 0; k < texts.size(); ++k)
    EXPECT_EQ(r.m.cpu().memory().read(r.link.entries.at("V") + static_cast<Word>(k)),
              static_cast<Word>(*parse_int(texts[k])) & kWordMask)
        << texts[k];
  EXPECT_EQ(r.typed.find("ERR"), std::string::npos);
  for (const char* big : {"8388608", "-8388609", "123456789"}) {
    ASSERT_FALSE(parse_int(big).has_value());
    IoRun o(accept_ix("[I10,F12.6]"), std::string(big) + "\r");
    EXPECT_NE(o.typed.find("ERR INOV 207SYS"), std::string::npos) << big << ": " << o.typed;
  }
}

TEST(RuntimeIo, MalformedNumberAtTheTypewriterNamesTheRoutineAndHalts) {
  IoRun r(accept_ix("[I3,F12.6]"), "3X,1.0\r");
  EXPECT_EQ(r.stop.reason, StopReason::Halt);
  EXPECT_NE(r.typed.find("ERR ICHR 207SYS"), std::string::npos) << r.typed;
  IoRun e(accept_ix("[I3,F12.6]"), "1,1.0E\r");
  EXPECT_NE(e.typed.find("ERR ICHR 207SYS"), std::string::npos) << e.typed;
}

TEST(RuntimeIo, ListLongerThanAFormatWithoutFieldsAndBadFormatCharacters) {
  IoRun r(type_reals("[$ONLY TEXT$]", {Real39(1.0)}));
  EXPECT_NE(r.typed.find("ERR EIOL 214SYS"), std::string::npos) << r.typed;
  EXPECT_EQ(r.stop.reason, StopReason::Halt);
  IoRun f(type_reals("[F10.4,Q]", {Real39(1.0), Real39(2.0)}));
  EXPECT_NE(f.typed.find("ERR FCHR 214SYS"), std::string::npos) << f.typed;
  IoRun d(type_reals("[F70.61]", {Real39(1.0)}));
  EXPECT_NE(d.typed.find("ERR FCHR 214SYS"), std::string::npos) << d.typed;
  // the widest fields still convert as the twin does
  IoRun w(type_reals("[F80.60,E30.11]", {Real39(-0.3), Real39(-0.3)}));
  EXPECT_EQ(w.typed, format_f(Real39(-0.3), 80, 60) + format_e(Real39(-0.3), 30, 11) + "\r\n");
}

TEST(RuntimeIo, SenseLightsAreSoftwareAndTestingTurnsThemOff) {
  const std::string prog =
      " DEF R1,R2,R3\n LDA =3\n BRM* 0227\n LDA =3\n BRM* 0205\n BRU ON1\n BRU OFF1\n"
      "ON1 MIN R1\nOFF1 LDA =3\n BRM* 0205\n BRU ON2\n BRU OFF2\nON2 MIN R2\nOFF2 LDA =24\n BRM* 0227\n"
      " LDA =0\n BRM* 0227\n LDA =24\n BRM* 0205\n BRU ON3\n BRU OFF3\nON3 MIN R3\nOFF3 HLT\n"
      "R1 DATA 0\nR2 DATA 0\nR3 DATA 0\n";
  IoRun r(prog);
  EXPECT_EQ(r.cell("R1"), 1u);  // light 3 was on
  EXPECT_EQ(r.cell("R2"), 0u);  // ... and the test turned it off
  EXPECT_EQ(r.cell("R3"), 0u);  // SENSE LIGHT 0 cleared light 24
  EXPECT_EQ(r.m.cpu().memory().read(075), 0u);
  IoRun bad(" LDA =25\n BRM* 0227\n HLT\n");
  EXPECT_NE(bad.typed.find("ERR SNLT"), std::string::npos);
  IoRun zero(" LDA =0\n BRM* 0205\n BRU *+1\n BRU *+1\n HLT\n");
  EXPECT_NE(zero.typed.find("ERR IFSL"), std::string::npos);
  // magnetic tape: none on this machine
  IoRun tape(" LDA =3\n BRM* 0220\n DATA 0\n BRM* 0223\n HLT\n");
  EXPECT_NE(tape.typed.find("ERR MTAP 220SYS"), std::string::npos) << tape.typed;
  tape.resume();
  EXPECT_EQ(tape.stop.reason, StopReason::Halt);
  EXPECT_NE(tape.m.cpu().regs().p, 0u);
  EXPECT_EQ(tape.typed.find("LOADING"), std::string::npos);
}

TEST(RuntimeIo, SenseSwitchReadsTheBreakpointSwitches) {
  const std::string prog = " DEF R\n LDA =2\n BRM* 0204\n BRU SET\n BRU RESET\nSET LDA =1\n STA R\n HLT\n"
                           "RESET LDA =2\n STA R\n HLT\nR DATA 0\n";
  {
    IoRun r(prog);
    EXPECT_EQ(r.cell("R"), 2u);  // switch 2 reset
  }
  {
    IoRun r(prog, {}, 0);
    r.m.cpu().set_breakpoint_switch(2, true);
    r.resume();
    EXPECT_EQ(r.cell("R"), 1u);  // switch 2 set
  }
  IoRun r(" LDA =5\n BRM* 0204\n BRU *+1\n BRU *+1\n HLT\n");
  EXPECT_NE(r.typed.find("ERR IFSS"), std::string::npos);
}

TEST(RuntimeIo, ComputedGoToAndItsIndexCheck) {
  const std::string prog = " DEF R\n LDA =2\n BRM* 0206\n DATA 3\n BRU L1\n BRU L2\n BRU L3\n"
                           "L1 LDA =1\n BRU OUT\nL2 LDA =2\n BRU OUT\nL3 LDA =3\nOUT STA R\n HLT\nR DATA 0\n";
  IoRun r(prog);
  EXPECT_EQ(r.cell("R"), 2u);
  IoRun bad(" LDA =4\n BRM* 0206\n DATA 2\n BRU *+1\n BRU *+1\n HLT\n");
  EXPECT_NE(bad.typed.find("ERR CGTO"), std::string::npos);
}

TEST(RuntimeIo, ArgumentsPrologueAndChecks) {
  // CALL S(X, I): FFA X; XNA I; BRM S. S: BRM* 0201; FSD SX; XSD SI; BRM* 0202; LDA* SI ...
  const std::string prog =
      " DEF R\n FFA X\n XNA I\n BRM S\n HLT\nS DATA 0\n BRM* 0201\n FSD SX\n XSD SI\n BRM* 0202\n"
      " LDA* SI\n STA R\n BRR S\nSX BSS 2\nSI BSS 2\nR DATA 0\nI DATA 17\nX DATA 1,020000000\n";
  IoRun r(prog);
  EXPECT_EQ(r.cell("R"), 17u);
  EXPECT_EQ(r.typed, "");
  IoRun bad(" XFA I\n BRM S\n HLT\nS DATA 0\n BRM* 0201\n FSD SX\n BRM* 0202\n BRR S\nSX BSS 2\nI DATA 1\n");
  EXPECT_NE(bad.typed.find("ERR ARGM"), std::string::npos) << bad.typed;
  IoRun many(" XFA I\n XNA I\n BRM S\n HLT\nS DATA 0\n BRM* 0201\n XSD SX\n BRM* 0202\n BRR S\nSX BSS 2\nI DATA 1\n");
  EXPECT_NE(many.typed.find("ERR ARGN"), std::string::npos) << many.typed;
}

TEST(RuntimeIo, DoWithAStepAndAssignedGoTo) {
  // DO 10 J=1,10,3: S = S + J  ->  J = 1, 4, 7, 10: S = 22
  const std::string prog =
      " DEF S\n LDA =1\n STA J\nBODY LDA S\n ADD J\n STA S\n LDA =3\n DOX =10\n DATA J\n BRU EXIT\n"
      " BRU BODY\nEXIT ALX M\n BRU THERE\n AGX M\n HLT\nTHERE LDA =5\n ADD S\n STA S\n HLT\nS DATA 0\nJ DATA 0\nM DATA 0\n";
  IoRun r(prog);
  EXPECT_EQ(r.cell("S"), 27u);
}

TEST(RuntimeIo, ReadCardsAndReadingPastTheLastCard) {
  const std::string prog = " DEF I,X\n BRM* 0216\n DATA F1\n XIO I\n FIO X\n BRM* 0223\n HLT\n"
                           " BRM* 0216\n DATA F1\n XIO I\n FIO X\n BRM* 0223\n HLT\n" +
                           format_at("F1", "[I4,F8.2]") + "I DATA 0\nX DATA 0,0\n";
  IoRun r(prog);  // no cards: the first READ reports the empty hopper
  EXPECT_NE(r.typed.find("ERR LCRD 216SYS"), std::string::npos) << r.typed;
  r.m.card_reader().attach_cards(io::text_to_cards("  12  3.5   \n", "deck"), {"deck"});
  r.resume();  // the operator loaded the card and pressed RUN
  EXPECT_EQ(r.stop.reason, StopReason::Halt) << r.stop.message;
  EXPECT_EQ(r.cell("I"), 12u);
  const Real39 want = *parse_real("3.5", 2);
  EXPECT_EQ(r.m.cpu().memory().read(r.link.entries.at("X") + 1), want.hi());
  r.resume();  // the second READ: past the last card
  EXPECT_NE(r.typed.rfind("ERR LCRD 216SYS"), r.typed.find("ERR LCRD 216SYS")) << r.typed;
}

TEST(RuntimeIo, PrintHonoursColumnOneAndPunchTapeEndsWithCarriageReturn) {
  const std::string dir = std::string(SDS_BINARY_DIR) + "/rtio_";
  {
    IoRun r(" BRM* 0211\n DATA F1\n XIO I\n BRM* 0223\n HLT\n" + format_at("F1", "[$0N=$I3]") + "I DATA 5\n",
            {}, 0);
    std::string err;
    ASSERT_TRUE(r.m.printer().attach(dir + "lpt.txt", err)) << err;
    r.resume();
    r.m.finish();
    EXPECT_EQ(slurp(dir + "lpt.txt"), "\nN=  5\n");
  }
  {
    IoRun r(" BRM* 0213\n DATA F1\n XIO I\n BRM* 0223\n HLT\n" + format_at("F1", "[I3]") + "I DATA 42\n", {}, 0);
    std::string err;
    ASSERT_TRUE(r.m.tape_punch().attach(dir + "ptp.bin", err)) << err;
    r.resume();
    r.m.finish();
    const std::string t = slurp(dir + "ptp.bin");
    ASSERT_EQ(t.size(), 16u) << r.stop.message << r.err.str() << r.typed;
    // 12 blank leader frames, then blank 060, 4, 2, CR 052 with odd parity in 0100
    for (int k = 0; k < 12; ++k) EXPECT_EQ(t[k], 0);
    const unsigned want[] = {060, 04, 02, 052};
    for (int k = 0; k < 4; ++k) {
      const unsigned f = static_cast<unsigned char>(t[12 + k]);
      EXPECT_EQ(f & 077u, want[k]);
      EXPECT_EQ(__builtin_popcount(f) % 2, 1) << "odd parity";
    }
  }
}

TEST(RuntimeIo, AcceptTapeReadsARecordUpToCarriageReturn) {
  IoRun r(accept_ix("[I3,F12.6]", "0210"), {}, 0);
  std::vector<std::uint8_t> tape;
  auto frame = [](unsigned c) {
    unsigned p = 0;
    for (unsigned b = c; b; b >>= 1) p ^= b & 1;
    return static_cast<std::uint8_t>(c | (p ? 0 : 0100));
  };
  for (int k = 0; k < 5; ++k) tape.push_back(0);
  for (unsigned c : {07u, 073u, 02u, 033u, 05u, 052u}) tape.push_back(frame(c));  // 7,2.5 CR
  for (int k = 0; k < 5; ++k) tape.push_back(0);
  r.m.tape_reader().attach_bytes(tape, "t.ptp");
  r.resume();
  EXPECT_EQ(r.cell("I"), 7u);
  EXPECT_EQ(r.m.cpu().memory().read(r.link.entries.at("X") + 1), parse_real("2.5")->hi());
}

TEST(RuntimeIo, WholeArrayInAList) {
  IoRun r(" BRM* 0214\n DATA F1\n LDX =0\n XFA A\n XNA 3\n BRM* 0233\n BRM* 0223\n HLT\n" + format_at("F1", "[3I3]") +
          "A DATA 1,2,3\n");
  EXPECT_EQ(r.typed, "  1  2  3\r\n");
}

TEST(RuntimeIo, EmulatedTimeOfATypicalTypeStatement) {
  // The memo's breakpoint typeout: about 45 characters, "3-4 seconds" (memo §5.1).
  IoRun r(" BRM* 0214\n DATA F1\n XIO I\n FIO X\n FIO X\n FIO X\n BRM* 0223\n HLT\n" +
          format_at("F1", "[$I=$I3,$  X=$F12.6,$  Y=$F12.6,$  Z=$E14.6]") + "I DATA 3\nX" + real_data(Real39(60.0)));
  EXPECT_EQ(r.typed, "I=  3  X=   60.000000  Y=   60.000000  Z=  0.600000E 02\r\n");
  const double s = r.seconds;
  // the same statement with an infinitely fast typewriter: the run-time's own time
  IoRun fast(" BRM* 0214\n DATA F1\n XIO I\n FIO X\n FIO X\n FIO X\n BRM* 0223\n HLT\n" +
                 format_at("F1", "[$I=$I3,$  X=$F12.6,$  Y=$F12.6,$  Z=$E14.6]") + "I DATA 3\nX" +
                 real_data(Real39(60.0)),
             {}, 0);
  fast.m.typewriter().char_seconds = 0;
  fast.resume();
  std::printf("  of which the run-time's conversions and scanning: %.3f s (%llu instructions)\n",
              fast.m.cpu().seconds(), static_cast<unsigned long long>(fast.m.cpu().instructions()));
  RecordProperty("type_compute_seconds", std::to_string(fast.m.cpu().seconds()));
  EXPECT_GT(fast.m.cpu().seconds(), 0.01);
  EXPECT_LT(fast.m.cpu().seconds(), s);
  // one conversion each, typewriter infinitely fast: (time with n items - time with none) / n
  auto per_item = [](const std::string& fmt, const std::string& item, const std::string& data) {
    auto run = [&](int n) {
      std::string prog = " BRM* 0214\n DATA F1\n";
      for (int k = 0; k < n; ++k) prog += item;
      IoRun r(prog + " BRM* 0223\n HLT\n" + format_at("F1", fmt) + data, {}, 0);
      r.m.typewriter().char_seconds = 0;
      r.resume();
      return r.m.cpu().seconds();
    };
    return (run(8) - run(0)) / 8;
  };
  const std::string x = "X" + real_data(Real39(60.0)) + "I DATA 1666\n";
  const double f = per_item("[F12.6]", " FIO X\n", x), e = per_item("[E14.6]", " FIO X\n", x),
               i = per_item("[I5]", " XIO I\n", x);
  std::printf("  per item on the 920: F12.6 %.1f ms, E14.6 %.1f ms, I5 %.1f ms\n", f * 1e3, e * 1e3, i * 1e3);
  RecordProperty("f12_6_ms", std::to_string(f * 1e3));
  EXPECT_GT(e, f);  // E scales by a power of ten first
  EXPECT_GT(f, i);
  Word words = 0;
  for (const auto& u : r.link.units)
    if (u.name == "STMT" || u.name == "IO" || u.name == "FMT" || u.name == "CONV") words += u.size + u.absolute_words;
  std::printf("  the I/O and statement half: %u words\n", static_cast<unsigned>(words));
  std::printf("TYPE of 4 items (I3, 2 F12.6, E14.6), %zu characters: %.3f s emulated (%llu instructions)\n", r.typed.size(), s,
              static_cast<unsigned long long>(r.m.cpu().instructions()));
  RecordProperty("type_seconds", std::to_string(s));
  EXPECT_GT(s, 0.5);
  EXPECT_LT(s, 8.0);
}

TEST(RuntimeIo, FloatingDoAndScaleFactor) {
  // DOF: X = 0.5, 1.25, 2.0 (step 0.75, limit 2.0): three passes, N = 3, X = 2.75 after.
  std::string prog = " DEF N\n LDP X0\n STD X\nBODY MIN N\n LDP ST\n DOF LIM\n DATA X\n BRU EXIT\n BRU BODY\n"
                     "EXIT BRM* 0214\n DATA F1\n FIO X\n BRM* 0223\n HLT\n" +
                     format_at("F1", "[F6.2,2PF9.2,-1PF7.3]") + "N DATA 0\nX BSS 2\nX0" + real_data(Real39(0.5)) +
                     "ST" + real_data(Real39(0.75)) + "LIM" + real_data(Real39(2.0));
  prog = "DOF POPD 0111\nLDP POPD 0125\nSTD POPD 0107\n" + prog;
  IoRun r(prog);
  EXPECT_EQ(r.cell("N"), 3u);
  EXPECT_EQ(r.typed, "  2.75\r\n");
  // 2P multiplies by 100 on F output, -1P divides by 10
  IoRun p(type_reals("[F6.2,2PF9.2,-1PF7.3]", {Real39(1.5), Real39(1.5), Real39(1.5)}));
  EXPECT_EQ(p.typed, "  1.50   150.00  0.150\r\n");
}

TEST(RuntimeIo, AcceptFillsHollerithTextOfTheFormat) {
  // ACCEPT 10 / TYPE 10 with 10 FORMAT ($.....$,3HABC): the operator's text is typed back.
  IoRun r(" BRM* 0207\n DATA F1\n BRM* 0223\n BRM* 0214\n DATA F1\n BRM* 0223\n HLT\n" +
          format_at("F1", "[$.....$,3HABC]"), "HELLO X\r");
  EXPECT_EQ(r.typed, "HELLO X\r\nHELLO X \r\n");
}

TEST(RuntimeIo, AlphanumericFieldsAndABadCard) {
  IoRun a(" DEF W\n BRM* 0207\n DATA F1\n XIO W\n BRM* 0223\n BRM* 0214\n DATA F1\n XIO W\n BRM* 0223\n HLT\n" +
              format_at("F1", "[A3]") + "W DATA 0\n",
          "XY\r");
  EXPECT_EQ(a.cell("W"), (067u << 18) | (070u << 12) | (060u << 6) | 060u);  // X Y blank blank
  EXPECT_EQ(a.typed, "XY\r\nXY \r\n");
  // a malformed number on a card names READ's routine
  IoRun r(" BRM* 0216\n DATA F1\n XIO I\n BRM* 0223\n HLT\n" + format_at("F1", "[I4]") + "I DATA 0\n", {}, 0);
  r.m.card_reader().attach_cards(io::text_to_cards(" 1Z2\n", "bad"), {"bad"});
  r.resume();
  EXPECT_NE(r.typed.find("ERR ICHR 216SYS"), std::string::npos) << r.typed;
  EXPECT_EQ(r.stop.reason, StopReason::Halt);
}

TEST(RuntimeIo, PunchWritesEightyColumnCards) {
  const std::string path = std::string(SDS_BINARY_DIR) + "/rtio_cp.cbn";
  IoRun r(" BRM* 0212\n DATA F1\n XIO I\n FIO X\n BRM* 0223\n HLT\n" + format_at("F1", "[I4,F8.2]") +
              "I DATA 12\nX" + real_data(Real39(3.5)),
          {}, 0);
  std::string err;
  ASSERT_TRUE(r.m.card_punch().attach(path, err)) << err;
  r.resume();
  r.m.finish();
  EXPECT_EQ(r.stop.reason, StopReason::Halt) << r.stop.message << r.err.str();
  auto cards = io::read_deck(path);
  ASSERT_EQ(cards.size(), 1u);
  // read back through the card reader and READ (I4,F8.2)
  IoRun back(" DEF I,X\n BRM* 0216\n DATA F1\n XIO I\n FIO X\n BRM* 0223\n HLT\n" + format_at("F1", "[I4,F8.2]") +
                 "I DATA 0\nX DATA 0,0\n",
             {}, 0);
  back.m.card_reader().attach_cards(cards, {"punched"});
  back.resume();
  EXPECT_EQ(back.cell("I"), 12u);
  EXPECT_EQ(back.m.cpu().memory().read(back.link.entries.at("X") + 1), Real39(3.5).hi());
}

// The run-time against fortran/runtime_abi.h: every POP and every statement slot the
// compiler can call is filled (BRU to a handler), and the POPD lines of this half name the
// codes of the one table.
TEST(RuntimeIo, EveryPopAndStatementSlotIsFilledAsTheAbiSays) {
  IoRun r(" HLT\n", {}, 0);
  const loader::Image& im = r.link.image;
  for (const abi::Pop& p : abi::kPops) {
    EXPECT_TRUE(im.loaded[p.code]) << p.name;
    EXPECT_EQ(im.words[p.code] >> 15, 01u) << p.name << ": not a BRU";
  }
  for (std::uint32_t slot : {abi::kSysPrologue, abi::kSysArgCheck, abi::kSysStop, abi::kSysIfSenseSwitch,
                             abi::kSysIfSenseLight, abi::kSysComputedGoTo, abi::kSysAccept, abi::kSysAcceptTape,
                             abi::kSysPrint, abi::kSysPunch, abi::kSysPunchTape, abi::kSysType, abi::kSysRewind,
                             abi::kSysRead, abi::kSysReadTape, abi::kSysReadInputTape, abi::kSysWriteTape,
                             abi::kSysWriteOutputTape, abi::kSysEndOfList, abi::kSysBackspace, abi::kSysEndFile,
                             abi::kSysSenseLight, abi::kSysArrayItem}) {
    EXPECT_TRUE(im.loaded[slot]) << abi::sys_routine_name(slot);
    EXPECT_EQ(im.words[slot] >> 15, 01u) << abi::sys_routine_name(slot);
  }
  for (Word cell : {abi::kRestart, abi::kArgWritePtr, abi::kArgReadPtr, abi::kConstOne, abi::kArgTableBase,
                    abi::kArgTableSize, abi::kSenseLights, abi::kConstTagBit, abi::kMessageTyper + 1})
    EXPECT_TRUE(im.loaded[cell]) << std::oct << cell;
  EXPECT_EQ(im.words[abi::kConstAddrMask], 037777u);
  EXPECT_EQ(im.words[abi::kConstTagBit], abi::kIndexTag);
  for (const char* f : {"stmt.s", "io.s", "fmt.s", "conv.s"}) {
    std::istringstream in(slurp(std::string(SDS_SOURCE_DIR) + "/fortran/runtime/" + f));
    int popds = 0;
    for (std::string line; std::getline(in, line);) {
      std::istringstream w(line);
      std::string name, op, code;
      if (line.empty() || line[0] == ' ' || line[0] == '*' || !(w >> name >> op >> code) || op != "POPD") continue;
      ++popds;
      const abi::Pop* p = abi::find_pop(name);
      ASSERT_NE(p, nullptr) << f << ": " << name;
      EXPECT_EQ(std::stoul(code, nullptr, 8), p->code) << f << ": " << name;
    }
    if (std::string(f) != "fmt.s") {
      EXPECT_GT(popds, 0) << f;
    }
  }
}

// ---------------------------------------------------------------- the compiler's corpus
// Every tests/fortran/corpus/*.f compiled by fortran/compiler.h, linked with the whole
// run-time (stmt io fmt conv fp math, the math*.s decks as a library), run on the Machine; the typewriter's text before
// *STOP* must be the program's .out. PAUSE halts are continued (RUN) as an operator would.
struct CorpusRun {
  std::string typed, error;
  bool ran = false;
};

CorpusRun run_fortran(const std::string& source, const std::string& name) {
  CorpusRun cr;
  // The same toolchain as `sds920 go` (toolchain/build_program.h): compile, assemble,
  // link with the run-time's resident units and library decks.
  std::string file;
  for (char c : name) file += std::isalnum(static_cast<unsigned char>(c)) || c == '.' ? c : '_';
  const std::filesystem::path path = std::filesystem::path(testing::TempDir()) / (file.substr(0, 60) + ".f");
  std::ofstream(path) << source;
  loader::LinkResult l;
  try {
    l = sds::toolchain::build_program({path}, std::filesystem::path(SDS_SOURCE_DIR) / "fortran" / "runtime");
  } catch (const std::exception& e) {
    cr.error = e.what();
    return cr;
  }
  std::ostringstream out, err;
  Machine m(out, err);
  m.set_echo_typewriter(false);
  loader::load_image(l.image, m.cpu());
  for (int halts = 0; halts < 20; ++halts) {
    Stop st = m.cpu().run(20000000);
    m.sync();
    cr.typed = m.typewriter().printed();
    if (cr.typed.find("*STOP*") != std::string::npos) break;
    if (st.reason != StopReason::Halt) {
      cr.error = "stopped: " + st.message + " at " + std::to_string(st.p) + " " + err.str();
      return cr;
    }
  }
  cr.ran = true;
  return cr;
}

std::string normalise(std::string s) {
  std::string o = text::without_cr(s);
  const std::size_t st = o.find("\n*STOP*");
  if (st != std::string::npos) o.erase(st);
  while (!o.empty() && o.back() == '\n') o.pop_back();
  while (!o.empty() && o.front() == '\n') o.erase(0, 1);
  return o;
}

TEST(RuntimeCorpus, CompiledProgramsTypeTheirExpectedOutput) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(SDS_SOURCE_DIR) / "tests/fortran/corpus";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".f") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  int pass = 0;
  std::set<std::string> failed;
  std::string report;
  for (const fs::path& f : files) {
    fs::path out = f;
    out.replace_extension(".out");
    CorpusRun r = run_fortran(slurp(f.string()), f.filename().string());
    const std::string want = normalise(slurp(out.string()));
    if (r.ran && normalise(r.typed) == want) {
      ++pass;
    } else {
      failed.insert(f.filename().string());
      report += f.filename().string() + ": " + (r.error.empty() ? "typed\n" + normalise(r.typed) + "\nwanted\n" + want : r.error) + "\n";
    }
  }
  std::printf("corpus: %d of %zu programs type their expected output\n%s", pass, files.size(), report.c_str());
  EXPECT_GE(files.size(), 40u);
  EXPECT_TRUE(failed.empty()) << report;
}

// Every FORMAT of the memo's program (listings/*.f) drives a TYPE of twelve values
// without a run-time error, and types all its $...$ text (parentheses as brackets).
TEST(RuntimeCorpus, EveryFormatOfTheMemosProgramRuns) {
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(SDS_SOURCE_DIR) / "listings")) {
    if (e.path().extension() != ".f") continue;
    std::istringstream in(slurp(e.path().string()));
    std::vector<std::string> cards;
    for (std::string c; std::getline(in, c);) cards.push_back(c);
    auto body = [](const std::string& c) {
      std::string b = c.size() > 6 ? c.substr(6, 66) : "";
      while (!b.empty() && b.back() == ' ') b.pop_back();
      return b;
    };
    for (std::size_t k = 0; k < cards.size(); ++k) {
      const std::string& card = cards[k];
      if (card.empty() || card[0] == 'C' || card.size() < 7) continue;
      std::string stmt = body(card);
      const std::size_t f = stmt.find("FORMAT(");
      if (f == std::string::npos) continue;
      stmt = stmt.substr(f);
      for (std::size_t j = k + 1; j < cards.size() && cards[j].size() > 6 && cards[j][0] != 'C' &&
                                  cards[j][5] != ' ' && cards[j][5] != '0';
           ++j)
        stmt += body(cards[j]);
      ++n;
      // a FORMAT with no data field (text only) is typed with an empty list, as the memo does
      std::string outside;
      bool in_text = false;
      for (char c : stmt) {
        if (c == '$') in_text = !in_text;
        else if (!in_text) outside += c;
      }
      const bool fields = std::regex_search(outside, std::regex("[FEIA][0-9]"));
      const std::string src =
          "      DIMENSION V(12)\n      DO 1 I=1,12\n    1 V(I)=FLOAT(I)*1.5\n" +
          std::string(fields ? "      TYPE 10,(V(I),I=1,12)\n" : "      TYPE 10\n") + "   10 " + stmt.substr(0, 66) + "\n" +
          (stmt.size() > 66 ? "     1" + stmt.substr(66) + "\n" : std::string()) + "      STOP\n      END\n";
      CorpusRun r = run_fortran(src, e.path().filename().string() + " " + stmt);
      EXPECT_TRUE(r.ran) << stmt << "\n" << r.error;
      EXPECT_EQ(r.typed.find("ERR"), std::string::npos) << stmt << "\n" << r.typed;
      for (std::size_t a = stmt.find('$'); a != std::string::npos; a = stmt.find('$', a + 1)) {
        const std::size_t b = stmt.find('$', a + 1);
        if (b == std::string::npos) break;
        std::string text = stmt.substr(a + 1, b - a - 1);
        for (char& c : text) c = c == '(' ? '[' : c == ')' ? ']' : c;
        EXPECT_NE(r.typed.find(text), std::string::npos) << stmt << "\n" << r.typed;
        a = b;
      }
    }
  }
  EXPECT_GE(n, 30);
}
}  // namespace
}  // namespace sds::fortran
