// main.cpp — the page's way into the emulator (WebAssembly only): C functions over one
// FrontPanel (front_panel.h), called from web/page/panel.js as Module._sds_* (Module.ccall
// for the two that run the machine). Nothing here emulates or answers a halt; each
// function is a line or two over the panel, the Machine and its devices (docs/WEB.md
// lists them with what the page does with each).
//
//   sds_build()                         -> 0, or 1 with sds_text() the diagnostics
//   sds_new_machine()                   a fresh 920 with the memo's program loaded
//   await ccall("sds_play", ..., ["idp-start.op", 0], {async: true})   the operator plays
//   await ccall("sds_command", ..., ["c"], {async: true})              RUN (console `c`)
//   sds_state()                         -> doubles: registers, clock, what the page shows
//
// sds_play and sds_command run the machine and give the browser its turns in between
// (Asyncify: sds_turn unwinds to the event loop and comes back); while one runs
// the page calls only the functions that do not run the machine (state, paper, D-A,
// switches, keys, halt, speed).
#include <emscripten.h>

#include <algorithm>
#include <string>
#include <vector>

#include "emulator/pause.h"
#include "web/front_panel.h"

namespace {

// The browser's turn: a timer for a pause, else a message to the page itself, which
// browsers do not hold back to 4 ms as they do a timer of 0 ms.
EM_ASYNC_JS(void, sds_turn, (double ms), {
  await new Promise((resolve) => {
    if (ms > 0) return setTimeout(resolve, ms);
    const c = new MessageChannel();
    c.port1.onmessage = () => resolve();
    c.port2.postMessage(0);
  });
});

sds::web::FrontPanel& panel() {
  static sds::web::FrontPanel fp("/sds920", {[] { return emscripten_get_now(); }, [](double ms) { sds_turn(ms); }});
  return fp;
}

std::string g_text;           // the last text handed to the page
std::vector<double> g_buffer;  // the last numbers handed to the page
int g_count = 0;               // how many records g_buffer holds

// What sds_state() returns, by index (panel.js reads the same names).
enum State {
  kA, kB, kX, kP, kOv, kSw1, kSw2, kSw3, kSw4, kCycles, kInstructions, kSeconds, kRunning, kStanding,
  kPause, kStopReason, kWaitingKey, kKeysPending, kPaperLength, kSamples, kScopeErased, kStrokes, kPenX,
  kPenY, kPenDown, kBusyMs, kBuildMs, kEnding, kScopeXY, kScopeOrigin, kCount
};
double g_state[kCount];

}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE int sds_build() {
  g_text = panel().build();
  if (!g_text.empty()) return 1;
  panel().new_machine();
  return 0;
}

EMSCRIPTEN_KEEPALIVE const char* sds_text() { return g_text.c_str(); }

EMSCRIPTEN_KEEPALIVE void sds_new_machine() { panel().new_machine(); }

// Runs the machine: call with {async: true}.
EMSCRIPTEN_KEEPALIVE int sds_play(const char* procedure, int halts) {
  return panel().play(procedure, static_cast<unsigned>(halts));
}

// May run the machine (go, c, step, boot): call with {async: true}. 1 if the line was bad.
EMSCRIPTEN_KEEPALIVE int sds_command(const char* line) { return panel().command(line) ? 0 : 1; }

EMSCRIPTEN_KEEPALIVE void sds_halt() { panel().halt(); }

EMSCRIPTEN_KEEPALIVE void sds_speed(double ratio) { panel().set_speed(ratio); }

// The storage tube's erase button and its position control (inches, 0 V of the vertical).
EMSCRIPTEN_KEEPALIVE void sds_erase_scope() { panel().machine().dac().erase_scope(); }
EMSCRIPTEN_KEEPALIVE void sds_scope_origin(double inches) { panel().machine().dac().scope_origin_y = inches; }
// The tube's mode, as `set dac scope=xy` / `set dac scope=time`.
EMSCRIPTEN_KEEPALIVE void sds_scope_xy(int on) {
  panel().machine().dac().scope_mode = on ? sds::io::ScopeMode::XY : sds::io::ScopeMode::Time;
}

EMSCRIPTEN_KEEPALIVE void sds_switch(int n, int on) {
  if (n >= 1 && n <= 4) panel().machine().cpu().set_breakpoint_switch(n, on != 0);
}

// One key at the typewriter (its character code); 1 with sds_text() the reason if it has
// none. A number, not a string: the page calls this while a run is suspended, when a
// ccall would take over the run's promise (see panel.js, call()).
EMSCRIPTEN_KEEPALIVE int sds_key(int code) {
  if (code <= 0 || code > 127) {
    g_text = "no typewriter key for U+" + std::to_string(code);
    return 1;
  }
  g_text = panel().type(std::string(1, static_cast<char>(code)));
  return g_text.empty() ? 0 : 1;
}

// Console output and the operator's log since the last call.
EMSCRIPTEN_KEEPALIVE const char* sds_output() {
  g_text = panel().take_output();
  return g_text.c_str();
}

// The typewriter's paper from character `from` (its length is in the state).
EMSCRIPTEN_KEEPALIVE const char* sds_paper(int from) {
  const std::string& p = panel().machine().typewriter().printed();
  return p.c_str() + std::min<std::size_t>(static_cast<std::size_t>(from), p.size());
}

// D-A samples [from, from + max) as (920 seconds, channel, volts) triples; sds_count()
// says how many.
EMSCRIPTEN_KEEPALIVE const double* sds_samples(int from, int max) {
  const auto& s = panel().machine().dac().samples();
  g_buffer.clear();
  g_count = 0;
  for (std::size_t i = static_cast<std::size_t>(from); i < s.size() && i < static_cast<std::size_t>(from + max); ++i)
    g_buffer.insert(g_buffer.end(), {s[i].seconds, static_cast<double>(s[i].channel), s[i].volts}), ++g_count;
  return g_buffer.data();
}

// The plotter's stroke n from point `from` as (x, y) pairs, fractions of full scale;
// sds_count() says how many.
EMSCRIPTEN_KEEPALIVE const double* sds_stroke(int n, int from) {
  const auto& strokes = panel().machine().dac().plotter().strokes();
  g_buffer.clear();
  g_count = 0;
  if (n >= 0 && static_cast<std::size_t>(n) < strokes.size())
    for (std::size_t i = static_cast<std::size_t>(from); i < strokes[static_cast<std::size_t>(n)].size(); ++i) {
      const sds::io::PlotPoint& p = strokes[static_cast<std::size_t>(n)][i];
      g_buffer.insert(g_buffer.end(), {p.x, p.y}), ++g_count;
    }
  return g_buffer.data();
}

EMSCRIPTEN_KEEPALIVE int sds_count() { return g_count; }

EMSCRIPTEN_KEEPALIVE const double* sds_state() {
  sds::web::FrontPanel& fp = panel();
  sds::Machine& m = fp.machine();
  const sds::Cpu& cpu = m.cpu();
  const auto& r = cpu.regs();
  g_state[kA] = r.a, g_state[kB] = r.b, g_state[kX] = r.x, g_state[kP] = r.p, g_state[kOv] = r.ov;
  for (int n = 1; n <= 4; ++n) g_state[kSw1 + n - 1] = cpu.breakpoint_switch(n);
  g_state[kCycles] = static_cast<double>(cpu.cycles());
  g_state[kInstructions] = static_cast<double>(cpu.instructions());
  g_state[kSeconds] = cpu.seconds();
  g_state[kRunning] = fp.running();
  g_state[kStanding] = fp.standing();
  g_state[kPause] = fp.pause();
  g_state[kStopReason] = static_cast<double>(fp.last_stop().reason);
  g_state[kWaitingKey] = fp.waiting_for_key();
  g_state[kKeysPending] = static_cast<double>(m.typewriter().pending_keys());
  g_state[kPaperLength] = static_cast<double>(m.typewriter().printed().size());
  g_state[kSamples] = static_cast<double>(m.dac().samples().size());
  g_state[kScopeErased] = static_cast<double>(m.dac().scope_erased_at());
  g_state[kStrokes] = static_cast<double>(m.dac().plotter().strokes().size());
  g_state[kPenX] = m.dac().plotter().position().x;
  g_state[kPenY] = m.dac().plotter().position().y;
  g_state[kPenDown] = m.dac().plotter().pen_down();
  g_state[kBusyMs] = fp.busy_ms();
  g_state[kBuildMs] = fp.build_ms();
  g_state[kEnding] = static_cast<double>(fp.ending());
  g_state[kScopeXY] = m.dac().scope_mode == sds::io::ScopeMode::XY;
  g_state[kScopeOrigin] = m.dac().scope_origin_y;
  return g_state;
}

EMSCRIPTEN_KEEPALIVE int sds_state_count() { return kCount; }

}  // extern "C"

int main() { return 0; }
