#include "tests/gltf/gltf_test_scene.h"

namespace gb::test {
namespace {

Image test_image(const std::string& name, uint8_t shift) {
  Image image;
  image.name = name;
  image.width = 4;
  image.height = 4;
  image.format = PixelFormat::Indexed8;
  for (int i = 0; i < 16; ++i) image.pixels.push_back(uint8_t(i == 5 ? 255 : i + shift));
  for (int i = 0; i < 768; ++i) image.palette[size_t(i)] = uint8_t((i * 7 + shift) & 0xff);
  return image;
}

Vertex vertex(float x, float y, float z, float u, float v, int bone) {
  Vertex out;
  out.position = {x, y, z};
  out.normal = {0.0f, -1.0f, 0.0f}; // the quad faces the character's front, -Y
  out.uv = {u, v};
  out.bone = bone;
  return out;
}

// A quad in the XZ plane facing -Y, counter-clockwise seen from -Y.
Mesh quad(const std::string& name, int material, float offset) {
  Vertex a = vertex(-8, offset, 0, 0, 0, 0), b = vertex(8, offset, 0, 1, 0, 0);
  Vertex c = vertex(8, offset, 16, 1, 1, 1), d = vertex(-8, offset, 16, 0, 1, 1);
  Mesh mesh;
  mesh.name = name;
  mesh.triangles.push_back(Triangle{material, {a, b, c}});
  mesh.triangles.push_back(Triangle{material, {a, c, d}});
  return mesh;
}

Animation walk(const Scene& scene) {
  Animation animation;
  animation.name = "walk";
  animation.fps = 10.0f;
  animation.bone_count = 2;
  animation.bone_present = {1, 1};
  for (int f = 0; f < 5; ++f) {
    BonePose root = scene.bones[0].rest;
    BonePose child = scene.bones[1].rest;
    child.rotation.x += 0.1f * float(f);
    animation.poses.push_back(root);
    animation.poses.push_back(child);
  }
  return animation;
}

void add_game_data(Scene& scene) {
  Sequence sequence;
  sequence.name = "walk";
  sequence.blends = {0};
  sequence.fps = 10.0f;
  sequence.loop = true;
  sequence.motion = kMotionLX;
  sequence.linear_movement = {20.0f, 0.0f, 0.0f}; // 20 units engine-forward
  sequence.activity_name = "ACT_WALK";
  sequence.events.push_back(Event{2, 1004, "common/npc_step1.wav"});
  scene.game.sequences.push_back(sequence);
  scene.game.body_parts.push_back(BodyPart{"body", {BodyModel{"quad", 0}, BodyModel{"other", 1}}});
  scene.game.texture_groups.push_back(TextureGroup{"skins", {{0}, {1}}});
  scene.game.attachments.push_back(Attachment{"muzzle", "child", {0.0f, -4.0f, 2.0f}});
  scene.game.hitboxes.push_back(Hitbox{1, "root", {-1, -2, -3}, {1, 2, 3}});
  scene.game.model_name = "gltf_test.mdl";
  scene.game.eye_position = {0, 0, 20};
}

} // namespace

Scene gltf_test_scene() {
  Scene scene;
  scene.bones.push_back(Bone{"root", -1, BonePose{{0, 0, 10}, {0, 0, 0.3f}}});
  scene.bones.push_back(Bone{"child", 0, BonePose{{5, 0, 0}, {0.2f, 0.1f, 0}}});
  scene.images = {test_image("mask.bmp", 0), test_image("alt skin.bmp", 3)};
  scene.materials.push_back(Material{"mask.bmp", 0, kMasked});
  scene.materials.push_back(Material{"alt skin.bmp", 1, kChrome});
  scene.meshes.push_back(quad("quad", 0, 0.0f));
  Mesh other = quad("other", 0, -2.0f);
  // Authored with the child bone elsewhere: the writer must move its vertices.
  other.bind_pose = {scene.bones[0].rest, BonePose{{5, 1, 2}, {0.0f, 0.4f, 0.1f}}};
  scene.meshes.push_back(other);
  scene.animations.push_back(walk(scene));
  add_game_data(scene);
  return scene;
}

} // namespace gb::test
