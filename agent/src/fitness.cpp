#include "gaitforge/agent/fitness.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <system_error>

#include <unistd.h>

#include <fmt/format.h>

namespace gaitforge::agent {

void OscillationMeter::add_deg_s(const Eigen::Vector3d& gyro_deg_s) {
  const Eigen::Vector3d sample = gyro_deg_s * (std::numbers::pi / 180.0);
  ++count_;
  const Eigen::Vector3d delta = sample - mean_rad_s_;
  mean_rad_s_ += delta / static_cast<double>(count_);
  squared_deviation_sum_ += delta.cwiseProduct(sample - mean_rad_s_);
}

double OscillationMeter::theta_rad_s() const {
  if (count_ == 0) return 0.0;
  return std::sqrt(squared_deviation_sum_.sum()) / static_cast<double>(count_);
}

bool is_tilted_over(const Eigen::Vector3d& torso_up_axis) {
  const double norm = torso_up_axis.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return true;
  return torso_up_axis.z() / norm < std::cos(kFallTiltDeg * std::numbers::pi / 180.0);
}

bool has_fallen(const Eigen::Vector3d& torso_up_axis, double torso_height_m) {
  return is_tilted_over(torso_up_axis) || !(torso_height_m >= kFallHeightM);
}

namespace {

struct NamedKind {
  std::string_view name;
  FitnessKind kind;
};

constexpr std::array kFitnessKinds{NamedKind{"walk", FitnessKind::walk}, NamedKind{"turn", FitnessKind::turn},
                                   NamedKind{"getup", FitnessKind::getup}};

}  // namespace

std::optional<FitnessKind> fitness_kind_by_name(std::string_view name) {
  const auto found = std::find_if(kFitnessKinds.begin(), kFitnessKinds.end(), [&](const NamedKind& k) { return k.name == name; });
  if (found == kFitnessKinds.end()) return std::nullopt;
  return found->kind;
}

std::string fitness_kind_names() {
  std::string names;
  for (const NamedKind& kind : kFitnessKinds) names += (names.empty() ? "" : ", ") + std::string(kind.name);
  return names;
}

double walk_fitness(const TrialOutcome& outcome, const FitnessSettings& settings, double fall_penalty) {
  double fitness = paper_fitness(outcome.d_ball_m, outcome.theta_rad_s, outcome.fell, fall_penalty) +
                   settings.heading_drift_weight_per_rad * outcome.heading_drift_max_deg * (std::numbers::pi / 180.0) +
                   settings.lateral_deviation_weight_per_m * outcome.lateral_deviation_m;
  // Only a weight given adds the term, so a trial without a margin (no ground truth) stays scored.
  if (settings.support_margin_weight_per_m > 0.0 && !std::isnan(outcome.support_margin_min_m)) {
    fitness += settings.support_margin_weight_per_m * std::max(0.0, -outcome.support_margin_min_m);
  }
  return fitness;
}

double turn_fitness(const TrialOutcome& outcome, const FitnessSettings& settings, double fall_penalty) {
  const double toward_deg_s = settings.turn_direction == TurnDirection::left ? outcome.turn_rate_deg_s : -outcome.turn_rate_deg_s;
  return -toward_deg_s * (std::numbers::pi / 180.0) + settings.position_drift_weight_per_m * outcome.position_drift_max_m +
         (outcome.fell ? fall_penalty : 0.0);
}

double getup_fitness(const GetupOutcome& getup, double fall_penalty) {
  if (getup.got_up) return getup.getup_time_s;
  return getup.limit_s + fall_penalty * (1.0 - 0.5 * (getup.uprightness_max + getup.uprightness_end));
}

double trial_fitness(const TrialOutcome& outcome, const FitnessSettings& settings, double fall_penalty) {
  switch (settings.kind) {
    case FitnessKind::getup:
      return outcome.getup ? getup_fitness(*outcome.getup, fall_penalty) : std::numeric_limits<double>::quiet_NaN();
    case FitnessKind::walk:
      return walk_fitness(outcome, settings, fall_penalty);
    case FitnessKind::turn:
      return turn_fitness(outcome, settings, fall_penalty);
  }
  return walk_fitness(outcome, settings, fall_penalty);
}

double paper_fitness(double d_ball_m, double theta_rad_s, bool fell, double fall_penalty) {
  return d_ball_m + theta_rad_s + (fell ? fall_penalty : 0.0);
}

Status write_fitness_file(const std::filesystem::path& path, const TrialOutcome& outcome) {
  std::filesystem::path temporary = path;
  temporary += fmt::format(".tmp{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return Error{fmt::format("{}: cannot write the fitness file", temporary.string())};
    out << fmt::format(
        "# gaitforge-agent trial result. Kind walk: fitness = d_ball_m + theta_rad_s (+ fall_penalty if\n"
        "# fell) (+ the [fitness] weights times heading_drift_max_deg in rad, lateral_deviation_m and\n"
        "# how far the ZMP left the support polygon, max(0, -support_margin_min_m)). Kind turn:\n"
        "# fitness = -turn_rate toward the commanded side in rad/s + weight x position_drift_max_m\n"
        "# (+ fall_penalty if fell)\n"
        "fitness = {:.17g}\n"
        "d_ball_m = {:.17g}\n"
        "theta_rad_s = {:.17g}\n"
        "fell = {}\n"
        "fell_at_s = {:.17g}\n"
        "distance_m = {:.17g}\n"
        "speed_m_s = {:.17g}\n"
        "sim_time_s = {:.17g}\n"
        "forward_m = {:.17g}\n"
        "forward_speed_m_s = {:.17g}\n"
        "heading_drift_deg = {:.17g}\n"
        "heading_drift_max_deg = {:.17g}\n"
        "lateral_deviation_m = {:.17g}\n"
        "support_margin_min_m = {:.17g}\n"
        "position_drift_max_m = {:.17g}\n"
        "turn_rate_deg_s = {:.17g}\n",
        outcome.fitness, outcome.d_ball_m, outcome.theta_rad_s, outcome.fell ? "true" : "false",
        outcome.fell_at_s, outcome.distance_m, outcome.speed_m_s, outcome.sim_time_s, outcome.forward_m,
        outcome.forward_speed_m_s, outcome.heading_drift_deg, outcome.heading_drift_max_deg, outcome.lateral_deviation_m,
        outcome.support_margin_min_m, outcome.position_drift_max_m, outcome.turn_rate_deg_s);
    if (const std::optional<GetupOutcome>& getup = outcome.getup) {
      out << fmt::format(
          "# Kind getup: fitness = getup_time_s if got_up, else getup_limit_s + fall_penalty x (1 - the mean of\n"
          "# uprightness_max and uprightness_end)\n"
          "got_up = {}\n"
          "getup_time_s = {:.17g}\n"
          "getup_limit_s = {:.17g}\n"
          "lying_side = \"{}\"\n"
          "lay_still = {}\n"
          "getup_started_at_s = {:.17g}\n"
          "uprightness_max = {:.17g}\n"
          "uprightness_end = {:.17g}\n",
          getup->got_up ? "true" : "false", getup->getup_time_s, getup->limit_s, to_string(getup->lying),
          getup->lay_still ? "true" : "false", getup->getup_started_s, getup->uprightness_max, getup->uprightness_end);
    }
    out.flush();
    if (!out) return Error{fmt::format("{}: write failed", temporary.string())};
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    return Error{fmt::format("{}: cannot rename the fitness file into place: {}", path.string(), error.message())};
  }
  return success();
}

}  // namespace gaitforge::agent
