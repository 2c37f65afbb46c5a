// host_stop.cpp — see host_stop.h.
#include "emulator/host_stop.h"

#include <atomic>
#include <csignal>

#include "emulator/cpu.h"

namespace sds {
namespace {
volatile std::sig_atomic_t g_request = 0;
std::atomic<Cpu*> g_running{nullptr};
static_assert(std::atomic<Cpu*>::is_always_lock_free, "a signal handler reads it");
}  // namespace

void request_host_stop(int why) {
  g_request = why ? why : 1;
  if (Cpu* c = g_running.load()) c->interrupt();
}

int host_stop_signal() { return g_request; }
void clear_host_stop() { g_request = 0; }
void set_running_cpu(Cpu* cpu) { g_running.store(cpu); }

}  // namespace sds
