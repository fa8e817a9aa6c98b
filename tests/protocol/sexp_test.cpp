#include <gtest/gtest.h>

#include "gaitforge/protocol/sexp.hpp"

namespace gaitforge::protocol {
namespace {

std::vector<std::string> heads(const Document& doc) {
  std::vector<std::string> out;
  for (auto root : doc.roots()) out.emplace_back(root.is_list() ? root.head() : root.text());
  return out;
}

TEST(protocol_sexp, ReadsConcatenatedAndSpacedTopLevelLists) {
  const Document a = parse_sexp("(he1 1.0)(he2 -0.5)");
  const Document b = parse_sexp("(he1 1.0) \t\r\n(he2 -0.5)\n");
  EXPECT_FALSE(a.error());
  EXPECT_FALSE(b.error());
  EXPECT_EQ(heads(a), (std::vector<std::string>{"he1", "he2"}));
  EXPECT_EQ(heads(b), heads(a));
  EXPECT_EQ((*a.roots().begin()).child(1).text(), "1.0");
}

TEST(protocol_sexp, NodesAreViewsIntoTheFrame) {
  const std::string frame = "(HJ (n hj1) (ax -0.00))";
  const Document doc = parse_sexp(frame);
  const auto hj = *doc.roots().begin();
  EXPECT_EQ(hj.text(), frame);
  const auto ax = hj.child(2);
  EXPECT_EQ(ax.text(), "(ax -0.00)");
  EXPECT_EQ(ax.offset(), 12u);
  EXPECT_EQ(ax.child(1).text().data(), frame.data() + 16);
  EXPECT_EQ(hj.size(), 3u);
}

TEST(protocol_sexp, AtomsUseTheSpecCharacterSet) {
  const Document doc = parse_sexp("(a !#$%&*+,-./:<=>?@[]^_`{|}~ \xc3\xa9t\xc3\xa9 x;y)");
  ASSERT_FALSE(doc.error());
  const auto list = *doc.roots().begin();
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list.child(1).text(), "!#$%&*+,-./:<=>?@[]^_`{|}~");
  EXPECT_EQ(list.child(2).text(), "\xc3\xa9t\xc3\xa9");
  EXPECT_EQ(list.child(3).text(), "x;y");  // ';' inside an atom is no comment
}

TEST(protocol_sexp, CommentsRunToTheEndOfTheLine) {
  const Document doc = parse_sexp("; leading\n(syn) ; (he1 1)\n(pass)");
  EXPECT_FALSE(doc.error());
  EXPECT_EQ(heads(doc), (std::vector<std::string>{"syn", "pass"}));
}

TEST(protocol_sexp, QuotedStringsAndEscapes) {
  const Document doc = parse_sexp(R"x((say "hello (world)" a\(b "q\"x"))x");
  ASSERT_FALSE(doc.error());
  const auto list = *doc.roots().begin();
  ASSERT_EQ(list.size(), 4u);
  EXPECT_TRUE(list.child(1).node().quoted);
  EXPECT_EQ(list.child(1).text(), "hello (world)");
  EXPECT_EQ(list.child(1).offset(), 5u);
  std::string scratch;
  EXPECT_EQ(unescape(list.child(2).node(), scratch), "a(b");
  EXPECT_EQ(unescape(list.child(3).node(), scratch), "q\"x");

  const Document leading = parse_sexp(R"((\(x a\b))");  // escape at the start; \b stays literal
  ASSERT_FALSE(leading.error());
  const auto l = *leading.roots().begin();
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(unescape(l.child(0).node(), scratch), "(x");
  EXPECT_EQ(unescape(l.child(1).node(), scratch), "a\\b");
}

TEST(protocol_sexp, NestedListsAndEmptyList) {
  const Document doc = parse_sexp("((a (b ()) c))");
  ASSERT_FALSE(doc.error());
  const auto outer = *doc.roots().begin();
  EXPECT_EQ(outer.head(), "");  // starts with a list
  const auto inner = outer.child(0);
  EXPECT_EQ(inner.head(), "a");
  EXPECT_EQ(inner.child(1).child(1).size(), 0u);
  EXPECT_TRUE(inner.child(1).child(1).is_list());
}

TEST(protocol_sexp, ReuseGivesTheSameResult) {
  Document doc;
  parse_sexp("(a b c)(d (e f))", doc);
  const std::size_t nodes = doc.nodes().size();
  parse_sexp("(x)", doc);
  EXPECT_EQ(doc.root_count(), 1u);
  parse_sexp("(a b c)(d (e f))", doc);
  EXPECT_EQ(doc.nodes().size(), nodes);
  EXPECT_EQ(heads(doc), (std::vector<std::string>{"a", "d"}));
}

TEST(protocol_sexp, DepthLimitIsConfigurable) {
  EXPECT_FALSE(parse_sexp("((((x))))", SexpLimits{4}).error());
  const Document doc = parse_sexp("(ok)((((x))))", SexpLimits{3});
  ASSERT_TRUE(doc.error());
  EXPECT_EQ(doc.error()->offset(), 7u);
  EXPECT_EQ(doc.error()->message(), "nesting too deep");
  EXPECT_EQ(heads(doc), std::vector<std::string>{"ok"});
}

}  // namespace
}  // namespace gaitforge::protocol
