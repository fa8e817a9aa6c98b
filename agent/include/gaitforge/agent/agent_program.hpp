// What the link (agent_link.hpp) runs on a server: one agent's logic, percept and monitor bytes
// in, command bytes out, no sockets. A scored trial (trial.hpp) and a player in a game
// (player.hpp) are such programs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::agent {

struct CycleOutput {
  std::string agent_frame;                  // payload for the agent port, ends in (syn)
  std::vector<std::string> trainer_frames;  // payloads for the monitor port, one command each
};

// Give up on init after this many percepts without (unum ...)(team ...) in GS.
inline constexpr int kInitTimeoutCycles = 150;

// The opening frame of every program: (scene rsg/agent/nao/nao.rsg)(syn), or nao_hetero.rsg with
// the type for types 1-4.
std::string scene_frame(int robot_type);

// The error for an init the server never confirmed.
Error refused_init(int unum, std::string_view team_name);

class AgentProgram {
 public:
  virtual ~AgentProgram() = default;

  // The first frame, sent on connect: (scene ...)(syn).
  virtual std::string opening_frame() const = 0;
  // One percept frame in, this cycle's commands out; an error ends the run.
  virtual Expected<CycleOutput> on_percept(std::string_view frame) = 0;
  // One monitor frame (only with a monitor connection); an error names the frame.
  virtual Status on_monitor_frame(std::string_view frame) = 0;

  virtual bool done() const = 0;
  virtual std::string_view phase_name() const = 0;  // for logs and errors
  virtual int percepts() const = 0;
};

}  // namespace gaitforge::agent
