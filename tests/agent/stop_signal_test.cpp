// gaitforge-agent on SIGTERM or SIGINT ends at once, whatever it waits for (a server that accepts
// and never sends, one that never accepts), exits 128 + the signal number, and leaves no fitness
// file. The bound is generous (5 s); the measured latency is printed (the goal is under 0.5 s).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "child_process.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using gaitforge::testing::Child;
using gaitforge::testing::ChildExit;

const fs::path kBin = GAITFORGE_BIN_DIR;
constexpr auto kBound = 5s;

// A listening socket on a free loopback port that the test serves by hand (or not at all).
class SilentServer {
 public:
  explicit SilentServer(int backlog) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&address), length) != 0 || ::listen(fd_, backlog) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
      throw std::runtime_error("cannot listen on loopback");
    }
    port_ = ntohs(address.sin_port);
  }
  ~SilentServer() {
    for (int fd : accepted_) ::close(fd);
    for (int fd : fillers_) ::close(fd);
    ::close(fd_);
  }
  int port() const { return port_; }

  // Accepts one connection within `timeout`; its fd, or -1.
  int accept(std::chrono::milliseconds timeout) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return -1;
    const int fd = ::accept(fd_, nullptr, nullptr);
    if (fd >= 0) accepted_.push_back(fd);
    return fd;
  }

  // Fills the accept queue (listen backlog 0 holds one connection), so that the kernel drops the
  // next connection's SYN and its connect() waits.
  void fill_accept_queue() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port_));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
      throw std::runtime_error("cannot fill the accept queue");
    }
    fillers_.push_back(fd);
  }

 private:
  int fd_ = -1;
  int port_ = 0;
  std::vector<int> accepted_;
  std::vector<int> fillers_;
};

// Whether `fd` delivers at least `bytes` within `timeout` (the data is read and dropped).
bool receives(int fd, std::size_t bytes, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::size_t got = 0;
  char buffer[4096];
  while (got < bytes && std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) return false;
    got += static_cast<std::size_t>(n);
  }
  return got >= bytes;
}

class AgentStopSignal : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kBin / "gaitforge-agent")) GTEST_SKIP() << "gaitforge-agent not built in " << kBin;
    dir_ = fs::temp_directory_path() / fmt::format("gaitforge-agent-stop-{}-{}", ::getpid(),
                                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    agent_.stop();
    if (!dir_.empty() && !HasFailure()) fs::remove_all(dir_);
  }

  void start_agent(int port, std::vector<std::string> extra) {
    std::vector<std::string> argv = {(kBin / "gaitforge-agent").string(), "--port", std::to_string(port),
                                     "--fitness-out", (dir_ / "fitness.toml").string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    agent_ = Child::spawn(argv, false, dir_ / "agent.err");
  }

  // Sends `signal` and checks the agent's end: an exit (not a death by the signal) with 128 +
  // the signal within the bound, and nothing in its folder but its log.
  void expect_clean_stop(int signal) {
    ASSERT_FALSE(agent_.wait_for(0ms).has_value()) << "the agent ended before the signal";
    const auto sent = std::chrono::steady_clock::now();
    agent_.signal(signal);
    const std::optional<ChildExit> exit = agent_.wait_for(kBound);
    const double latency_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sent).count();
    ASSERT_TRUE(exit.has_value()) << "still running " << kBound.count() << " s after signal " << signal;
    ASSERT_TRUE(exit->code.has_value()) << "killed by signal " << exit->signal.value_or(0) << " instead of exiting";
    EXPECT_EQ(*exit->code, 128 + signal);
    std::printf("gaitforge-agent stop latency after signal %d: %.1f ms\n", signal, latency_ms);
    RecordProperty("stop_latency_ms", fmt::format("{:.1f}", latency_ms));
    for (const auto& entry : fs::directory_iterator(dir_)) {
      EXPECT_EQ(entry.path().filename(), "agent.err") << "left behind: " << entry.path();
    }
  }

  // A trial against a server that accepts both connections and never sends a byte: the agent
  // has sent its opening frame and waits for its first percept.
  void stop_while_reading(int signal) {
    SilentServer server(8);
    start_agent(server.port(), {"--monitor-port", std::to_string(server.port())});
    const int agent_port = server.accept(kBound);
    ASSERT_GE(agent_port, 0) << "the agent never connected";
    ASSERT_GE(server.accept(kBound), 0) << "the agent never connected to the monitor port";
    ASSERT_TRUE(receives(agent_port, 8, kBound)) << "no opening frame from the agent";
    expect_clean_stop(signal);
  }

  fs::path dir_;
  Child agent_;
};

TEST_F(AgentStopSignal, SigtermWhileWaitingForAPerceptFromAServerThatNeverSends) { stop_while_reading(SIGTERM); }

TEST_F(AgentStopSignal, SigintWhileWaitingForAPerceptFromAServerThatNeverSends) { stop_while_reading(SIGINT); }

TEST_F(AgentStopSignal, SigtermWhileConnectingToAServerThatNeverAccepts) {
  SilentServer server(0);
  server.fill_accept_queue();
  start_agent(server.port(), {"--trial", "5"});
  std::this_thread::sleep_for(500ms);  // well into its connect, which waits up to 5 s
  expect_clean_stop(SIGTERM);
}

}  // namespace
