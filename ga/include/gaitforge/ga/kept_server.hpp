// A gaitforge-server kept for one worker's trials, one after another, instead of a server
// started per trial: found by a worker key, asked over its stdin (--trials-on-stdin) to drop
// its clients and start a fresh match with the trial's seed, and replaced when it has died or
// does not answer. What the ga side sees are files: a folder per worker with lock files and
// two FIFOs (requests, replies); the server ends itself once idle.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::ga {

struct KeptServerRequest {
  std::string worker_key;                // one trial at a time per key
  std::vector<std::string> server_argv;  // program and flags, without --seed
  std::uint64_t seed = 1;
  double startup_timeout_s = 20;  // until a new server prints its ports, or an old one answers
};

class KeptServer {
 public:
  // The worker's server, told to start a fresh trial with the request's seed; a new one when
  // none is alive or the old one does not answer. An error when the key is in use by another
  // trial or no server could be made to answer: the caller then starts a fresh server.
  static Expected<KeptServer> claim(const KeptServerRequest& request);

  KeptServer(KeptServer&& other) noexcept;
  KeptServer& operator=(KeptServer&&) = delete;
  KeptServer(const KeptServer&) = delete;
  KeptServer& operator=(const KeptServer&) = delete;
  ~KeptServer();  // gives the worker key back; the server keeps running

  int agent_port() const { return agent_port_; }
  int monitor_port() const { return monitor_port_; }
  pid_t pid() const { return pid_; }
  // Readable once the server has ended (a pidfd; -1 where the kernel has none).
  int exit_fd() const { return exit_fd_; }
  bool ended() const;

  // The trial went wrong: the server is killed, so that the next trial starts a new one.
  void discard();

 private:
  KeptServer(int lock_fd, pid_t pid, int agent_port, int monitor_port);

  int lock_fd_ = -1;
  pid_t pid_ = -1;
  int exit_fd_ = -1;
  int agent_port_ = 0;
  int monitor_port_ = 0;
};

// The folder that holds every kept server's files for this user.
std::filesystem::path kept_servers_root();

}  // namespace gaitforge::ga
