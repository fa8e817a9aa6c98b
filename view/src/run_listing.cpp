#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "gaitforge/view/trial_overlay.hpp"

namespace gaitforge::view {

namespace {

// generations.csv: generation,best,...; a row that does not read is left out (a cut last line).
std::map<std::size_t, double> best_by_generation(const std::filesystem::path& file) {
  std::map<std::size_t, double> best;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const std::size_t first = line.find(',');
    const std::size_t second = line.find(',', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    std::size_t generation = 0;
    double value = 0;
    const char* text = line.data();
    if (std::from_chars(text, text + first, generation).ec != std::errc{}) continue;
    if (std::from_chars(text + first + 1, text + second, value).ec != std::errc{}) continue;
    best[generation] = value;
  }
  return best;
}

}  // namespace

std::filesystem::path generation_dir(const std::filesystem::path& run_dir, std::size_t generation) {
  return run_dir / fmt::format("gen-{:03}", generation);
}

Expected<RunListing> list_run(const std::filesystem::path& dir) {
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) return Error{fmt::format("{}: not a run folder", dir.string())};
  const auto best = best_by_generation(dir / "generations.csv");
  RunListing listing{dir, {}};
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    std::size_t generation = 0;
    if (!name.starts_with("gen-") || !entry.is_directory()) continue;
    const auto [end, parsed] = std::from_chars(name.data() + 4, name.data() + name.size(), generation);
    if (parsed != std::errc{} || end != name.data() + name.size()) continue;
    RunGeneration g{generation, std::nullopt, std::filesystem::exists(entry.path() / kBestLogName)};
    if (const auto it = best.find(generation); it != best.end()) g.best_fitness = it->second;
    listing.generations.push_back(g);
  }
  if (error) return Error{fmt::format("{}: {}", dir.string(), error.message())};
  if (listing.generations.empty()) return Error{fmt::format("{}: no gen-NNN folders, not a gaitforge-evolve run", dir.string())};
  std::sort(listing.generations.begin(), listing.generations.end(),
            [](const RunGeneration& a, const RunGeneration& b) { return a.generation < b.generation; });
  return listing;
}

}  // namespace gaitforge::view
