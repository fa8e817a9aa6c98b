// Keeps a copy of the monitor scene and reads this robot's torso, feet, centre of mass and the
// ball from it by RoboViz's rules (PROTOCOL.md §8.3). Bodies are the robot node's children in
// the order of nao::bodies_of_type(); the centre of mass weighs their centres by the datasheet's
// masses.
#pragma once

#include <string_view>

#include "gaitforge/agent/ground_truth.hpp"
#include "gaitforge/agent/result.hpp"
#include "gaitforge/protocol/monitor.hpp"

namespace gaitforge::agent {

class GroundTruthTracker {
 public:
  explicit GroundTruthTracker(int robot_type) : robot_type_(robot_type) {}

  // Applies one monitor frame. A frame that does not parse or apply is an error naming the
  // byte offset (parse) or node index (apply); the previous scene stays.
  Result<bool> apply(std::string_view frame);

  // The robot (side, unum) and the ball as the scene shows them now.
  GroundTruth read(protocol::FieldSide side, int unum) const;

  const protocol::MonitorScene& scene() const { return scene_; }
  int frames() const { return frames_; }

 private:
  int robot_type_;
  protocol::MonitorScene scene_;
  int frames_ = 0;
};

}  // namespace gaitforge::agent
