#include <gtest/gtest.h>

#include "gaitforge/protocol/monitor.hpp"

namespace gaitforge::protocol {
namespace {

Matrix4 translation_matrix(double x, double y, double z) {
  Matrix4 m = kIdentity4;
  m[12] = x;
  m[13] = y;
  m[14] = z;
  return m;
}

SceneNode transform(Matrix4 slt, std::vector<SceneNode> children = {}) {
  SceneNode n;
  n.kind = SceneNodeKind::transform;
  n.slt = slt;
  n.children = std::move(children);
  return n;
}

SceneNode mesh(std::string load, std::vector<std::string> materials) {
  SceneNode n;
  n.kind = SceneNodeKind::static_mesh;
  n.visible = true;
  n.load = std::move(load);
  n.scale = {0.1, 0.1, 0.1};
  n.materials = std::move(materials);
  return n;
}

// A light, the ball and one robot with a torso (and its mesh fix-up rotation) and a foot.
MonitorFrame small_full_frame() {
  MonitorFrame f;
  f.kind = MonitorFrameKind::full;
  f.state.parameters = {{"FieldLength", 30}, {"BallRadius", 0.042}};
  f.state.play_modes = {"BeforeKickOff", "KickOff_Left"};
  f.state.time_s = 0;
  f.state.team_left = "ref";
  f.state.half = 1;
  f.state.score_left = 0;
  f.state.score_right = 0;
  f.state.play_mode = 0;
  SceneNode light;
  light.kind = SceneNodeKind::light;
  light.diffuse = {1, 1, 1, 1};
  light.ambient = {0.8, 0.8, 0.8, 1};
  light.specular = {0.1, 0.1, 0.1, 1};
  SceneNode marker;
  marker.kind = SceneNodeKind::primitive_mesh;
  marker.visible = false;
  marker.transparent = true;
  marker.load = "StdUnitCylinder";
  marker.load_params = {"1", "1"};
  marker.scale = {0.2, 0.2, 0.02};
  marker.material = "matSelect";
  const Matrix4 model_fix = {-1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1};
  f.nodes = {
      transform(translation_matrix(-10, 10, 10), {light}),
      transform(translation_matrix(1, 2, 0.042), {mesh("models/soccerball.obj", {"soccerball_rcs-soccerball.png"})}),
      transform(kIdentity4,
                {transform(translation_matrix(-3, 0, 0.38),
                           {transform(model_fix, {mesh("models/naobody0.obj", {"matNum1", "matLeft", "naowhite"})}),
                            transform(kIdentity4, {marker})}),
                 transform(translation_matrix(-3, 0.05, 0.01), {transform(model_fix, {mesh("models/lfoot.obj", {"matLeft"})})})}),
  };
  return f;
}

TEST(protocol_monitor, FullFrameRoundTrip) {
  const MonitorFrame f = small_full_frame();
  std::string wire;
  write_monitor_frame(f, wire);
  EXPECT_EQ(wire.find("((FieldLength 30)(BallRadius 0.042)(play_modes BeforeKickOff KickOff_Left)(time 0)(team_left ref)(half 1)"
            "(score_left 0)(score_right 0)(play_mode 0))(RSG 0 1)((nd TRF (SLT 1 0 0 0 0 1 0 0"),
            0u);
  EXPECT_NE(wire.find("(nd Light (setDiffuse 1 1 1 1) (setAmbient 0.8 0.8 0.8 1) (setSpecular 0.1 0.1 0.1 1))"),
            std::string::npos);
  EXPECT_NE(wire.find("(nd StaticMesh (setVisible 1) (load models/soccerball.obj) (sSc 0.1 0.1 0.1)"
                      "(resetMaterials soccerball_rcs-soccerball.png))"),
            std::string::npos);
  EXPECT_NE(wire.find("(nd SMN (setVisible 0) (setTransparent) (load StdUnitCylinder 1 1) (sSc 0.2 0.2 0.02) "
                      "(sMat matSelect))"),
            std::string::npos);
  const auto back = parse_monitor_frame(wire);
  ASSERT_TRUE(back.ok()) << back.error().message() << " at " << *back.error().offset();
  EXPECT_EQ(*back, f);
}

TEST(protocol_monitor, DeltaFormatAndItems) {
  MonitorFrame d;
  d.kind = MonitorFrameKind::delta;
  d.state.time_s = 12.34;
  d.state.fouls = {{1, 7, 2, 5}};
  d.state.pass_mode_score_wait_left_s = 2.5;
  SceneNode moved;
  moved.kind = SceneNodeKind::unchanged;
  moved.slt = translation_matrix(3.2104, -0.51, 0.042);
  SceneNode static_mesh;
  static_mesh.kind = SceneNodeKind::static_mesh;
  moved.children = {static_mesh};
  SceneNode still;
  still.kind = SceneNodeKind::unchanged;
  SceneNode toggled;
  toggled.kind = SceneNodeKind::primitive_mesh;
  toggled.visible = false;
  still.children = {toggled};
  d.nodes = {moved, still};
  std::string wire;
  write_monitor_frame(d, wire);
  EXPECT_EQ(wire,
            "((time 12.34)(foul 1 7 2 5)(pass_mode_score_wait_left 2.5))(RDS 0 1)"
            "((nd (SLT 1 0 0 0 0 1 0 0 0 0 1 0 3.2104 -0.51 0.042 1)(nd StaticMesh))(nd(nd SMN (setVisible 0))))");
  const auto back = parse_monitor_frame(wire);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, d);
}

MonitorFrame delta_of(const std::vector<SceneNode>& full_nodes) {
  // The delta the server sends when nothing changed: the same shape, no attributes.
  const auto strip = [](const auto& self, const SceneNode& n) -> SceneNode {
    SceneNode s;
    s.kind = n.kind == SceneNodeKind::static_mesh || n.kind == SceneNodeKind::primitive_mesh ? n.kind : SceneNodeKind::unchanged;
    for (const SceneNode& c : n.children) s.children.push_back(self(self, c));
    return s;
  };
  MonitorFrame d;
  d.kind = MonitorFrameKind::delta;
  for (const SceneNode& n : full_nodes) d.nodes.push_back(strip(strip, n));
  return d;
}

TEST(protocol_monitor, SceneAppliesFullThenDeltaAndFindsAgentBallAndBodies) {
  MonitorScene scene;
  const MonitorFrame full = small_full_frame();
  ASSERT_TRUE(scene.apply(full).ok());
  EXPECT_EQ(scene.state().team_left, "ref");

  const auto ball = find_ball(scene);
  ASSERT_TRUE(ball);
  EXPECT_EQ(translation(scene.nodes()[*ball].world), (std::array<double, 3>{1, 2, 0.042}));

  const auto agents = find_agents(scene);
  ASSERT_EQ(agents.size(), 1u);
  EXPECT_EQ(agents[0].unum, 1);
  EXPECT_EQ(agents[0].side, FieldSide::left);
  EXPECT_EQ(agents[0].root, 4u);
  EXPECT_FALSE(find_agent(scene, FieldSide::right, 1));

  auto meshes = robot_meshes(scene, agents[0]);
  ASSERT_EQ(meshes.size(), 2u);
  EXPECT_EQ(meshes[0].body, "naobody");
  EXPECT_EQ(translation(meshes[0].body_world), (std::array<double, 3>{-3, 0, 0.38}));
  EXPECT_EQ(meshes[0].body_world[10], 1.0);  // body frame: z up
  EXPECT_EQ(meshes[0].mesh_world[6], 1.0);   // mesh frame: the model's fix-up rotation
  EXPECT_EQ(meshes[1].body, "lfoot");

  // Move the torso by a delta; everything below it follows.
  MonitorFrame delta = delta_of(full.nodes);
  delta.state.time_s = 0.04;
  delta.nodes[2].children[0].slt = translation_matrix(-2, 1, 0.36);
  ASSERT_TRUE(scene.apply(delta).ok());
  meshes = robot_meshes(scene, agents[0]);
  EXPECT_EQ(translation(meshes[0].mesh_world), (std::array<double, 3>{-2, 1, 0.36}));
  EXPECT_EQ(scene.state().time_s, 0.04);
  EXPECT_EQ(scene.state().team_left, "ref");  // kept from the full frame

  // A delta of another shape is rejected and changes nothing.
  MonitorFrame wrong = delta_of(full.nodes);
  wrong.nodes[2].children.pop_back();
  const Status s = scene.apply(wrong);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message(), "delta child count differs from the scene");
  EXPECT_EQ(translation(robot_meshes(scene, agents[0])[0].mesh_world), (std::array<double, 3>{-2, 1, 0.36}));
}

TEST(protocol_monitor, WorldTransformsCompose) {
  const Matrix4 rot_z90 = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1};  // x -> y, then move +5 in x
  const Matrix4 r = multiply(rot_z90, translation_matrix(1, 0, 0));
  EXPECT_EQ(translation(r), (std::array<double, 3>{5, 1, 0}));
}

TEST(protocol_monitor, BodyNamesFromMeshFiles) {
  EXPECT_EQ(body_name_from_mesh("models/naobody0.obj"), "naobody");
  EXPECT_EQ(body_name_from_mesh("models/naobody1G.obj"), "naobody");
  EXPECT_EQ(body_name_from_mesh("models/rshank4.obj"), "rshank");
  EXPECT_EQ(body_name_from_mesh("models/lfoot.obj"), "lfoot");
  EXPECT_EQ(body_name_from_mesh("naohead"), "naohead");
}

}  // namespace
}  // namespace gaitforge::protocol
