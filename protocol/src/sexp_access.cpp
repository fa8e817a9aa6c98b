#include "sexp_access.hpp"

namespace gaitforge::protocol::detail {

bool read_double(NodeRef node, NumberMode mode, double& out) {
  if (!node.valid() || !node.is_atom()) return false;
  if (mode == NumberMode::lenient) {
    out = to_double_lenient(node.text());
    return true;
  }
  const auto value = to_double_strict(node.text());
  if (!value) return false;
  out = *value;
  return true;
}

bool read_int(NodeRef node, NumberMode mode, int& out) {
  if (!node.valid() || !node.is_atom()) return false;
  if (mode == NumberMode::lenient) {
    out = to_int_lenient(node.text());
    return true;
  }
  const auto value = to_int_strict(node.text());
  if (!value) return false;
  out = *value;
  return true;
}

NodeRef find_list(NodeRef list, std::string_view name) {
  for (NodeRef child : list.children()) {
    if (child.is_list() && child.head() == name) return child;
  }
  return {};
}

bool read_value(NodeRef named_list, NumberMode mode, double& out) {
  return named_list.valid() && named_list.size() >= 2 && read_double(named_list.child(1), mode, out);
}

bool read_int_value(NodeRef named_list, NumberMode mode, int& out) {
  return named_list.valid() && named_list.size() >= 2 && read_int(named_list.child(1), mode, out);
}

bool read_atom_value(NodeRef named_list, std::string& out) {
  if (!named_list.valid() || named_list.size() < 2) return false;
  const NodeRef atom = named_list.child(1);
  if (!atom.is_atom()) return false;
  assign_atom(atom, out);
  return true;
}

void assign_atom(NodeRef atom, std::string& out) {
  if (!atom.node().escaped) {
    out.assign(atom.text());
    return;
  }
  std::string scratch;
  out.assign(unescape(atom.node(), scratch));
}

}  // namespace gaitforge::protocol::detail
