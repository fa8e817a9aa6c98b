#include "gaitforge/agent/stop_signal.hpp"

#include <csignal>

namespace gaitforge::agent {

StopSignal::StopSignal() : signals_(io_, SIGINT, SIGTERM) {
  // One wait is enough: the first signal decides; later ones stay queued and harmless.
  signals_.async_wait([this](const boost::system::error_code& error, int signal) {
    if (!error) received_ = signal;
  });
}

int StopSignal::check() {
  if (received_ == 0) {
    if (io_.stopped()) io_.restart();
    io_.poll();
  }
  return received_;
}

}  // namespace gaitforge::agent
