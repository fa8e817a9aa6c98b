// The page's JSON messages, built from the recorded rcssserver3d stream.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "gaitforge/view/page_messages.hpp"

namespace gaitforge::view {
namespace {

protocol::MonitorScene recorded_scene(std::size_t frames) {
  std::ifstream in(std::string(GAITFORGE_FIXTURES_DIR) + "/monitor.txt", std::ios::binary);
  EXPECT_TRUE(in.good());
  protocol::MonitorScene scene;
  std::string line;
  for (std::size_t i = 0; i < frames && std::getline(in, line); ++i) {
    auto frame = protocol::parse_monitor_frame(line);
    EXPECT_TRUE(frame.ok());
    EXPECT_TRUE(scene.apply(*frame).ok());
  }
  return scene;
}

TEST(ViewPageMessages, NumbersAndStringsAreValidJson) {
  std::string out;
  append_json_number(out, 1.5);
  out.push_back(' ');
  append_json_number(out, -0.00001, 4);
  out.push_back(' ');
  append_json_number(out, 30.0);
  out.push_back(' ');
  append_json_number(out, std::nan(""));
  out.push_back(' ');
  append_json_number(out, 0.123456789, 4);
  EXPECT_EQ(out, "1.5 0 30 null 0.1235");
  out.clear();
  append_json_string(out, "a\"b\\c\n\x01");
  EXPECT_EQ(out, "\"a\\\"b\\\\c\\n\\u0001\"");
}

TEST(ViewPageMessages, BodyShapesComeFromTheDatasheetForEveryMeshBody) {
  std::vector<std::string> names;
  for (const BodyShape& shape : robot_body_shapes()) names.push_back(shape.name);
  for (const char* name : {"naobody", "naohead", "rupperarm", "rlowerarm", "rthigh", "rshank", "rfoot", "lupperarm",
                           "lfoot"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
  EXPECT_EQ(robot_body_shapes().front().shape, "box");  // the torso
  EXPECT_GT(robot_body_shapes().front().size_m[2], 0.1);
}

// The recorded stream shows one robot (left 1 of team "ut") walking: its 12 meshes, each a known
// body, with unit quaternions, the torso near the standing height; the ball and the field.
TEST(ViewPageMessages, SceneMessageOfTheRecordedStream) {
  const protocol::MonitorScene scene = recorded_scene(200);
  const std::string message = scene_message(scene, 7, std::nullopt);
  EXPECT_TRUE(message.starts_with("{\"type\":\"scene\",\"frame\":7,\"time\":"));
  EXPECT_NE(message.find("\"field\":{\"FieldLength\":30,\"FieldWidth\":20,\"GoalWidth\":2.1"), std::string::npos);
  EXPECT_NE(message.find("\"ball\":["), std::string::npos);
  const auto agents = protocol::find_agents(scene);
  ASSERT_EQ(agents.size(), 1u);
  const std::regex part(R"(\[(\d+),(-?[\d.]+),(-?[\d.]+),(-?[\d.]+),(-?[\d.]+),(-?[\d.]+),(-?[\d.]+),(-?[\d.]+)\])");
  std::size_t parts = 0;
  for (auto it = std::sregex_iterator(message.begin(), message.end(), part); it != std::sregex_iterator(); ++it) {
    const std::size_t body = std::stoul((*it)[1]);
    EXPECT_LT(body, robot_body_shapes().size());
    double norm = 0;
    for (int c = 5; c <= 8; ++c) norm += std::stod((*it)[c]) * std::stod((*it)[c]);
    EXPECT_NEAR(norm, 1.0, 1e-3);
    if (robot_body_shapes()[body].name == "naobody") {
      EXPECT_GT(std::stod((*it)[4]), 0.2);
      EXPECT_LT(std::stod((*it)[4]), 0.5);
    }
    ++parts;
  }
  EXPECT_EQ(parts, 12u);
  EXPECT_NE(message.find("\"side\":\"" + std::string(agents[0].side == protocol::FieldSide::left ? "left" : "right") +
                         "\",\"unum\":" + std::to_string(agents[0].unum)),
            std::string::npos);
}

TEST(ViewPageMessages, StatusOfALogNamesItsPlayerState) {
  SourceStatus status;
  status.live = false;
  status.connected = true;
  status.source = "game.log";
  status.lines = 10;
  status.playing = true;
  status.speed = 2;
  const std::string message = status_message(status);
  EXPECT_EQ(message,
            "{\"type\":\"status\",\"live\":false,\"connected\":true,\"source\":\"game.log\",\"message\":\"\","
            "\"lines\":10,\"playing\":true,\"speed\":2,\"step\":0.2,\"firstTime\":0,\"lastTime\":0}");
  EXPECT_TRUE(hello_message(true).starts_with("{\"type\":\"hello\",\"source\":\"live\",\"bodies\":[{\"name\":\"naobody\""));
}

}  // namespace
}  // namespace gaitforge::view
