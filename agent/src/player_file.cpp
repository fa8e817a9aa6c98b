#include "gaitforge/agent/player_file.hpp"

#include <string>

#include <fmt/format.h>

#include "toml_reader.hpp"

namespace gaitforge::agent {
namespace {

// The gait a [gaits] key names, relative to the player file; its errors name both files.
GaitFile read_gait(const Reader& reader, const toml::table& gaits, std::string_view key, const std::filesystem::path& base_dir) {
  const std::filesystem::path path = base_dir / reader.string_in(gaits, "gaits", key);
  Expected<GaitFile> gait = load_gait_file(path);
  if (!gait.ok()) reader.fail(gaits.get(key), Reader::qualified("gaits", key), gait.error().message());
  if (gait->phase_reset) {
    reader.fail(gaits.get(key), Reader::qualified("gaits", key), "the player does not run [phase_reset] gaits");
  }
  return std::move(*gait);
}

// The keyframe motion a key of the motions table `name` names (its key is there).
KeyframeMotion read_motion(const Reader& reader, const toml::table& motions, std::string_view name, std::string_view key,
                           const std::filesystem::path& base_dir) {
  const std::filesystem::path path = base_dir / reader.string_in(motions, name, key);
  Expected<GaitFile> file = load_gait_file(path);
  if (!file.ok()) reader.fail(motions.get(key), Reader::qualified(name, key), file.error().message());
  if (!file->motion) reader.fail(motions.get(key), Reader::qualified(name, key), "not a keyframe motion (a gait?)");
  return std::move(*file->motion);
}

// The get-ups a motions table `name` names, each side it leaves out as in `fallback`.
GetupMotions read_getups(const Reader& reader, const toml::table& motions, std::string_view name, const GetupMotions& fallback,
                         const std::filesystem::path& base_dir) {
  GetupMotions getups = fallback;
  if (motions.contains("getup_front")) getups.front = read_motion(reader, motions, name, "getup_front", base_dir);
  if (motions.contains("getup_back")) getups.back = read_motion(reader, motions, name, "getup_back", base_dir);
  return getups;
}

double positive_in(const Reader& reader, const toml::table& table, std::string_view name, std::string_view key, double fallback) {
  const double value = reader.number_in(table, name, key, fallback);
  if (value <= 0.0) reader.fail(table.get(key), Reader::qualified(name, key), "must be > 0");
  return value;
}

double non_negative_in(const Reader& reader, const toml::table& table, std::string_view name, std::string_view key, double fallback) {
  const double value = reader.number_in(table, name, key, fallback);
  if (value < 0.0) reader.fail(table.get(key), Reader::qualified(name, key), "must be >= 0");
  return value;
}

const toml::table& table_in(const Reader& reader, const toml::table& root, std::string_view key) {
  static const toml::table empty;
  const toml::node* node = root.get(key);
  return node == nullptr ? empty : reader.table_of(*node, key);
}

}  // namespace

Expected<PlayerFile> load_player_file(const std::filesystem::path& path) {
  Expected<std::string> text = read_text_file(path, "the player file");
  if (!text.ok()) return text.error();
  const std::filesystem::path base_dir = path.parent_path();
  return read_toml<PlayerFile>(*text, path.string(), [&](const Reader& reader, const toml::table& root) {
    reader.only_keys(root, "", {"gaits", "motions", "getup", "approach", "head", "teammates"});
    PlayerFile file;
    const toml::node* gaits_node = root.get("gaits");
    if (gaits_node == nullptr) reader.fail(&root, "gaits", "missing");
    const toml::table& gaits = reader.table_of(*gaits_node, "gaits");
    reader.only_keys(gaits, "gaits", {"walk", "turn_left", "turn_right"});
    file.walk = read_gait(reader, gaits, "walk", base_dir);
    file.turn_left = read_gait(reader, gaits, "turn_left", base_dir);
    file.turn_right = read_gait(reader, gaits, "turn_right", base_dir);

    const toml::table& motions = table_in(reader, root, "motions");
    reader.only_keys(motions, "motions", {"getup_front", "getup_back", "type0", "type1", "type2", "type3", "type4"});
    const GetupMotions every_type = read_getups(reader, motions, "motions", {}, base_dir);
    for (int type = 0; type < nao::kRobotTypeCount; ++type) {
      const std::string key = fmt::format("type{}", type);
      const std::string name = Reader::qualified("motions", key);
      const toml::table& of_type = table_in(reader, motions, key);
      reader.only_keys(of_type, name, {"getup_front", "getup_back"});
      file.getup[static_cast<std::size_t>(type)] = read_getups(reader, of_type, name, every_type, base_dir);
    }

    const toml::table& getup = table_in(reader, root, "getup");
    reader.only_keys(getup, "getup", {"still_below_deg_s", "still_for_s", "lie_at_least_s", "lie_at_most_s", "alternate_after_failure"});
    GetupTiming& g = file.getup_timing;
    g.still_below_deg_s = positive_in(reader, getup, "getup", "still_below_deg_s", g.still_below_deg_s);
    g.still_for_s = positive_in(reader, getup, "getup", "still_for_s", g.still_for_s);
    g.lie_at_least_s = non_negative_in(reader, getup, "getup", "lie_at_least_s", g.lie_at_least_s);
    g.lie_at_most_s = positive_in(reader, getup, "getup", "lie_at_most_s", g.lie_at_most_s);
    if (g.lie_at_most_s < g.lie_at_least_s) {
      reader.fail(getup.get("lie_at_most_s"), "getup.lie_at_most_s", "must be at least lie_at_least_s");
    }
    g.alternate_after_failure = reader.boolean_in(getup, "getup", "alternate_after_failure", g.alternate_after_failure);

    const toml::table& approach = table_in(reader, root, "approach");
    reader.only_keys(approach, "approach",
                     {"stop_distance_m", "restart_distance_m", "walk_within_deg", "turn_beyond_deg", "lost_after_s", "switch_ramp_s",
                      "walk_fade_s"});
    ApproachSettings& a = file.approach;
    a.stop_distance_m = positive_in(reader, approach, "approach", "stop_distance_m", a.stop_distance_m);
    a.restart_distance_m = positive_in(reader, approach, "approach", "restart_distance_m", a.restart_distance_m);
    if (a.restart_distance_m <= a.stop_distance_m) {
      reader.fail(approach.get("restart_distance_m"), "approach.restart_distance_m", "must be more than stop_distance_m");
    }
    a.walk_within_deg = positive_in(reader, approach, "approach", "walk_within_deg", a.walk_within_deg);
    a.turn_beyond_deg = positive_in(reader, approach, "approach", "turn_beyond_deg", a.turn_beyond_deg);
    if (a.turn_beyond_deg <= a.walk_within_deg) {
      reader.fail(approach.get("turn_beyond_deg"), "approach.turn_beyond_deg", "must be more than walk_within_deg");
    }
    a.lost_after_s = positive_in(reader, approach, "approach", "lost_after_s", a.lost_after_s);
    a.switch_ramp_s = positive_in(reader, approach, "approach", "switch_ramp_s", a.switch_ramp_s);
    a.walk_fade_s = positive_in(reader, approach, "approach", "walk_fade_s", a.walk_fade_s);

    const toml::table& head = table_in(reader, root, "head");
    reader.only_keys(head, "head", {"scan_pitch_deg", "scan_speed_deg_s", "track_speed_deg_s", "search_turn_after_s"});
    HeadSettings& h = file.head;
    h.scan_pitch_deg = reader.number_in(head, "head", "scan_pitch_deg", h.scan_pitch_deg);
    h.scan_speed_deg_s = positive_in(reader, head, "head", "scan_speed_deg_s", h.scan_speed_deg_s);
    h.track_speed_deg_s = positive_in(reader, head, "head", "track_speed_deg_s", h.track_speed_deg_s);
    h.search_turn_after_s = positive_in(reader, head, "head", "search_turn_after_s", h.search_turn_after_s);

    const toml::table& teammates = table_in(reader, root, "teammates");
    reader.only_keys(teammates, "teammates", {"hold_distance_m", "hold_spacing_m", "nearer_by_m", "remember_s"});
    TeammateSettings& t = file.teammates;
    t.hold_distance_m = positive_in(reader, teammates, "teammates", "hold_distance_m", t.hold_distance_m);
    if (t.hold_distance_m < a.stop_distance_m) {
      reader.fail(teammates.get("hold_distance_m"), "teammates.hold_distance_m", "must be at least approach.stop_distance_m");
    }
    t.hold_spacing_m = non_negative_in(reader, teammates, "teammates", "hold_spacing_m", t.hold_spacing_m);
    t.nearer_by_m = non_negative_in(reader, teammates, "teammates", "nearer_by_m", t.nearer_by_m);
    t.remember_s = positive_in(reader, teammates, "teammates", "remember_s", t.remember_s);
    return file;
  });
}

}  // namespace gaitforge::agent
