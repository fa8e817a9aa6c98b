#include "gaitforge/ga/stop_signal.hpp"

#include <csignal>

namespace gaitforge::ga {
namespace {

// A signal handler can only reach process-wide state.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void remember_stop(int signal) { g_stop_signal = signal; }

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = remember_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
}

bool stop_requested() { return g_stop_signal != 0; }
int stop_signal_number() { return g_stop_signal; }

}  // namespace gaitforge::ga
