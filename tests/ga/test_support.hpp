// Shared by the ga tests that run programs: temporary folders, running a program to its end,
// reading files, and telling whether a process is still alive.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "gaitforge/ga/process.hpp"

namespace gaitforge::ga::test {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct ProgramRun {
  ExitStatus exit;
  bool timed_out = false;
  std::string output;  // stdout and stderr
};

// Runs `argv` to its end (killed after `timeout_s`), its output collected in `scratch`.
ProgramRun run_program(const std::vector<std::string>& argv, const std::filesystem::path& scratch, double timeout_s);

std::string read_text(const std::filesystem::path& file);
void write_text(const std::filesystem::path& file, const std::string& text);
std::vector<std::string> read_lines(const std::filesystem::path& file);

// Alive and not a zombie.
bool process_alive(pid_t pid);
// Every pid listed (one a line) in files named `name` below `root`.
std::vector<pid_t> pids_below(const std::filesystem::path& root, const std::string& name);
// The pids still alive after waiting up to `timeout_s` for them to go.
std::vector<pid_t> survivors(const std::vector<pid_t>& pids, double timeout_s);

}  // namespace gaitforge::ga::test
