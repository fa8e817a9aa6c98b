// The agent's frames for synthetic percepts, for tests that compare what two gaits command: PlayOn
// from the start, a swaying gyro, feet taking turns on the ground, and joint angles that follow
// the commands.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "gaitforge/agent/gait_file.hpp"

namespace gaitforge::agent {

// The genes of the shipped gait `gait_name` (configs/gaits/) in the shipped family `family_name`
// (configs/families/), with `extra[i]` added as gene `extra_names[i]` for each value given.
GaitFile shipped_genes_in(const std::string& gait_name, const std::string& family_name,
                          std::span<const char* const> extra_names, const std::vector<double>& extra);

// One agent frame per cycle over `cycles` percepts (a 0.4 s ramp, then the gait); the gyro's yaw
// rate (GYR z) is `yaw_rate_deg_s` throughout.
std::vector<std::string> commanded_frames(const GaitFile& gait, int cycles, double yaw_rate_deg_s = 0.0);

}  // namespace gaitforge::agent
