// transcript_test.cpp — the 1965 run through listings/reproduce.h (the same function as
// `sds920 reproduce`): the inner-dead-point start of memo Appendix E against its typed
// transcript, the outer-dead-point start against the native model, the map's COMMON.
//
// Known inaccuracies: the ODP line differs from the transcript in the last digit of
// Y(2) and PB (NOTES.md A19), so it is compared with a tolerance of 2 units of the last
// typed digit.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "listings/reproduce.h"
#include "model/run.h"

namespace {

// The lines of `text` that start with `prefix` (after leading blanks).
std::vector<std::string> lines_starting(const std::string& text, const std::string& prefix) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    size_t b = line.find_first_not_of(' ');
    if (b != std::string::npos && line.compare(b, prefix.size(), prefix) == 0) out.push_back(line);
  }
  return out;
}

std::vector<double> numbers(const std::string& line) {
  std::vector<double> v;
  std::istringstream in(line);
  std::string w;
  while (in >> w) {
    char* end = nullptr;
    double d = std::strtod(w.c_str(), &end);
    if (end && *end == 0) v.push_back(d);
  }
  return v;
}

}  // namespace

TEST(Transcript, InnerDeadPointStartAsTheMemoTypedIt) {
  sds::listings::ReproduceOptions opt;
  opt.mode = "idp";
  opt.root = SDS_SOURCE_DIR;
  auto r = sds::listings::reproduce(opt);
  ASSERT_TRUE(r.ok) << r.message;
  const std::string& o = r.transcript;
  std::cout << "  920 time " << r.emulated_s << " s\n";
  EXPECT_EQ(r.error_halts, 0) << o;  // no ERR halts: every CALL passes what it should

  // The map: COMMON 77560-77777 as the memo's (C at 77610, D at 77560).
  EXPECT_NE(r.map.find("77610 C\t77600 A\t77570 B\t77560 D"), std::string::npos) << r.map;
  EXPECT_NE(r.map.find("77744 WK"), std::string::npos);
  // First attempt (idp-start.txt step 13): D0 typed by TYPE C(L1) TO C(L2).
  EXPECT_NE(o.find("  725.16990"), std::string::npos);
  // Second attempt: the lines of memo App. E.
  auto two = lines_starting(o, "2/");
  ASSERT_EQ(two.size(), 1u) << o;
  EXPECT_EQ(two[0], "2/  150.0000  150.0000   60.0000    0.3000    1.3337  337.7682   21.5102");
  auto p = lines_starting(o, "P/");
  ASSERT_GE(p.size(), 2u);
  EXPECT_EQ(p[0], "P/    0.000050    0.300    0.524   10472.3   60.000   14.120  150.000  0.000050");
  EXPECT_EQ(p[1], "P/    0.000100    0.300    1.047   10472.3   60.000   14.120  150.000  0.000050");
  auto comp = lines_starting(o, "COMP OUTL");
  ASSERT_EQ(comp.size(), 1u);
  EXPECT_EQ(comp[0], "COMP OUTL    2.1188   97.9233   24.3533  150.0000");
  auto odp = lines_starting(o, "ODP");
  ASSERT_EQ(odp.size(), 1u);
  auto v = numbers(odp[0]);
  ASSERT_EQ(v.size(), 3u) << odp[0];
  EXPECT_DOUBLE_EQ(v[0], 3.1312);
  EXPECT_NEAR(v[1], -0.1079, 0.00021) << odp[0] << " (NOTES.md A19)";
  EXPECT_NEAR(v[2], 143.2960, 0.00021) << odp[0] << " (NOTES.md A19)";
  EXPECT_EQ(lines_starting(o, "1666 RPM").size(), 1u) << o;
}

// 40 engine cycles of the outer-dead-point start agree with the native model: RPM as
// typed exactly, ODP stroke within 2e-4 in (4 decimals typed), bounce pressure 0.01 psi.
TEST(Transcript, OuterDeadPointStartAgreesWithTheNativeModel) {
  sds::listings::ReproduceOptions opt;
  opt.mode = "odp";
  opt.cycles = 40;
  opt.root = SDS_SOURCE_DIR;
  auto r = sds::listings::reproduce(opt);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.cycles.size(), 40u);
  EXPECT_EQ(r.error_halts, 0) << r.transcript;
  sds::model::RunOptions mo;
  mo.cycles = 40;
  auto native = sds::model::run_odp_start<double>(sds::model::appendix_e_deck(), mo);
  ASSERT_GE(native.cycles.size(), 40u);
  for (std::size_t i = 0; i < 40; ++i) {
    EXPECT_EQ(r.cycles[i].rpm, native.cycles[i].mm) << "cycle " << i + 1;
    EXPECT_NEAR(r.cycles[i].y_odp, native.cycles[i].y_odp, 2e-4) << "cycle " << i + 1;
    EXPECT_NEAR(r.cycles[i].pb_odp, native.cycles[i].pb_odp, 0.01) << "cycle " << i + 1;
  }
  // The 920's time per engine cycle with the dead-point and breakpoint typeouts on, with
  // the 1963 run-time's POPs and argument POPs and the 1965-66 library's functions and
  // 202SYS: 165.1 s = 2.75 min
  // (memo §5.1: "about 2.5 minutes per cycle with type-outs"; the goal is within 15 %).
  // A breakpoint typeout (S SW 3) takes 4.0 s at 12.5 characters a second (memo: "3 to 4").
  const double per = (r.cycles.back().emulated_s - r.cycles.front().emulated_s) / 39;
  EXPECT_NEAR(per / 60, 2.5, 0.15 * 2.5) << per << " s per engine cycle";
  EXPECT_NEAR(per, 165.1, 0.5);
  EXPECT_GE(r.breakpoint_typeout_s, 3.0);
  EXPECT_LE(r.breakpoint_typeout_s, 4.1);
}
