// The W buffer in emulated time: typewriter, paper tape and card reader programs, and
// the channel's refusals (nothing connected, connect while busy).
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "emulator/machine.h"

using namespace sds;

namespace {
struct Rig {
  std::ostringstream out, err;
  Machine m{out, err};
  explicit Rig(CpuConfig cfg = CpuConfig::sds920()) { m.cpu().configure(cfg); }
  void d(const std::string& what) { ASSERT_TRUE(m.console().execute("d " + what)) << what << ": " << err.str(); }
  Stop go(Word p) {
    m.cpu().regs().p = p;
    return m.console().run_machine();
  }
};
}  // namespace

// sds920.md §11.3: EOM 2641 / MIW 310 / MIW 311 / TOP, then wait for W not busy.
TEST(Channel, TypewriterTypesAtTwelveAndAHalfCharactersASecond) {
  Rig r;
  r.d("170 EOM 2641");
  r.d("171 MIW 310");
  r.d("172 MIW 311");
  r.d("173 EOM 14000");
  r.d("174 SKS 21000");
  r.d("175 BRU 174");
  r.d("176 HLT");
  r.d("310 30254343");
  r.d("311 46005260");
  Stop s = r.go(0170);
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(s.p, 0177u);
  EXPECT_EQ(r.m.typewriter().printed(), "HELLO0\r\n ");
  // 8 characters: the first goes at the first MIW, the last 7 x 80 ms later; then TOP
  // disconnects and the SKS loop ends.
  EXPECT_NEAR(r.m.cpu().seconds(), 0.560, 0.0005);
  EXPECT_EQ(r.m.io().w().unit, 0u);
}

// Two typeouts like the one above, on every run loop and in slices of cycles: the pre-decoded loops run the SKS loop's iterations up to the next character at
// once (IoBus::quiet_until), with the same clock, count and typing as the plain loop.
TEST(Channel, WaitingForTheTypewriterTakesTheSameTimeOnEveryLoop) {
  std::vector<std::string> reference;
  for (Cpu::Loop loop : {Cpu::Loop::Plain, Cpu::Loop::Decoded, Cpu::Loop::Fused}) {
    Rig r;
    r.m.cpu().set_loop(loop);
    r.d("170 EOM 2641");  // two typeouts of a word each, waiting for each to end
    r.d("171 MIW 310");
    r.d("172 EOM 14000");
    r.d("173 SKS 21000");
    r.d("174 BRU 173");
    r.d("175 EOM 2641");
    r.d("176 MIW 311");
    r.d("177 EOM 14000");
    r.d("200 SKS 21000");
    r.d("201 BRU 200");
    r.d("202 HLT");
    r.d("310 30254343");
    r.d("311 46005260");
    r.m.cpu().regs().p = 0170;
    std::vector<std::string> states;
    for (int i = 0; i < 400; ++i) {
      const Stop s = r.m.cpu().run(UINT64_MAX, r.m.cpu().cycles() + 1 + (i * 97) % 1999);
      states.push_back(std::to_string(r.m.cpu().cycles()) + " " + std::to_string(r.m.cpu().instructions()) + " P " +
                       octal(r.m.cpu().regs().p, 5) + " " + r.m.typewriter().printed());
      if (s.reason == StopReason::Halt) break;
      ASSERT_EQ(s.reason, StopReason::CycleLimit) << s.message;
    }
    EXPECT_EQ(r.m.typewriter().printed().substr(0, 4), "HELL");
    EXPECT_EQ(r.m.cpu().regs().p, 0203u);
    if (reference.empty()) reference = states;
    else EXPECT_EQ(states, reference) << static_cast<int>(loop);
  }
}

TEST(Channel, TypewriterSpeedIsASetting) {
  Rig r;
  ASSERT_TRUE(r.m.console().execute("set tty cps=10"));
  r.d("100 EOM 2041");  // one character a word
  r.d("101 MIW 200");
  r.d("102 MIW 200");
  r.d("103 MIW 200");
  r.d("104 EOM 14000");
  r.d("105 SKS 21000");
  r.d("106 BRU 105");
  r.d("107 HLT");
  r.d("200 21000000");  // 'A' in bits 0-5
  r.go(0100);
  EXPECT_EQ(r.m.typewriter().printed(), "AAA");
  EXPECT_NEAR(r.m.cpu().seconds(), 0.200, 0.0005);
}

namespace {
// The bootstrap tape of sds920.md §11.4: 10 leader frames, the 8-word bootstrap, the
// 8-word program (LDA 1005 / ADD 1006 / STA 1007 / HLT ...), 10 trailer frames.
std::vector<std::uint8_t> boot_tape() {
  auto par = [](unsigned c) { c &= 077; return static_cast<std::uint8_t>(__builtin_popcount(c) % 2 ? c : (c | 0100)); };
  const Word a = 01000;
  std::vector<Word> prog = {07601005, 05501006, 03501007, 0, 0, 01234, 04321, 0};
  const Word n = static_cast<Word>(prog.size());
  std::vector<Word> boot = {023200012, 004100002, 007100011, 023200000 | (a + n), 004021000, 004100005, 000100000 | a,
                            from_signed(-static_cast<int>(n))};
  std::vector<std::uint8_t> t(10, 0);
  for (const auto* v : {&boot, &prog})
    for (Word w : *v)
      for (int sh : {18, 12, 6, 0}) t.push_back(par(w >> sh));
  t.insert(t.end(), 10, 0);
  return t;
}
}  // namespace

TEST(Channel, PaperTapeFillLoadsAndRunsTheBootstrapAt300FramesASecond) {
  Rig r;
  r.m.tape_reader().attach_bytes(boot_tape(), "boot.ptp");
  ASSERT_TRUE(r.m.console().execute("boot ptr")) << r.err.str();
  EXPECT_NE(r.out.str().find("HALT instruction, P: 01004"), std::string::npos) << r.out.str();
  EXPECT_EQ(r.m.cpu().regs().a, 05555u);
  EXPECT_EQ(r.m.cpu().memory().read(01007), 05555u);
  // 10 leader frames skipped + 64 data frames, one each 1/300 s.
  EXPECT_NEAR(r.m.cpu().seconds(), 74.0 / 300, 0.002);
}

TEST(Channel, TapeParityErrorSetsTheBufferError) {
  Rig r;
  std::vector<std::uint8_t> t = {0, 0, 001, 003 /* even: bad */, 0103, 004, 0};
  r.m.tape_reader().attach_bytes(t, "bad.ptp");
  r.d("100 EOM 3604");
  r.d("101 WIM 200");
  r.d("102 SKS 20010");  // BETW: skip if no error
  r.d("103 HLT");
  r.d("104 HLT");
  Stop s = r.go(0100);
  EXPECT_EQ(s.p, 0104u);  // no skip: the error flag is set
  EXPECT_EQ(r.m.cpu().memory().read(0200), 01030304u);
}

TEST(Channel, EndOfTapeStopsWithAMessage) {
  Rig r;
  r.m.tape_reader().attach_bytes({0, 001}, "short.ptp");
  r.d("100 EOM 3604");
  r.d("101 WIM 200");
  r.d("102 WIM 201");
  r.d("103 HLT");
  Stop s = r.go(0100);
  // The first word is the end-of-record fill of "01"; the second finds W disconnected.
  EXPECT_EQ(r.m.cpu().memory().read(0200), 001000000u);
  EXPECT_EQ(s.reason, StopReason::IoError);
  EXPECT_NE(r.err.str().find("PTR: end of tape short.ptp"), std::string::npos) << r.err.str();
  EXPECT_NE(r.out.str().find("WIM: no device is connected"), std::string::npos) << r.out.str();
}

TEST(Channel, CardReaderReadsBcdAndGoesNotReadyAtTheEndOfTheDeck) {
  Rig r;
  r.m.card_reader().attach_cards(io::text_to_cards("HELLO\n", "hello.txt"), {"hello.txt"});
  r.d("100 LDX 300");
  r.d("101 EOM 606");  // BCD, 4 characters a word
  r.d("102 WIM 224,2");
  r.d("103 BRX 102");
  r.d("104 SKS 21000");
  r.d("105 BRU 104");
  r.d("106 EOM 606");  // no card left
  r.d("107 WIM 230");
  r.d("110 HLT");
  r.d("300 77777754");  // -20
  Stop s = r.go(0100);
  EXPECT_EQ(r.m.cpu().memory().read(0200), 030254343u);  // HELL
  EXPECT_EQ(r.m.cpu().memory().read(0201), 046606060u);  // O + blanks
  EXPECT_EQ(r.m.cpu().memory().read(0223), 060606060u);
  EXPECT_EQ(s.reason, StopReason::IoStall);
  EXPECT_EQ(s.p, 0107u);
  EXPECT_NE(r.out.str().find("hopper empty"), std::string::npos) << r.out.str();
  EXPECT_NE(r.err.str().find("CR: hopper empty after 1 cards: reader not ready"), std::string::npos) << r.err.str();
  // 50 ms feed + 80 columns of 1.25 ms.
  EXPECT_NEAR(r.m.cpu().seconds(), 0.150, 0.002);
}

TEST(Channel, BinaryCardGivesFortyWords) {
  Rig r;
  io::Card c;
  for (unsigned n = 0; n < 80; ++n) c.col[n] = static_cast<std::uint16_t>(n * 0101 & 07777);
  r.m.card_reader().attach_cards({c}, {"bin"});
  r.d("100 LDX 300");
  r.d("101 EOM 3606");
  r.d("102 WIM 250,2");
  r.d("103 BRX 102");
  r.d("104 HLT");
  r.d("300 77777730");  // -40
  r.go(0100);
  const auto words = io::card_words(c);
  for (unsigned k = 0; k < 40; ++k) EXPECT_EQ(r.m.cpu().memory().read(0200 + k), words[k]) << k;
}

TEST(Channel, RefusesWhatTheHardwareCannotDo) {
  Rig r;
  r.d("100 MIW 200");
  Stop s = r.go(0100);
  EXPECT_EQ(s.reason, StopReason::IoError);
  EXPECT_NE(s.message.find("no device is connected"), std::string::npos);
  r.d("110 EOM 2641");
  r.d("111 EOM 3606");  // connect while the typewriter holds W
  s = r.go(0110);
  EXPECT_EQ(s.reason, StopReason::IoError);
  EXPECT_NE(s.message.find("W buffer busy (connected to TTY)"), std::string::npos) << s.message;
  ASSERT_TRUE(r.m.console().execute("reset"));
  r.d("120 EOM 2013");  // nothing answers unit 13
  s = r.go(0120);
  EXPECT_EQ(s.reason, StopReason::IoError);
  EXPECT_NE(s.message.find("no device with unit 13"), std::string::npos) << s.message;
}

// The memo's breakpoint typeout (~45 characters) took 3-4 s with the computation: at
// 12.5 char/s the typing alone is 44 x 80 ms = 3.52 s.
TEST(Channel, AFortyFiveCharacterTypeoutTakesThreeAndAHalfSeconds) {
  Rig r;
  r.d("100 EOM 2041");
  r.d("101 LDX 300");
  r.d("102 MIW 200");
  r.d("103 BRX 102");
  r.d("104 EOM 14000");
  r.d("105 SKS 21000");
  r.d("106 BRU 105");
  r.d("107 HLT");
  r.d("200 02000000");  // '2'
  r.d("300 77777723");  // -45
  r.go(0100);
  EXPECT_EQ(r.m.typewriter().printed(), std::string(45, '2'));
  EXPECT_NEAR(r.m.cpu().seconds(), 3.52, 0.001);
}
