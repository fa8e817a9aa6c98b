// A stand-in for rcssserver3d in tests: listens on 127.0.0.1 port 0 and answers an agent with
// recorded percept frames, one per frame the agent sends, then closes the connection.
#pragma once

#include <string>
#include <thread>
#include <utility>  // before Asio: Boost 1.74 uses std::exchange without including it
#include <vector>

#include <boost/asio.hpp>

namespace gaitforge::agent::testing {

std::vector<std::string> read_fixture_lines(const std::string& name);

class ReplayServer {
 public:
  explicit ReplayServer(std::vector<std::string> percepts);
  ~ReplayServer();

  int port() const { return port_; }
  // What the agent sent, frame by frame (valid after the agent finished).
  std::vector<std::string> received();

 private:
  void serve();

  std::vector<std::string> percepts_;
  boost::asio::io_context io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  int port_ = 0;
  std::vector<std::string> received_;
  std::thread thread_;
};

}  // namespace gaitforge::agent::testing
