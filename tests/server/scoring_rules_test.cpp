// The scoring restrictions as the game applies them: which goals count and what replaces the
// others (WORLD.md §5.4, §5.5, §5.9).
#include <gtest/gtest.h>

#include "gaitforge/server/game.hpp"

namespace gaitforge::server {
namespace {

constexpr double kStep = 0.02;

FieldView ball_at(double x, double y, int agents = 3) {
  FieldView view;
  view.ball_m = {x, y, 0.1};
  view.connected_agents = agents;
  return view;
}

FieldView touched(FieldView view, TeamSide side, int unum) {
  view.touches = {{side, unum}};
  return view;
}

// The ball rolls over the goal line of `side`'s goal, between the posts.
void into_goal_of(Game& game, TeamSide side, int agents = 3) {
  const double x = side == TeamSide::right ? 1.0 : -1.0;
  game.update(ball_at(14.9 * x, 0.0, agents), kStep);
  game.update(ball_at(15.1 * x, 0.0, agents), kStep);
}

// A kick-off by left 9; the ball leaves the circle untouched by anybody else.
Game after_kick_off(int agents = 3) {
  Game game(RuleSettings{}, FieldSettings{});
  game.kick_off(TeamSide::left, true);
  game.update(touched(ball_at(0.0, 0.0, agents), TeamSide::left, 9), kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::play_on);
  for (int i = 0; i < 20; ++i) game.update(ball_at(0.5 * i, 0.0, agents), kStep);
  return game;
}

TEST(ServerScoring, IndirectKickOffGoalBecomesAGoalKickForTheDefenders) {
  Game game = after_kick_off();
  into_goal_of(game, TeamSide::right);
  EXPECT_EQ(game.play_mode(), PlayMode::goal_kick_right);
  EXPECT_EQ(game.score_left(), 0);

  Game two_agents = after_kick_off(2);
  into_goal_of(two_agents, TeamSide::right, 2);
  EXPECT_EQ(two_agents.play_mode(), PlayMode::goal_left) << "with 2 agents the kick-off is direct";
  EXPECT_EQ(two_agents.score_left(), 1);
}

TEST(ServerScoring, AnOwnGoalStraightFromTheKickOffGivesTheOpponentsACorner) {
  Game game = after_kick_off();
  into_goal_of(game, TeamSide::left);
  EXPECT_EQ(game.play_mode(), PlayMode::corner_kick_right);
  EXPECT_EQ(game.score_right(), 0);
}

TEST(ServerScoring, TheKickOffTeamMayScoreOnceAnOpponentOrATeammateOutsideTheCircleTouched) {
  Game opponent = after_kick_off();
  opponent.update(touched(ball_at(10.0, 0.0), TeamSide::right, 2), kStep);
  opponent.update(touched(ball_at(12.0, 0.0), TeamSide::left, 9), kStep);
  into_goal_of(opponent, TeamSide::right);
  EXPECT_EQ(opponent.play_mode(), PlayMode::goal_left);

  Game outside = after_kick_off();
  outside.update(touched(ball_at(3.0, 0.0), TeamSide::left, 5), kStep);
  into_goal_of(outside, TeamSide::right);
  EXPECT_EQ(outside.play_mode(), PlayMode::goal_left);

  Game inside = after_kick_off();
  inside.update(touched(ball_at(1.0, 0.0), TeamSide::left, 5), kStep);
  into_goal_of(inside, TeamSide::right);
  EXPECT_EQ(inside.play_mode(), PlayMode::goal_kick_right) << "a teammate inside the circle does not clear it";
}

TEST(ServerScoring, TheKickOffTakersSecondTouchIsAnIndirectFreeKickForTheOpponents) {
  Game game(RuleSettings{}, FieldSettings{});
  game.kick_off(TeamSide::left, true);
  const FieldView kick = touched(ball_at(0.0, 0.0), TeamSide::left, 9);
  game.update(kick, kStep);
  for (int i = 0; i < 3; ++i) game.update(kick, kStep);  // still the kick itself (0.06 s)
  EXPECT_EQ(game.play_mode(), PlayMode::play_on);
  for (int i = 0; i < 10; ++i) game.update(ball_at(0.3, 0.0), kStep);
  const RefereeOrders orders = game.update(touched(ball_at(0.4, 0.5), TeamSide::left, 9), kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::free_kick_right);
  ASSERT_TRUE(orders.ball_m.has_value());
  EXPECT_DOUBLE_EQ(orders.ball_m->x(), 0.4);
  EXPECT_DOUBLE_EQ(orders.ball_m->y(), 0.5);

  // Somebody else touched in between: no foul.
  Game fair(RuleSettings{}, FieldSettings{});
  fair.kick_off(TeamSide::left, true);
  fair.update(kick, kStep);
  for (int i = 0; i < 10; ++i) fair.update(ball_at(0.3, 0.0), kStep);
  fair.update(touched(ball_at(0.3, 0.0), TeamSide::left, 4), kStep);
  fair.update(touched(ball_at(0.4, 0.0), TeamSide::left, 9), kStep);
  EXPECT_EQ(fair.play_mode(), PlayMode::play_on);
}

// A set piece of `mode` taken by `taker` after the pause, at (10, 5).
Game after_set_piece(PlayMode mode, BallTouch taker) {
  Game game(RuleSettings{}, FieldSettings{});
  game.set_play_mode(mode);
  for (int i = 0; i < 60; ++i) game.update(ball_at(10.0, 5.0), kStep);
  game.update(touched(ball_at(10.0, 5.0), taker.side, taker.unum), kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::play_on);
  return game;
}

TEST(ServerScoring, NoGoalStraightFromAnIndirectKick) {
  for (const PlayMode mode : {PlayMode::kick_in_left, PlayMode::free_kick_left}) {
    Game game = after_set_piece(mode, {TeamSide::left, 4});
    into_goal_of(game, TeamSide::right);
    EXPECT_EQ(game.play_mode(), PlayMode::goal_kick_right) << play_mode_name(mode);
    EXPECT_EQ(game.score_left(), 0);
  }
  Game direct = after_set_piece(PlayMode::direct_free_kick_left, {TeamSide::left, 4});
  into_goal_of(direct, TeamSide::right);
  EXPECT_EQ(direct.play_mode(), PlayMode::goal_left);
  EXPECT_EQ(direct.score_left(), 1);
}

TEST(ServerScoring, NoOwnGoalStraightFromAGoalKickCornerOrDirectFreeKick) {
  for (const PlayMode mode : {PlayMode::corner_kick_left, PlayMode::direct_free_kick_left}) {
    Game game = after_set_piece(mode, {TeamSide::left, 4});
    into_goal_of(game, TeamSide::left);
    EXPECT_EQ(game.play_mode(), PlayMode::corner_kick_right) << play_mode_name(mode);
    EXPECT_EQ(game.score_right(), 0);
  }
  // An own goal after somebody else touched counts.
  Game game = after_set_piece(PlayMode::corner_kick_left, {TeamSide::left, 4});
  game.update(touched(ball_at(5.0, 0.0), TeamSide::left, 6), kStep);
  into_goal_of(game, TeamSide::left);
  EXPECT_EQ(game.play_mode(), PlayMode::goal_right);
}

TEST(ServerScoring, TheSetPieceTakersSecondTouchIsAFoul) {
  Game game = after_set_piece(PlayMode::kick_in_right, {TeamSide::right, 7});
  for (int i = 0; i < 10; ++i) game.update(ball_at(9.0, 5.0), kStep);
  game.update(touched(ball_at(8.0, 5.0), TeamSide::right, 7), kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::free_kick_left);
}

// Left's pass mode ends with a touch by left 2 at (0, 0).
Game after_pass_mode() {
  Game game = after_kick_off();
  game.update(touched(ball_at(3.0, 0.0), TeamSide::right, 2), kStep);  // kick-off restriction over
  game.set_play_mode(PlayMode::pass_left);
  for (int i = 0; i < 10; ++i) game.update(ball_at(0.0, 0.0), kStep);
  game.update(touched(ball_at(0.0, 0.0), TeamSide::left, 2), kStep);
  EXPECT_EQ(game.play_mode(), PlayMode::play_on);
  return game;
}

TEST(ServerScoring, ThePassingTeamWaitsBeforeItMayScore) {
  Game game = after_pass_mode();
  ASSERT_TRUE(game.pass_mode_score_wait_s(TeamSide::left).has_value());
  EXPECT_NEAR(*game.pass_mode_score_wait_s(TeamSide::left), 10.0, 1e-9);  // counted from its last cycle
  EXPECT_FALSE(game.pass_mode_score_wait_s(TeamSide::right).has_value());
  into_goal_of(game, TeamSide::right);
  EXPECT_EQ(game.play_mode(), PlayMode::goal_kick_right);
  EXPECT_EQ(game.score_left(), 0);

  Game later = after_pass_mode();
  for (int i = 0; i < 510; ++i) later.update(ball_at(5.0, 0.0), kStep);
  EXPECT_FALSE(later.pass_mode_score_wait_s(TeamSide::left).has_value());
  into_goal_of(later, TeamSide::right);
  EXPECT_EQ(later.play_mode(), PlayMode::goal_left);
}

TEST(ServerScoring, TwoTeammatesTouchingOnceTheBallLeftTheCircleClearTheTeamToScore) {
  Game cleared = after_pass_mode();
  cleared.update(touched(ball_at(1.5, 0.0), TeamSide::left, 3), kStep);
  EXPECT_FALSE(cleared.pass_mode_score_wait_s(TeamSide::left).has_value());
  into_goal_of(cleared, TeamSide::right);
  EXPECT_EQ(cleared.play_mode(), PlayMode::goal_left);

  Game same_player = after_pass_mode();
  same_player.update(touched(ball_at(1.5, 0.0), TeamSide::left, 2), kStep);
  EXPECT_TRUE(same_player.pass_mode_score_wait_s(TeamSide::left).has_value());

  Game inside_circle = after_pass_mode();
  inside_circle.update(touched(ball_at(0.5, 0.0), TeamSide::left, 3), kStep);
  EXPECT_TRUE(inside_circle.pass_mode_score_wait_s(TeamSide::left).has_value());
  // Once a second teammate has touched, any later touch outside the circle clears.
  inside_circle.update(touched(ball_at(1.5, 0.0), TeamSide::left, 3), kStep);
  EXPECT_FALSE(inside_circle.pass_mode_score_wait_s(TeamSide::left).has_value());
}

TEST(ServerScoring, TheOpponentsPassModeCancelsTheRestriction) {
  Game game = after_pass_mode();
  game.set_play_mode(PlayMode::pass_right);
  game.update(ball_at(0.0, 0.0), kStep);
  game.update(touched(ball_at(0.0, 0.0), TeamSide::right, 2), kStep);
  EXPECT_FALSE(game.pass_mode_score_wait_s(TeamSide::left).has_value());
  EXPECT_TRUE(game.pass_mode_score_wait_s(TeamSide::right).has_value());
}

TEST(ServerScoring, WithoutRefereeEveryGoalIsLeftAlone) {
  RuleSettings off;
  off.referee = false;
  Game game(off, FieldSettings{});
  game.set_play_mode(PlayMode::play_on);
  into_goal_of(game, TeamSide::right);
  EXPECT_EQ(game.play_mode(), PlayMode::play_on);
  EXPECT_FALSE(game.pass_mode_score_wait_s(TeamSide::left).has_value());
}

}  // namespace
}  // namespace gaitforge::server
