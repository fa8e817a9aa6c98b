#include "gaitforge/ga/slurm_queue.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "gaitforge/ga/process.hpp"

namespace gaitforge::ga {
namespace {

std::string joined(const std::vector<std::string>& items, char separator) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : std::string(1, separator)) + item;
  return text;
}

std::string last_lines(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line;
  std::string last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

}  // namespace

bool slurm_state_active(std::string_view state) {
  static constexpr std::string_view kActive[] = {"PENDING",   "RUNNING",  "CONFIGURING", "COMPLETING", "SUSPENDED",
                                                 "REQUEUED",  "RESIZING", "SIGNALING",   "STAGE_OUT",  "REQUEUE_HOLD",
                                                 "REQUEUE_FED", "RESV_DEL_HOLD", "STOPPED"};
  return std::find(std::begin(kActive), std::end(kActive), state) != std::end(kActive);
}

std::optional<ArrayTaskState> parse_squeue_line(std::string_view line) {
  const std::size_t bar = line.find('|');
  const std::size_t underscore = line.find('_');
  if (bar == std::string_view::npos || underscore == std::string_view::npos || underscore > bar) return std::nullopt;
  ArrayTaskState task;
  task.job = std::string(line.substr(0, underscore));
  const std::string_view index = line.substr(underscore + 1, bar - underscore - 1);
  // A pending remainder not split per task ("123_[4-7]") carries no single index.
  if (index.empty() || !std::all_of(index.begin(), index.end(), [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
  task.index = std::stoul(std::string(index));
  std::string_view state = line.substr(bar + 1);
  while (!state.empty() && (state.back() == '\n' || state.back() == ' ')) state.remove_suffix(1);
  task.state = std::string(state);
  return task;
}

std::optional<std::string> end_state_in_task_log(std::string_view log) {
  std::optional<std::string> state;
  for (std::size_t at = log.find("*** JOB "); at != std::string_view::npos; at = log.find("*** JOB ", at + 1)) {
    const std::string_view line = log.substr(at, log.find('\n', at) - at);
    if (line.find(" DUE TO TIME LIMIT") != std::string_view::npos) {
      state = "TIMEOUT";
    } else if (line.find(" CANCELLED AT ") != std::string_view::npos) {
      state = "CANCELLED";
    }
  }
  return state;
}

Expected<SlurmQueue::Output> SlurmQueue::run(std::vector<std::string> argv) const {
  auto child = ChildProcess::spawn({argv, {}, command_log_, true, false});
  if (!child) return Error{fmt::format("{}: {}", argv.front(), child.error().message())};
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t got = ::read(child->stdout_fd(), buffer, sizeof buffer);
    if (got > 0) {
      text.append(buffer, static_cast<std::size_t>(got));
    } else if (got == 0 || errno != EINTR) {
      break;
    }
  }
  ExitStatus exit;
  for (;;) {
    if (auto status = child->poll()) {
      exit = *status;
      break;
    }
    ::usleep(1000);
  }
  if (exit.signal != 0) return Error{argv.front() + ": " + exit.describe()};
  return Output{exit.code, std::move(text)};
}

Expected<std::string> SlurmQueue::submit(const std::vector<std::string>& arguments) const {
  std::vector<std::string> argv{"sbatch", "--parsable"};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  auto output = run(argv);
  if (!output) return output.error();
  // --parsable prints "jobid" or "jobid;cluster".
  const std::string id = output->text.substr(0, output->text.find_first_of(";\n"));
  if (output->code != 0 || id.empty() || !std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return Error{fmt::format("sbatch failed (exit code {}): {}", output->code, last_lines(command_log_))};
  }
  return id;
}

Status SlurmQueue::check(const std::vector<std::string>& arguments) const {
  std::vector<std::string> argv{"sbatch", "--test-only"};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  auto output = run(argv);
  if (!output) return output.error();
  if (output->code != 0) return Error{fmt::format("sbatch --test-only refused the job: {}", last_lines(command_log_))};
  return success();
}

Expected<std::vector<ArrayTaskState>> SlurmQueue::tasks(const std::vector<std::string>& jobs) const {
  std::vector<ArrayTaskState> tasks;
  if (jobs.empty()) return tasks;
  auto output = run({"squeue", "--noheader", "--array", "--states=all", "--jobs=" + joined(jobs, ','), "--format=%i|%T"});
  if (!output) return output.error();
  if (output->code != 0) {
    // squeue refuses a list of only forgotten jobs; they are simply gone.
    if (last_lines(command_log_).find("Invalid job id") != std::string::npos) return tasks;
    return Error{fmt::format("squeue failed (exit code {}): {}", output->code, last_lines(command_log_))};
  }
  std::istringstream lines(output->text);
  for (std::string line; std::getline(lines, line);) {
    if (auto task = parse_squeue_line(line)) tasks.push_back(std::move(*task));
  }
  return tasks;
}

Status SlurmQueue::cancel(const std::vector<std::string>& jobs) const {
  if (jobs.empty()) return success();
  std::vector<std::string> argv{"scancel"};
  argv.insert(argv.end(), jobs.begin(), jobs.end());
  auto output = run(argv);
  if (!output) return output.error();
  return success();
}

}  // namespace gaitforge::ga
