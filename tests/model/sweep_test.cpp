// sweep_test.cpp — parameter sweeps of the limit cycle (model/sweep.h): the trends the
// physics demands, bad parameters, the CSV's precision and the thread pool's determinism.
//
// Example: F1 = 60:80:5 at the memo's PBREF = 60 gives RPM 1726.6, 1779.1, 1823.7,
// 1861.5, 1900.1 and GHP 14.4 ... 26.3 hp.
//
// Known inaccuracies: the trends are asserted where the memo's method has one limit
// cycle; at PBREF = 50-55 with F1 up to about 65 it has two stable ones (F1 = 65,
// PBREF = 50: 1519 and 1585 RPM, the compressor's outlet opening before or with the
// exhaust ports) and the sweep reports the one its warm-up leads to (docs/MODEL.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/csv.h"
#include "model/sweep.h"

namespace sds::model {
namespace {

std::vector<double> column(const SweepResult& r, double CycleRecord::*field) {
  std::vector<double> v;
  for (const auto& p : r.points) {
    EXPECT_TRUE(p.ok) << p.error;
    // converged, or stopped close to a fixed point at a regime boundary (PBREF = 70: the
    // section map's Newton stops at 4e-4, its jumps there are as large)
    EXPECT_LT(p.limit.residual, 1e-3) << p.limit.message;
    v.push_back(p.cycle.*field);
  }
  return v;
}

void expect_increasing(const std::vector<double>& v, const char* what) {
  for (size_t i = 1; i < v.size(); ++i) EXPECT_GT(v[i], v[i - 1]) << what << " at point " << i;
}

SweepResult sweep(std::vector<std::string> specs, Integrator i = Integrator::kPmc) {
  SweepOptions o;
  for (const auto& s : specs) o.params.push_back(parse_sweep_param(s));
  o.limit.integrator = i;
  return run_sweep(appendix_e_deck(), o);
}

TEST(Sweep, MoreFuelMoreSpeedPowerAndStroke) {
  // More fuel per stroke is more heat per cycle: the piston is thrown further out (ODP
  // stroke up), compresses the bounce air harder, whose hardening gas spring returns it
  // sooner (RPM up); the longer stroke draws more air (YS, eq. 3.1) at a higher TDEL
  // (eq. 3.3), so the receiver fills to a higher PDEL and the nozzle's enthalpy flow,
  // GHP (eq. 3.7), rises. Both integrators agree on all four.
  for (Integrator i : {Integrator::kPmc, Integrator::kAdaptive}) {
    SweepResult r = sweep({"F1=60:80:5"}, i);
    ASSERT_EQ(r.points.size(), 5u);
    expect_increasing(column(r, &CycleRecord::rpm), "RPM");
    expect_increasing(column(r, &CycleRecord::ghp), "GHP");
    expect_increasing(column(r, &CycleRecord::pdel), "PDEL");
    expect_increasing(column(r, &CycleRecord::y_odp), "ODP stroke");
    // SFC falls: GHP grows faster than the fuel (its factor 1 - (PATM/PDEL)^(1-1/G3)
    // grows with PDEL), so each pound of fuel gives more power at higher settings.
    const auto sfc = column(r, &CycleRecord::sfc);
    EXPECT_LT(sfc.back(), sfc.front());
  }
}

TEST(Sweep, HigherBounceReferenceFasterEngine) {
  // PBREF is the bounce cylinder's floor (the spring-loaded valve tops it up to PBREF
  // each compression stroke): more air in the bounce spring makes it stiffer and the
  // piston faster, with more power.
  SweepResult r = sweep({"PBREF=55:70:4"});
  expect_increasing(column(r, &CycleRecord::rpm), "RPM");
  expect_increasing(column(r, &CycleRecord::ghp), "GHP");
}

TEST(Sweep, HeavierPistonSlowerEngine) {
  // The same gas springs with more mass (WK = 386.4/W in eq. 4.6): a lower frequency.
  SweepResult r = sweep({"W=22:25:4"});
  auto rpm = column(r, &CycleRecord::rpm);
  for (size_t k = 1; k < rpm.size(); ++k) EXPECT_LT(rpm[k], rpm[k - 1]);
}

TEST(Sweep, MemoMethodApproachesTheAdaptiveLimitCycleAsTheStepShrinks) {
  // The memo's method is first order in H (the one-step lag of the pressures, A1): its
  // limit cycle's distance from the adaptive one shrinks as H does.
  SweepResult pmc = sweep({"H=1.25e-5:5e-5:3"});
  SweepResult ad = sweep({"H=5e-5:5e-5:1"}, Integrator::kAdaptive);
  const double ref = ad.points[0].cycle.rpm;
  const auto rpm = column(pmc, &CycleRecord::rpm);  // H = 1.25e-5, 3.125e-5, 5e-5
  EXPECT_LT(std::fabs(rpm[0] - ref), std::fabs(rpm[1] - ref));
  EXPECT_LT(std::fabs(rpm[1] - ref), std::fabs(rpm[2] - ref));
  EXPECT_LT(std::fabs(rpm[0] - ref) / ref, 1.5e-2);
}

TEST(Sweep, GridOrderAndValues) {
  SweepOptions o;
  o.params = {parse_sweep_param("f1=60:70:3"), parse_sweep_param("PBREF=60:65:2")};
  o.cycles = 3;  // N-cycle starts: fast
  SweepResult r = run_sweep(appendix_e_deck(), o);
  ASSERT_EQ(r.points.size(), 6u);
  // the first parameter varies slowest
  EXPECT_EQ(r.points[0].values, (std::vector<double>{60, 60}));
  EXPECT_EQ(r.points[1].values, (std::vector<double>{60, 65}));
  EXPECT_EQ(r.points[2].values, (std::vector<double>{65, 60}));
  EXPECT_EQ(r.points[5].values, (std::vector<double>{70, 65}));
  EXPECT_EQ(r.points[3].deck.C[27], 65);
  EXPECT_EQ(r.points[3].deck.C[12], 65);
  EXPECT_EQ(r.points[3].cycle.cycle, 3);
}

TEST(Sweep, BadParametersSayWhatIsWrong) {
  auto message = [](const std::string& spec) {
    try {
      parse_sweep_param(spec);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("FOO=1:2:3").find("unknown parameter FOO"), std::string::npos);
  EXPECT_NE(message("F1").find("NAME=FROM:TO:STEPS"), std::string::npos);
  EXPECT_NE(message("F1=60:80").find("three fields"), std::string::npos);
  EXPECT_NE(message("F1=60:x:5").find("TO \"x\" is not a number"), std::string::npos);
  EXPECT_NE(message("F1=60:80:2.5").find("STEPS"), std::string::npos);
  EXPECT_NE(message("F1=60:80:0").find("STEPS"), std::string::npos);
  EXPECT_NE(message("F1=60:80:1").find("one step needs FROM = TO"), std::string::npos);
  EXPECT_NE(message("W=-5:25:3").find("W must be greater than 0"), std::string::npos);
  EXPECT_NE(message("F1=-1:25:3").find("F1 must not be negative"), std::string::npos);
  EXPECT_NE(message("H=0:1e-4:3").find("H must be greater than 0"), std::string::npos);
  EXPECT_EQ(message("pbref=50:70:3"), "no error");  // names are case-insensitive
  SweepOptions o;
  EXPECT_THROW(run_sweep(appendix_e_deck(), o), ModelError);  // nothing to sweep
  o.params = {parse_sweep_param("F1=60:70:2"), parse_sweep_param("F1=60:70:2")};
  EXPECT_THROW(run_sweep(appendix_e_deck(), o), ModelError);  // twice
  o.params = {parse_sweep_param("F1=60:70:1000"), parse_sweep_param("W=20:25:1000")};
  EXPECT_THROW(run_sweep(appendix_e_deck(), o), ModelError);  // 1e6 points
}

TEST(Sweep, FailingPointIsRecordedNotFatal) {
  SweepOptions o;
  o.params = {parse_sweep_param("W=0.01:23.57:2")};  // a feather-weight piston flies out
  SweepResult r = run_sweep(appendix_e_deck(), o);
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_FALSE(r.points[0].ok);
  EXPECT_NE(r.points[0].error.find("statement"), std::string::npos) << r.points[0].error;
  EXPECT_TRUE(r.points[1].ok);
  std::ostringstream csv;
  write_sweep_csv(csv, r);
  EXPECT_NE(csv.str().find(",\"error: "), std::string::npos);  // quoted: the message has commas
}

TEST(Sweep, SameCsvOnOneThreadAndTwo) {
  SweepOptions o;
  o.params = {parse_sweep_param("F1=65:75:3")};
  o.threads = 1;
  SweepResult a = run_sweep(appendix_e_deck(), o);
  o.threads = 2;
  SweepResult b = run_sweep(appendix_e_deck(), o);
  EXPECT_EQ(a.threads, 1);
  EXPECT_EQ(b.threads, 2);
  for (size_t k = 0; k < a.points.size(); ++k) {
    EXPECT_EQ(a.points[k].cycle.rpm, b.points[k].cycle.rpm);
    EXPECT_EQ(a.points[k].cycle.pdel, b.points[k].cycle.pdel);
    EXPECT_EQ(a.points[k].limit.evaluations, b.points[k].limit.evaluations);
  }
}

TEST(Sweep, CsvHasAHeaderAndRoundTripDoubles) {
  SweepOptions o;
  o.params = {parse_sweep_param("PBREF=60:62:2")};
  SweepResult r = run_sweep(appendix_e_deck(), o);
  std::ostringstream out;
  write_sweep_csv(out, r);
  std::istringstream in(out.str());
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("PBREF,F1,W,H,integrator,method,ok,converged,status,residual,evaluations,seconds,rpm,", 0), 0u);
  std::getline(in, row);
  // every field of the first row, by the header's names
  std::vector<std::string> names, fields;
  for (std::stringstream h(header); std::getline(h, header, ',');) names.push_back(header);
  for (std::stringstream f(row); std::getline(f, header, ',');) fields.push_back(header);
  ASSERT_EQ(names.size(), fields.size()) << row;
  auto field = [&](const std::string& n) {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return fields[i];
    return std::string();
  };
  // the doubles read back exactly
  EXPECT_EQ(std::strtod(field("rpm").c_str(), nullptr), r.points[0].cycle.rpm);
  EXPECT_EQ(std::strtod(field("pdel").c_str(), nullptr), r.points[0].cycle.pdel);
  EXPECT_EQ(std::strtod(field("tdel").c_str(), nullptr), r.points[0].cycle.tdel);
  EXPECT_EQ(std::strtod(field("y_odp").c_str(), nullptr), r.points[0].cycle.y_odp);
  EXPECT_EQ(std::strtod(field("spectral_radius").c_str(), nullptr), r.points[0].limit.spectral_radius);
  EXPECT_EQ(field("PBREF"), "60");
  EXPECT_EQ(field("H"), "5e-05");
  EXPECT_EQ(field("integrator"), "pmc");
  EXPECT_GT(field("rpm").size(), 12u);  // more digits than the typeouts' (1823.7)
}

TEST(Sweep, PlotsArePngAndSvg) {
  SweepOptions o;
  o.params = {parse_sweep_param("F1=60:70:2"), parse_sweep_param("PBREF=60:65:2")};
  o.cycles = 2;
  SweepResult r = run_sweep(appendix_e_deck(), o);
  const std::string dir = std::string(SDS_BINARY_DIR) + "/sweep_plots_test";
  std::filesystem::remove_all(dir);
  auto files = write_sweep_plots(dir, r);
  ASSERT_EQ(files.size(), 12u);
  for (const auto& f : files) {
    ASSERT_TRUE(std::filesystem::exists(f)) << f;
    EXPECT_GT(std::filesystem::file_size(f), 1000u) << f;
  }
  std::ifstream svg(dir + "/sweep-rpm.svg");
  std::stringstream text;
  text << svg.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace sds::model
