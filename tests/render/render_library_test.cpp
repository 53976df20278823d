// The renderer's shading rules on models built in memory (exporters/render): fullbright and
// flat-shade against the light, additive textures adding up without drawing a shared edge
// twice, chrome mapped from the normal.
#include "core/error.h"
#include "core/scene.h"
#include "exporters/render/render.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace gb::render {
namespace {

constexpr int kSize = 64;

// A 32 x 32 unit plate facing the front (SMD -Y) with one normal for all corners, drawn as a
// fan in the file's clockwise winding; `depth` moves it toward the camera. Texture 0 is 16 x
// 16, its left half palette index 1 and its right half index 2.
compiled::Model plate_model(int32_t flags, glm::vec3 normal, std::array<uint8_t, 3> left,
                            std::array<uint8_t, 3> right) {
  compiled::Model model;
  model.name = "plate";
  model.bones.push_back(compiled::Bone{"root", -1, {}, {}, {}, 0});
  compiled::Texture texture;
  texture.name = "t.bmp";
  texture.flags = flags;
  texture.width = texture.height = 16;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) texture.pixels.push_back(x < 8 ? 1 : 2);
  for (int c = 0; c < 3; ++c) {
    texture.palette[size_t(3 + c)] = left[size_t(c)];
    texture.palette[size_t(6 + c)] = right[size_t(c)];
  }
  model.textures.push_back(texture);
  model.skin_ref_count = 1;
  model.skin_families = {{0}};
  compiled::SubModel sub;
  sub.name = "plate";
  sub.vertices = {{-16, 0, 0}, {-16, 0, 32}, {16, 0, 32}, {16, 0, 0}};
  sub.vertex_bones.assign(4, 0);
  sub.normals = {glm::normalize(normal)};
  sub.normal_bones = {0};
  compiled::Mesh mesh;
  mesh.triangle_count = 2;
  mesh.normal_count = 1;
  compiled::TriangleCommand fan;
  fan.fan = true;
  fan.corners = {{0, 0, 0, 16}, {1, 0, 0, 0}, {2, 0, 16, 0}, {3, 0, 16, 16}};
  mesh.commands.push_back(fan);
  sub.meshes.push_back(mesh);
  model.body_parts.push_back(compiled::BodyPart{"body", 1, {sub}});
  return model;
}

RgbaImage draw(const compiled::Model& model, bool lit = true) {
  PoseChoice pose;
  pose.bind = true;
  Style style;
  style.background = {0, 0, 0, 255};
  style.lit = lit;
  return render_model(model, pose, frame_camera(model, pose, named_view("front"), kSize, kSize),
                      style);
}

std::array<uint8_t, 3> pixel(const RgbaImage& image, int x, int y) {
  const uint8_t* p = &image.pixels[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
  return {p[0], p[1], p[2]};
}

const glm::vec3 kFront{0, -1, 0}, kAway{0, 1, 0};
const std::array<uint8_t, 3> kGrey{200, 200, 200};

TEST(RenderShading, FullbrightIsTheTexelAndLightFallsOffAwayFromTheLight) {
  EXPECT_EQ(pixel(draw(plate_model(kFullbright, kAway, kGrey, kGrey)), 32, 32), kGrey);
  const auto facing = pixel(draw(plate_model(0, kFront, kGrey, kGrey)), 32, 32);
  const auto away = pixel(draw(plate_model(0, kAway, kGrey, kGrey)), 32, 32);
  EXPECT_LT(facing[0], 200);
  EXPECT_LT(away[0], facing[0]); // ambient only
  EXPECT_GT(away[0], 50);
  // Flat shade ignores the normal.
  EXPECT_EQ(pixel(draw(plate_model(kFlatshade, kFront, kGrey, kGrey)), 32, 32),
            pixel(draw(plate_model(kFlatshade, kAway, kGrey, kGrey)), 32, 32));
  // Unlit draws the texel whatever the flags say.
  EXPECT_EQ(pixel(draw(plate_model(0, kAway, kGrey, kGrey), false), 32, 32), kGrey);
}

TEST(RenderShading, AdditiveAddsAndASharedEdgeIsDrawnOnce) {
  compiled::Model model = plate_model(kAdditive | kFullbright, kFront, {100, 0, 0}, {100, 0, 0});
  // A second plate in front of the first, covering its top half.
  compiled::SubModel front = model.body_parts[0].models[0];
  for (glm::vec3& v : front.vertices) v = glm::vec3(v.x, -4.0f, v.z * 0.5f + 16.0f);
  model.body_parts.push_back(compiled::BodyPart{"front", 1, {front}});
  const RgbaImage image = draw(model);
  EXPECT_EQ(pixel(image, 32, 10), (std::array<uint8_t, 3>{200, 0, 0})); // both plates
  EXPECT_EQ(pixel(image, 32, 54), (std::array<uint8_t, 3>{100, 0, 0})); // the back one only
  // The fan's two triangles share a diagonal: no pixel of the lower half is drawn twice.
  for (int y = 34; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) EXPECT_LE(pixel(image, x, y)[0], 100) << x << "," << y;
}

TEST(RenderShading, ChromeIsMappedFromTheNormal) {
  const std::array<uint8_t, 3> red{200, 0, 0}, blue{0, 0, 200};
  // The camera's right is SMD +X: a normal leaning right reads the right half of the texture.
  const auto leaning_right =
      pixel(draw(plate_model(kChrome | kFullbright, {0.5f, -1, 0}, red, blue)), 32, 32);
  const auto leaning_left =
      pixel(draw(plate_model(kChrome | kFullbright, {-0.5f, -1, 0}, red, blue)), 32, 32);
  EXPECT_EQ(leaning_right, blue);
  EXPECT_EQ(leaning_left, red);
  // Without the flag the stored texture coordinates decide: the left of the plate is red.
  EXPECT_EQ(pixel(draw(plate_model(kFullbright, {0.5f, -1, 0}, red, blue)), 10, 32), red);
}

TEST(RenderShading, EndlessOverdrawIsRefused) {
  // 1600 triangles of 0.9 x 0.9 of a 1024 x 1024 picture: over the budget of 2^30 pixel tests.
  compiled::Model model = plate_model(0, kFront, kGrey, kGrey);
  compiled::Mesh& mesh = model.body_parts[0].models[0].meshes[0];
  const compiled::TriangleCommand fan = mesh.commands[0];
  mesh.commands.assign(800, fan);
  PoseChoice pose;
  pose.bind = true;
  const Camera camera = frame_camera(model, pose, named_view("front"), 1024, 1024);
  try {
    render_model(model, pose, camera, Style{});
    ADD_FAILURE() << "drawn";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pixel tests"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace gb::render
