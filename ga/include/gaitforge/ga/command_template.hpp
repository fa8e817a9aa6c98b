// The evaluation command: an argv whose strings may hold {params} {fitness} {trace} {seed}
// {workdir} and {bindir} (the run's copies of the programs beside gaitforge-evolve).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::ga {

struct CommandPlaceholders {
  std::filesystem::path params;
  std::filesystem::path fitness;
  std::filesystem::path trace;
  std::string seed;
  std::filesystem::path workdir;
  std::filesystem::path bindir;
};

// Error if `argument` holds an unknown or unclosed placeholder.
Status check_template_argument(std::string_view argument);
// True if an argument of `command` holds {`name`}.
bool uses_placeholder(const std::vector<std::string>& command, std::string_view name);
std::vector<std::string> expand_command(const std::vector<std::string>& command, const CommandPlaceholders& values);

}  // namespace gaitforge::ga
