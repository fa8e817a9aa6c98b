#include "fixture_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace gaitforge::protocol::testing {

namespace {
std::vector<std::string> names_matching(bool sent) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(GAITFORGE_FIXTURES_DIR)) {
    const std::string name = entry.path().filename().string();
    if (!name.ends_with(".txt")) continue;
    const bool is_sent = name.find(".sent") != std::string::npos;
    const bool is_other = name.starts_with("monitor.txt") || name.find("monitor_sent") != std::string::npos;
    if (is_other) continue;
    if (is_sent == sent) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}
}  // namespace

std::vector<std::string> fixture_lines(std::string_view name) {
  const std::filesystem::path path = std::filesystem::path(GAITFORGE_FIXTURES_DIR) / name;
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "missing fixture " << path;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> percept_fixture_names() { return names_matching(false); }
std::vector<std::string> sent_fixture_names() { return names_matching(true); }

}  // namespace gaitforge::protocol::testing
