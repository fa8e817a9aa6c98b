// The periodic motion of a gait family's [motion] and a gait file's [gait]: period_s and
// joints.<name>.{offset_deg, amplitude_deg, phase_rad}, each value a number or a gene's name.
// Private to the agent's sources.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gaitforge/agent/gait_family.hpp"
#include "toml_reader.hpp"

namespace gaitforge::agent {

struct MotionTemplate {
  FamilyValue period_s;
  std::vector<FamilyJoint> joints;
};

// `genes` are the names a value may use; with none every value must be a number.
MotionTemplate read_motion_template(const Reader& reader, const toml::table& table, std::string_view table_name,
                                    const std::vector<std::string>& genes);

// A value that is a number, the name of one of `genes`, or "-name" for its negative (with no
// genes, a number).
FamilyValue read_family_value(const Reader& reader, const toml::node& node, const std::string& name,
                              const std::vector<std::string>& genes);

// The joint `joint` names (effector or perceptor name); `where` and `name` place the error.
nao::JointId joint_named(const Reader& reader, const toml::node* where, std::string_view joint, const std::string& name);
// A joint named by its effector (lle3) or perceptor (llj3) name, from table[key].
nao::JointId read_joint_name(const Reader& reader, const toml::table& table, std::string_view name, std::string_view key);
// The same for an array element or any node holding the name.
nao::JointId read_joint_node(const Reader& reader, const toml::node& node, const std::string& name);

}  // namespace gaitforge::agent
