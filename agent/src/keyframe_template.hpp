// The [[keyframe]] tables of a keyframe family and of a gait file: duration_s and joints.<name>,
// each value a number or a gene's name. Private to the agent's sources.
#pragma once

#include <string>
#include <vector>

#include "gaitforge/agent/gait_family.hpp"
#include "toml_reader.hpp"

namespace gaitforge::agent {

// `genes` are the names a value may use; with none every value must be a number.
std::vector<FamilyKeyframe> read_keyframes(const Reader& reader, const toml::node& node, const std::vector<std::string>& genes);

}  // namespace gaitforge::agent
