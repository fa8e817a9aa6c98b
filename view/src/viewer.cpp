#include "gaitforge/view/viewer.hpp"

#include <optional>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <spdlog/spdlog.h>

#include "gaitforge/view/page_messages.hpp"
#include "listener.hpp"
#include "live_source.hpp"
#include "log_player.hpp"
#include "shared_state.hpp"
#include "static_content.hpp"

namespace gaitforge::view {

namespace asio = boost::asio;

struct Viewer::Impl {
  explicit Impl(StaticContent c) : content(std::move(c)) {}

  asio::io_context io{1};
  StaticContent content;
  SharedState state;
  std::shared_ptr<Listener> listener;
  std::optional<LiveSource> live;
  std::optional<LogPlayer> player;
  std::string hello;
};

Expected<std::unique_ptr<Viewer>> Viewer::create(const ViewerOptions& options) {
  auto content = StaticContent::load(options.three_dir);
  if (!content.ok()) return content.error();
  auto impl = std::make_unique<Impl>(std::move(content).value());

  boost::system::error_code error;
  const auto address = asio::ip::make_address(options.bind_address, error);
  if (error) return Error{"--bind " + options.bind_address + ": not an IP address"};

  const bool live = options.log_path.empty();
  if (live) {
    impl->live.emplace(impl->io, impl->state, options.server_host, options.server_port, options.reconnect_s);
  } else {
    auto log = protocol::MonitorLogReader::open(options.log_path);
    if (!log.ok()) return log.error();
    impl->player.emplace(impl->io, impl->state, std::move(log).value());
    impl->state.set_command_handler([player = &*impl->player](std::string_view text) { player->command(text); });
  }
  impl->state.publish(MessageKind::hello, std::make_shared<const std::string>(hello_message(live)));

  impl->listener = std::make_shared<Listener>(impl->io, asio::ip::tcp::endpoint(address, options.http_port),
                                              impl->content, impl->state);
  if (!impl->listener->status().ok()) return impl->listener->status().error();
  return std::unique_ptr<Viewer>(new Viewer(std::move(impl)));
}

Viewer::Viewer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Viewer::~Viewer() = default;

std::uint16_t Viewer::http_port() const { return impl_->listener->port(); }

int Viewer::run(bool handle_signals) {
  Impl& impl = *impl_;
  std::optional<asio::signal_set> signals;
  if (handle_signals) {
    signals.emplace(impl.io, SIGINT, SIGTERM);
    signals->async_wait([this](const boost::system::error_code& error, int signal) {
      if (error) return;
      spdlog::info("signal {}: shutting down", signal);
      stop();
    });
  }
  impl.listener->run();
  if (impl.live) impl.live->start();
  if (impl.player) impl.player->start();
  impl.io.run();
  return 0;
}

void Viewer::stop() {
  asio::post(impl_->io, [impl = impl_.get()] {
    impl->listener->close();
    if (impl->live) impl->live->stop();
    if (impl->player) impl->player->stop();
    impl->io.stop();  // open tabs are simply dropped
  });
}

const ViewerStats& Viewer::stats() const { return impl_->state.stats(); }

}  // namespace gaitforge::view
