// Internal: helpers the typed parsers share to read fields out of a Document. The hot ones are
// inline: typed extraction of a percept is mostly these calls.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "decimal_fast_path.hpp"
#include "gaitforge/protocol/sexp.hpp"

namespace gaitforge::protocol::detail {

using NodeRef = Document::NodeRef;

// The slow path of read_double: anything but a plain decimal.
bool read_double_slow(std::string_view atom, NumberMode mode, double& out);

// The atom text's number per `mode`. False if not numeric in strict mode.
inline bool read_number(std::string_view atom, NumberMode mode, double& out) {
  return parse_two_decimals(atom, out) || parse_plain_decimal(atom, out) || read_double_slow(atom, mode, out);
}

// The atom's number per `mode`. False if `node` is not an atom, or not numeric in strict mode.
inline bool read_double(NodeRef node, NumberMode mode, double& out) {
  return node.valid() && node.is_atom() && read_number(node.text(), mode, out);
}

bool read_int(NodeRef node, NumberMode mode, int& out);

// a == b for the short names of predicates and perceptors, in place: std::string_view's ==
// calls memcmp for most lengths, which costs more than these few bytes.
[[gnu::always_inline]] inline bool is_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

// `list` is (name atom): a list of exactly two atoms, the first `name`. Its children are the two
// nodes after it.
inline bool is_named_pair(const Node* list, std::string_view name) {
  return list->kind == NodeKind::list && list->child_count == 2 && list[1].kind == NodeKind::atom &&
         is_name(list[1].text, name) && list[2].kind == NodeKind::atom;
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
  // Nodes are in preorder and an atom is one node, so after an atom head the values, if they
  // are atoms, are the next N nodes: no sibling links to follow.
  const Node* const head = &named_list.node() + 1;
  if (head->kind == NodeKind::atom) {
    for (std::size_t i = 0; i < N; ++i) {
      const Node& value = head[1 + i];
      if (value.kind != NodeKind::atom || !read_number(value.text, mode, out[i])) return false;
    }
    return true;
  }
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
void assign_atom(const Node& atom, std::string& out);
inline void assign_atom(NodeRef atom, std::string& out) { assign_atom(atom.node(), out); }

}  // namespace gaitforge::protocol::detail
