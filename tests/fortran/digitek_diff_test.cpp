// digitek_diff_test.cpp — our compiler against the original Digitek compiler run on the
// emulated 920 (toolchain/compare.h): object decks item for item, ALLOCATION tables line
// for line; and the loaded words: our deck through the original FORTRAN loader, the
// original's deck through our reader (digitek_to_object) and linker, our assembly text
// through our assembler — all the same words. Skipped without ../shared's decks.
#include <gtest/gtest.h>

#include "tests/common/shared.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "fortran/compiler.h"
#include "loader/assembler.h"
#include "loader/digitek_deck.h"
#include "loader/linker.h"
#include "loader/sds_binary.h"
#include "toolchain/compare.h"
#include "toolchain/digitek.h"

namespace fs = std::filesystem;
using namespace sds;
using namespace sds::toolchain;

namespace {

const fs::path kSource = SDS_SOURCE_DIR;
const fs::path kPack = sds::test::shared_dir() / "sds-software";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
std::vector<std::uint8_t> bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The original decks in ../shared (tests/common/shared.h: $SDS920_SHARED, else beside the
// source tree), as find_digitek_decks finds them given that folder.
#define NEED_DECKS()                                                                          \
  SDS_REQUIRE_SHARED("sds-software/decks/fortran/fort", "sds-software/decks/fortran/fldr");    \
  const DeckSearch decks = find_digitek_decks(sds::test::shared_path("sds-software/decks/fortran"), SDS_SOURCE_DIR); \
  if (!decks.ok()) GTEST_SKIP() << decks.error

// The words of a unit's relocatable section (0 where none), relocation marks dropped:
// the FORTRAN loader leaves bit 0 (40000000) on the words it relocates, ours does not.
std::vector<Word> unit_words(const loader::ObjectUnit& u) {
  std::vector<Word> w(u.size, 0);
  for (const auto& ow : u.words)
    if (ow.section == loader::Section::Relocatable && ow.location < w.size())
      w[ow.location] = ow.reloc == loader::Reloc::None ? ow.value : ow.value & ~kSign;
  return w;
}

}  // namespace

TEST(DigitekIdentical, EveryUnitOfTheListings) {
  NEED_DECKS();
  int units = 0, same = 0;
  for (const char* f : {"main.f", "intrkpmc.f", "accel.f", "timeplot.f", "conplot1.f", "xyaxes.f", "setpen.f",
                        "penup.f", "pendown.f"}) {
    const auto c = compare_with_digitek(decks.dir, slurp(kSource / "listings" / f), f);
    ASSERT_TRUE(c.ok) << f << ": " << c.error;
    for (const auto& u : c.units) {
      ++units;
      same += u.same();
      EXPECT_TRUE(u.same()) << f << ":\n" << c.report();
    }
  }
  std::printf("  listings/: %d of %d units identical to the original compiler's\n", same, units);
  EXPECT_EQ(units, 9);
}

TEST(DigitekIdentical, TheGoldenRunsPrograms) {
  NEED_DECKS();
  for (const fs::path& f : {kPack / "decks/fortran/hello.f", kPack / "decks/fortran/fiiexample.f",
                           kPack / "programs/intrkpmc.f", kPack / "programs/accel.f", kPack / "programs/drvmain.f",
                           kPack / "programs/fmath1.f"}) {
    const auto c = compare_with_digitek(decks.dir, slurp(f), f.filename().string());
    ASSERT_TRUE(c.ok) << f << ": " << c.error;
    EXPECT_TRUE(c.identical()) << f << ":\n" << c.report();
  }
}

TEST(DigitekIdentical, OurAssemblyTextAndOurDeckLoadTheSameWords) {
  // build_program links the assembly text; the deck is what the original loader reads
  for (const char* f : {"main.f", "intrkpmc.f", "accel.f", "timeplot.f", "conplot1.f", "xyaxes.f", "setpen.f",
                        "penup.f", "pendown.f"}) {
    const auto r = fortran::compile(slurp(kSource / "listings" / f), f);
    ASSERT_TRUE(r.ok()) << r.diagnostics.format();
    for (const auto& u : r.units) {
      const auto a = loader::assemble(u.assembly, f);
      ASSERT_TRUE(a.ok()) << a.errors();
      const auto d = loader::digitek_to_object(u.deck);
      ASSERT_TRUE(d.errors.empty()) << d.errors[0];
      EXPECT_EQ(a.unit->size, d.unit.size) << f;
      EXPECT_EQ(unit_words(*a.unit), unit_words(d.unit)) << f;
      EXPECT_EQ(static_cast<int>(d.unit.size), u.words) << f;
    }
  }
}

TEST(DigitekIdentical, OurReaderAndLinkerLoadTheOriginalsDecksAsItsLoaderDoes) {
  // golden S4's units with the 1965-66 library: every word of every user unit and of
  // the transfer vectors equals the original loader's memory
  NEED_DECKS();
  std::vector<std::vector<std::uint8_t>> decks_in;
  std::vector<loader::ObjectUnit> units;
  for (const char* f : {"drvmain.bo", "intrkpmc.bo", "accel.bo", "fmath1.bo"}) {
    decks_in.push_back(bytes(kPack / "golden/S4-intrkpmc-accel" / f));
    auto r = loader::read_digitek_deck(decks_in.back(), f);
    ASSERT_EQ(r.units.size(), 1u);
    units.push_back(loader::digitek_to_object(r.units[0]).unit);
  }
  const auto theirs = digitek_load(decks.dir, decks_in);
  ASSERT_TRUE(theirs.ok) << theirs.error;
  auto lib = loader::read_standard_binary(bytes(decks.dir / "flib_corrected"), "flib_corrected");
  loader::LinkOptions opt;
  opt.origin = theirs.map.front().origin;
  const auto ours = loader::link(units, lib.units, opt);
  ASSERT_TRUE(ours.ok()) << ours.errors();
  for (std::size_t k = 0; k < units.size(); ++k) {
    const auto* m = theirs.find(units[k].name);
    ASSERT_NE(m, nullptr) << units[k].name;
    EXPECT_EQ(ours.units[k].origin, m->origin) << units[k].name;
    const Word code_end = m->base.value_or(m->last + 1);
    for (Word a = m->origin; a < code_end; ++a)
      ASSERT_EQ(ours.image.words[a] & ~kSign, theirs.image.words[a] & ~kSign)
          << units[k].name << " at " << octal(a, 5) << " (origin + " << octal(a - m->origin, 4) << ")";
  }
}

TEST(DigitekIdentical, TheOriginalLoaderLoadsOurDecksAsTheOriginalCompilersDecks) {
  NEED_DECKS();
  std::string src;
  for (const char* f : {"drvmain.f", "intrkpmc.f", "accel.f", "fmath1.f"}) src += slurp(kPack / "programs" / f);
  const auto c = digitek_compile(decks.dir, src, "s4.f");
  ASSERT_TRUE(c.ok) << c.error;
  const auto r = fortran::compile(src, "s4.f");
  ASSERT_TRUE(r.ok());
  std::vector<loader::DigitekUnit> ours;
  for (const auto& u : r.units) ours.push_back(u.deck);
  const auto a = digitek_load(decks.dir, {loader::punch_digitek_deck(ours)});
  const auto b = digitek_load(decks.dir, {c.deck});
  ASSERT_TRUE(a.ok) << a.error;
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_EQ(a.typed, b.typed);  // the same maps and label maps
  ASSERT_FALSE(a.map.empty());
  // every word up to the end of the last unit (the data areas hold the loader's leftovers)
  for (Word w = 0; w <= a.map.back().last; ++w)
    ASSERT_EQ(a.image.words[w], b.image.words[w]) << "at " << octal(w, 5);
}


TEST(DigitekIdentical, EveryProgramOfTheCorpus) {
  // tests/fortran/corpus: one feature each. FREQUENCY is the original's SYNTAX (it leaves
  // the statement out, as ours does without a word): that program's code is compared too.
  NEED_DECKS();
  int programs = 0, units = 0, same = 0;
  for (const auto& e : fs::directory_iterator(kSource / "tests/fortran/corpus")) {
    if (e.path().extension() != ".f") continue;
    ++programs;
    const auto c = compare_with_digitek(decks.dir, slurp(e.path()), e.path().filename().string());
    ASSERT_TRUE(c.ok) << e.path() << ": " << c.error;
    for (const auto& u : c.units) {
      ++units;
      same += u.same();
      if (e.path().filename() == "frequency_ignored.f") {
        EXPECT_TRUE(u.syntax && u.code && u.tables && u.listing) << c.report();
        continue;
      }
      EXPECT_TRUE(u.same()) << e.path() << ":\n" << c.report();
    }
  }
  std::printf("  tests/fortran/corpus: %d programs, %d of %d units identical to the original compiler's "
              "(frequency_ignored.f: the same code, the original marks FREQUENCY SYNTAX)\n",
              programs, same, units);
  EXPECT_GE(programs, 55);
}

// Cases the generator found, reduced: the slot area of a first CALL whose argument list
// repeats a name (the original stops taking names at the repeat), and the text area of a
// FORMAT whose nH field a card breaks at column 72, the blank there counted, so that the
// statement's last ')' is not the one that closes it (the area is sized to that one).
TEST(DigitekIdentical, RepeatedCallArgumentsAndBrokenHollerithFields) {
  NEED_DECKS();
  const char* units[] = {
      "      CALL S(B,B,C)\n      STOP\n      END\n",
      "      CALL S(B,C,C,D)\n      STOP\n      END\n",
      "      CALL S(B,C,B)\n      STOP\n      END\n",
      "      CALL S(B,B,C5M-T8I**2.5)\n      STOP\n      END\n",
      "      CALL S(E,F,E+1.)\n      STOP\n      END\n",
      "      SUBROUTINE F1(Q)\n      RETURN\n"
      "   10 FORMAT(I2,22HPD1 GREATER THAN PDMAX,0PF10.4,E15.7,2(I4,F9.3),6HL,\n     1C(L))\n      END\n",
      "      SUBROUTINE F2(Q)\n      RETURN\n"
      "   10 FORMAT(I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,5HXX,\n     1(C),I2)\n      END\n",
      "      SUBROUTINE F3(Q)\n      RETURN\n   10 FORMAT(2HX),I2)\n     1\n      END\n",
      "      SUBROUTINE F4(Q)\n      RETURN\n"
      "   10 FORMAT(I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,I2,5HXX(\n     1C,I2)\n      END\n",
  };
  std::string deck;
  for (const char* u : units) deck += u;
  const auto c = compare_with_digitek(decks.dir, deck, "reduced.f");
  ASSERT_TRUE(c.ok) << c.error;
  ASSERT_EQ(c.units.size(), std::size(units));
  for (const auto& u : c.units) EXPECT_TRUE(u.same()) << c.report();
}
