// The bad-frame corpus and its documented results (README "Bad input").
#include <gtest/gtest.h>

#include "gaitforge/protocol/effector.hpp"
#include "gaitforge/protocol/framing.hpp"
#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/protocol/percept.hpp"
#include "gaitforge/protocol/sexp.hpp"
#include "gaitforge/protocol/trainer.hpp"

namespace gaitforge::protocol {
namespace {

const HingeCommand* hinge(const AgentCommands& c, std::size_t i) {
  return i < c.commands.size() ? std::get_if<HingeCommand>(&c.commands[i]) : nullptr;
}

TEST(protocol_bad_frames, StrayCloseKeepsEarlierCommands) {
  const std::string frame = "(he1 1)(he2 2))(lae1 3)";
  const AgentCommands c = parse_agent_commands(frame);
  ASSERT_EQ(c.commands.size(), 2u);
  EXPECT_EQ(hinge(c, 1)->velocity_rad_s, 2.0);
  ASSERT_TRUE(c.error);
  EXPECT_EQ(c.error->offset(), 14u);
  EXPECT_EQ(c.error->message(), "unbalanced ')'");
}

TEST(protocol_bad_frames, UnclosedListDropsOnlyTheTail) {
  const AgentCommands c = parse_agent_commands("(he1 1)(syn)(he2 (2");
  ASSERT_EQ(c.commands.size(), 2u);
  ASSERT_TRUE(c.error);
  EXPECT_EQ(c.error->offset(), 12u);
  EXPECT_EQ(c.error->message(), "unclosed '('");
}

TEST(protocol_bad_frames, TruncatedPayloadIsAnUnclosedList) {
  const std::string full = "(time (now 0.82))(GS (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff))";
  Percept p;
  const Status s = parse_percept(std::string_view(full).substr(0, full.size() - 3), p);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message(), "unclosed '('");
  EXPECT_EQ(s.error().offset(), 17u);
  EXPECT_EQ(p.time_s, 0.82);
  EXPECT_FALSE(p.game_state);
}

TEST(protocol_bad_frames, NulEndsTheFrame) {
  const std::string frame("(he1 1)(he2\0 2)(he3 1)", 22);
  const AgentCommands c = parse_agent_commands(frame);
  ASSERT_EQ(c.commands.size(), 1u);
  ASSERT_TRUE(c.error);
  EXPECT_EQ(c.error->offset(), 11u);
  EXPECT_EQ(c.error->message(), "NUL byte");
}

TEST(protocol_bad_frames, HugeLengthPrefixIsAnErrorNotAnAllocation) {
  FrameDecoder decoder;
  decoder.feed(std::string("\x7f\xff\xff\xff(syn)", 9));
  EXPECT_FALSE(decoder.next());
  EXPECT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.buffered_bytes(), 0u);
}

TEST(protocol_bad_frames, DeepNestingStopsAtTheDepthLimit) {
  const std::string frame = "(syn)" + std::string(100000, '(');
  const AgentCommands c = parse_agent_commands(frame);
  ASSERT_EQ(c.commands.size(), 1u);
  ASSERT_TRUE(c.error);
  EXPECT_EQ(c.error->message(), "nesting too deep");
  EXPECT_EQ(c.error->offset(), 5u + SexpLimits{}.max_depth);
  EXPECT_FALSE(parse_percept(frame).ok());
  EXPECT_FALSE(parse_monitor_frame(frame).ok());
  EXPECT_TRUE(parse_trainer_commands(frame).error);
}

TEST(protocol_bad_frames, NonNumericNumbersReadAsZeroOrFailStrictly) {
  const AgentCommands lenient = parse_agent_commands("(he1 abc)(beam x 1 2)");
  ASSERT_EQ(lenient.commands.size(), 2u);
  EXPECT_EQ(hinge(lenient, 0)->velocity_rad_s, 0.0);
  EXPECT_EQ(std::get<BeamCommand>(lenient.commands[1]), (BeamCommand{0, 1, 2}));
  EXPECT_TRUE(lenient.warnings.empty());

  const AgentCommands strict = parse_agent_commands("(he1 abc)(he2 1)", {NumberMode::strict, {}});
  ASSERT_EQ(strict.commands.size(), 1u);
  ASSERT_EQ(strict.warnings.size(), 1u);
  EXPECT_EQ(strict.warnings[0].offset(), 0u);

  EXPECT_FALSE(parse_percept("(time (now x))").ok());
  EXPECT_EQ(parse_percept("(time (now x))", {NumberMode::lenient, {}})->time_s, 0.0);
}

TEST(protocol_bad_frames, EmptyFrameIsNothing) {
  EXPECT_EQ(parse_sexp("").root_count(), 0u);
  EXPECT_FALSE(parse_sexp("").error());
  const AgentCommands c = parse_agent_commands("");
  EXPECT_TRUE(c.commands.empty());
  EXPECT_FALSE(c.error);
  const auto p = parse_percept("");
  ASSERT_TRUE(p.ok());
  EXPECT_FALSE(p->time_s);
  EXPECT_FALSE(parse_monitor_frame("").ok());
  FrameDecoder decoder;
  decoder.feed(std::string(4, '\0'));
  EXPECT_EQ(decoder.next(), std::string_view{});
}

TEST(protocol_bad_frames, VeryLongAtomsAreViewsNotCopies) {
  const std::string atom(1 << 20, 'a');
  const std::string frame = "(say " + atom + ")(" + atom + " 1)";
  const Document doc = parse_sexp(frame);
  ASSERT_FALSE(doc.error());
  EXPECT_EQ(doc.nodes().size(), 6u);
  EXPECT_EQ((*doc.roots().begin()).child(1).text().size(), atom.size());
  const AgentCommands c = parse_agent_commands(frame);
  ASSERT_EQ(c.commands.size(), 2u);
  EXPECT_EQ(std::get<SayCommand>(c.commands[0]).message.size(), atom.size());
  EXPECT_EQ(std::get<UnknownCommand>(c.commands[1]).name.size(), atom.size());
}

TEST(protocol_bad_frames, OtherMalformedBytes) {
  struct Case {
    std::string frame;
    std::size_t offset;
    std::string_view reason;
    std::size_t complete;
  };
  const std::vector<Case> cases = {
      {"(a)(b \"open", 6, "unterminated quoted string", 1},
      {"(a)'(b)", 3, "quote prefix not supported", 1},
      {"(a)(b \x01)", 6, "control byte", 1},
      {")", 0, "unbalanced ')'", 0},
      {"(", 0, "unclosed '('", 0},
  };
  for (const Case& c : cases) {
    const Document doc = parse_sexp(c.frame);
    ASSERT_TRUE(doc.error()) << c.frame;
    EXPECT_EQ(doc.error()->offset(), c.offset) << c.frame;
    EXPECT_EQ(doc.error()->message(), c.reason) << c.frame;
    EXPECT_EQ(doc.root_count(), c.complete) << c.frame;
  }
}

TEST(protocol_bad_frames, TypedParsersRejectMalformedKnownPredicates) {
  EXPECT_EQ(parse_percept("(time (now 1))(HJ (n hj1))").error().offset(), 14u);
  EXPECT_FALSE(parse_percept("(See (B (pol 1 2)))").ok());
  EXPECT_FALSE(parse_monitor_frame("((time 0))(RSG 0 1)((nd TRF (SLT 1 2 3)))").ok());
  EXPECT_FALSE(parse_monitor_frame("((time 0))(XYZ 0 1)(())").ok());
  const AgentCommands c = parse_agent_commands("(beam 1 2)(he1)(scene)(init (unum x))");
  EXPECT_TRUE(c.commands.size() == 1u);  // lenient: (unum x) reads as 0
  EXPECT_EQ(c.warnings.size(), 3u);
}

}  // namespace
}  // namespace gaitforge::protocol
