// host_stop.h — the host's request to end a run: SIGINT, SIGTERM, a page's stop button.
//
//   // the application installs the handlers (app/main.cpp); the machine layer installs none
//   std::signal(SIGTERM, [](int sig) { sds::request_host_stop(sig); });
//   Stop s = machine.run();            // s.reason == StopReason::Interrupted, files flushed
//   if (int sig = sds::host_stop_signal()) ...   // write what was produced, exit 128 + sig
//
// The request is sticky: the run in progress stops at its next check (the CPU looks every
// 4096 instructions) and every later Machine::run returns at once with Interrupted, so a
// procedure, a series of runs (the figures) or a loop outside the emulator (the model's
// cycles) ends at its next look, with what it wrote complete. clear_host_stop() takes
// the request back (an interactive console after the user's ^C). request_host_stop() is
// async-signal-safe.
//
// Known inaccuracies: a request that comes between Machine::run's look at it and the
// CPU's start of a run is seen at that run's end (a look, a stop), not at once.
#pragma once

namespace sds {

class Cpu;

// Records the request (`why`: the signal number, or any non-zero code) and stops the
// CPU that is running, if one is.
void request_host_stop(int why);
// The request's code, 0 when there is none.
int host_stop_signal();
void clear_host_stop();

// Machine::run marks the CPU it runs so that a request reaches it (nullptr after).
void set_running_cpu(Cpu* cpu);

}  // namespace sds
