// SIGINT and SIGTERM as a request to end the agent at once. From construction to destruction
// both signals are caught, whenever they come (none kills the process half way through a file);
// the link runs its waits (connect, read, write) on io(), so a signal ends any of them within
// the handler's run, and the program then exits 128 + the signal number.
#pragma once

#include <utility>  // before Asio: Boost 1.74 uses std::exchange without including it

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>

namespace gaitforge::agent {

class StopSignal {
 public:
  StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  boost::asio::io_context& io() { return io_; }

  // The signal received so far, 0 if none; as seen by the handlers io() has run.
  int received() const { return received_; }
  // Runs the handler of a signal that came while nothing ran io(), then returns received().
  int check();

 private:
  boost::asio::io_context io_;
  boost::asio::signal_set signals_;
  int received_ = 0;
};

}  // namespace gaitforge::agent
