#include "gaitforge/ga/program_copies.hpp"

#include <array>
#include <string_view>
#include <system_error>

namespace gaitforge::ga {
namespace {

// Everything the default evaluation command and the Slurm executor run: the trial starts the
// server and the agent beside itself.
constexpr std::array<std::string_view, 4> kPrograms{"gaitforge-trial", "gaitforge-server", "gaitforge-agent",
                                                    "gaitforge-slurm-worker"};

}  // namespace

Expected<ProgramCopies> copy_programs(const std::filesystem::path& from, const std::filesystem::path& to) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::is_directory(to, error)) return ProgramCopies{to, "programs: the run's own copies in " + to.string()};
  // Filled beside and renamed into place, so an interrupted copy is taken again on resume.
  const fs::path partial = to.string() + ".partial";
  fs::remove_all(partial, error);
  fs::create_directories(partial, error);
  if (error) return Error{"cannot create " + partial.string() + ": " + error.message()};
  std::string copied;
  for (const std::string_view name : kPrograms) {
    const fs::path original = from / name;
    if (!fs::exists(original, error)) continue;
    if (!fs::copy_file(original, partial / name, error)) {
      return Error{"cannot copy " + original.string() + " into " + partial.string() + ": " + error.message()};
    }
    copied += (copied.empty() ? "" : ", ") + std::string(name);
  }
  fs::rename(partial, to, error);
  if (error) return Error{"cannot rename " + partial.string() + " to " + to.string() + ": " + error.message()};
  return ProgramCopies{to, "programs: " + (copied.empty() ? std::string("none") : copied) + " copied from " + from.string() +
                               " to " + to.string()};
}

}  // namespace gaitforge::ga
