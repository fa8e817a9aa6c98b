#include "gaitforge/server/server.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include "connection.hpp"
#include "match.hpp"
#include "monitor_log_writer.hpp"

namespace gaitforge::server {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

namespace {

constexpr auto kCycle = std::chrono::milliseconds(20);
// The loop wakes at least this often to check the limits, also when nothing happens.
constexpr auto kTick = std::chrono::milliseconds(50);
constexpr std::size_t kMaxClientsPerPort = 256;
// Kernel send buffers (the kernel doubles them): many percepts (< 16 KiB each), and a few full
// monitor frames of 22 robots (about 150 KiB each).
constexpr int kAgentSendBufferBytes = 64 * 1024;
constexpr int kMonitorSendBufferBytes = 256 * 1024;

std::string peer_label(std::string_view kind, int id, const tcp::socket& socket) {
  boost::system::error_code error;
  const auto peer = socket.remote_endpoint(error);
  if (error) return fmt::format("{} {}", kind, id);
  return fmt::format("{} {} ({}:{})", kind, id, peer.address().to_string(), peer.port());
}

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

struct Server::Impl {
  struct AgentClient {
    std::shared_ptr<Connection> connection;
    AgentId id = 0;
    bool awaiting_syn = false;  // a percept went out; in sync mode the next cycle waits for (syn)
    bool synced = false;
    Clock::time_point awaiting_since{};
  };
  struct MonitorClient {
    std::shared_ptr<Connection> connection;
    // It missed a frame: no delta fits its tree any more; a full frame once its queue is empty.
    bool needs_full = false;
    WarnedKinds warned{};  // ignored trainer commands already logged for it
  };

  explicit Impl(const Settings& s) : settings(s), match(std::make_unique<Match>(s)) {}

  void accept_agents();
  void accept_monitors();
  void service();
  void drain_agent(AgentClient& client);
  void drain_monitors(bool read_now);
  void remove_closed();
  bool awaited(const AgentClient& client) const;
  bool barrier_reached() const;
  void wait_for_barrier();
  void wait_until(Clock::time_point deadline);
  void run_one_until(Clock::time_point deadline);
  void send_percepts();
  void send_monitor_frames();
  void broadcast_full_frame();
  void send_monitor_frame(MonitorClient& monitor, const std::string& frame);
  void write_monitor_log();
  void cycle();
  void start_pending_trial();
  int run(bool handle_signals);

  Settings settings;
  asio::io_context io{1};
  tcp::acceptor agent_acceptor{io};
  tcp::acceptor monitor_acceptor{io};
  std::unique_ptr<Match> match;
  // Asked for by new_trial(): the seed and what to call once the fresh match is in place.
  std::optional<std::pair<std::uint64_t, std::function<void()>>> pending_trial;
  std::unique_ptr<MonitorLogWriter> monitor_log;  // null: no --monitor-log
  bool monitor_log_failed = false;
  std::map<AgentId, AgentClient> agents;
  std::vector<MonitorClient> monitors;
  std::vector<std::shared_ptr<Connection>> new_monitors;
  int monitor_count = 0;
  bool stopping = false;
  Clock::time_point last_timeout_check{};
  ServerStats stats;
};

void Server::Impl::accept_agents() {
  // Closed at shutdown: an accept completed before the close would otherwise re-arm forever.
  if (!agent_acceptor.is_open()) return;
  agent_acceptor.async_accept([this](const boost::system::error_code& error, tcp::socket socket) {
    if (error) {
      if (error != asio::error::operation_aborted) accept_agents();
      return;
    }
    if (agents.size() >= kMaxClientsPerPort) {
      spdlog::warn("agent port: connection refused, {} clients already", agents.size());
    } else {
      const AgentId id = match->connect_agent();
      std::string label = peer_label("agent", id, socket);
      auto connection =
          std::make_shared<Connection>(std::move(socket), std::move(label), settings.network,
                                       SlowReader::newest_wins, kAgentSendBufferBytes);
      spdlog::info("{}: connected", connection->label());
      connection->start();
      agents.emplace(id, AgentClient{connection, id});
      ++stats.agent_connections;
    }
    accept_agents();
  });
}

void Server::Impl::accept_monitors() {
  // Closed at shutdown: an accept completed before the close would otherwise re-arm forever.
  if (!monitor_acceptor.is_open()) return;
  monitor_acceptor.async_accept([this](const boost::system::error_code& error, tcp::socket socket) {
    if (error) {
      if (error != asio::error::operation_aborted) accept_monitors();
      return;
    }
    if (monitors.size() + new_monitors.size() >= kMaxClientsPerPort) {
      spdlog::warn("monitor port: connection refused, {} clients already", monitors.size());
    } else {
      std::string label = peer_label("monitor", ++monitor_count, socket);
      auto connection =
          std::make_shared<Connection>(std::move(socket), std::move(label), settings.network,
                                       SlowReader::skip_when_full, kMonitorSendBufferBytes,
                                       kMonitorSendQueueCapBytes);
      spdlog::info("{}: connected", connection->label());
      connection->start();
      new_monitors.push_back(connection);
      ++stats.monitor_connections;
    }
    accept_monitors();
  });
}

void Server::Impl::drain_agent(AgentClient& client) {
  while (client.connection->has_frame()) {
    // In sync mode the frames after the one carrying (syn) belong to the next cycle.
    if (settings.timing.sync && client.awaiting_syn && client.synced) return;
    const std::string frame = client.connection->take_frame();
    if (match->agent_frame(client.id, frame).syn) client.synced = true;
  }
}

void Server::Impl::drain_monitors(bool read_now) {
  for (auto& monitor : monitors) {
    if (read_now) monitor.connection->read_available();
    while (monitor.connection->has_frame()) match->trainer_frame(monitor.connection->take_frame(), &monitor.warned);
  }
}

void Server::Impl::send_monitor_frame(MonitorClient& monitor, const std::string& frame) {
  monitor.needs_full = !monitor.connection->send(frame);
  if (monitor.needs_full) ++stats.monitor_frames_skipped;
  const auto queued = static_cast<std::int64_t>(monitor.connection->queued_send_bytes());
  if (queued > stats.peak_monitor_queue_bytes.load()) stats.peak_monitor_queue_bytes = queued;
}

void Server::Impl::broadcast_full_frame() {
  const std::string frame = match->full_monitor_frame();
  for (auto& monitor : monitors) send_monitor_frame(monitor, frame);
}

void Server::Impl::remove_closed() {
  for (auto it = agents.begin(); it != agents.end();) {
    if (!it->second.connection->open()) {
      match->disconnect_agent(it->first);
      it = agents.erase(it);
      --stats.agent_connections;
    } else {
      ++it;
    }
  }
  const auto closed = std::remove_if(monitors.begin(), monitors.end(),
                                     [](const MonitorClient& m) { return !m.connection->open(); });
  stats.monitor_connections -= static_cast<int>(monitors.end() - closed);
  monitors.erase(closed, monitors.end());
}

void Server::Impl::service() {
  if (!new_monitors.empty()) {
    for (auto& connection : new_monitors) monitors.push_back({connection});
    new_monitors.clear();
    broadcast_full_frame();  // the newcomer's first frame; a full state goes to every monitor
  }
  for (auto& [id, client] : agents) drain_agent(client);
  drain_monitors(false);
  const Clock::time_point now = Clock::now();
  if (now - last_timeout_check >= kTick) {
    last_timeout_check = now;
    for (auto& [id, client] : agents) client.connection->check_timeouts(now);
    for (auto& monitor : monitors) monitor.connection->check_timeouts(now);
  }
  if (match->kill_requested()) stopping = true;
  const auto before = agents.size() + monitors.size();
  remove_closed();
  stats.dropped_clients += static_cast<std::int64_t>(before - agents.size() - monitors.size());
  if (pending_trial) start_pending_trial();
}

void Server::Impl::start_pending_trial() {
  // Every client of the last trial goes, and everything a trial can change lives in the match
  // (world, game, roster, counters, random draws), so a new one is the state of a fresh server.
  for (auto& [id, client] : agents) client.connection->close("a new trial starts", true);
  for (auto& monitor : monitors) monitor.connection->close("a new trial starts", true);
  for (auto& connection : new_monitors) connection->close("a new trial starts", true);
  stats.agent_connections -= static_cast<int>(agents.size());
  stats.monitor_connections -= static_cast<int>(monitors.size() + new_monitors.size());
  agents.clear();
  monitors.clear();
  new_monitors.clear();
  auto [seed, ready] = std::move(*pending_trial);
  pending_trial.reset();
  settings.seed = seed;
  match = std::make_unique<Match>(settings);
  ready();
}

void Server::Impl::run_one_until(Clock::time_point deadline) {
  const Clock::time_point limit = std::min(deadline, Clock::now() + kTick);
  // Wait for one event, then take every other one that is ready: a flood on one socket never
  // starves the others.
  if (io.run_one_until(limit) > 0) io.poll();
}

void Server::Impl::wait_until(Clock::time_point deadline) {
  while (!stopping && Clock::now() < deadline) {
    run_one_until(deadline);
    service();
  }
}

bool Server::Impl::awaited(const AgentClient& client) const {
  return client.awaiting_syn && !client.synced && client.connection->open() && match->has_body(client.id);
}

bool Server::Impl::barrier_reached() const {
  return std::none_of(agents.begin(), agents.end(), [this](const auto& entry) { return awaited(entry.second); });
}

void Server::Impl::wait_for_barrier() {
  for (;;) {
    service();
    if (stopping) return;
    if (barrier_reached()) break;
    const Clock::time_point now = Clock::now();
    bool dropped = false;
    for (auto& [id, client] : agents) {
      if (awaited(client) && now - client.awaiting_since > seconds(settings.timing.sync_timeout_s)) {
        client.connection->close(
            fmt::format("no (syn) for {} s in sync mode", settings.timing.sync_timeout_s));
        dropped = true;
      }
    }
    if (dropped) continue;
    run_one_until(Clock::now() + kTick);
  }
  // Trainer commands written before the last (syn) are already in the monitor sockets on
  // loopback: take them now, so that they act in this cycle whatever the timing.
  drain_monitors(true);
}

void Server::Impl::send_percepts() {
  for (auto& [id, client] : agents) {
    const std::string* percept = match->percept(id);
    if (percept == nullptr || !client.connection->open()) continue;
    client.connection->send(*percept);
    client.awaiting_syn = true;
    client.synced = false;
    client.awaiting_since = Clock::now();
  }
}

void Server::Impl::send_monitor_frames() {
  if (monitors.empty()) return;
  // A monitor that skipped frames asks for a full one once it has taken all it was sent: one
  // that never reads costs the others nothing.
  const bool full = match->needs_full_frame() || std::any_of(monitors.begin(), monitors.end(), [](const MonitorClient& m) {
                      return m.needs_full && m.connection->queued_send_bytes() == 0;
                    });
  if (full) {
    broadcast_full_frame();
    return;
  }
  const std::string frame = match->delta_monitor_frame();
  for (auto& monitor : monitors) {
    if (monitor.needs_full) {
      ++stats.monitor_frames_skipped;  // a delta would not fit its tree
      continue;
    }
    send_monitor_frame(monitor, frame);
  }
}

void Server::Impl::write_monitor_log() {
  if (!monitor_log || monitor_log_failed || !monitor_log->due(match->cycle())) return;
  const bool full = match->needs_full_frame(MonitorChannel::log) || monitor_log->full_due(match->time_s());
  const std::string frame =
      full ? match->full_monitor_frame(MonitorChannel::log) : match->delta_monitor_frame(MonitorChannel::log);
  if (!monitor_log->write(frame, full, match->time_s())) {
    spdlog::error("--monitor-log {}: write failed, no more lines are logged", settings.monitor_log.path);
    monitor_log_failed = true;
  }
}

void Server::Impl::cycle() {
  send_percepts();
  match->step();
  ++stats.cycles;
  write_monitor_log();
  if (match->cycle() % std::max(1, settings.timing.monitor_interval_cycles) == 0) send_monitor_frames();
  if (match->kill_requested()) stopping = true;
  if (settings.timing.max_time_s > 0 && match->time_s() >= settings.timing.max_time_s - 1e-9) {
    spdlog::info("simulated time {:.2f} s reached --max-time", match->time_s());
    stopping = true;
  }
}

int Server::Impl::run(bool handle_signals) {
  std::optional<asio::signal_set> signals;
  if (handle_signals) {
    signals.emplace(io, SIGINT, SIGTERM);
    signals->async_wait([this](const boost::system::error_code& error, int signal) {
      if (!error) {
        spdlog::info("signal {}: shutting down", signal);
        stopping = true;
      }
    });
  }
  accept_agents();
  accept_monitors();
  Clock::time_point next_cycle = Clock::now();
  while (!stopping) {
    if (settings.timing.sync) {
      wait_for_barrier();
      if (stopping) break;
      if (!match->has_work()) {
        // No cycle before the first scene, and none while no agent has a body.
        run_one_until(Clock::now() + kTick);
        continue;
      }
    } else if (settings.timing.realtime) {
      wait_until(next_cycle);
      if (stopping) break;
      // Lag is dropped: never two cycles to catch up.
      next_cycle = std::max(next_cycle + kCycle, Clock::now());
    } else {
      io.poll();
      service();
    }
    cycle();
  }
  for (auto& [id, client] : agents) client.connection->close("server shutting down", true);
  for (auto& monitor : monitors) monitor.connection->close("server shutting down", true);
  boost::system::error_code ignored;
  agent_acceptor.close(ignored);
  monitor_acceptor.close(ignored);
  io.poll();
  return 0;
}

Expected<std::unique_ptr<Server>> Server::create(const Settings& settings) {
  boost::system::error_code error;
  const auto address = asio::ip::make_address(settings.network.bind_address, error);
  if (error) return Error{fmt::format("--bind {}: not an IP address", settings.network.bind_address)};
  auto impl = std::make_unique<Impl>(settings);
  auto open = [&](tcp::acceptor& acceptor, std::uint16_t port, std::string_view what) -> Status {
    const tcp::endpoint endpoint(address, port);
    acceptor.open(endpoint.protocol(), error);
    if (!error) acceptor.set_option(tcp::acceptor::reuse_address(true), error);
    if (!error) acceptor.bind(endpoint, error);
    if (!error) acceptor.listen(asio::socket_base::max_listen_connections, error);
    if (error) return Error{fmt::format("{} port {} on {}: {}", what, port, settings.network.bind_address, error.message())};
    return success();
  };
  if (Status opened = open(impl->agent_acceptor, settings.network.agent_port, "agent"); !opened) return opened.error();
  if (Status opened = open(impl->monitor_acceptor, settings.network.monitor_port, "monitor"); !opened) return opened.error();
  if (!settings.monitor_log.path.empty()) {
    auto writer = MonitorLogWriter::open(settings.monitor_log, settings.timing.monitor_interval_cycles);
    if (!writer.ok()) return writer.error();
    impl->monitor_log = std::move(writer).value();
  }
  return std::unique_ptr<Server>(new Server(std::move(impl)));
}

Server::Server(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Server::~Server() = default;

std::uint16_t Server::agent_port() const { return impl_->agent_acceptor.local_endpoint().port(); }
std::uint16_t Server::monitor_port() const { return impl_->monitor_acceptor.local_endpoint().port(); }
int Server::run(bool handle_signals) { return impl_->run(handle_signals); }
void Server::stop() {
  asio::post(impl_->io, [impl = impl_.get()] { impl->stopping = true; });
}
void Server::new_trial(std::uint64_t seed, std::function<void()> ready) {
  asio::post(impl_->io, [impl = impl_.get(), seed, ready = std::move(ready)]() mutable {
    impl->pending_trial.emplace(seed, std::move(ready));
  });
}
const ServerStats& Server::stats() const { return impl_->stats; }

void configure_logging(const LogSettings& log) {
  auto logger = spdlog::stderr_logger_st("gaitforge-server");
  logger->set_pattern("%Y-%m-%d %H:%M:%S.%e %l %v");
  logger->set_level(log.quiet ? spdlog::level::warn : spdlog::level::info);
  spdlog::set_default_logger(logger);
}

}  // namespace gaitforge::server
