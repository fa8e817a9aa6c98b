#include "ode_runtime.hpp"

#include <atomic>
#include <mutex>

#include <ode/ode.h>

namespace gaitforge::sim {
namespace {

// ODE's init/close pairs must not interleave across threads.
std::mutex& ode_mutex() {
  static std::mutex m;
  return m;
}

// Counts ODE initialisations from scratch: a close drops every thread's ODE data, so a thread must
// allocate it again after the next initialisation.
std::atomic<unsigned>& ode_generation() {
  static std::atomic<unsigned> g{0};
  return g;
}

int& open_worlds() {
  static int n = 0;
  return n;
}

}  // namespace

void ode_acquire() {
  {
    const std::lock_guard lock(ode_mutex());
    dInitODE2(0);
    if (open_worlds()++ == 0) ++ode_generation();
  }
  ode_prepare_thread();
}

void ode_release() {
  const std::lock_guard lock(ode_mutex());
  --open_worlds();
  dCloseODE();
}

void ode_prepare_thread() {
  // Allocation is idempotent but not free, and step() calls this every cycle.
  thread_local unsigned prepared_for = 0;
  const unsigned now = ode_generation().load();
  if (prepared_for == now) return;
  dAllocateODEDataForThread(dAllocateMaskAll);
  prepared_for = now;
}

}  // namespace gaitforge::sim
