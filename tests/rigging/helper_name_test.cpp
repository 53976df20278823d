// Helper bone names fit MDL's char[32] and never collide, ASCII case ignored.
#include "core/rigging/helper_bones.h"

#include <gtest/gtest.h>

namespace gb::test {
namespace {

TEST(RiggingHelperName, NamesTheJointsAndTheShare) {
  EXPECT_EQ(helper_name("thigh", "knee", 75, {"thigh", "knee"}), "helper_thigh_knee_75");
}

TEST(RiggingHelperName, CutTo31Characters) {
  const std::string name = helper_name("Bip01 L Forearm", "Bip01 L UpperArm", 50, {});
  EXPECT_EQ(name, std::string("helper_Bip01 L Forearm_Bip01 L UpperArm_50").substr(0, 31));
  EXPECT_EQ(name.size(), 31u);
}

TEST(RiggingHelperName, MadeUniqueWithinTheLimit) {
  const std::string first = helper_name("Bip01 L Forearm", "Bip01 L UpperArm", 50, {});
  // Cut names of another pair collide with it; a name differing only in case collides too.
  const std::string second = helper_name("Bip01 L Forearm", "Bip01 L UpperArm", 75, {first});
  EXPECT_EQ(second, first.substr(0, 29) + "_2");
  const std::string third = helper_name("Bip01 L Forearm", "Bip01 L UpperArm", 25, {first, second});
  EXPECT_EQ(third, first.substr(0, 29) + "_3");
  EXPECT_EQ(helper_name("a", "b", 50, {"HELPER_A_B_50"}), "helper_a_b_50_2");
}

} // namespace
} // namespace gb::test
