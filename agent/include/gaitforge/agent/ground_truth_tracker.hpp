// Keeps a copy of the monitor scene and reads this robot's torso, feet, centre of mass and the
// ball from it by RoboViz's rules (PROTOCOL.md §8.3). Bodies are the robot node's children in
// the order of nao::bodies_of_type(); the centre of mass weighs their centres by the datasheet's
// masses.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "gaitforge/agent/ground_truth.hpp"
#include "gaitforge/error/expected.hpp"
#include "gaitforge/protocol/monitor.hpp"

namespace gaitforge::agent {

class GroundTruthTracker {
 public:
  explicit GroundTruthTracker(int robot_type) : robot_type_(robot_type) {}

  // Applies one monitor frame. A frame that does not parse or apply is an error naming the
  // byte offset (parse) or node index (apply); the previous scene stays.
  Status apply(std::string_view frame);

  // The robot (side, unum) and the ball as the scene shows them now.
  GroundTruth read(protocol::FieldSide side, int unum);

  const protocol::MonitorScene& scene() const { return scene_; }
  int frames() const { return frames_; }

 private:
  // Where the ball and the robot's bodies sit in the scene. A delta keeps the tree of the last
  // full frame, so they are looked up once per full frame (and per robot asked for).
  struct Places {
    protocol::FieldSide side;
    int unum;
    std::optional<std::uint32_t> ball{};
    bool has_agent = false;
    std::vector<std::uint32_t> bodies{};  // the robot node's transform children, in order
    std::uint32_t torso = protocol::kNoNode;
    std::optional<std::uint32_t> l_foot{}, r_foot{};
  };
  const Places& places(protocol::FieldSide side, int unum);

  int robot_type_;
  protocol::MonitorScene scene_;
  protocol::MonitorFrame frame_;  // storage reused from frame to frame
  std::optional<Places> places_;
  int frames_ = 0;
};

}  // namespace gaitforge::agent
