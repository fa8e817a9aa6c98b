// gaitforge-server: prints "listening agent=<port> monitor=<port>" on stdout, then serves.
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include "gaitforge/server/command_line.hpp"
#include "gaitforge/server/server.hpp"

namespace {

using namespace gaitforge::server;

// --trials-on-stdin: reads "trial <n> <seed>" lines and has the server start each trial afresh;
// ends the server at the end of stdin, at a line it cannot read, or once it has been idle (no
// line, no agent) for `idle_exit_s`.
void serve_trials_from_stdin(Server& server, double idle_exit_s, const std::atomic<bool>& server_ended) {
  using Clock = std::chrono::steady_clock;
  std::string pending;
  Clock::time_point last_busy = Clock::now();
  while (!server_ended.load()) {
    pollfd input{STDIN_FILENO, POLLIN, 0};
    const int ready = ::poll(&input, 1, 500);
    if (ready < 0 && errno != EINTR) break;
    if (ready > 0) {
      char buffer[256];
      const ssize_t got = ::read(STDIN_FILENO, buffer, sizeof buffer);
      if (got <= 0) break;
      pending.append(buffer, static_cast<std::size_t>(got));
      last_busy = Clock::now();
    }
    bool bad_line = false;
    for (std::size_t end; (end = pending.find('\n')) != std::string::npos; pending.erase(0, end + 1)) {
      unsigned long long trial = 0;
      unsigned long long seed = 0;
      char tail = 0;
      if (std::sscanf(pending.substr(0, end).c_str(), "trial %llu %llu %c", &trial, &seed, &tail) != 2) {
        std::cerr << "gaitforge-server: stdin: not 'trial <n> <seed>': '" << pending.substr(0, end) << "'\n";
        bad_line = true;
        break;
      }
      server.new_trial(seed, [trial] {
        std::printf("ready %llu\n", trial);
        std::fflush(stdout);
      });
    }
    if (bad_line) break;
    if (server.stats().agent_connections.load() > 0) last_busy = Clock::now();
    if (Clock::now() - last_busy > std::chrono::duration<double>(idle_exit_s)) break;
  }
  server.stop();
}

}  // namespace

int main(int argc, char** argv) {
  auto parsed = parse_command_line(argc, argv);
  if (const auto* early = std::get_if<EarlyExit>(&parsed)) {
    (early->exit_code == 0 ? std::cout : std::cerr) << early->text << std::flush;
    return early->exit_code;
  }
  const Settings& settings = std::get<Settings>(parsed);
  configure_logging(settings.log);
  auto created = Server::create(settings);
  if (!created) {
    std::cerr << "gaitforge-server: " << created.error().message() << '\n';
    return 1;
  }
  Server& server = **created;
  std::printf("listening agent=%u monitor=%u\n", static_cast<unsigned>(server.agent_port()),
              static_cast<unsigned>(server.monitor_port()));
  std::fflush(stdout);
  if (!settings.kept.trials_on_stdin) return server.run(true);
  std::atomic<bool> ended{false};
  std::thread trials([&server, &ended, idle_s = settings.kept.idle_exit_s] { serve_trials_from_stdin(server, idle_s, ended); });
  const int code = server.run(true);
  ended = true;
  trials.join();
  return code;
}
