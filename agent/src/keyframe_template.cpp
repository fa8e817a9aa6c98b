#include "keyframe_template.hpp"

#include <algorithm>

#include "motion_template.hpp"

namespace gaitforge::agent {

std::vector<FamilyKeyframe> read_keyframes(const Reader& reader, const toml::node& node, const std::vector<std::string>& genes) {
  const toml::array* tables = node.as_array();
  if (tables == nullptr || tables->empty()) reader.fail(&node, "keyframe", "expected one or more [[keyframe]] tables");
  std::vector<FamilyKeyframe> out;
  for (const toml::node& item : *tables) {
    const std::string name = fmt::format("keyframe[{}]", out.size() + 1);
    const toml::table& table = reader.table_of(item, name);
    reader.only_keys(table, name, {"duration_s", "joints"});
    FamilyKeyframe keyframe;
    const toml::node* duration = table.get("duration_s");
    if (duration == nullptr) reader.fail(&table, name + ".duration_s", "missing");
    keyframe.duration_s = read_family_value(reader, *duration, name + ".duration_s", genes);
    if (keyframe.duration_s.gene == FamilyValue::kConstant && !(keyframe.duration_s.constant > 0.0)) {
      reader.fail(duration, name + ".duration_s", "must be > 0 s");
    }
    const toml::node* joints = table.get("joints");
    if (joints == nullptr) reader.fail(&table, name + ".joints", "missing (a keyframe names at least one joint target)");
    for (const auto& [key, value] : reader.table_of(*joints, name + ".joints")) {
      const std::string joint_name = fmt::format("{}.joints.{}", name, key.str());
      const nao::JointId id = joint_named(reader, &value, key.str(), joint_name);
      const bool twice = std::any_of(keyframe.targets_deg.begin(), keyframe.targets_deg.end(),
                                     [&](const auto& target) { return target.first == id; });
      if (twice) reader.fail(&value, joint_name, "joint given twice");
      const FamilyValue target = read_family_value(reader, value, joint_name, genes);
      if (target.gene == FamilyValue::kConstant) {
        const nao::JointSpec& spec = nao::joint(id);
        if (target.constant < spec.low_deg || target.constant > spec.high_deg) {
          reader.fail(&value, joint_name, fmt::format("outside the joint's stops [{}, {}] deg", spec.low_deg, spec.high_deg));
        }
      }
      keyframe.targets_deg.emplace_back(id, target);
    }
    if (keyframe.targets_deg.empty()) reader.fail(joints, name + ".joints", "a keyframe names at least one joint target");
    out.push_back(std::move(keyframe));
  }
  return out;
}

}  // namespace gaitforge::agent
