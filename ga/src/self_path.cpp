#include "gaitforge/ga/self_path.hpp"

namespace gaitforge::ga {

std::filesystem::path own_executable_dir() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::current_path() : self.parent_path();
}

}  // namespace gaitforge::ga
