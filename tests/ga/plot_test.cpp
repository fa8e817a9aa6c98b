// tools/plot_fitness.py draws the paper's Fig. 3 from a run folder.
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

}  // namespace
}  // namespace gaitforge::ga
