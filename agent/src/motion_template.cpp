#include "motion_template.hpp"

#include <algorithm>

namespace gaitforge::agent {

FamilyValue read_family_value(const Reader& reader, const toml::node& node, const std::string& name,
                              const std::vector<std::string>& genes) {
  if (const std::optional<std::string> gene = node.value_exact<std::string>()) {
    auto found = std::find(genes.begin(), genes.end(), *gene);
    // "-name" is the negative of gene `name` (unless a gene is called "-name").
    const bool negated = found == genes.end() && gene->starts_with('-');
    if (negated) found = std::find(genes.begin(), genes.end(), gene->substr(1));
    if (found == genes.end()) {
      reader.fail(&node, name, genes.empty() ? "expected a number" : fmt::format("'{}' is not a gene of [genes]", *gene));
    }
    return {0.0, static_cast<std::size_t>(found - genes.begin()), negated};
  }
  return {reader.number(node, name), FamilyValue::kConstant};
}

namespace {

FamilyValue read_value_in(const Reader& reader, const toml::table& table, std::string_view table_name, std::string_view key,
                          double fallback, const std::vector<std::string>& genes) {
  const toml::node* node = table.get(key);
  return node == nullptr ? FamilyValue{fallback, FamilyValue::kConstant}
                         : read_family_value(reader, *node, Reader::qualified(table_name, key), genes);
}

}  // namespace

nao::JointId joint_named(const Reader& reader, const toml::node* where, std::string_view joint, const std::string& name) {
  std::optional<nao::JointId> id = nao::joint_by_effector(joint);
  if (!id) id = nao::joint_by_perceptor(joint);
  if (!id) reader.fail(where, name, "unknown joint (use an effector name such as lle3 or a perceptor name such as llj3)");
  return *id;
}

nao::JointId read_joint_name(const Reader& reader, const toml::table& table, std::string_view name, std::string_view key) {
  return joint_named(reader, table.get(key), reader.string_in(table, "", key), std::string(name));
}

nao::JointId read_joint_node(const Reader& reader, const toml::node& node, const std::string& name) {
  const std::optional<std::string> joint = node.value_exact<std::string>();
  if (!joint) reader.fail(&node, name, "expected a joint name (string)");
  return joint_named(reader, &node, *joint, name);
}

MotionTemplate read_motion_template(const Reader& reader, const toml::table& table, std::string_view table_name,
                                    const std::vector<std::string>& genes) {
  reader.only_keys(table, table_name, {"period_s", "joints"});
  MotionTemplate motion;
  const std::string period_name = Reader::qualified(table_name, "period_s");
  const toml::node* period = table.get("period_s");
  if (period == nullptr) reader.fail(&table, period_name, "missing");
  motion.period_s = read_family_value(reader, *period, period_name, genes);
  if (motion.period_s.gene == FamilyValue::kConstant && motion.period_s.constant <= 0.0) {
    reader.fail(period, period_name, "the period must be > 0 s");
  }
  const toml::node* joints = table.get("joints");
  if (joints == nullptr) return motion;
  for (const auto& [key, node] : reader.table_of(*joints, Reader::qualified(table_name, "joints"))) {
    const std::string name = fmt::format("{}.joints.{}", table_name, key.str());
    const nao::JointId id = joint_named(reader, &node, key.str(), name);
    if (std::any_of(motion.joints.begin(), motion.joints.end(), [&](const FamilyJoint& j) { return j.joint == id; })) {
      reader.fail(&node, name, "joint given twice");
    }
    const toml::table& joint = reader.table_of(node, name);
    reader.only_keys(joint, name, {"offset_deg", "amplitude_deg", "phase_rad"});
    FamilyJoint oscillator{id, read_value_in(reader, joint, name, "offset_deg", 0.0, genes), {}};
    const toml::node* amplitudes = joint.get("amplitude_deg");
    const toml::node* phases = joint.get("phase_rad");
    if ((amplitudes == nullptr) != (phases == nullptr)) reader.fail(&joint, name, "amplitude_deg and phase_rad go together");
    if (amplitudes != nullptr) {
      const toml::array& a = reader.array_of(*amplitudes, name + ".amplitude_deg", 0);
      const toml::array& p = reader.array_of(*phases, name + ".phase_rad", a.size());
      for (std::size_t n = 0; n < a.size(); ++n) {
        oscillator.harmonics.push_back({read_family_value(reader, a[n], name + ".amplitude_deg", genes),
                                        read_family_value(reader, p[n], name + ".phase_rad", genes)});
      }
    }
    motion.joints.push_back(std::move(oscillator));
  }
  return motion;
}

}  // namespace gaitforge::agent
