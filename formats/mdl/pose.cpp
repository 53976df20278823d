#include "formats/mdl/pose.h"

#include "core/error.h"
#include "core/math.h"
#include "formats/mdl/anim_decode.h"

#include <algorithm>
#include <string>

namespace gb::mdl {

namespace {

BonePose pose_from_channels(const std::array<float, 6>& c) {
  return BonePose{glm::vec3(c[0], c[1], c[2]), glm::vec3(c[3], c[4], c[5])};
}

const std::vector<compiled::BoneAnimation>& blend_of(const compiled::Model& model, int sequence,
                                                     int blend) {
  const std::string what = "model '" + model.name + "'";
  if (sequence < 0 || size_t(sequence) >= model.sequences.size())
    fail_in_file(what, "sequence " + std::to_string(sequence) + " does not exist (" +
                           std::to_string(model.sequences.size()) + " sequences)");
  const compiled::Sequence& seq = model.sequences[size_t(sequence)];
  if (blend < 0 || size_t(blend) >= seq.blends.size())
    fail_in_file(what, "sequence '" + seq.name + "' has no blend " + std::to_string(blend));
  const auto& anims = seq.blends[size_t(blend)];
  if (anims.size() != model.bones.size())
    fail_in_file(what, "sequence '" + seq.name + "' blend " + std::to_string(blend) + " has " +
                           std::to_string(anims.size()) + " bone animations for " +
                           std::to_string(model.bones.size()) + " bones");
  return anims;
}

StreamOrigin origin_of(const compiled::Model& model, int sequence, int blend, size_t bone,
                       int channel) {
  return StreamOrigin{"model '" + model.name + "'", 0,
                      "sequence '" + model.sequences[size_t(sequence)].name + "' blend " +
                          std::to_string(blend) + " bone " + std::to_string(bone) + " channel " +
                          std::to_string(channel)};
}

} // namespace

std::vector<BonePose> default_pose(const compiled::Model& model) {
  std::vector<BonePose> poses;
  poses.reserve(model.bones.size());
  for (const compiled::Bone& bone : model.bones) poses.push_back(pose_from_channels(bone.value));
  return poses;
}

std::vector<BonePose> sequence_pose(const compiled::Model& model, int sequence, int blend,
                                    int frame) {
  const auto& anims = blend_of(model, sequence, blend);
  std::vector<BonePose> poses;
  poses.reserve(model.bones.size());
  for (size_t b = 0; b < model.bones.size(); ++b) {
    std::array<float, 6> channels = model.bones[b].value;
    for (int c = 0; c < 6; ++c) {
      const auto& items = anims[b].channels[size_t(c)];
      if (items.empty()) continue; // no data: the bone default
      const int16_t stored =
          decode_channel_frame(items, frame, origin_of(model, sequence, blend, b, c));
      channels[size_t(c)] += float(stored) * model.bones[b].scale[size_t(c)];
    }
    poses.push_back(pose_from_channels(channels));
  }
  return poses;
}

std::vector<BonePose> sequence_frames(const compiled::Model& model, int sequence, int blend) {
  const auto& anims = blend_of(model, sequence, blend);
  const int frames = model.sequences[size_t(sequence)].frame_count;
  const size_t bones = model.bones.size();
  const size_t n = size_t(frames < 0 ? 0 : frames);
  std::vector<BonePose> out(n * bones);
  // One bone at a time, channel-major (values[c * n + f]), reused: each channel is a tight
  // loop, and each pose is then written once.
  std::vector<int16_t> stored(n);
  std::vector<float> values(6 * n);
  for (size_t b = 0; b < bones; ++b) {
    const compiled::Bone& bone = model.bones[b];
    for (size_t c = 0; c < 6; ++c) {
      float* channel = values.data() + c * n;
      const auto& items = anims[b].channels[c];
      if (items.empty()) { // no data: the bone default
        std::fill(channel, channel + n, bone.value[c]);
        continue;
      }
      // The origin (a few strings) is made only for the message of a stream that is short:
      // decode_channel walks the same way and throws there.
      if (!decode_channel_into(items, stored))
        decode_channel(items, frames, origin_of(model, sequence, blend, b, int(c)));
      for (size_t f = 0; f < n; ++f) channel[f] = bone.value[c] + float(stored[f]) * bone.scale[c];
    }
    for (size_t f = 0; f < n; ++f)
      out[f * bones + b] =
          BonePose{glm::vec3(values[f], values[n + f], values[2 * n + f]),
                   glm::vec3(values[3 * n + f], values[4 * n + f], values[5 * n + f])};
  }
  return out;
}

std::vector<glm::mat4> bone_matrices(const compiled::Model& model,
                                     const std::vector<BonePose>& local_poses) {
  if (local_poses.size() != model.bones.size())
    fail_in_file("model '" + model.name + "'", std::to_string(local_poses.size()) + " poses for " +
                                                   std::to_string(model.bones.size()) + " bones");
  std::vector<glm::mat4> world(model.bones.size());
  for (size_t i = 0; i < model.bones.size(); ++i) {
    const int parent = model.bones[i].parent;
    if (parent >= int(i) || parent < -1)
      fail_in_file("model '" + model.name + "'", "bone " + std::to_string(i) + " has parent " +
                                                     std::to_string(parent) +
                                                     ", which does not precede it");
    const glm::mat4 local = pose_matrix(local_poses[i]);
    world[i] = parent < 0 ? local : world[size_t(parent)] * local;
  }
  return world;
}

namespace {

std::vector<glm::vec3> transform_all(const std::vector<glm::vec3>& points,
                                     const std::vector<uint8_t>& bones,
                                     const std::vector<glm::mat4>& matrices, float w,
                                     const std::string& what) {
  if (bones.size() != points.size())
    fail_in_file(what, std::to_string(points.size()) + " entries but " +
                           std::to_string(bones.size()) + " bone bytes");
  std::vector<glm::vec3> out;
  out.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    if (bones[i] >= matrices.size())
      fail_in_file(what, "entry " + std::to_string(i) + " is bound to bone " +
                             std::to_string(bones[i]) + " of " + std::to_string(matrices.size()));
    out.push_back(glm::vec3(matrices[bones[i]] * glm::vec4(points[i], w)));
  }
  return out;
}

} // namespace

std::vector<glm::vec3> posed_vertices(const compiled::SubModel& model,
                                      const std::vector<glm::mat4>& matrices) {
  return transform_all(model.vertices, model.vertex_bones, matrices, 1.0f,
                       "submodel '" + model.name + "' vertices");
}

std::vector<glm::vec3> posed_normals(const compiled::SubModel& model,
                                     const std::vector<glm::mat4>& matrices) {
  return transform_all(model.normals, model.normal_bones, matrices, 0.0f,
                       "submodel '" + model.name + "' normals");
}

} // namespace gb::mdl
