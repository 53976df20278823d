// Small hand-built scenes for the compile-step tests.
#pragma once

#include "core/scene.h"

#include <string>
#include <vector>

namespace gb::compile::test {

inline Bone make_bone(const std::string& name, int parent, glm::vec3 position = glm::vec3(0.0f),
                      glm::vec3 rotation = glm::vec3(0.0f)) {
  Bone bone;
  bone.name = name;
  bone.parent = parent;
  bone.rest.position = position;
  bone.rest.rotation = rotation;
  return bone;
}

// One triangle whose three corners sit on `bone` at the given points.
inline Triangle triangle_on(int bone, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  Triangle triangle;
  const glm::vec3 points[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    triangle.corners[size_t(i)].position = points[i];
    triangle.corners[size_t(i)].bone = bone;
  }
  return triangle;
}

// A mesh with one small triangle per listed bone, and one body part using it.
inline void add_body(Scene& scene, const std::vector<int>& bones, float scale = 1.0f) {
  Mesh mesh;
  mesh.name = "reference";
  for (int bone : bones)
    mesh.triangles.push_back(triangle_on(bone, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  scene.meshes.push_back(mesh);
  BodyPart part;
  part.name = "body";
  BodyModel model;
  model.name = "reference";
  model.mesh = int(scene.meshes.size()) - 1;
  model.scale = scale;
  part.models.push_back(model);
  scene.game.body_parts.push_back(part);
}

// An animation over all scene bones, every frame at the rest pose, first frame `first`.
inline Animation rest_animation(const Scene& scene, const std::string& name, int frames,
                                int first = 0) {
  Animation animation;
  animation.name = name;
  animation.first_frame = first;
  animation.bone_count = int(scene.bones.size());
  animation.bone_present.assign(scene.bones.size(), 1);
  for (int f = 0; f < frames; ++f)
    for (const Bone& bone : scene.bones) animation.poses.push_back(bone.rest);
  return animation;
}

inline Sequence make_sequence(const std::string& name, int animation) {
  Sequence sequence;
  sequence.name = name;
  sequence.blends = {animation};
  return sequence;
}

} // namespace gb::compile::test
