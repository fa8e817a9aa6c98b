#include "gaitforge/ga/kept_server.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <thread>

#include <fmt/format.h>

namespace gaitforge::ga {
namespace {

using Clock = std::chrono::steady_clock;

// A file descriptor closed when it goes out of scope.
class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  Fd(Fd&& other) noexcept : fd_(other.release()) {}
  Fd& operator=(Fd&& other) noexcept {
    if (this != &other) {
      reset();
      fd_ = other.release();
    }
    return *this;
  }
  ~Fd() { reset(); }
  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

std::string errno_text() { return std::strerror(errno); }

// FNV-1a: a folder name for the program and flags, so that another build or other settings
// never share a server.
std::uint64_t hash_of(const std::vector<std::string>& words) {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::string& word : words) {
    for (const char c : word + '\0') h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  return h;
}

std::string folder_name(const KeptServerRequest& request) {
  std::string key;
  for (const char c : request.worker_key) key += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  return fmt::format("{}-{:016x}", key.substr(0, 64), hash_of(request.server_argv));
}

bool try_lock(int fd) { return ::flock(fd, LOCK_EX | LOCK_NB) == 0; }

Expected<Fd> open_file(const std::filesystem::path& path, int flags) {
  Fd fd(::open(path.c_str(), flags | O_CLOEXEC, 0600));
  if (!fd.valid()) return Error{fmt::format("{}: {}", path.string(), errno_text())};
  return fd;
}

// Reads lines from `fd` until one matches `pattern` or `deadline`; earlier lines (answers to
// requests of trials that gave up) are dropped.
Expected<std::smatch> await_line(int fd, const std::regex& pattern, Clock::time_point deadline, std::string& line) {
  std::string pending;
  for (;;) {
    for (std::size_t end; (end = pending.find('\n')) != std::string::npos; pending.erase(0, end + 1)) {
      line = pending.substr(0, end);
      std::smatch match;
      if (std::regex_match(line, match, pattern)) return match;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return Error{"no answer"};
    pollfd watch{fd, POLLIN, 0};
    if (::poll(&watch, 1, static_cast<int>(left)) <= 0) continue;
    char buffer[512];
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got > 0) pending.append(buffer, static_cast<std::size_t>(got));
  }
}

struct Started {
  pid_t pid;
  int agent_port;
  int monitor_port;
};

// Starts the server detached (a session of its own, reparented away from us, so that neither
// our end nor a kill of our process group ends it), with stdin and stdout on the FIFOs and the
// `alive` lock inherited: the lock is free exactly when the server has ended.
Expected<Started> start_server(const std::filesystem::path& folder, const KeptServerRequest& request, int alive_fd) {
  const std::filesystem::path requests = folder / "requests";
  const std::filesystem::path replies = folder / "replies";
  for (const auto& fifo : {requests, replies}) {
    std::error_code ignored;
    std::filesystem::remove(fifo, ignored);
    if (::mkfifo(fifo.c_str(), 0600) != 0) return Error{fmt::format("mkfifo {}: {}", fifo.string(), errno_text())};
  }
  // Read-write: neither end ever sees the other side closed.
  auto in = open_file(requests, O_RDWR);
  if (!in) return in.error();
  auto out = open_file(replies, O_RDWR | O_NONBLOCK);
  if (!out) return out.error();
  auto log = open_file(folder / "server.log", O_WRONLY | O_CREAT | O_TRUNC);
  if (!log) return log.error();

  std::vector<std::string> words = request.server_argv;
  words.insert(words.end(), {"--seed", std::to_string(request.seed), "--trials-on-stdin"});
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);

  int pid_pipe[2];
  if (::pipe2(pid_pipe, O_CLOEXEC) != 0) return Error{"pipe: " + errno_text()};
  const pid_t middle = ::fork();
  if (middle == 0) {
    ::setsid();
    const pid_t server = ::fork();
    if (server == 0) {
      ::dup2(in->get(), STDIN_FILENO);
      ::dup2(out->get(), STDOUT_FILENO);
      ::dup2(log->get(), STDERR_FILENO);
      ::fcntl(alive_fd, F_SETFD, 0);
      ::close_range(3, static_cast<unsigned>(alive_fd) - 1, 0);
      ::close_range(static_cast<unsigned>(alive_fd) + 1, ~0u, 0);
      sigset_t none;
      sigemptyset(&none);
      ::sigprocmask(SIG_SETMASK, &none, nullptr);
      ::signal(SIGPIPE, SIG_DFL);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ssize_t ignored = ::write(pid_pipe[1], &server, sizeof server);
    (void)ignored;
    ::_exit(0);
  }
  ::close(pid_pipe[1]);
  if (middle < 0) {
    ::close(pid_pipe[0]);
    return Error{"fork: " + errno_text()};
  }
  while (::waitpid(middle, nullptr, 0) < 0 && errno == EINTR) {
  }
  pid_t server = -1;
  const ssize_t got = ::read(pid_pipe[0], &server, sizeof server);
  ::close(pid_pipe[0]);
  if (got != sizeof server || server <= 0) return Error{"the server could not be started"};

  static const std::regex kListening(R"(^listening agent=(\d+) monitor=(\d+)\s*$)");
  std::string line;
  auto listening =
      await_line(out->get(), kListening, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                            std::chrono::duration<double>(request.startup_timeout_s)),
                 line);
  if (!listening) {
    ::kill(server, SIGKILL);
    return Error{fmt::format("the kept server printed no ports within {} s (see {})", request.startup_timeout_s,
                             (folder / "server.log").string())};
  }
  const Started started{server, std::stoi((*listening)[1]), std::stoi((*listening)[2])};
  std::ofstream state(folder / "state.tmp");
  state << started.pid << ' ' << started.agent_port << ' ' << started.monitor_port << '\n';
  state.close();
  std::filesystem::rename(folder / "state.tmp", folder / "state");
  return started;
}

Expected<Started> read_state(const std::filesystem::path& folder) {
  std::ifstream in(folder / "state");
  Started started{};
  if (!(in >> started.pid >> started.agent_port >> started.monitor_port) || started.pid <= 0) {
    return Error{"no readable " + (folder / "state").string()};
  }
  return started;
}

// Asks the server to start a fresh trial and waits for its answer.
Status start_trial(const std::filesystem::path& folder, const KeptServerRequest& request) {
  auto requests = open_file(folder / "requests", O_WRONLY | O_NONBLOCK);
  if (!requests) return requests.error();
  auto replies = open_file(folder / "replies", O_RDONLY | O_NONBLOCK);
  if (!replies) return replies.error();
  const auto number = static_cast<unsigned long long>(Clock::now().time_since_epoch().count()) ^
                      (static_cast<unsigned long long>(::getpid()) << 40);
  const std::string line = fmt::format("trial {} {}\n", number, request.seed);
  if (::write(requests->get(), line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
    return Error{"cannot write to the kept server: " + errno_text()};
  }
  const std::regex ready(fmt::format("^ready {}$", number));
  std::string seen;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(request.startup_timeout_s));
  if (auto answered = await_line(replies->get(), ready, deadline, seen); !answered) {
    return Error{fmt::format("the kept server did not answer within {} s", request.startup_timeout_s)};
  }
  return success();
}

// Kills the server behind a held `alive` lock and waits until the lock is free.
void end_server(pid_t pid, int alive_fd) {
  ::kill(pid, SIGKILL);
  for (int i = 0; i < 200 && !try_lock(alive_fd); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

}  // namespace

std::filesystem::path kept_servers_root() {
  if (const char* runtime = std::getenv("XDG_RUNTIME_DIR"); runtime != nullptr && *runtime != '\0') {
    return std::filesystem::path(runtime) / "gaitforge-kept-servers";
  }
  return std::filesystem::temp_directory_path() / fmt::format("gaitforge-kept-servers-{}", ::getuid());
}

Expected<KeptServer> KeptServer::claim(const KeptServerRequest& request) {
  const std::filesystem::path root = kept_servers_root();
  const std::filesystem::path folder = root / folder_name(request);
  for (const auto& dir : {root, folder}) {
    if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) return Error{fmt::format("mkdir {}: {}", dir.string(), errno_text())};
  }
  auto lock = open_file(folder / "lock", O_RDWR | O_CREAT);
  if (!lock) return lock.error();
  if (!try_lock(lock->get())) return Error{fmt::format("worker key '{}' is in use by another trial", request.worker_key)};
  auto alive = open_file(folder / "alive", O_RDWR | O_CREAT);
  if (!alive) return alive.error();

  if (!try_lock(alive->get())) {
    // A server is alive: it either answers or is replaced.
    if (auto state = read_state(folder)) {
      if (start_trial(folder, request)) {
        return KeptServer(lock->release(), state->pid, state->agent_port, state->monitor_port);
      }
      std::fprintf(stderr, "gaitforge-trial: the kept server %d did not answer; it is replaced\n", state->pid);
      end_server(state->pid, alive->get());
    }
    if (!try_lock(alive->get())) return Error{"the kept server cannot be replaced: its lock stays held"};
  }
  auto started = start_server(folder, request, alive->get());
  if (!started) return started.error();
  alive->reset();  // the server holds the lock now
  if (Status ready = start_trial(folder, request); !ready) {
    ::kill(started->pid, SIGKILL);
    return ready.error();
  }
  return KeptServer(lock->release(), started->pid, started->agent_port, started->monitor_port);
}

KeptServer::KeptServer(int lock_fd, pid_t pid, int agent_port, int monitor_port)
    : lock_fd_(lock_fd),
      pid_(pid),
      exit_fd_(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0))),
      agent_port_(agent_port),
      monitor_port_(monitor_port) {}

KeptServer::KeptServer(KeptServer&& other) noexcept
    : lock_fd_(other.lock_fd_),
      pid_(other.pid_),
      exit_fd_(other.exit_fd_),
      agent_port_(other.agent_port_),
      monitor_port_(other.monitor_port_) {
  other.lock_fd_ = -1;
  other.exit_fd_ = -1;
  other.pid_ = -1;
}

KeptServer::~KeptServer() {
  if (exit_fd_ >= 0) ::close(exit_fd_);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

bool KeptServer::ended() const {
  if (pid_ <= 0) return true;
  if (exit_fd_ >= 0) {
    pollfd watch{exit_fd_, POLLIN, 0};
    return ::poll(&watch, 1, 0) > 0;
  }
  return ::kill(pid_, 0) != 0 && errno == ESRCH;
}

void KeptServer::discard() {
  if (pid_ <= 0) return;
  if (exit_fd_ >= 0) {
    ::syscall(SYS_pidfd_send_signal, exit_fd_, SIGKILL, nullptr, 0);
    pollfd watch{exit_fd_, POLLIN, 0};
    ::poll(&watch, 1, 2000);
  } else {
    ::kill(pid_, SIGKILL);
  }
  pid_ = -1;
}

}  // namespace gaitforge::ga
