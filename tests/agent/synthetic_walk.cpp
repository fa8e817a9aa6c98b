#include "synthetic_walk.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "gaitforge/agent/trial.hpp"

namespace gaitforge::agent {

GaitFile shipped_genes_in(const std::string& gait_name, const std::string& family_name,
                          std::span<const char* const> extra_names, const std::vector<double>& extra) {
  const std::filesystem::path configs = std::filesystem::path(GAITFORGE_SOURCE_DIR) / "configs";
  const toml::table gait = toml::parse_file((configs / "gaits" / gait_name).string());
  std::string text = fmt::format("family = \"{}\"\n[genes]\n", family_name);
  for (const auto& [name, value] : *gait["genes"].as_table()) {
    text += fmt::format("{} = {:.17g}\n", name.str(), *value.value<double>());
  }
  for (std::size_t i = 0; i < extra.size(); ++i) text += fmt::format("{} = {:.17g}\n", extra_names[i], extra[i]);
  Expected<GaitFile> file = parse_gait_file(text, "params.toml", configs / "families");
  EXPECT_TRUE(file.ok()) << file.error().message();
  return *file;
}

std::vector<std::string> commanded_frames(const GaitFile& gait, int cycles, double yaw_rate_deg_s) {
  AgentConfig config;
  config.gait = gait;
  config.gait.trial.ramp_s = 0.4;
  Trial trial(config);
  std::vector<std::string> frames;
  JointAngles angles_deg{};
  for (int k = 0; k < cycles; ++k) {
    std::string percept = fmt::format("(time (now {:.2f}))(GS (unum 1) (team left) (t 0.00) (pm PlayOn))", 0.02 * k);
    percept += fmt::format("(GYR (n torso) (rt {:.2f} {:.2f} {:.2f}))", 60.0 * std::sin(0.3 * k), 25.0 * std::cos(0.2 * k),
                           yaw_rate_deg_s);
    for (const nao::JointSpec& spec : nao::joints_of_type(0)) {
      percept += fmt::format("(HJ (n {}) (ax {:.2f}))", spec.perceptor, angles_deg[nao::index(spec.id)]);
    }
    // The feet take turns, each down for 9 of every 15 cycles: touch-downs every 7-8 cycles.
    if (k % 15 < 9) percept += "(FRP (n lf) (c 0.00 0.01 -0.01) (f 0.00 0.00 30.00))";
    if ((k + 7) % 15 < 9) percept += "(FRP (n rf) (c 0.00 0.01 -0.01) (f 0.00 0.00 30.00))";
    Expected<CycleOutput> out = trial.on_percept(percept);
    EXPECT_TRUE(out.ok()) << out.error().message();
    frames.push_back(out->agent_frame);
    // The joints move by the commanded speed over a cycle.
    for (const nao::JointSpec& spec : nao::joints_of_type(0)) {
      const std::string key = fmt::format("({} ", spec.effector);
      const std::size_t at = out->agent_frame.find(key);
      if (at != std::string::npos) {
        angles_deg[nao::index(spec.id)] += std::stod(out->agent_frame.substr(at + key.size())) * 0.02 * 180.0 / std::numbers::pi;
      }
    }
  }
  EXPECT_EQ(trial.phase(), Phase::gait);
  return frames;
}

}  // namespace gaitforge::agent
