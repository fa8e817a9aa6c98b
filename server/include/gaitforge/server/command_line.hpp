// The gaitforge-server command line, in rcssserver3d's conventions (--agent-port,
// --server-port) plus what a headless, scripted server needs.
#pragma once

#include <string>
#include <variant>

#include "gaitforge/server/settings.hpp"

namespace gaitforge::server {

// --help, --version or a bad flag: print `text` (on stdout for exit code 0, stderr otherwise)
// and exit with `exit_code`.
struct EarlyExit {
  int exit_code = 0;
  std::string text;
};

// Parses argv (and the --config file it names) into Settings.
std::variant<Settings, EarlyExit> parse_command_line(int argc, const char* const* argv);

}  // namespace gaitforge::server
