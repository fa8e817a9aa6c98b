#include "gaitforge/server/safe_reposition.hpp"

#include <random>

#include <gtest/gtest.h>

#include "gaitforge/server/game.hpp"
#include "gaitforge/sim/random.hpp"

namespace gaitforge::server {
namespace {

PlayerOnField at(TeamSide side, int unum, double x, double y) {
  PlayerOnField p;
  p.side = side;
  p.unum = unum;
  p.torso_m = {x, y, 0.4};
  return p;
}

bool meets(const Eigen::Vector2d& xy, double radius_m, const PlayerOnField& other) {
  const Eigen::Vector2d lo = other.torso_m.head<2>() + other.box_min_offset_m;
  const Eigen::Vector2d hi = other.torso_m.head<2>() + other.box_max_offset_m;
  return (xy.cwiseMax(lo).cwiseMin(hi) - xy).norm() <= radius_m;
}

TEST(ServerSafeReposition, AFreePlaceIsKept) {
  FieldView view;
  view.ball_m = {0.0, 0.0, 0.042};
  view.players = {at(TeamSide::left, 2, -5.0, 0.0), at(TeamSide::right, 2, 5.0, 0.0)};
  SafeRepositioner placer(view, RuleSettings{}, FieldSettings{});
  EXPECT_EQ(placer.place(TeamSide::left, 2, {-3.0, 2.0}, true), Eigen::Vector2d(-3.0, 2.0));
  EXPECT_FALSE(placer.last_failed());
}

TEST(ServerSafeReposition, NotOntoAnotherPlayerNorNextToTheBallNorIntoAGoal) {
  FieldView view;
  view.ball_m = {0.0, 0.0, 0.042};
  view.players = {at(TeamSide::left, 2, -5.0, 0.0), at(TeamSide::right, 2, -3.0, 2.0)};
  SafeRepositioner placer(view, RuleSettings{}, FieldSettings{});
  const Eigen::Vector2d onto = placer.place(TeamSide::left, 2, {-3.0, 2.0}, true);
  EXPECT_FALSE(meets(onto, 0.4, view.players[1]));
  EXPECT_LE((onto - Eigen::Vector2d(-3.0, 2.0)).norm(), 0.8 + 1e-9) << "the nearest free candidate";

  const Eigen::Vector2d by_ball = placer.place(TeamSide::left, 2, {0.3, 0.2}, true);
  EXPECT_GE(by_ball.norm(), 1.0);
  const Eigen::Vector2d repelled = placer.place(TeamSide::left, 2, {0.3, 0.2}, false);
  EXPECT_EQ(repelled, Eigen::Vector2d(0.3, 0.2)) << "pass-mode repels may end near the ball";

  const Eigen::Vector2d behind_goal = placer.place(TeamSide::left, 2, {-15.3, 0.5}, true);
  EXPECT_FALSE(inside_or_behind_goal(behind_goal, FieldSettings{}));
}

TEST(ServerSafeReposition, NotIntoTheOwnAreaWhenItIsFull) {
  FieldView view;
  view.ball_m = {0.0, 0.0, 0.042};
  view.players = {at(TeamSide::left, 1, -14.8, 0.0), at(TeamSide::left, 3, -14.0, 2.0),
                  at(TeamSide::left, 4, -14.0, -2.0), at(TeamSide::left, 5, -10.0, 0.0)};
  SafeRepositioner full(view, RuleSettings{}, FieldSettings{});
  const Eigen::Vector2d placed = full.place(TeamSide::left, 5, {-14.0, 0.5}, true);
  EXPECT_FALSE(own_penalty_area(TeamSide::left, FieldSettings{}).contains(placed));
  EXPECT_FALSE(full.last_failed());

  RuleSettings roomy;
  roomy.max_players_inside_own_area = 4;
  SafeRepositioner room(view, roomy, FieldSettings{});
  EXPECT_TRUE(own_penalty_area(TeamSide::left, FieldSettings{}).contains(room.place(TeamSide::left, 5, {-14.0, 0.5}, true)));
}

// Property: over many random fields, a place found is never a forbidden one.
TEST(ServerSafeReposition, RandomFieldsNeverGiveAForbiddenPlace) {
  const FieldSettings field;
  const RuleSettings rules;
  int failures = 0, trials = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    std::mt19937_64 rng(seed);
    FieldView view;
    view.ball_m = {sim::uniform_real(rng, -15.0, 15.0), sim::uniform_real(rng, -10.0, 10.0), 0.042};
    const int per_team = 1 + static_cast<int>(rng() % 8);
    for (const TeamSide side : {TeamSide::left, TeamSide::right}) {
      for (int unum = 1; unum <= per_team; ++unum) {
        // Crowd the area in front of each goal now and then.
        const bool near_goal = rng() % 3 == 0;
        const double x = near_goal ? std::copysign(sim::uniform_real(rng, 12.5, 15.0), side == TeamSide::left ? -1.0 : 1.0)
                                   : sim::uniform_real(rng, -15.0, 15.0);
        view.players.push_back(at(side, unum, x, sim::uniform_real(rng, near_goal ? -3.5 : -10.0, near_goal ? 3.5 : 10.0)));
      }
    }
    SafeRepositioner placer(view, rules, field);
    std::vector<PlayerOnField> now = view.players;  // where the moves so far put everyone
    for (int move = 0; move < 5; ++move) {
      PlayerOnField& mover = now[rng() % now.size()];
      const bool near_goal = rng() % 2 == 0;
      const Eigen::Vector2d target(near_goal ? sim::uniform_real(rng, -15.5, -12.0) : sim::uniform_real(rng, -15.0, 15.0),
                                   sim::uniform_real(rng, near_goal ? -3.5 : -10.0, near_goal ? 3.5 : 10.0));
      const bool avoid_ball = rng() % 4 != 0;
      int inside_own_area = 0;
      bool mover_inside = false;
      const PenaltyArea area = own_penalty_area(mover.side, field);
      for (const auto& p : now) {
        if (p.side == mover.side && area.contains(p.torso_m.head<2>())) {
          ++inside_own_area;
          if (p.unum == mover.unum) mover_inside = true;
        }
      }
      const Eigen::Vector2d placed = placer.place(mover.side, mover.unum, target, avoid_ball);
      ++trials;
      if (placer.last_failed()) {
        ++failures;
        EXPECT_EQ(placed, target) << "a failed search keeps the requested place";
        mover.torso_m.head<2>() = placed;
        continue;
      }
      EXPECT_FALSE(inside_or_behind_goal(placed, field)) << "seed " << seed;
      if (avoid_ball) {
        EXPECT_GE((placed - view.ball_m.head<2>()).norm(), 1.0) << "seed " << seed;
      }
      if (!mover_inside && inside_own_area >= rules.max_players_inside_own_area && move == 0) {
        EXPECT_FALSE(area.contains(placed)) << "seed " << seed;
      }
      for (const auto& p : now) {
        if (&p != &mover) {
          EXPECT_FALSE(meets(placed, field.agent_radius_m, p)) << "seed " << seed;
        }
      }
      mover.torso_m.head<2>() = placed;
    }
  }
  EXPECT_LT(failures, trials / 50) << failures << " of " << trials << " found no safe place";
}

TEST(ServerSafeReposition, TheGameRepositionsItsMovesSafely) {
  // A kick-in: an opponent standing 1 m from the ball is moved 2.5 m behind it, but another
  // player stands there, so it goes next to that place instead.
  Game game(RuleSettings{}, FieldSettings{});
  game.kick_off(TeamSide::left, true);
  game.set_play_mode(PlayMode::kick_in_left);
  FieldView view;
  view.ball_m = {4.0, 9.958, 0.042};
  view.players = {at(TeamSide::right, 5, 4.5, 9.0), at(TeamSide::left, 7, 6.5, 9.0)};
  const RefereeOrders orders = game.update(view, 0.02);
  ASSERT_EQ(orders.moves.size(), 1u);
  EXPECT_FALSE(meets(orders.moves[0].xy_m, 0.4, view.players[1]));
  EXPECT_LT((orders.moves[0].xy_m - Eigen::Vector2d(6.5, 9.0)).norm(), 1.0);
}

TEST(ServerSafeReposition, TrainerReposPutsThePlayerBesideTheFieldAwayFromTheBall) {
  Game game(RuleSettings{}, FieldSettings{});
  FieldView view;
  view.ball_m = {1.0, 2.0, 0.042};
  view.players = {at(TeamSide::right, 4, 3.0, 0.0), at(TeamSide::right, 3, 1.8, -10.5)};
  const RefereeOrders orders = game.repos(view, TeamSide::right, 4);
  ASSERT_EQ(orders.moves.size(), 1u);
  EXPECT_NEAR(orders.moves[0].xy_m.y(), -10.5, 1e-12);
  EXPECT_FALSE(meets(orders.moves[0].xy_m, 0.4, view.players[1])) << "0.6 * 3 = 1.8 is taken";
  EXPECT_TRUE(game.repos(view, TeamSide::left, 4).moves.empty());
}

}  // namespace
}  // namespace gaitforge::server
