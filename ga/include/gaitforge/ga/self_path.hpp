// Where the running program lives, so sibling programs are found beside it.
#pragma once

#include <filesystem>

namespace gaitforge::ga {

std::filesystem::path own_executable_dir();

}  // namespace gaitforge::ga
