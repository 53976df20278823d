// Hand-built scenes for the compiler tests: a 10-unit cube whose bottom corners sit on bone 0
// and top corners on bone 1, one 16x8 indexed texture, one 3-frame animation and sequence.
#pragma once

#include "core/scene.h"
#include "exporters/mdl/compile_steps.h"

#include <cmath>

namespace gb::test {

inline Image test_image(const std::string& name, int w, int h) {
  Image img;
  img.name = name;
  img.width = w;
  img.height = h;
  img.pixels.resize(size_t(w) * size_t(h));
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = uint8_t(i * 7 % 256);
  for (size_t i = 0; i < img.palette.size(); ++i) img.palette[i] = uint8_t(i % 256);
  return img;
}

inline Vertex corner(glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
  Vertex v;
  v.position = p;
  v.normal = n;
  v.uv = uv;
  v.bone = p.z > 5.0f ? 1 : 0;
  return v;
}

// Two counter-clockwise triangles (seen from outside) per face.
inline void add_quad(Mesh& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 n,
                     int material = 0) {
  const glm::vec2 ua(0.0f, 0.0f), ub(1.0f, 0.0f), uc(1.0f, 1.0f), ud(0.0f, 1.0f);
  Triangle t1{material, {corner(a, n, ua), corner(b, n, ub), corner(c, n, uc)}};
  Triangle t2{material, {corner(a, n, ua), corner(c, n, uc), corner(d, n, ud)}};
  mesh.triangles.push_back(t1);
  mesh.triangles.push_back(t2);
}

inline Mesh cube_mesh() {
  Mesh m;
  m.name = "cube";
  const float s = 10.0f;
  glm::vec3 p[8];
  for (int i = 0; i < 8; ++i)
    p[i] = glm::vec3(i & 1 ? s : 0.0f, i & 2 ? s : 0.0f, i & 4 ? s : 0.0f);
  add_quad(m, p[0], p[2], p[3], p[1], {0, 0, -1}); // bottom
  add_quad(m, p[4], p[5], p[7], p[6], {0, 0, 1});  // top
  add_quad(m, p[0], p[1], p[5], p[4], {0, -1, 0}); // front (-y)
  add_quad(m, p[2], p[6], p[7], p[3], {0, 1, 0});  // back
  add_quad(m, p[0], p[4], p[6], p[2], {-1, 0, 0}); // left
  add_quad(m, p[1], p[3], p[7], p[5], {1, 0, 0});  // right
  return m;
}

inline Scene cube_scene() {
  Scene scene;
  Bone root;
  root.name = "root";
  Bone child;
  child.name = "child";
  child.parent = 0;
  child.rest.position = {0.0f, 0.0f, 10.0f};
  scene.bones = {root, child};
  scene.meshes.push_back(cube_mesh());
  scene.meshes[0].bind_pose = {root.rest, child.rest};
  Material mat;
  mat.name = "skin.bmp";
  mat.image = 0;
  scene.materials.push_back(mat);
  scene.images.push_back(test_image("skin.bmp", 16, 8));
  Animation anim;
  anim.name = "idle";
  anim.bone_count = 2;
  anim.bone_present = {1, 1};
  for (int f = 0; f < 3; ++f) {
    BonePose r = root.rest, c = child.rest;
    r.position.x = float(f);
    c.rotation.z = 0.1f * float(f);
    anim.poses.push_back(r);
    anim.poses.push_back(c);
  }
  scene.animations.push_back(anim);
  Sequence seq;
  seq.name = "idle";
  seq.blends = {0};
  seq.loop = true;
  scene.game.sequences.push_back(seq);
  scene.game.model_name = "models/cube.mdl";
  BodyPart part;
  part.name = "body";
  BodyModel bm;
  bm.name = "cube_ref";
  bm.mesh = 0;
  part.models.push_back(bm);
  scene.game.body_parts.push_back(part);
  return scene;
}

// The identity bone table of cube_scene (what build_bone_table gives for it).
inline compile::BoneTable cube_bones(const Scene& scene) {
  compile::BoneTable table;
  for (size_t i = 0; i < scene.bones.size(); ++i) {
    compiled::Bone b;
    b.name = scene.bones[i].name;
    b.parent = scene.bones[i].parent;
    const BonePose& rest = scene.bones[i].rest;
    b.value = {rest.position.x, rest.position.y, rest.position.z,
               rest.rotation.x, rest.rotation.y, rest.rotation.z};
    b.scene_bone = int(i);
    table.bones.push_back(b);
    table.scene_to_compiled.push_back(int(i));
  }
  return table;
}

} // namespace gb::test
