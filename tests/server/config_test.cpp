#include "gaitforge/server/command_line.hpp"
#include "gaitforge/server/config_file.hpp"

#include <gtest/gtest.h>

namespace gaitforge::server {
namespace {

TEST(ServerConfigFile, SetsEverySection) {
  Settings settings;
  const Status applied = apply_config_text(R"(
[noise]
beam_xy_m = 0
[senses]
mypos = true
ballpos = true
[rules]
referee = false
half_time_s = 600
[field]
length_m = 9
[limits]
sync_timeout_s = 2.5
max_frame_bytes = 4096
)", "t.toml", settings);
  ASSERT_TRUE(applied.ok()) << applied.error().message();
  EXPECT_EQ(settings.noise.beam_noise_xy_m, 0.0);
  EXPECT_TRUE(settings.senses.my_pos);
  EXPECT_FALSE(settings.senses.my_orien);
  EXPECT_TRUE(settings.senses.ball_pos);
  EXPECT_FALSE(settings.rules.referee);
  EXPECT_EQ(settings.rules.half_time_s, 600.0);
  EXPECT_EQ(settings.field.length_m, 9.0);
  EXPECT_EQ(settings.timing.sync_timeout_s, 2.5);
  EXPECT_EQ(settings.network.max_frame_bytes, 4096u);
}

TEST(ServerConfigFile, ErrorsNameFileLineAndKey) {
  Settings settings;
  Status applied = apply_config_text("[rules]\n\nreferee = 3\n", "s.toml", settings);
  ASSERT_FALSE(applied.ok());
  EXPECT_EQ(applied.error().message(), "s.toml:3: [rules] referee: expected true or false");
  applied = apply_config_text("[noise]\nbeam_xy = 0.1\n", "s.toml", settings);
  EXPECT_EQ(applied.error().message(), "s.toml:2: [noise] beam_xy: unknown key");
  applied = apply_config_text("[nois]\nbeam_xy_m = 0.1\n", "s.toml", settings);
  EXPECT_EQ(applied.error().message(), "s.toml:1: unknown section [nois]");
  applied = apply_config_text("[field]\nlength_m = \n", "s.toml", settings);
  ASSERT_FALSE(applied.ok());
  EXPECT_EQ(applied.error().message().rfind("s.toml:2:", 0), 0u) << applied.error().message();
}

TEST(ServerConfigFile, IntegersOutsideTheirTypeOrBoundAreRejected) {
  Settings settings;
  // 2^31 would wrap an int to its most negative value: every contact a touching foul.
  Status applied = apply_config_text("[rules]\nmax_touch_group_size = 2147483648\n", "i.toml", settings);
  ASSERT_FALSE(applied.ok());
  EXPECT_EQ(applied.error().message(), "i.toml:2: [rules] max_touch_group_size: expected an integer in [0, 2147483647]");
  EXPECT_EQ(settings.rules.max_touch_group_size, 2);
  applied = apply_config_text("[rules]\nmax_num_safe_reposition_attempts = 10001\n", "i.toml", settings);
  ASSERT_FALSE(applied.ok());
  EXPECT_EQ(applied.error().message(), "i.toml:2: [rules] max_num_safe_reposition_attempts: expected an integer in [0, 10000]");
  applied = apply_config_text("[rules]\nmax_num_safe_reposition_attempts = 10000\n"
                            "max_players_inside_own_area = 2147483647\n[limits]\nmax_frame_bytes = 4294967295\n",
                            "i.toml", settings);
  ASSERT_TRUE(applied.ok()) << applied.error().message();
  EXPECT_EQ(settings.rules.max_num_safe_reposition_attempts, 10000);
  EXPECT_EQ(settings.network.max_frame_bytes, 4294967295u);
  applied = apply_config_text("[limits]\nmax_frame_bytes = 4294967296\n", "i.toml", settings);
  ASSERT_FALSE(applied.ok());
  EXPECT_EQ(applied.error().message(), "i.toml:2: [limits] max_frame_bytes: expected an integer in [0, 4294967295]");
}

TEST(ServerConfigFile, TheShippedDefaultFileIsValidAndHoldsTheDefaults) {
  Settings settings;
  const Status applied = apply_config_file(GAITFORGE_SOURCE_DIR "/configs/server/default.toml", settings);
  ASSERT_TRUE(applied.ok()) << applied.error().message();
  const Settings defaults;
  EXPECT_EQ(settings.rules.half_time_s, defaults.rules.half_time_s);
  EXPECT_EQ(settings.noise.beam_noise_angle_deg, defaults.noise.beam_noise_angle_deg);
  EXPECT_EQ(settings.field.width_m, defaults.field.width_m);
}

TEST(ServerConfigFile, TheAutomaticRefereesParametersAreSettable) {
  Settings settings;
  const Status applied = apply_config_text(R"(
[rules]
use_charging = false
charging_min_speed_m_s = 0.5
charging_immunity_s = 2
max_touch_group_size = 3
max_players_inside_own_area = 4
goalie_ground_max_s = 40
foul_hold_s = 1
max_num_safe_reposition_attempts = 7
pass_mode_score_wait_s = 5
)", "r.toml", settings);
  ASSERT_TRUE(applied.ok()) << applied.error().message();
  EXPECT_FALSE(settings.rules.use_charging);
  EXPECT_EQ(settings.rules.charging_min_speed_m_s, 0.5);
  EXPECT_EQ(settings.rules.charging_immunity_s, 2.0);
  EXPECT_EQ(settings.rules.max_touch_group_size, 3);
  EXPECT_EQ(settings.rules.max_players_inside_own_area, 4);
  EXPECT_EQ(settings.rules.goalie_ground_max_s, 40.0);
  EXPECT_EQ(settings.rules.foul_hold_s, 1.0);
  EXPECT_EQ(settings.rules.max_num_safe_reposition_attempts, 7);
  EXPECT_EQ(settings.rules.pass_mode_score_wait_s, 5.0);

  Settings shipped;
  ASSERT_TRUE(apply_config_file(GAITFORGE_SOURCE_DIR "/configs/server/default.toml", shipped).ok());
  const RuleSettings defaults;
  EXPECT_EQ(shipped.rules.charging_min_ball_speed_angle_deg, defaults.charging_min_ball_speed_angle_deg);
  EXPECT_EQ(shipped.rules.charging_min_coll_ball_dist_m, defaults.charging_min_coll_ball_dist_m);
  EXPECT_EQ(shipped.rules.not_standing_max_s, defaults.not_standing_max_s);
  EXPECT_EQ(shipped.rules.max_num_safe_reposition_attempts, 100);
}

Settings parse(std::vector<const char*> args) {
  args.insert(args.begin(), "gaitforge-server");
  auto parsed = parse_command_line(static_cast<int>(args.size()), args.data());
  EXPECT_TRUE(std::holds_alternative<Settings>(parsed));
  return std::holds_alternative<Settings>(parsed) ? std::get<Settings>(parsed) : Settings{};
}

TEST(ServerCommandLine, DefaultsAreTheRealServers) {
  const Settings s = parse({});
  EXPECT_EQ(s.network.agent_port, 3100);
  EXPECT_EQ(s.network.monitor_port, 3200);
  EXPECT_EQ(s.network.bind_address, "127.0.0.1");
  EXPECT_FALSE(s.timing.sync);
  EXPECT_TRUE(s.timing.realtime);
  EXPECT_FALSE(s.log.quiet);
}

TEST(ServerCommandLine, SyncImpliesNoPacingUnlessAskedAndIsQuiet) {
  Settings s = parse({"--sync", "--agent-port", "0", "--server-port", "0", "--seed", "7"});
  EXPECT_TRUE(s.timing.sync);
  EXPECT_FALSE(s.timing.realtime);
  EXPECT_TRUE(s.log.quiet);
  EXPECT_EQ(s.network.agent_port, 0);
  EXPECT_EQ(s.seed, 7u);
  s = parse({"--sync", "--realtime", "--verbose"});
  EXPECT_TRUE(s.timing.realtime);
  EXPECT_FALSE(s.log.quiet);
  s = parse({"--no-realtime", "--no-referee", "--max-time", "12.5"});
  EXPECT_FALSE(s.timing.realtime);
  EXPECT_FALSE(s.rules.referee);
  EXPECT_TRUE(s.rules.self_collision_freeze);
  EXPECT_EQ(s.timing.max_time_s, 12.5);
}

TEST(ServerCommandLine, BadFlagsAndVersionExitEarly) {
  const char* bad[] = {"gaitforge-server", "--agent-port", "hello"};
  auto parsed = parse_command_line(3, bad);
  ASSERT_TRUE(std::holds_alternative<EarlyExit>(parsed));
  EXPECT_NE(std::get<EarlyExit>(parsed).exit_code, 0);
  const char* version[] = {"gaitforge-server", "--version"};
  parsed = parse_command_line(2, version);
  ASSERT_TRUE(std::holds_alternative<EarlyExit>(parsed));
  EXPECT_EQ(std::get<EarlyExit>(parsed).exit_code, 0);
  EXPECT_NE(std::get<EarlyExit>(parsed).text.find("gaitforge-server"), std::string::npos);
}

}  // namespace
}  // namespace gaitforge::server
