#include "gaitforge/server/roster.hpp"

#include <gtest/gtest.h>

namespace gaitforge::server {
namespace {

Granted granted(const InitOutcome& outcome) {
  EXPECT_TRUE(std::holds_alternative<Granted>(outcome));
  return std::holds_alternative<Granted>(outcome) ? std::get<Granted>(outcome) : Granted{};
}

bool refused(const InitOutcome& outcome) { return std::holds_alternative<Refused>(outcome); }

TEST(ServerRoster, FirstTeamIsLeftSecondRightThirdRefused) {
  Roster roster(RuleSettings{}, FieldSettings{});
  EXPECT_EQ(granted(roster.init("A", 1, 0)).side, TeamSide::left);
  EXPECT_EQ(granted(roster.init("B", 1, 0)).side, TeamSide::right);
  EXPECT_EQ(granted(roster.init("A", 2, 0)).side, TeamSide::left);
  EXPECT_TRUE(refused(roster.init("C", 1, 0)));
  EXPECT_EQ(roster.team_name(TeamSide::right), "B");
}

TEST(ServerRoster, UnumZeroTakesTheLowestFreeNumberAndATakenNumberIsRefused) {
  Roster roster(RuleSettings{}, FieldSettings{});
  EXPECT_EQ(granted(roster.init("A", 2, 0)).unum, 2);
  EXPECT_EQ(granted(roster.init("A", 0, 0)).unum, 1);
  EXPECT_EQ(granted(roster.init("A", 0, 0)).unum, 3);
  EXPECT_TRUE(refused(roster.init("A", 2, 0)));
  roster.release(TeamSide::left, 2, 0);
  EXPECT_EQ(granted(roster.init("A", 0, 0)).unum, 2);
}

TEST(ServerRoster, HeteroLimitsAndTheNumberKeptAfterATypeRefusal) {
  Roster roster(RuleSettings{}, FieldSettings{});
  for (int unum = 1; unum <= 7; ++unum) granted(roster.init("A", unum, 0));
  EXPECT_TRUE(refused(roster.init("A", 8, 0)));  // an eighth of one type
  EXPECT_TRUE(roster.unum_taken(TeamSide::left, 8));  // reserved anyway, as upstream
  granted(roster.init("A", 9, 1));
  granted(roster.init("A", 10, 1));
  EXPECT_TRUE(refused(roster.init("A", 11, 1)));  // 7 + 3 = 10 > 9 of two types
}

TEST(ServerRoster, AtLeastThreeTypesOnceTheTeamFillsUp) {
  Roster roster(RuleSettings{}, FieldSettings{});
  for (int unum = 1; unum <= 5; ++unum) granted(roster.init("A", unum, 0));
  for (int unum = 6; unum <= 9; ++unum) granted(roster.init("A", unum, 1));
  // Two places left and one type missing: a third type-1 would leave one place for it.
  granted(roster.init("A", 10, 2));
  EXPECT_TRUE(refused(roster.init("A", 11, 9)));  // no such type
}

TEST(ServerRoster, LineUpColumnsAsTheUpstreamCode) {
  Roster roster(RuleSettings{}, FieldSettings{});
  EXPECT_EQ(roster.next_line_up_position(TeamSide::left), Eigen::Vector2d(-14.2, 9.2));
  EXPECT_TRUE(roster.next_line_up_position(TeamSide::left).isApprox(Eigen::Vector2d(-14.2, 8.0)));
  EXPECT_EQ(roster.next_line_up_position(TeamSide::right), Eigen::Vector2d(14.2, 9.2));
  for (int i = 0; i < 15; ++i) roster.next_line_up_position(TeamSide::right);
  EXPECT_TRUE(roster.next_line_up_position(TeamSide::right).isApprox(Eigen::Vector2d(14.2, -10.0)));
  EXPECT_TRUE(roster.next_line_up_position(TeamSide::right).isApprox(Eigen::Vector2d(15.0, 9.2)));
}

}  // namespace
}  // namespace gaitforge::server
