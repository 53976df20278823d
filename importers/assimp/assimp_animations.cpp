// Assimp animations sampled at a fixed rate into per-bone local poses. Every animated node's
// local transform is rebuilt from its keys (the others keep their rest transform), so nodes
// between bones and above the root bones move their bones too.
#include "importers/assimp/assimp_internal.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace gb::assimp_in {
namespace {

struct Channel {
  int node = 0;
  const aiNodeAnim* keys = nullptr;
  aiVector3D rest_position, rest_scale; // for a track without keys
  aiQuaternion rest_rotation;
};

template <typename Key> size_t key_before(const Key* keys, unsigned count, double t) {
  const Key* after = std::upper_bound(keys, keys + count, t,
                                      [](double time, const Key& k) { return time < k.mTime; });
  return after == keys ? 0 : size_t(after - keys) - 1;
}

template <typename Key> double fraction(const Key* keys, size_t k, double t) {
  const double dt = keys[k + 1].mTime - keys[k].mTime;
  return dt > 0.0 ? std::clamp((t - keys[k].mTime) / dt, 0.0, 1.0) : 0.0;
}

aiVector3D sample(const aiVectorKey* keys, unsigned count, double t, const aiVector3D& rest) {
  if (count == 0) return rest;
  const size_t k = key_before(keys, count, t);
  if (k + 1 >= count || t <= keys[0].mTime) return keys[k].mValue;
  const auto s = ai_real(fraction(keys, k, t));
  return keys[k].mValue + (keys[k + 1].mValue - keys[k].mValue) * s;
}

aiQuaternion sample(const aiQuatKey* keys, unsigned count, double t, const aiQuaternion& rest) {
  if (count == 0) return rest;
  const size_t k = key_before(keys, count, t);
  if (k + 1 >= count || t <= keys[0].mTime) return keys[k].mValue;
  aiQuaternion q;
  aiQuaternion::Interpolate(q, keys[k].mValue, keys[k + 1].mValue, ai_real(fraction(keys, k, t)));
  return q.Normalize();
}

glm::dmat4 local_at(const Channel& ch, double t) {
  const aiNodeAnim& a = *ch.keys;
  const aiVector3D p = sample(a.mPositionKeys, a.mNumPositionKeys, t, ch.rest_position);
  const aiVector3D s = sample(a.mScalingKeys, a.mNumScalingKeys, t, ch.rest_scale);
  const aiQuaternion r = sample(a.mRotationKeys, a.mNumRotationKeys, t, ch.rest_rotation);
  glm::dmat4 m = glm::mat4_cast(glm::dquat(r.w, r.x, r.y, r.z));
  m[0] *= double(s.x);
  m[1] *= double(s.y);
  m[2] *= double(s.z);
  m[3] = glm::dvec4(p.x, p.y, p.z, 1.0);
  return m;
}

// Nodes whose transform reaches a bone: the bones and their ancestors.
std::vector<bool> moving_nodes(const NodeTree& tree, const Skeleton& skeleton) {
  std::vector<bool> moves(tree.nodes.size(), false);
  for (int node : skeleton.node_of_bone)
    for (int n = node; n >= 0 && !moves[size_t(n)]; n = tree.parent[size_t(n)])
      moves[size_t(n)] = true;
  return moves;
}

std::vector<Channel> read_channels(Context& ctx, const aiAnimation& a, const NodeTree& tree,
                                   const std::vector<bool>& moves) {
  std::vector<Channel> channels;
  for (unsigned c = 0; c < a.mNumChannels; ++c) {
    const aiNodeAnim* keys = a.mChannels[c];
    const std::string name = keys->mNodeName.C_Str();
    const auto found = tree.by_name.find(name);
    if (found == tree.by_name.end() || !moves[size_t(found->second)]) {
      ctx.warn("animation '" + std::string(a.mName.C_Str()) + "': channel of node '" + name +
               "' moves no bone; ignored");
      continue;
    }
    Channel channel;
    channel.node = found->second;
    channel.keys = keys;
    tree.nodes[size_t(channel.node)]->mTransformation.Decompose(
        channel.rest_scale, channel.rest_rotation, channel.rest_position);
    channels.push_back(channel);
  }
  return channels;
}

// A bone is present when a channel drives its node or a non-bone node between it and its
// parent bone (or above it, for root bones): "driven" flows down through non-bone nodes.
std::vector<uint8_t> animated_bones(const NodeTree& tree, const Skeleton& skeleton,
                                    const std::vector<Channel>& channels) {
  std::vector<uint8_t> driven(tree.nodes.size(), 0);
  for (const Channel& ch : channels) driven[size_t(ch.node)] = 1;
  for (size_t n = 0; n < driven.size(); ++n) { // parents come first
    const int parent = tree.parent[n];
    if (parent >= 0 && skeleton.bone_of_node[size_t(parent)] < 0 && driven[size_t(parent)])
      driven[n] = 1;
  }
  std::vector<uint8_t> present;
  for (int node : skeleton.node_of_bone) present.push_back(driven[size_t(node)]);
  return present;
}

void key_span(const Channel& ch, double& start, double& end) {
  const aiNodeAnim& a = *ch.keys;
  auto span = [&](const auto* keys, unsigned count) {
    if (count == 0) return;
    start = std::min(start, keys[0].mTime);
    end = std::max(end, keys[count - 1].mTime);
  };
  span(a.mPositionKeys, a.mNumPositionKeys);
  span(a.mRotationKeys, a.mNumRotationKeys);
  span(a.mScalingKeys, a.mNumScalingKeys);
}

Animation sample_animation(Context& ctx, const NodeTree& tree, const Skeleton& skeleton,
                           const Frame& frame, const std::vector<Channel>& channels,
                           double ticks_per_second, float fps, const Scene& scene) {
  Animation out;
  out.fps = fps;
  out.bone_count = int(scene.bones.size());
  out.bone_present = animated_bones(tree, skeleton, channels);
  double start = INFINITY, end = -INFINITY;
  for (const Channel& ch : channels) key_span(ch, start, end);
  if (!(start <= end)) start = end = 0.0; // every track empty: one frame of rest
  const double span = (end - start) / ticks_per_second * fps;
  if (!(span < 1e5)) ctx.fail("animation of " + std::to_string(span) + " frames is too long");
  const int frames = int(std::lround(span)) + 1;
  for (int f = 0; f < frames; ++f) {
    const double t = std::min(end, start + f * ticks_per_second / fps);
    std::vector<glm::dmat4> locals = tree.rest;
    for (const Channel& ch : channels) locals[size_t(ch.node)] = local_at(ch, t);
    const std::vector<BonePose> poses =
        rigid_poses(ctx, scene.bones, bone_worlds(skeleton, world_matrices(tree, locals)), frame);
    out.poses.insert(out.poses.end(), poses.begin(), poses.end());
  }
  return out;
}

} // namespace

void read_animations(Context& ctx, const aiScene& scene, const NodeTree& tree,
                     const Skeleton& skeleton, const Frame& frame, float fps, Scene& out) {
  if (!(fps > 0.0f && fps <= 1000.0f)) ctx.fail("animation rate " + std::to_string(fps) + " fps");
  const std::vector<bool> moves = moving_nodes(tree, skeleton);
  for (unsigned i = 0; i < scene.mNumAnimations; ++i) {
    const aiAnimation& a = *scene.mAnimations[i];
    if (a.mNumMeshChannels > 0)
      ctx.warn_once("mesh animation", "mesh animations dropped (Half-Life models have none)");
    if (a.mNumMorphMeshChannels > 0)
      ctx.warn_once("morph animation", "morph animations dropped (Half-Life models have none)");
    const std::vector<Channel> channels = read_channels(ctx, a, tree, moves);
    std::string name = a.mName.C_Str();
    if (name.empty()) name = "animation" + std::to_string(i);
    if (channels.empty()) {
      ctx.warn("animation '" + name + "' moves no bone; skipped");
      continue;
    }
    // Assimp's documentation: a rate of 0 means the format did not say; 25 is its default.
    const double ticks_per_second = a.mTicksPerSecond > 0.0 ? a.mTicksPerSecond : 25.0;
    Animation animation =
        sample_animation(ctx, tree, skeleton, frame, channels, ticks_per_second, fps, out);
    animation.name = name;
    out.animations.push_back(std::move(animation));
  }
}

} // namespace gb::assimp_in
