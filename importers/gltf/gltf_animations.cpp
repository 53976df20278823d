// glTF animations sampled at a fixed rate into per-bone local poses. Every node's TRS is
// evaluated (channels over the rest transform), so nodes between bones and above the root
// bones move their bones too.
#include "importers/gltf/gltf_internal.h"

#include <algorithm>
#include <cmath>

namespace gb::gltf_in {
namespace {

enum class Path { Translation, Rotation, Scale };
enum class Interpolation { Linear, Step, Cubic };

struct Channel {
  int node = 0;
  Path path = Path::Translation;
  Interpolation interpolation = Interpolation::Linear;
  std::vector<float> times;
  std::vector<glm::vec4> values; // cubic: in-tangent, value, out-tangent per key
};

Interpolation interpolation_of(const Context& ctx, const std::string& name,
                               const std::string& where) {
  if (name == "LINEAR" || name.empty()) return Interpolation::Linear;
  if (name == "STEP") return Interpolation::Step;
  if (name == "CUBICSPLINE") return Interpolation::Cubic;
  ctx.fail(where + ": unknown interpolation '" + name + "'");
}

bool read_channel(Context& ctx, const tinygltf::Animation& a, size_t c, const std::string& where,
                  Channel& out) {
  const tinygltf::AnimationChannel& channel = a.channels[c];
  const std::string& path = channel.target_path;
  if (path == "weights") return false; // read_animations says so, once per animation
  if (path != "translation" && path != "rotation" && path != "scale") {
    ctx.warn(where + ": channel path '" + path + "' ignored");
    return false;
  }
  if (channel.target_node < 0) return false; // targets something an extension defines
  if (size_t(channel.target_node) >= ctx.model.nodes.size())
    ctx.fail(where + ": target node " + std::to_string(channel.target_node) + " does not exist");
  if (channel.sampler < 0 || size_t(channel.sampler) >= a.samplers.size())
    ctx.fail(where + ": sampler " + std::to_string(channel.sampler) + " does not exist");
  const tinygltf::AnimationSampler& sampler = a.samplers[size_t(channel.sampler)];
  out.node = channel.target_node;
  out.path = path == "translation" ? Path::Translation
             : path == "rotation"  ? Path::Rotation
                                   : Path::Scale;
  out.interpolation = interpolation_of(ctx, sampler.interpolation, where);
  const AccessorData input = read_accessor(ctx, sampler.input, "input of " + where);
  const AccessorData output = read_accessor(ctx, sampler.output, "output of " + where);
  const int width = out.path == Path::Rotation ? 4 : 3;
  const size_t per_key = out.interpolation == Interpolation::Cubic ? 3 : 1;
  if (input.components != 1 || input.count == 0 || output.components != width ||
      output.count != input.count * per_key)
    ctx.fail(where + ": " + std::to_string(input.count) + " times but " +
             std::to_string(output.count) + " values of " + std::to_string(output.components) +
             " components");
  for (size_t k = 0; k < input.count; ++k) {
    out.times.push_back(float(input.values[k]));
    if (k > 0 && !(out.times[k] >= out.times[k - 1]))
      ctx.fail(where + ": key times decrease at key " + std::to_string(k));
  }
  for (size_t k = 0; k < output.count; ++k) {
    glm::vec4 v(0.0f);
    for (int i = 0; i < width; ++i) v[i] = float(output.at(k, i));
    out.values.push_back(v);
  }
  return true;
}

glm::vec4 hermite(const Channel& ch, size_t k, float s, float dt) {
  const glm::vec4 v0 = ch.values[k * 3 + 1], b0 = ch.values[k * 3 + 2];
  const glm::vec4 v1 = ch.values[k * 3 + 4], a1 = ch.values[k * 3 + 3];
  const float s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * dt * b0 + (-2 * s3 + 3 * s2) * v1 +
         (s3 - s2) * dt * a1;
}

glm::quat as_quat(const glm::vec4& v) {
  return glm::quat(v.w, v.x, v.y, v.z);
}

// The channel's value at time t (clamped to the keys), as xyz or quaternion xyzw.
glm::vec4 sample(const Channel& ch, float t) {
  const size_t keys = ch.times.size();
  const size_t stride = ch.interpolation == Interpolation::Cubic ? 3 : 1;
  const size_t offset = stride == 3 ? 1 : 0;
  if (t <= ch.times.front()) return ch.values[offset];
  if (t >= ch.times.back()) return ch.values[(keys - 1) * stride + offset];
  const size_t k =
      size_t(std::upper_bound(ch.times.begin(), ch.times.end(), t) - ch.times.begin()) - 1;
  const float dt = ch.times[k + 1] - ch.times[k];
  const float s = dt > 0.0f ? (t - ch.times[k]) / dt : 0.0f;
  if (ch.interpolation == Interpolation::Step) return ch.values[k];
  if (ch.interpolation == Interpolation::Cubic) return hermite(ch, k, s, dt);
  if (ch.path != Path::Rotation) return glm::mix(ch.values[k], ch.values[k + 1], s);
  const glm::quat q = glm::slerp(as_quat(ch.values[k]), as_quat(ch.values[k + 1]), s);
  return {q.x, q.y, q.z, q.w};
}

void apply(const Channel& ch, float t, std::vector<Trs>& locals) {
  const glm::vec4 v = sample(ch, t);
  Trs& trs = locals[size_t(ch.node)];
  if (ch.path == Path::Translation) trs.translation = glm::vec3(v);
  if (ch.path == Path::Scale) trs.scale = glm::vec3(v);
  if (ch.path == Path::Rotation) {
    const glm::quat q = as_quat(v);
    const float length = glm::length(q);
    trs.rotation = length > 0.0f ? q / length : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  }
}

// A bone moves when a channel drives its node or a non-bone node between it and its parent
// bone (or above it, for root bones).
std::vector<uint8_t> animated_bones(const NodeTree& tree, const Skeleton& skeleton,
                                    const std::vector<Channel>& channels) {
  std::vector<bool> driven(tree.parent.size(), false);
  for (const Channel& ch : channels) driven[size_t(ch.node)] = true;
  std::vector<uint8_t> present(skeleton.node_of_bone.size(), 0);
  for (size_t b = 0; b < present.size(); ++b) {
    int node = skeleton.node_of_bone[b];
    do {
      if (driven[size_t(node)]) present[b] = 1;
      node = tree.parent[size_t(node)];
    } while (node >= 0 && skeleton.bone_of_node[size_t(node)] < 0);
  }
  return present;
}

Animation sample_animation(Context& ctx, const NodeTree& tree, const Skeleton& skeleton,
                           const Scene& scene, const std::vector<Channel>& channels, float fps,
                           const std::string& name) {
  Animation out;
  out.name = name;
  out.fps = fps;
  out.bone_count = int(scene.bones.size());
  out.bone_present = animated_bones(tree, skeleton, channels);
  float start = 0.0f, end = 0.0f;
  for (size_t c = 0; c < channels.size(); ++c) {
    start = c ? std::min(start, channels[c].times.front()) : channels[c].times.front();
    end = c ? std::max(end, channels[c].times.back()) : channels[c].times.back();
  }
  const double span = double(end - start) * fps;
  if (!(span < 1e6))
    ctx.fail("animation '" + out.name + "': " + std::to_string(end - start) +
             " s is too long to sample");
  const int frames = int(std::lround(span)) + 1;
  for (int f = 0; f < frames; ++f) {
    const float t = std::min(end, start + float(f) / fps);
    std::vector<Trs> locals = tree.rest;
    for (const Channel& ch : channels) apply(ch, t, locals);
    const std::vector<BonePose> poses = bone_poses(ctx, tree, skeleton, scene.bones, locals);
    out.poses.insert(out.poses.end(), poses.begin(), poses.end());
  }
  return out;
}

} // namespace

std::vector<int> read_animations(Context& ctx, const NodeTree& tree, const Skeleton& skeleton,
                                 const std::vector<float>& fps, Scene& scene) {
  std::vector<int> scene_index(ctx.model.animations.size(), -1);
  for (size_t a = 0; a < ctx.model.animations.size(); ++a) {
    const tinygltf::Animation& source = ctx.model.animations[a];
    std::vector<Channel> channels;
    for (size_t c = 0; c < source.channels.size(); ++c) {
      Channel channel;
      const std::string where = "animation " + std::to_string(a) + " channel " + std::to_string(c);
      if (read_channel(ctx, source, c, where, channel)) channels.push_back(std::move(channel));
    }
    const std::string label = "animation " + std::to_string(a) + " (" + source.name + ")";
    const auto weights = std::count_if(source.channels.begin(), source.channels.end(),
                                       [](const auto& c) { return c.target_path == "weights"; });
    if (weights > 0 && size_t(weights) == source.channels.size()) {
      ctx.warn(label + " drives only morph weights; dropped (Half-Life models have no morph "
                       "targets; the meshes keep their default weights)");
      continue;
    }
    if (weights > 0)
      ctx.warn(label + ": " + std::to_string(weights) +
               " morph weight channels dropped (the meshes keep their default weights)");
    if (channels.empty() || scene.bones.empty()) {
      ctx.warn(label + " moves no bone; skipped");
      continue;
    }
    if (fps[a] > 1000.0f || !(fps[a] > 0.0f))
      ctx.fail("animation " + std::to_string(a) + ": bad rate");
    const std::string name = source.name.empty() ? "animation" + std::to_string(a) : source.name;
    Animation animation = sample_animation(ctx, tree, skeleton, scene, channels, fps[a], name);
    scene_index[a] = int(scene.animations.size());
    scene.animations.push_back(std::move(animation));
  }
  return scene_index;
}

} // namespace gb::gltf_in
