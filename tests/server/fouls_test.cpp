#include "gaitforge/server/fouls.hpp"

#include <gtest/gtest.h>

#include "gaitforge/server/game.hpp"

namespace gaitforge::server {
namespace {

constexpr double kStep = 0.02;

PlayerOnField standing(TeamSide side, int unum, double x, double y, double z = 0.4) {
  PlayerOnField p;
  p.side = side;
  p.unum = unum;
  p.torso_m = {x, y, z};
  return p;
}

// A left attacker running at +x into a right player standing still, far from the ball.
FieldView charge(double speed_m_s) {
  FieldView view;
  view.ball_m = {5.0, 5.0, 0.042};
  view.players = {standing(TeamSide::left, 2, 0.0, 0.0), standing(TeamSide::right, 3, 0.3, 0.0)};
  view.players[0].torso_velocity_m_s = {speed_m_s, 0.0, 0.0};
  view.contacts = {{{TeamSide::left, 2}, {TeamSide::right, 3}, {0.15, 0.0, 0.3}}};
  return view;
}

// The cycle (1-based) of the first foul record, 0 if none in `cycles`.
int first_foul_cycle(FoulJudge& judge, const FieldView& view, int cycles, FoulType type,
                     RefereeOrders* at_foul = nullptr) {
  for (int cycle = 1; cycle <= cycles; ++cycle) {
    RefereeOrders orders;
    judge.record_velocities(view);
    judge.judge(view, orders);
    for (const auto& foul : orders.fouls) {
      if (foul.type == type) {
        if (at_foul) *at_foul = orders;
        return cycle;
      }
    }
  }
  return 0;
}

TEST(ServerFouls, ChargingNeedsTheCollisionMinTimeOfChargingContact) {
  // Averaged over 3 steps, the speed counts from the third cycle; the charging contact must
  // then last ChargingCollisionMinTime (10 cycles) before the foul.
  FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
  RefereeOrders orders;
  EXPECT_EQ(first_foul_cycle(judge, charge(0.5), 100, FoulType::charging, &orders), 3 + 10 - 1);
  ASSERT_EQ(orders.fouls.size(), 1u);
  EXPECT_EQ(orders.fouls[0].side, TeamSide::left);
  EXPECT_EQ(orders.fouls[0].unum, 2);

  RuleSettings longer;
  longer.charging_collision_min_s = 0.4;
  FoulJudge patient(longer, FieldSettings{}, kStep);
  EXPECT_EQ(first_foul_cycle(patient, charge(0.5), 100, FoulType::charging), 3 + 20 - 1);
}

TEST(ServerFouls, ChargingNotBelowTheMinimumSpeeds) {
  FoulJudge slow(RuleSettings{}, FieldSettings{}, kStep);
  EXPECT_EQ(first_foul_cycle(slow, charge(0.399), 200, FoulType::charging), 0);
  FoulJudge at_limit(RuleSettings{}, FieldSettings{}, kStep);
  EXPECT_GT(first_foul_cycle(at_limit, charge(0.4), 200, FoulType::charging), 0);

  // Fast, but sideways to the collision: the collision speed is too low.
  FieldView sideways = charge(0.5);
  sideways.players[0].torso_velocity_m_s = {0.15, 0.45, 0.0};
  FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
  EXPECT_EQ(first_foul_cycle(judge, sideways, 200, FoulType::charging), 0);

  RuleSettings off;
  off.use_charging = false;
  FoulJudge none(off, FieldSettings{}, kStep);
  EXPECT_EQ(first_foul_cycle(none, charge(0.5), 200, FoulType::charging), 0);
}

TEST(ServerFouls, ChargingNotRightAfterTouchingTheBallNorRightAfterAMove) {
  FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
  FieldView touched = charge(0.5);
  touched.touches = {{TeamSide::left, 2}};
  judge.record_velocities(touched);
  RefereeOrders orders;
  judge.judge(touched, orders);
  // 50 cycles of immunity after the touch (this cycle included).
  EXPECT_EQ(first_foul_cycle(judge, charge(0.5), 100, FoulType::charging), 50);

  FoulJudge moved(RuleSettings{}, FieldSettings{}, kStep);
  moved.note_moved(TeamSide::right, 3);
  EXPECT_EQ(first_foul_cycle(moved, charge(0.5), 100, FoulType::charging), 50);
}

TEST(ServerFouls, NearTheBallTheFartherPlayerCharges) {
  // Both "go for the ball" (neither heads more for the opponent than for it): the one farther
  // from the ball charges.
  FieldView behind_opponent = charge(0.5);
  behind_opponent.ball_m = {0.8, 0.0, 0.042};
  FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
  EXPECT_GT(first_foul_cycle(judge, behind_opponent, 100, FoulType::charging), 0);

  // Running for a ball it is nearer to, away from the opponent: no charge.
  FieldView for_ball = charge(0.5);
  for_ball.ball_m = {-0.1, 0.5, 0.042};
  for_ball.players[0].torso_velocity_m_s = 0.5 * Eigen::Vector3d(-0.1, 0.5, 0.0).normalized();
  FoulJudge judge2(RuleSettings{}, FieldSettings{}, kStep);
  EXPECT_EQ(first_foul_cycle(judge2, for_ball, 100, FoulType::charging), 0);

  // A collision within ChargingMinCollBallDist of the ball is a fight for it, no charge.
  FieldView at_ball = charge(0.5);
  at_ball.ball_m = {0.15, 0.09, 0.042};
  FoulJudge judge3(RuleSettings{}, FieldSettings{}, kStep);
  EXPECT_EQ(first_foul_cycle(judge3, at_ball, 100, FoulType::charging), 0);
  at_ball.ball_m = {0.15, 0.11, 0.042};
  FoulJudge judge4(RuleSettings{}, FieldSettings{}, kStep);
  EXPECT_GT(first_foul_cycle(judge4, at_ball, 100, FoulType::charging), 0);
}

TEST(ServerFouls, ASentOffPlayerRisesForTheHoldTimeThenStandsBesideTheField) {
  FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
  const FieldView view = charge(0.5);
  ASSERT_GT(first_foul_cycle(judge, view, 100, FoulType::charging), 0);
  // The foul's own cycle lifted it to 1.02 m; 24 more lifts to 1.26 m, then the placement.
  int lifts = 1;
  double last_z = 1.02;
  bool placed = false;
  for (int cycle = 0; cycle < 40 && !placed; ++cycle) {
    RefereeOrders orders;
    judge.record_velocities(view);
    judge.judge(view, orders);
    ASSERT_EQ(orders.fouls.size(), 1u) << "a record every cycle of the send-off";
    ASSERT_EQ(orders.moves.size(), 1u);
    const PlayerMove& move = orders.moves[0];
    judge.note_moved(move.side, move.unum);  // as the game does for every move
    if (!move.safe) {
      ++lifts;
      EXPECT_NEAR(*move.z_m, last_z + 0.01, 1e-12);
      last_z = *move.z_m;
      EXPECT_DOUBLE_EQ(move.xy_m.x(), 0.0);
      continue;
    }
    EXPECT_EQ(lifts, 25);  // FoulHoldTime / step
    EXPECT_DOUBLE_EQ(move.xy_m.x(), -0.6 * (7 - 2));
    EXPECT_DOUBLE_EQ(move.xy_m.y(), -10.5);  // away from the ball at y = 5
    EXPECT_DOUBLE_EQ(*move.z_m, 0.4);
    placed = true;
  }
  EXPECT_TRUE(placed) << "the player stands beside the field after the hold";
  RefereeOrders after;
  judge.record_velocities(view);
  judge.judge(view, after);
  for (const auto& foul : after.fouls) EXPECT_NE(foul.type, FoulType::charging);
}

TEST(ServerFouls, TouchingGroupLargerThanTheMaximumPushesTheNewcomerAway) {
  FieldView view;
  view.ball_m = {5.0, 5.0, 0.042};
  view.players = {standing(TeamSide::left, 2, 0.0, 0.0), standing(TeamSide::left, 3, 0.0, 0.6),
                  standing(TeamSide::right, 4, 0.3, 0.3)};
  view.contacts = {{{TeamSide::left, 2}, {TeamSide::right, 4}, {0.15, 0.15, 0.3}}};
  FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
  RefereeOrders two;
  judge.judge(view, two);
  EXPECT_TRUE(two.fouls.empty());
  EXPECT_TRUE(two.moves.empty());

  view.contacts.push_back({{TeamSide::left, 3}, {TeamSide::right, 4}, {0.15, 0.45, 0.3}});
  RefereeOrders three;
  judge.judge(view, three);
  ASSERT_EQ(three.fouls.size(), 1u);
  EXPECT_EQ(three.fouls[0].type, FoulType::touching);
  EXPECT_EQ(three.fouls[0].unum, 3);  // the one who joined
  ASSERT_EQ(three.moves.size(), 1u);
  const Eigen::Vector2d centre(0.1, 0.3);
  const Eigen::Vector2d from(0.0, 0.6);
  EXPECT_NEAR((three.moves[0].xy_m - from).norm(), 0.4, 1e-12);
  EXPECT_NEAR((three.moves[0].xy_m - from).normalized().dot((from - centre).normalized()), 1.0, 1e-12);
  EXPECT_FALSE(three.moves[0].z_m.has_value());  // no lift, no send-off
  EXPECT_TRUE(three.moves[0].safe);

  RuleSettings bigger;
  bigger.max_touch_group_size = 3;
  FoulJudge lenient(bigger, FieldSettings{}, kStep);
  RefereeOrders none;
  lenient.judge(view, none);
  EXPECT_TRUE(none.fouls.empty());
}

FieldView defenders_in_own_area(int count) {
  FieldView view;
  view.ball_m = {0.0, 0.0, 0.042};
  for (int i = 0; i < count; ++i) view.players.push_back(standing(TeamSide::left, 2 + i, -14.0, -1.5 + i));
  return view;
}

TEST(ServerFouls, IllegalDefenceMovesTheExtraPlayerJustOutsideTheArea) {
  FoulJudge three(RuleSettings{}, FieldSettings{}, kStep);
  RefereeOrders allowed;
  three.judge(defenders_in_own_area(3), allowed);
  EXPECT_TRUE(allowed.fouls.empty());

  FoulJudge four(RuleSettings{}, FieldSettings{}, kStep);
  RefereeOrders orders;
  four.judge(defenders_in_own_area(4), orders);
  ASSERT_EQ(orders.fouls.size(), 1u);
  EXPECT_EQ(orders.fouls[0].type, FoulType::illegal_defence);
  ASSERT_EQ(orders.moves.size(), 1u);
  EXPECT_EQ(orders.moves[0].unum, 2);
  EXPECT_DOUBLE_EQ(orders.moves[0].xy_m.x(), -15.0 + 1.8 + 0.4);  // the nearer edge: the front
  EXPECT_DOUBLE_EQ(orders.moves[0].xy_m.y(), -1.5);
  EXPECT_FALSE(orders.moves[0].z_m.has_value());

  // The goalie does not count as an offender, but does count.
  FieldView with_goalie = defenders_in_own_area(3);
  with_goalie.players.push_back(standing(TeamSide::left, 1, -14.9, 0.2));
  FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
  RefereeOrders goalie_orders;
  judge.judge(with_goalie, goalie_orders);
  ASSERT_EQ(goalie_orders.fouls.size(), 1u);
  EXPECT_NE(goalie_orders.fouls[0].unum, 1);
}

TEST(ServerFouls, IllegalDefenceNeverPutsThePlayerIntoTheGoalMouth) {
  FieldView view = defenders_in_own_area(3);
  view.players.insert(view.players.begin(), standing(TeamSide::left, 9, -14.9, 0.2));
  FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
  RefereeOrders orders;
  judge.judge(view, orders);
  ASSERT_EQ(orders.moves.size(), 1u);
  EXPECT_EQ(orders.moves[0].unum, 2);  // the lowest number of the newcomers goes first
  FieldView near_goal;
  near_goal.players = {standing(TeamSide::left, 2, -14.9, 0.2), standing(TeamSide::left, 3, -14.0, 1.0),
                       standing(TeamSide::left, 4, -14.0, 2.0), standing(TeamSide::left, 5, -14.0, -2.0)};
  FoulJudge judge2(RuleSettings{}, FieldSettings{}, kStep);
  RefereeOrders out;
  judge2.judge(near_goal, out);
  ASSERT_EQ(out.moves.size(), 1u);
  EXPECT_DOUBLE_EQ(out.moves[0].xy_m.x(), -15.4);  // behind the goal line, beside the goal
  EXPECT_GE(std::abs(out.moves[0].xy_m.y()), 2.1 / 2.0 + 0.4);
}

TEST(ServerFouls, AGoalieComingIntoAFullAreaSendsOutTheDefenderFarthestFromGoal) {
  FieldView view;
  view.ball_m = {0.0, 0.0, 0.042};
  view.players = {standing(TeamSide::left, 2, -14.0, -2.0), standing(TeamSide::left, 3, -14.0, 0.0),
                  standing(TeamSide::left, 4, -14.5, 2.0), standing(TeamSide::left, 1, -12.0, 0.0)};
  FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
  RefereeOrders before;
  judge.judge(view, before);
  EXPECT_TRUE(before.fouls.empty());
  view.players[3].torso_m.x() = -14.8;  // the goalie comes in: four inside
  RefereeOrders orders;
  judge.judge(view, orders);
  ASSERT_EQ(orders.fouls.size(), 1u);
  EXPECT_EQ(orders.fouls[0].type, FoulType::illegal_defence);
  EXPECT_EQ(orders.fouls[0].unum, 2);  // 2.24 m from the goal centre, the farthest
  ASSERT_EQ(orders.moves.size(), 1u);
  EXPECT_DOUBLE_EQ(orders.moves[0].xy_m.x(), -12.8);
}

TEST(ServerFouls, AGoalieJoiningATouchGroupPutsItsTeammateOut) {
  FieldView view;
  view.ball_m = {5.0, 5.0, 0.042};
  view.players = {standing(TeamSide::left, 1, -0.3, 0.0), standing(TeamSide::left, 2, 0.0, 0.0),
                  standing(TeamSide::right, 5, 0.3, 0.0)};
  view.contacts = {{{TeamSide::left, 2}, {TeamSide::right, 5}, {0.15, 0.0, 0.3}}};
  FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
  RefereeOrders pair;
  judge.judge(view, pair);
  EXPECT_TRUE(pair.fouls.empty());
  view.contacts.push_back({{TeamSide::left, 1}, {TeamSide::left, 2}, {-0.15, 0.0, 0.3}});
  RefereeOrders orders;
  judge.judge(view, orders);
  ASSERT_EQ(orders.fouls.size(), 1u);
  EXPECT_EQ(orders.fouls[0].type, FoulType::touching);
  EXPECT_EQ(orders.fouls[0].unum, 2);
}

TEST(ServerFouls, IncapableAfterTheGroundAndNotStandingTimesGoalieLonger) {
  struct Case {
    int unum;
    double z;
    int first_cycle;
  };
  for (const Case c : {Case{2, 0.1, 751}, Case{1, 0.1, 1501}, Case{2, 0.2, 1501}, Case{1, 0.2, 3001}}) {
    FieldView view;
    view.ball_m = {5.0, 5.0, 0.042};
    view.players = {standing(TeamSide::right, c.unum, 3.0, 3.0, c.z)};
    FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
    EXPECT_EQ(first_foul_cycle(judge, view, 3100, FoulType::incapable), c.first_cycle)
        << "unum " << c.unum << " z " << c.z;
  }
  // Standing up for more than 0.5 s clears the not-standing count.
  FieldView view;
  view.players = {standing(TeamSide::right, 2, 3.0, 3.0, 0.2)};
  FoulJudge judge(RuleSettings{}, FieldSettings{}, kStep);
  EXPECT_EQ(first_foul_cycle(judge, view, 1400, FoulType::incapable), 0);
  view.players[0].torso_m.z() = 0.4;
  EXPECT_EQ(first_foul_cycle(judge, view, 26, FoulType::incapable), 0);
  view.players[0].torso_m.z() = 0.2;
  EXPECT_EQ(first_foul_cycle(judge, view, 1400, FoulType::incapable), 0);
}

TEST(ServerFouls, GameJudgesFoulsOnlyWhileRunningAndNotWithoutReferee) {
  FieldView view = charge(0.5);
  view.players[0].torso_m.z() = 0.1;  // lying: incapable after 15 s
  Game game(RuleSettings{}, FieldSettings{});
  int fouls = 0;
  for (int i = 0; i < 1000; ++i) fouls += static_cast<int>(game.update(view, kStep).fouls.size());
  EXPECT_EQ(fouls, 0) << "BeforeKickOff suspends the referee";
  game.kick_off(TeamSide::left, true);
  game.set_play_mode(PlayMode::play_on);
  for (int i = 0; i < 1000; ++i) fouls += static_cast<int>(game.update(view, kStep).fouls.size());
  EXPECT_GT(fouls, 0);

  RuleSettings off;
  off.referee = false;
  Game trial(off, FieldSettings{});
  trial.set_play_mode(PlayMode::play_on);
  for (int i = 0; i < 1000; ++i) {
    const RefereeOrders orders = trial.update(view, kStep);
    EXPECT_TRUE(orders.fouls.empty());
    EXPECT_TRUE(orders.moves.empty());
  }
}

}  // namespace
}  // namespace gaitforge::server
