#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "gaitforge/protocol/percept.hpp"

namespace gaitforge::protocol {
namespace {

// Every field of Percept, with values on the 2-decimal grid the wire keeps.
Percept full_percept() {
  Percept p;
  p.time_s = 36.54;
  p.game_state = GameState{7, "right", 1, 2, 123.44, "pass_left"};
  p.hear = {{std::string("MyTeam"), 12.34, std::nullopt, "helloWorld"},
            {std::string("Opponents"), 12.36, 48.0, "xyz"},
            {std::nullopt, 12.36, -135.52, "go2ball"}};
  p.gyro = GyroRate{"torso", {0.01, -0.52, 0.13}};
  p.acc = Accelerometer{"torso", {-0.0, 0.0, 9.81}};
  for (const char* name : {"hj1", "hj2", "raj1", "raj2", "raj3", "raj4", "laj1", "laj2", "laj3", "laj4", "rlj1",
                           "rlj2", "rlj3", "rlj4", "rlj5", "rlj6", "rlj7", "llj1", "llj2", "llj3", "llj4", "llj5",
                           "llj6", "llj7"}) {
    p.joints.push_back({name, -61.32});
  }
  p.force_resistance = {{"rf", {0.0, 0.01, -0.01}, {0.0, -0.02, 22.63}},
                        {"rf1", {0.01, 0.0, 0.0}, {1.0, 2.0, 3.0}},
                        {"lf", {-0.0, 0.01, -0.01}, {-0.0, -0.02, 22.6}},
                        {"lf1", {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}}};
  Vision v;
  v.objects = {{"G1R", {16.04, 3.76, 0.93}}, {"F1R", {18.88, 32.01, -1.64}}, {"B", {1.12, 0.03, -26.47}}};
  v.players = {{std::string("Opponents"), 3, {{"head", {5.41, 10.2, 1.9}}, {"lfoot", {5.41, 9.6, -5.61}}}}};
  v.lines = {{{2.07, -60.0, -15.11}, {2.07, 59.98, -15.1}}};
  v.mypos_m = Vec3{-3.0, 0.5, 0.45};
  v.myorien_deg = -7.5;
  v.ballpos_m = Vec3{0.0, 0.0, 0.04};
  v.unknown = {"(CNR (ffs 1.00 2.00 3.00 4.00))"};
  p.vision = v;
  p.unknown = {"(TCH (n bumper) (val 0))"};
  return p;
}

void expect_same(const Percept& a, const Percept& b) {
  std::string wa, wb;
  write_percept(a, wa);
  write_percept(b, wb);
  EXPECT_EQ(wa, wb);
}

TEST(protocol_percept, RoundTripKeepsEveryField) {
  const Percept p = full_percept();
  std::string wire;
  write_percept(p, wire);
  const auto back = parse_percept(wire);
  ASSERT_TRUE(back.ok()) << back.error().message() << " at " << *back.error().offset();
  EXPECT_EQ(back->time_s, p.time_s);
  EXPECT_EQ(back->game_state->unum, 7);
  EXPECT_EQ(back->game_state->team, "right");
  EXPECT_EQ(back->game_state->play_mode, "pass_left");
  EXPECT_EQ(back->game_state->game_time_s, 123.44);
  ASSERT_EQ(back->hear.size(), 3u);
  EXPECT_FALSE(back->hear[0].direction_deg);
  EXPECT_EQ(back->hear[1].direction_deg, 48.0);
  EXPECT_FALSE(back->hear[2].team);
  EXPECT_EQ(back->gyro->rate_deg_s, p.gyro->rate_deg_s);
  EXPECT_TRUE(std::signbit(back->acc->acc_m_s2[0]));
  EXPECT_EQ(back->joints.size(), p.joints.size());
  EXPECT_EQ(back->force_resistance.size(), 4u);
  EXPECT_EQ(back->force_resistance[1].f_n, (Vec3{1.0, 2.0, 3.0}));
  ASSERT_TRUE(back->vision);
  EXPECT_EQ(back->vision->objects.size(), 3u);
  EXPECT_EQ(back->vision->players[0].id, 3);
  EXPECT_EQ(back->vision->players[0].parts[1].name, "lfoot");
  EXPECT_EQ(back->vision->lines[0].b.horizontal_deg, 59.98);
  EXPECT_EQ(back->vision->myorien_deg, -7.5);
  EXPECT_EQ(back->vision->unknown, p.vision->unknown);
  EXPECT_EQ(back->unknown, p.unknown);
  std::string again;
  write_percept(*back, again);
  EXPECT_EQ(again, wire);
}

TEST(protocol_percept, WriterOrderFollowsTheSceneWalk) {
  const Percept p = full_percept();
  std::string wire;
  write_percept(p, wire);
  const auto at = [&](std::string_view s) { return wire.find(s); };
  EXPECT_LT(at("(time"), at("(GS"));
  EXPECT_LT(at("(GS"), at("(hear"));
  EXPECT_LT(at("(hear"), at("(GYR"));
  EXPECT_LT(at("(ACC"), at("(HJ (n hj1)"));
  EXPECT_LT(at("(HJ (n hj2)"), at("(See"));
  EXPECT_LT(at("(See"), at("(HJ (n raj1)"));
  EXPECT_LT(at("(HJ (n rlj5)"), at("(FRP (n rf)"));
  EXPECT_LT(at("(FRP (n rf)"), at("(HJ (n rlj6)"));
  EXPECT_LT(at("(HJ (n rlj6)"), at("(FRP (n rf1)"));
  EXPECT_LT(at("(FRP (n rf1)"), at("(HJ (n rlj7)"));
  EXPECT_LT(at("(HJ (n llj5)"), at("(FRP (n lf)"));
  EXPECT_LT(at("(FRP (n lf1)"), at("(HJ (n llj7)"));
  EXPECT_LT(at("(HJ (n llj7)"), at("(TCH"));
  EXPECT_EQ(wire.find("(GS (unum 7) (team right) (sl 1) (sr 2) (t 123.44) (pm pass_left))"), 18u);
}

TEST(protocol_percept, WriterSortsJointsAndFallsBackToUpstreamVisionOrder) {
  Percept shuffled = full_percept();
  std::mt19937_64 rng(7);
  std::shuffle(shuffled.joints.begin(), shuffled.joints.end(), rng);
  std::shuffle(shuffled.force_resistance.begin(), shuffled.force_resistance.end(), rng);
  shuffled.vision->order.clear();
  expect_same(shuffled, full_percept());

  Percept server_filled = full_percept();
  server_filled.vision->order.clear();
  std::string wire;
  write_percept(server_filled, wire);
  EXPECT_NE(wire.find("(See (G1R (pol 16.04 3.76 0.93)) (F1R (pol 18.88 32.01 -1.64)) (B (pol 1.12 0.03 -26.47)) "
                      "(P (team Opponents) (id 3) (head (pol 5.41 10.20 1.90)) (lfoot (pol 5.41 9.60 -5.61))) "
                      "(mypos -3.00 0.50 0.45) (myorien -7.50) (ballpos 0.00 0.00 0.04) "
                      "(L (pol 2.07 -60.00 -15.11) (pol 2.07 59.98 -15.10)) (CNR (ffs 1.00 2.00 3.00 4.00)))"),
            std::string::npos)
      << wire;
}

TEST(protocol_percept, EmptyVisionHasTheTrailingSpace) {
  Percept p;
  p.vision.emplace();
  std::string wire;
  write_percept(p, wire);
  EXPECT_EQ(wire, "(See )");
  EXPECT_TRUE(parse_percept(wire)->vision);
}

TEST(protocol_percept, UnlabelledHearAndUnknownSubItems) {
  const auto p = parse_percept("(hear 12.34 self hi)(HJ (n hj1) (ax 1.5) (rt 2))(foo (bar))");
  ASSERT_TRUE(p.ok());
  ASSERT_EQ(p->hear.size(), 1u);
  EXPECT_FALSE(p->hear[0].team);
  EXPECT_FALSE(p->hear[0].direction_deg);
  EXPECT_EQ(p->joints[0].angle_deg, 1.5);
  EXPECT_EQ(p->unknown, std::vector<std::string>{"(foo (bar))"});
}

}  // namespace
}  // namespace gaitforge::protocol
