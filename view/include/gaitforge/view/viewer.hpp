// gaitforge-view as a library: a monitor-port client of any SimSpark server (or a monitor log
// replayed) that serves a three.js page over HTTP and streams the scene to every open tab over a
// WebSocket. One io_context, one thread. The program is a thin main() around it.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::view {

struct ViewerOptions {
  std::string server_host = "127.0.0.1";  // live: the SimSpark server's monitor port
  std::uint16_t server_port = 3200;
  std::string log_path;                   // non-empty: replay this monitor log instead
  std::string trace_path;                 // non-empty: overlay this agent trace (--trace-out)
  std::string fitness_path;               // non-empty: show this fitness file's terms
  std::string run_dir;                    // non-empty: a gaitforge-evolve run; replay the best
                                          // trial of its last generation that kept one
  std::string bind_address = "127.0.0.1";
  std::uint16_t http_port = 3300;         // 0: any free port
  std::string three_dir = "/usr/share/javascript/three";  // Debian's libjs-three
  double reconnect_s = 1.0;               // live: wait between connection attempts
};

// Counters for tests and benchmarks; safe to read from any thread.
struct ViewerStats {
  std::atomic<std::int64_t> source_frames{0};     // monitor frames or log lines applied
  std::atomic<std::int64_t> published{0};         // scene messages built
  std::atomic<std::int64_t> sent_messages{0};     // messages written to sockets, all tabs
  std::atomic<std::int64_t> sent_bytes{0};
  std::atomic<std::int64_t> skipped_messages{0};  // replaced while waiting: a slow tab's frames
  std::atomic<std::int64_t> sessions_opened{0};
  std::atomic<std::int64_t> commands{0};
  std::atomic<std::int64_t> connections{0};       // live: successful connections to the server
};

class Viewer {
 public:
  // Loads the page assets (three.js from three_dir), opens the log or prepares the connection,
  // and binds the HTTP port. A failure is an error naming what and where.
  static Expected<std::unique_ptr<Viewer>> create(const ViewerOptions& options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  std::uint16_t http_port() const;
  // Serves until stop() or, with `handle_signals`, SIGINT/SIGTERM. Returns the exit code.
  int run(bool handle_signals);
  // Ends run() soon; callable from any thread.
  void stop();
  const ViewerStats& stats() const;

  struct Impl;

 private:
  explicit Viewer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitforge::view
