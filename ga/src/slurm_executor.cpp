#include "gaitforge/ga/slurm_executor.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "gaitforge/ga/params_file.hpp"
#include "gaitforge/ga/slurm_manifest.hpp"

namespace gaitforge::ga {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kResubmissions = 1;
// A task seen ended gets this long for its last outcome files to show on a shared file system.
constexpr std::chrono::milliseconds kVisibilityGrace{1000};
constexpr std::chrono::milliseconds kOutcomePoll{50};
constexpr std::chrono::seconds kCancelWait{60};
constexpr int kSubmitTries = 3;
constexpr std::string_view kGoneFromQueue = "(gone from the queue)";

std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void log_line(const std::filesystem::path& log, const std::string& line) { std::ofstream(log, std::ios::app) << line << "\n"; }

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> read_job_list(const std::filesystem::path& file) {
  std::vector<std::string> jobs;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) jobs.push_back(line);
  }
  return jobs;
}

// scancel, then squeue until none of `jobs` holds a node any more.
void cancel_and_wait(const SlurmQueue& queue, const std::vector<std::string>& jobs, const std::function<void(const std::string&)>& tell) {
  if (jobs.empty()) return;
  (void)queue.cancel(jobs);
  const auto deadline = Clock::now() + kCancelWait;
  while (Clock::now() < deadline) {
    auto tasks = queue.tasks(jobs);
    if (!tasks) {
      tell(fmt::format("slurm: cannot tell whether jobs {} are gone: {}", fmt::join(jobs, ","), tasks.error().message()));
      return;
    }
    if (std::none_of(tasks->begin(), tasks->end(), [](const ArrayTaskState& t) { return slurm_state_active(t.state); })) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  tell(fmt::format("slurm: jobs {} still in the queue {} s after scancel", fmt::join(jobs, ","), kCancelWait.count()));
}

}  // namespace

void cancel_jobs_left_in(const std::filesystem::path& run_root, const std::function<void(const std::string&)>& tell) {
  const std::filesystem::path folder = run_root / "slurm";
  const std::vector<std::string> jobs = read_job_list(folder / "jobs.txt");
  if (!jobs.empty()) cancel_and_wait(SlurmQueue(folder / "commands.log"), jobs, tell);
}

struct SlurmExecutor::Submission {
  std::size_t number = 0;  // submission-NNN
  std::string job;
  std::vector<std::vector<std::size_t>> shares;         // the tasks of each array task
  std::vector<std::optional<Clock::time_point>> ended;  // when squeue first showed it ended
  std::vector<std::string> end_state;
};

SlurmExecutor::SlurmExecutor(SlurmSettings settings, LocalExecutorSettings policy, std::filesystem::path run_root,
                             std::function<bool()> stop_requested, std::function<void(const std::string&)> tell)
    : settings_(std::move(settings)),
      policy_(policy),
      run_root_(std::move(run_root)),
      folder_(run_root_ / "slurm"),
      queue_(folder_ / "commands.log"),
      stop_requested_(std::move(stop_requested)),
      tell_(std::move(tell)) {
  policy_.workers = std::max<std::size_t>(1, settings_.cpus_per_task);
  settings_.evaluations_per_task = std::max<std::size_t>(1, settings_.evaluations_per_task);
}

Expected<std::unique_ptr<SlurmExecutor>> SlurmExecutor::create(SlurmSettings settings, LocalExecutorSettings policy,
                                                               std::filesystem::path run_root, std::filesystem::path bindir,
                                                               std::function<bool()> stop_requested,
                                                               std::function<void(const std::string&)> tell) {
  const std::filesystem::path worker = bindir / "gaitforge-slurm-worker";
  if (::access(worker.c_str(), X_OK) != 0) return Error{"no gaitforge-slurm-worker beside gaitforge-evolve (" + worker.string() + ")"};
  std::unique_ptr<SlurmExecutor> executor(
      new SlurmExecutor(std::move(settings), policy, std::move(run_root), std::move(stop_requested), std::move(tell)));
  std::error_code error;
  std::filesystem::create_directories(executor->folder_, error);
  if (error) return Error{"cannot create " + executor->folder_.string() + ": " + error.message()};
  const std::filesystem::path script = executor->folder_ / "worker.sh";
  const std::string text = "#!/bin/sh\n# One array task of a gaitforge-evolve run: its share of the submission's manifest ($1).\nexec " +
                           shell_quoted(worker.string()) + " --manifest \"$1\" --index \"$SLURM_ARRAY_TASK_ID\"\n";
  if (Status s = write_file_atomically(script, text); !s) return s.error();
  std::filesystem::permissions(script, std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                                           std::filesystem::perms::group_exec | std::filesystem::perms::others_read |
                                           std::filesystem::perms::others_exec,
                               error);

  cancel_jobs_left_in(executor->run_root_, executor->tell_);

  for (const auto& entry : std::filesystem::directory_iterator(executor->folder_, error)) {
    const std::string name = entry.path().filename().string();
    std::size_t number = 0;
    if (std::sscanf(name.c_str(), "submission-%zu.toml", &number) == 1) executor->submissions_ = std::max(executor->submissions_, number);
  }
  if (executor->settings_.time_limit_min != 0 && 60.0 * static_cast<double>(executor->settings_.time_limit_min) < executor->worst_case_s()) {
    executor->tell_(fmt::format("slurm: time_limit_min = {} is shorter than an array task's worst case ({:.0f} s: its share at "
                                "timeout_s per attempt); Slurm may end tasks whose evaluations are within timeout_s",
                                executor->settings_.time_limit_min, executor->worst_case_s()));
  }
  std::vector<std::string> check = executor->sbatch_arguments(1, "/dev/null");
  check.insert(check.end(), {script.string(), "/dev/null"});
  if (Status s = executor->queue_.check(check); !s) return s.error();
  return executor;
}

double SlurmExecutor::worst_case_s() const {
  const double waves = std::ceil(static_cast<double>(settings_.evaluations_per_task) / static_cast<double>(policy_.workers));
  return waves * (1 + policy_.retries) * policy_.timeout_s;
}

// Past the worst case by a minute unless set: the node-side timeout_s ends a stuck evaluation
// first, and Slurm's limit is the backstop for a worker that cannot end its own.
std::size_t SlurmExecutor::time_limit_min() const {
  if (settings_.time_limit_min != 0) return settings_.time_limit_min;
  return static_cast<std::size_t>(std::ceil(worst_case_s() / 60.0)) + 1;
}

std::filesystem::path SlurmExecutor::task_log(std::size_t submission, std::string_view array_task) const {
  return folder_ / fmt::format("submission-{:03}-{}.log", submission, array_task);
}

std::vector<std::string> SlurmExecutor::sbatch_arguments(std::size_t array_tasks, const std::filesystem::path& output) const {
  std::vector<std::string> arguments{"--job-name=gaitforge-" + run_root_.filename().string(),
                                     fmt::format("--array=0-{}", array_tasks - 1),
                                     fmt::format("--cpus-per-task={}", policy_.workers),
                                     fmt::format("--time={}", time_limit_min()),
                                     "--output=" + output.string(),
                                     "--open-mode=append",
                                     "--chdir=" + run_root_.string(),
                                     "--no-requeue"};
  if (!settings_.partition.empty()) arguments.push_back("--partition=" + settings_.partition);
  arguments.insert(arguments.end(), settings_.sbatch_options.begin(), settings_.sbatch_options.end());
  return arguments;
}

Expected<SlurmExecutor::Submission> SlurmExecutor::submit(std::span<const EvaluationTask> tasks, const std::vector<std::size_t>& which) {
  const std::size_t number = ++submissions_;
  const std::filesystem::path manifest_file = folder_ / fmt::format("submission-{:03}.toml", number);
  SlurmManifest manifest{policy_, settings_.evaluations_per_task, {}};
  for (std::size_t task : which) {
    std::error_code ignored;
    std::filesystem::remove(outcome_file(tasks[task]), ignored);
    manifest.evaluations.push_back(tasks[task]);
  }
  if (Status s = write_file_atomically(manifest_file, manifest_text(manifest)); !s) return s.error();

  const std::size_t array_tasks = (which.size() + settings_.evaluations_per_task - 1) / settings_.evaluations_per_task;
  std::vector<std::string> arguments = sbatch_arguments(array_tasks, task_log(number, "%a"));
  arguments.insert(arguments.end(), {(folder_ / "worker.sh").string(), manifest_file.string()});
  Expected<std::string> job = Error{"not submitted"};
  for (int attempt = 1; attempt <= kSubmitTries; ++attempt) {
    job = queue_.submit(arguments);
    if (job || stop_requested_()) break;
    std::this_thread::sleep_for(std::chrono::seconds(attempt));
  }
  if (!job) return job.error();
  jobs_.push_back(*job);
  std::ofstream(folder_ / "jobs.txt", std::ios::app) << *job << "\n";

  Submission submission{number, *job, {}, std::vector<std::optional<Clock::time_point>>(array_tasks), std::vector<std::string>(array_tasks)};
  for (std::size_t k = 0; k < array_tasks; ++k) {
    std::vector<std::size_t> share;
    for (std::size_t i = k * settings_.evaluations_per_task; i < std::min(which.size(), (k + 1) * settings_.evaluations_per_task); ++i) {
      share.push_back(which[i]);
      log_line(tasks[which[i]].log_file, fmt::format("== slurm task {}_{} ({})", *job, k, manifest_file.filename().string()));
    }
    submission.shares.push_back(std::move(share));
  }
  return submission;
}

bool SlurmExecutor::run(std::span<const EvaluationTask> tasks, const DoneFn& done) {
  std::vector<bool> reported(tasks.size(), false);
  std::vector<int> losses(tasks.size(), 0);
  std::size_t unreported = tasks.size();
  std::vector<Submission> active;

  const auto report = [&](std::size_t task, EvaluationOutcome outcome) {
    outcome.attempts += losses[task];
    reported[task] = true;
    --unreported;
    done(task, outcome);
  };
  // Every outcome file the workers have left so far.
  const auto collect = [&] {
    for (const Submission& submission : active) {
      for (const auto& share : submission.shares) {
        for (std::size_t task : share) {
          if (reported[task]) continue;
          auto outcome = read_outcome(outcome_file(tasks[task]));
          if (!outcome) {
            report(task, EvaluationOutcome{std::nullopt, 1, std::string(outcome.error().message())});
          } else if (*outcome) {
            report(task, **outcome);
          }
        }
      }
    }
  };
  // A submission that cannot be made loses its tasks as a dead array task would.
  const auto lose = [&](const std::vector<std::size_t>& which, const std::string& why, std::vector<std::size_t>& again) {
    for (std::size_t task : which) {
      ++losses[task];
      log_line(tasks[task].log_file, "== lost: " + why);
      if (losses[task] <= kResubmissions) {
        again.push_back(task);
      } else {
        reported[task] = true;
        --unreported;
        done(task, EvaluationOutcome{std::nullopt, losses[task], why});
      }
    }
  };
  const auto submit_or_lose = [&](std::vector<std::size_t> which) {
    while (!which.empty() && !stop_requested_()) {
      auto submission = submit(tasks, which);
      if (submission) {
        active.push_back(std::move(*submission));
        return;
      }
      tell_(fmt::format("slurm: {}", submission.error().message()));
      std::vector<std::size_t> again;
      lose(which, std::string(submission.error().message()), again);
      which = std::move(again);
    }
  };

  std::vector<std::size_t> all(tasks.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  submit_or_lose(all);

  auto next_squeue = Clock::now();
  const auto poll = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(settings_.poll_s));
  while (unreported > 0) {
    if (stop_requested_()) {
      cancel_and_wait(queue_, jobs_, tell_);
      collect();  // what finished before the cancel is kept
      return false;
    }
    collect();
    if (unreported > 0 && Clock::now() >= next_squeue) {
      next_squeue = Clock::now() + poll;
      std::vector<std::string> jobs;
      for (const Submission& submission : active) jobs.push_back(submission.job);
      auto states = queue_.tasks(jobs);
      if (!states) {
        tell_(fmt::format("slurm: {}", states.error().message()));
      } else {
        std::vector<std::size_t> again;
        for (Submission& submission : active) {
          for (std::size_t k = 0; k < submission.shares.size(); ++k) {
            std::vector<std::size_t> missing;
            for (std::size_t task : submission.shares[k]) {
              if (!reported[task]) missing.push_back(task);
            }
            if (missing.empty()) continue;
            const auto seen = std::find_if(states->begin(), states->end(), [&](const ArrayTaskState& t) {
              return t.job == submission.job && t.index == k;
            });
            if (seen != states->end() && slurm_state_active(seen->state)) continue;
            if (!submission.ended[k]) {
              submission.ended[k] = Clock::now();
              submission.end_state[k] = seen != states->end() ? seen->state : std::string(kGoneFromQueue);
              continue;
            }
            if (Clock::now() - *submission.ended[k] < kVisibilityGrace) continue;
            std::string state = submission.end_state[k];
            if (state == kGoneFromQueue) {
              // Forgotten before it was seen ending: the kill line slurmstepd left in its output says how.
              if (auto logged = end_state_in_task_log(read_text(task_log(submission.number, std::to_string(k))))) state = *logged;
            }
            if (state == "TIMEOUT") state += fmt::format(" (its time limit, {} min)", time_limit_min());
            const std::string why =
                fmt::format("slurm task {}_{} ended {} with {} evaluation(s) unfinished", submission.job, k, state, missing.size());
            tell_(why + (std::any_of(missing.begin(), missing.end(), [&](std::size_t t) { return losses[t] < kResubmissions; })
                             ? "; resubmitting them"
                             : ""));
            lose(missing, why, again);
            submission.shares[k].clear();
          }
        }
        std::erase_if(active, [&](const Submission& submission) {
          return std::all_of(submission.shares.begin(), submission.shares.end(), [&](const auto& share) {
            return std::all_of(share.begin(), share.end(), [&](std::size_t task) { return reported[task]; });
          });
        });
        if (!again.empty()) submit_or_lose(again);
      }
    }
    if (unreported > 0) std::this_thread::sleep_for(kOutcomePoll);
  }
  return true;
}

}  // namespace gaitforge::ga
