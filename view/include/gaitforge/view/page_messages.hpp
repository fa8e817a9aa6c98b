// The JSON messages the viewer sends to its page over the WebSocket. Every scene message is a
// whole picture (world poses, not deltas), so a tab may skip any of them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/view/trial_overlay.hpp"

namespace gaitforge::view {

// The robot parts the page can draw: every body of the NAO datasheet that the monitor stream
// shows as a mesh, by the name body_name_from_mesh() gives its mesh ("naobody", "rthigh", ...).
struct BodyShape {
  std::string name;
  std::string shape;  // "box" or "sphere"
  std::array<double, 3> size_m{};  // box: edge lengths x, y, z; sphere: radius, 0, 0
};
const std::vector<BodyShape>& robot_body_shapes();

// {"type":"hello", "source":"live"|"log", "bodies":[...]}
std::string hello_message(bool live);

// {"type":"status", ...}: the source and whether it delivers.
struct SourceStatus {
  bool live = true;
  bool connected = false;
  std::string source;   // "127.0.0.1:3200" or the log file
  std::string message;  // what the page shows, e.g. "server gone; reconnecting"
  // Log replay only.
  std::size_t lines = 0;
  bool playing = false;
  double speed = 1.0;
  double step_s = 0.2;
  double first_time_s = 0.0;
  double last_time_s = 0.0;
};
std::string status_message(const SourceStatus& status);

// {"type":"scene", "frame":n, ["line":i,] "time":..., "playMode":"PlayOn", "ball":[x,y,z],
//  "robots":[{"side":"left","unum":3,"parts":[[body index, x, y, z, qx, qy, qz, qw], ...]}], ...}
// Positions in metres (field frame), the quaternion of each part's body pose.
std::string scene_message(const protocol::MonitorScene& scene, std::int64_t frame, std::optional<std::size_t> log_line);

// {"type":"overlay", "trace":{...}|null, "fitness":{...}|null, "run":{...}|null}: the trace as
// flat arrays ("time", "com" x,y,z..., "lfoot", "rfoot", "cop" and "zmp" x,y... or null,
// "supportMargin", "placements" [[left 1|0, start_s, end_s, x, y, yaw_deg], ...]), the fitness
// terms [[name, value, boolean], ...], the run's generations [[n, best|null, kept log], ...].
struct Overlay {
  std::optional<TrialTrace> trace;
  std::optional<std::vector<FitnessTerm>> fitness;
  std::string fitness_path;
  std::optional<RunListing> run;
  std::optional<std::size_t> open_generation;  // the generation replayed, with a run
};
std::string overlay_message(const Overlay& overlay);

// Appends `text` as a JSON string literal.
void append_json_string(std::string& out, std::string_view text);
// Appends a finite number with at most `decimals` decimals (trailing zeros trimmed), or null.
void append_json_number(std::string& out, double value, int decimals = 6);

}  // namespace gaitforge::view
