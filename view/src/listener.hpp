// Accepts browser connections on the HTTP port and gives each an HttpSession.
#pragma once

#include <memory>
#include <string>

#include <boost/asio/ip/tcp.hpp>

#include "shared_state.hpp"
#include "static_content.hpp"

namespace gaitforge::view {

class Listener : public std::enable_shared_from_this<Listener> {
 public:
  // Binds and listens; a failure is left in status().
  Listener(boost::asio::io_context& io, const boost::asio::ip::tcp::endpoint& endpoint, const StaticContent& content,
           SharedState& state);
  const Status& status() const { return status_; }
  std::uint16_t port() const;
  void run();
  void close();

 private:
  void accept_next();

  boost::asio::ip::tcp::acceptor acceptor_;
  const StaticContent& content_;
  SharedState& state_;
  Status status_;
};

}  // namespace gaitforge::view
