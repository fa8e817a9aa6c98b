// Reading the recorded rcssserver3d streams (fixtures/README.md) and replaying their commands.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gaitforge/sim/sim.hpp"

namespace gaitforge::sim::test {

struct RecordedFrp {
  std::array<double, 3> c{};
  std::array<double, 3> f{};
};

// The values of one percept the tests compare; angles by perceptor name.
struct RecordedPercept {
  std::map<std::string, double> angle_deg;
  std::array<double, 3> gyro_deg_s{};
  std::array<double, 3> acc_m_s2{};
  std::map<std::string, RecordedFrp> frp;  // by "lf", "rf", "lf1", "rf1"
};

struct Command {
  nao::JointId joint;
  double velocity_rad_s;
};

std::vector<std::string> read_lines(const std::string& fixture_file);
RecordedPercept parse_percept(const std::string& frame);
// The hinge commands of one reply line, in order.
std::vector<Command> parse_commands(const std::string& reply);

// Replays a recording made as fixtures/README.md describes (scene, init after the first percept,
// beam to (-3, 0) with the next reply, then one reply per percept), cycle by cycle from the
// robot's creation: percept k (1-based) of the recording describes the state after step k + 1
// here (the creation step's percept is not sent), and the reply to percept k acts in step k + 3,
// the init before the accelerometer's sample, the beam after it.
struct Replay {
  std::vector<RecordedPercept> recorded;  // recorded[k] pairs with simulated[k]
  std::vector<RobotSensors> simulated;
};
Replay replay_recording(const std::string& name, int robot_type);

}  // namespace gaitforge::sim::test
