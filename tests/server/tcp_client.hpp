// Test helpers: a blocking loopback client of either port, and a server running in-process on
// its own thread with ports picked by the system.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "gaitforge/server/server.hpp"

namespace gaitforge::server::testing {

using namespace std::chrono_literals;

class TcpClient {
 public:
  // receive_buffer_bytes > 0 sets SO_RCVBUF before connecting.
  explicit TcpClient(std::uint16_t port, int receive_buffer_bytes = 0);
  ~TcpClient();
  TcpClient(TcpClient&& other) noexcept;
  TcpClient(const TcpClient&) = delete;
  TcpClient& operator=(const TcpClient&) = delete;

  void send_frame(std::string_view payload);
  void send_raw(std::string_view bytes);
  // The next frame's payload, or nullopt on timeout or when the server closed the connection.
  std::optional<std::string> receive(std::chrono::milliseconds timeout = 5s);
  // True once the server has closed the connection (reads and discards frames until then).
  bool wait_closed(std::chrono::milliseconds timeout = 5s);
  void close();

 private:
  bool read_exact(char* out, std::size_t n, std::chrono::steady_clock::time_point deadline);
  int fd_ = -1;
  bool eof_ = false;
};

class RunningServer {
 public:
  explicit RunningServer(Settings settings);
  ~RunningServer();
  std::uint16_t agent_port() const { return agent_port_; }
  std::uint16_t monitor_port() const { return monitor_port_; }
  const ServerStats& stats() const { return server_->stats(); }
  Server& server() { return *server_; }
  // Waits until `stats().cycles` reaches `cycles` (false on timeout).
  bool wait_cycles(std::int64_t cycles, std::chrono::milliseconds timeout = 5s) const;

 private:
  std::unique_ptr<Server> server_;
  std::uint16_t agent_port_ = 0;
  std::uint16_t monitor_port_ = 0;
  std::thread thread_;
};

// Settings for tests: ports 0, quiet logs, sync mode unless told otherwise.
Settings test_settings(bool sync = true);

}  // namespace gaitforge::server::testing
