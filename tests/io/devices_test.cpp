// Deck and tape files, the punches and the printer: formats, timing, bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "emulator/io/charset.h"
#include "emulator/machine.h"

using namespace sds;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("sds_io_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void spit(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

struct Rig {
  std::ostringstream out, err;
  Machine m{out, err};
  void d(const std::string& what) { ASSERT_TRUE(m.console().execute("d " + what)) << what << ": " << err.str(); }
  Stop go(Word p) {
    m.cpu().regs().p = p;
    return m.console().run_machine();
  }
};
}  // namespace

TEST(Decks, CbnRoundTripAndTheReadmeExample) {
  const std::vector<io::Card> cards = io::text_to_cards("      PRINT 13\n\n", "t.f");
  ASSERT_EQ(cards.size(), 2u);
  EXPECT_EQ(cards[0].col[6], 02004u);  // 'P' = rows 11 and 7 (README §3.1)
  const auto bytes = io::cards_to_cbn(cards);
  ASSERT_EQ(bytes.size(), 320u);
  EXPECT_EQ(bytes[12], 0x10);  // column 7 of the README's example
  EXPECT_EQ(bytes[13], 0x04);
  EXPECT_EQ(bytes[0] & 0x80, 0x80);  // card mark
  const auto back = io::cbn_to_cards(bytes, "t.cbn");
  for (unsigned n = 0; n < 80; ++n) EXPECT_EQ(back[0].col[n], cards[0].col[n]);
}

TEST(Decks, BadInputGivesFileAndPlace) {
  std::vector<std::uint8_t> b = io::cards_to_cbn(io::text_to_cards("A\n", "x"));
  b.resize(200);
  try {
    io::cbn_to_cards(b, "deck.cbn");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_STREQ(e.what(), "deck.cbn: truncated card image: 200 bytes, card 2 has only 40 of 160");
  }
  b.resize(160);
  b[5] = 0x00;  // column 3, second byte: even parity
  try {
    io::cbn_to_cards(b, "deck.cbn");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("deck.cbn: card 1 column 3: not a CBN column"), std::string::npos) << e.what();
  }
  try {
    io::text_to_cards("OK\nA{B\n", "src.f");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_STREQ(e.what(), "src.f:2:2: character '{' has no card punch code");
  }
  EXPECT_THROW(io::read_deck("/nonexistent/deck.cbn"), std::runtime_error);
}

TEST(Decks, ConsoleAttachReportsBadDecksAndMissingFiles) {
  const fs::path d = temp_dir();
  spit(d / "short.cbn", std::string(100, '\x40'));
  Rig r;
  EXPECT_FALSE(r.m.console().execute("att cr " + (d / "short.cbn").string()));
  EXPECT_NE(r.err.str().find("short.cbn: truncated card image: 100 bytes"), std::string::npos) << r.err.str();
  EXPECT_FALSE(r.m.console().execute("att cr /nonexistent/x.cbn"));
  EXPECT_NE(r.err.str().find("/nonexistent/x.cbn: cannot open card deck"), std::string::npos);
  EXPECT_FALSE(r.m.console().execute("boot cr"));
  EXPECT_NE(r.err.str().find("CR: not attached"), std::string::npos);
  EXPECT_FALSE(r.m.console().execute("att ptr /nonexistent/t.ptp"));
  EXPECT_FALSE(r.m.console().execute("att xyz foo"));
  // Stacked decks: `att cr A,B` reads A then B.
  spit(d / "a.txt", "A\n");
  spit(d / "b.txt", "B\nC\n");
  EXPECT_TRUE(r.m.console().execute("att cr " + (d / "a.txt").string() + "," + (d / "b.txt").string()));
  EXPECT_EQ(r.m.card_reader().hopper(), 3u);
  r.out.str("");
  r.m.console().execute("show cr");
  EXPECT_NE(r.out.str().find("3 cards in hopper"), std::string::npos) << r.out.str();
  fs::remove_all(d);
}

TEST(Devices, PaperTapePunchWritesLeaderAndOddParityAt60FramesASecond) {
  const fs::path d = temp_dir();
  Rig r;
  ASSERT_TRUE(r.m.console().execute("att ptp " + (d / "out.ptp").string()));
  r.d("100 EOM 1644");  // binary, 4 characters a word, with leader (no 02000 bit)
  r.d("101 MIW 200");
  r.d("102 MIW 201");
  r.d("103 EOM 14000");
  r.d("104 SKS 21000");
  r.d("105 BRU 104");
  r.d("106 HLT");
  r.d("200 01020304");
  r.d("201 77000000");
  r.go(0100);
  const std::string t = slurp(d / "out.ptp");  // complete after the halt
  ASSERT_EQ(t.size(), 20u);
  EXPECT_EQ(t.substr(0, 12), std::string(12, '\0'));
  EXPECT_EQ(static_cast<unsigned char>(t[12]), 001u);
  EXPECT_EQ(static_cast<unsigned char>(t[13]), 002u);
  EXPECT_EQ(static_cast<unsigned char>(t[14]), 0103u);
  EXPECT_EQ(static_cast<unsigned char>(t[16]), 0177u);  // six bits: even, parity added
  EXPECT_EQ(static_cast<unsigned char>(t[17]), 0100u);
  // 12 leader frames, then 8 characters, the last at (12 + 7) / 60 s.
  EXPECT_NEAR(r.m.cpu().seconds(), 19.0 / 60, 0.001);
  // ... and it reads back.
  ASSERT_TRUE(r.m.console().execute("att ptr " + (d / "out.ptp").string()));
  r.d("110 EOM 3604");
  r.d("111 WIM 300");
  r.d("112 WIM 301");
  r.d("113 HLT");
  r.go(0110);
  EXPECT_EQ(r.m.cpu().memory().read(0300), 01020304u);
  EXPECT_EQ(r.m.cpu().memory().read(0301), 077000000u);
  fs::remove_all(d);
}

TEST(Devices, CardPunchPunchesAfterTwelveRowPassesAndWritesCbn) {
  const fs::path d = temp_dir();
  Rig r;
  ASSERT_TRUE(r.m.console().execute("att -n cp " + (d / "out.bo").string()));
  // 12 passes of: connect BCD 4 chars/word, send 'HELLO' + blanks (20 words), TOP.
  r.d("100 LDA 310");
  r.d("101 STA 311");
  r.d("102 EOM 646");
  r.d("103 LDX 312");
  r.d("104 MIW 224,2");
  r.d("105 BRX 104");
  r.d("106 EOM 14000");
  r.d("107 SKS 21000");
  r.d("110 BRU 107");
  r.d("111 SKR 311");
  r.d("112 BRU 102");
  r.d("113 HLT");
  r.d("310 13");        // 12 passes: SKR counts 11..-1
  r.d("312 77777754");  // -20
  r.d("200 30254343");
  r.d("201 46606060");
  r.d("202-223 60606060");
  r.go(0100);
  EXPECT_EQ(r.m.card_punch().cards(), 1u);
  const std::string b = slurp(d / "out.bo");
  ASSERT_EQ(b.size(), 160u);
  std::vector<std::uint8_t> bytes(b.begin(), b.end());
  const auto cards = io::cbn_to_cards(bytes, "out.bo");
  const auto want = io::text_to_cards("HELLO\n", "x");
  for (unsigned n = 0; n < 80; ++n) EXPECT_EQ(cards[0].col[n], want[0].col[n]) << n;
  fs::remove_all(d);
}

TEST(Devices, LinePrinterFollowsSimhHabits) {
  const fs::path d = temp_dir();
  Rig r;
  ASSERT_TRUE(r.m.console().execute("att lpt " + (d / "p.txt").string()));
  r.d("100 EOM 11460");  // space: skip to channel 1, top of form -> FF LF
  r.d("101 EOM 660");   // connect, 4 characters a word
  r.d("102 MIW 200");
  r.d("103 EOM 14000");
  r.d("104 SKS 21000");
  r.d("105 BRU 104");
  r.d("106 EOM 11660");  // space 1 line (0200 set, count 1)
  r.d("107 HLT");
  r.d("200 30254360");  // "HEL "
  r.go(0100);
  // The line is written at disconnect, its newline with the next spacing command.
  EXPECT_EQ(slurp(d / "p.txt"), "\f\nHEL \n");
  fs::remove_all(d);
}

TEST(Devices, KeyboardInputQueuesAtTypingSpeedAndEchoes) {
  Rig r;
  ASSERT_TRUE(r.m.console().execute("type \"AB\\r\""));
  r.d("100 EOM 2601");  // keyboard, 4 characters a word
  r.d("101 WIM 200");
  r.d("102 HLT");
  r.d("103 WIM 201");
  Stop s = r.go(0100);
  // Only 3 keys were typed: the word is not full, the WIM waits for the operator.
  EXPECT_EQ(s.reason, StopReason::IoStall);
  EXPECT_NE(s.message.find("waits for the operator"), std::string::npos) << s.message;
  EXPECT_EQ(r.m.typewriter().printed(), "AB\r\n");
  ASSERT_TRUE(r.m.console().execute("type \"C\""));
  s = r.go(0101);
  EXPECT_EQ(s.reason, StopReason::Halt);
  EXPECT_EQ(r.m.cpu().memory().read(0200), 021225223u);  // A B CR C
  // 4 keys at 5 a second.
  EXPECT_NEAR(r.m.cpu().seconds(), 0.8, 0.01);
}

// A text tape (listings/data/*.ptp) as frames: leader, characters with odd parity (a
// space is the tape blank 060), CR after each line, trailer; a bad character says where.
TEST(PaperTape, TextTapeIsPunchedOnAttaching) {
  std::string e;
  const auto t = io::text_to_tape("12 A\nB", "t.ptp", e);
  ASSERT_TRUE(t.has_value()) << e;
  std::vector<std::uint8_t> want(12, 0);
  for (unsigned c : {001u, 002u, 060u, 021u, 052u, 022u, 052u}) want.push_back(static_cast<std::uint8_t>(io::odd_parity(c)));
  want.insert(want.end(), 12, 0);
  EXPECT_EQ(*t, want);
  EXPECT_FALSE(io::text_to_tape("1\n2{\n", "t.ptp", e).has_value());
  EXPECT_EQ(e, "t.ptp:2: '{' has no SDS tape code");
}

// A device file that cannot take what is written (/dev/full: a full disk) is a write
// error naming the device and the file, and the device answers its next output with an
// I/O error: never a truncated file taken for success.
TEST(Devices, AFullDiskIsAWriteError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this host";
  io::Typewriter tty;
  std::string e;
  ASSERT_TRUE(tty.attach_transcript("/dev/full", e)) << e;
  EXPECT_EQ(tty.write_error(), "");
  for (int i = 0; i < 10; ++i) EXPECT_EQ(tty.output(021, 0).kind, IoStatus::Done);
  tty.flush();
  EXPECT_NE(tty.write_error().find("/dev/full: cannot write (No space left on device)"), std::string::npos)
      << tty.write_error();
  EXPECT_EQ(tty.output(021, 0).kind, IoStatus::Error);

  io::LinePrinter lpt;
  ASSERT_TRUE(lpt.attach("/dev/full", e)) << e;
  lpt.flush();
  lpt.detach();
  io::PaperTapePunch ptp;
  ASSERT_TRUE(ptp.attach("/dev/full", e)) << e;
  for (int i = 0; i < 10; ++i) ptp.output(1, 0);
  ptp.detach();
  EXPECT_NE(ptp.write_error().find("/dev/full: cannot write"), std::string::npos) << ptp.write_error();
  // A folder or a missing folder cannot even be attached, and says why.
  EXPECT_FALSE(lpt.attach(fs::temp_directory_path().string(), e));
  EXPECT_NE(e.find("Is a directory"), std::string::npos) << e;
  EXPECT_FALSE(lpt.attach("/no/such/folder/p.txt", e));
  EXPECT_NE(e.find("No such file or directory"), std::string::npos) << e;
}
