// gaitforge-watch: a monitor-port client for harness scripts. It prints the game as the monitor
// stream shows it, one JSON line per monitor frame on stdout (game time, play mode, the ball and
// every robot's torso), and sends each line read from stdin as one trainer command. Works with
// gaitforge-server and with any rcssserver3d (its monitor port).
#include <array>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include <utility>  // before Asio: Boost 1.74 uses std::exchange without including it

#include <boost/asio.hpp>
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "gaitforge/agent/fitness.hpp"
#include "gaitforge/agent/ground_truth_tracker.hpp"
#include "gaitforge/protocol/framing.hpp"

namespace {

namespace asio = boost::asio;
using asio::ip::tcp;
using namespace gaitforge;

std::string side_name(protocol::FieldSide side) { return side == protocol::FieldSide::left ? "left" : "right"; }

// {"t": game s, "pm": play mode, "ball": [x, y, z], "robots": [{"side", "unum", "torso": [x, y, z], "up_z", "fallen"}]}
std::string frame_line(agent::GroundTruthTracker& tracker) {
  const protocol::MonitorGameState& state = tracker.scene().state();
  std::string play_mode;
  if (state.play_mode && *state.play_mode >= 0 && static_cast<std::size_t>(*state.play_mode) < state.play_modes.size()) {
    play_mode = state.play_modes[static_cast<std::size_t>(*state.play_mode)];
  }
  std::string line = fmt::format(R"({{"t": {:.3f}, "pm": "{}")", state.time_s.value_or(0.0), play_mode);
  std::string robots;
  std::optional<Eigen::Vector3d> ball;
  for (const protocol::SceneAgent& found : protocol::find_agents(tracker.scene())) {
    const agent::GroundTruth truth = tracker.read(found.side, found.unum);
    if (truth.ball_m) ball = truth.ball_m;
    if (!truth.robot) continue;
    const Eigen::Vector3d& torso = truth.robot->torso_m;
    const double up_z = truth.robot->torso_rotation(2, 2);
    robots += fmt::format(R"({}{{"side": "{}", "unum": {}, "torso": [{:.4f}, {:.4f}, {:.4f}], "up_z": {:.4f}, "fallen": {}}})",
                          robots.empty() ? "" : ", ", side_name(found.side), found.unum, torso.x(), torso.y(), torso.z(), up_z,
                          agent::has_fallen(truth.robot->torso_rotation.col(2), torso.z()) ? "true" : "false");
  }
  if (!ball) {
    if (const std::optional<std::uint32_t> node = protocol::find_ball(tracker.scene())) {
      const auto xyz = protocol::translation(tracker.scene().nodes()[*node].world);
      ball = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    }
  }
  if (ball) line += fmt::format(R"(, "ball": [{:.4f}, {:.4f}, {:.4f}])", ball->x(), ball->y(), ball->z());
  line += fmt::format(R"(, "robots": [{}]}})", robots);
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gaitforge-watch: the game as a monitor sees it, as JSON lines; trainer commands from stdin"};
  std::string host = "127.0.0.1";
  int port = 3200;
  app.add_option("--host", host, "server host")->capture_default_str();
  app.add_option("--port", port, "monitor port")->capture_default_str()->check(CLI::Range(1, 65535));
  CLI11_PARSE(app, argc, argv);

  asio::io_context io;
  tcp::socket socket(io);
  boost::system::error_code error;
  asio::connect(socket, tcp::resolver(io).resolve(host, std::to_string(port), error), error);
  if (error) {
    std::fprintf(stderr, "gaitforge-watch: cannot connect to the monitor port %s:%d: %s\n", host.c_str(), port, error.message().c_str());
    return 1;
  }
  socket.set_option(tcp::no_delay(true));
  // Trainer commands: a line from stdin each; the reading thread only writes, main only reads.
  std::thread commands([&socket] {
    for (std::string line; std::getline(std::cin, line);) {
      if (line.empty()) continue;
      std::string framed;
      protocol::append_frame(line, framed);
      boost::system::error_code ignored;
      asio::write(socket, asio::buffer(framed), ignored);
    }
  });
  commands.detach();  // blocked in getline when the stream ends; exit ends it

  agent::GroundTruthTracker tracker(0);
  protocol::FrameDecoder decoder;
  std::array<char, 1 << 16> buffer{};
  for (;;) {
    const std::size_t n = socket.read_some(asio::buffer(buffer), error);
    if (error) {
      std::fprintf(stderr, "gaitforge-watch: the monitor connection ended: %s\n", error.message().c_str());
      return error == asio::error::eof ? 0 : 1;
    }
    decoder.feed(std::string_view(buffer.data(), n));
    while (std::optional<std::string_view> frame = decoder.next()) {
      const Status applied = tracker.apply(*frame);
      if (!applied.ok()) {
        std::fputs(fmt::format("gaitforge-watch: {}\n", applied.error().message()).c_str(), stderr);
        continue;
      }
      std::string line = frame_line(tracker);
      line += '\n';
      std::fwrite(line.data(), 1, line.size(), stdout);
      std::fflush(stdout);
    }
    if (decoder.failed()) {
      std::fputs(fmt::format("gaitforge-watch: bad monitor frame: {}\n", decoder.error().message()).c_str(), stderr);
      return 1;
    }
  }
}
