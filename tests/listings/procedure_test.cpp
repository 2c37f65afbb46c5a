// procedure_test.cpp — the operator procedures of listings/procedures/*.op played by the
// operator tool (emulator/operator.h) on the memo's program, as `sds920 go --operator`
// plays them: the Appendix E inner-dead-point start types the transcript's lines.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "emulator/io/charset.h"
#include "emulator/operator.h"
#include "listings/reproduce.h"
#include "listings/session.h"
#include "toolchain/build_program.h"
#include "toolchain/go.h"

namespace fs = std::filesystem;

namespace {

sds::toolchain::GoOptions memo_program(const std::string& procedure) {
  sds::toolchain::GoOptions o;
  for (const char* f : {"main.f", "intrkpmc.f", "accel.f", "timeplot.f", "conplot1.f", "xyaxes.f", "setpen.f",
                        "penup.f", "pendown.f", "dmath1.s", "dacon.s"})
    o.sources.push_back(fs::path("listings") / f);
  o.runtime_dir = "fortran/runtime";
  o.procedure = procedure;
  return o;
}

// The procedure's `console att cr listings/data/...` lines are relative to the source tree.
struct InSourceTree {
  fs::path was = fs::current_path();
  InSourceTree() { fs::current_path(SDS_SOURCE_DIR); }
  ~InSourceTree() { fs::current_path(was); }
};

// A bundled procedure with its `limit time 6000` replaced by `limit time S`, written to
// `to`; "" when the procedure has no such limit. ${DIR} (the procedure's folder, where
// its decks are found) stays the bundled one's.
std::string shortened(const std::string& procedure, int seconds, const fs::path& to) {
  std::ifstream in(procedure);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto at = text.find("limit time 6000");
  if (at == std::string::npos) return {};
  text.replace(at, 15, "limit time " + std::to_string(seconds));
  const std::string dir = fs::absolute(fs::path(procedure).parent_path()).string();
  for (std::size_t p; (p = text.find("${DIR}")) != std::string::npos;) text.replace(p, 6, dir);
  std::ofstream(to) << text;
  return to.string();
}

TEST(Procedures, IdpStartTypesTheTranscript) {
  InSourceTree here;
  std::ostringstream tty, err;
  const auto r = sds::toolchain::go(memo_program("listings/procedures/idp-start.op"), tty, err);
  ASSERT_TRUE(r.ok) << r.error << "\n" << err.str();
  const std::string& t = r.typed;
  for (const char* line : {"  725.16990", "2/  150.0000  150.0000   60.0000    0.3000    1.3337  337.7682   21.5102",
                           "COMP OUTL    2.1188   97.9233   24.3533  150.0000", " 1666 RPM"})
    EXPECT_NE(t.find(line), std::string::npos) << "missing: " << line << "\n" << t;
  EXPECT_NE(t.find("P/    0.000050    0.300    0.524   10472.3"), std::string::npos) << t;
  EXPECT_NE(t.find("P/    0.000100    0.300    1.047   10472.3"), std::string::npos) << t;
  EXPECT_EQ(err.str().find("ERR"), std::string::npos) << err.str();
}

TEST(Procedures, OdpStartRunsEngineCycles) {
  InSourceTree here;
  std::ostringstream tty, err;
  // The bundled procedure with a shorter limit: three engine cycles' worth.
  auto o = memo_program(shortened("listings/procedures/odp-start.op", 1600,
                                  fs::temp_directory_path() / ("sds_odp_short_" + std::to_string(::getpid()) + ".op")));
  ASSERT_FALSE(o.procedure.empty());
  const auto r = sds::toolchain::go(o, tty, err);
  ASSERT_TRUE(r.ok) << r.error << "\n" << err.str();
  // Every engine cycle ends in "nnnn RPM" (statement 235); 1600 s of 920 time hold
  // three cycles or more (about 380-520 s each), each at a plausible engine speed.
  std::vector<int> rpm;
  std::istringstream in(r.typed);
  for (std::string line; std::getline(in, line);)
    if (const auto p = line.find(" RPM"); p != std::string::npos) rpm.push_back(std::atoi(line.c_str()));
  EXPECT_GE(rpm.size(), 3u) << r.typed;
  for (int v : rpm) {
    EXPECT_GT(v, 1400);
    EXPECT_LT(v, 2000);
  }
}

// `sds920 reproduce idp` is this procedure played by the operator: the same paper and the
// same 920 time, to the cycle, when the operator plays idp-start.op on a Machine with the
// memo's program loaded (as `sds920 operate --memo listings/procedures/idp-start.op`).
TEST(Procedures, IdpStartPlaysExactlyAsReproduceIdp) {
  sds::listings::ReproduceOptions ro;
  ro.mode = "idp";
  ro.root = SDS_SOURCE_DIR;
  const auto rep = sds::listings::reproduce(ro);
  ASSERT_TRUE(rep.ok) << rep.message;

  std::ostringstream tty, err, log;
  sds::Machine m(tty, err);
  sds::toolchain::load_program(sds::listings::build_memo_program(SDS_SOURCE_DIR), m);
  sds::Operator op(m, log);
  ASSERT_EQ(op.load(std::string(SDS_SOURCE_DIR) + "/listings/procedures/idp-start.op"), "");
  ASSERT_EQ(op.run(), 0) << log.str();
  EXPECT_EQ(op.ending(), sds::Operator::Ending::Stopped);
  EXPECT_EQ(m.typewriter().printed(), rep.transcript);
  EXPECT_EQ(m.cpu().seconds(), rep.emulated_s);
  EXPECT_EQ(m.cpu().instructions(), rep.instructions);
  EXPECT_NE(rep.transcript.find(" 1666 RPM\r\n"), std::string::npos);
}

// The unmonitored run of output mode 3 from listings/data/unmonitored-mo3.ptp: the
// parameters and, at cycle 10, the first change record (F1 = 100) come from the text
// tape; the program punches a record of FORMAT 650 every J1 = 10 integration steps.
TEST(Procedures, UnmonitoredRunReadsItsTapeAndPunchesResults) {
  InSourceTree here;
  std::ostringstream tty, err;
  const fs::path dir = fs::temp_directory_path() / ("sds_unmonitored_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // The bundled procedure, to just past the change record at cycle 10.
  auto o = memo_program(shortened("listings/procedures/unmonitored.op", 4300, dir / "short.op"));
  ASSERT_FALSE(o.procedure.empty());
  o.tape_in = "listings/data/unmonitored-mo3.ptp";
  o.tape_out = (dir / "results.ptp").string();
  const auto r = sds::toolchain::go(o, tty, err);
  ASSERT_TRUE(r.ok) << r.error << "\n" << err.str();
  EXPECT_NE(r.typed.find("N =  10"), std::string::npos) << r.typed;
  EXPECT_NE(r.typed.find("L,C[L]  27  100.000000"), std::string::npos) << r.typed;
  // The punched tape: odd-parity frames, blank leader, CR (052) after each record.
  std::ifstream in(o.tape_out, std::ios::binary);
  std::vector<std::string> records(1);
  for (char ch; in.get(ch);) {
    const unsigned f = static_cast<unsigned char>(ch) & 077;
    if ((static_cast<unsigned char>(ch) & 0177) == 0) continue;
    if (f == sds::io::kSdsCarriageReturn) records.emplace_back();
    else records.back() += sds::io::sds_to_ascii(f);
  }
  records.pop_back();
  ASSERT_GT(records.size(), 500u);  // about 800 steps a cycle, a record every 10
  // FORMAT(3F8.3,2F7.5,F8.3,F8.1): PB PC PD, X Y(1), Y(2), Z(2), by columns (the F7.5
  // fields touch: "0.000054.79960").
  auto field = [](const std::string& rec, std::size_t at, std::size_t w) {
    return rec.size() >= at + w ? std::atof(rec.substr(at, w).c_str()) : -1e30;
  };
  for (std::size_t i = 0; i < records.size(); i += 50) {
    const std::string& rec = records[i];
    ASSERT_EQ(rec.size(), 54u) << i << ": " << rec;
    const double pb = field(rec, 0, 8), pd = field(rec, 16, 8), x = field(rec, 24, 7), y1 = field(rec, 31, 7);
    EXPECT_GT(pb, 10.0) << rec;
    EXPECT_GT(pd, 0.0) << rec;
    EXPECT_GT(y1, 0.0) << rec;
    EXPECT_LT(y1, 5.25) << rec;  // inside the outer mechanical limit YOML
    EXPECT_GE(x, 0.0) << rec;
  }
  fs::remove_all(dir);
}

}  // namespace
