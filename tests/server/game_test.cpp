#include "gaitforge/server/game.hpp"

#include <gtest/gtest.h>

namespace gaitforge::server {
namespace {

constexpr double kStep = 0.02;

FieldView ball_at(double x, double y, double z = 0.042) {
  FieldView view;
  view.ball_m = {x, y, z};
  return view;
}

Game playing_game(RuleSettings rules = {}) {
  Game game(rules, FieldSettings{});
  game.kick_off(TeamSide::left, true);
  game.set_play_mode(PlayMode::play_on);
  return game;
}

TEST(ServerGame, ClockStandsStillBeforeKickOffAndRunsOtherwise) {
  Game game(RuleSettings{}, FieldSettings{});
  for (int i = 0; i < 10; ++i) game.update(ball_at(0, 0), kStep);
  EXPECT_EQ(game.game_time_s(), 0.0);
  game.kick_off(TeamSide::none, true);
  EXPECT_EQ(game.play_mode(), PlayMode::kick_off_left);
  for (int i = 0; i < 10; ++i) game.update(ball_at(0, 0), kStep);
  EXPECT_NEAR(game.game_time_s(), 0.2, 1e-12);
}

TEST(ServerGame, BeforeKickOffPushesPlayersOffTheOpponentHalf) {
  Game game(RuleSettings{}, FieldSettings{});
  FieldView view = ball_at(0, 0);
  view.players = {{TeamSide::left, 1, {3.0, 1.0, 0.4}}, {TeamSide::right, 2, {-1.0, -4.0, 0.4}},
                  {TeamSide::left, 3, {-6.0, 0.0, 0.4}}};
  const RefereeOrders orders = game.update(view, kStep);
  ASSERT_EQ(orders.moves.size(), 2u);
  EXPECT_EQ(orders.moves[0].unum, 1);
  EXPECT_DOUBLE_EQ(orders.moves[0].xy_m.x(), -2.5);
  EXPECT_DOUBLE_EQ(orders.moves[0].xy_m.y(), 1.0);
  EXPECT_EQ(orders.moves[1].side, TeamSide::right);
  EXPECT_DOUBLE_EQ(orders.moves[1].xy_m.x(), 2.5);
}

TEST(ServerGame, KickOffKeepsDefendersOutOfTheCircleAndATouchStartsPlay) {
  Game game(RuleSettings{}, FieldSettings{});
  game.kick_off(TeamSide::left, true);
  FieldView view = ball_at(0, 0);
  view.players = {{TeamSide::left, 1, {0.5, 0.0, 0.4}}, {TeamSide::right, 1, {1.0, 0.5, 0.4}}};
  RefereeOrders orders = game.update(view, kStep);
  ASSERT_EQ(orders.moves.size(), 1u);  // the kicker may stand in the circle
  EXPECT_EQ(orders.moves[0].side, TeamSide::right);
  EXPECT_DOUBLE_EQ(orders.moves[0].xy_m.x(), 2.5);
  view.touches = {{TeamSide::left, 1}};
  game.update(view, kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::play_on);
}

TEST(ServerGame, KickOffWithoutTouchDropsTheBallAfterFifteenSeconds) {
  Game game(RuleSettings{}, FieldSettings{});
  game.kick_off(TeamSide::right, true);
  int cycles = 0;
  while (game.play_mode() == PlayMode::kick_off_right && cycles < 2000) {
    game.update(ball_at(0, 0), kStep);
    ++cycles;
  }
  EXPECT_EQ(game.play_mode(), PlayMode::play_on);
  EXPECT_NEAR(cycles * kStep, 15.0, 0.03);
}

TEST(ServerGame, BallIntoTheRightGoalScoresForLeftAndTheRightTeamKicksOffAfterThePause) {
  Game game = playing_game();
  game.update(ball_at(14.9, 0.2, 0.1), kStep);
  game.update(ball_at(15.2, 0.3, 0.1), kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::goal_left);
  EXPECT_EQ(game.score_left(), 1);
  EXPECT_EQ(game.score_right(), 0);
  RefereeOrders orders;
  for (int i = 0; i < 200 && game.play_mode() == PlayMode::goal_left; ++i) {
    orders = game.update(ball_at(15.3, 0.3, 0.1), kStep);
  }
  EXPECT_EQ(game.play_mode(), PlayMode::kick_off_right);
  ASSERT_TRUE(orders.ball_m.has_value());
  EXPECT_EQ(*orders.ball_m, Eigen::Vector3d(0, 0, 0.042));
}

TEST(ServerGame, BallOverTheSideLineGivesAKickInToTheOtherTeamOnTheLine) {
  Game game = playing_game();
  FieldView view = ball_at(4.0, 9.9);
  view.touches = {{TeamSide::right, 4}};
  game.update(view, kStep);
  const RefereeOrders orders = game.update(ball_at(4.1, 10.1), kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::kick_in_left);
  ASSERT_TRUE(orders.ball_m.has_value());
  EXPECT_DOUBLE_EQ(orders.ball_m->x(), 4.0);
  EXPECT_DOUBLE_EQ(orders.ball_m->y(), 10.0 - 0.042);
}

TEST(ServerGame, BallOverAGoalLineWideOfTheGoalIsAGoalKickOrACorner) {
  {
    Game game = playing_game();
    FieldView view = ball_at(14.9, 5.0);
    view.touches = {{TeamSide::left, 9}};  // attacker last
    game.update(view, kStep);
    const RefereeOrders orders = game.update(ball_at(15.1, 5.0), kStep);
    EXPECT_EQ(game.play_mode(), PlayMode::goal_kick_right);
    EXPECT_EQ(*orders.ball_m, Eigen::Vector3d(14.0, 0.0, 0.042));
  }
  {
    Game game = playing_game();
    FieldView view = ball_at(-14.9, -5.0);
    view.touches = {{TeamSide::left, 2}};  // defender last
    game.update(view, kStep);
    const RefereeOrders orders = game.update(ball_at(-15.1, -5.0), kStep);
    EXPECT_EQ(game.play_mode(), PlayMode::corner_kick_right);
    EXPECT_NEAR(orders.ball_m->x(), -(15.0 - 0.042), 1e-12);
    EXPECT_NEAR(orders.ball_m->y(), -(22.1 / 4.0 - 0.042), 1e-12);
  }
}

TEST(ServerGame, SetPiecePauseClearsOpponentsThenATouchGivesPlayOn) {
  Game game = playing_game();
  game.update(ball_at(4.0, 9.9), kStep);
  game.update(ball_at(4.0, 10.2), kStep);  // nobody touched: kick-in left
  ASSERT_EQ(game.play_mode(), PlayMode::kick_in_left);
  FieldView view = ball_at(4.0, 9.958);
  view.players = {{TeamSide::right, 5, {4.5, 9.0, 0.4}}, {TeamSide::left, 7, {4.2, 9.0, 0.4}}};
  const RefereeOrders orders = game.update(view, kStep);
  ASSERT_EQ(orders.moves.size(), 1u);
  EXPECT_EQ(orders.moves[0].side, TeamSide::right);
  EXPECT_DOUBLE_EQ(orders.moves[0].xy_m.x(), 4.0 + 2.5);
  for (int i = 0; i < 60; ++i) game.update(ball_at(4.0, 9.958), kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::kick_in_left);
  view.touches = {{TeamSide::left, 7}};
  game.update(view, kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::play_on);
}

TEST(ServerGame, HalfTimeAndGameOver) {
  RuleSettings rules;
  rules.half_time_s = 1.0;
  Game game = playing_game(rules);
  for (int i = 0; i < 60; ++i) game.update(ball_at(0, 0), kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::before_kick_off);
  EXPECT_EQ(game.half(), 2);
  EXPECT_DOUBLE_EQ(game.game_time_s(), 1.0);
  game.kick_off(TeamSide::none, true);
  EXPECT_EQ(game.play_mode(), PlayMode::kick_off_right);  // the other team starts the second half
  game.set_play_mode(PlayMode::play_on);
  for (int i = 0; i < 60; ++i) game.update(ball_at(0, 0), kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::game_over);
}

TEST(ServerGame, RefereeOffLeavesThePlayModeAloneButTheClockRuns) {
  RuleSettings rules;
  rules.referee = false;
  Game game = playing_game(rules);
  FieldView view = ball_at(20.0, 0.0);
  view.players = {{TeamSide::left, 1, {5.0, 0.0, 0.4}}};
  const RefereeOrders orders = game.update(view, kStep);
  EXPECT_TRUE(orders.moves.empty());
  EXPECT_FALSE(orders.ball_m.has_value());
  EXPECT_EQ(game.play_mode(), PlayMode::play_on);
  EXPECT_NEAR(game.game_time_s(), kStep, 1e-12);
}

TEST(ServerGame, PassNeedsAStillBallCloseByAndNoOpponentNear) {
  Game game = playing_game();
  FieldView view = ball_at(1.0, 0.0);
  view.players = {{TeamSide::left, 1, {0.7, 0.0, 0.4}}, {TeamSide::right, 1, {1.5, 0.0, 0.4}}};
  EXPECT_FALSE(game.request_pass(TeamSide::left, {0.7, 0.0, 0.4}, view));  // opponent 0.5 m away
  view.players[1].torso_m = {3.0, 0.0, 0.4};
  EXPECT_FALSE(game.request_pass(TeamSide::left, {0.0, 0.0, 0.4}, view));  // 1 m from the ball
  EXPECT_TRUE(game.request_pass(TeamSide::left, {0.7, 0.0, 0.4}, view));
  EXPECT_EQ(game.play_mode(), PlayMode::pass_left);
  for (int i = 0; i < 201 && game.play_mode() == PlayMode::pass_left; ++i) game.update(view, kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::play_on);
}

TEST(ServerGame, TheOpponentsPassModeLeavesATeamsRetryWaitStanding) {
  Game game = playing_game();
  FieldView left_pass = ball_at(1.0, 0.0);
  left_pass.players = {{TeamSide::left, 1, {0.7, 0.0, 0.4}}, {TeamSide::right, 1, {5.3, 0.0, 0.4}}};
  ASSERT_TRUE(game.request_pass(TeamSide::left, {0.7, 0.0, 0.4}, left_pass));
  left_pass.touches = {{TeamSide::left, 1}};
  game.update(left_pass, kStep);
  ASSERT_EQ(game.play_mode(), PlayMode::play_on);
  const double left_ended_s = game.game_time_s();
  left_pass.touches.clear();

  FieldView right_pass = ball_at(5.0, 0.0);
  right_pass.players = {{TeamSide::left, 1, {0.7, 0.0, 0.4}}, {TeamSide::right, 1, {5.3, 0.0, 0.4}}};
  game.update(right_pass, kStep);
  ASSERT_TRUE(game.request_pass(TeamSide::right, {5.3, 0.0, 0.4}, right_pass));
  right_pass.touches = {{TeamSide::right, 1}};
  game.update(right_pass, kStep);
  ASSERT_EQ(game.play_mode(), PlayMode::play_on);

  for (int i = 0; i < 3; ++i) game.update(left_pass, kStep);
  EXPECT_FALSE(game.request_pass(TeamSide::left, {0.7, 0.0, 0.4}, left_pass));
  double allowed_s = -1.0;
  for (int i = 0; i < 200 && allowed_s < 0.0; ++i) {
    if (game.request_pass(TeamSide::left, {0.7, 0.0, 0.4}, left_pass)) allowed_s = game.game_time_s();
    game.update(left_pass, kStep);
  }
  EXPECT_NEAR(allowed_s - left_ended_s, 3.0, kStep);
}

TEST(ServerGame, DropBallKeepsTheBallOutOfThePenaltyAreaAndClearsBothTeams) {
  Game game = playing_game();
  FieldView view = ball_at(14.5, 1.0);
  view.players = {{TeamSide::left, 1, {13.0, 1.0, 0.4}}, {TeamSide::right, 1, {13.5, 1.0, 0.4}}};
  const RefereeOrders orders = game.drop_ball(view);
  EXPECT_EQ(game.play_mode(), PlayMode::play_on);
  EXPECT_DOUBLE_EQ(orders.ball_m->x(), 13.2);
  ASSERT_EQ(orders.moves.size(), 2u);
  EXPECT_DOUBLE_EQ(orders.moves[0].xy_m.x(), 13.2 - 2.5);
  // 2.5 m towards +x would be beyond the goal line: moved along y instead.
  EXPECT_DOUBLE_EQ(orders.moves[1].xy_m.x(), 13.5);
  EXPECT_DOUBLE_EQ(orders.moves[1].xy_m.y(), 1.0 - 2.5);
}

TEST(ServerGame, TheTrainersDropBallRepositionsSafely) {
  Game game = playing_game();
  FieldView view = ball_at(0.0, 0.5);
  // The left player's cleared place, 2.5 m behind the ball, is where a right player stands.
  view.players = {{TeamSide::left, 1, {0.3, 0.5, 0.4}}, {TeamSide::right, 2, {-2.5, 0.5, 0.4}}};
  const RefereeOrders orders = game.drop_ball(view);
  ASSERT_EQ(orders.moves.size(), 1u);
  EXPECT_EQ(orders.moves[0].unum, 1);
  const Eigen::Vector2d occupied(-2.5, 0.5);
  EXPECT_GT((orders.moves[0].xy_m - occupied).norm(), 0.4) << orders.moves[0].xy_m.transpose();
}

}  // namespace
}  // namespace gaitforge::server
