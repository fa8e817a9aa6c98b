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

// One pass over the frame; nodes go into the Document's reused storage.
class SexpParser {
 public:
  SexpParser(std::string_view frame, Document& doc, const SexpLimits& limits)
      : doc_(doc), begin_(frame.data()), end_(frame.data() + frame.size()), max_depth_(limits.max_depth) {
    doc_.frame_ = frame;
    doc_.node_count_ = 0;
    doc_.open_.clear();
    doc_.first_root_ = kNoNode;
    doc_.root_count_ = 0;
    doc_.error_.reset();
  }

  Status run() {
    const char* p = begin_;
    while (p < end_) {
      switch (class_of(*p)) {
        case ByteClass::space:
          ++p;
          break;
        case ByteClass::open:
          if (doc_.open_.size() >= max_depth_) return fail(p, "nesting too deep");
          open_list(p++);
          break;
        case ByteClass::close:
          if (doc_.open_.empty()) return fail(p, "unbalanced ')'");
          close_list(p++);
          break;
        case ByteClass::semicolon:
          while (p < end_ && *p != '\n' && *p != '\0') ++p;
          break;
        case ByteClass::dquote:
          if (const Status s = quoted(p); !s) return s;
          break;
        case ByteClass::atom:
        case ByteClass::backslash:
          p = atom(p);
          break;
        case ByteClass::nul:
          return fail(p, "NUL byte");
        case ByteClass::squote:
          return fail(p, "quote prefix not supported");
        case ByteClass::control:
          return fail(p, "control byte");
      }
    }
    if (!doc_.open_.empty()) return fail(doc_.nodes_[root_start_].text.data(), "unclosed '('");
    return {};
  }

 private:
  Status fail(const char* at, std::string_view reason) {
    const Error error{static_cast<std::size_t>(at - begin_), reason};
    if (!doc_.open_.empty()) doc_.node_count_ = root_start_;  // drop the incomplete top-level list
    doc_.error_ = error;
    return error;
  }

  std::uint32_t push(const Node& node) {
    if (doc_.node_count_ == doc_.nodes_.size()) doc_.nodes_.resize(std::max<std::size_t>(64, 2 * doc_.nodes_.size()));
    doc_.nodes_[doc_.node_count_] = node;
    return doc_.node_count_++;
  }

  void link_root(std::uint32_t index) {
    if (last_root_ == kNoNode) doc_.first_root_ = index; else doc_.nodes_[last_root_].next_sibling = index;
    last_root_ = index;
    ++doc_.root_count_;
  }

  // Links a new node into the open list, or into the root chain for a top-level atom.
  void add(const Node& node) {
    const std::uint32_t index = push(node);
    if (doc_.open_.empty()) return link_root(index);
    Document::OpenList& parent = doc_.open_.back();
    Node& list = doc_.nodes_[parent.list];
    if (parent.last_child == kNoNode) list.first_child = index; else doc_.nodes_[parent.last_child].next_sibling = index;
    parent.last_child = index;
    ++list.child_count;
  }

  void open_list(const char* p) {
    Node list;
    list.kind = NodeKind::list;
    list.text = std::string_view(p, 1);
    std::uint32_t index;
    if (doc_.open_.empty()) {
      // Top-level lists join the root chain only when complete.
      index = push(list);
      root_start_ = index;
    } else {
      index = doc_.node_count_;
      add(list);
    }
    doc_.open_.push_back({index, kNoNode});
  }

  void close_list(const char* p) {
    const std::uint32_t index = doc_.open_.back().list;
    Node& list = doc_.nodes_[index];
    list.text = std::string_view(list.text.data(), static_cast<std::size_t>(p + 1 - list.text.data()));
    doc_.open_.pop_back();
    if (doc_.open_.empty()) link_root(index);
  }

  Status quoted(const char*& p) {
    const char* open_quote = p++;
    bool escaped = false;
    const char* start = p;
    while (p < end_ && *p != '"') {
      if (*p == '\0') return fail(p, "NUL byte");
      if (*p == '\\' && p + 1 < end_ && is_escapable(p[1])) {
        escaped = true;
        ++p;
      }
      ++p;
    }
    if (p >= end_) return fail(open_quote, "unterminated quoted string");
    Node atom;
    atom.text = std::string_view(start, static_cast<std::size_t>(p - start));
    atom.quoted = true;
    atom.escaped = escaped;
    add(atom);
    ++p;
    return {};
  }

  const char* atom(const char* p) {
    const char* start = p;
    bool escaped = false;
    while (p < end_) {
      const ByteClass k = class_of(*p);
      if (k == ByteClass::atom || k == ByteClass::semicolon) {
        ++p;
      } else if (k == ByteClass::backslash) {
        const bool escape = p + 1 < end_ && is_escapable(p[1]);
        escaped |= escape;
        p += escape ? 2 : 1;
      } else {
        break;
      }
    }
    Node node;
    node.text = std::string_view(start, static_cast<std::size_t>(p - start));
    node.escaped = escaped;
    add(node);
    return p;
  }

  Document& doc_;
  const char* const begin_;
  const char* const end_;
  const std::size_t max_depth_;
  std::uint32_t last_root_ = kNoNode;
  std::uint32_t root_start_ = 0;  // node index where the current top-level list began
};

Status parse_sexp(std::string_view frame, Document& out, const SexpLimits& limits) {
  return SexpParser(frame, out, limits).run();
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
