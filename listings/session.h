// session.h — the memo's program on an emulated 920 at the operator's console: the
// Machine, the program built and loaded, and the 1965 operator (emulator/operator.h)
// playing the procedures of listings/procedures/ one after another. Shared by
// reproduce.cpp (the transcript, the ODP start), figures.cpp (Appendix E's figures) and
// timing_probe.cpp; none of them answers a halt itself.
//
//   Session s(root, &std::cout);                 // echo the typewriter to stdout
//   toolchain::load_program(build_memo_program(root), s.m);
//   Played p = s.play("odp-start.op", {{"BREAKPOINTS", "off"}},
//                     [](const Operator& op) { return op.marks().size() < 3; });  // 3 cycles
//   p.marks[0].seconds                           // the first "nnnn RPM" line's 920 time
//   s.paper()                                    // everything the typewriter typed
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "emulator/machine.h"
#include "emulator/operator.h"
#include "loader/linker.h"

namespace sds::listings {

// What a procedure did, after it ended.
struct Played {
  std::vector<Operator::Mark> marks;
  unsigned halts = 0, pauses = 0;  // halts - pauses: run-time error halts answered with RUN
  Operator::Ending ending = Operator::Ending::NotRun;
  Stop last_stop;
};

class Session {
 public:
  // `root` holds listings/procedures; `echo` gets the typewriter's output as it is typed,
  // `log` the operator's log (stops, switches, marks); either may be null.
  Session(const std::filesystem::path& root, std::ostream* echo, std::ostream* log = nullptr);

  // Plays listings/procedures/NAME with these parameters until it ends: `look` as
  // Operator::on_look, `setup` may change the operator (its limits) before it runs.
  // Throws std::runtime_error when the procedure cannot be read or the machine stopped
  // where it has no answer (with the stop and the machine's messages).
  using Look = std::function<bool(const Operator&)>;
  Played play(const std::string& name, const std::map<std::string, std::string>& params = {},
              const Look& look = {}, const std::function<void(Operator&)>& setup = {});

  const std::string& paper() const { return m.typewriter().printed(); }
  std::string messages() const { return err_.str(); }

 private:
  std::ostream null_{nullptr};
  std::ostringstream err_;
  std::filesystem::path procedures_;
  std::ostream* log_;

 public:
  Machine m;
};

// The program of the memo's map (Appendix D), in its order (main program, INTRKPMC,
// ACCEL, the plotter routines, DMATH1, DACON), compiled and assembled from root/listings
// and linked as the 920 had it (8K, COMMON at 17560) with root/fortran/runtime. Throws
// std::runtime_error with the diagnostics.
loader::LinkResult build_memo_program(const std::filesystem::path& root);

}  // namespace sds::listings
