// Test helper: a program run as a child process, its stdout on a pipe (when asked) and its
// stderr in a file.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace gaitforge::testing {

// How a child ended: an exit code, or the signal that killed it.
struct ChildExit {
  std::optional<int> code;
  std::optional<int> signal;
};

struct Child {
  pid_t pid = -1;
  int stdout_fd = -1;

  static Child spawn(const std::vector<std::string>& argv, bool capture_stdout, const std::filesystem::path& stderr_path);

  std::string read_line() const;
  // The exit code, or 128 + the signal that killed it.
  int wait();
  // How it ended, or nullopt if it still runs after `timeout` (it is left running).
  std::optional<ChildExit> wait_for(std::chrono::milliseconds timeout);
  void signal(int number) const;
  // SIGTERM and wait, if it still runs; closes the pipe.
  void stop();
};

}  // namespace gaitforge::testing
