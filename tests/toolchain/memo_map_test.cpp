// memo_map_test.cpp — issue 13 items 2 and 4: the memo program (listings/) loaded by the
// original FORTRAN loader and by our linker. The original compiler's decks of the nine
// FORTRAN units and our standard binary decks of the two SYMBOL units (DMATH1, DACON;
// `sds920 asm --deck`) go through the original loader with the original library; our
// compiler's units, our assembler's and our run-time through our linker
// (toolchain::build_program, LinkOptions::original_loader). Every program unit's line of
// the original loader's map equals ours (name, entry, origin, last, size, COMMON, base),
// the words of every unit below its BASE are identical, and our map prints those values
// in the memo's layout. The run-time and library lines are ours in place of theirs.
// Skipped, with the reason, without ../shared/sds-software.
#include <gtest/gtest.h>

#include "tests/common/shared.h"

#include <fstream>
#include <sstream>

#include "toolchain/build_program.h"
#include "loader/assembler.h"
#include "loader/sds_binary.h"
#include "toolchain/digitek.h"

namespace fs = std::filesystem;
using namespace sds;
using namespace sds::toolchain;

namespace {

const fs::path kListings = fs::path(SDS_SOURCE_DIR) / "listings";
const char* const kFortran[] = {"main.f",   "intrkpmc.f", "accel.f", "timeplot.f", "conplot1.f",
                                "xyaxes.f", "setpen.f",   "penup.f", "pendown.f"};
const char* const kSymbol[] = {"dmath1.s", "dacon.s"};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string oct5(Word v) {
  char b[8];
  std::snprintf(b, sizeof b, "%05o", static_cast<unsigned>(v));
  return b;
}
std::string dec5(long v) {
  char b[12];
  std::snprintf(b, sizeof b, "%05ld", v);
  return b;
}

// The original decks in ../shared (tests/common/shared.h: $SDS920_SHARED, else beside the
// source tree), as find_digitek_decks finds them given that folder.
#define NEED_DECKS()                                                                          \
  SDS_REQUIRE_SHARED("sds-software/decks/fortran/fort", "sds-software/decks/fortran/fldr");    \
  const DeckSearch decks = find_digitek_decks(sds::test::shared_path("sds-software/decks/fortran"), SDS_SOURCE_DIR); \
  if (!decks.ok()) GTEST_SKIP() << decks.error

}  // namespace

// Our assembler's standard binary decks: the original loader loads them like library
// decks (a link word, then the words) and they come out as our linker places them.
TEST(MemoProgram, TheOriginalLoadersMapOfItIsOurs) {
  NEED_DECKS();
  // the original compiler: the nine units in one run (compiled one run each, PENUP's
  // one-card deck keeps a word of the previous run's card buffer after its externals,
  // and the loader stops on it with READ ERROR)
  std::string all;
  for (const char* f : kFortran) all += slurp(kListings / f);
  const auto c = digitek_compile(decks.dir, all, "listings.f", false);
  ASSERT_TRUE(c.ok) << c.error;
  std::vector<std::vector<std::uint8_t>> objects{c.deck};
  for (const char* f : kSymbol) {
    const auto a = loader::assemble(slurp(kListings / f), f);
    ASSERT_TRUE(a.ok()) << a.errors();
    const auto b = loader::write_standard_binary(*a.unit);
    ASSERT_TRUE(b.ok()) << b.errors[0];
    objects.push_back(b.bytes);
  }
  const auto theirs = digitek_load(decks.dir, objects);
  ASSERT_TRUE(theirs.ok) << theirs.error << theirs.typed;

  std::vector<fs::path> sources;
  for (const char* f : kFortran) sources.push_back(kListings / f);
  for (const char* f : kSymbol) sources.push_back(kListings / f);
  const auto ours = toolchain::build_program(sources, fs::path(SDS_SOURCE_DIR) / "fortran" / "runtime", 8192);
  ASSERT_TRUE(ours.ok());

  const std::vector<std::string> names = {"$$$$$$$$", "INTRKPMC", "ACCEL",  "TIMEPLOT", "CONPLOT1", "XYAXES",
                                          "SETPEN",   "PENUP",    "PENDOWN", "DMATH1",  "DACON"};
  ASSERT_GE(ours.units.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    const loader::PlacedUnit& u = ours.units[k];
    const DigitekMapLine* m = theirs.find(names[k]);
    ASSERT_NE(m, nullptr) << names[k] << "\n" << theirs.typed;
    EXPECT_EQ(u.name, m->name);
    const Word origin = u.origin - (u.link_word ? 1 : 0);
    const int size = static_cast<int>(u.size) + (u.link_word ? 1 : 0);
    EXPECT_EQ(u.entry, m->entry) << u.name;
    EXPECT_EQ(origin, m->origin) << u.name;
    EXPECT_EQ(origin + static_cast<Word>(size) - 1, m->last) << u.name;
    EXPECT_EQ(size, m->size) << u.name;
    EXPECT_EQ(u.common, m->common) << u.name;
    EXPECT_EQ(u.base, m->base) << u.name;
    // the words: the link word (a SYMBOL deck's), the code, the constants; not the data
    // area behind BASE (the transfer vector's BRUs go to the two libraries' routines)
    const Word end = m->base.value_or(m->last + 1);
    for (Word a = m->origin; a < end; ++a)
      ASSERT_EQ(ours.image.words[a] & ~kSign, theirs.image.words[a] & ~kSign)
          << u.name << " at " << octal(a, 5) << " (origin + " << octal(a - m->origin, 4) << ")";
    // our map prints them in the memo's layout
    std::string row = u.name + "\t" + oct5(m->entry) + "\t" + (m->base ? oct5(*m->base) : "") + "\t" + dec5(m->size) +
                      "\t" + (m->base ? dec5(static_cast<long>(*m->base) - static_cast<long>(m->entry)) : "") + "\n";
    EXPECT_NE(ours.map.find(row), std::string::npos) << row << ours.map;
  }
  // COMMON: the lowest address any unit names, 144 words (the memo's 17560 00144)
  EXPECT_NE(ours.map.find("COMMON\t17560\t\t00144\t\n"), std::string::npos) << ours.map;
  EXPECT_EQ(theirs.find("*PROGRAM")->common, Word{017560});
}
