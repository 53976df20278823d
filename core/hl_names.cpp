#include "core/hl_names.h"

#include "core/scene.h"
#include "core/strings.h"

#include <array>
#include <charconv>

namespace gb {

namespace {

// Index i holds activity i + 1.
constexpr std::array<std::string_view, 76> kActivities = {
    "ACT_IDLE",
    "ACT_GUARD",
    "ACT_WALK",
    "ACT_RUN",
    "ACT_FLY",
    "ACT_SWIM",
    "ACT_HOP",
    "ACT_LEAP",
    "ACT_FALL",
    "ACT_LAND",
    "ACT_STRAFE_LEFT",
    "ACT_STRAFE_RIGHT",
    "ACT_ROLL_LEFT",
    "ACT_ROLL_RIGHT",
    "ACT_TURN_LEFT",
    "ACT_TURN_RIGHT",
    "ACT_CROUCH",
    "ACT_CROUCHIDLE",
    "ACT_STAND",
    "ACT_USE",
    "ACT_SIGNAL1",
    "ACT_SIGNAL2",
    "ACT_SIGNAL3",
    "ACT_TWITCH",
    "ACT_COWER",
    "ACT_SMALL_FLINCH",
    "ACT_BIG_FLINCH",
    "ACT_RANGE_ATTACK1",
    "ACT_RANGE_ATTACK2",
    "ACT_MELEE_ATTACK1",
    "ACT_MELEE_ATTACK2",
    "ACT_RELOAD",
    "ACT_ARM",
    "ACT_DISARM",
    "ACT_EAT",
    "ACT_DIESIMPLE",
    "ACT_DIEBACKWARD",
    "ACT_DIEFORWARD",
    "ACT_DIEVIOLENT",
    "ACT_BARNACLE_HIT",
    "ACT_BARNACLE_PULL",
    "ACT_BARNACLE_CHOMP",
    "ACT_BARNACLE_CHEW",
    "ACT_SLEEP",
    "ACT_INSPECT_FLOOR",
    "ACT_INSPECT_WALL",
    "ACT_IDLE_ANGRY",
    "ACT_WALK_HURT",
    "ACT_RUN_HURT",
    "ACT_HOVER",
    "ACT_GLIDE",
    "ACT_FLY_LEFT",
    "ACT_FLY_RIGHT",
    "ACT_DETECT_SCENT",
    "ACT_SNIFF",
    "ACT_BITE",
    "ACT_THREAT_DISPLAY",
    "ACT_FEAR_DISPLAY",
    "ACT_EXCITED",
    "ACT_SPECIAL_ATTACK1",
    "ACT_SPECIAL_ATTACK2",
    "ACT_COMBAT_IDLE",
    "ACT_WALK_SCARED",
    "ACT_RUN_SCARED",
    "ACT_VICTORY_DANCE",
    "ACT_DIE_HEADSHOT",
    "ACT_DIE_CHESTSHOT",
    "ACT_DIE_GUTSHOT",
    "ACT_DIE_BACKSHOT",
    "ACT_FLINCH_HEAD",
    "ACT_FLINCH_CHEST",
    "ACT_FLINCH_STOMACH",
    "ACT_FLINCH_LEFTARM",
    "ACT_FLINCH_RIGHTARM",
    "ACT_FLINCH_LEFTLEG",
    "ACT_FLINCH_RIGHTLEG",
};

struct MotionName {
  std::string_view name;
  uint32_t flag;
};

constexpr std::array<MotionName, 15> kMotions = {{
    {"X", kMotionX},
    {"Y", kMotionY},
    {"Z", kMotionZ},
    {"XR", kMotionXR},
    {"YR", kMotionYR},
    {"ZR", kMotionZR},
    {"LX", kMotionLX},
    {"LY", kMotionLY},
    {"LZ", kMotionLZ},
    {"AX", kMotionAX},
    {"AY", kMotionAY},
    {"AZ", kMotionAZ},
    {"AXR", kMotionAXR},
    {"AYR", kMotionAYR},
    {"AZR", kMotionAZR},
}};

} // namespace

int activity_number(std::string_view name) {
  for (size_t i = 0; i < kActivities.size(); ++i)
    if (equals_ignore_case(name, kActivities[i])) return int(i) + 1;
  if (!starts_with_ignore_case(name, "ACT_") || name.size() == 4) return 0;
  int number = 0;
  std::string_view digits = name.substr(4);
  auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), number);
  if (error != std::errc() || end != digits.data() + digits.size()) return 0;
  return number;
}

std::string activity_name(int number) {
  if (number < 1 || number > int(kActivities.size())) return {};
  return std::string(kActivities[size_t(number) - 1]);
}

uint32_t motion_flag(std::string_view name) {
  for (const auto& motion : kMotions)
    if (equals_ignore_case(name, motion.name)) return motion.flag;
  return 0;
}

std::string motion_name(uint32_t flag) {
  for (const auto& motion : kMotions)
    if (motion.flag == flag) return std::string(motion.name);
  return {};
}

} // namespace gb
