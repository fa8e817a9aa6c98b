#include "http_session.hpp"

#include <chrono>

#include <boost/beast/websocket.hpp>

#include "websocket_session.hpp"

namespace gaitforge::view {

namespace beast = boost::beast;
namespace http = beast::http;

namespace {

// Requests are GETs of a few bytes; a slow or silent client is dropped.
constexpr std::size_t kMaxRequestBodyBytes = 4 * 1024;
constexpr auto kRequestTimeout = std::chrono::seconds(30);
// Each tab costs at most one frame in flight and one waiting; the count is bounded too.
constexpr std::size_t kMaxTabs = 64;

http::response<http::string_body> text_response(const http::request<http::string_body>& request,
                                                http::status status, std::string_view text) {
  http::response<http::string_body> response{status, request.version()};
  response.set(http::field::server, "gaitforge-view");
  response.set(http::field::content_type, "text/plain; charset=utf-8");
  response.keep_alive(request.keep_alive());
  response.body() = std::string(text);
  response.prepare_payload();
  return response;
}

// A shared, immutable body: the page and three.js are never copied per request.
struct SharedBody {
  using value_type = std::shared_ptr<const std::string>;
  struct writer {
    using const_buffers_type = boost::asio::const_buffer;
    template <bool isRequest, class Fields>
    writer(const http::header<isRequest, Fields>&, const value_type& body) : body_(body) {}
    void init(beast::error_code& error) { error = {}; }
    boost::optional<std::pair<const_buffers_type, bool>> get(beast::error_code& error) {
      error = {};
      return {{boost::asio::const_buffer(body_->data(), body_->size()), false}};
    }
    const value_type& body_;
  };
  static std::uint64_t size(const value_type& body) { return body->size(); }
};

}  // namespace

HttpSession::HttpSession(boost::asio::ip::tcp::socket&& socket, const StaticContent& content, SharedState& state)
    : stream_(std::move(socket)), content_(content), state_(state) {}

void HttpSession::run() { read_request(); }

void HttpSession::read_request() {
  parser_.emplace();
  parser_->body_limit(kMaxRequestBodyBytes);
  stream_.expires_after(kRequestTimeout);
  http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
}

void HttpSession::on_read(beast::error_code error, std::size_t) {
  if (error == http::error::end_of_stream) {
    stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, error);
    return;
  }
  if (error) return;
  http::request<http::string_body> request = parser_->release();
  auto write = [this](auto&& response) {
    using Response = std::decay_t<decltype(response)>;
    auto kept = std::make_shared<Response>(std::forward<decltype(response)>(response));
    response_ = kept;
    http::async_write(stream_, *kept,
                      beast::bind_front_handler(&HttpSession::on_write, shared_from_this(), kept->need_eof()));
  };
  if (beast::websocket::is_upgrade(request) && request.target() == "/ws") {
    if (state_.sessions() >= kMaxTabs) {
      auto response = text_response(request, http::status::service_unavailable, "too many tabs open\n");
      response.keep_alive(false);
      write(std::move(response));
      return;
    }
    std::make_shared<WebsocketSession>(std::move(stream_), state_)->run(std::move(request));
    return;
  }
  if (request.method() != http::verb::get && request.method() != http::verb::head) {
    write(text_response(request, http::status::method_not_allowed, "only GET\n"));
    return;
  }
  const auto document = content_.find(std::string_view(request.target().data(), request.target().size()));
  if (!document) {
    write(text_response(request, http::status::not_found, "not found\n"));
    return;
  }
  http::response<SharedBody> response{http::status::ok, request.version()};
  response.set(http::field::server, "gaitforge-view");
  response.set(http::field::content_type, document->content_type);
  response.set(http::field::cache_control, "no-cache");
  response.keep_alive(request.keep_alive());
  response.body() = document->body;
  response.prepare_payload();
  if (request.method() == http::verb::head) {
    http::response<http::empty_body> head{response.base()};
    head.content_length(document->body->size());
    write(std::move(head));
    return;
  }
  write(std::move(response));
}

void HttpSession::on_write(bool close, beast::error_code error, std::size_t) {
  response_.reset();
  if (error) return;
  if (close) {
    stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, error);
    return;
  }
  read_request();
}

}  // namespace gaitforge::view
