// One HTTP connection: GET of the page and its scripts (keep-alive), or the upgrade of /ws to a
// WebsocketSession.
#pragma once

#include <memory>
#include <optional>

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "shared_state.hpp"
#include "static_content.hpp"

namespace gaitforge::view {

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(boost::asio::ip::tcp::socket&& socket, const StaticContent& content, SharedState& state);
  void run();

 private:
  void read_request();
  void on_read(boost::beast::error_code error, std::size_t bytes);
  void on_write(bool close, boost::beast::error_code error, std::size_t bytes);

  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_;
  const StaticContent& content_;
  SharedState& state_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
  std::shared_ptr<void> response_;  // kept alive until written
};

}  // namespace gaitforge::view
