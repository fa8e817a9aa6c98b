#include <algorithm>
#include <array>

#include "gaitforge/protocol/sexp.hpp"

namespace gaitforge::protocol {

namespace {

enum class ByteClass : std::uint8_t { atom, space, open, close, dquote, squote, semicolon, nul, control, backslash };

constexpr std::array<ByteClass, 256> make_classes() {
  std::array<ByteClass, 256> c{};
  for (int b = 0; b < 256; ++b) {
    ByteClass k = ByteClass::atom;  // `!`, `#`-`&`, `*`-`~`, bytes >= 0x80
    if (b < 0x20 || b == 0x7f) k = ByteClass::control;
    c[static_cast<std::size_t>(b)] = k;
  }
  c[' '] = c['\t'] = c['\n'] = c['\r'] = ByteClass::space;
  c['('] = ByteClass::open;
  c[')'] = ByteClass::close;
  c['"'] = ByteClass::dquote;
  c['\''] = ByteClass::squote;
  c[';'] = ByteClass::semicolon;
  c[0] = ByteClass::nul;
  c['\\'] = ByteClass::backslash;
  return c;
}
constexpr std::array<ByteClass, 256> kClass = make_classes();

// Bytes that continue an atom without special handling (not the backslash).
constexpr std::array<bool, 256> make_plain_atom_bytes() {
  std::array<bool, 256> plain{};
  for (std::size_t b = 0; b < 256; ++b) plain[b] = kClass[b] == ByteClass::atom || kClass[b] == ByteClass::semicolon;
  return plain;
}
constexpr std::array<bool, 256> kPlainAtomByte = make_plain_atom_bytes();

ByteClass class_of(char c) { return kClass[static_cast<unsigned char>(c)]; }

bool is_escapable(char c) { return c == '"' || c == '(' || c == ')' || c == '\'' || c == '\\'; }

// Where a frame's atoms can end: `stop` is its last byte that is no plain atom byte (or its
// first byte if there is none). A scan from before `stop` ends at `stop` at the latest, so it
// needs no bounds test per byte; only an atom at the very end of the frame does.
struct AtomBounds {
  const char* stop;
  const char* end;
};

AtomBounds atom_bounds(const char* begin, const char* end) {
  const char* last = end;
  while (last != begin && kPlainAtomByte[static_cast<unsigned char>(last[-1])]) --last;
  return {last != begin ? last - 1 : begin, end};
}

const char* skip_plain_atom_bytes(const char* p, AtomBounds bounds) {
  if (p <= bounds.stop) {
#pragma GCC unroll 4
    while (kPlainAtomByte[static_cast<unsigned char>(*p)]) ++p;
    return p;
  }
  while (p < bounds.end && kPlainAtomByte[static_cast<unsigned char>(*p)]) ++p;
  return p;
}

// The rest of an atom from a backslash on: it escapes the next byte if that is one of
// " ( ) ' \ and is literal otherwise.
const char* scan_escapes(const char* p, AtomBounds bounds, bool& escaped) {
  const char* const end = bounds.end;
  while (p < end && *p == '\\') {
    const bool escape = p + 1 < end && is_escapable(p[1]);
    escaped |= escape;
    p = skip_plain_atom_bytes(p + (escape ? 2 : 1), bounds);
  }
  return p;
}

}  // namespace

// One pass over the frame into the Document's reused node storage. All parser state is in
// locals so the compiler keeps it in registers (node writes cannot alias it).
//
// Nodes are stored in preorder, so a list's first child, if any, is the node right after it.
// While a list is open its first_child field holds its parent's index instead (the parser
// needs no stack); closing the list sets first_child and child_count.
Status parse_sexp(std::string_view frame, Document& doc, const SexpLimits& limits) {
  doc.frame_ = frame;
  doc.first_root_ = kNoNode;
  doc.root_count_ = 0;
  doc.error_.reset();

  const char* const begin = frame.data();
  const char* const end = begin + frame.size();
  const std::size_t max_depth = limits.max_depth;
  Node* nodes = doc.nodes_.data();
  std::uint32_t capacity = static_cast<std::uint32_t>(doc.nodes_.size());
  std::uint32_t count = 0;
  std::uint32_t depth = 0;
  std::uint32_t list = kNoNode;        // innermost open list
  std::uint32_t last_child = kNoNode;  // its last child so far
  std::uint32_t children = 0;          // and how many it has so far
  std::uint32_t last_root = kNoNode;
  std::uint32_t root_start = 0;        // first node of the current top-level list
  std::size_t root_count = 0;

  const auto link_root = [&](std::uint32_t index) __attribute__((always_inline)) {
    if (last_root == kNoNode) doc.first_root_ = index; else nodes[last_root].next_sibling = index;
    last_root = index;
    ++root_count;
  };
  // A new node, linked into the innermost open list or, for a top-level atom, the root chain.
  // Top-level lists are linked when complete.
  const auto add = [&](const char* text, std::size_t size, NodeKind kind) __attribute__((always_inline)) -> Node& {
    if (count == capacity) [[unlikely]] {
      doc.nodes_.resize(std::max<std::size_t>(64, 2 * doc.nodes_.size()));
      nodes = doc.nodes_.data();
      capacity = static_cast<std::uint32_t>(doc.nodes_.size());
    }
    const std::uint32_t index = count++;
    Node& node = nodes[index];
    node = Node{std::string_view(text, size), kNoNode, kNoNode, 0, kind, false, false};
    if (depth != 0) {
      if (last_child != kNoNode) nodes[last_child].next_sibling = index;
      last_child = index;
      ++children;
    } else if (kind == NodeKind::atom) {
      link_root(index);
    }
    return node;
  };

  const AtomBounds atoms = atom_bounds(begin, end);
  const char* p = begin;
  // An unquoted atom from p, which is a plain atom byte.
  const auto read_atom = [&]() __attribute__((always_inline)) {
    const char* const start = p;
    p = skip_plain_atom_bytes(p + 1, atoms);
    bool escaped = false;
    if (p < end && *p == '\\') [[unlikely]] p = scan_escapes(p, atoms, escaped);
    add(start, static_cast<std::size_t>(p - start), NodeKind::atom).escaped = escaped;
    if (p < end && *p == ' ') ++p;  // most atoms are followed by one space
  };
  // Where and why the pass stopped early, as plain data: the loop builds no Status (an Error
  // owns a string and is not trivially copyable; with a Status at each exit the loop took 1.7 %
  // more instructions per percept and 5 % more time).
  struct Stop {
    const char* at = nullptr;  // nullptr: the frame was read to its end
    std::string_view reason;
  };
  const Stop stop = [&]() __attribute__((always_inline)) -> Stop {
    while (p < end) {
      // Parentheses by value, the rest by class: no table load before the commonest tokens.
      const char c = *p;
      if (c == '(') {
        if (depth >= max_depth) [[unlikely]] return Stop{p, "nesting too deep"};
        if (depth == 0) root_start = count;
        add(p, 1, NodeKind::list).first_child = list;
        if (depth != 0) nodes[list].child_count = children;  // the parent's, resumed at the close
        list = count - 1;
        last_child = kNoNode;
        children = 0;
        ++depth;
        ++p;
        if (p < end && class_of(*p) == ByteClass::atom) read_atom();  // the usual head
      } else if (c == ')') {
        if (depth == 0) [[unlikely]] return Stop{p, "unbalanced ')'"};
        Node& closed = nodes[list];
        closed.text = std::string_view(closed.text.data(), static_cast<std::size_t>(p + 1 - closed.text.data()));
        const std::uint32_t parent = closed.first_child;
        closed.first_child = children != 0 ? list + 1 : kNoNode;
        closed.child_count = children;
        if (--depth == 0) {
          link_root(list);
        } else {
          last_child = list;
          children = nodes[parent].child_count;
          list = parent;
        }
        ++p;
      } else if (const ByteClass kind = class_of(c); kind == ByteClass::atom) {
        read_atom();
      } else if (kind == ByteClass::space) {
        ++p;
      } else {
        switch (kind) {
          case ByteClass::semicolon:
            while (p < end && *p != '\n' && *p != '\0') ++p;
            break;
          case ByteClass::dquote: {
            const char* open_quote = p++;
            bool escaped = false;
            const char* start = p;
            while (p < end && *p != '"') {
              if (*p == '\0') return Stop{p, "NUL byte"};
              if (*p == '\\' && p + 1 < end && is_escapable(p[1])) {
                escaped = true;
                ++p;
              }
              ++p;
            }
            if (p >= end) return Stop{open_quote, "unterminated quoted string"};
            Node& atom = add(start, static_cast<std::size_t>(p - start), NodeKind::atom);
            atom.quoted = true;
            atom.escaped = escaped;
            ++p;
            break;
          }
          case ByteClass::backslash: {  // an atom that starts with an escape
            const char* start = p;
            bool escaped = false;
            p = scan_escapes(p, atoms, escaped);
            add(start, static_cast<std::size_t>(p - start), NodeKind::atom).escaped = escaped;
            break;
          }
          case ByteClass::nul:
            return Stop{p, "NUL byte"};
          case ByteClass::squote:
            return Stop{p, "quote prefix not supported"};
          case ByteClass::control:
            return Stop{p, "control byte"};
          case ByteClass::atom:
          case ByteClass::space:
          case ByteClass::open:
          case ByteClass::close:
            break;  // handled above
        }
      }
    }
    if (depth != 0) return Stop{nodes[root_start].text.data(), "unclosed '('"};
    return Stop{};
  }();
  doc.root_count_ = root_count;
  if (stop.at == nullptr) {
    doc.node_count_ = count;
    return {};
  }
  doc.node_count_ = depth != 0 ? root_start : count;  // drop the incomplete top-level list
  doc.error_ = Error{static_cast<std::size_t>(stop.at - begin), stop.reason};
  return *doc.error_;
}

Document parse_sexp(std::string_view frame, const SexpLimits& limits) {
  Document doc;
  parse_sexp(frame, doc, limits);
  return doc;
}

std::string_view unescape(const Node& atom, std::string& scratch) {
  if (!atom.escaped) return atom.text;
  scratch.clear();
  const std::string_view t = atom.text;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '\\' && i + 1 < t.size() && is_escapable(t[i + 1])) ++i;
    scratch.push_back(t[i]);
  }
  return scratch;
}

}  // namespace gaitforge::protocol
