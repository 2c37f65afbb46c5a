// The SDS software pack's golden runs (../shared/sds-software, README §5): each
// golden/S*/simh.sim runs unchanged; for S1-S5 the typewriter text, printer file,
// punched decks and the registers at every halt equal SIMH's, in 930 and 920 mode.
// The pack is read-only and never copied into the project: the test copies the decks
// it needs to a temporary folder and runs there, as SIMH would from the pack's top.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>

#include "emulator/machine.h"

#include "tests/common/shared.h"

using namespace sds;
namespace fs = std::filesystem;

namespace {
const fs::path kPack = sds::test::shared_dir() / "sds-software";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A writable copy of the pack's decks, programs and golden scripts.
struct PackCopy {
  fs::path dir;
  fs::path old_cwd = fs::current_path();
  PackCopy() {
    dir = fs::temp_directory_path() / ("sds_golden_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* sub : {"decks", "programs", "golden"})
      fs::copy(kPack / sub, dir / sub, fs::copy_options::recursive);
    for (auto& e : fs::recursive_directory_iterator(dir))
      fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
    fs::current_path(dir);
  }
  ~PackCopy() {
    fs::current_path(old_cwd);
    fs::remove_all(dir);
  }
};

// "halt P A B X OV" rows of final-state.txt.
std::map<int, std::string> golden_halts(const fs::path& f) {
  std::map<int, std::string> h;
  std::istringstream in(slurp(f));
  std::regex row(R"(^(\d+)\s+([0-7]+)\s+([0-7]+)\s+([0-7]+)\s+([0-7]+)\s+([01])\s)");
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_search(l, m, row)) h[std::stoi(m[1])] = m[2].str() + " " + m[3].str() + " " + m[4].str() + " " + m[5].str() + " " + m[6].str();
  }
  return h;
}

// The registers our console printed after each "@@ STATE n" marker.
std::map<int, std::string> our_halts(const std::string& out) {
  std::map<int, std::string> h;
  std::regex st(R"(@@ STATE (\d+)\nP:\t([0-7]+)\nA:\t([0-7]+)\nB:\t([0-7]+)\nX:\t([0-7]+)\nOV:\t([01])\n)");
  for (auto it = std::sregex_iterator(out.begin(), out.end(), st); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    h[std::stoi(m[1])] = m[2].str() + " " + m[3].str() + " " + m[4].str() + " " + m[5].str() + " " + m[6].str();
  }
  return h;
}

void run_scenario(const std::string& name, const char* model) {
  if (!fs::exists(kPack / "golden" / name / "simh.sim")) GTEST_SKIP() << sds::test::shared_missing({"sds-software/golden"}) << " (no " << (kPack / "golden" / name) << ")";
  PackCopy pack;
  const fs::path gold = kPack / "golden" / name;
  // The script writes its punch/printer output into its own (copied) folder.
  for (const char* f : {"typewriter.txt", "printer.txt"}) fs::remove(fs::path("golden") / name / f);
  std::ostringstream out, err;
  {
    Machine m(out, err);
    ASSERT_TRUE(m.console().execute(std::string("set cpu ") + model));
    const int status = m.console().run_script("golden/" + name + "/simh.sim");
    EXPECT_EQ(status, 0) << err.str();
    m.finish();
    EXPECT_TRUE(m.typewriter().printed() == slurp(gold / "typewriter.txt"))
        << name << " " << model << ": typewriter differs; ours:\n" << m.typewriter().printed().substr(0, 3000);
  }
  for (auto& e : fs::directory_iterator(gold)) {
    const std::string f = e.path().filename().string();
    if (f == "printer.txt" || e.path().extension() == ".bo") {
      EXPECT_TRUE(slurp(fs::path("golden") / name / f) == slurp(e.path())) << name << " " << model << ": " << f << " differs";
    }
  }
  const auto want = golden_halts(gold / "final-state.txt");
  ASSERT_FALSE(want.empty());
  EXPECT_EQ(our_halts(out.str()), want) << name << " " << model;
}
}  // namespace

class Golden : public ::testing::TestWithParam<std::tuple<std::string, const char*>> {};

TEST_P(Golden, MatchesSimh) { run_scenario(std::get<0>(GetParam()), std::get<1>(GetParam())); }

INSTANTIATE_TEST_SUITE_P(
    Pack, Golden,
    ::testing::Combine(::testing::Values("S1-compile-fiiexample", "S2-compile-hello", "S3-load-run-hello",
                                         "S3b-load-hello-map-on-printer", "S4-intrkpmc-accel",
                                         "S5-typewriter-test-850640"),
                       ::testing::Values("930", "920")),
    [](const auto& info) {
      std::string n = std::get<0>(info.param).substr(0, std::get<0>(info.param).find('-')) + "_" + std::get<1>(info.param);
      return n;
    });

// S6 (ALGOL 60) has no exact golden halts (SIMH stops it by step counts); it must run
// unchanged: no console errors, the listing typed as SIMH typed it.
TEST(GoldenS6, AlgolRunsUnchanged) {
  const std::string name = "S6-algol-prime";
  if (!fs::exists(kPack / "golden" / name / "simh.sim")) GTEST_SKIP() << sds::test::shared_missing({"sds-software/golden"}) << " (no " << (kPack / "golden" / name) << ")";
  PackCopy pack;
  std::ostringstream out, err;
  Machine m(out, err);
  ASSERT_TRUE(m.console().execute("set cpu 930"));
  EXPECT_EQ(m.console().run_script("golden/" + name + "/simh.sim"), 0) << err.str();
  m.finish();
  // SIMH's typewriter is faster than ours (12.5 char/s), so in the script's fixed
  // instruction count we type a prefix of SIMH's listing, and punch a prefix of its deck.
  const std::string typed = m.typewriter().printed(), gold = slurp(kPack / "golden" / name / "typewriter.txt");
  EXPECT_GT(typed.size(), 200u);
  EXPECT_EQ(gold.substr(0, typed.size()), typed);
  const std::string deck = slurp(fs::path("golden") / name / "prime.bo");
  EXPECT_EQ(slurp(kPack / "golden" / name / "prime.bo").substr(0, deck.size()), deck);
  EXPECT_EQ(deck.size() % 160, 0u);
}
