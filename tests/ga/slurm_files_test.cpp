// The Slurm executor's pieces that need no cluster: the [slurm] config table, squeue lines, the
// manifest and outcome files between coordinator and worker.
#include <gtest/gtest.h>

#include "gaitforge/ga/config.hpp"
#include "gaitforge/ga/slurm_manifest.hpp"
#include "gaitforge/ga/slurm_queue.hpp"
#include "test_support.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;

constexpr const char* kMinimal = "[genes]\nx1 = [0.0, 1.0]\n[trial]\nlength_s = 1.0\n";

TEST(ga_slurm_config, ReadsTheSlurmTable) {
  const std::string text = std::string(kMinimal) +
                           "[slurm]\npartition = \"short\"\ntime_limit_min = 7\ncpus_per_task = 2\nevaluations_per_task = 12\n"
                           "sbatch_options = [\"--account=lab\", \"--qos=fast\"]\npoll_s = 0.25\n";
  auto config = parse_run_config(text, "run.toml");
  ASSERT_TRUE(config.ok()) << config.error().message();
  EXPECT_EQ(config->slurm.partition, "short");
  EXPECT_EQ(config->slurm.time_limit_min, 7u);
  EXPECT_EQ(config->slurm.cpus_per_task, 2u);
  EXPECT_EQ(config->slurm.evaluations_per_task, 12u);
  EXPECT_EQ(config->slurm.sbatch_options, (std::vector<std::string>{"--account=lab", "--qos=fast"}));
  EXPECT_DOUBLE_EQ(config->slurm.poll_s, 0.25);
}

TEST(ga_slurm_config, NamesTheFileLineAndKeyOfABadEntry) {
  auto unknown = parse_run_config(std::string(kMinimal) + "[slurm]\nnodes = 3\n", "run.toml");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().message(), "run.toml:6:1: key 'slurm.nodes': unknown key");
  auto zero = parse_run_config(std::string(kMinimal) + "[slurm]\nevaluations_per_task = 0\n", "run.toml");
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error().message().find("run.toml:6:24: key 'slurm.evaluations_per_task': must be within [1,"), std::string::npos)
      << zero.error().message();
  auto options = parse_run_config(std::string(kMinimal) + "[slurm]\nsbatch_options = \"--account=lab\"\n", "run.toml");
  ASSERT_FALSE(options.ok());
  EXPECT_NE(options.error().message().find("key 'slurm.sbatch_options': must be an array of strings"), std::string::npos)
      << options.error().message();
}

TEST(ga_slurm_queue, ReadsSqueueLinesAndTellsActiveStates) {
  const auto running = parse_squeue_line("1234_7|RUNNING");
  ASSERT_TRUE(running);
  EXPECT_EQ(running->job, "1234");
  EXPECT_EQ(running->index, 7u);
  EXPECT_EQ(running->state, "RUNNING");
  EXPECT_FALSE(parse_squeue_line("1234_[3-9]|PENDING")) << "an unsplit remainder names no task";
  EXPECT_FALSE(parse_squeue_line("1234|RUNNING"));
  EXPECT_FALSE(parse_squeue_line("garbage"));
  for (const char* state : {"PENDING", "RUNNING", "COMPLETING", "CONFIGURING", "SUSPENDED"}) EXPECT_TRUE(slurm_state_active(state)) << state;
  for (const char* state : {"COMPLETED", "CANCELLED", "FAILED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "PREEMPTED", ""}) {
    EXPECT_FALSE(slurm_state_active(state)) << state;
  }
}

TEST(ga_slurm_queue, ReadsHowATaskEndedFromItsLog) {
  const std::string start = "gaitforge-slurm-worker: task 0 of m.toml: 4 evaluation(s), 1 at once\n";
  EXPECT_EQ(end_state_in_task_log(start + "slurmstepd-vm: error: *** JOB 2 ON vm CANCELLED AT 2026-12-13T06:54:55 DUE TO TIME LIMIT ***\n"),
            "TIMEOUT");
  EXPECT_EQ(end_state_in_task_log(start + "slurmstepd: error: *** JOB 7 ON node3 CANCELLED AT 2026-12-13T06:54:55 ***\n"), "CANCELLED");
  EXPECT_EQ(end_state_in_task_log(start + "slurmstepd: error: *** JOB 7 ON node3 CANCELLED AT 2026-12-13T06:54:55 DUE TO TIME LIMIT ***"),
            "TIMEOUT") << "a last line without its newline";
  EXPECT_FALSE(end_state_in_task_log(start));
  EXPECT_FALSE(end_state_in_task_log(""));
}

TEST(ga_slurm_files, ManifestRoundTripsAndSharesTheEvaluations) {
  TempDir dir;
  SlurmManifest manifest{{2, 0.5, 1}, 3, {}};
  for (int i = 0; i < 7; ++i) {
    const auto workdir = dir.path() / ("ind-" + std::to_string(i));
    manifest.evaluations.push_back({{"/bin/sh", "-c", "echo \"it's\" \\ {x} > f", "ünï"}, workdir, workdir / "fitness.toml", workdir / "log.txt"});
  }
  write_text(dir.path() / "m.toml", manifest_text(manifest));
  auto read = load_manifest(dir.path() / "m.toml");
  ASSERT_TRUE(read.ok()) << read.error().message();
  EXPECT_EQ(read->policy.workers, 2u);
  EXPECT_EQ(read->policy.timeout_s, 0.5);
  EXPECT_EQ(read->policy.retries, 1);
  ASSERT_EQ(read->evaluations.size(), 7u);
  EXPECT_EQ(read->evaluations[6].argv, manifest.evaluations[6].argv);
  EXPECT_EQ(read->evaluations[6].fitness_file, manifest.evaluations[6].fitness_file);
  EXPECT_EQ(share_of(*read, 0).size(), 3u);
  EXPECT_EQ(share_of(*read, 2).size(), 1u);
  EXPECT_EQ(share_of(*read, 2)[0].workdir, manifest.evaluations[6].workdir);
  EXPECT_TRUE(share_of(*read, 3).empty());
  write_text(dir.path() / "bad.toml", "workers = 0\n");
  EXPECT_FALSE(load_manifest(dir.path() / "bad.toml").ok());
}

TEST(ga_slurm_files, OutcomesKeepEveryBitOfTheFitness) {
  TempDir dir;
  const auto file = dir.path() / "outcome.toml";
  EXPECT_FALSE(*read_outcome(file)) << "absent: not finished yet";
  const double fitness = 0.1 + 0.2;  // not the shortest decimal of anything simple
  ASSERT_TRUE(write_outcome(file, {fitness, 2, {}}).ok());
  auto ok = read_outcome(file);
  ASSERT_TRUE(ok.ok() && *ok);
  EXPECT_EQ((*ok)->fitness, fitness);
  EXPECT_EQ((*ok)->attempts, 2);
  ASSERT_TRUE(write_outcome(file, {std::nullopt, 2, "timed out after 0.5 s: \"stuck\""}).ok());
  auto failed = read_outcome(file);
  ASSERT_TRUE(failed.ok() && *failed);
  EXPECT_FALSE((*failed)->fitness);
  EXPECT_EQ((*failed)->failure, "timed out after 0.5 s: \"stuck\"");
  write_text(file, "status = \"ok\"\nattempts = 1\n");
  EXPECT_FALSE(read_outcome(file).ok()) << "ok without a fitness";
}

}  // namespace
}  // namespace gaitforge::ga
