// digitek_generated_test.cpp — random FORTRAN II programs (program_generator.h) through
// our compiler and the original Digitek compiler on the emulated 920: every unit's deck
// item for item and its ALLOCATION tables (toolchain/compare.h). A fixed seed and a new
// one each day; a failure prints the seed, the program and the first difference.
//
//   SDS920_GENERATED_PROGRAMS=n   programs per seed (default 100)
//   SDS920_GENERATOR_SEED=s       the fixed seed (default 1965): reruns a failing new seed
//   SDS920_GENERATED_DUMP=DIR     writes each failing program there (for sds920 fortran --compare)
#include <gtest/gtest.h>

#include "tests/common/shared.h"

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "fortran/compiler.h"
#include "loader/digitek_deck.h"
#include "program_generator.h"
#include "toolchain/compare.h"
#include "toolchain/digitek.h"

namespace fs = std::filesystem;
using namespace sds;
using namespace sds::toolchain;

// The original decks in ../shared (tests/common/shared.h: $SDS920_SHARED, else beside the
// source tree), as find_digitek_decks finds them given that folder.
#define NEED_DECKS()                                                                          \
  SDS_REQUIRE_SHARED("sds-software/decks/fortran/fort", "sds-software/decks/fortran/fldr");    \
  const DeckSearch decks = find_digitek_decks(sds::test::shared_path("sds-software/decks/fortran"), SDS_SOURCE_DIR); \
  if (!decks.ok()) GTEST_SKIP() << decks.error

// ------------------------------------------------------------------ generated programs

namespace {

struct Batch {
  int programs = 0, units = 0, identical = 0;
  std::vector<std::string> failures;  // seed, program, first difference
};

// `count` programs from `seed`, compiled by both compilers in runs of 20 programs.
Batch compare_generated(const fs::path& decks, std::uint64_t seed, int count) {
  Batch b;
  sds::fortran::test::ProgramGenerator g(seed);
  std::vector<std::string> programs;
  for (int i = 0; i < count; ++i) programs.push_back(g.program());
  for (int from = 0; from < count; from += 20) {
    const int to = std::min(count, from + 20);
    std::string deck;
    for (int i = from; i < to; ++i) deck += programs[static_cast<std::size_t>(i)];
    const auto theirs = digitek_compile(decks, deck, "generated.f", false);
    const auto their_deck = loader::read_digitek_deck(theirs.deck, "generated.bo");
    auto where = [&](int i) { return "seed " + std::to_string(seed) + " program " + std::to_string(i) + ":\n"; };
    if (!theirs.ok || !their_deck.errors.empty()) {
      b.failures.push_back(where(from) + "the original compiler's run failed: " + theirs.error +
                           (their_deck.errors.empty() ? "" : their_deck.errors[0].str()));
      continue;
    }
    std::size_t u = 0;
    for (int i = from; i < to; ++i) {
      const std::string& src = programs[static_cast<std::size_t>(i)];
      ++b.programs;
      const auto ours = fortran::compile(src, "generated.f");
      if (!ours.ok()) {
        b.failures.push_back(where(i) + src + "our compiler rejects it:\n" + ours.diagnostics.format());
        u += 3;  // unknown: give up on the rest of the run
        break;
      }
      std::string rest = ours.listing;
      for (const auto& cu : ours.units) {
        const auto end = rest.find("THE END");
        const std::string listing = rest.substr(0, end + 7);
        rest.erase(0, end + 7);
        ++b.units;
        if (u >= their_deck.units.size() || u >= theirs.units.size()) {
          b.failures.push_back(where(i) + src + "the original compiled fewer units");
          break;
        }
        if (theirs.units[u].syntax_error) {
          b.failures.push_back(where(i) + src + "the original marks SYNTAX:\n" + theirs.units[u].listing);
        } else {
          const auto c = compare_units(cu.deck, listing, their_deck.units[u], theirs.units[u].listing);
          if (c.same()) ++b.identical;
          else b.failures.push_back(where(i) + src + c.name + ": " + c.difference);
        }
        ++u;
      }
    }
  }
  return b;
}

void report(const Batch& b, std::uint64_t seed) {
  // SDS920_GENERATED_DUMP=DIR writes each failing program there, for sds920 fortran --compare
  if (const char* dir = std::getenv("SDS920_GENERATED_DUMP"))
    for (std::size_t i = 0; i < b.failures.size(); ++i) {
      std::ofstream(fs::path(dir) / ("fail" + std::to_string(i) + ".txt")) << b.failures[i];
      const std::string& f = b.failures[i];
      const auto start = f.find(":\n") + 2;
      // the program is everything up to the line after the last END of its deck
      std::size_t last = start;
      for (std::size_t at = f.find("      END\n", start); at != std::string::npos; at = f.find("      END\n", at + 1))
        last = at + 10;
      std::ofstream(fs::path(dir) / ("fail" + std::to_string(i) + ".f")) << f.substr(start, last - start);
    }
  std::printf("  seed %llu: %d programs, %d of %d units identical to the original compiler's\n",
              static_cast<unsigned long long>(seed), b.programs, b.identical, b.units);
  for (std::size_t i = 0; i < b.failures.size() && i < 3; ++i) ADD_FAILURE() << b.failures[i];
  if (b.failures.size() > 3) ADD_FAILURE() << b.failures.size() - 3 << " more";
}

int generated_count() {
  const char* n = std::getenv("SDS920_GENERATED_PROGRAMS");
  return n ? std::atoi(n) : 100;
}

}  // namespace

// A fixed seed, so that a failure is reproduced by the next run.
TEST(DigitekGenerated, FixedSeed) {
  NEED_DECKS();
  const char* s = std::getenv("SDS920_GENERATOR_SEED");
  const std::uint64_t seed = s ? std::strtoull(s, nullptr, 10) : 1965;
  report(compare_generated(decks.dir, seed, generated_count()), seed);
}

// And a new seed each day, printed (SDS920_GENERATOR_SEED=n reruns it as FixedSeed): the
// UTC day number, so that every run of one day (the Release and the sanitizer pass, CI,
// a rerun) compiles the same programs and a failure is reproduced by the next run.
TEST(DigitekGenerated, NewSeedEachDay) {
  NEED_DECKS();
  const std::uint64_t seed = static_cast<std::uint64_t>(std::time(nullptr)) / 86400;
  RecordProperty("seed", std::to_string(seed));
  report(compare_generated(decks.dir, seed, generated_count()), seed);
}
