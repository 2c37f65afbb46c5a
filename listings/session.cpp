// session.cpp — see session.h.
#include "listings/session.h"

#include <stdexcept>

#include "toolchain/build_program.h"

namespace sds::listings {

loader::LinkResult build_memo_program(const std::filesystem::path& root) {
  std::vector<std::filesystem::path> sources;
  for (const char* f : {"main.f", "intrkpmc.f", "accel.f", "timeplot.f", "conplot1.f", "xyaxes.f", "setpen.f",
                        "penup.f", "pendown.f", "dmath1.s", "dacon.s"})
    sources.push_back(root / "listings" / f);
  return toolchain::build_program(sources, root / "fortran" / "runtime", 8192);
}

Session::Session(const std::filesystem::path& root, std::ostream* echo, std::ostream* log)
    : procedures_(root / "listings" / "procedures"), log_(log), m(echo ? *echo : null_, err_) {}

Played Session::play(const std::string& name, const std::map<std::string, std::string>& params,
                     const Look& look, const std::function<void(Operator&)>& setup) {
  Operator op(m, log_ ? *log_ : null_);
  for (const auto& [k, v] : params) op.set(k, v);
  if (std::string e = op.load((procedures_ / name).string()); !e.empty()) throw std::runtime_error(e);
  if (look) op.on_look([&] { return look(op); });
  if (setup) setup(op);
  const int status = op.run();
  Played p{op.marks(), op.halts(), op.pauses(), op.ending(), op.last_stop()};
  if (status != 0) {
    using E = Operator::Ending;
    std::string why;
    if (!m.limit_reached().empty()) why = name + ": " + m.limit_message();
    else if (op.ending() == E::RunLimit || op.ending() == E::OutputError || op.ending() == E::Interrupted)
      why = name + ": " + op.why_ended();
    else
      why = name + ": the machine stopped where the procedure has no answer: " + m.console().stop_message(op.last_stop());
    if (!err_.str().empty()) why += "\n" + err_.str();
    throw std::runtime_error(why);
  }
  return p;
}

}  // namespace sds::listings
