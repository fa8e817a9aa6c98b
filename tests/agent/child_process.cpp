#include "child_process.hpp"

#include <csignal>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace gaitforge::testing {

Child Child::spawn(const std::vector<std::string>& argv, bool capture_stdout, const std::filesystem::path& stderr_path) {
  int pipe_fds[2] = {-1, -1};
  if (capture_stdout && ::pipe(pipe_fds) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (capture_stdout) {
      ::dup2(pipe_fds[1], STDOUT_FILENO);
      ::close(pipe_fds[0]);
      ::close(pipe_fds[1]);
    }
    const int err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (err >= 0) ::dup2(err, STDERR_FILENO);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  Child child;
  child.pid = pid;
  if (capture_stdout) {
    ::close(pipe_fds[1]);
    child.stdout_fd = pipe_fds[0];
  }
  return child;
}

std::string Child::read_line() const {
  std::string line;
  char c = 0;
  while (::read(stdout_fd, &c, 1) == 1 && c != '\n') line.push_back(c);
  return line;
}

int Child::wait() {
  int status = 0;
  ::waitpid(pid, &status, 0);
  pid = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::optional<ChildExit> Child::wait_for(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      pid = -1;
      if (WIFEXITED(status)) return ChildExit{WEXITSTATUS(status), std::nullopt};
      return ChildExit{std::nullopt, WTERMSIG(status)};
    }
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void Child::signal(int number) const {
  if (pid > 0) ::kill(pid, number);
}

void Child::stop() {
  if (pid > 0) {
    ::kill(pid, SIGTERM);
    wait();
  }
  if (stdout_fd >= 0) ::close(stdout_fd);
  stdout_fd = -1;
}

}  // namespace gaitforge::testing
