#include "fixture.hpp"

#include <fstream>
#include <stdexcept>
#include <string_view>

namespace gaitforge::sim::test {
namespace {

std::array<double, 3> three_numbers(std::string_view text) {
  std::array<double, 3> v{};
  std::size_t pos = 0;
  for (double& x : v) {
    std::size_t used = 0;
    x = std::stod(std::string(text.substr(pos)), &used);
    pos += used;
  }
  return v;
}

// The text after `key` up to the next ')'.
std::string_view field(std::string_view s, std::string_view key, std::size_t from = 0) {
  const std::size_t at = s.find(key, from);
  if (at == std::string_view::npos) return {};
  const std::size_t start = at + key.size();
  return s.substr(start, s.find(')', start) - start);
}

}  // namespace

std::vector<std::string> read_lines(const std::string& fixture_file) {
  std::ifstream in(std::string(GAITFORGE_FIXTURES_DIR) + "/" + fixture_file);
  if (!in) throw std::runtime_error("cannot read fixture " + fixture_file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

RecordedPercept parse_percept(const std::string& frame) {
  RecordedPercept p;
  const std::string_view s = frame;
  p.gyro_deg_s = three_numbers(field(s, "(GYR (n torso) (rt "));
  p.acc_m_s2 = three_numbers(field(s, "(ACC (n torso) (a "));
  for (std::size_t at = s.find("(HJ (n "); at != std::string_view::npos; at = s.find("(HJ (n ", at + 1)) {
    const std::string_view name = field(s, "(HJ (n ", at);
    p.angle_deg[std::string(name)] = std::stod(std::string(field(s, "(ax ", at)));
  }
  for (std::size_t at = s.find("(FRP (n "); at != std::string_view::npos; at = s.find("(FRP (n ", at + 1)) {
    RecordedFrp frp{three_numbers(field(s, "(c ", at)), three_numbers(field(s, "(f ", at))};
    p.frp[std::string(field(s, "(FRP (n ", at))] = frp;
  }
  return p;
}

std::vector<Command> parse_commands(const std::string& reply) {
  std::vector<Command> out;
  const std::string_view s = reply;
  for (std::size_t open = s.find('('); open != std::string_view::npos; open = s.find('(', open + 1)) {
    const std::size_t space = s.find(' ', open);
    const std::size_t close = s.find(')', open);
    if (space == std::string_view::npos || close < space) continue;
    const auto joint = nao::joint_by_effector(s.substr(open + 1, space - open - 1));
    if (!joint) continue;
    out.push_back({*joint, std::stod(std::string(s.substr(space + 1, close - space - 1)))});
  }
  return out;
}

Replay replay_recording(const std::string& name, int robot_type) {
  const auto frames = read_lines(name + ".txt");
  const auto replies = read_lines(name + ".sent.txt");
  World world;
  const RobotId robot = *add_robot(world, robot_type);
  step(world);  // the cycle that builds the robot; its percept is not in the recording
  Replay out;
  for (std::size_t cycle = 1; cycle <= frames.size(); ++cycle) {
    if (cycle >= 3) {
      const std::string& reply = replies[cycle - 3];
      // Init acts before the accelerometer's sample: the first left player's line-up place
      // (WORLD.md §5.3).
      if (reply.find("(init ") != std::string::npos) place_robot(world, robot, {{-14.2, 9.2, 0.4}, -90});
      // The recorded beam landed at (-2.99, 0.03) facing -7.5 deg off +x (fixtures/README.md).
      if (reply.find("(beam ") != std::string::npos) beam_robot(world, robot, {{-2.99, 0.03, 0.4}, -97.5});
      for (const auto& c : parse_commands(reply)) set_joint_velocity(world, robot, c.joint, c.velocity_rad_s);
    }
    step(world);
    out.simulated.push_back(read_sensors(world, robot));
    out.recorded.push_back(parse_percept(frames[cycle - 1]));
  }
  return out;
}

}  // namespace gaitforge::sim::test
