#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <string_view>
#include <unordered_map>

#include <fmt/format.h>

#include "gaitforge/view/trial_overlay.hpp"

namespace gaitforge::view {

namespace {

constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

// The columns the overlay reads; required ones must be in the header.
struct Column {
  const char* name;
  bool required;
  double TraceSample::* scalar = nullptr;
  double* (*element)(TraceSample&) = nullptr;
};

template <auto Member, std::size_t Index>
double* element_of(TraceSample& sample) {
  return &(sample.*Member)[Index];
}

const std::vector<Column>& columns() {
  static const std::vector<Column> list = {
      {"gt_time_s", true, &TraceSample::time_s},
      {"torso_heading_deg", true, &TraceSample::heading_deg},
      {"com_x_m", true, nullptr, element_of<&TraceSample::com_m, 0>},
      {"com_y_m", true, nullptr, element_of<&TraceSample::com_m, 1>},
      {"com_z_m", true, nullptr, element_of<&TraceSample::com_m, 2>},
      {"lfoot_x_m", true, nullptr, element_of<&TraceSample::lfoot_m, 0>},
      {"lfoot_y_m", true, nullptr, element_of<&TraceSample::lfoot_m, 1>},
      {"lfoot_z_m", true, nullptr, element_of<&TraceSample::lfoot_m, 2>},
      {"rfoot_x_m", true, nullptr, element_of<&TraceSample::rfoot_m, 0>},
      {"rfoot_y_m", true, nullptr, element_of<&TraceSample::rfoot_m, 1>},
      {"rfoot_z_m", true, nullptr, element_of<&TraceSample::rfoot_m, 2>},
      {"cop_x_m", false, nullptr, element_of<&TraceSample::cop_m, 0>},
      {"cop_y_m", false, nullptr, element_of<&TraceSample::cop_m, 1>},
      {"zmp_x_m", false, nullptr, element_of<&TraceSample::zmp_m, 0>},
      {"zmp_y_m", false, nullptr, element_of<&TraceSample::zmp_m, 1>},
      {"support_margin_m", false, &TraceSample::support_margin_m},
      {"lfoot_yaw_deg", false, &TraceSample::lfoot_yaw_deg},
      {"rfoot_yaw_deg", false, &TraceSample::rfoot_yaw_deg},
      {"lfoot_force_n", false, &TraceSample::lfoot_force_n},
      {"rfoot_force_n", false, &TraceSample::rfoot_force_n},
  };
  return list;
}

double* field_of(const Column& column, TraceSample& sample) {
  return column.scalar != nullptr ? &(sample.*column.scalar) : column.element(sample);
}

bool known(double value) { return !std::isnan(value); }

}  // namespace

Expected<TrialTrace> read_trial_trace(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{fmt::format("{}: cannot read the trace", path.string())};
  std::string line;
  if (!std::getline(in, line)) return Error{fmt::format("{}: empty, not a trace (no header line)", path.string())};
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::unordered_map<std::string_view, std::size_t> index;
  const std::string header = line;
  const auto names = split_cells(header);
  for (std::size_t i = 0; i < names.size(); ++i) index.emplace(names[i], i);

  TrialTrace trace;
  trace.path = path.string();
  std::vector<std::pair<const Column*, std::size_t>> read;  // column, cell index
  for (const Column& column : columns()) {
    const auto it = index.find(column.name);
    if (it == index.end()) {
      if (column.required) return Error{fmt::format("{}: line 1: no column {} (not an agent trace?)", trace.path, column.name)};
      continue;
    }
    read.emplace_back(&column, it->second);
  }
  auto has = [&](std::string_view name) { return index.contains(name); };
  trace.has_cop = has("cop_x_m") && has("cop_y_m");
  trace.has_zmp = has("zmp_x_m") && has("zmp_y_m");
  trace.has_support_margin = has("support_margin_m");
  trace.has_foot_yaw = has("lfoot_yaw_deg") && has("rfoot_yaw_deg");
  trace.has_foot_force = has("lfoot_force_n") && has("rfoot_force_n");

  const auto phase = index.find("phase");
  bool started = phase == index.end();
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto cells = split_cells(line);
    if (cells.size() != names.size()) {
      return Error{fmt::format("{}: line {}: {} cells, the header has {}{}", trace.path, number, cells.size(),
                               names.size(), in.eof() ? " (a cut last line?)" : "")};
    }
    if (!started) {
      const std::string_view p = cells[phase->second];
      started = p == "ramp" || p == "gait";
      if (!started) continue;
    }
    TraceSample sample;
    sample.cop_m = sample.zmp_m = {kUnknown, kUnknown};
    sample.support_margin_m = sample.lfoot_yaw_deg = sample.rfoot_yaw_deg = kUnknown;
    sample.lfoot_force_n = sample.rfoot_force_n = kUnknown;
    for (const auto& [column, cell_index] : read) {
      const std::string_view cell = cells[cell_index];
      double value = kUnknown;
      if (!cell.empty()) {
        const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
        if (error != std::errc{} || end != cell.data() + cell.size() || !std::isfinite(value)) {
          return Error{fmt::format("{}: line {}: column {}: '{}' is not a number", trace.path, number, column->name,
                                   cell.substr(0, 40))};
        }
      }
      *field_of(*column, sample) = value;
    }
    // Rows before the first monitor frame (or without the robot in it) have no ground truth.
    if (!known(sample.time_s) || !known(sample.com_m[0]) || !known(sample.lfoot_m[0]) || !known(sample.rfoot_m[0])) {
      continue;
    }
    trace.samples.push_back(sample);
  }
  return trace;
}

std::vector<FootPlacement> foot_placements(const TrialTrace& trace) {
  std::vector<FootPlacement> placements;
  for (const bool left : {true, false}) {
    auto foot = [left](const TraceSample& s) { return left ? s.lfoot_m : s.rfoot_m; };
    auto force = [left](const TraceSample& s) { return left ? s.lfoot_force_n : s.rfoot_force_n; };
    auto yaw = [left, &trace](const TraceSample& s) {
      const double foot_yaw = left ? s.lfoot_yaw_deg : s.rfoot_yaw_deg;
      return trace.has_foot_yaw && known(foot_yaw) ? foot_yaw : s.heading_deg;
    };
    double lowest_m = std::numeric_limits<double>::infinity();
    for (const TraceSample& s : trace.samples) lowest_m = std::min(lowest_m, foot(s)[2]);
    auto on_ground = [&](const TraceSample& s) {
      if (trace.has_foot_force && known(force(s))) return force(s) > kContactForceN;
      return foot(s)[2] <= lowest_m + kContactHeightM;
    };
    const auto& samples = trace.samples;
    for (std::size_t i = 0; i < samples.size();) {
      if (!on_ground(samples[i])) {
        ++i;
        continue;
      }
      std::size_t end = i;
      double x = 0, y = 0, yaw_sin = 0, yaw_cos = 0;  // the mean of angles on the circle: ±180 meet
      for (; end < samples.size() && on_ground(samples[end]); ++end) {
        x += foot(samples[end])[0];
        y += foot(samples[end])[1];
        yaw_sin += std::sin(yaw(samples[end]) * kRadPerDeg);
        yaw_cos += std::cos(yaw(samples[end]) * kRadPerDeg);
      }
      const auto n = static_cast<double>(end - i);
      placements.push_back({left, samples[i].time_s, samples[end - 1].time_s, x / n, y / n,
                            std::atan2(yaw_sin, yaw_cos) / kRadPerDeg});
      i = end;
    }
  }
  std::stable_sort(placements.begin(), placements.end(),
                   [](const FootPlacement& a, const FootPlacement& b) { return a.start_s < b.start_s; });
  return placements;
}

}  // namespace gaitforge::view
