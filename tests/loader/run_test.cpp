// run_test.cpp — assembled and linked programs on the emulated CPU: the SIMH benchmark
// loops of ../shared/simh written in assembly, a multi-unit demo with COMMON and a
// library routine, the punched tape (also booted in SIMH 3.8-1 when /usr/bin/sds is
// there) and card deck booted through the fill, and the assemble+link time of a
// generated 2,000-line source.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "emulator/console.h"
#include "emulator/cpu.h"
#include "emulator/disasm.h"
#include "emulator/machine.h"
#include "loader/linker.h"
#include "loader/sds_binary.h"
#include "test_util.h"
#include "toolchain/console_load.h"

namespace sds::loader {
namespace {

using test::must_assemble;
using test::shared;

// Every `d ADDR VALUE` of a SIMH script, VALUE symbolic (console syntax) or octal.
std::map<Word, Word> simh_deposits(const std::string& path) {
  std::map<Word, Word> d;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string verb, addr;
    ls >> verb >> addr;
    if (verb != "d") continue;
    std::string rest;
    std::getline(ls, rest);
    rest.erase(0, rest.find_first_not_of(' '));
    Word v = 0;
    if (std::isdigit(static_cast<unsigned char>(rest[0]))) v = static_cast<Word>(std::stoul(rest, nullptr, 8));
    else v = *assemble_instruction(rest).word;
    d[static_cast<Word>(std::stoul(addr, nullptr, 8))] = v;
  }
  return d;
}

const char* kBenchAdd =
    "*        SIMH speed test 1 (../shared/simh/bench_add.sim) in SYMBOL form\n"
    "         IDENT  BENCHADD\n"
    "         AORG   0100\n"
    "OUTER    LDX    COUNT        X = -16384\n"
    "INNER    LDA    SUM\n"
    "         ADD    ONE\n"
    "         STA    SUM\n"
    "         BRX    INNER\n"
    "         SKR    N            N+1 outer passes\n"
    "         BRU    OUTER\n"
    "         HLT\n"
    "         AORG   0200\n"
    "COUNT    DATA   077740000\n"
    "SUM      DATA   0\n"
    "ONE      DATA   1\n"
    "N        DATA   03717\n"
    "         END    OUTER\n";

const char* kBenchMulDiv =
    "*        SIMH speed test 2 (../shared/simh/bench_muldiv.sim)\n"
    "         IDENT  BENCHMD\n"
    "         AORG   0100\n"
    "OUTER    LDX    COUNT\n"
    "INNER    LDA    X\n"
    "         MUL    Y\n"
    "         DIV    Y\n"
    "         BRX    INNER\n"
    "         SKR    N\n"
    "         BRU    OUTER\n"
    "         HLT\n"
    "         AORG   0200\n"
    "COUNT    DATA   -16384\n"
    "         ORG    0203\n"
    "N        DATA   1999\n"
    "X        DATA   02322\n"
    "Y        DATA   011427\n"
    "         END    OUTER\n";

class SimhLoops : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(SimhLoops, ProduceTheDepositedWords) {
  const std::string rel = std::string("simh/") + GetParam().first;
  SDS_REQUIRE_SHARED(rel.c_str());
  const std::string sim = shared(rel);
  auto r = link({must_assemble(GetParam().second)}, {}, LinkOptions{16384, {}, {}});
  ASSERT_TRUE(r.ok()) << r.diagnostics.front().message;
  const auto dep = simh_deposits(sim);
  ASSERT_EQ(dep.size(), r.image.count());
  for (auto [addr, v] : dep) {
    EXPECT_TRUE(r.image.loaded[addr]) << octal(addr, 5);
    EXPECT_EQ(octal(r.image.words[addr]), octal(v)) << "at " << octal(addr, 5);
  }
  EXPECT_EQ(r.image.start, 0100u);  // the script's `go 100`
  // And it runs: with one outer pass (N = 0) the add loop counts 16384.
  Cpu cpu;
  load_image(r.image, cpu);
  cpu.memory().write(0203, 0);
  Stop s = cpu.run(1000000);
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(cpu.regs().p, 0110u);
  EXPECT_EQ(cpu.instructions(), 65539u);  // the script's (N+1) * 65539
}

INSTANTIATE_TEST_SUITE_P(Both, SimhLoops,
                         ::testing::Values(std::pair{"bench_add.sim", kBenchAdd},
                                           std::pair{"bench_muldiv.sim", kBenchMulDiv}),
                         [](const auto& info) {  // the script's name: Both/SimhLoops.X/bench_add
                           const std::string f = info.param.first;
                           return f.substr(0, f.find('.'));
                         });

// The demo: a main program, a unit sharing COMMON, and a library routine pulled by name.
const char* kDemoMain =
    "*        DEMO: fill COMMON table T(1..10) with 1..10 (FILL), sum it, double it\n"
    "*        with the library routine TWICE, store the result in COMMON word R.\n"
    "         IDENT  DEMO\n"
    "         REF    FILL,TWICE\n"
    "T        CEQU   077750       ten words 077750-077761\n"
    "R        CEQU   077777\n"
    "START    BRM    FILL\n"
    "         LDX    =-10\n"
    "         CLA\n"
    "LOOP     ADD    T+10,2\n"
    "         BRX    LOOP\n"
    "         BRM    TWICE\n"
    "         STA    R\n"
    "         LDB    MSG\n"
    "         HLT\n"
    "MSG      BCD    4,DONE\n"
    "         END    START\n";
const char* kDemoFill =
    "         IDENT  FILL\n"
    "         DEF    FILL\n"
    "T        CEQU   077750\n"
    "FILL     DATA   0            return link (BRM stores it here)\n"
    "         LDX    =-10\n"
    "         LDA    =1\n"
    "NEXT     STA    T+10,2\n"
    "         ADD    =1\n"
    "         BRX    NEXT\n"
    "         BRR    FILL\n"
    "         END\n";
const char* kDemoLib =
    "         IDENT  TWICE\n"
    "         DEF    TWICE,HALF\n"
    "TWICE    DATA   0\n"
    "         LSH    1\n"
    "         BRR    TWICE\n"
    "HALF     DATA   0\n"
    "         RSH    1\n"
    "         BRR    HALF\n"
    "         END\n";

LinkResult link_demo(std::size_t mem = 8192) {
  std::vector<ObjectUnit> lib = {must_assemble(" IDENT UNUSED\n DEF NEVER\nNEVER HLT\n END\n", "unused.s"),
                                 must_assemble(kDemoLib, "twice.s")};
  return link({must_assemble(kDemoMain, "demo.s"), must_assemble(kDemoFill, "fill.s")}, lib,
              LinkOptions{mem, 01000, {}});
}

void expect_demo_result(Cpu& cpu, Stop s, std::size_t mem = 8192) {
  EXPECT_EQ(s.reason, StopReason::Halt) << s.message;
  EXPECT_EQ(cpu.regs().a, 110u);  // 2 * (1 + ... + 10)
  EXPECT_EQ(cpu.memory().read(static_cast<Word>(mem - 1)), 110u);   // R = 077777 -> 017777 on 8K
  EXPECT_EQ(cpu.memory().read(static_cast<Word>(mem - 017)), 10u);  // T(10) = 077761
  EXPECT_EQ(cpu.regs().b, 024464525u);                                // 'DONE'
}

TEST(Demo, AssembledAndLinkedProgramRunsToItsResult) {
  auto r = link_demo();
  ASSERT_TRUE(r.ok()) << r.diagnostics.front().message;
  std::vector<std::string> names;
  for (const auto& p : r.units) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"DEMO", "FILL", "TWICE"}));
  EXPECT_EQ(r.common_size, 030u);
  Cpu cpu;
  load_image(r.image, cpu);
  EXPECT_EQ(cpu.regs().p, 01000u);
  expect_demo_result(cpu, cpu.run(10000));
  // The same image on a 16K 930.
  auto r16 = link_demo(16384);
  Cpu c930(CpuConfig::sds930());
  load_image(r16.image, c930);
  expect_demo_result(c930, c930.run(10000), 16384);
}

TEST(Demo, ConsoleLoadCommand) {
  auto r = link_demo();
  const std::string path = std::string(SDS_BINARY_DIR) + "/loader_demo.img";
  std::ofstream(path) << write_image(r.image);
  Cpu cpu;
  std::ostringstream out, err;
  Console con(cpu, out, err);
  add_load_command(con);
  EXPECT_TRUE(con.execute("load " + path)) << err.str();
  EXPECT_TRUE(con.execute("go"));
  EXPECT_EQ(cpu.regs().a, 110u);
  EXPECT_NE(out.str().find("HALT instruction"), std::string::npos) << out.str();
  EXPECT_FALSE(con.execute("load /nonexistent/x.img"));
  EXPECT_NE(err.str().find("/nonexistent/x.img: cannot open"), std::string::npos) << err.str();
}

// ---------------------------------------------------------------------------- tape

TEST(Tape, PunchedTapeHasTheBootstrapAndReadsBack) {
  auto r = link_demo();
  auto p = punch_tape(r.image);
  ASSERT_TRUE(p.error.empty()) << p.error;
  // Leader, 8 bootstrap words, the words 01000..last, trailer; odd parity everywhere.
  const Word n = r.first_free - 01000;
  EXPECT_EQ(p.bytes.size(), 10 + 4 * (8 + n) + 10);
  for (std::size_t i = 10; i + 10 < p.bytes.size(); ++i)
    EXPECT_EQ(__builtin_popcount(p.bytes[i]) % 2, 1) << i;
  auto back = read_tape(p.bytes, "demo.ptp");
  ASSERT_TRUE(back.image) << back.error;
  EXPECT_EQ(back.image->start, 01000u);
  for (Word a = 01000; a < r.first_free; ++a) EXPECT_EQ(back.image->words[a], r.image.words[a]);
  Image low(8192);
  low.set(1, 00100365);
  EXPECT_NE(punch_tape(low).error.find("bootstrap runs in 00002-00011"), std::string::npos);
}

// The bootstrap itself, on our CPU: the five FILL words (sds920.md §9.1) and a bus that
// hands the tape's frames to WIM four at a time.
class TapeReader final : public IoBus {
 public:
  explicit TapeReader(std::vector<std::uint8_t> t) : tape_(std::move(t)) {
    while (pos_ < tape_.size() && tape_[pos_] == 0) ++pos_;
  }
  IoStatus eom(Word inst, Cycle) override {
    return (inst & kAddrMask) == 03604 ? IoStatus::done() : IoStatus::error("EOM " + octal(inst, 8));
  }
  IoStatus sks(Word inst, Cycle, bool& skip) override {
    if ((inst & kAddrMask) != 021000) return IoStatus::error("SKS");
    skip = pos_ + 4 > tape_.size() || tape_[pos_] == 0;  // W not busy at the end of the tape
    return IoStatus::done();
  }
  IoStatus to_buffer(Channel, Word, Cycle) override { return IoStatus::error("MIW"); }
  IoStatus from_buffer(Channel, Word& v, Cycle) override {
    if (pos_ + 4 > tape_.size() || tape_[pos_] == 0) return IoStatus::stall("end of tape");
    v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 6) | (tape_[pos_++] & 077);
    return IoStatus::done();
  }
  IoStatus pot(Word, Cycle) override { return IoStatus::error("POT"); }
  IoStatus pin(Word&, Cycle) override { return IoStatus::error("PIN"); }

 private:
  std::vector<std::uint8_t> tape_;
  std::size_t pos_ = 0;
};

void fill(Cpu& cpu, Word eom_code) {
  cpu.memory().write(0, 077777771);
  cpu.memory().write(1, 07100000);
  cpu.memory().write(2, 00200000 | eom_code);
  cpu.memory().write(3, 03200002);
  cpu.memory().write(4, 00100002);
  cpu.regs().p = 1;
}

// After booting and running, the program's words are those of the image run directly
// (the BRM link words hold return addresses in both).
void expect_same_memory(const Cpu& booted, const LinkResult& r) {
  Cpu direct;
  load_image(r.image, direct);
  direct.run(100000);
  for (Word a = 01000; a < r.first_free; ++a)
    EXPECT_EQ(booted.memory().read(a), direct.memory().read(a)) << octal(a, 5);
}

TEST(Tape, BootsThroughTheFillOnOurCpu) {
  auto r = link_demo();
  auto p = punch_tape(r.image);
  TapeReader reader(p.bytes);
  Cpu cpu;
  cpu.attach(&reader);
  fill(cpu, 03604);
  expect_demo_result(cpu, cpu.run(100000));
  expect_same_memory(cpu, r);
}

TEST(Tape, BootsInSimh) {
  if (!std::filesystem::exists("/usr/bin/sds")) GTEST_SKIP() << "/usr/bin/sds (SIMH 3.8-1) is not installed";
  auto r = link_demo(16384);
  auto p = punch_tape(r.image);
  const std::string dir = std::string(SDS_BINARY_DIR);
  const std::string ptp = dir + "/loader_demo.ptp", sim = dir + "/loader_demo.sim";
  {
    std::ofstream o(ptp, std::ios::binary);
    o.write(reinterpret_cast<const char*>(p.bytes.data()), static_cast<std::streamsize>(p.bytes.size()));
  }
  std::ofstream(sim) << "set cpu 16k\natt ptr " << ptp << "\nboot ptr\nex a\nex b\nex 37777\nexit\n";
  FILE* f = popen(("/usr/bin/sds " + sim + " < /dev/null 2>&1").c_str(), "r");
  ASSERT_TRUE(f);
  std::string out;
  char buf[256];
  while (fgets(buf, sizeof buf, f)) out += buf;
  pclose(f);
  // Our CPU on the same image, for the halt address.
  Cpu cpu(CpuConfig::sds930());
  load_image(r.image, cpu);
  Stop s = cpu.run(10000);
  ASSERT_EQ(s.reason, StopReason::Halt);
  EXPECT_NE(out.find("HALT instruction, P: " + octal(cpu.regs().p, 5)), std::string::npos) << out;
  EXPECT_NE(out.find("A:\t00000156"), std::string::npos) << out;   // 110
  EXPECT_NE(out.find("B:\t24464525"), std::string::npos) << out;   // 'DONE'
  EXPECT_NE(out.find("37777:\t00000156"), std::string::npos) << out;  // R in 16K COMMON
}

// ---------------------------------------------------------------------------- cards

// A card reader as the deck assumes it (sds-software README §4): SKS 012006 skips when
// the reader is ready, EOM 03606 feeds the next card, WIM takes its 40 words in turn.
class CardReader final : public IoBus {
 public:
  explicit CardReader(std::vector<CardWords> cards) : cards_(std::move(cards)) {}
  IoStatus eom(Word inst, Cycle) override {
    if ((inst & kAddrMask) != 03606) return IoStatus::error("EOM " + octal(inst, 8));
    if (next_ >= cards_.size()) return IoStatus::stall("hopper empty");
    current_ = next_++;
    word_ = 0;
    return IoStatus::done();
  }
  IoStatus sks(Word inst, Cycle, bool& skip) override {
    if ((inst & kAddrMask) != 012006) return IoStatus::error("SKS");
    skip = true;
    return IoStatus::done();
  }
  IoStatus to_buffer(Channel, Word, Cycle) override { return IoStatus::error("MIW"); }
  IoStatus from_buffer(Channel, Word& v, Cycle) override {
    if (current_ >= cards_.size() || word_ >= 40) return IoStatus::stall("no card being read");
    v = cards_[current_][word_++];
    return IoStatus::done();
  }
  IoStatus pot(Word, Cycle) override { return IoStatus::error("POT"); }
  IoStatus pin(Word&, Cycle) override { return IoStatus::error("PIN"); }
  std::size_t cards_read() const { return next_; }

 private:
  std::vector<CardWords> cards_;
  std::size_t next_ = 0, current_ = SIZE_MAX, word_ = 0;
};

TEST(Deck, BootsThroughTheCardFill) {
  auto r = link_demo();
  auto p = punch_deck(r.image);
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto cbn = read_cbn(p.bytes);
  ASSERT_TRUE(cbn.ok()) << format(cbn.errors);
  std::vector<CardWords> cards;
  for (const Card& c : cbn.cards) cards.push_back(card_words(c));
  const Word n = r.first_free - 01000;
  EXPECT_EQ(cards.size(), 1 + (n + 38) / 39 + 1);  // boot card, data cards, transfer card
  EXPECT_EQ(disassemble(cards[0][0]), "WIM 12,2");  // as the tape bootstrap (sds920.md §9.2)
  CardReader reader(cards);
  Cpu cpu;
  cpu.attach(&reader);
  fill(cpu, 03606);
  // The fill's EOM at 00002 feeds the boot card.
  expect_demo_result(cpu, cpu.run(100000));
  EXPECT_EQ(reader.cards_read(), cards.size());
  expect_same_memory(cpu, r);
}

// Both punched forms on the project's own devices (emulator/machine.h): `att` + `boot`.
TEST(Machine, BootsThePunchedTapeAndDeck) {
  auto r = link_demo();
  const std::string dir = std::string(SDS_BINARY_DIR);
  for (const char* kind : {"ptr", "cr"}) {
    auto p = std::string(kind) == "ptr" ? punch_tape(r.image) : punch_deck(r.image);
    ASSERT_TRUE(p.error.empty()) << p.error;
    const std::string path = dir + "/loader_demo_boot." + (std::string(kind) == "ptr" ? "ptp" : "cbn");
    {
      std::ofstream o(path, std::ios::binary);
      o.write(reinterpret_cast<const char*>(p.bytes.data()), static_cast<std::streamsize>(p.bytes.size()));
    }
    std::ostringstream out, err;
    Machine m(out, err);
    EXPECT_TRUE(m.console().execute(std::string("att ") + kind + " " + path)) << err.str();
    EXPECT_TRUE(m.console().execute(std::string("boot ") + kind)) << err.str();
    EXPECT_NE(out.str().find("HALT instruction"), std::string::npos) << kind << ": " << out.str() << err.str();
    EXPECT_EQ(m.cpu().regs().a, 110u) << kind;
    expect_same_memory(m.cpu(), r);
  }
}

// ---------------------------------------------------------------------------- speed

TEST(Speed, AssembleAndLinkA2000LineSource) {
  std::string src = "         IDENT  BIG\n         REF    SUB\n";
  for (int i = 0; i < 1990; ++i) {
    char line[96];
    switch (i % 5) {
      case 0: std::snprintf(line, sizeof line, "L%04d    LDA    V%04d,2      load\n", i, (i * 7) % 1990); break;
      case 1: std::snprintf(line, sizeof line, "L%04d    ADD    =%d\n", i, i % 37); break;
      case 2: std::snprintf(line, sizeof line, "L%04d    BRM    SUB\n", i); break;
      case 3: std::snprintf(line, sizeof line, "L%04d    BRU    L%04d+1\n", i, (i + 13) % 1990); break;
      default: std::snprintf(line, sizeof line, "V%04d    DATA   L%04d-*,'AB',0%o\n", i, i - 1, i); break;
    }
    src += line;
  }
  for (int i = 0; i < 1990; ++i)
    if (i % 5 != 4) src += "V" + std::to_string(10000 + i).substr(1) + "    EQU    L" + std::to_string(10000 + i).substr(1) + "\n";
  const std::size_t lines = static_cast<std::size_t>(std::count(src.begin(), src.end(), '\n'));
  src += "         END    L0000\n";
  auto t0 = std::chrono::steady_clock::now();
  auto a = assemble(src, "big.s");
  ASSERT_TRUE(a.ok()) << a.errors().substr(0, 400);
  auto sub = must_assemble(" IDENT SUB\n DEF SUB\nSUB DATA 0\n BRR SUB\n END\n");
  auto r = link({*a.unit, sub}, {}, LinkOptions{8192, 01000, {}});
  auto t1 = std::chrono::steady_clock::now();
  ASSERT_TRUE(r.ok()) << r.diagnostics.front().message;
  const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  std::printf("assemble+link of a %zu-line source (%u words): %.2f ms\n", lines + 1, a.unit->size, ms);
  RecordProperty("assemble_link_ms", std::to_string(ms));
  EXPECT_GE(lines, 2000u);
  EXPECT_LT(ms, 2000.0);
}

}  // namespace
}  // namespace sds::loader
