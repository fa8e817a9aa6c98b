#include "gaitforge/agent/agent_link.hpp"

#include <array>
#include <chrono>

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

Error stopped_by(int signal, std::string_view while_doing) {
  return Error{fmt::format("stopped by signal {} while {}", signal, while_doing)};
}

// One framed connection. Every wait ends early when `stop` has a signal.
class FramedSocket {
 public:
  FramedSocket(asio::io_context& io, std::string name, const StopSignal* stop)
      : io_(io), socket_(io), name_(std::move(name)), stop_(stop) {}

  Status connect(const std::string& host, int port, double timeout_s) {
    boost::system::error_code error;
    tcp::resolver resolver(io_);
    const auto endpoints = resolver.resolve(host, std::to_string(port), error);
    if (error) return Error{fmt::format("cannot resolve {} for the {}: {}", host, name_, error.message())};
    bool finished = false;
    asio::async_connect(socket_, endpoints, [&](const boost::system::error_code& e, const tcp::endpoint&) {
      error = e;
      finished = true;
    });
    if (!await(finished, timeout_s)) {
      if (stop_signal() != 0) return stopped_by(stop_signal(), "connecting to the " + name_);
      return Error{fmt::format("cannot connect to the {} at {}:{}: no answer in {} s", name_, host, port, timeout_s)};
    }
    if (error) return Error{fmt::format("cannot connect to the {} at {}:{}: {}", name_, host, port, error.message())};
    socket_.set_option(tcp::no_delay(true), error);
    // A fresh registration: the connect left "writable" in Asio's edge-triggered one, so that
    // every later wait for input would also wake once for writability.
    const auto protocol = socket_.local_endpoint(error).protocol();
    const tcp::socket::native_handle_type fd = socket_.release(error);
    socket_.assign(protocol, fd, error);
    socket_.non_blocking(true, error);
    return success();
  }

  // Waits until the frame is sent: at most `timeout_s`, and not past a signal. A frame the
  // kernel takes at once (the usual case) costs one syscall and no wait.
  Status send(std::string_view payload, double timeout_s) {
    if (payload.empty()) return success();
    out_.clear();
    protocol::append_frame(payload, out_);
    boost::system::error_code error;
    const std::size_t sent = socket_.write_some(asio::buffer(out_), error);
    if (error && error != asio::error::would_block && error != asio::error::try_again) {
      return Error{fmt::format("sending to the {} failed: {}", name_, error.message())};
    }
    if (!error && sent == out_.size()) return success();
    const std::size_t taken = error ? 0 : sent;
    error.clear();
    bool finished = false;
    asio::async_write(socket_, asio::buffer(out_.data() + taken, out_.size() - taken),
                      [&](const boost::system::error_code& e, std::size_t) {
                        error = e;
                        finished = true;
                      });
    if (!await(finished, timeout_s)) {
      if (stop_signal() != 0) return stopped_by(stop_signal(), "sending to the " + name_);
      return Error{fmt::format("sending to the {} did not finish in {} s: the server does not read", name_, timeout_s)};
    }
    if (error) return Error{fmt::format("sending to the {} failed: {}", name_, error.message())};
    return success();
  }

  // Reads what the socket holds now, without blocking. A short read took all there was, so it
  // is not followed by one more that would only return EAGAIN.
  void read_available() {
    while (!closed_) {
      boost::system::error_code error;
      const std::size_t n = socket_.read_some(asio::buffer(buffer_), error);
      if (error == asio::error::would_block || error == asio::error::try_again) return;
      if (n > 0) decoder_.feed(std::string_view(buffer_.data(), n));
      if (error) {
        closed_ = true;
        close_reason_ = error == asio::error::eof ? "closed by the server" : error.message();
        return;
      }
      if (n < buffer_.size()) return;
    }
  }

  // Arms one wait for input unless one is armed or input came; readable() tells once it came.
  void watch_input() {
    if (watching_ || readable_ || closed_) return;
    watching_ = true;
    socket_.async_wait(tcp::socket::wait_read, [this](const boost::system::error_code& error) {
      watching_ = false;
      if (!error) readable_ = true;
    });
  }
  bool readable() const { return readable_; }
  bool take_readable() { return std::exchange(readable_, false); }

  protocol::FrameDecoder& decoder() { return decoder_; }
  bool closed() const { return closed_; }
  const std::string& close_reason() const { return close_reason_; }
  const std::string& name() const { return name_; }
  int stop_signal() const { return stop_ != nullptr ? stop_->received() : 0; }
  void close() {
    boost::system::error_code ignored;
    socket_.shutdown(tcp::socket::shutdown_both, ignored);
    socket_.close(ignored);
  }

 private:
  // Runs the io_context until the operation sets `finished`, `timeout_s` passes or a signal
  // comes; in the last two cases closes the socket, runs the cancelled handler and returns false.
  bool await(const bool& finished, double timeout_s) {
    const Clock::time_point deadline = Clock::now() + to_ms(timeout_s);
    while (!finished && Clock::now() < deadline && stop_signal() == 0) {
      if (io_.stopped()) io_.restart();
      io_.run_one_for(deadline - Clock::now());
    }
    if (finished) return true;
    close();
    if (io_.stopped()) io_.restart();
    while (!finished) io_.run_one();
    return false;
  }

  asio::io_context& io_;
  tcp::socket socket_;
  std::string name_;
  protocol::FrameDecoder decoder_;
  std::array<char, 1 << 16> buffer_{};
  std::string out_;
  const StopSignal* stop_;
  bool closed_ = false;
  std::string close_reason_;
  bool watching_ = false;
  bool readable_ = false;
};

Status frame_error(FramedSocket& socket) {
  return Error{fmt::format("bad frame from the {}: {} at stream byte {}", socket.name(),
                           socket.decoder().error().message(), *socket.decoder().error().offset())};
}

class Session {
 public:
  Session(AgentProgram& program, const ServerAddress& address, const LinkTimeouts& timeouts, asio::io_context& io,
          const StopSignal* stop)
      : program_(program),
        address_(address),
        timeouts_(timeouts),
        io_(io),
        stop_(stop),
        agent_(io_, "agent port", stop),
        monitor_(io_, "monitor port", stop) {}

  // The sockets' handlers may not outlive them: `io_` does.
  ~Session() {
    agent_.close();
    monitor_.close();
    io_.restart();
    io_.poll();
  }

  Status run() {
    Status connected = agent_.connect(address_.host, address_.agent_port, timeouts_.connect_s);
    if (!connected.ok()) return connected;
    if (address_.monitor_port) {
      connected = monitor_.connect(address_.host, *address_.monitor_port, timeouts_.connect_s);
      if (!connected.ok()) return connected;
      has_monitor_ = true;
    }
    Status sent = agent_.send(program_.opening_frame(), timeouts_.percept_s);
    if (!sent.ok()) return sent;
    return loop();
  }

 private:
  Status loop() {
    Clock::time_point deadline = Clock::now() + to_ms(timeouts_.percept_s);
    while (!program_.done()) {
      if (stop_ != nullptr && stop_->received() != 0) {
        return stopped_by(stop_->received(), fmt::format("in phase {} after {} percepts", program_.phase_name(),
                                                          program_.percepts()));
      }
      Status monitored = drain_monitor();
      if (!monitored.ok()) return monitored;
      if (std::optional<std::string_view> frame = agent_.decoder().next()) {
        Expected<CycleOutput> output = program_.on_percept(*frame);
        if (!output.ok()) return output.error();
        if (program_.phase_name() != logged_phase_) {
          logged_phase_ = program_.phase_name();
          spdlog::debug("percept {}: phase {}", program_.percepts(), logged_phase_);
        }
        for (const std::string& trainer : output->trainer_frames) {
          Status sent = monitor_.send(trainer, timeouts_.percept_s);
          if (!sent.ok()) return sent;
        }
        Status sent = agent_.send(output->agent_frame, timeouts_.percept_s);
        if (!sent.ok()) return sent;
        deadline = Clock::now() + to_ms(timeouts_.percept_s);
        continue;
      }
      if (agent_.decoder().failed()) return frame_error(agent_);
      if (agent_.closed()) {
        return Error{fmt::format("the server closed the agent connection after {} percepts ({}), in phase {}",
                                 program_.percepts(), agent_.close_reason(), program_.phase_name())};
      }
      if (has_monitor_ && monitor_.closed()) {
        return Error{fmt::format("the server closed the monitor connection ({}), in phase {}", monitor_.close_reason(),
                                 program_.phase_name())};
      }
      const Clock::time_point now = Clock::now();
      if (now >= deadline) {
        return Error{fmt::format("no percept from the server for {} s (after {} percepts, in phase {})", timeouts_.percept_s,
                                 program_.percepts(), program_.phase_name())};
      }
      // A monitor frame is read as it comes, before the percept after it: what the trial sees
      // of the scene at each percept must not depend on which socket the kernel fills first.
      agent_.watch_input();
      if (has_monitor_) monitor_.watch_input();
      if (!agent_.readable() && !monitor_.readable()) {  // input may have come during a send's wait
        if (io_.stopped()) io_.restart();
        io_.run_one_for(deadline - now);
      }
      if (agent_.take_readable()) agent_.read_available();
      if (monitor_.take_readable()) monitor_.read_available();
    }
    return success();
  }

  Status drain_monitor() {
    if (!has_monitor_) return success();
    bool ask_for_full_state = false;
    while (std::optional<std::string_view> frame = monitor_.decoder().next()) {
      Status applied = program_.on_monitor_frame(*frame);
      if (!applied.ok()) {
        if (++bad_monitor_frames_ <= 3) spdlog::warn("{}", applied.error().message());
        ask_for_full_state = true;
      }
    }
    if (ask_for_full_state) {
      // A delta that does not fit the scene copy: a full state puts it right again.
      std::string request;
      protocol::write_trainer_command(protocol::RequestFullState{}, request);
      Status sent = monitor_.send(request, timeouts_.percept_s);
      if (!sent.ok()) return sent;
    }
    if (monitor_.decoder().failed()) return frame_error(monitor_);
    return success();
  }

  AgentProgram& program_;
  const ServerAddress& address_;
  const LinkTimeouts& timeouts_;
  asio::io_context& io_;
  const StopSignal* stop_;
  FramedSocket agent_;
  FramedSocket monitor_;
  bool has_monitor_ = false;
  int bad_monitor_frames_ = 0;
  std::string logged_phase_;
};

}  // namespace

Status run_agent(AgentProgram& program, const ServerAddress& address, const LinkTimeouts& timeouts, StopSignal* stop) {
  if (stop != nullptr) {
    Session session(program, address, timeouts, stop->io(), stop);
    return session.run();
  }
  asio::io_context io;
  Session session(program, address, timeouts, io, nullptr);
  return session.run();
}

}  // namespace gaitforge::agent
