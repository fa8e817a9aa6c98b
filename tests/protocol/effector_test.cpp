#include <gtest/gtest.h>

#include "gaitforge/protocol/effector.hpp"

namespace gaitforge::protocol {
namespace {

std::string written(const std::vector<AgentCommand>& commands) {
  std::string out;
  write_agent_commands(commands, out);
  return out;
}

TEST(protocol_effector, RoundTripOfEveryCommandKind) {
  const std::vector<AgentCommand> commands = {
      SceneCommand{"rsg/agent/nao/nao_hetero.rsg", 3},
      SceneCommand{"rsg/agent/nao/nao.rsg", std::nullopt},
      InitCommand{7, "MyTeam"},
      InitCommand{std::nullopt, "Other"},
      InitCommand{},
      HingeCommand{"lle4", -2.5},
      HingeCommand{"he1", 0.1},
      HingeCommand{"rle7", 1e-05},
      BeamCommand{-5.2, 0.0, 45.0},
      SayCommand{"P12x3.5y-2"},
      SynCommand{},
      PassCommand{},
      UnknownCommand{"kick", "(kick 1 2)"},
  };
  const std::string wire = written(commands);
  EXPECT_EQ(wire,
            "(scene rsg/agent/nao/nao_hetero.rsg 3)(scene rsg/agent/nao/nao.rsg)(init (unum 7)(teamname MyTeam))"
            "(init (teamname Other))(init)(lle4 -2.5)(he1 0.1)(rle7 1e-05)(beam -5.2 0 45)(say P12x3.5y-2)(syn)"
            "(pass)(kick 1 2)");
  const AgentCommands back = parse_agent_commands(wire);
  EXPECT_FALSE(back.error);
  ASSERT_EQ(back.warnings.size(), 1u);  // the unknown kick
  EXPECT_EQ(back.warnings[0].message(), "unknown command");
  EXPECT_EQ(back.commands, commands);
}

TEST(protocol_effector, InitSubListsInAnyOrder) {
  const AgentCommands c = parse_agent_commands("(init (teamname MyTeam)(unum 0))");
  ASSERT_EQ(c.commands.size(), 1u);
  EXPECT_EQ(std::get<InitCommand>(c.commands[0]), (InitCommand{0, "MyTeam"}));
}

TEST(protocol_effector, LeniencyOfTheRealServer) {
  // Top-level atoms and lists headed by a list are skipped silently; extra parameters ignored;
  // integers given as 3.7 read as 3.
  const AgentCommands c =
      parse_agent_commands("stray ((he1 1)) (he1 1.5 extra)(scene rsg/agent/nao/nao_hetero.rsg 3.7)(syn junk)");
  EXPECT_FALSE(c.error);
  EXPECT_TRUE(c.warnings.empty());
  ASSERT_EQ(c.commands.size(), 3u);
  EXPECT_EQ(std::get<HingeCommand>(c.commands[0]), (HingeCommand{"he1", 1.5}));
  EXPECT_EQ(std::get<SceneCommand>(c.commands[1]).robot_type, 3);
  EXPECT_TRUE(std::holds_alternative<SynCommand>(c.commands[2]));
}

TEST(protocol_effector, HingeNamesAreThoseOfTheNao) {
  for (const char* name : {"he1", "he2", "lae1", "rae4", "lle1", "rle6", "lle7", "rle7"}) {
    EXPECT_TRUE(is_hinge_effector(name)) << name;
  }
  for (const char* name : {"he3", "lae5", "lle8", "xle1", "lxe1", "lle", "hinge", "lle10", "lle0"}) {
    EXPECT_FALSE(is_hinge_effector(name)) << name;
  }
}

TEST(protocol_effector, MissingParametersAreWarningsAndTheCommandIsDropped) {
  const AgentCommands c = parse_agent_commands("(he1)(beam 1 2)(say)(scene)(say (x))(he2 (1))(syn)");
  ASSERT_EQ(c.commands.size(), 1u);
  EXPECT_EQ(c.warnings.size(), 6u);
  EXPECT_EQ(c.warnings[1].offset(), 5u);
}

}  // namespace
}  // namespace gaitforge::protocol
