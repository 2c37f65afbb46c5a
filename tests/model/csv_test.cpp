// csv_test.cpp — the model's CSV output (model/csv.h): every double reads back exactly.
//
// Example: the per-cycle CSV of `sds920 model odp --csv` gives cycle 1's ghp as
// 3.4113823469801816 (it gave 3.4114), and std::strtod of that is the model's double.
//
// Known inaccuracies: none.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "model/analysis.h"
#include "model/csv.h"
#include "model/run.h"

namespace sds::model {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream s(line);
  for (std::string x; std::getline(s, x, ',');) f.push_back(x);
  return f;
}

TEST(Csv, ShortestRoundTripAndQuoting) {
  EXPECT_EQ(csv_double(0.1), "0.1");
  EXPECT_EQ(csv_double(1.0 / 3), "0.3333333333333333");
  EXPECT_EQ(std::strtod(csv_double(1.0 / 3).c_str(), nullptr), 1.0 / 3);
  EXPECT_EQ(csv_double(NAN), "nan");
  EXPECT_EQ(csv_double(-INFINITY), "-inf");
  CsvRow r;
  r << 1 << 2.5 << "a, b" << "say \"x\"" << true;
  EXPECT_EQ(r.str(), "1,2.5,\"a, b\",\"say \"\"x\"\"\",1");
}

TEST(Csv, PerCycleCsvReadsBackExactly) {
  RunOptions o;
  o.cycles = 3;
  auto r = run_odp_start<double>(appendix_e_deck(), o);
  std::ostringstream out;
  write_cycles_csv(out, r.cycles);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  const auto names = split(line);
  ASSERT_EQ(names.at(7), "ghp");
  for (const CycleRecord& c : r.cycles) {
    ASSERT_TRUE(std::getline(in, line));
    const auto f = split(line);
    ASSERT_EQ(f.size(), names.size());
    EXPECT_EQ(std::stoi(f[0]), c.cycle);
    EXPECT_EQ(std::strtod(f[1].c_str(), nullptr), c.y_idp);
    EXPECT_EQ(std::strtod(f[2].c_str(), nullptr), c.y_odp);
    EXPECT_EQ(std::strtod(f[3].c_str(), nullptr), c.rpm);
    EXPECT_EQ(std::strtod(f[4].c_str(), nullptr), c.pdel);
    EXPECT_EQ(std::strtod(f[7].c_str(), nullptr), c.ghp);
    EXPECT_EQ(std::strtod(f[11].c_str(), nullptr), c.period);
  }
}

TEST(Csv, ErrorCsvReadsBackExactly) {
  auto e = pmc_error_per_cycle(appendix_e_deck(), 2);
  std::ostringstream out;
  write_errors_csv(out, e);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "cycle,y_idp,y_odp,rpm,d_y_idp,d_y_odp,d_time,d_pdel,d_pb_odp");
  std::getline(in, line);
  const auto f = split(line);
  EXPECT_EQ(std::strtod(f[5].c_str(), nullptr), e[0].d_y_odp);
  EXPECT_EQ(std::strtod(f[8].c_str(), nullptr), e[0].d_pb_odp);
}

}  // namespace
}  // namespace sds::model
