#include "listener.hpp"

#include "http_session.hpp"

namespace gaitforge::view {

namespace asio = boost::asio;

Listener::Listener(asio::io_context& io, const asio::ip::tcp::endpoint& endpoint, const StaticContent& content,
                   SharedState& state)
    : acceptor_(io), content_(content), state_(state) {
  boost::system::error_code error;
  acceptor_.open(endpoint.protocol(), error);
  if (!error) acceptor_.set_option(asio::socket_base::reuse_address(true), error);
  if (!error) acceptor_.bind(endpoint, error);
  if (!error) acceptor_.listen(asio::socket_base::max_listen_connections, error);
  if (error) {
    status_ = Error{"http port " + std::to_string(endpoint.port()) + " on " + endpoint.address().to_string() + ": " +
                    error.message()};
  }
}

std::uint16_t Listener::port() const {
  boost::system::error_code error;
  return acceptor_.local_endpoint(error).port();
}

void Listener::run() { accept_next(); }

void Listener::close() {
  boost::system::error_code ignored;
  acceptor_.close(ignored);
}

void Listener::accept_next() {
  acceptor_.async_accept([self = shared_from_this()](boost::system::error_code error, asio::ip::tcp::socket socket) {
    if (error == asio::error::operation_aborted) return;
    if (!error) std::make_shared<HttpSession>(std::move(socket), self->content_, self->state_)->run();
    self->accept_next();
  });
}

}  // namespace gaitforge::view
