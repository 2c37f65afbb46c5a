// A linked program travels (issue 18 item 3): `sds920 link` punches a FORTRAN program
// with its run-time as a self-loading paper tape and card deck; both boot through the
// console's FILL (`att ptr` + `boot ptr`, `att cr` + `boot cr`) and type what `sds920 go`
// types; `disasm` reads the image, the tape and the deck to the same words; SIMH 3.8-1
// (/usr/bin/sds) loads the same tape through its FILL and types the program's first line
// as we do (it hangs after that line: its typewriter never lets go of W after TOP,
// sds920.md §11.3, and the run-time waits for W; docs/OBJECT-FORMAT.md §4).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
const std::string kSds920 = std::string(SDS_BINARY_DIR) + "/app/sds920";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int run(const fs::path& cwd, const std::string& command) {
  return std::system(("cd '" + cwd.string() + "' && " + command).c_str());
}

const char* kProgram =
    "      X = SQRTF(2.0)\n"
    "      DO 20 I = 1, 3\n"
    "      Y = X * FLOAT(I)\n"
    "      Z = EXPF(Y)\n"
    "   20 TYPE 10, I, Y, Z\n"
    "   10 FORMAT (4H I =,I3,6H ROOT ,F10.5,5H EXP ,E14.6)\n"
    "      STOP 77\n"
    "      END\n";

class Travel : public testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: CTest runs them in parallel.
    dir_ = fs::path(testing::TempDir()) / ("travel_cli_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "prog.f") << kProgram;
    ASSERT_EQ(run(dir_, kSds920 + " go prog.f --typewriter go.tty 2>go.err"), 0) << slurp(dir_ / "go.err");
    ASSERT_EQ(run(dir_, kSds920 + " link prog.f -o prog.img --tape prog.ptp --deck prog.cbn 2>link.err"), 0)
        << slurp(dir_ / "link.err");
    typed_ = slurp(dir_ / "go.tty");
    ASSERT_NE(typed_.find(" I =  3 ROOT    4.24264"), std::string::npos) << typed_;
    ASSERT_NE(typed_.find("*STOP*"), std::string::npos) << typed_;
  }
  fs::path dir_;
  std::string typed_;
};

TEST_F(Travel, TapeAndDeckBootOnOurEmulatorAndTypeWhatGoTypes) {
  for (const std::string dev : {"ptr", "cr"}) {
    const std::string file = dev == "ptr" ? "prog.ptp" : "prog.cbn";
    std::ofstream(dir_ / ("boot_" + dev + ".sim")) << "set cpu 8k\natt tty " << dev << ".tty\natt " << dev << " "
                                                   << file << "\nboot " << dev << "\nexit\n";
    ASSERT_EQ(run(dir_, kSds920 + " sim boot_" + dev + ".sim >" + dev + ".out 2>&1"), 0) << slurp(dir_ / (dev + ".out"));
    EXPECT_EQ(slurp(dir_ / (dev + ".tty")), typed_) << dev << ": " << slurp(dir_ / (dev + ".out"));
    // The run-time's STOP halt (HLT, then RUN goes to location 1), not an I/O error.
    EXPECT_NE(slurp(dir_ / (dev + ".out")).find("HALT instruction"), std::string::npos) << slurp(dir_ / (dev + ".out"));
  }
}

// `disasm` reads every form link writes; each word of the image is in the tape's and the
// deck's listings at its address (they add the zeros of the gaps they load).
TEST_F(Travel, DisasmReadsTheImageTapeAndDeckToTheSameWords) {
  std::map<std::string, std::map<std::string, std::string>> words;
  for (const std::string f : {"prog.img", "prog.ptp", "prog.cbn"}) {
    ASSERT_EQ(run(dir_, kSds920 + " disasm " + f + " >" + f + ".dis 2>&1"), 0) << slurp(dir_ / (f + ".dis"));
    std::istringstream in(slurp(dir_ / (f + ".dis")));
    std::string line;
    std::getline(in, line);
    EXPECT_NE(line.find("start 03216"), std::string::npos) << f << ": " << line;  // the main program's entry
    while (std::getline(in, line)) words[f][line.substr(0, 5)] = line;
  }
  ASSERT_GT(words["prog.img"].size(), 3000u);
  for (const auto& [addr, line] : words["prog.img"]) {
    EXPECT_EQ(words["prog.ptp"][addr], line) << "tape at " << addr;
    EXPECT_EQ(words["prog.cbn"][addr], line) << "deck at " << addr;
  }
}

TEST_F(Travel, SimhLoadsTheTapeAndTypesTheFirstLine) {
  if (!fs::exists("/usr/bin/sds")) GTEST_SKIP() << "/usr/bin/sds (SIMH 3.8-1, Debian package simh) is not installed";
  // SIMH's boot ptr deposits these five FILL words and starts at 1 (sds920.md §9.1); the
  // steps bound the run, since SIMH then waits for W for ever.
  std::ofstream(dir_ / "simh.sim") << "set cpu 16k\natt ptr prog.ptp\nd 0 77777771\nd 1 07100000\nd 2 00203604\n"
                                      "d 3 03200002\nd 4 00100002\nd p 1\nstep 3000000\nex 3216-3221\nexit\n";
  ASSERT_EQ(run(dir_, "/usr/bin/sds simh.sim </dev/null >simh.out 2>&1"), 0);
  const std::string simh = slurp(dir_ / "simh.out");
  const std::string first = typed_.substr(0, typed_.find("\r\n") + 2);
  ASSERT_GT(first.size(), 20u);
  EXPECT_EQ(simh.find(first), 1u) << simh;  // after 3.8-1's leading 0 (its leader bug)
  // The main program's first words, as the image has them.
  ASSERT_EQ(run(dir_, kSds920 + " disasm prog.img >img.dis"), 0);
  std::istringstream in(slurp(dir_ / "img.dis"));
  std::map<std::string, std::string> image;
  for (std::string line; std::getline(in, line);) image[line.substr(0, 5)] = line.substr(7, 8);
  for (const char* a : {"03216", "03217", "03220", "03221"})
    EXPECT_NE(simh.find(std::string(a + 1) + ":\t" + image[a]), std::string::npos) << a << "\n" << simh;
}

}  // namespace
