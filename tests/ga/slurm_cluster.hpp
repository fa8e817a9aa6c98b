// The one-node Slurm cluster of the ga_slurm tests: started once per test program, by the first
// test that asks, with tools/slurm-cluster.sh in a temporary folder (SLURM_CONF set for everything
// the tests run), stopped at the end. Where it cannot start, a test skips with the reason, or fails under CI=true.
#pragma once

#include <string>

namespace gaitforge::ga::test {

// Empty when the cluster is up, else why not.
const std::string& slurm_cluster_problem();
bool running_in_ci();

}  // namespace gaitforge::ga::test

#define GA_REQUIRE_SLURM_CLUSTER()                                                                       \
  do {                                                                                                   \
    if (!::gaitforge::ga::test::slurm_cluster_problem().empty()) {                                       \
      if (::gaitforge::ga::test::running_in_ci()) FAIL() << ::gaitforge::ga::test::slurm_cluster_problem(); \
      GTEST_SKIP() << "no Slurm cluster: " << ::gaitforge::ga::test::slurm_cluster_problem();            \
    }                                                                                                    \
  } while (false)
