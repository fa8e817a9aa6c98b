#include "replay_server.hpp"

#include <fstream>

#include "gaitforge/protocol/framing.hpp"

namespace gaitforge::agent::testing {

namespace asio = boost::asio;
using asio::ip::tcp;

std::vector<std::string> read_fixture_lines(const std::string& name) {
  std::ifstream in(std::string(GAITFORGE_FIXTURES_DIR) + "/" + name);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

ReplayServer::ReplayServer(std::vector<std::string> percepts)
    : percepts_(std::move(percepts)), acceptor_(io_, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0)) {
  port_ = acceptor_.local_endpoint().port();
  thread_ = std::thread([this] { serve(); });
}

ReplayServer::~ReplayServer() {
  boost::system::error_code ignored;
  acceptor_.close(ignored);
  if (thread_.joinable()) thread_.join();
}

std::vector<std::string> ReplayServer::received() {
  if (thread_.joinable()) thread_.join();
  return received_;
}

void ReplayServer::serve() {
  boost::system::error_code error;
  tcp::socket socket(io_);
  acceptor_.accept(socket, error);
  if (error) return;
  protocol::FrameDecoder decoder;
  std::array<char, 65536> buffer{};
  auto read_frame = [&]() -> bool {
    for (;;) {
      if (std::optional<std::string_view> frame = decoder.next()) {
        received_.emplace_back(*frame);
        return true;
      }
      const std::size_t n = socket.read_some(asio::buffer(buffer), error);
      if (error) return false;
      decoder.feed(std::string_view(buffer.data(), n));
    }
  };
  if (!read_frame()) return;  // the scene command
  std::string out;
  for (const std::string& percept : percepts_) {
    out.clear();
    protocol::append_frame(percept, out);
    asio::write(socket, asio::buffer(out), error);
    if (error || !read_frame()) return;
  }
  socket.shutdown(tcp::socket::shutdown_both, error);
  socket.close(error);
}

}  // namespace gaitforge::agent::testing
