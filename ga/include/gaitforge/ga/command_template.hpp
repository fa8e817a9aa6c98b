// The evaluation command: an argv whose strings may hold {params} {fitness} {trace} {seed}
// {workdir} and {bindir} (the folder of the running program).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "gaitforge/ga/expected.hpp"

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
std::vector<std::string> expand_command(const std::vector<std::string>& command, const CommandPlaceholders& values);

}  // namespace gaitforge::ga
