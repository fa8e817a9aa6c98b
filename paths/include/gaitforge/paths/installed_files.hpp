// Where a program finds its siblings and gaitforge's own files: beside it in bin/ when built,
// and in share/gaitforge/ (configs/, tools/) of the prefix it was installed into.
#pragma once

#include <filesystem>

namespace gaitforge::paths {

// The folder of the running program (/proc/self/exe), or the working directory if unknown.
std::filesystem::path own_executable_dir();

// share/gaitforge of the installation the running program belongs to, found relative to its
// folder (so a prefix moved as a whole still works); it need not exist, e.g. in a build tree.
std::filesystem::path installed_data_dir();

// A file the user named, such as configs/ga/paper.toml: as given when it exists or is absolute,
// else the same relative path under installed_data_dir() when there is one, else as given (the
// caller's own error then names it).
std::filesystem::path find_data_file(const std::filesystem::path& given);

}  // namespace gaitforge::paths
