// Every recorded frame of the real rcssserver3d 0.7.3 parses, and writes back byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <regex>

#include "fixture_files.hpp"
#include "gaitforge/protocol/effector.hpp"
#include "gaitforge/protocol/framing.hpp"
#include "gaitforge/protocol/monitor.hpp"
#include "gaitforge/protocol/percept.hpp"
#include "gaitforge/protocol/trainer.hpp"

namespace gaitforge::protocol {
namespace {

using testing::fixture_lines;

// Independent of the parser: the number after `key` in `line`, by plain text search.
double number_after(const std::string& line, const std::string& key) {
  const auto at = line.find(key);
  EXPECT_NE(at, std::string::npos) << key;
  return std::strtod(line.c_str() + at + key.size(), nullptr);
}

TEST(protocol_fixtures, EveryPerceptParsesAndWritesBackIdentically) {
  const auto names = testing::percept_fixture_names();
  ASSERT_GE(names.size(), 11u);
  std::size_t frames = 0;
  Percept p;
  std::string wire;
  for (const std::string& name : names) {
    const auto lines = fixture_lines(name);
    ASSERT_FALSE(lines.empty()) << name;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string& line = lines[i];
      const Status s = parse_percept(line, p);
      ASSERT_TRUE(s.ok()) << name << ":" << i + 1 << " " << s.error().message() << " at " << *s.error().offset();
      EXPECT_TRUE(p.unknown.empty()) << name << ":" << i + 1;
      wire.clear();
      write_percept(p, wire);
      ASSERT_EQ(wire, line) << name << ":" << i + 1;
      ++frames;
    }
  }
  EXPECT_GT(frames, 2400u);
}

TEST(protocol_fixtures, SpotValuesEqualTheFileText) {
  const std::regex joint(R"(\(HJ \(n (\w+)\) \(ax ([-0-9.]+)\)\))");
  const std::regex frp(R"(\(FRP \(n (\w+)\) \(c ([-0-9.]+) ([-0-9.]+) ([-0-9.]+)\) \(f ([-0-9.]+) ([-0-9.]+) ([-0-9.]+)\)\))");
  const std::regex pm(R"(\(pm (\w+)\))");
  for (const std::string name : {"rest.txt", "joints.txt", "hetero_type4.txt", "two_agents_a2.txt"}) {
    const auto lines = fixture_lines(name);
    for (std::size_t i = 0; i < lines.size(); i += 7) {
      const std::string& line = lines[i];
      const auto p = parse_percept(line);
      ASSERT_TRUE(p.ok());
      EXPECT_EQ(*p->time_s, number_after(line, "(time (now ")) << name << ":" << i + 1;
      EXPECT_EQ(p->game_state->game_time_s, number_after(line, "(t ")) << name << ":" << i + 1;
      std::smatch m;
      ASSERT_TRUE(std::regex_search(line, m, pm));
      EXPECT_EQ(p->game_state->play_mode, m[1].str());
      std::size_t k = 0;
      for (auto it = std::sregex_iterator(line.begin(), line.end(), joint); it != std::sregex_iterator(); ++it, ++k) {
        ASSERT_LT(k, p->joints.size());
        EXPECT_EQ(p->joints[k].name, (*it)[1].str());
        EXPECT_EQ(p->joints[k].angle_deg, std::strtod((*it)[2].str().c_str(), nullptr));
      }
      EXPECT_EQ(k, p->joints.size());
      k = 0;
      for (auto it = std::sregex_iterator(line.begin(), line.end(), frp); it != std::sregex_iterator(); ++it, ++k) {
        ASSERT_LT(k, p->force_resistance.size());
        const ForceResistance& f = p->force_resistance[k];
        EXPECT_EQ(f.name, (*it)[1].str());
        for (int axis = 0; axis < 3; ++axis) {
          EXPECT_EQ(f.c_m[axis], std::strtod((*it)[2 + axis].str().c_str(), nullptr));
          EXPECT_EQ(f.f_n[axis], std::strtod((*it)[5 + axis].str().c_str(), nullptr));
        }
      }
      EXPECT_EQ(k, p->force_resistance.size());
    }
  }
}

TEST(protocol_fixtures, KnownFactsOfTheRecordings) {
  const auto rest = fixture_lines("rest.txt");
  // The first GS after init carries (unum 1) (team left), once.
  std::size_t with_unum = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const auto p = parse_percept(rest[i]);
    if (p->game_state->unum) {
      if (with_unum++ == 0) first = i;
      EXPECT_EQ(p->game_state->unum, 1);
      EXPECT_EQ(p->game_state->team, "left");
    }
  }
  EXPECT_EQ(with_unum, 1u);
  EXPECT_EQ(first, 2u);  // the third percept, as the file shows
  EXPECT_NE(rest[first].find("(GS (unum 1) (team left)"), std::string::npos);

  // Standing robot: ACC (0, 0, 9.81), both feet carry about 45.2 N.
  const auto last = parse_percept(rest.back());
  EXPECT_EQ(last->acc->acc_m_s2[2], 9.81);
  ASSERT_EQ(last->force_resistance.size(), 2u);
  EXPECT_NEAR(last->force_resistance[0].f_n[2] + last->force_resistance[1].f_n[2], 45.2, 0.2);

  // Speaker's own message and the other agent's copy, with a direction.
  bool self = false, heard = false;
  for (const auto& line : fixture_lines("two_agents_a1.txt")) {
    const auto p = parse_percept(line);
    for (const Hear& h : p->hear) self |= !h.direction_deg && h.team == "refA";
  }
  for (const auto& line : fixture_lines("two_agents_a2.txt")) {
    const auto p = parse_percept(line);
    for (const Hear& h : p->hear) heard |= h.direction_deg.has_value() && h.message.starts_with("hello");
  }
  EXPECT_TRUE(self);
  EXPECT_TRUE(heard);

  // Players seen in vision, with team and id.
  bool saw_player = false;
  for (const auto& line : fixture_lines("two_agents_a2.txt")) {
    const auto p = parse_percept(line);
    if (!p->vision) continue;
    for (const SeenPlayer& pl : p->vision->players) saw_player |= pl.team == "refA" && pl.id == 1 && !pl.parts.empty();
  }
  EXPECT_TRUE(saw_player);
}

TEST(protocol_fixtures, EverySentLineParsesAndWritesBackIdentically) {
  const auto names = testing::sent_fixture_names();
  ASSERT_GE(names.size(), 14u);
  std::size_t commands = 0;
  for (const std::string& name : names) {
    for (const std::string& line : fixture_lines(name)) {
      if (line.empty()) continue;  // nothing sent in reply to that frame
      const AgentCommands c = parse_agent_commands(line, {NumberMode::strict, {}});
      EXPECT_FALSE(c.error) << name << ": " << line;
      EXPECT_TRUE(c.warnings.empty()) << name << ": " << line;
      std::string wire;
      write_agent_commands(c.commands, wire);
      EXPECT_EQ(wire, line) << name;
      commands += c.commands.size();
    }
  }
  EXPECT_GT(commands, 10000u);
  const auto first = parse_agent_commands(fixture_lines("rest.sent_before_first.txt").at(0));
  EXPECT_EQ(std::get<SceneCommand>(first.commands.at(0)).rsg_path, "rsg/agent/nao/nao.rsg");
}

TEST(protocol_fixtures, MonitorCommandsOfTheKickoffRun) {
  std::vector<std::string> names;
  for (const std::string& line : fixture_lines("kickoff.monitor_sent.txt")) {
    const auto colon = line.find("): ");
    ASSERT_NE(colon, std::string::npos);
    const std::string command = line.substr(colon + 3);
    const TrainerCommands c = parse_trainer_commands(command);
    EXPECT_TRUE(c.warnings.empty());
    ASSERT_EQ(c.commands.size(), 1u);
    std::string wire;
    write_trainer_commands(c.commands, wire);
    EXPECT_EQ(wire, command);
  }
}

TEST(protocol_fixtures, EveryMonitorFrameParsesWritesBackAndBuildsTheScene) {
  const auto lines = fixture_lines("monitor.txt");
  ASSERT_EQ(lines.size(), 200u);
  MonitorScene scene;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto frame = parse_monitor_frame(lines[i]);
    ASSERT_TRUE(frame.ok()) << "monitor.txt:" << i + 1 << " " << frame.error().message() << " at " << *frame.error().offset();
    EXPECT_EQ(frame->kind, i < 3 ? MonitorFrameKind::full : MonitorFrameKind::delta);
    std::string wire;
    write_monitor_frame(*frame, wire);
    ASSERT_EQ(wire, lines[i]) << "monitor.txt:" << i + 1;
    const Status applied = scene.apply(*frame);
    ASSERT_TRUE(applied.ok()) << "monitor.txt:" << i + 1 << " " << applied.error().message();
    if (i == 1) {
      EXPECT_TRUE(find_agents(scene).empty());  // before init: matNum, matTeam
    }
  }
  EXPECT_EQ(scene.state().team_left, "ref");
  EXPECT_EQ(scene.state().play_modes.size(), 21u);
  EXPECT_EQ(scene.state().play_mode, 0);

  const auto ball = find_ball(scene);
  ASSERT_TRUE(ball);
  const auto ball_at = translation(scene.nodes()[*ball].world);
  EXPECT_NEAR(ball_at[0], 0.0, 1e-6);
  EXPECT_NEAR(ball_at[1], 0.0, 1e-6);
  EXPECT_NEAR(ball_at[2], 0.042, 0.001);

  const auto agent = find_agent(scene, FieldSide::left, 1);
  ASSERT_TRUE(agent);
  const auto meshes = robot_meshes(scene, *agent);
  std::vector<std::string> bodies;
  for (const RobotMesh& m : meshes) bodies.push_back(m.body);
  EXPECT_EQ(bodies, (std::vector<std::string>{"naobody", "naohead", "rupperarm", "rlowerarm", "lupperarm",
                                              "llowerarm", "rthigh", "rshank", "rfoot", "lthigh", "lshank", "lfoot"}));
  // Beamed to (-3, 0): noise +-0.05 m; standing torso centre 0.36-0.40 m; upright (body z axis up).
  const auto torso = translation(meshes[0].body_world);
  EXPECT_NEAR(torso[0], -3.0, 0.06);
  EXPECT_NEAR(torso[1], 0.0, 0.06);
  EXPECT_GT(torso[2], 0.36);
  EXPECT_LT(torso[2], 0.40);
  EXPECT_GT(meshes[0].body_world[10], 0.99);
  const auto foot = translation(meshes[8].body_world);
  EXPECT_LT(foot[2], 0.05);
}

TEST(protocol_fixtures, MonitorFramesParsedIntoOneReusedFrameEqualFreshParses) {
  // Full frames between deltas (and a bad frame) leave nothing behind in the reused storage.
  const auto lines = fixture_lines("monitor.txt");
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < lines.size(); ++i) order.push_back(i);
  for (std::size_t i : {0, 150, 2, 1, 151}) order.push_back(i);
  MonitorFrame reused;
  for (std::size_t i : order) {
    if (i == 150) {
      ASSERT_FALSE(parse_monitor_frame(lines[i].substr(0, lines[i].size() / 2), reused).ok());
    }
    ASSERT_TRUE(parse_monitor_frame(lines[i], reused).ok()) << "monitor.txt:" << i + 1;
    const auto fresh = parse_monitor_frame(lines[i]);
    ASSERT_TRUE(fresh.ok());
    ASSERT_EQ(reused, *fresh) << "monitor.txt:" << i + 1;
  }
}

TEST(protocol_fixtures, DecoderReassemblesAWholeRecordingFromRandomChunks) {
  const auto lines = fixture_lines("monitor.agent.txt");
  std::string stream;
  for (const auto& line : lines) append_frame(line, stream);
  std::mt19937_64 rng(3100);
  FrameDecoder decoder;
  std::size_t next = 0;
  for (std::size_t at = 0; at < stream.size();) {
    const std::size_t n = std::min<std::size_t>(1 + rng() % 5000, stream.size() - at);
    decoder.feed(std::string_view(stream).substr(at, n));
    at += n;
    while (auto frame = decoder.next()) {
      ASSERT_LT(next, lines.size());
      ASSERT_EQ(*frame, lines[next]);
      ++next;
    }
  }
  EXPECT_EQ(next, lines.size());
  EXPECT_EQ(decoder.buffered_bytes(), 0u);
}

}  // namespace
}  // namespace gaitforge::protocol
