#include "test_support.hpp"

#include <stdlib.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

namespace gaitforge::ga::test {

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "gaitforge-ga-test-XXXXXX").string();
  path_ = ::mkdtemp(pattern.data());
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

ProgramRun run_program(const std::vector<std::string>& argv, const std::filesystem::path& scratch, double timeout_s) {
  const std::filesystem::path output = scratch / "program-output.txt";
  std::filesystem::remove(output);
  ProgramRun run;
  auto child = ChildProcess::spawn({argv, {}, output, false, true});
  if (!child) {
    run.exit.code = 127;
    run.output = child.error().message();
    return run;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    if (auto exit = child->poll()) {
      run.exit = *exit;
      break;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      run.timed_out = true;
      run.exit = child->kill();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  run.output = read_text(output);
  return run;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

std::vector<std::string> read_lines(const std::filesystem::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool process_alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return false;
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  // The state follows the parenthesised command name.
  const std::size_t close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z';
}

std::vector<pid_t> pids_below(const std::filesystem::path& root, const std::string& name) {
  std::vector<pid_t> pids;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().filename() != name) continue;
    for (const std::string& line : read_lines(entry.path())) {
      if (!line.empty()) pids.push_back(static_cast<pid_t>(std::stol(line)));
    }
  }
  return pids;
}

std::vector<pid_t> survivors(const std::vector<pid_t>& pids, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::vector<pid_t> alive;
  do {
    alive.clear();
    for (pid_t pid : pids) {
      if (process_alive(pid)) alive.push_back(pid);
    }
    if (alive.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } while (std::chrono::steady_clock::now() < deadline);
  return alive;
}

}  // namespace gaitforge::ga::test
