// Turns the skeleton's time blocks into the bones' rest poses and one animation.
// studiomdl's rule for gaps: a bone missing from a time block, or a whole missing frame, is at
// position 0 rotation 0 (the previous frame is not carried over). We follow it, and warn.
#include "importers/smd/smd_sections.h"

#include <algorithm>
#include <cstdint>

namespace gb::smd {

namespace {

// Frames from the lowest to the highest time; beyond this a typo (time 100000000) would
// allocate gigabytes. studiomdl itself stores at most 2048 frames.
constexpr int64_t kMaxFrameSpan = 100000;
// Warnings of one kind printed in full before the rest are summarised in one line.
constexpr int kDetailedWarnings = 8;

std::string at(const std::string& file, int line) {
  return file + ":" + std::to_string(line) + ": ";
}

// Per frame, the line of its first time block (0 = the frame has no block); fills the poses.
std::vector<int> fill_frames(const Skeleton& skeleton, size_t frames, Animation& animation,
                             std::vector<uint8_t>& seen) {
  const size_t bones = size_t(animation.bone_count);
  std::vector<int> frame_line(frames, 0);
  for (size_t b = 0; b < skeleton.blocks.size(); ++b) {
    const TimeBlock& block = skeleton.blocks[b];
    const size_t frame = size_t(block.time - animation.first_frame);
    if (frame_line[frame] == 0) frame_line[frame] = block.line;
    const size_t end = b + 1 < skeleton.blocks.size() ? skeleton.blocks[b + 1].first_entry
                                                      : skeleton.entries.size();
    for (size_t e = block.first_entry; e < end; ++e) {
      const size_t slot = frame * bones + size_t(skeleton.entries[e].bone);
      animation.poses[slot] = skeleton.entries[e].pose;
      seen[slot] = 1;
    }
  }
  return frame_line;
}

void warn_missing_frames(const std::vector<int>& frame_line, int first_frame,
                         const std::string& file, Scene& scene) {
  int reported = 0, more = 0;
  for (size_t f = 0; f < frame_line.size(); ++f) {
    if (frame_line[f] != 0) continue;
    size_t last = f;
    while (frame_line[last + 1] == 0) ++last; // the highest frame always has a block
    if (reported++ < kDetailedWarnings) {
      const int a = first_frame + int(f), b = first_frame + int(last);
      const std::string times = a == b ? "time " + std::to_string(a)
                                       : "times " + std::to_string(a) + ".." + std::to_string(b);
      scene.warnings.push_back(at(file, frame_line[last + 1]) + times +
                               " missing before this block; every bone takes position 0 rotation "
                               "0 there");
    } else {
      ++more;
    }
    f = last;
  }
  if (more > 0)
    scene.warnings.push_back(file + ": " + std::to_string(more) + " more gaps in the times");
}

void warn_missing_bones(const std::vector<int>& frame_line, const std::vector<uint8_t>& seen,
                        const Animation& animation, const std::string& file, Scene& scene) {
  const size_t bones = size_t(animation.bone_count);
  int reported = 0, more = 0;
  for (size_t f = 0; f < frame_line.size(); ++f) {
    if (frame_line[f] == 0) continue;
    int missing = 0;
    std::string names;
    for (size_t b = 0; b < bones; ++b) {
      if (seen[f * bones + b]) continue;
      if (missing++ < 3) names += (names.empty() ? "'" : ", '") + scene.bones[b].name + "'";
    }
    if (missing == 0) continue;
    if (reported++ >= kDetailedWarnings) {
      ++more;
      continue;
    }
    if (missing > 3) names += ", ...";
    scene.warnings.push_back(
        at(file, frame_line[f]) + "time " + std::to_string(animation.first_frame + int(f)) + ": " +
        std::to_string(missing) + " of " + std::to_string(bones) + " bones have no pose (" + names +
        "); they take position 0 rotation 0");
  }
  if (more > 0)
    scene.warnings.push_back(file + ": " + std::to_string(more) +
                             " more time blocks with bones missing");
}

} // namespace

void apply_skeleton(const Skeleton& skeleton, const std::string& file, const std::string& name,
                    Scene& scene) {
  for (const PoseEntry& entry : skeleton.entries) scene.bones[size_t(entry.bone)].rest = entry.pose;
  if (skeleton.blocks.empty()) {
    if (skeleton.line > 0 && !scene.bones.empty())
      scene.warnings.push_back(at(file, skeleton.line) +
                               "skeleton block without a time block; every bone rests at "
                               "position 0 rotation 0");
    return;
  }
  auto [low, high] =
      std::minmax_element(skeleton.blocks.begin(), skeleton.blocks.end(),
                          [](const TimeBlock& a, const TimeBlock& b) { return a.time < b.time; });
  const int64_t span = int64_t(high->time) - int64_t(low->time) + 1;
  if (span > kMaxFrameSpan)
    fail_at_line(file, high->line, 1,
                 "times " + std::to_string(low->time) + ".." + std::to_string(high->time) +
                     " span more than " + std::to_string(kMaxFrameSpan) + " frames");

  Animation animation;
  animation.name = name;
  animation.first_frame = low->time;
  animation.bone_count = int(scene.bones.size());
  // An SMD animation defines every bone in every frame (missing = zero, studiomdl's rule), so
  // every bone is present; "absent" in the scene would mean "take the rest pose" instead.
  animation.bone_present.assign(scene.bones.size(), 1);
  animation.poses.resize(size_t(span) * scene.bones.size());
  std::vector<uint8_t> seen(animation.poses.size(), 0);
  const std::vector<int> frame_line = fill_frames(skeleton, size_t(span), animation, seen);
  warn_missing_frames(frame_line, animation.first_frame, file, scene);
  warn_missing_bones(frame_line, seen, animation, file, scene);
  scene.animations.push_back(std::move(animation));
}

} // namespace gb::smd
