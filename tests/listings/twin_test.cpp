// twin_test.cpp — the native model in the 39-bit arithmetic (model/, fortran/float39.h)
// types every line the emulated program types (listings/reproduce.h), digit for digit:
// the inner-dead-point start of Appendix E and 40 cycles of the outer-dead-point start.
//
// Example: `sds920 reproduce odp --cycles 40` and `sds920 model odp --float39 --typeouts
// --cycles 40` type the same 406 non-blank lines, from "1/   60.000000" to " 1558 RPM".
//
// The model follows the compiled code's order of evaluation (model/intrkpmc.h,
// model/program.h) and its constants are the original compiler's (compiler_real), so
// every POP gets the operands the 920 gets. Known inaccuracies: the model reads no
// integer card and no scale factors, so the emulated paper's "  2" (MO, FORMAT 510) and
// "MN,CSM ..." (statement 353, the plotter's scale) are left out before comparing; blank
// lines and trailing blanks are not compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "listings/reproduce.h"
#include "model/number39.h"
#include "model/run.h"

namespace {

using sds::fortran::Real39;

std::vector<std::string> non_blank(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (std::string l : lines) {
    while (!l.empty() && (l.back() == '\r' || l.back() == ' ')) l.pop_back();
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

// The emulated paper without the lines the model has no data for (see the header).
std::vector<std::string> emulated(const std::string& transcript) {
  std::vector<std::string> out, lines = non_blank(split(transcript));
  bool dump = false;
  for (const std::string& l : lines) {
    if (l.rfind("1/", 0) == 0) dump = true;
    else if (dump && l == "  2") continue;  // MO, I3 at the end of FORMAT 510
    if (l.rfind("MN,CSM", 0) == 0) continue;
    out.push_back(l);
  }
  return out;
}

// Every line, in order; the count of lines that differ is the measure of the twin.
int differing_lines(const std::vector<std::string>& program, const std::vector<std::string>& model) {
  int differ = 0;
  const std::size_t n = std::min(program.size(), model.size());
  for (std::size_t i = 0; i < n; ++i)
    if (program[i] != model[i]) {
      ++differ;
      ADD_FAILURE() << "line " << i + 1 << "\n  program: " << program[i] << "\n  model:   " << model[i];
    }
  return differ + static_cast<int>(std::max(program.size(), model.size()) - n);
}

TEST(Twin, InnerDeadPointStartTypesTheProgramsDigits) {
  sds::listings::ReproduceOptions opt;
  opt.mode = "idp";
  opt.root = SDS_SOURCE_DIR;
  auto r = sds::listings::reproduce(opt);
  ASSERT_TRUE(r.ok) << r.message;
  sds::model::RunOptions mo;
  mo.typeouts = true;
  auto m = sds::model::run_idp_start<Real39>(sds::model::appendix_e_deck(), mo);
  const auto program = emulated(r.transcript), model = non_blank(m.paper);
  EXPECT_EQ(program.size(), 35u);
  EXPECT_EQ(model.size(), program.size());
  EXPECT_EQ(differing_lines(program, model), 0);
  // The line the memo types as "ODP 3.1312 -0.1079 143.2960" (NOTES.md A19).
  EXPECT_NE(std::find(model.begin(), model.end(), "ODP    3.1312   -0.1078  143.2962"), model.end());
}

TEST(Twin, FortyCyclesOfTheOuterDeadPointStartTypeTheProgramsDigits) {
  sds::listings::ReproduceOptions opt;
  opt.mode = "odp";
  opt.cycles = 40;
  opt.root = SDS_SOURCE_DIR;
  auto r = sds::listings::reproduce(opt);
  ASSERT_TRUE(r.ok) << r.message;
  sds::model::RunOptions mo;
  mo.cycles = 40;
  mo.typeouts = true;
  auto m = sds::model::run_odp_start<Real39>(sds::model::appendix_e_deck(), mo);
  auto program = emulated(r.transcript);
  // The emulated run goes on typing after the 40th RPM line until the operator stops it.
  std::size_t last = 0, rpm = 0;
  for (std::size_t i = 0; i < program.size(); ++i)
    if (program[i].find(" RPM") != std::string::npos && ++rpm == 40) last = i;
  ASSERT_EQ(rpm >= 40 ? 1 : 0, 1);
  program.resize(last + 1);
  const auto model = non_blank(m.paper);
  EXPECT_EQ(program.size(), 406u);
  EXPECT_EQ(model.size(), program.size());
  EXPECT_EQ(differing_lines(program, model), 0);
}

}  // namespace
