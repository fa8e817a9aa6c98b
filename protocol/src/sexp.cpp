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

ByteClass class_of(char c) { return kClass[static_cast<unsigned char>(c)]; }

bool is_escapable(char c) { return c == '"' || c == '(' || c == ')' || c == '\'' || c == '\\'; }

}  // namespace

std::size_t Document::NodeRef::offset() const {
  const Node& n = node();
  return static_cast<std::size_t>(n.text.data() - doc_->frame_.data()) - (n.quoted ? 1 : 0);
}

Document::ListView Document::NodeRef::children() const {
  return {doc_, node().kind == NodeKind::list ? node().first_child : kNoNode};
}

std::string_view Document::NodeRef::head() const {
  const Node& n = node();
  if (n.kind != NodeKind::list || n.first_child == kNoNode) return {};
  const Node& first = doc_->nodes_[n.first_child];
  return first.kind == NodeKind::atom ? first.text : std::string_view{};
}

Document::NodeRef Document::NodeRef::child(std::uint32_t i) const {
  if (node().kind != NodeKind::list || i >= node().child_count) return {};
  std::uint32_t at = node().first_child;
  while (i-- > 0) at = doc_->nodes_[at].next_sibling;
  return {doc_, at};
}

Status parse_sexp(std::string_view frame, Document& out, const SexpLimits& limits) {
  out.frame_ = frame;
  out.nodes_.clear();
  out.open_.clear();
  out.first_root_ = kNoNode;
  out.root_count_ = 0;
  out.error_.reset();

  const char* const begin = frame.data();
  const char* const end = begin + frame.size();
  const char* p = begin;
  std::uint32_t last_root = kNoNode;
  std::uint32_t root_start = 0;  // node index where the current top-level list began

  const auto fail = [&](const char* at, std::string_view reason) {
    if (!out.open_.empty()) out.nodes_.resize(root_start);  // drop the incomplete top-level list
    out.error_ = Error{static_cast<std::size_t>(at - begin), reason};
  };
  // Links a new node into the open list, or into the root chain for a top-level atom.
  const auto add = [&](Node node) {
    const auto index = static_cast<std::uint32_t>(out.nodes_.size());
    out.nodes_.push_back(node);
    if (out.open_.empty()) {
      if (last_root == kNoNode) out.first_root_ = index; else out.nodes_[last_root].next_sibling = index;
      last_root = index;
      ++out.root_count_;
    } else {
      Document::OpenList& parent = out.open_.back();
      Node& list = out.nodes_[parent.list];
      if (parent.last_child == kNoNode) list.first_child = index; else out.nodes_[parent.last_child].next_sibling = index;
      parent.last_child = index;
      ++list.child_count;
    }
    return index;
  };

  while (p < end) {
    switch (class_of(*p)) {
      case ByteClass::space:
        ++p;
        break;
      case ByteClass::open: {
        if (out.open_.size() >= limits.max_depth) {
          fail(p, "nesting too deep");
          return out.error_.value();
        }
        Node list;
        list.kind = NodeKind::list;
        list.text = std::string_view(p, 1);
        std::uint32_t index;
        if (out.open_.empty()) {
          // Top-level lists join the root chain only when complete.
          root_start = static_cast<std::uint32_t>(out.nodes_.size());
          index = root_start;
          out.nodes_.push_back(list);
        } else {
          index = add(list);
        }
        out.open_.push_back({index, kNoNode});
        ++p;
        break;
      }
      case ByteClass::close: {
        if (out.open_.empty()) {
          fail(p, "unbalanced ')'");
          return out.error_.value();
        }
        Node& list = out.nodes_[out.open_.back().list];
        list.text = std::string_view(list.text.data(), static_cast<std::size_t>(p + 1 - list.text.data()));
        const std::uint32_t index = out.open_.back().list;
        out.open_.pop_back();
        if (out.open_.empty()) {
          if (last_root == kNoNode) out.first_root_ = index; else out.nodes_[last_root].next_sibling = index;
          last_root = index;
          ++out.root_count_;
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
          if (*p == '\0') {
            fail(p, "NUL byte");
            return out.error_.value();
          }
          if (*p == '\\' && p + 1 < end && is_escapable(p[1])) {
            escaped = true;
            ++p;
          }
          ++p;
        }
        if (p >= end) {
          fail(open_quote, "unterminated quoted string");
          return out.error_.value();
        }
        Node atom;
        atom.text = std::string_view(start, static_cast<std::size_t>(p - start));
        atom.quoted = true;
        atom.escaped = escaped;
        add(atom);
        ++p;
        break;
      }
      case ByteClass::atom:
      case ByteClass::backslash: {
        const char* start = p;
        bool escaped = false;
        while (p < end) {
          const ByteClass k = class_of(*p);
          if (k == ByteClass::atom || k == ByteClass::semicolon) {
            ++p;
          } else if (k == ByteClass::backslash) {
            if (p + 1 < end && is_escapable(p[1])) {
              escaped = true;
              p += 2;
            } else {
              ++p;
            }
          } else {
            break;
          }
        }
        Node atom;
        atom.text = std::string_view(start, static_cast<std::size_t>(p - start));
        atom.escaped = escaped;
        add(atom);
        break;
      }
      case ByteClass::nul:
        fail(p, "NUL byte");
        return out.error_.value();
      case ByteClass::squote:
        fail(p, "quote prefix not supported");
        return out.error_.value();
      case ByteClass::control:
        fail(p, "control byte");
        return out.error_.value();
    }
  }
  if (!out.open_.empty()) {
    const char* at = out.nodes_[root_start].text.data();
    fail(at, "unclosed '('");
    return out.error_.value();
  }
  return {};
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
