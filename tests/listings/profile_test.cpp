// profile_test.cpp — `sds920 reproduce idp --profile` (listings/reproduce.h with
// options.profile): the breakdown of the 920's time adds up to the run's 920 time, and it
// finds what README says the time goes to; --interactive without a terminal.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include "listings/reproduce.h"

namespace {

TEST(ReproduceProfile, IdpBreakdownAddsUpToThe920Time) {
  sds::listings::ReproduceOptions o;
  o.mode = "idp";
  o.root = SDS_SOURCE_DIR;
  o.profile = true;
  const auto r = sds::listings::reproduce(o);
  ASSERT_TRUE(r.ok) << r.message;
  // The IDP start is profiled from the first instruction: every cycle is charged once.
  EXPECT_NEAR(r.profiled_s, r.emulated_s, 1e-9);
  double sum = 0, power = 0, fp = 0, wait = 0;
  for (const auto& t : r.time_by_what_ran) {
    sum += t.seconds;
    if (t.what.rfind("**", 0) == 0) power = t.seconds;
    if (t.what.rfind("floating-point POPs", 0) == 0) fp = t.seconds;
    if (t.what.find("waiting") != std::string::npos) wait = t.seconds;
  }
  EXPECT_NEAR(sum, r.profiled_s, 1e-6 * r.profiled_s);
  // ** and the floating-point POPs are the largest part (with the 1963 POPs and the
  // 1965-66 library, 97 s of the IDP start's 214 s); the typewriter's share is the
  // characters it typed at 12.5 per second, never more.
  EXPECT_GT(power + fp, 0.4 * r.profiled_s);
  const double chars = static_cast<double>(std::count_if(r.transcript.begin(), r.transcript.end(),
                                                         [](char c) { return c != '\r'; }));
  EXPECT_GT(wait, 0);
  EXPECT_LT(wait, (chars + 10) / 12.5);
  EXPECT_NE(r.profile.find("MAIN IDP calculations"), std::string::npos);
  EXPECT_NE(r.profile.find("calls: POWER"), std::string::npos);
}

}  // namespace

namespace {
// --interactive hands the console to the user; without a terminal it says so and fails.
TEST(ReproduceInteractive, NeedsATerminal) {
  // Standard input from /dev/null for the call, whatever the test runs under.
  const int saved = dup(0), null = open("/dev/null", O_RDONLY);
  ASSERT_GE(null, 0);
  dup2(null, 0);
  sds::listings::ReproduceOptions o;
  o.mode = "idp";
  o.root = SDS_SOURCE_DIR;
  o.interactive = true;
  std::ostringstream log;
  o.progress = &log;
  const auto r = sds::listings::reproduce(o);
  dup2(saved, 0);
  close(saved), close(null);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("needs a terminal"), std::string::npos) << r.message;
}
}  // namespace
