#include "gaitforge/ga/process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <thread>

namespace gaitforge::ga {
namespace {

ExitStatus from_wait_status(int status) {
  ExitStatus exit;
  if (WIFEXITED(status)) exit.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) exit.signal = WTERMSIG(status);
  return exit;
}

// Runs in the child between fork and exec: only async-signal-safe calls.
[[noreturn]] void become_child(const SpawnRequest& request, char* const* argv, char* const* envp, pid_t parent,
                               int error_pipe, int stdout_pipe, int output_fd) {
  const auto fail = [&](int error) {
    ssize_t ignored = ::write(error_pipe, &error, sizeof error);
    (void)ignored;
    ::_exit(127);
  };
  if (request.own_process_group && ::setpgid(0, 0) != 0) fail(errno);
  // Dies with its parent, so a coordinator killed with -9 leaves no evaluation running.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::signal(SIGPIPE, SIG_DFL);
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);

  const int null_fd = ::open("/dev/null", O_RDONLY);
  if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
  if (output_fd >= 0) {
    ::dup2(output_fd, STDOUT_FILENO);
    ::dup2(output_fd, STDERR_FILENO);
  }
  if (stdout_pipe >= 0) ::dup2(stdout_pipe, STDOUT_FILENO);
  if (!request.cwd.empty() && ::chdir(request.cwd.c_str()) != 0) fail(errno);
  ::execvpe(argv[0], argv, envp);
  fail(errno);
  ::_exit(127);
}

}  // namespace

std::string ExitStatus::describe() const {
  if (signal != 0) return "killed by signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ")";
  return "exit code " + std::to_string(code);
}

Expected<ChildProcess> ChildProcess::spawn(const SpawnRequest& request) {
  if (request.argv.empty()) return Error{"empty command"};
  // Everything the child needs is prepared before fork.
  std::vector<std::string> arguments = request.argv;
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  // The parent's environment with the request's entries over it.
  std::vector<std::string> environment = request.environment;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string_view variable(*entry);
    const std::string_view name = variable.substr(0, variable.find('=') + 1);
    const bool replaced = std::any_of(request.environment.begin(), request.environment.end(),
                                      [&](const std::string& mine) { return mine.starts_with(name); });
    if (!replaced) environment.emplace_back(variable);
  }
  std::vector<char*> envp;
  for (std::string& variable : environment) envp.push_back(variable.data());
  envp.push_back(nullptr);

  int output_fd = -1;
  if (!request.output_file.empty()) {
    output_fd = ::open(request.output_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (output_fd < 0) return Error{"cannot open " + request.output_file.string() + ": " + std::strerror(errno)};
  }
  int stdout_pipe[2] = {-1, -1};
  if (request.capture_stdout && ::pipe2(stdout_pipe, O_CLOEXEC) != 0) {
    if (output_fd >= 0) ::close(output_fd);
    return Error{std::string("pipe: ") + std::strerror(errno)};
  }
  // exec closes this pipe; a byte in it is the errno of a failed exec.
  int error_pipe[2];
  if (::pipe2(error_pipe, O_CLOEXEC) != 0) return Error{std::string("pipe: ") + std::strerror(errno)};

  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) become_child(request, argv.data(), envp.data(), parent, error_pipe[1], stdout_pipe[1], output_fd);

  ::close(error_pipe[1]);
  if (output_fd >= 0) ::close(output_fd);
  if (stdout_pipe[1] >= 0) ::close(stdout_pipe[1]);
  if (pid < 0) {
    ::close(error_pipe[0]);
    if (stdout_pipe[0] >= 0) ::close(stdout_pipe[0]);
    return Error{std::string("fork: ") + std::strerror(errno)};
  }
  // Both sides set the group so a kill right after spawn already reaches it.
  if (request.own_process_group) ::setpgid(pid, pid);

  int child_error = 0;
  ssize_t got = 0;
  do {
    got = ::read(error_pipe[0], &child_error, sizeof child_error);
  } while (got < 0 && errno == EINTR);
  ::close(error_pipe[0]);
  ChildProcess child(pid, stdout_pipe[0], request.own_process_group);
  if (got == static_cast<ssize_t>(sizeof child_error)) {
    child.reap_blocking();
    return Error{"cannot run '" + request.argv[0] + "': " + std::strerror(child_error)};
  }
  return child;
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), stdout_fd_(other.stdout_fd_), own_group_(other.own_group_), status_(other.status_) {
  other.pid_ = -1;
  other.stdout_fd_ = -1;
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    release();
    pid_ = other.pid_;
    stdout_fd_ = other.stdout_fd_;
    own_group_ = other.own_group_;
    status_ = other.status_;
    other.pid_ = -1;
    other.stdout_fd_ = -1;
  }
  return *this;
}

ChildProcess::~ChildProcess() { release(); }

void ChildProcess::release() {
  if (running()) kill();
  if (stdout_fd_ >= 0) ::close(stdout_fd_);
  stdout_fd_ = -1;
  pid_ = -1;
}

void ChildProcess::send(int signal) {
  if (!running()) return;
  ::kill(own_group_ ? -pid_ : pid_, signal);
}

ExitStatus ChildProcess::reap_blocking() {
  // The leader is a zombie until reaped, so its group id cannot be reused while we sweep it.
  siginfo_t info{};
  while (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOWAIT) != 0 && errno == EINTR) {
  }
  if (own_group_) ::kill(-pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  status_ = from_wait_status(status);
  return *status_;
}

std::optional<ExitStatus> ChildProcess::poll() {
  if (status_ || pid_ <= 0) return status_;
  siginfo_t info{};
  info.si_pid = 0;
  if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) != 0 || info.si_pid == 0) {
    return std::nullopt;
  }
  return reap_blocking();
}

ExitStatus ChildProcess::kill() {
  if (status_) return *status_;
  send(SIGKILL);
  return reap_blocking();
}

ExitStatus ChildProcess::stop(std::chrono::milliseconds grace) {
  if (status_) return *status_;
  send(SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (std::chrono::steady_clock::now() < deadline) {
    if (auto status = poll()) return *status;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return kill();
}

}  // namespace gaitforge::ga
