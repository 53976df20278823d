#include "core/linear_movement.h"

#include <vector>

namespace gb {

static void add_travel(const std::vector<Bone>& bones, Animation& animation, glm::vec3 travel) {
  const int frames = animation.frame_count();
  if (frames < 2) return;
  for (int frame = 0; frame < frames; ++frame) {
    const float fraction = float(frame) / float(frames - 1);
    for (int bone = 0; bone < animation.bone_count; ++bone)
      if (bones[size_t(bone)].parent < 0 && animation.bone_present[size_t(bone)])
        animation.pose(frame, bone).position += travel * fraction;
  }
}

void restore_linear_movement(Scene& scene) {
  std::vector<bool> done(scene.animations.size(), false);
  for (const Sequence& sequence : scene.game.sequences) {
    if (!(sequence.motion & (kMotionLX | kMotionLY | kMotionLZ))) continue;
    glm::vec3 engine = sequence.linear_movement; // only the flagged axes were extracted
    if (!(sequence.motion & kMotionLX)) engine.x = 0.0f;
    if (!(sequence.motion & kMotionLY)) engine.y = 0.0f;
    if (!(sequence.motion & kMotionLZ)) engine.z = 0.0f;
    const glm::vec3 smd(engine.y, -engine.x, engine.z);
    for (int index : sequence.blends) {
      if (index < 0 || size_t(index) >= scene.animations.size() || done[size_t(index)]) continue;
      add_travel(scene.bones, scene.animations[size_t(index)], smd);
      done[size_t(index)] = true;
    }
  }
}

} // namespace gb
