#include "sexp_access.hpp"

namespace gaitforge::protocol::detail {

bool read_double_slow(std::string_view atom, NumberMode mode, double& out) {
  if (mode == NumberMode::lenient) {
    out = to_double_lenient(atom);
    return true;
  }
  const auto value = to_double_strict(atom);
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

void assign_atom(const Node& atom, std::string& out) {
  if (!atom.escaped) {
    out.assign(atom.text);
    return;
  }
  std::string scratch;
  out.assign(unescape(atom, scratch));
}

}  // namespace gaitforge::protocol::detail
