// Differential test against SIMH: Debian's /usr/bin/sds (SIMH V3.8-1, 930 normal mode).
//
// 20,000 random single instructions of the 930 subset. Each case deposits registers and
// the words the instruction can touch, steps once and examines A, B, X, OV, P and every
// deposited word (plus location 0, the POP mark). The same script runs in our console
// (`set cpu 930`) and in SIMH; the examined lines must be identical.
//
// Exclusions, and why:
//  - I/O instructions (EOM, EOD, SKS, MIW, WIM, MIY, YIM, POT, PIN): need devices; SIMH
//    3.8-1 stops on I/O without a device, our bare CPU reports "no such device". The
//    system SKS/EOM codes (OVT, ROV, BPTn) are covered by unit tests instead.
//  - Opcode 022 (940 overflow group) and 011 (940 BRI): not 930 instructions; SIMH decodes
//    022 in every mode and 3.8-1 has its OVT bug (sds920.md §10 item 2).
//  - RSH by 48 or more of a negative AB: SIMH 3.8-1 leaves B = 0; we fill A and B with the
//    sign, as a 48-bit arithmetic shift does (and as current SIMH does, sds920.md §4.8).
//  - HLT-and-stop messages are not compared (their disassembly spellings differ, e.g.
//    SIMH prints 04610012 as "CLB CBA"); the registers examined after them are.
#include <gtest/gtest.h>
#include "tests/common/shared.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "emulator/console.h"
#include "emulator/isa.h"

using namespace sds;

namespace {

constexpr const char* kSimh = "/usr/bin/sds";
constexpr int kCases = 20000;

struct Gen {
  std::mt19937 rng{19650801};
  Word any() {
    static constexpr Word special[] = {0, 1, 2, 3, 040000000, 077777777, 037777777, 040000001,
                                       020000000, 060000000, 000000777, 000000400};
    switch (rng() % 4) {
      case 0: return special[rng() % std::size(special)];
      case 1: return rng() % 01000;
      default: return rng() & kWordMask;
    }
  }
  Word addr(std::set<Word>& used) {
    for (;;) {
      Word a = 02000 + rng() % (040000 - 02000);
      if (used.insert(a).second) return a;
    }
  }
};

bool excluded(Word op) {
  switch (op) {
    case 002: case 006: case 010: case 012: case 013: case 030: case 032: case 033: case 040:
    case 011: case 022:
      return true;
    default:
      return false;
  }
}

// One random case appended to `script`.
void make_case(Gen& g, std::ostringstream& script) {
  std::set<Word> used;
  std::vector<std::pair<Word, Word>> mem;
  const Word x = g.any(), a_reg = g.any();
  const Word loc = g.addr(used);

  // Choose an opcode: mostly assigned, non-I/O; sometimes a POP; rarely unassigned.
  Word inst;
  const unsigned pick = g.rng() % 100;
  if (pick < 8) {
    inst = kPopBit | ((g.rng() % 64) << 15);
  } else {
    Word op;
    do op = g.rng() % 64; while (excluded(op) || (pick >= 2 && !isa::assigned(op, k930)));
    inst = op << 15;
  }
  const Word op = (inst >> 15) & 077;
  const bool is_shift = !(inst & kPopBit) && (op == 066 || op == 067);
  const bool is_rch = !(inst & kPopBit) && op == 046;
  if (is_shift) {
    // Sub-operation in bits 10-12, count in 15-23 (counts up to 0777 exercise n >= 48).
    Word sub = (op == 066) ? std::array<Word, 4>{0, 4, 5, 0}[g.rng() % 4] : std::array<Word, 4>{0, 2, 4, 0}[g.rng() % 4];
    if (g.rng() % 50 == 0) sub = g.rng() % 8;
    Word count = (g.rng() % 3 == 0) ? g.rng() % 01000 : g.rng() % 60;
    if (g.rng() % 4 == 0) inst |= kIndexBit;
    if (op == 066 && sub == 0 && (a_reg & kSign) && (count >= 48 || (inst & kIndexBit)))
      count %= 24, inst &= ~kIndexBit;  // excluded: SIMH 3.8-1's RSH >= 48 (header)
    inst |= (sub << 11) | count;
  } else if (is_rch) {
    inst |= g.rng() & 01777;
    if (g.rng() % 8 == 0) inst |= kIndexBit;
  } else {
    Word a = g.addr(used);
    if (g.rng() % 4 == 0) inst |= kIndexBit;
    // The final address after indexing must be an address we deposit and examine.
    Word target = a;
    Word field = (inst & kIndexBit) ? ((a - (x & kAddrMask)) & kAddrMask) : a;
    inst |= field;
    if (!(inst & kPopBit) && g.rng() % 4 == 0) {
      // One or two levels of indirection: the pointer words live at fresh addresses.
      inst = (inst & ~kAddrMask) | kIndirectBit;
      Word p1 = g.addr(used);
      inst |= (inst & kIndexBit) ? ((p1 - (x & kAddrMask)) & kAddrMask) : p1;
      Word w1 = g.rng() % 2 ? kIndexBit : 0;
      w1 |= (w1 ? ((target - (x & kAddrMask)) & kAddrMask) : target) | (g.any() & 037700000 & ~kIndexBit);
      if (g.rng() % 3 == 0) {  // second level
        Word p2 = g.addr(used);
        mem.push_back({p1, (p2 & kAddrMask) | kIndirectBit});
        mem.push_back({p2, w1});
      } else {
        mem.push_back({p1, w1});
      }
    }
    Word m = g.any();
    if (op == 023 && !(inst & kPopBit)) {  // EXU: a non-I/O direct target
      Word top;
      do top = g.rng() % 64; while (excluded(top) || top == 023 || !isa::assigned(top, k930));
      Word ta = g.addr(used);
      m = (top << 15) | ta;
      if (top == 066 || top == 067) m = (top << 15) | (g.rng() % 060);
      mem.push_back({ta, g.any()});
    }
    mem.push_back({target, m});
    mem.push_back({(target + 1) & kAddrMask, g.any()});  // BRR/BRM neighbours
  }
  mem.push_back({loc, inst});

  script << "d a " << octal(a_reg) << "\nd b " << octal(g.any()) << "\nd x " << octal(x)
         << "\nd ov " << (g.rng() % 2) << "\nd 0 0\n";
  for (auto& [a, w] : mem) script << "d " << octal(a, 5) << ' ' << octal(w) << '\n';
  script << "d p " << octal(loc, 5) << "\nstep\nex a\nex b\nex x\nex ov\nex p\nex 0\n";
  for (auto& [a, w] : mem) script << "ex " << octal(a, 5) << '\n';
}

std::size_t examined_lines_in_script(const std::string& text) {
  std::size_t n = 0;
  for (std::size_t p = 0; (p = text.find("\nex ", p)) != std::string::npos; ++p) ++n;
  return n;
}

std::vector<std::string> examined_lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.find(":\t") != std::string::npos && l.find(", P: ") == std::string::npos) v.push_back(l);
  return v;
}

}  // namespace

TEST(SimhDifferential, TwentyThousandRandomInstructions930) {
  if (!std::filesystem::exists(kSimh)) GTEST_SKIP() << kSimh << " not installed (Debian package simh)";
  Gen g;
  std::ostringstream script;
  script << "set cpu 16k\n";
  std::vector<std::string> cases;
  std::vector<std::size_t> first_line;  // index of each case's first examine line
  std::size_t lines = 0;
  for (int i = 0; i < kCases; ++i) {
    std::ostringstream c;
    make_case(g, c);
    cases.push_back(c.str());
    first_line.push_back(lines);
    lines += examined_lines_in_script(cases.back());
    script << cases.back();
  }
  script << "exit\n";
  const std::string path = testing::TempDir() + "simh_diff.sim";
  std::ofstream(path) << script.str();

  // SIMH's run.
  std::string simh_out;
  {
    std::string cmd = std::string(kSimh) + " " + path + " < /dev/null 2>&1";
    FILE* f = popen(cmd.c_str(), "r");
    ASSERT_NE(f, nullptr);
    char buf[65536];
    for (std::size_t n; (n = fread(buf, 1, sizeof buf, f)) > 0;) simh_out.append(buf, n);
    pclose(f);
  }
  // Ours, in 930 mode.
  Cpu cpu(CpuConfig::sds930());
  std::ostringstream out, err;
  Console con(cpu, out, err);
  EXPECT_EQ(con.run_script(path), 0) << err.str();

  const auto theirs = examined_lines(simh_out), ours = examined_lines(out.str());
  ASSERT_EQ(theirs.size(), ours.size()) << "SIMH printed " << theirs.size() << " examine lines";
  // Report the first mismatching cases with the script lines that made them.
  int mismatches = 0;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    if (ours[i] == theirs[i]) continue;
    if (++mismatches <= 10) {
      std::size_t k = std::upper_bound(first_line.begin(), first_line.end(), i) - first_line.begin() - 1;
      ADD_FAILURE() << "examine line " << i << ": ours " << ours[i] << ", SIMH " << theirs[i] << "\ncase:\n"
                    << cases[k];
    }
  }
  EXPECT_EQ(mismatches, 0);
  std::printf("[ diff     ] %d cases, %zu examined values compared, %d mismatches\n", kCases, ours.size(),
              mismatches);
}

namespace {
std::string run_simh(const std::string& script) {
  std::string out;
  std::string cmd = std::string(kSimh) + " " + script + " < /dev/null 2>&1";
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return out;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, n);
  pclose(f);
  return out;
}
}  // namespace

// The shared SIMH scripts examine the same values in `sds920 sim` as in /usr/bin/sds, and
// the values the scripts' comments promise.
TEST(SimhScripts, SharedLoopsExamineTheSameValues) {
  SDS_REQUIRE_SHARED("simh/bench_add.sim", "simh/bench_muldiv.sim", "simh/step_probe.sim");
  const std::string dir = sds::test::shared_path("simh") + "/";
  const bool have_simh = std::filesystem::exists(kSimh);
  for (const char* name : {"bench_add.sim", "bench_muldiv.sim", "step_probe.sim"}) {
    Cpu cpu;  // the 920 is the default; these loops do not depend on 930 behaviour
    std::ostringstream out, err;
    Console con(cpu, out, err);
    EXPECT_EQ(con.run_script(dir + name), 0) << name << ": " << err.str();
    const auto ours = examined_lines(out.str());
    if (std::string(name) == "bench_add.sim") {
      EXPECT_NE(out.str().find("HALT instruction, P: 00110 (HLT)"), std::string::npos);
      EXPECT_EQ(ours, (std::vector<std::string>{"201:\t75000000", "203:\t77777777"}));
      EXPECT_EQ(cpu.instructions(), 131078000u);
    }
    if (std::string(name) == "bench_muldiv.sim") {
      EXPECT_EQ(ours, (std::vector<std::string>{"A:\t00002322", "B:\t00000000", "OV:\t0"}));
    }
    if (have_simh) {
      EXPECT_EQ(ours, examined_lines(run_simh(dir + name))) << name;
    }
  }
}
