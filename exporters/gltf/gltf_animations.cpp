// Sequences as glTF animations: every bone keyed at every frame, LINEAR (glTF slerps the
// rotations, as the engine does between frames).
#include "core/coordinates.h"
#include "exporters/gltf/gltf_steps.h"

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
  const double scale =
      scenes.source.coordinates.metres_per_unit / scenes.converted.coordinates.metres_per_unit;
  return basis_change(scenes.source.coordinates.up, UpAxis::Y) * smd * float(scale);
}

struct Tracks {
  std::vector<glm::vec3> translations;
  std::vector<glm::vec4> rotations; // x, y, z, w
};

// Poses of bone `b` over the animation; absent bones hold their rest pose.
Tracks bone_tracks(const Scenes& scenes, int animation, int b, const glm::vec3& travel) {
  const Animation& converted = scenes.converted.animations[size_t(animation)];
  const Animation& source = scenes.source.animations[size_t(animation)];
  const Bone& bone = scenes.converted.bones[size_t(b)];
  const bool present =
      converted.bone_present.empty() ||
      (size_t(b) < converted.bone_present.size() && converted.bone_present[size_t(b)]);
  const bool root = bone.parent < 0 || bone.parent >= b;
  const int frames = converted.frame_count();
  Tracks tracks;
  glm::quat previous{1.0f, 0.0f, 0.0f, 0.0f};
  for (int f = 0; f < frames; ++f) {
    NodePose pose =
        present ? node_pose(converted.pose(f, b), source.pose(f, b), scenes.source.coordinates.up)
                : node_pose(bone.rest, scenes.source.bones[size_t(b)].rest,
                            scenes.source.coordinates.up);
    if (root && frames > 1) pose.translation += travel * (float(f) / float(frames - 1));
    // q and -q are one rotation; keep neighbours in one hemisphere so no player spins the
    // long way round between two keys.
    if (f > 0 && glm::dot(pose.rotation, previous) < 0.0f) pose.rotation = -pose.rotation;
    previous = pose.rotation;
    tracks.translations.push_back(pose.translation);
    tracks.rotations.push_back(
        {pose.rotation.x, pose.rotation.y, pose.rotation.z, pose.rotation.w});
  }
  return tracks;
}

void add_channel(Json& animation, int input, int output, int node, const char* path) {
  int sampler = int(animation["samplers"].size());
  animation["samplers"].push_back(
      {{"input", input}, {"interpolation", "LINEAR"}, {"output", output}});
  animation["channels"].push_back(
      {{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}});
}

bool writable(const Scene& scene, int animation) {
  if (animation < 0 || size_t(animation) >= scene.animations.size()) return false;
  const Animation& a = scene.animations[size_t(animation)];
  return a.bone_count == int(scene.bones.size()) && a.frame_count() > 0 && !scene.bones.empty();
}

// `s` is the sequence's index in the scene, -1 for a stand-in (see write_animations).
void write_animation(Document& doc, const Scenes& scenes, const Sequence& sequence, int s,
                     size_t k) {
  const int index = sequence.blends[k];
  const int frames = scenes.converted.animations[size_t(index)].frame_count();
  const float fps = sequence.fps > 0.0f ? sequence.fps : 30.0f;
  std::vector<float> times;
  for (int f = 0; f < frames; ++f) times.push_back(float(f) / fps);
  const int input = add_scalars(doc, times, true);
  const glm::vec3 travel = travel_in_gltf(scenes, sequence);
  Json animation = Json::object();
  animation["name"] =
      sequence.blends.size() > 1 ? sequence.name + "_blend" + std::to_string(k) : sequence.name;
  animation["channels"] = Json::array();
  animation["samplers"] = Json::array();
  for (int b = 0; b < int(scenes.converted.bones.size()); ++b) {
    Tracks tracks = bone_tracks(scenes, index, b, travel);
    add_channel(animation, input, add_vec3(doc, tracks.translations, 0, false), b, "translation");
    add_channel(animation, input, add_vec4(doc, tracks.rotations, 0), b, "rotation");
  }
  animation["extras"] = sequence_extras(sequence, s, int(k));
  animation["extras"]["animation"] = scenes.source.animations[size_t(index)].name;
  animation["extras"]["restored_linear_movement"] = travel != glm::vec3(0.0f);
  append(doc, "animations", std::move(animation));
}

} // namespace

int write_animations(Document& doc, const Scenes& scenes) {
  int written = 0;
  const auto& sequences = scenes.source.game.sequences;
  for (size_t s = 0; s < sequences.size(); ++s) {
    for (size_t k = 0; k < sequences[s].blends.size(); ++k) {
      if (!writable(scenes.converted, sequences[s].blends[k])) continue;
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
    if (played[a] || !writable(scenes.converted, int(a))) continue;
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
