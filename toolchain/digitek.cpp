// digitek.cpp — see digitek.h.
#include "toolchain/digitek.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "emulator/machine.h"
#include "emulator/operator.h"
#include "emulator/text.h"

namespace fs = std::filesystem;

namespace sds::toolchain {
namespace {

// The operators (listings/procedures/): digitek-compile.op, digitek-load.op.
constexpr const char* kCompileProcedure =
#include "toolchain/digitek_compile_procedure.inc"
    ;
constexpr const char* kLoadProcedure =
#include "toolchain/digitek_load_procedure.inc"
    ;

// A scratch file for the card punch, removed on destruction.
struct ScratchFile {
  fs::path path;
  explicit ScratchFile(const std::string& what) {
    static std::atomic<int> n{0};
    path = fs::temp_directory_path() /
           ("sds920-" + what + "-" + std::to_string(::getpid()) + "-" + std::to_string(n++) + ".cbn");
  }
  ~ScratchFile() {
    std::error_code ec;
    fs::remove(path, ec);
  }
  std::vector<std::uint8_t> bytes() const {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
};

// A machine of `memory` words and the operator playing one of the procedures above.
struct Run {
  std::ostringstream tty, err, log;
  Machine m{tty, err};
  Operator op{m, log};
  Run(std::size_t memory, const char* procedure, const char* name,
      const std::vector<std::pair<std::string, std::string>>& params) {
    m.cpu().memory().resize(memory);
    for (const auto& [k, v] : params) op.set(k, v);
    if (std::string e = op.parse(procedure, name); !e.empty()) throw std::logic_error(e);
  }
  // The typewriter's paper, carriage returns removed: all of it, or between two marks.
  std::string typed() const { return text::without_cr(tty.str()); }
  std::string paper(std::size_t from, std::size_t to) const {
    return text::without_cr(m.typewriter().printed().substr(from, to - from));
  }
  // Why the procedure did not end at its `stop`: the stop no block answers, or the
  // limit that ended it (what stopped, P, the 920 time).
  std::string why() {
    if (op.ending() == Operator::Ending::BadStart) return log.str() + err.str();
    if (op.ending() == Operator::Ending::Unanswered || op.why_ended().empty())
      return m.console().stop_message(op.last_stop()) + " " + err.str();
    return op.why_ended();
  }
};

std::vector<io::Card> deck_cards(const fs::path& p) { return io::read_deck(p.string()); }

}  // namespace

DeckSearch find_digitek_decks(const std::string& option, const fs::path& source_root) {
  DeckSearch d;
  std::string how;
  if (!option.empty()) {
    d.dir = option;
    how = "--decks " + option;
  } else if (const char* e = std::getenv(kDigitekDecksEnv); e && *e) {
    d.dir = e;
    how = std::string("$") + kDigitekDecksEnv + " = " + e;
  } else {
    d.dir = source_root / ".." / "shared" / "sds-software" / "decks" / "fortran";
    how = "the default " + d.dir.lexically_normal().string();
  }
  for (const char* deck : kDigitekDecks)
    if (!fs::exists(d.dir / deck)) {
      d.error = "the Digitek FORTRAN II deck '" + std::string(deck) + "' is not in " + d.dir.string() + " (" + how +
                "). The original compiler, loader, library and run-time decks (PAL 850957: fort, fldr, "
                "flib_corrected, ldr_2crd, frun.bo) come from Ken Rector's SDS software kit "
                "(github.com/kenrector/sds-kit, fortransa/); name their folder with --decks DIR or $" +
                kDigitekDecksEnv + ".";
      return d;
    }
  return d;
}

DigitekCompile digitek_compile(const fs::path& decks, const std::string& source, const std::string& name,
                               bool list_all) {
  DigitekCompile r;
  try {
    ScratchFile punch("digitek-deck");
    Run run(8192, kCompileProcedure, "digitek-compile.op", {{"PUNCH", punch.path.string()}, {"BPT2", list_all ? "0" : "1"}});
    std::vector<io::Card> cards = deck_cards(decks / "fort");
    const std::size_t compiler_cards = cards.size();
    for (io::Card& c : io::text_to_cards(source, name)) cards.push_back(std::move(c));
    const std::size_t source_cards = cards.size() - compiler_cards;
    run.m.card_reader().attach_cards(std::move(cards), {(decks / "fort").string(), name});
    const bool done = run.op.run() == 0 && run.op.ending() == Operator::Ending::Stopped;
    // The marks are the COMPILER READY halts: the first after FILL, then one after each unit.
    const auto& marks = run.op.marks();
    if (marks.empty()) throw std::runtime_error("the compiler deck did not start: " + run.why());
    if (run.paper(0, marks[0].paper).find("COMPILER READY") == std::string::npos)
      throw std::runtime_error("the compiler did not type COMPILER READY:\n" + run.typed());
    for (std::size_t k = 1; k < marks.size(); ++k) {
      DigitekUnitListing u;
      u.listing = run.paper(marks[k - 1].paper, marks[k].paper);
      const auto ready = u.listing.rfind("COMPILER READY");
      if (ready == std::string::npos)
        throw std::runtime_error("unit " + std::to_string(r.units.size() + 1) + " did not end at COMPILER READY:\n" +
                                 u.listing);
      u.listing.erase(ready);
      while (!u.listing.empty() && u.listing.front() == '\n') u.listing.erase(0, 1);
      u.syntax_error = u.listing.find("\nSYNTAX") != std::string::npos;
      r.units.push_back(std::move(u));
    }
    if (!done) throw std::runtime_error("compiling unit " + std::to_string(r.units.size() + 1) + ": " + run.why());
    if (source_cards == 0) throw std::runtime_error(name + ": no cards");
    run.m.console().execute("det cp");
    r.typed = run.typed();
    r.deck = punch.bytes();
    r.ok = true;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

const DigitekMapLine* DigitekLoad::find(const std::string& name) const {
  for (const DigitekMapLine& l : map)
    if (l.name == name) return &l;
  return nullptr;
}

std::vector<DigitekMapLine> parse_digitek_map(const std::string& typed) {
  // "NAME      ENTRY ORIGIN   LAST SIZE/10 COMMON   BASE": right-aligned fields ending in
  // the header's columns; "=   100   03261" label lines come before their unit's line.
  std::vector<DigitekMapLine> out;
  std::vector<std::pair<int, Word>> labels;
  std::istringstream in(typed);
  std::string line;
  bool in_map = false;
  auto field = [](const std::string& l, std::size_t end, std::size_t width) {
    if (l.size() < end - width) return std::string();
    return std::string(text::trim(l.substr(end - width, width)));
  };
  auto oct = [](const std::string& s) { return static_cast<Word>(std::stoul(s, nullptr, 8)); };
  while (std::getline(in, line)) {
    if (line.rfind("NAME      ENTRY", 0) == 0) {
      in_map = true;
      continue;
    }
    if (!in_map) continue;
    if (line.size() > 1 && line[0] == '=') {
      std::istringstream ls(line.substr(1));
      int label = 0;
      std::string addr;
      if (ls >> label >> addr) labels.push_back({label, oct(addr)});
      continue;
    }
    if (line.size() < 36 || line[0] == ' ') continue;
    DigitekMapLine m;
    m.name = field(line, 8, 8);
    const std::string entry = field(line, 15, 6), origin = field(line, 22, 6), last = field(line, 29, 6),
                      size = field(line, 37, 8), common = field(line, 44, 7), base = field(line, 51, 7);
    if (entry.empty() || origin.empty() || last.empty() || size.empty()) continue;
    try {
      m.entry = oct(entry);
      m.origin = oct(origin);
      m.last = oct(last);
      m.size = std::stoi(size);
      if (!common.empty()) m.common = oct(common);
      if (!base.empty()) m.base = oct(base);
    } catch (const std::exception&) {
      continue;
    }
    m.labels = std::move(labels);
    labels.clear();
    out.push_back(std::move(m));
  }
  return out;
}

DigitekLoad digitek_load(const fs::path& decks, const std::vector<std::vector<std::uint8_t>>& objects,
                         const DigitekLoadOptions& o) {
  DigitekLoad r;
  try {
    Run run(o.memory_words, kLoadProcedure, "digitek-load.op",
            {{"BPT2", o.map ? "1" : "0"}, {"BPT3", o.label_map ? "1" : "0"}, {"LOADED", o.run_time ? "00005" : ""}});
    std::vector<io::Card> cards = deck_cards(decks / "fldr");
    std::vector<std::string> names = {(decks / "fldr").string()};
    for (std::size_t k = 0; k < objects.size(); ++k) {
      const std::string n = "object deck " + std::to_string(k + 1);
      for (io::Card& c : io::cbn_to_cards(objects[k], n)) cards.push_back(std::move(c));
      names.push_back(n);
    }
    std::vector<const char*> after = {"flib_corrected"};
    if (o.run_time) after.insert(after.end(), {"ldr_2crd", "frun.bo"});
    for (const char* d : after) {
      for (io::Card& c : deck_cards(decks / d)) cards.push_back(std::move(c));
      names.push_back((decks / d).string());
    }
    run.m.card_reader().attach_cards(std::move(cards), names);
    run.op.run();
    // Ended at the load's halt (`stop`), or at another halt no block answers (the loader's
    // complaints, read below from the paper); anything else is a failed run.
    const bool halted = run.op.ending() == Operator::Ending::Stopped ||
                        (run.op.ending() == Operator::Ending::Unanswered && run.op.last_stop().reason == StopReason::Halt);
    if (run.op.marks().empty()) throw std::runtime_error("the loader deck did not start: " + run.why());
    if (!halted) throw std::runtime_error("loading: " + run.why() + "\n" + run.typed());
    r.typed = run.typed();
    if (r.typed.find("LOAD MAIN PROGRAM.") == std::string::npos)
      throw std::runtime_error("the loader did not type LOAD MAIN PROGRAM.:\n" + r.typed);
    r.map = parse_digitek_map(r.typed);
    if (const auto m = r.typed.find("MISSING SUBPROGRAMS:"); m != std::string::npos) {
      std::istringstream in(r.typed.substr(m + 20));
      for (std::string w; in >> w && w != "LOAD";) r.missing.push_back(w);
      std::string list;
      for (const auto& n : r.missing) list += " " + n;
      throw std::runtime_error("the loader asks for missing subprograms:" + list);
    }
    if (const auto bad = r.typed.find("ILLEGAL INPUT"); bad != std::string::npos)
      throw std::runtime_error("the loader rejected the input: " + r.typed.substr(bad));
    if (run.op.ending() != Operator::Ending::Stopped)
      throw std::runtime_error("the load did not end at the two-card loader's halt (P " +
                               octal(run.m.cpu().regs().p, 5) + "):\n" + r.typed);
    r.image = loader::Image(o.memory_words);
    for (Word a = 0; a < o.memory_words; ++a) r.image.set(a, run.m.cpu().memory().read(a));
    r.image.start = 1;
    r.ok = true;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

}  // namespace sds::toolchain
