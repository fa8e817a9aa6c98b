// The sockets: the agent port (percepts in, commands out) and, for a trial, the monitor port
// (scene frames in, trainer commands out), both with SimSpark's 4-byte length framing. The
// monitor socket is read all the time, since an unread monitor socket stalls a sync-mode
// rcssserver3d. Every wait has a deadline, so a silent or vanished server is an error, not a hang.
#pragma once

#include <optional>
#include <string>

#include "gaitforge/error/expected.hpp"
#include "gaitforge/agent/stop_signal.hpp"
#include "gaitforge/agent/agent_program.hpp"

namespace gaitforge::agent {

struct ServerAddress {
  std::string host = "127.0.0.1";
  int agent_port = 3100;
  std::optional<int> monitor_port;  // the trainer connection of a trial
};

struct LinkTimeouts {
  double connect_s = 5.0;
  double percept_s = 15.0;  // longer than our server's 10 s wait for a silent sync agent; also the
                            // most one send may wait for a server that does not read
};

// Connects, runs `program` until it is done, and closes both connections. Errors name the
// cause: cannot connect, the server closed a connection, no percept within the timeout, a bad
// frame, a signal caught by `stop` (then at once, whatever the link waited for), or the
// program's own errors (refused init ...).
Status run_agent(AgentProgram& program, const ServerAddress& address, const LinkTimeouts& timeouts = {},
                 StopSignal* stop = nullptr);

}  // namespace gaitforge::agent
