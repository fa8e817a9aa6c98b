// Internal: helpers the typed parsers share to read fields out of a Document. The hot ones are
// inline: typed extraction of a percept is mostly these calls.
#pragma once

#include <array>
#include <cstring>
#include <string>
#include <string_view>

#include "decimal_fast_path.hpp"
#include "gaitforge/protocol/sexp.hpp"

namespace gaitforge::protocol::detail {

using NodeRef = Document::NodeRef;

// The slow path of read_double: anything but a two-decimal number.
bool read_double_slow(std::string_view atom, NumberMode mode, double& out);

// The atom's number per `mode`. False if `node` is not an atom, or not numeric in strict mode.
inline bool read_double(NodeRef node, NumberMode mode, double& out) {
  if (!node.valid() || !node.is_atom()) return false;
  if (parse_two_decimals(node.text(), out)) return true;
  return read_double_slow(node.text(), mode, out);
}

bool read_int(NodeRef node, NumberMode mode, int& out);

// a == name, for the literal names the parsers look for: inlined, a length test and then a
// memcmp of known size the compiler expands in place (std::string_view's == may be a call).
[[gnu::always_inline]] inline bool is_name(std::string_view a, std::string_view name) {
  return a.size() == name.size() && std::memcmp(a.data(), name.data(), name.size()) == 0;
}

// The first child list of `list` whose head atom is `name`, or an invalid NodeRef.
[[gnu::always_inline]] inline NodeRef find_list(NodeRef list, std::string_view name) {
  for (NodeRef child : list.children()) {
    if (child.is_list() && is_name(child.head(), name)) return child;
  }
  return {};
}

// (name v1 ... vN): reads the N values after the head. False if any is missing or bad.
template <std::size_t N>
bool read_values(NodeRef named_list, NumberMode mode, std::array<double, N>& out) {
  if (!named_list.valid() || named_list.size() < N + 1) return false;
  NodeRef at = named_list.child(1);
  for (std::size_t i = 0; i < N; ++i, at = at.next()) {
    if (!read_double(at, mode, out[i])) return false;
  }
  return true;
}

// (name v): the single value after the head.
inline bool read_value(NodeRef named_list, NumberMode mode, double& out) {
  return named_list.valid() && named_list.size() >= 2 && read_double(named_list.child(1), mode, out);
}
bool read_int_value(NodeRef named_list, NumberMode mode, int& out);
// (name atom): the atom after the head, escapes resolved.
bool read_atom_value(NodeRef named_list, std::string& out);

// Atom text with escapes resolved, copied into `out`.
void assign_atom(NodeRef atom, std::string& out);

}  // namespace gaitforge::protocol::detail
