// tools/plot_fitness.py draws the paper's Fig. 3 from a run folder; tools/plot_best_so_far.py
// draws best-so-far curves of several runs.
#include <gtest/gtest.h>

#include "sphere_run.hpp"

namespace gaitforge::ga {
namespace {

using namespace test;

TEST(ga_plot, DrawsBestAndMeanPerGenerationAsPng) {
  TempDir dir;
  if (!run_program({"/usr/bin/python3", "-c", "import matplotlib"}, dir.path(), 30).exit.success()) {
    GTEST_SKIP() << "/usr/bin/python3 has no matplotlib";
  }
  SphereRun setup;
  setup.generations = 3;
  const auto run = dir.path() / "run";
  ASSERT_TRUE(run_program(evolve_command(write_sphere_config(dir.path(), setup), run, 2), dir.path(), 60).exit.success());
  const ProgramRun plot =
      run_program({"/usr/bin/python3", std::string(GAITFORGE_SOURCE_DIR) + "/tools/plot_fitness.py", run.string()}, dir.path(), 60);
  ASSERT_TRUE(plot.exit.success()) << plot.output;
  const std::string png = read_text(run / "fitness.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));

  const ProgramRun empty = run_program({"/usr/bin/python3", std::string(GAITFORGE_SOURCE_DIR) + "/tools/plot_fitness.py",
                                        dir.path().string()},
                                       dir.path(), 60);
  EXPECT_NE(empty.exit.code, 0);
  EXPECT_NE(empty.output.find("generations.csv"), std::string::npos) << empty.output;
}

TEST(ga_plot, DrawsBestSoFarOfSeveralRunsPerLabel) {
  TempDir dir;
  if (!run_program({"/usr/bin/python3", "-c", "import matplotlib"}, dir.path(), 30).exit.success()) {
    GTEST_SKIP() << "/usr/bin/python3 has no matplotlib";
  }
  std::vector<std::string> command{"/usr/bin/python3", std::string(GAITFORGE_SOURCE_DIR) + "/tools/plot_best_so_far.py", "--out",
                                   (dir.path() / "best.png").string()};
  for (std::uint64_t seed : {3, 4}) {
    SphereRun setup;
    setup.generations = 3;
    setup.seed = seed;
    const auto run = dir.path() / ("run" + std::to_string(seed));
    const auto config_dir = dir.path() / ("config" + std::to_string(seed));
    std::filesystem::create_directories(config_dir);
    ASSERT_TRUE(run_program(evolve_command(write_sphere_config(config_dir, setup), run, 2), dir.path(), 60).exit.success());
    command.insert(command.end(), {"--run", "sphere=" + run.string()});
  }
  const ProgramRun plot = run_program(command, dir.path(), 60);
  ASSERT_TRUE(plot.exit.success()) << plot.output;
  EXPECT_EQ(read_text(dir.path() / "best.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_NE(plot.output.find("| sphere | run3 | "), std::string::npos) << plot.output;
  EXPECT_NE(plot.output.find("| sphere | run4 | "), std::string::npos) << plot.output;

  const ProgramRun bad = run_program({"/usr/bin/python3", std::string(GAITFORGE_SOURCE_DIR) + "/tools/plot_best_so_far.py", "--out",
                                      (dir.path() / "x.png").string(), "--run", dir.path().string()},
                                     dir.path(), 60);
  EXPECT_NE(bad.exit.code, 0);
  EXPECT_NE(bad.output.find("give LABEL=RUN_DIR"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace gaitforge::ga
