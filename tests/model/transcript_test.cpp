// transcript_test.cpp — the memo's Appendix E typed transcript, number by number.
//
// Example: the IDP start types "ODP    3.1312   -0.1079  143.2963"; the memo shows
// "ODP 3.1312 -0.1079 143.2960": Y(1) and Y(2) match to every digit, PB differs in the
// last digit (gasifier-notes A19, unresolved: a misread digit or an SDS arithmetic
// detail). The test asserts the match for every other printed digit and pins PB within
// 0.0005 so that the resisting digit is documented, not hidden.
//
// Known inaccuracies: the P/ lines' last field is F10.6 "0.000050" (the OCR shows
// "0.00005", A18); blank-space runs of the OCR are not compared, only the fields.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "model/run.h"

namespace sds::model {
namespace {

std::vector<std::string> fields(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The first typed line that starts with `prefix`, after index `from`.
std::string find_line(const std::vector<std::string>& paper, const std::string& prefix, size_t from = 0) {
  for (size_t i = from; i < paper.size(); ++i)
    if (paper[i].rfind(prefix, 0) == 0) return paper[i];
  return {};
}

class Transcript : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    RunOptions o;
    o.cycles = 1;
    o.typeouts = true;
    result_ = new RunResult(run_idp_start<double>(read_deck_file(SDS_SOURCE_DIR "/model/data/appendix-e.deck"), o));
  }
  static void TearDownTestSuite() { delete result_; }
  static const std::vector<std::string>& paper() { return result_->paper; }
  static RunResult* result_;
};
RunResult* Transcript::result_ = nullptr;

TEST_F(Transcript, ParameterDumpIsTheTyped1Slash) {
  // memo App. E, "1/" dump (statement 510), every field.
  const std::vector<std::vector<std::string>> memo = {
      {"1/", "60.000000"},
      {"3.270000", "4.480000", "300.000000", "19.700000", "14.120000", "14.700000"},
      {"1.400000", "1.400000", "1.330000", "1.400000", "1.350000"},
      {"0.000050", "70.000000", "293.000000", "200.000000", "1500.000000", "0.000000"},
      {"0.000000", "0.000000", "0.000000", "0.000000"},
      {"7.431500", "63.455000", "9.621000", "6.257000", "5.921000", "0.000000"},
      {"23.570000", "5.250000", "6912.000000"}};
  size_t start = 0;
  while (start < paper().size() && paper()[start].rfind("1/", 0) != 0) ++start;
  ASSERT_LT(start + memo.size(), paper().size());
  for (size_t i = 0; i < memo.size(); ++i) EXPECT_EQ(fields(paper()[start + i]), memo[i]) << "dump line " << i;
  EXPECT_EQ(paper()[start], "1/   60.000000");  // F12.6 columns exactly
}

TEST_F(Transcript, FirstPassTypesD0) {
  // "L1,L2 / 40, / 725.16990": C(40) = D0 = 150*(3.27)**1.33, one-trip DO (A9)
  bool found = false;
  for (size_t i = 0; i + 2 < paper().size(); ++i)
    if (paper()[i] == "L1,L2") {
      EXPECT_EQ(paper()[i + 1], "40,");
      EXPECT_EQ(paper()[i + 2], "  725.16990");
      found = true;
    }
  EXPECT_TRUE(found);
}

TEST_F(Transcript, IdpLine2Slash) {
  EXPECT_EQ(fields(find_line(paper(), "2/")),
            (std::vector<std::string>{"2/", "150.0000", "150.0000", "60.0000", "0.3000", "1.3337", "337.7682", "21.5102"}));
}

TEST_F(Transcript, TheTwoPSlashLines) {
  size_t first = 0;
  while (first < paper().size() && paper()[first].rfind("P/", 0) != 0) ++first;
  ASSERT_LT(first, paper().size());
  EXPECT_EQ(fields(paper()[first]), (std::vector<std::string>{"P/", "0.000050", "0.300", "0.524", "10472.3", "60.000",
                                                              "14.120", "150.000", "0.000050"}));
  EXPECT_EQ(fields(find_line(paper(), "P/", first + 1)),
            (std::vector<std::string>{"P/", "0.000100", "0.300", "1.047", "10472.3", "60.000", "14.120", "150.000",
                                      "0.000050"}));
}

TEST_F(Transcript, CompOutl) {
  EXPECT_EQ(fields(find_line(paper(), "COMP OUTL")),
            (std::vector<std::string>{"COMP", "OUTL", "2.1188", "97.9233", "24.3533", "150.0000"}));
}

TEST_F(Transcript, OdpAndRpm) {
  auto f = fields(find_line(paper(), "ODP"));
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0], "ODP");
  EXPECT_EQ(f[1], "3.1312");
  EXPECT_EQ(f[2], "-0.1079");
  // A19: the memo types 143.2960; double precision gives 143.2963. The first six digits
  // agree; the seventh resists (documented in model/README.md and gasifier-notes A19).
  EXPECT_EQ(f[3].substr(0, 7), "143.296");
  EXPECT_NEAR(std::stod(f[3]), 143.2960, 0.0005);
  EXPECT_EQ(find_line(paper(), " 1666 RPM"), " 1666 RPM");
  ASSERT_EQ(result_->cycles.size(), 1u);
  EXPECT_EQ(result_->cycles[0].mm, 1666);  // a half-cycle figure: PERIOD = X - 0 (A12)
}

TEST_F(Transcript, TypedOrderIsTheMemos) {
  std::vector<std::string> order;
  for (const auto& l : paper())
    for (const char* k : {"1/", "L1,L2", "RESTARTING", "2/", "P/", "COMP OUTL", "ODP", " 1666 RPM"})
      if (l.rfind(k, 0) == 0) order.push_back(k);
  EXPECT_EQ(order, (std::vector<std::string>{"1/", "L1,L2", "RESTARTING", "2/", "P/", "P/", "COMP OUTL", "ODP", " 1666 RPM"}));
}

TEST(TranscriptWeight, TheCardsW23point7DoesNotGiveTheTypedAcceleration) {
  // gasifier-notes A3: only W = 23.57 reproduces 10472.3 and 1666 RPM.
  Deck d = appendix_e_deck();
  d.W = 23.7;
  RunOptions o;
  o.typeouts = true;
  auto r = run_idp_start<double>(d, o);
  std::string p = find_line(r.paper, "P/");
  ASSERT_FALSE(p.empty());
  EXPECT_NE(fields(p)[4], "10472.3");
}

}  // namespace
}  // namespace sds::model

#include <cmath>

#include "model/analysis.h"
#include "model/number39.h"
namespace sds::model {
namespace {
TEST(TranscriptFloat39, TheSds39BitArithmeticTypesTheSameDigits) {
  // The same procedure in the SDS 920's REAL (fortran/float39.h), evaluated in the compiled
  // code's order: every line the emulated program types (tests/listings/twin_test.cpp),
  // so every digit is the memo's except the ODP line's "-0.1078  143.2962" (memo:
  // "-0.1079 143.2960", NOTES.md A19; double gives -0.1079 143.2963).
  RunOptions o;
  o.typeouts = true;
  auto r = run_idp_start<sds::fortran::Real39>(appendix_e_deck(), o);
  EXPECT_EQ(fields(find_line(r.paper, "2/")),
            (std::vector<std::string>{"2/", "150.0000", "150.0000", "60.0000", "0.3000", "1.3337", "337.7682", "21.5102"}));
  EXPECT_EQ(fields(find_line(r.paper, "P/")), (std::vector<std::string>{"P/", "0.000050", "0.300", "0.524", "10472.3",
                                                                         "60.000", "14.120", "150.000", "0.000050"}));
  EXPECT_EQ(fields(find_line(r.paper, "COMP OUTL")),
            (std::vector<std::string>{"COMP", "OUTL", "2.1188", "97.9233", "24.3533", "150.0000"}));
  auto odp = fields(find_line(r.paper, "ODP"));
  ASSERT_EQ(odp.size(), 4u);
  EXPECT_EQ(odp[1], "3.1312");
  EXPECT_EQ(odp[2], "-0.1078");
  EXPECT_EQ(odp[3], "143.2962");
  EXPECT_EQ(find_line(r.paper, " 1666 RPM"), " 1666 RPM");
  bool d0 = false;
  for (const auto& l : r.paper) d0 = d0 || l == "  725.16990";
  EXPECT_TRUE(d0);
}

TEST(TranscriptFloat39, ArithmeticDifferencePerCycleIsTiny) {
  // Real39 − double over an ODP start: truncation moves positions by ~1e-7 in, not more.
  auto e = float39_difference_per_cycle(appendix_e_deck(), 20);
  ASSERT_EQ(e.size(), 20u);
  bool some = false;
  for (const auto& c : e) {
    EXPECT_LT(std::fabs(c.d_y_idp), 1e-6);
    EXPECT_LT(std::fabs(c.d_y_odp), 1e-5);
    some = some || c.d_y_odp != 0;
  }
  EXPECT_TRUE(some);  // the two arithmetics do differ
}
}  // namespace
}  // namespace sds::model
