// Ignored input is logged once per kind (and detail) per client and counted every time.
#include <gtest/gtest.h>

#include "warned_kinds.hpp"

namespace gaitforge::server {
namespace {

TEST(ServerWarnedKinds, AKindIsFirstOnceAndCountedEveryTime) {
  WarnedKinds warned;
  EXPECT_TRUE(warned.first(IgnoredInput::second_scene));
  EXPECT_FALSE(warned.first(IgnoredInput::second_scene));
  EXPECT_FALSE(warned.first(IgnoredInput::second_scene));
  EXPECT_TRUE(warned.first(IgnoredInput::beam));
  EXPECT_EQ(warned.count(IgnoredInput::second_scene), 3);
  EXPECT_EQ(warned.count(IgnoredInput::beam), 1);
  EXPECT_EQ(warned.count(IgnoredInput::scene), 0);
}

TEST(ServerWarnedKinds, EachDetailAndNameIsFirstOnceWithinItsKind) {
  WarnedKinds warned;
  EXPECT_TRUE(warned.first(IgnoredInput::no_effector, "lle7"));
  EXPECT_FALSE(warned.first(IgnoredInput::no_effector, "lle7"));
  EXPECT_TRUE(warned.first(IgnoredInput::no_effector, "rle7"));
  // The same detail under another kind, or with another name, is another warning.
  EXPECT_TRUE(warned.first(IgnoredInput::frame_warning, "lle7"));
  EXPECT_TRUE(warned.first(IgnoredInput::trainer_command, "unknown command", "(cheat"));
  EXPECT_TRUE(warned.first(IgnoredInput::trainer_command, "unknown command", "(steal"));
  EXPECT_FALSE(warned.first(IgnoredInput::trainer_command, "unknown command", "(cheat"));
  EXPECT_EQ(warned.count(IgnoredInput::no_effector), 3);
  EXPECT_EQ(warned.count(IgnoredInput::trainer_command), 3);
}

}  // namespace
}  // namespace gaitforge::server
