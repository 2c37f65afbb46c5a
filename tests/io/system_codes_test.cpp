// The system SKS words in a full machine (CPU, W buffer channel, devices) and against SIMH
// 3.8-1: the four breakpoint switches alone and combined, with OVT and the W buffer tests.
// The CPU decodes them (cpu.cpp io_SKS) and asks the bus only for the buffer tests, one at a
// time; the rule for several tests is CpuConfig::sks_rule.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "emulator/isa.h"
#include "emulator/machine.h"

using namespace sds;

namespace {

constexpr const char* kSimh = "/usr/bin/sds";

Word low(const char* mnemonic) { return isa::find(mnemonic)->word & 07777; }
Word bpt(int n) { return low(("BPT" + std::to_string(n)).c_str()); }
const Word kSks2 = isa::find("SKS")->word | (isa::find("BPT1")->word & 030000);  // SKS 20000

// One case: switches, OV and the SKS word; `tested` lists each tested condition's call.
struct Case {
  unsigned switches;
  bool ov;
  Word word;
};

// All switch settings x every BPT combination, alone and with OVT (both OV values), BRTW or
// BETW (the idle W buffer: not busy, no error, so both call for a skip).
std::vector<Case> cases() {
  std::vector<Case> v;
  for (unsigned sw = 0; sw < 16; ++sw)
    for (unsigned tests = 0; tests < 16; ++tests)
      for (Word extra : {Word{0}, low("OVT"), low("BRTW"), low("BETW"), low("BRTW") | low("OVT")})
        for (bool ov : {false, true}) {
          if (!tests && !extra) continue;
          if (!(extra & low("OVT")) && ov) continue;
          Word w = kSks2 | extra;
          for (int n = 1; n <= 4; ++n)
            if (tests & (1u << (n - 1))) w |= bpt(n);
          v.push_back({sw, ov, w});
        }
  return v;
}

bool single_test(Word w) {
  const Word bits = w & 07777;
  return bits && !(bits & (bits - 1));
}

bool expected_skip(SksRule rule, const Case& c) {
  bool any = false, all = true;
  auto tested = [&](bool skip) { any = any || skip, all = all && skip; };
  for (int n = 1; n <= 4; ++n)
    if (c.word & bpt(n)) tested(!((c.switches >> (n - 1)) & 1));
  if (c.word & low("OVT")) tested(!c.ov);
  if (c.word & low("BRTW")) tested(true);
  if (c.word & low("BETW")) tested(true);
  if (rule == SksRule::Simh) return (c.word & low("OVT")) ? !c.ov : any;
  return all;
}

std::string script_for(const std::vector<Case>& v, bool ours_simh_rule) {
  std::ostringstream s;
  if (ours_simh_rule) s << "set cpu 930 sks=simh\n";
  for (const Case& c : v) {
    for (int n = 1; n <= 4; ++n) s << "d bpt" << n << ' ' << ((c.switches >> (n - 1)) & 1) << '\n';
    s << "d ov " << c.ov << "\nd 100 " << octal(c.word) << "\nd p 100\nstep\nex p\nex ov\n";
  }
  s << "exit\n";
  return s.str();
}

std::vector<std::string> examined(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.rfind("P:\t", 0) == 0 || l.rfind("OV:\t", 0) == 0) v.push_back(l);
  return v;
}

}  // namespace

// Each switch alone in a full machine: off skips, on does not; nothing reaches a device.
TEST(SystemSks, EachBreakpointSwitchAloneInAMachine) {
  std::ostringstream out, err;
  Machine m(out, err);
  for (int n = 1; n <= 4; ++n)
    for (bool on : {false, true}) {
      m.cpu().set_breakpoint_switch(n, on);
      m.cpu().memory().write(0100, kSks2 | bpt(n));
      m.cpu().regs().p = 0100;
      const Stop s = m.run(0, 1);
      EXPECT_EQ(s.reason, StopReason::StepDone) << "BPT" << n << ' ' << s.message;
      EXPECT_EQ(m.cpu().regs().p, on ? 0101u : 0102u) << "BPT" << n << (on ? " on" : " off");
      m.cpu().set_breakpoint_switch(n, false);
    }
}

// Every combination in a full machine, by both rules, with the W buffer's tests asked of
// the channel: idle W calls for a skip; a connected W (typewriter) makes BRTW not skip.
TEST(SystemSks, CombinationsInAMachineFollowTheRule) {
  for (SksRule rule : {SksRule::AllClear, SksRule::Simh}) {
    std::ostringstream out, err;
    CpuConfig cfg;
    cfg.sks_rule = rule;
    Machine m(out, err, cfg);
    for (const Case& c : cases()) {
      for (int n = 1; n <= 4; ++n) m.cpu().set_breakpoint_switch(n, (c.switches >> (n - 1)) & 1);
      m.cpu().regs().ov = c.ov;
      m.cpu().memory().write(0100, c.word);
      m.cpu().regs().p = 0100;
      ASSERT_EQ(m.run(0, 1).reason, StopReason::StepDone) << octal(c.word);
      EXPECT_EQ(m.cpu().regs().p == 0102u, expected_skip(rule, c))
          << octal(c.word) << " switches " << c.switches << " OV " << c.ov;
    }
    // W connected to the typewriter: busy, so BRTW calls for no skip.
    m.cpu().memory().write(0100, isa::find("EOM")->word | 02641);
    m.cpu().memory().write(0101, kSks2 | low("BRTW") | bpt(1));
    m.cpu().set_breakpoint_switch(1, false);
    m.cpu().regs().p = 0100;
    ASSERT_EQ(m.run(0, 2).reason, StopReason::StepDone) << err.str();
    EXPECT_EQ(m.cpu().regs().p, rule == SksRule::Simh ? 0103u : 0102u);  // BPT1 off calls for a skip
  }
}

// Against SIMH 3.8-1 (930 normal mode, its console): with `set cpu sks=simh` every case
// gives SIMH's P and OV; with our default rule every single test does.
TEST(SystemSks, SameAsSimh) {
  if (!std::filesystem::exists(kSimh)) GTEST_SKIP() << kSimh << " not installed (Debian package simh)";
  const std::vector<Case> all = cases();
  std::vector<Case> singles;
  for (const Case& c : all)
    if (single_test(c.word)) singles.push_back(c);
  ASSERT_EQ(singles.size(), 4u * 16 + 16 * 2 + 16 + 16);  // BPTn, OVT x OV, BRTW, BETW; 16 settings each
  auto simh = [](const std::vector<Case>& v) {
    const std::string path = testing::TempDir() + "system_sks.sim";
    std::ofstream(path) << script_for(v, false);
    std::string text;
    FILE* f = popen((std::string(kSimh) + " " + path + " < /dev/null 2>&1").c_str(), "r");
    char buf[65536];
    for (std::size_t n; f && (n = fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
    if (f) pclose(f);
    return examined(text);
  };
  auto ours = [](const std::vector<Case>& v, bool simh_rule) {
    const std::string path = testing::TempDir() + "system_sks_ours.sim";
    std::ofstream(path) << script_for(v, simh_rule);
    std::ostringstream out, err;
    Machine m(out, err, CpuConfig::sds930());
    m.console().run_script(path);
    return examined(out.str());
  };
  for (bool simh_rule : {true, false}) {
    const std::vector<Case>& v = simh_rule ? all : singles;
    const auto theirs = simh(v), mine = ours(v, simh_rule);
    ASSERT_EQ(theirs.size(), 2 * v.size());
    ASSERT_EQ(mine.size(), theirs.size());
    int mismatches = 0;
    for (std::size_t i = 0; i < mine.size(); ++i)
      if (mine[i] != theirs[i] && ++mismatches <= 5)
        ADD_FAILURE() << "SKS " << octal(v[i / 2].word) << " switches " << v[i / 2].switches << " OV "
                      << v[i / 2].ov << ": SIMH " << theirs[i] << ", ours " << mine[i]
                      << (simh_rule ? " (sks=simh)" : "");
    EXPECT_EQ(mismatches, 0);
  }
}
