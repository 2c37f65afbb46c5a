// compile_test.cpp — the listings through the project's FORTRAN II compiler (fortran/).
//
//   compile(listings/main.f) -> no diagnostics; SUBPROGRAMS REQUIRED = the memo's list;
//   PROGRAM ALLOCATION in the memo's order and spacing (CS, CSM, SC, I, K1 ... YFIRST);
//   COMMON ALLOCATION = the memo's table (77610 C ... 77744 WK).
//
// This checks the listings and the compiler against each other and against the memo's
// compiler output (App. D). listings_test.cpp checks the same tables with its own card
// parser, so a fault is located: in the listing if both fail, in the compiler if only
// this one does.
//
// Known inaccuracies: the compiler's temporaries need not be the original's 8 (the memo's
// CS at 00022), so PROGRAM addresses are compared relative to CS; unit sizes are printed,
// not asserted (the original's code generator is not reproduced word for word).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fortran/compiler.h"

namespace fs = std::filesystem;

namespace {

const fs::path kListings = fs::path(SDS_SOURCE_DIR) / "listings";

sds::fortran::CompileResult compile_file(const std::string& name) {
  std::ifstream f(kListings / name);
  std::stringstream ss;
  ss << f.rdbuf();
  return sds::fortran::compile(ss.str(), name);
}

}  // namespace

TEST(CompileListings, EveryListingCompiles) {
  int n = 0;
  for (auto& e : fs::directory_iterator(kListings)) {
    if (e.path().extension() != ".f") continue;
    auto r = compile_file(e.path().filename().string());
    EXPECT_TRUE(r.ok()) << r.diagnostics.format();
    ASSERT_EQ(r.units.size(), 1u) << e.path();
    std::cout << "  " << r.units[0].name << ": " << r.units[0].words << " words\n";
    ++n;
  }
  EXPECT_EQ(n, 9);
}

TEST(CompileListings, MainProgramTablesAreTheMemos) {
  auto r = compile_file("main.f");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format();
  const auto& u = r.units.at(0);
  EXPECT_EQ(u.subprograms,
            (std::vector<std::string>{"DMATH1", "PENUP", "DACON", "XYAXES", "INTRKPMC", "SQRT",
                                      "ABS", "SETPEN", "PENDOWN", "TIMEPLOT"}));
  // Memo PROGRAM ALLOCATION, readings of NOTES.md M1-M4 (relative to CS = 00022).
  const std::vector<std::pair<std::string, unsigned>> memo = {
      {"CS", 0022},    {"CSM", 0060},   {"SC", 0116},    {"I", 0146},     {"K1", 0147},
      {"K5", 0153},    {"MO", 0154},    {"J1", 0161},    {"J", 0162},     {"JJ", 0163},
      {"MN", 0164},    {"N", 0165},     {"M", 0166},     {"JD", 0171},    {"NN", 0172},
      {"MM", 0173},    {"NL", 0174},    {"L", 0175},     {"IJ", 0176},    {"L1", 0177},
      {"L2", 0200},    {"NO", 0201},    {"IK", 0202},    {"AD", 0203},    {"PNB", 0211},
      {"YOML", 0223},  {"H1", 0237},    {"XA", 0241},    {"T", 0245},     {"PB1", 0251},
      {"PERIOD", 0265}, {"SFC", 0325},  {"AX", 0327},    {"YFIRST", 0341},
  };
  ASSERT_FALSE(u.program.empty());
  unsigned cs = 0;
  for (auto& a : u.program)
    if (a.name == "CS") cs = a.address;
  for (const auto& entry : memo) {
    const std::string& name = entry.first;
    unsigned addr = entry.second;
    auto it = std::find_if(u.program.begin(), u.program.end(),
                           [&](const auto& a) { return a.name == name; });
    ASSERT_NE(it, u.program.end()) << name;
    EXPECT_EQ(it->address - cs, addr - 0022u) << name;
  }
  EXPECT_EQ(u.program.back().name, "YFIRST");
}

TEST(CompileListings, CommonAllocationIsTheMemos) {
  for (const char* file : {"main.f", "accel.f"}) {
    auto r = compile_file(file);
    ASSERT_TRUE(r.ok()) << r.diagnostics.format();
    const auto& c = r.units.at(0).common;
    auto at = [&](const std::string& n) -> unsigned {
      for (auto& a : c)
        if (a.name == n) return a.address;
      ADD_FAILURE() << file << ": " << n << " not in COMMON ALLOCATION";
      return 0;
    };
    EXPECT_EQ(at("C"), 077610u) << file;
    EXPECT_EQ(at("PB"), 077610u) << file;
    EXPECT_EQ(at("Y"), 077626u) << file;
    EXPECT_EQ(at("PINL"), 077716u) << file;
    EXPECT_EQ(at("C0"), 077724u) << file;
    EXPECT_EQ(at("PD01"), 077742u) << file;
    EXPECT_EQ(at("WK"), 077744u) << file;
  }
  auto r = compile_file("main.f");
  const auto& c = r.units.at(0).common;
  auto d = std::find_if(c.begin(), c.end(), [](const auto& a) { return a.name == "D"; });
  ASSERT_NE(d, c.end());
  EXPECT_EQ(d->address, 077560u);  // COMMON 77560-77777
}
