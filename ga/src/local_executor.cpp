#include "gaitforge/ga/local_executor.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <fstream>
#include <thread>

#include <fmt/format.h>

#include "gaitforge/ga/fitness_file.hpp"

namespace gaitforge::ga {

Expected<double> judge_attempt(const std::optional<ExitStatus>& exit, bool timed_out, double timeout_s,
                               const std::filesystem::path& fitness_file) {
  if (timed_out) return Error{fmt::format("timed out after {} s", timeout_s)};
  if (exit && !exit->success()) return Error{exit->describe()};
  return read_fitness_file(fitness_file);
}

namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  std::size_t task;
  int attempt;
  std::size_t worker;  // which of the `workers` slots runs it
  ChildProcess process;
  Clock::time_point deadline;
};

// The evaluation's own last word, to make the logged reason self-explanatory.
std::string last_log_line(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line;
  std::string last;
  while (std::getline(in, line)) {
    if (!line.empty() && line.rfind("== attempt", 0) != 0) last = line;
  }
  constexpr std::size_t kLongest = 200;
  return last.size() > kLongest ? last.substr(0, kLongest) + "..." : last;
}

void log_line(const std::filesystem::path& log, const std::string& line) {
  std::ofstream out(log, std::ios::app);
  out << line << "\n";
}

}  // namespace

LocalExecutor::LocalExecutor(LocalExecutorSettings settings, std::function<bool()> stop_requested)
    : settings_(settings), stop_requested_(std::move(stop_requested)) {
  if (settings_.workers == 0) settings_.workers = 1;
}

bool LocalExecutor::run(std::span<const EvaluationTask> tasks, const DoneFn& done) {
  std::deque<std::pair<std::size_t, int>> queue;  // task, attempt number (1-based)
  for (std::size_t i = 0; i < tasks.size(); ++i) queue.emplace_back(i, 1);
  std::vector<Running> running;
  const auto timeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(settings_.timeout_s));
  const int max_attempts = 1 + settings_.retries;
  // Each slot is a worker with a name of its own, unique on the machine (an evaluation may keep
  // state per worker, as gaitforge-trial keeps a server).
  std::vector<bool> worker_busy(settings_.workers, false);

  // A failed attempt is retried first, before new tasks, with the same command and seed.
  const auto finish_attempt = [&](std::size_t task, int attempt, const Expected<double>& result) {
    if (result) {
      done(task, EvaluationOutcome{*result, attempt, {}});
      return;
    }
    log_line(tasks[task].log_file, fmt::format("== attempt {} failed: {}", attempt, result.error().message()));
    if (attempt < max_attempts) {
      queue.emplace_front(task, attempt + 1);
    } else {
      done(task, EvaluationOutcome{std::nullopt, attempt, std::string(result.error().message())});
    }
  };

  while (!queue.empty() || !running.empty()) {
    if (stop_requested_()) {
      running.clear();  // kills and reaps every group
      return false;
    }
    bool changed = false;
    while (running.size() < settings_.workers && !queue.empty()) {
      const auto [task, attempt] = queue.front();
      queue.pop_front();
      const EvaluationTask& t = tasks[task];
      std::error_code ignored;
      std::filesystem::remove(t.fitness_file, ignored);
      log_line(t.log_file, fmt::format("== attempt {}", attempt));
      const auto worker = static_cast<std::size_t>(
          std::find(worker_busy.begin(), worker_busy.end(), false) - worker_busy.begin());
      auto child = ChildProcess::spawn({t.argv, t.workdir, t.log_file, false, true,
                                        {fmt::format("GAITFORGE_WORKER={}-{}", ::getpid(), worker)}});
      if (!child) {
        finish_attempt(task, attempt, child.error());
      } else {
        worker_busy[worker] = true;
        running.push_back({task, attempt, worker, std::move(*child), Clock::now() + timeout});
      }
      changed = true;
    }
    for (std::size_t i = 0; i < running.size();) {
      Running& slot = running[i];
      std::optional<ExitStatus> exit = slot.process.poll();
      const bool timed_out = !exit && Clock::now() >= slot.deadline;
      if (!exit && !timed_out) {
        ++i;
        continue;
      }
      if (timed_out) exit = slot.process.kill();
      auto result = judge_attempt(exit, timed_out, settings_.timeout_s, tasks[slot.task].fitness_file);
      if (!result && !timed_out && !exit->success()) {
        const std::string said = last_log_line(tasks[slot.task].log_file);
        if (!said.empty()) result = Error{fmt::format("{}: {}", result.error().message(), said)};
      }
      const std::size_t task = slot.task;
      const int attempt = slot.attempt;
      worker_busy[slot.worker] = false;
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
      finish_attempt(task, attempt, result);
      changed = true;
    }
    if (!changed) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace gaitforge::ga
