// original_harness.h — the surviving 1965 system on the emulated 920, driven routine by
// routine exactly as our run-time is (runtime_harness.h's PopDriver): frun.bo, the
// re-keyed 1963 run-time ("RT63"), repaired as it loads, and flib_corrected, the 1965-66
// library, both from ../shared/sds-software/decks/fortran.
//
//   std::string why;
//   auto o = OriginalSystem::open(why);        // nullptr and the reason without ../shared
//   o->pop("FLM", Real39(1.5), Real39(2.5)).value == Real39(3.75);
//   o->call("EXP", {PopDriver::real(Real39(1.0))}).value;   // the library's EXP
//
// How, as the operator ran it (sds-software README, goldens S2 and S3): the Digitek
// compiler deck compiles a driver program that names every library function, so that the
// loader pulls them; then FILL with the loader deck, the driver's object deck, the
// library, the two-card loader and frun.bo. At the two-card loader's halt frun.bo is in
// core: the repairs of ../shared/reference/rt63-arithmetic.md are applied there, each
// after checking the word as keyed (a different deck is refused, not patched). RUN at 1
// types LOADING COMPLETE. The entry addresses are read from the loader's map as typed.
//
// Known inaccuracies: the machine stays at the LOADING COMPLETE halt; the driver program
// never runs, only the routines it made the loader bring in. The search for ../shared:
// $SDS_SHARED, else the configured SDS_SHARED_DIR (../shared beside the source tree).
#pragma once

#include <unistd.h>
#include "tests/common/shared.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>

#include "emulator/machine.h"
#include "tests/fortran/runtime_harness.h"

namespace sds::fortran::test {

// The three keying errors of frun.bo (rt63-arithmetic.md): the word as keyed, the word
// its listing's comment and symbols call for.
struct Rt63Repair {
  Word address, keyed, repaired;
  const char* why;
};
inline constexpr Rt63Repair kRt63Repairs[] = {
    {0611, 04624002, 06624002, "FLM FORCE +: LRSH 2 (keyed as an RCH word that clears B)"},
    {0622, 04624002, 06624002, "FLM FORCE +: LRSH 2"},
    {0757, 04624002, 06624002, "DPM FORCE +: LRSH 2"},
    {0463, 01600777, 01602664, "FLS: MRG O777, the mask cell 02664 (keyed as absolute 0777)"},
    {0465, 01700777, 01702664, "FLS: EOR O777"},
    {01244, 03600072, 03600034, "XFA/FFA: STB E0SIZT (034), keyed as 072, the table size"},
    {01245, 06000072, 06000034, "XFA/FFA: SKR E0SIZT"},
};

using sds::test::shared_dir;

// The driver: one reference to each library routine the tests call.
inline const char* kOriginalDriver =
    "C     DRIVER: NAMES THE LIBRARY ROUTINES SO THAT THE LOADER BRINGS THEM IN\n"
    "      X=1.5\n      Y=2.3\n      I=3\n"
    "      Z=EXP(X)\n      Z=ALOG(X)\n      Z=SQRT(X)\n      Z=SIN(X)\n      Z=COS(X)\n"
    "      Z=ATAN(X)\n      Z=X**Y\n      Z=ABS(X)\n      I=IABS(I)\n"
    "      Z=AINT(X)\n      Z=AMOD(X,Y)\n      I=MOD(I,J)\n      Z=DIM(X,Y)\n      I=IDIM(I,J)\n"
    "      Z=SIGN(X,Y)\n      I=ISIGN(I,J)\n      I=IFIX(X)\n      Z=FLOAT(I)\n      Z=AMAX1(X,Y)\n"
    "      I=LOCF(X)\n"
    "      CALL SUB(X,Y,I)\n      STOP\n      END\n"
    "      SUBROUTINE SUB(A,B,J)\n      A=B\n      RETURN\n      END\n";

// The machine comes before the PopDriver that drives its CPU.
struct OriginalMachine {
  std::ostringstream tty, err;  // the typewriter's paper and the console's stop messages
  Machine m{tty, err};
};

class OriginalSystem : private OriginalMachine, public PopDriver {
 public:
  // nullptr with `why` when the decks are absent or the load goes wrong.
  static std::unique_ptr<OriginalSystem> open(std::string& why, bool repair = true) {
    const std::filesystem::path decks = shared_dir() / "sds-software/decks/fortran";
    for (const char* d : {"fort", "fldr", "flib_corrected", "ldr_2crd", "frun.bo"})
      if (!std::filesystem::exists(decks / d)) {
        why = (decks / d).string() + " is absent (../shared/sds-software not beside the checkout)";
        return nullptr;
      }
    try {
      return std::unique_ptr<OriginalSystem>(new OriginalSystem(decks, repair));
    } catch (const std::exception& e) {
      why = e.what();
      return nullptr;
    }
  }

  Machine& machine() { return m; }
  std::string paper() const { return tty.str(); }  // everything typed, the load map included

  // Links `units` (ours, e.g. the library decks of fortran/runtime) into this machine's
  // free core from `origin`, their references to the library resolved against the 1965
  // routines' entries (those named in `use_original`) or among themselves. Only their
  // relocatable words are stored: the POP vector and low memory stay the 1963 run-time's.
  // Returns the entries of the units linked.
  std::map<std::string, Word> link_ours(const std::vector<loader::ObjectUnit>& units, Word origin,
                                        const std::vector<std::string>& use_original = {}) {
    loader::ObjectUnit theirs;
    theirs.name = "ORIGINAL";
    for (const std::string& n : use_original) theirs.defs.push_back({n, entry(n), false});
    std::vector<loader::ObjectUnit> all = units;
    all.push_back(theirs);
    loader::LinkOptions opt;
    opt.memory_words = 16384;
    opt.origin = origin;
    const loader::LinkResult l = loader::link(all, {}, opt);
    if (!l.ok()) throw std::runtime_error("link: " + l.diagnostics[0].message);
    std::map<std::string, Word> out;
    for (const loader::PlacedUnit& p : l.units) {
      if (p.name == "ORIGINAL") continue;
      for (Word k = 0; k < p.size; ++k) m.cpu().memory().write(p.origin + k, l.image.words[p.origin + k]);
    }
    for (const loader::ObjectUnit& u : units)
      for (const loader::Definition& d : u.defs) out[d.name] = l.entries.at(d.name);
    return out;
  }

 protected:
  Stop run_cpu(std::uint64_t budget) override { return m.run(0, budget); }

 private:
  OriginalSystem(const std::filesystem::path& decks, bool repair)
      : PopDriver(m.cpu(), {}) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sds920-original-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    struct Cleanup {
      fs::path d;
      ~Cleanup() {
        std::error_code ec;
        fs::remove_all(d, ec);
      }
    } cleanup{dir};
    const fs::path src = dir / "driver.f", bo = dir / "driver.bo";
    std::ofstream(src) << kOriginalDriver;
    {
      std::ostringstream out, err;
      Machine c(out, err);
      must(c, "att cr " + (decks / "fort").string() + "," + src.string(), err);
      must(c, "att -n cp " + bo.string(), err);
      for (int n = 1; n <= 4; ++n) c.cpu().set_breakpoint_switch(n, false);
      must(c, "boot cr", err);
      must(c, "c", err);  // the main program
      must(c, "c", err);  // SUB
      must(c, "det cp", err);
      if (out.str().find("SUBPROGRAMS REQUIRED") == std::string::npos)
        throw std::runtime_error("Digitek compiler: no SUBPROGRAMS REQUIRED typed:\n" + out.str());
    }
    must(m, "att cr " + (decks / "fldr").string() + "," + bo.string() + "," + (decks / "flib_corrected").string() +
                "," + (decks / "ldr_2crd").string() + "," + (decks / "frun.bo").string(),
         err);
    m.cpu().set_breakpoint_switch(1, false);  // loader output on the typewriter
    m.cpu().set_breakpoint_switch(2, true);   // type the load map
    must(m, "boot cr", err);                  // LOAD MAIN PROGRAM.
    must(m, "c", err);                        // loads; the two-card loader halts at 4
    if (m.cpu().regs().p != 5) throw std::runtime_error("loader: no halt at 4 after frun.bo:\n" + tty.str());
    if (repair)
      for (const Rt63Repair& r : kRt63Repairs) {
        const Word w = m.cpu().memory().read(r.address);
        if (w != r.keyed)
          throw std::runtime_error("frun.bo: " + octal(r.address) + " holds " + octal(w) + ", not the keyed " +
                                   octal(r.keyed) + " the repair expects (" + r.why + ")");
        m.cpu().memory().write(r.address, r.repaired);
      }
    must(m, "dep p 1", err);
    must(m, "c", err);  // LOADING COMPLETE
    if (tty.str().find("LOADING COMPLETE") == std::string::npos)
      throw std::runtime_error("run-time: no LOADING COMPLETE:\n" + tty.str());
    // The map: NAME ENTRY ORIGIN LAST SIZE, a second entry of a unit on a line of its own.
    std::istringstream map(tty.str());
    std::string line;
    const std::regex row(R"(^([A-Z0-9$]+) +([0-7]{5})\b.*)");
    std::smatch mt;
    while (std::getline(map, line))
      if (line.erase(line.find_last_not_of("\r ") + 1); std::regex_match(line, mt, row)) entries()[mt[1]] = static_cast<Word>(std::stoul(mt[2], nullptr, 8));
    for (const char* f : {"EXP", "ALOG", "SQRT", "SIN", "COS", "ATAN", "230SYS", "ABS", "201SYS", "202SYS"})
      if (!has(f)) throw std::runtime_error(std::string("loader map: no ") + f + ":\n" + tty.str());
    // The end of the LOADING COMPLETE line is still in the W buffer: let it be typed now.
    call("ABS", {real(Real39(1.0))});
  }

  static void must(Machine& m, const std::string& cmd, std::ostringstream& err) {
    if (!m.console().execute(cmd)) throw std::runtime_error("console: " + cmd + ": " + err.str());
  }
};

}  // namespace sds::fortran::test
