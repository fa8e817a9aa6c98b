// gaitforge-server as a library: both ports on one io_context and the cycle loop of
// PROTOCOL.md §4 in real-time, fast or agent-sync mode. The program is a thin main() around it;
// tests and benchmarks run it in-process.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

// The most a monitor-port client's send queue holds beyond the kernel's buffer: frames that do
// not fit are skipped (a full frame follows once it has read the rest); an empty queue takes any
// frame. So a trainer client that never reads costs at most this plus its kernel buffer.
inline constexpr std::size_t kMonitorSendQueueCapBytes = 512 * 1024;

// Counters for tests and benchmarks; safe to read from any thread.
struct ServerStats {
  std::atomic<std::int64_t> cycles{0};
  std::atomic<int> agent_connections{0};
  std::atomic<int> monitor_connections{0};
  std::atomic<std::int64_t> dropped_clients{0};
  // Monitor frames not sent to some monitor because its queue was full or it awaits a full one.
  std::atomic<std::int64_t> monitor_frames_skipped{0};
  // The most bytes any monitor's send queue has held (see kMonitorSendQueueCapBytes).
  std::atomic<std::int64_t> peak_monitor_queue_bytes{0};
};

class Server {
 public:
  // Binds and listens on both ports. A failure (port taken, bad address) is a message.
  static Expected<std::unique_ptr<Server>> create(const Settings& settings);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::uint16_t agent_port() const;
  std::uint16_t monitor_port() const;

  // Accepts clients and runs cycles until stop(), (killsim), --max-time, or, with
  // `handle_signals`, SIGINT/SIGTERM. Returns the exit code.
  int run(bool handle_signals);

  // Drops every client and replaces the match by a fresh one with `seed` (world, game, roster,
  // counters and random draws as a server just started; the ports stay), then calls `ready` on
  // the server's thread. The next trial's bytes are those of a fresh server. Any thread.
  void new_trial(std::uint64_t seed, std::function<void()> ready);

  // Ends run() soon; callable from any thread.
  void stop();

  const ServerStats& stats() const;

  struct Impl;

 private:
  explicit Server(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Sets up spdlog's default logger on stderr: info, or warnings and errors only when quiet.
void configure_logging(const LogSettings& log);

}  // namespace gaitforge::server
