// Sequences as glTF animations: every bone keyed at every frame, LINEAR (glTF slerps the
// rotations, as the engine does between frames).
#include "core/coordinates.h"
#include "exporters/gltf/gltf_steps.h"

#include <cstring>

namespace gb::gltf {
namespace {

// The travel LX/LY/LZ took out of the sequence, in the glTF frame and metres. The engine
// stores linearmovement in its own axes (X forward = SMD -Y, Y left = SMD +X): back to the SMD
// frame that is (x, y, z) -> (y, -x, z), then the scene's basis change and scale.
glm::vec3 travel_in_gltf(const Scenes& scenes, const Sequence& sequence) {
  if (!scenes.options.restore_linear_movement) return glm::vec3(0.0f);
  glm::vec3 engine = sequence.linear_movement;
  if (!(sequence.motion & kMotionLX)) engine.x = 0.0f;
  if (!(sequence.motion & kMotionLY)) engine.y = 0.0f;
  if (!(sequence.motion & kMotionLZ)) engine.z = 0.0f;
  const glm::vec3 smd{engine.y, -engine.x, engine.z};
  const double scale = scenes.options.scale / scenes.converted.coordinates.metres_per_unit;
  return basis_change(scenes.source.coordinates.up, UpAxis::Y) * smd * float(scale);
}

// Keys of one bone, reused from bone to bone: translations xyz, rotations xyzw per frame.
struct Tracks {
  std::vector<float> translations;
  std::vector<float> rotations;
};

bool animates(const Animation& animation, int b) {
  return animation.bone_present.empty() ||
         (size_t(b) < animation.bone_present.size() && animation.bone_present[size_t(b)]);
}

// Poses of bone `b` over the animation; absent bones hold their rest pose.
void bone_tracks(const Scenes& scenes, const Animation& animation, int b, const glm::vec3& travel,
                 Tracks& tracks) {
  const Bone& source_bone = scenes.source.bones[size_t(b)];
  const bool present = animates(animation, b);
  const bool root = source_bone.parent < 0 || source_bone.parent >= b;
  const int frames = animation.frame_count();
  const PointChange change = point_change(scenes);
  const UpAxis up = scenes.source.coordinates.up;
  tracks.translations.resize(size_t(frames) * 3);
  tracks.rotations.resize(size_t(frames) * 4);
  glm::vec3 previous_position{0.0f}, converted{0.0f};
  glm::vec3 previous_euler{0.0f};
  glm::quat previous{1.0f, 0.0f, 0.0f, 0.0f};
  for (int f = 0; f < frames; ++f) {
    const BonePose& pose = present ? animation.pose(f, b) : source_bone.rest;
    // Bones often hold still for many frames, and most bones never move from their parent:
    // the same position or angles (bit for bit) give the key before, a rotation's hemisphere
    // included, without the conversion or the sines and cosines.
    if (f == 0 || std::memcmp(&pose.position, &previous_position, sizeof previous_position) != 0) {
      converted = apply(change, pose.position);
      previous_position = pose.position;
    }
    glm::vec3 translation = converted;
    if (root && frames > 1) translation += travel * (float(f) / float(frames - 1));
    if (f == 0 || std::memcmp(&pose.rotation, &previous_euler, sizeof previous_euler) != 0) {
      glm::quat rotation = gltf_rotation(pose.rotation, up);
      // q and -q are one rotation; keep neighbours in one hemisphere so no player spins the
      // long way round between two keys.
      if (f > 0 && glm::dot(rotation, previous) < 0.0f) rotation = -rotation;
      previous = rotation;
      previous_euler = pose.rotation;
    }
    float* t = &tracks.translations[size_t(f) * 3];
    t[0] = translation.x, t[1] = translation.y, t[2] = translation.z;
    float* r = &tracks.rotations[size_t(f) * 4];
    r[0] = previous.x, r[1] = previous.y, r[2] = previous.z, r[3] = previous.w;
  }
}

bool writable(const Scene& scene, int animation) {
  if (animation < 0 || size_t(animation) >= scene.animations.size()) return false;
  const Animation& a = scene.animations[size_t(animation)];
  return a.bone_count == int(scene.bones.size()) && a.frame_count() > 0 && !scene.bones.empty();
}

// `s` is the sequence's index in the scene, -1 for a stand-in (see write_animations). All keys
// of the animation share one buffer view.
void write_animation(Document& doc, const Scenes& scenes, const Sequence& sequence, int s,
                     size_t k) {
  const int index = sequence.blends[k];
  const Animation& source = scenes.source.animations[size_t(index)];
  const int frames = source.frame_count();
  const float fps = sequence.fps > 0.0f ? sequence.fps : 30.0f;
  std::vector<float> times;
  times.reserve(size_t(frames));
  for (int f = 0; f < frames; ++f) times.push_back(float(f) / fps);
  const int view = begin_buffer_view(doc);
  const int input = add_view_floats(doc, view, times, 1, "SCALAR", true);
  const glm::vec3 travel = travel_in_gltf(scenes, sequence);
  AnimationEntry animation;
  animation.name =
      sequence.blends.size() > 1 ? sequence.name + "_blend" + std::to_string(k) : sequence.name;
  animation.channels.reserve(2 * scenes.source.bones.size());
  Tracks tracks;
  for (int b = 0; b < int(scenes.source.bones.size()); ++b) {
    bone_tracks(scenes, source, b, travel, tracks);
    const int translations = add_view_floats(doc, view, tracks.translations, 3, "VEC3", false);
    const int rotations = add_view_floats(doc, view, tracks.rotations, 4, "VEC4", false);
    animation.channels.push_back({input, translations, b, "translation"});
    animation.channels.push_back({input, rotations, b, "rotation"});
  }
  JsonWriter extras(animation.extras);
  extras.begin_object();
  sequence_members(extras, sequence, s, int(k));
  extras.member("animation", source.name);
  extras.member("restored_linear_movement", travel != glm::vec3(0.0f));
  extras.end_object();
  doc.animations.push_back(std::move(animation));
}

// What the sequences' keys add: buffer bytes (times, translations, rotations, view
// alignment), accessors and animations, reserved at once so that the buffer and the lists
// (8 000 accessors for soldier.mdl) do not grow by copying themselves over and over.
struct KeyTotals {
  size_t bytes = 0;
  size_t accessors = 0;
  size_t animations = 0;
};

KeyTotals sequence_key_totals(const Scenes& scenes) {
  KeyTotals totals;
  const size_t bones = scenes.source.bones.size();
  const size_t per_frame = sizeof(float) * (1 + 7 * bones);
  for (const Sequence& sequence : scenes.source.game.sequences)
    for (int blend : sequence.blends)
      if (writable(scenes.source, blend)) {
        totals.bytes +=
            size_t(scenes.source.animations[size_t(blend)].frame_count()) * per_frame + 3;
        totals.accessors += 1 + 2 * bones;
        ++totals.animations;
      }
  return totals;
}

} // namespace

int write_animations(Document& doc, const Scenes& scenes) {
  int written = 0;
  const auto& sequences = scenes.source.game.sequences;
  const KeyTotals totals = sequence_key_totals(scenes);
  doc.bin.reserve(doc.bin.size() + totals.bytes);
  doc.accessors.reserve(doc.accessors.size() + totals.accessors);
  doc.animations.reserve(doc.animations.size() + totals.animations);
  for (size_t s = 0; s < sequences.size(); ++s) {
    for (size_t k = 0; k < sequences[s].blends.size(); ++k) {
      if (!writable(scenes.source, sequences[s].blends[k])) continue;
      write_animation(doc, scenes, sequences[s], int(s), k);
      ++written;
    }
  }
  // Animations no sequence plays (scenes from SMDs or glTF without a QC) still go out, under
  // their own name and rate, so that nothing is dropped.
  std::vector<bool> played(scenes.source.animations.size(), false);
  for (const Sequence& sequence : sequences)
    for (int blend : sequence.blends)
      if (blend >= 0 && size_t(blend) < played.size()) played[size_t(blend)] = true;
  for (size_t a = 0; a < played.size(); ++a) {
    if (played[a] || !writable(scenes.source, int(a))) continue;
    Sequence stand_in;
    stand_in.name = scenes.source.animations[a].name;
    stand_in.fps = scenes.source.animations[a].fps;
    stand_in.blends = {int(a)};
    write_animation(doc, scenes, stand_in, -1, 0);
    ++written;
  }
  return written;
}

} // namespace gb::gltf
