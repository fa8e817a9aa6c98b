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

}  // namespace

// One pass over the frame into the Document's reused node storage. All parser state is in
// locals so the compiler keeps it in registers (node writes cannot alias it).
Status parse_sexp(std::string_view frame, Document& doc, const SexpLimits& limits) {
  doc.frame_ = frame;
  doc.open_.clear();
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
    if (count == capacity) {
      doc.nodes_.resize(std::max<std::size_t>(64, 2 * doc.nodes_.size()));
      nodes = doc.nodes_.data();
      capacity = static_cast<std::uint32_t>(doc.nodes_.size());
    }
    const std::uint32_t index = count++;
    Node& node = nodes[index];
    node = Node{std::string_view(text, size), kNoNode, kNoNode, 0, kind, false, false};
    if (depth != 0) {
      if (last_child == kNoNode) nodes[list].first_child = index; else nodes[last_child].next_sibling = index;
      last_child = index;
      ++nodes[list].child_count;
    } else if (kind == NodeKind::atom) {
      link_root(index);
    }
    return node;
  };
  const auto finish = [&](const char* at, std::string_view reason) -> Status {
    doc.root_count_ = root_count;
    if (at == nullptr) {
      doc.node_count_ = count;
      return {};
    }
    doc.node_count_ = depth != 0 ? root_start : count;  // drop the incomplete top-level list
    doc.error_ = Error{static_cast<std::size_t>(at - begin), reason};
    return *doc.error_;
  };

  // The rest of an atom from a backslash on: it escapes the next byte if that is one of
  // " ( ) ' \ and is literal otherwise.
  const auto scan_escapes = [end](const char* at, bool& escaped) {
    while (at < end && *at == '\\') {
      const bool escape = at + 1 < end && is_escapable(at[1]);
      escaped |= escape;
      at += escape ? 2 : 1;
      while (at < end && kPlainAtomByte[static_cast<unsigned char>(*at)]) ++at;
    }
    return at;
  };

  const char* p = begin;
  while (p < end) {
    if (kPlainAtomByte[static_cast<unsigned char>(*p)] && *p != ';') {
      // Atoms are most tokens: one table test per byte. (A `;` inside an atom is part of it; at
      // a token start it opens a comment.)
      const char* start = p;
      do ++p; while (p < end && kPlainAtomByte[static_cast<unsigned char>(*p)]);
      bool escaped = false;
      p = scan_escapes(p, escaped);
      add(start, static_cast<std::size_t>(p - start), NodeKind::atom).escaped = escaped;
      continue;
    }
    switch (class_of(*p)) {
      case ByteClass::space:
        ++p;
        break;
      case ByteClass::open:
        if (depth >= max_depth) return finish(p, "nesting too deep");
        if (depth == 0) root_start = count;
        add(p, 1, NodeKind::list);
        if (depth > 0) doc.open_.push_back({list, last_child});
        list = count - 1;
        last_child = kNoNode;
        ++depth;
        ++p;
        break;
      case ByteClass::close: {
        if (depth == 0) return finish(p, "unbalanced ')'");
        Node& closed = nodes[list];
        closed.text = std::string_view(closed.text.data(), static_cast<std::size_t>(p + 1 - closed.text.data()));
        if (--depth == 0) {
          link_root(list);
        } else {
          list = doc.open_.back().list;
          last_child = doc.open_.back().last_child;
          doc.open_.pop_back();
        }
        ++p;
        break;
      }
      case ByteClass::semicolon:
        while (p < end && *p != '\n' && *p != '\0') ++p;
        break;
      case ByteClass::dquote: {
        const char* open_quote = p++;
        bool escaped = false;
        const char* start = p;
        while (p < end && *p != '"') {
          if (*p == '\0') return finish(p, "NUL byte");
          if (*p == '\\' && p + 1 < end && is_escapable(p[1])) {
            escaped = true;
            ++p;
          }
          ++p;
        }
        if (p >= end) return finish(open_quote, "unterminated quoted string");
        Node& atom = add(start, static_cast<std::size_t>(p - start), NodeKind::atom);
        atom.quoted = true;
        atom.escaped = escaped;
        ++p;
        break;
      }
      case ByteClass::backslash: {  // an atom that starts with an escape
        const char* start = p;
        bool escaped = false;
        p = scan_escapes(p, escaped);
        add(start, static_cast<std::size_t>(p - start), NodeKind::atom).escaped = escaped;
        break;
      }
      case ByteClass::atom:
        break;  // handled above
      case ByteClass::nul:
        return finish(p, "NUL byte");
      case ByteClass::squote:
        return finish(p, "quote prefix not supported");
      case ByteClass::control:
        return finish(p, "control byte");
    }
  }
  if (depth != 0) return finish(nodes[root_start].text.data(), "unclosed '('");
  return finish(nullptr, {});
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
