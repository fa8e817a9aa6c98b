#include "slurm_cluster.hpp"

#include <stdlib.h>

#include <cstdlib>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace gaitforge::ga::test {
namespace {

// Started by the first test that needs it, so the tests of plain files cost no cluster.
class SlurmClusterEnvironment final : public ::testing::Environment {
 public:
  const std::string& problem() {
    if (!tried_) start();
    tried_ = true;
    return problem_;
  }

  void TearDown() override {
    if (!std::filesystem::exists(cluster_)) return;
    const std::string script = std::string(GAITFORGE_SOURCE_DIR) + "/tools/slurm-cluster.sh";
    run_program({"bash", script, "stop", cluster_.string()}, scratch_.path(), 60);
  }

 private:
  void start() {
    const std::string script = std::string(GAITFORGE_SOURCE_DIR) + "/tools/slurm-cluster.sh";
    cluster_ = scratch_.path() / "cluster";
    const ProgramRun started = run_program({"bash", script, "start", cluster_.string()}, scratch_.path(), 60);
    const std::string marker = "export SLURM_CONF=";
    const std::size_t at = started.output.find(marker);
    if (!started.exit.success() || at == std::string::npos) {
      problem_ = "tools/slurm-cluster.sh start failed (" + started.exit.describe() + "): " + started.output;
      return;
    }
    std::string conf = started.output.substr(at + marker.size());
    conf = conf.substr(0, conf.find('\n'));
    ::setenv("SLURM_CONF", conf.c_str(), 1);
  }

  bool tried_ = false;
  std::string problem_;
  TempDir scratch_;
  std::filesystem::path cluster_;
};

SlurmClusterEnvironment* const g_cluster =
    static_cast<SlurmClusterEnvironment*>(::testing::AddGlobalTestEnvironment(new SlurmClusterEnvironment));

}  // namespace

const std::string& slurm_cluster_problem() { return g_cluster->problem(); }

bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

}  // namespace gaitforge::ga::test
