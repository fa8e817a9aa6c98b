#include "gaitforge/paths/installed_files.hpp"

namespace gaitforge::paths {

std::filesystem::path own_executable_dir() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::current_path() : self.parent_path();
}

std::filesystem::path installed_data_dir() {
  // The install rules' bin -> share/gaitforge step (CMakeLists.txt), e.g. "../share/gaitforge".
  return (own_executable_dir() / GAITFORGE_DATA_DIR_FROM_BIN).lexically_normal();
}

std::filesystem::path find_data_file(const std::filesystem::path& given) {
  std::error_code error;
  if (given.empty() || given.is_absolute() || std::filesystem::exists(given, error)) return given;
  const std::filesystem::path installed = installed_data_dir() / given;
  return std::filesystem::exists(installed, error) ? installed : given;
}

}  // namespace gaitforge::paths
