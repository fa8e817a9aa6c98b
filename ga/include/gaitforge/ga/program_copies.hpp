// The programs a run evaluates with, copied into its folder when it starts (ga/README.md "Run
// folder"), so that rebuilding, replacing or deleting the originals during the run changes
// nothing: `{bindir}` and the Slurm worker name the copies.
#pragma once

#include <filesystem>
#include <string>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::ga {

struct ProgramCopies {
  std::filesystem::path bindir;  // where the evaluations' programs are now
  std::string description;       // for the run's log
};

// gaitforge-trial, -server, -agent and -slurm-worker, those of them that are in `from`, copied
// into `to` (created as a whole: a copy cut short leaves no `to`). A `to` that exists already
// (a resumed run) is kept as it is: the whole run evaluates with one set of programs.
Expected<ProgramCopies> copy_programs(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace gaitforge::ga
