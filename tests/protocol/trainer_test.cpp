#include <gtest/gtest.h>

#include "gaitforge/protocol/trainer.hpp"

namespace gaitforge::protocol {
namespace {

TEST(protocol_trainer, RoundTripOfEveryCommandKind) {
  const std::vector<TrainerCommand> commands = {
      SetPlayMode{"PlayOn"},
      KickOff{TrainerTeam::left},
      KickOff{TrainerTeam::none},
      DropBall{},
      SetBall{std::array<double, 3>{2, 0, 0.042}, std::nullopt},
      SetBall{std::array<double, 3>{1, 2, 0.04}, std::array<double, 3>{0, 0, 0}},
      SetAgent{{TrainerTeam::left, 3}, std::array<double, 3>{-5, 1, 0.5}, std::nullopt, std::nullopt, std::nullopt},
      SetAgent{{TrainerTeam::right, 1}, std::nullopt, std::array<double, 4>{-13, 0, 0.4, -90}, std::nullopt, std::nullopt},
      SetAgent{{TrainerTeam::left, 2}, std::nullopt, std::nullopt, 1.0, 40.0},
      SetAgent{},
      SelectPlayer{{TrainerTeam::left, 3}},
      SelectPlayer{},
      SelectPlayer{{std::nullopt, -1}},
      KillPlayer{{TrainerTeam::right, 11}},
      KillPlayer{},
      ReposPlayer{{TrainerTeam::left, 5}},
      ReposPlayer{},
      SetGameTime{12.5},
      SetScore{1, 2},
      RequestFullState{},
      KillSim{},
      GetAck{},
      MonitorInit{},
      UnknownTrainerCommand{"cheat", "(cheat 1)"},
  };
  std::string wire;
  write_trainer_commands(commands, wire);
  EXPECT_EQ(wire,
            "(playMode PlayOn)(kickOff Left)(kickOff None)(dropBall)(ball (pos 2 0 0.042))"
            "(ball (pos 1 2 0.04)(vel 0 0 0))(agent (team Left)(unum 3)(pos -5 1 0.5))"
            "(agent (team Right)(unum 1)(move -13 0 0.4 -90))(agent (team Left)(unum 2)(battery 1)(temperature 40))"
            "(agent)(select (team Left)(unum 3))(select)(select (unum -1))(kill (team Right)(unum 11))(kill)"
            "(repos (team Left)(unum 5))(repos)(time 12.5)(score (left 1)(right 2))(reqfullstate)(killsim)(getAck)"
            "(init)(cheat 1)");
  const TrainerCommands back = parse_trainer_commands(wire);
  EXPECT_FALSE(back.error);
  ASSERT_EQ(back.warnings.size(), 1u);
  EXPECT_EQ(back.commands, commands);
}

TEST(protocol_trainer, ReadsWhatRoboVizSends) {
  const TrainerCommands c = parse_trainer_commands(
      "(ball (pos 1.00 2.00 0.04) (vel 0.00 0.00 0.00))(playMode free_kick_left)"
      "(agent (team Left)(unum 3)(pos -5.00 1.00 0.50))(time 0)");
  EXPECT_TRUE(c.warnings.empty());
  ASSERT_EQ(c.commands.size(), 4u);
  EXPECT_EQ(std::get<SetBall>(c.commands[0]).vel_m_s, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(std::get<SetAgent>(c.commands[2]).pos_m, (std::array<double, 3>{-5, 1, 0.5}));
}

TEST(protocol_trainer, BadParametersAreWarnings) {
  const TrainerCommands c =
      parse_trainer_commands("(kickOff left)(score (left 1))(ball)(agent (team Blue)(unum 1))(playMode)(time)");
  EXPECT_TRUE(c.commands.empty());
  EXPECT_EQ(c.warnings.size(), 6u);
}

}  // namespace
}  // namespace gaitforge::protocol
