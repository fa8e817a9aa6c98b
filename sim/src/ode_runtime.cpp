#include "ode_runtime.hpp"

#include <mutex>

#include <ode/ode.h>

namespace gaitforge::sim {
namespace {
// ODE's init/close pairs must not interleave across threads.
std::mutex& ode_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

void ode_acquire() {
  {
    const std::lock_guard lock(ode_mutex());
    dInitODE2(0);
  }
  ode_prepare_thread();
}

void ode_release() {
  const std::lock_guard lock(ode_mutex());
  dCloseODE();
}

void ode_prepare_thread() {
  // Per-thread flag: allocation is idempotent but not free, and step() calls this every cycle.
  thread_local bool prepared = false;
  if (prepared) return;
  dAllocateODEDataForThread(dAllocateMaskAll);
  prepared = true;
}

}  // namespace gaitforge::sim
