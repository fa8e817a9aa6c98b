// Zero-copy reader of the s-expression syntax the SimSpark server accepts (PROTOCOL.md §2.1):
// any number of top-level lists in one frame, atoms, quoted strings, backslash escapes, `;`
// comments. Nodes are views into the frame, which must outlive the Document.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gaitforge/error/expected.hpp"

namespace gaitforge::protocol {

inline constexpr std::uint32_t kNoNode = UINT32_MAX;

enum class NodeKind : std::uint8_t { atom, list };

// One atom or list. Lists link their children; siblings link forward.
struct Node {
  // atom: its bytes as written, without the surrounding quotes of a quoted string and with any
  // backslash escapes still in place (see unescape()); list: the bytes from `(` to `)` inclusive.
  std::string_view text;
  std::uint32_t first_child = kNoNode;  // lists only
  std::uint32_t next_sibling = kNoNode;
  std::uint32_t child_count = 0;        // lists only
  NodeKind kind = NodeKind::atom;
  bool quoted = false;   // atom written as "..."
  bool escaped = false;  // atom contains a backslash escape
};

struct SexpLimits {
  // Deeper nesting is an error. Real frames nest at most about 12 (monitor scene trees).
  std::uint32_t max_depth = 256;
};

// The parse of one frame. Only complete top-level expressions are kept: what the real server
// executes. `error` tells why parsing stopped early, if it did; everything before it is usable.
//
// Documented results (all keep the complete expressions before the offending byte):
//   stray `)` at depth 0         -> error "unbalanced ')'" at that byte, parsing stops
//   `(` not closed at frame end  -> error "unclosed '('" at that `(`, the partial list dropped
//   unterminated `"`             -> error "unterminated quoted string" at the `"`
//   NUL byte                     -> error "NUL byte" at it, parsing stops there
//   nesting deeper than limit    -> error "nesting too deep" at the `(`, parsing stops
//   `'` (sfsexp's quote prefix)  -> error "quote prefix not supported", parsing stops
//   other control bytes (0x01-0x1F except TAB/LF/CR, 0x7F) -> error "control byte", stops
//   empty frame, only whitespace/comments -> no roots, no error
class Document {
 public:
  class ListView;

  // A light handle to one node of this document.
  class NodeRef {
   public:
    NodeRef() = default;
    NodeRef(const Document* doc, std::uint32_t index) : doc_(doc), index_(index) {}

    bool valid() const { return doc_ != nullptr && index_ != kNoNode; }
    const Node& node() const { return doc_->nodes_[index_]; }
    std::uint32_t index() const { return index_; }
    bool is_atom() const { return node().kind == NodeKind::atom; }
    bool is_list() const { return node().kind == NodeKind::list; }
    std::string_view text() const { return node().text; }
    // Byte offset of this node in the frame (of the `(` for lists, of the first byte or the
    // opening quote for atoms).
    std::size_t offset() const {
      return static_cast<std::size_t>(node().text.data() - doc_->frame_.data()) - (node().quoted ? 1 : 0);
    }
    // List: number of children. Atom: 0.
    std::uint32_t size() const { return node().child_count; }
    // The list's children; empty for atoms.
    ListView children() const;
    // The first child if it is an atom (a predicate's name), else "".
    std::string_view head() const {
      const Node& n = node();
      if (n.first_child == kNoNode) return {};
      const Node& first = doc_->nodes_[n.first_child];
      return first.kind == NodeKind::atom ? first.text : std::string_view{};
    }
    // The i-th child (O(i)), or an invalid NodeRef.
    NodeRef child(std::uint32_t i) const {
      if (i >= node().child_count) return {};
      std::uint32_t at = node().first_child;
      while (i-- > 0) at = doc_->nodes_[at].next_sibling;
      return {doc_, at};
    }
    NodeRef next() const { return {doc_, node().next_sibling}; }

   private:
    const Document* doc_ = nullptr;
    std::uint32_t index_ = kNoNode;
  };

  // Forward range over siblings.
  class ListView {
   public:
    class iterator {
     public:
      using iterator_category = std::forward_iterator_tag;
      using value_type = NodeRef;
      using difference_type = std::ptrdiff_t;
      using pointer = void;
      using reference = NodeRef;
      iterator() = default;
      iterator(const Document* doc, std::uint32_t index) : doc_(doc), index_(index) {}
      NodeRef operator*() const { return {doc_, index_}; }
      iterator& operator++() {
        index_ = doc_->nodes_[index_].next_sibling;
        return *this;
      }
      iterator operator++(int) {
        iterator old = *this;
        ++*this;
        return old;
      }
      friend bool operator==(const iterator& a, const iterator& b) { return a.index_ == b.index_; }

     private:
      const Document* doc_ = nullptr;
      std::uint32_t index_ = kNoNode;
    };
    ListView(const Document* doc, std::uint32_t first) : doc_(doc), first_(first) {}
    iterator begin() const { return {doc_, first_}; }
    iterator end() const { return {doc_, kNoNode}; }
    bool empty() const { return first_ == kNoNode; }

   private:
    const Document* doc_;
    std::uint32_t first_;
  };

  // The complete top-level expressions (lists and atoms), in frame order.
  ListView roots() const { return {this, first_root_}; }
  std::size_t root_count() const { return root_count_; }
  std::span<const Node> nodes() const { return {nodes_.data(), node_count_}; }
  std::string_view frame() const { return frame_; }
  // Why parsing stopped early; nullopt if the whole frame was read.
  const std::optional<Error>& error() const { return error_; }

 private:
  friend Status parse_sexp(std::string_view frame, Document& doc, const SexpLimits& limits);
  std::string_view frame_;
  std::vector<Node> nodes_;  // grows to the high-water mark; node_count_ are in use
  std::uint32_t node_count_ = 0;
  std::uint32_t first_root_ = kNoNode;
  std::size_t root_count_ = 0;
  std::optional<Error> error_;
};

inline Document::ListView Document::NodeRef::children() const { return {doc_, node().first_child}; }

// Parses `frame` into `out`, reusing its storage (no allocation once warmed up). Returns the same
// error as out.error(); out holds the complete expressions before it either way.
Status parse_sexp(std::string_view frame, Document& out, const SexpLimits& limits = {});
Document parse_sexp(std::string_view frame, const SexpLimits& limits = {});

// An atom's value with backslash escapes resolved. Returns node.text itself when there are none;
// otherwise writes into `scratch` and returns a view of it.
std::string_view unescape(const Node& atom, std::string& scratch);

// --- numbers (no allocation, no locale) ---

// C atof(): the longest numeric prefix ("+1", ".5", "1e-3", "inf", "nan", "0x1p3" accepted);
// no numeric prefix gives 0, as the real server reads a non-numeric parameter. Overflow gives
// +-inf, underflow +-0.
double to_double_lenient(std::string_view atom);
// The whole atom must be a finite decimal number ("+1", ".5", "1e-3" accepted; "inf", "nan",
// "1x", "" rejected).
std::optional<double> to_double_strict(std::string_view atom);
// atof() then a cast toward zero, as the server reads integers ("3.7" -> 3); NaN gives 0 and
// values outside int's range are clamped (where C would be undefined).
int to_int_lenient(std::string_view atom);
// The whole atom must be a decimal integer, optionally signed, that fits an int.
std::optional<int> to_int_strict(std::string_view atom);

enum class NumberMode : std::uint8_t {
  lenient,  // as the real server: non-numeric -> 0
  strict,   // non-numeric is an error
};

}  // namespace gaitforge::protocol
