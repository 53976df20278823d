// Reading a sequence's animations into compiled-bone order (studiomdl-behaviour.md §6
// "skeleton in an animation SMD", §8.5, §10.1).
#include "core/engine_limits.h"
#include "core/error.h"
#include "core/math.h"
#include "exporters/mdl/sequence_steps.h"
#include "formats/mdl/mdl_layout.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace gb::compile {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The SMD times of an animation that lie within the sequence's `frame` range.
struct FrameRange {
  int first = 0; // SMD time
  int last = -1;
  int count() const { return last - first + 1; }
};

FrameRange frames_in_range(const Animation& animation, const Sequence& sequence) {
  FrameRange range;
  range.first = std::max(animation.first_frame, sequence.frame_start);
  range.last = std::min(animation.first_frame + animation.frame_count() - 1, sequence.frame_end);
  return range;
}

const Animation& blend_animation(const Scene& scene, const Sequence& sequence, size_t blend,
                                 const std::string& file) {
  const int index = sequence.blends[blend];
  if (index < 0 || size_t(index) >= scene.animations.size())
    fail_in_file(file, "sequence \"" + sequence.name + "\" blend " + std::to_string(blend) +
                           " refers to animation " + std::to_string(index) + ", the scene has " +
                           std::to_string(scene.animations.size()));
  const Animation& animation = scene.animations[size_t(index)];
  if (animation.bone_count != int(scene.bones.size()))
    fail_in_file(file, "animation \"" + animation.name + "\" of sequence \"" + sequence.name +
                           "\" has " + std::to_string(animation.bone_count) +
                           " bones, the skeleton has " + std::to_string(scene.bones.size()) +
                           ": the animation must be mapped onto the scene's bones");
  return animation;
}

void check_sequence_shape(const Sequence& sequence, const std::string& file) {
  if (sequence.blends.empty())
    fail_in_file(file,
                 "sequence \"" + sequence.name + "\" has no animation: give at least one SMD");
  if (sequence.blends.size() > size_t(kGoldsrcLimits.blends))
    fail_in_file(file, "sequence \"" + sequence.name + "\" has " +
                           std::to_string(sequence.blends.size()) + " blends, the engine allows " +
                           std::to_string(kGoldsrcLimits.blends) + ": remove blend animations");
}

FrameRange sequence_range(const Animation& animation, const Sequence& sequence,
                          const std::string& file) {
  const FrameRange range = frames_in_range(animation, sequence);
  if (range.count() <= 0)
    fail_in_file(file, "sequence \"" + sequence.name + "\": animation \"" + animation.name +
                           "\" has no frame within the frame range " +
                           std::to_string(sequence.frame_start) + ".." +
                           std::to_string(sequence.frame_end));
  if (range.count() > kGoldsrcLimits.frames)
    fail_in_file(file, "sequence \"" + sequence.name + "\" has " + std::to_string(range.count()) +
                           " frames, the engine allows " + std::to_string(kGoldsrcLimits.frames) +
                           ": shorten it with `frame start end` or split it");
  return range;
}

// An animated root bone as studiomdl stores it: minus the sequence origin, turned about Z by
// 90 degrees plus `rotate` (exact, since Z is the outermost rotation).
BonePose turn_root(BonePose pose, const Sequence& sequence) {
  const double angle = (90.0 + double(sequence.rotate_degrees)) * kPi / 180.0;
  const double c = std::cos(angle), s = std::sin(angle);
  const glm::vec3 p = pose.position - sequence.origin;
  pose.position.x = float(c * p.x - s * p.y);
  pose.position.y = float(s * p.x + c * p.y);
  pose.position.z = p.z;
  pose.rotation.z = float(pose.rotation.z + angle);
  return pose;
}

BonePose default_pose(const compiled::Bone& bone) {
  BonePose pose;
  pose.position = {bone.value[0], bone.value[1], bone.value[2]};
  pose.rotation = {bone.value[3], bone.value[4], bone.value[5]};
  return pose;
}

// One animated bone: root turn, mirroring, sequence scale, wrapped angles (§6).
BonePose animated_pose(BonePose pose, bool root, bool mirrored, const Sequence& sequence) {
  if (root) pose = turn_root(pose, sequence);
  if (mirrored) pose.position = -pose.position;
  pose.position *= sequence.scale;
  pose.rotation = {wrap_angle(pose.rotation.x), wrap_angle(pose.rotation.y),
                   wrap_angle(pose.rotation.z)};
  return pose;
}

bool bone_present(const Animation& animation, int scene_bone) {
  return animation.bone_present.empty() || (size_t(scene_bone) < animation.bone_present.size() &&
                                            animation.bone_present[size_t(scene_bone)] != 0);
}

// Blend poses for SMD times range.first .. range.last. A blend shorter than blend 0 repeats
// its last frame (Valve reads undefined memory there, §16 quirk 17).
BlendPoses read_blend(const Animation& animation, const FrameRange& range, const Sequence& sequence,
                      const BoneTable& table, const std::vector<uint8_t>& mirrored) {
  BlendPoses blend;
  blend.frame_count = range.count();
  blend.bone_count = int(table.bones.size());
  blend.poses.resize(size_t(blend.frame_count) * size_t(blend.bone_count));
  const int available = animation.frame_count();
  for (int f = 0; f < blend.frame_count; ++f) {
    const int source = std::clamp(range.first + f - animation.first_frame, 0, available - 1);
    for (int b = 0; b < blend.bone_count; ++b) {
      const compiled::Bone& bone = table.bones[size_t(b)];
      const int scene_bone = bone.scene_bone;
      if (!bone_present(animation, scene_bone) || available <= 0) {
        blend.at(f, b) = default_pose(bone); // roots stay unturned, as in studiomdl (§8.5)
        continue;
      }
      blend.at(f, b) = animated_pose(animation.pose(source, scene_bone), bone.parent < 0,
                                     mirrored[size_t(scene_bone)] != 0, sequence);
    }
  }
  return blend;
}

void note_short_blend(const Animation& animation, const Sequence& sequence, size_t blend,
                      const FrameRange& range, std::vector<std::string>* messages) {
  const FrameRange own = frames_in_range(animation, sequence);
  if (!messages || (own.first == range.first && own.last == range.last)) return;
  messages->push_back("sequence \"" + sequence.name + "\" blend " + std::to_string(blend) + " (\"" +
                      animation.name + "\") covers frames " + std::to_string(own.first) + ".." +
                      std::to_string(own.last) + ", blend 0 covers " + std::to_string(range.first) +
                      ".." + std::to_string(range.last) +
                      ": missing frames repeat its nearest frame");
}

// Valve fills table bones an animation lacks with their default pose (§8.5) without a word;
// that is almost always an export mistake, so say which bones it hit.
void note_absent_bones(const Animation& animation, const Sequence& sequence, const BoneTable& table,
                       std::vector<std::string>* messages) {
  if (!messages || animation.bone_present.empty()) return;
  std::string names;
  int count = 0;
  for (const compiled::Bone& bone : table.bones) {
    if (bone_present(animation, bone.scene_bone)) continue;
    if (++count <= 3) names += (count > 1 ? ", \"" : "\"") + bone.name + "\"";
  }
  if (count == 0) return;
  if (count > 3) names += " and " + std::to_string(count - 3) + " more";
  messages->push_back("sequence \"" + sequence.name + "\": animation \"" + animation.name +
                      "\" does not animate " + names +
                      ": default pose used (a root bone is then not turned)");
}

} // namespace

SequenceFrames read_sequence_frames(const Scene& scene, const Sequence& sequence,
                                    const BoneTable& table, const CompileOptions& options,
                                    std::vector<std::string>* messages) {
  const std::string& file = options.source_name;
  check_sequence_shape(sequence, file);
  const std::vector<uint8_t> mirrored = mirrored_scene_bones(scene);
  const FrameRange range =
      sequence_range(blend_animation(scene, sequence, 0, file), sequence, file);
  SequenceFrames frames;
  frames.first_frame = range.first;
  frames.frame_count = range.count();
  for (size_t b = 0; b < sequence.blends.size(); ++b) {
    const Animation& animation = blend_animation(scene, sequence, b, file);
    if (b > 0) note_short_blend(animation, sequence, b, range, messages);
    note_absent_bones(animation, sequence, table, messages);
    frames.blends.push_back(read_blend(animation, range, sequence, table, mirrored));
  }
  return frames;
}

} // namespace gb::compile
