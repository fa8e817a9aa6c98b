#include "gaitforge/server/config_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <variant>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

namespace gaitforge::server {
namespace {

using Target = std::variant<double*, bool*, int*, std::uint32_t*>;

struct Key {
  std::string_view name;
  Target target;
  // Integer keys only: the largest value accepted (default: what the target type holds).
  std::int64_t max_integer = std::numeric_limits<std::int64_t>::max();
};

struct Section {
  std::string_view name;
  std::vector<Key> keys;
};

std::vector<Section> sections_of(Settings& s) {
  return {
      {"noise",
       {{"vision", &s.noise.vision_noise},
        {"beam_xy_m", &s.noise.beam_noise_xy_m},
        {"beam_angle_deg", &s.noise.beam_noise_angle_deg}}},
      {"senses",
       {{"mypos", &s.senses.my_pos}, {"myorien", &s.senses.my_orien}, {"ballpos", &s.senses.ball_pos}}},
      {"rules",
       {{"referee", &s.rules.referee},
        {"self_collision_freeze", &s.rules.self_collision_freeze},
        {"self_collision_frozen_s", &s.rules.self_collision_frozen_s},
        {"self_collision_thaw_s", &s.rules.self_collision_thaw_s},
        {"half_time_s", &s.rules.half_time_s},
        {"single_half", &s.rules.single_half},
        {"goal_pause_s", &s.rules.goal_pause_s},
        {"kick_in_pause_s", &s.rules.kick_in_pause_s},
        {"drop_ball_time_s", &s.rules.drop_ball_time_s},
        {"wait_before_kick_off_s", &s.rules.wait_before_kick_off_s},
        {"automatic_kick_off", &s.rules.automatic_kick_off},
        {"start_any_field_position", &s.rules.start_any_field_position},
        {"max_robot_type_count", &s.rules.max_robot_type_count},
        {"min_robot_types_count", &s.rules.min_robot_types_count},
        {"max_sum_two_robot_types", &s.rules.max_sum_two_robot_types},
        {"report_score", &s.rules.report_score},
        {"label_messages", &s.rules.label_messages},
        {"pass_mode_duration_s", &s.rules.pass_mode_duration_s},
        {"pass_mode_min_opp_ball_dist_m", &s.rules.pass_mode_min_opp_ball_dist_m},
        {"pass_mode_max_ball_dist_m", &s.rules.pass_mode_max_ball_dist_m},
        {"pass_mode_max_ball_speed_m_s", &s.rules.pass_mode_max_ball_speed_m_s},
        {"pass_mode_retry_wait_s", &s.rules.pass_mode_retry_wait_s},
        {"pass_mode_score_wait_s", &s.rules.pass_mode_score_wait_s},
        {"use_charging", &s.rules.use_charging},
        {"charging_min_speed_m_s", &s.rules.charging_min_speed_m_s},
        {"charging_min_ball_speed_angle_deg", &s.rules.charging_min_ball_speed_angle_deg},
        {"charging_min_delta_dist_m", &s.rules.charging_min_delta_dist_m},
        {"charging_min_delta_angle_deg", &s.rules.charging_min_delta_angle_deg},
        {"charging_immunity_s", &s.rules.charging_immunity_s},
        {"charging_collision_min_s", &s.rules.charging_collision_min_s},
        {"charging_max_ball_rules_dist_m", &s.rules.charging_max_ball_rules_dist_m},
        {"charging_min_coll_ball_dist_m", &s.rules.charging_min_coll_ball_dist_m},
        {"charging_min_collision_speed_m_s", &s.rules.charging_min_collision_speed_m_s},
        {"max_touch_group_size", &s.rules.max_touch_group_size},
        {"touching_foul_beam_penalty", &s.rules.touching_foul_beam_penalty},
        {"max_players_inside_own_area", &s.rules.max_players_inside_own_area},
        {"illegal_defence_beam_penalty", &s.rules.illegal_defence_beam_penalty},
        {"not_standing_max_s", &s.rules.not_standing_max_s},
        {"goalie_not_standing_max_s", &s.rules.goalie_not_standing_max_s},
        {"ground_max_s", &s.rules.ground_max_s},
        {"goalie_ground_max_s", &s.rules.goalie_ground_max_s},
        {"foul_hold_s", &s.rules.foul_hold_s},
        // Each attempt tries more candidate places than the last: a bound keeps a move quick.
        {"max_num_safe_reposition_attempts", &s.rules.max_num_safe_reposition_attempts, 10'000}}},
      {"field",
       {{"length_m", &s.field.length_m},
        {"width_m", &s.field.width_m},
        {"height_m", &s.field.height_m},
        {"goal_width_m", &s.field.goal_width_m},
        {"goal_depth_m", &s.field.goal_depth_m},
        {"goal_height_m", &s.field.goal_height_m},
        {"penalty_length_m", &s.field.penalty_length_m},
        {"penalty_width_m", &s.field.penalty_width_m},
        {"free_kick_distance_m", &s.field.free_kick_distance_m},
        {"free_kick_move_dist_m", &s.field.free_kick_move_dist_m},
        {"goal_kick_dist_m", &s.field.goal_kick_dist_m},
        {"agent_radius_m", &s.field.agent_radius_m}}},
      {"limits",
       {{"max_frame_bytes", &s.network.max_frame_bytes},
        {"partial_frame_timeout_s", &s.network.partial_frame_timeout_s},
        {"send_stall_timeout_s", &s.network.send_stall_timeout_s},
        {"sync_timeout_s", &s.timing.sync_timeout_s}}},
  };
}

std::string where(const std::string& source, const toml::node& node) {
  return fmt::format("{}:{}", source, node.source().begin.line);
}

// Stores `node` into `key`'s target, or says why it cannot.
Status store(const toml::node& node, const Key& key) {
  return std::visit(
      [&](auto* out) -> Status {
        using T = std::remove_pointer_t<decltype(out)>;
        if constexpr (std::is_same_v<T, bool>) {
          if (!node.is_boolean()) return Error{"expected true or false"};
          *out = node.as_boolean()->get();
        } else if constexpr (std::is_same_v<T, double>) {
          if (node.is_integer()) {
            *out = static_cast<double>(node.as_integer()->get());
          } else if (node.is_floating_point()) {
            *out = node.as_floating_point()->get();
          } else {
            return Error{"expected a number"};
          }
          if (!std::isfinite(*out) || *out < 0) return Error{"expected a finite number >= 0"};
        } else {
          if (!node.is_integer()) return Error{"expected an integer"};
          const std::int64_t v = node.as_integer()->get();
          const std::int64_t max = std::min<std::int64_t>(key.max_integer, std::numeric_limits<T>::max());
          if (v < 0 || v > max) return Error{fmt::format("expected an integer in [0, {}]", max)};
          *out = static_cast<T>(v);
        }
        return success();
      },
      key.target);
}

}  // namespace

Status apply_config_text(std::string_view text, const std::string& source_name, Settings& settings) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    return Error{fmt::format("{}:{}: {}", source_name, e.source().begin.line, e.description())};
  }
  const auto sections = sections_of(settings);
  for (const auto& [section_name, section_node] : root) {
    const std::string_view wanted_section = section_name.str();  // lambdas cannot capture bindings in C++20
    const auto section = std::find_if(sections.begin(), sections.end(),
                                      [&](const Section& s) { return s.name == wanted_section; });
    if (section == sections.end()) {
      return Error{fmt::format("{}: unknown section [{}]", where(source_name, section_node), section_name.str())};
    }
    const toml::table* table = section_node.as_table();
    if (table == nullptr) {
      return Error{fmt::format("{}: [{}] must be a table", where(source_name, section_node), section_name.str())};
    }
    for (const auto& [key_name, value] : *table) {
      const std::string_view wanted_key = key_name.str();
      const auto key = std::find_if(section->keys.begin(), section->keys.end(),
                                    [&](const Key& k) { return k.name == wanted_key; });
      if (key == section->keys.end()) {
        return Error{fmt::format("{}: [{}] {}: unknown key", where(source_name, value), section_name.str(),
                                 key_name.str())};
      }
      if (const Status stored = store(value, *key); !stored) {
        return Error{fmt::format("{}: [{}] {}: {}", where(source_name, value), section_name.str(),
                                 key_name.str(), stored.error().message())};
      }
    }
  }
  return success();
}

Status apply_config_file(const std::string& path, Settings& settings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{fmt::format("{}: cannot open the file", path)};
  std::ostringstream text;
  text << in.rdbuf();
  return apply_config_text(text.str(), path, settings);
}

}  // namespace gaitforge::server
