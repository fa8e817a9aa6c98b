// Child processes started with fork+exec: optionally in a process group of their own (so a kill
// reaches everything they started), killed with their parent (PR_SET_PDEATHSIG), always reaped.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::ga {

struct ExitStatus {
  int code = 0;    // exit code when signal == 0
  int signal = 0;  // the signal that ended the process, or 0
  bool success() const { return signal == 0 && code == 0; }
  std::string describe() const;  // "exit code 3", "killed by signal 11 (Segmentation fault)"
};

struct SpawnRequest {
  std::vector<std::string> argv;      // argv[0] is looked up in PATH when it has no '/'
  std::filesystem::path cwd;          // empty: the parent's
  std::filesystem::path output_file;  // empty: inherit stdout and stderr; else both appended to it
  bool capture_stdout = false;        // stdout into a pipe (stdout_fd()), stderr inherited
  bool own_process_group = false;
  std::vector<std::string> environment{};  // NAME=value entries added to (or replacing) the parent's
};

class ChildProcess {
 public:
  static Expected<ChildProcess> spawn(const SpawnRequest& request);

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  // A child still running is killed (its whole group if it has one) and reaped.
  ~ChildProcess();

  pid_t pid() const { return pid_; }
  int stdout_fd() const { return stdout_fd_; }
  bool running() const { return pid_ > 0 && !status_; }

  // Non-blocking: the status once the process has ended. A group leader's group is killed
  // before the leader is reaped, so nothing it started outlives it.
  std::optional<ExitStatus> poll();
  // Sends `signal` to the process (or its group).
  void send(int signal);
  // SIGKILL and reap.
  ExitStatus kill();
  // SIGTERM, up to `grace` for it to end, then SIGKILL; reaped either way.
  ExitStatus stop(std::chrono::milliseconds grace);

 private:
  ChildProcess(pid_t pid, int stdout_fd, bool own_group) : pid_(pid), stdout_fd_(stdout_fd), own_group_(own_group) {}
  ExitStatus reap_blocking();
  void release();

  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  bool own_group_ = false;
  std::optional<ExitStatus> status_;
};

}  // namespace gaitforge::ga
