#include "tcp_client.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>
#include <variant>

#include "gaitforge/protocol/framing.hpp"

namespace gaitforge::server::testing {

TcpClient::TcpClient(std::uint16_t port, int receive_buffer_bytes) {
  fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (receive_buffer_bytes > 0) {
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof receive_buffer_bytes);
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    throw std::runtime_error("connect failed");
  }
  int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

TcpClient::~TcpClient() { close(); }

TcpClient::TcpClient(TcpClient&& other) noexcept : fd_(other.fd_), eof_(other.eof_) { other.fd_ = -1; }

void TcpClient::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void TcpClient::send_raw(std::string_view bytes) {
  std::size_t sent = 0;
  while (fd_ >= 0 && sent < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;
    sent += static_cast<std::size_t>(n);
  }
}

void TcpClient::send_frame(std::string_view payload) {
  std::string framed;
  protocol::append_frame(payload, framed);
  send_raw(framed);
}

bool TcpClient::read_exact(char* out, std::size_t n, std::chrono::steady_clock::time_point deadline) {
  std::size_t got = 0;
  while (got < n) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    const ssize_t r = ::recv(fd_, out + got, n - got, 0);
    if (r <= 0) {
      eof_ = true;
      return false;
    }
    got += static_cast<std::size_t>(r);
  }
  return true;
}

std::optional<std::string> TcpClient::receive(std::chrono::milliseconds timeout) {
  if (fd_ < 0 || eof_) return std::nullopt;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  unsigned char prefix[4];
  if (!read_exact(reinterpret_cast<char*>(prefix), 4, deadline)) return std::nullopt;
  const std::uint32_t length = (std::uint32_t{prefix[0]} << 24) | (std::uint32_t{prefix[1]} << 16) |
                               (std::uint32_t{prefix[2]} << 8) | prefix[3];
  std::string payload(length, '\0');
  // The rest of a frame follows at once; a generous deadline keeps a slow machine from splitting it.
  if (!read_exact(payload.data(), length, std::chrono::steady_clock::now() + 10s)) return std::nullopt;
  return payload;
}

bool TcpClient::wait_closed(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!eof_ && std::chrono::steady_clock::now() < deadline) {
    char sink[4096];
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    if (::recv(fd_, sink, sizeof sink, 0) <= 0) eof_ = true;
  }
  return eof_;
}

RunningServer::RunningServer(Settings settings) {
  auto created = Server::create(settings);
  if (!created) throw std::runtime_error(std::string(created.error().message()));
  server_ = std::move(created).value();
  agent_port_ = server_->agent_port();
  monitor_port_ = server_->monitor_port();
  thread_ = std::thread([this] { server_->run(false); });
}

RunningServer::~RunningServer() {
  server_->stop();
  thread_.join();
}

bool RunningServer::wait_cycles(std::int64_t cycles, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (stats().cycles.load() < cycles) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

Settings test_settings(bool sync) {
  Settings settings;
  settings.network.agent_port = 0;
  settings.network.monitor_port = 0;
  settings.timing.sync = sync;
  settings.timing.realtime = false;
  settings.log.quiet = true;
  return settings;
}

}  // namespace gaitforge::server::testing
