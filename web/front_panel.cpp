// front_panel.cpp — see front_panel.h.
#include "web/front_panel.h"

#include <algorithm>
#include <stdexcept>

#include "emulator/pause.h"
#include "listings/session.h"
#include "toolchain/build_program.h"

namespace sds::web {

// ---- pacing --------------------------------------------------------------------------

void Pacer::turn(double ms) {
  const double t0 = host_.now_ms();
  busy_ms_ += t0 - last_turn_;
  host_.sleep_ms(ms);
  last_turn_ = host_.now_ms();
  if (ms == 0) turn_ms_ += 0.2 * (last_turn_ - t0 - turn_ms_);
}

void Pacer::restart() {
  anchored_ = false;
  last_turn_ = host_.now_ms();
}

void Pacer::stop() {
  const double now = host_.now_ms();
  busy_ms_ += now - last_turn_;
  last_turn_ = now;
}

void Pacer::pace(double seconds) {
  const double now = host_.now_ms();
  if (!anchored_) {
    wall0_ = now, emu0_ = seconds;
    anchored_ = true;
    return;
  }
  if (ratio_ > 0) {
    // When the host's clock should read this 920 time.
    const double due = wall0_ + (seconds - emu0_) / ratio_ * 1e3;
    // A browser's shortest timer is about 4 ms: sleep only when that far ahead.
    if (due - now >= 4) return turn(due - now);
    // A host that cannot keep up does not race afterwards to catch up.
    if (now - due > 250) wall0_ = now, emu0_ = seconds;
  }
  // The host's turns (drawing the page) take at most a fifth of the time.
  if (now - last_turn_ >= std::clamp(4 * turn_ms_, kTurnMs, kMaxWorkMs)) turn(0);
}

// ---- the panel -----------------------------------------------------------------------

FrontPanel::FrontPanel(std::filesystem::path root, Host host)
    : root_(std::move(root)), host_(host), pace_(std::move(host)) {
  new_machine();
}

FrontPanel::~FrontPanel() = default;

std::string FrontPanel::build() {
  const double t0 = host_.now_ms();
  try {
    program_ = std::make_unique<loader::LinkResult>(listings::build_memo_program(root_));
  } catch (const std::exception& e) {
    return e.what();
  }
  build_ms_ = host_.now_ms() - t0;
  return {};
}

void FrontPanel::new_machine() {
  m_.reset();  // the old machine completes its files first
  m_ = std::make_unique<Machine>(out_, out_);
  m_->set_echo_typewriter(false);  // the page has the paper
  if (program_) toolchain::load_program(*program_, *m_);
  // The page paces the run in slices of its own; a console cycle limit is not applied here.
  m_->console().set_runner([this](std::uint64_t max_instructions, Cycle) { return run_sliced(max_instructions); });
  last_stop_ = Stop{};
  standing_ = waiting_key_ = running_ = halt_requested_ = false;
  procedure_.clear();
  ending_ = Operator::Ending::NotRun;
}

int FrontPanel::play(const std::string& name, unsigned halts) {
  procedure_ = name;
  halt_requested_ = false;
  Operator op(*m_, out_);
  if (std::string e = op.load((root_ / "listings" / "procedures" / name).string()); !e.empty()) {
    out_ << e << '\n';
    ending_ = Operator::Ending::BadStart;
    return 2;
  }
  if (halts) op.limits().halts = halts;
  op.on_look([this] {
    pace_.pace(m_->cpu().seconds());
    return !halt_requested_;
  });
  running_ = true, standing_ = false;
  pace_.restart();
  const int status = op.run();
  pace_.stop();
  running_ = false;
  ending_ = op.ending();
  last_stop_ = op.last_stop();
  // Ended at a look (a block's stop while the program ran, a time limit, HALT): the
  // machine stands where it was; HALT makes that a stop.
  standing_ = last_stop_.reason == StopReason::CycleLimit;
  if (halt_requested_) {
    last_stop_ = halt_now();
    out_ << '\n' << m_->console().stop_message(last_stop_) << '\n';
  }
  return status;
}

bool FrontPanel::command(const std::string& line) {
  halt_requested_ = false;
  return m_->console().execute(line);
}

std::string FrontPanel::type(const std::string& text) {
  std::string error;
  m_->typewriter().type(text, m_->cpu().cycles(), error);
  return error;
}

// A stop with nothing run: Machine::run with no instruction to execute brings the
// devices to the clock as at any stop; the console calls it what SIMH calls ^E.
Stop FrontPanel::halt_now() {
  halt_requested_ = false;
  standing_ = false;
  Stop s = m_->run(0, 0);
  s.reason = StopReason::Interrupted;
  return s;
}

bool FrontPanel::waits_for_key(const Stop& s, const Machine& m) {
  return s.reason == StopReason::IoStall && m.typewriter().pending_keys() == 0 &&
         s.message.find("operator") != std::string::npos;
}

// The console's go/c/step/boot: slices of 920 time (shorter at lower speeds, so the
// lamps move smoothly), the pacer between them; a program waiting for a key waits for
// the user, as at the real typewriter.
Stop FrontPanel::run_sliced(std::uint64_t max_instructions) {
  Cpu& cpu = m_->cpu();
  running_ = true, standing_ = false, waiting_key_ = false;
  pace_.restart();
  const double ratio = pace_.ratio();
  const double slice_s = ratio > 0 ? std::clamp(ratio * 0.016, 0.01, 0.2) : 0.2;
  const Cycle slice = static_cast<Cycle>(slice_s * 1e6 / cpu.config().cycle_us);
  std::uint64_t left = max_instructions;
  Stop s;
  for (;;) {
    if (halt_requested_) {
      s = halt_now();
      break;
    }
    const std::uint64_t i0 = cpu.instructions();
    s = m_->run(cpu.cycles() + slice, left);
    if (left != UINT64_MAX) left -= std::min(left, cpu.instructions() - i0);
    if (s.reason == StopReason::CycleLimit) {
      if (left == 0) {  // the step count ran out with the slice
        s = m_->run(0, 0);
        break;
      }
      pace_.pace(cpu.seconds());
      continue;
    }
    if (waits_for_key(s, *m_)) {
      waiting_key_ = true;
      pace_.idle(20);
      pace_.restart();
      continue;
    }
    break;
  }
  pace_.stop();
  running_ = waiting_key_ = false;
  last_stop_ = s;
  return s;
}

int FrontPanel::pause() const {
  if (running_ || standing_ || last_stop_.reason != StopReason::Halt) return -1;
  return pause_number(m_->cpu().memory().read(m_->cpu().regs().p));
}

std::string FrontPanel::take_output() {
  std::string s = out_.str();
  out_.str({});
  return s;
}

}  // namespace sds::web
