#include "gaitforge/agent/agent_link.hpp"

#include <array>
#include <chrono>
#include <memory>

#include <utility>  // before Asio: Boost 1.74 uses std::exchange without including it

#include <boost/asio.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "gaitforge/protocol/framing.hpp"
#include "gaitforge/protocol/trainer.hpp"

namespace gaitforge::agent {
namespace {

namespace asio = boost::asio;
using asio::ip::tcp;
using Clock = std::chrono::steady_clock;

std::chrono::milliseconds to_ms(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
}

// One framed connection, always reading.
class FramedSocket {
 public:
  FramedSocket(asio::io_context& io, std::string name) : socket_(io), name_(std::move(name)) {}

  Result<bool> connect(asio::io_context& io, const std::string& host, int port, double timeout_s) {
    boost::system::error_code error;
    tcp::resolver resolver(io);
    const auto endpoints = resolver.resolve(host, std::to_string(port), error);
    if (error) return Error{fmt::format("cannot resolve {} for the {}: {}", host, name_, error.message())};
    bool finished = false;
    asio::async_connect(socket_, endpoints, [&](const boost::system::error_code& e, const tcp::endpoint&) {
      error = e;
      finished = true;
    });
    const Clock::time_point deadline = Clock::now() + to_ms(timeout_s);
    while (!finished && Clock::now() < deadline) {
      if (io.stopped()) io.restart();
      io.run_one_for(deadline - Clock::now());
    }
    if (!finished) {
      socket_.close();
      io.restart();
      io.run_for(std::chrono::milliseconds(100));  // let the cancelled handler run
      return Error{fmt::format("cannot connect to the {} at {}:{}: no answer in {} s", name_, host, port, timeout_s)};
    }
    if (error) return Error{fmt::format("cannot connect to the {} at {}:{}: {}", name_, host, port, error.message())};
    socket_.set_option(tcp::no_delay(true), error);
    start_reading();
    return true;
  }

  Result<bool> send(std::string_view payload) {
    if (payload.empty()) return true;
    out_.clear();
    protocol::append_frame(payload, out_);
    boost::system::error_code error;
    asio::write(socket_, asio::buffer(out_), error);
    if (error) return Error{fmt::format("sending to the {} failed: {}", name_, error.message())};
    return true;
  }

  protocol::FrameDecoder& decoder() { return decoder_; }
  bool closed() const { return closed_; }
  const std::string& close_reason() const { return close_reason_; }
  const std::string& name() const { return name_; }
  void close() {
    boost::system::error_code ignored;
    socket_.shutdown(tcp::socket::shutdown_both, ignored);
    socket_.close(ignored);
  }

 private:
  void start_reading() {
    socket_.async_read_some(asio::buffer(buffer_), [this](const boost::system::error_code& error, std::size_t n) {
      if (n > 0) decoder_.feed(std::string_view(buffer_.data(), n));
      if (error) {
        closed_ = true;
        close_reason_ = error == asio::error::eof ? "closed by the server" : error.message();
        return;
      }
      start_reading();
    });
  }

  tcp::socket socket_;
  std::string name_;
  protocol::FrameDecoder decoder_;
  std::array<char, 1 << 16> buffer_{};
  std::string out_;
  bool closed_ = false;
  std::string close_reason_;
};

Result<bool> frame_error(FramedSocket& socket) {
  return Error{fmt::format("bad frame from the {}: {} at stream byte {}", socket.name(),
                           socket.decoder().error().reason, socket.decoder().error().offset)};
}

class Session {
 public:
  Session(Trial& trial, const ServerAddress& address, const LinkTimeouts& timeouts)
      : trial_(trial), address_(address), timeouts_(timeouts), agent_(io_, "agent port"), monitor_(io_, "monitor port") {}

  Result<bool> run() {
    Result<bool> connected = agent_.connect(io_, address_.host, address_.agent_port, timeouts_.connect_s);
    if (!connected.ok()) return connected;
    if (address_.monitor_port) {
      connected = monitor_.connect(io_, address_.host, *address_.monitor_port, timeouts_.connect_s);
      if (!connected.ok()) return connected;
      has_monitor_ = true;
    }
    Result<bool> sent = agent_.send(trial_.opening_frame());
    if (!sent.ok()) return sent;
    Result<bool> result = loop();
    agent_.close();
    if (has_monitor_) monitor_.close();
    return result;
  }

 private:
  Result<bool> loop() {
    Clock::time_point deadline = Clock::now() + to_ms(timeouts_.percept_s);
    while (!trial_.done()) {
      Result<bool> monitored = drain_monitor();
      if (!monitored.ok()) return monitored;
      if (std::optional<std::string_view> frame = agent_.decoder().next()) {
        Result<CycleOutput> output = trial_.on_percept(*frame);
        if (!output.ok()) return output.error();
        if (trial_.phase() != logged_phase_) {
          logged_phase_ = trial_.phase();
          spdlog::debug("percept {}: phase {}", trial_.percepts(), to_string(logged_phase_));
        }
        for (const std::string& trainer : output->trainer_frames) {
          Result<bool> sent = monitor_.send(trainer);
          if (!sent.ok()) return sent;
        }
        Result<bool> sent = agent_.send(output->agent_frame);
        if (!sent.ok()) return sent;
        deadline = Clock::now() + to_ms(timeouts_.percept_s);
        continue;
      }
      if (agent_.decoder().failed()) return frame_error(agent_);
      if (agent_.closed()) {
        return Error{fmt::format("the server closed the agent connection after {} percepts ({}), in phase {}",
                                 trial_.percepts(), agent_.close_reason(), to_string(trial_.phase()))};
      }
      if (has_monitor_ && monitor_.closed()) {
        return Error{fmt::format("the server closed the monitor connection ({}), in phase {}", monitor_.close_reason(),
                                 to_string(trial_.phase()))};
      }
      const Clock::time_point now = Clock::now();
      if (now >= deadline) {
        return Error{fmt::format("no percept from the server for {} s (after {} percepts, in phase {})", timeouts_.percept_s,
                                 trial_.percepts(), to_string(trial_.phase()))};
      }
      if (io_.stopped()) io_.restart();
      io_.run_one_for(deadline - now);
    }
    return true;
  }

  Result<bool> drain_monitor() {
    if (!has_monitor_) return true;
    bool ask_for_full_state = false;
    while (std::optional<std::string_view> frame = monitor_.decoder().next()) {
      Result<bool> applied = trial_.on_monitor_frame(*frame);
      if (!applied.ok()) {
        if (++bad_monitor_frames_ <= 3) spdlog::warn("{}", applied.error().message);
        ask_for_full_state = true;
      }
    }
    if (ask_for_full_state) {
      // A delta that does not fit the scene copy: a full state puts it right again.
      std::string request;
      protocol::write_trainer_command(protocol::RequestFullState{}, request);
      Result<bool> sent = monitor_.send(request);
      if (!sent.ok()) return sent;
    }
    if (monitor_.decoder().failed()) return frame_error(monitor_);
    return true;
  }

  Trial& trial_;
  const ServerAddress& address_;
  const LinkTimeouts& timeouts_;
  asio::io_context io_;
  FramedSocket agent_;
  FramedSocket monitor_;
  bool has_monitor_ = false;
  int bad_monitor_frames_ = 0;
  Phase logged_phase_ = Phase::awaiting_first_percept;
};

}  // namespace

Result<bool> run_trial(Trial& trial, const ServerAddress& address, const LinkTimeouts& timeouts) {
  Session session(trial, address, timeouts);
  return session.run();
}

}  // namespace gaitforge::agent
