#include "slurm_cluster.hpp"

#include <stdlib.h>

#include <cstdlib>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace gaitforge::ga::test {
namespace {

std::string g_problem = "the cluster was not started";

class SlurmClusterEnvironment final : public ::testing::Environment {
 public:
  void SetUp() override {
    const std::string script = std::string(GAITFORGE_SOURCE_DIR) + "/tools/slurm-cluster.sh";
    cluster_ = scratch_.path() / "cluster";
    const ProgramRun start = run_program({"bash", script, "start", cluster_.string()}, scratch_.path(), 60);
    const std::string marker = "export SLURM_CONF=";
    const std::size_t at = start.output.find(marker);
    if (!start.exit.success() || at == std::string::npos) {
      g_problem = "tools/slurm-cluster.sh start failed (" + start.exit.describe() + "): " + start.output;
      return;
    }
    std::string conf = start.output.substr(at + marker.size());
    conf = conf.substr(0, conf.find('\n'));
    ::setenv("SLURM_CONF", conf.c_str(), 1);
    g_problem.clear();
  }

  void TearDown() override {
    if (!std::filesystem::exists(cluster_)) return;
    const std::string script = std::string(GAITFORGE_SOURCE_DIR) + "/tools/slurm-cluster.sh";
    run_program({"bash", script, "stop", cluster_.string()}, scratch_.path(), 60);
  }

 private:
  TempDir scratch_;
  std::filesystem::path cluster_;
};

[[maybe_unused]] ::testing::Environment* const g_environment = ::testing::AddGlobalTestEnvironment(new SlurmClusterEnvironment);

}  // namespace

const std::string& slurm_cluster_problem() { return g_problem; }

bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

}  // namespace gaitforge::ga::test
