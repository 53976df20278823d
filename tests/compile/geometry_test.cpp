// compile_geometry on hand-built scenes: bone-local vertices, merging, winding, texels,
// chrome, skin families, limits.
#include "exporters/mdl/geometry_steps.h"
#include "formats/mdl/triangle_commands.h"
#include "tests/compile/cube_scene.h"

#include "core/error.h"
#include "core/math.h"

#include <algorithm>
#include <gtest/gtest.h>

namespace gb {
namespace {

using compile::Corner;
using compile::StoredTriangle;

compiled::Model compile_scene(const Scene& scene, std::vector<std::string>* messages = nullptr,
                              const CompileOptions& options = {}) {
  compiled::Model model;
  compile::compile_geometry(scene, test::cube_bones(scene), options, model, messages);
  return model;
}

// Stored triangles of every mesh of submodel 0 of part 0, decoded from the commands.
std::vector<StoredTriangle> decoded(const compiled::SubModel& sub) {
  std::vector<StoredTriangle> out;
  for (const compiled::Mesh& mesh : sub.meshes) {
    auto tris = mdl::mesh_triangles(mesh);
    out.insert(out.end(), tris.begin(), tris.end());
  }
  return out;
}

TEST(CompileGeometry, MergesCubeVerticesAndNormalsPerBone) {
  const Scene scene = test::cube_scene();
  const compiled::Model model = compile_scene(scene);
  ASSERT_EQ(model.body_parts.size(), 1u);
  const compiled::SubModel& sub = model.body_parts[0].models[0];
  EXPECT_EQ(sub.name, "cube_ref");
  EXPECT_EQ(sub.vertices.size(), 8u);
  // Top and bottom faces: one normal each; four side faces touch both bones: 2 each.
  EXPECT_EQ(sub.normals.size(), 10u);
  ASSERT_EQ(sub.meshes.size(), 1u);
  EXPECT_EQ(sub.meshes[0].triangle_count, 12);
  EXPECT_EQ(sub.meshes[0].normal_count, 10);
  for (size_t i = 0; i < sub.vertices.size(); ++i) {
    // Bone 1 sits at z = 10 with no rotation: its vertices are at local z = 0.
    EXPECT_FLOAT_EQ(sub.vertices[i].z, 0.0f);
    EXPECT_LE(sub.vertex_bones[i], 1);
  }
}

TEST(CompileGeometry, VerticesAreLocalToTheMeshsOwnBindPose) {
  Scene scene = test::cube_scene();
  // The mesh was authored with the child turned 90 degrees about Z and moved; the scene's rest
  // pose differs, and must not be used.
  scene.meshes[0].bind_pose[1].rotation = {0.0f, 0.0f, 1.5707963f};
  scene.meshes[0].bind_pose[1].position = {1.0f, 2.0f, 10.0f};
  scene.game.body_parts[0].models[0].scale = 2.0f;
  const compiled::SubModel sub = compile_scene(scene).body_parts[0].models[0];
  const auto world = world_matrices(scene.bones, scene.meshes[0].bind_pose);
  for (const Triangle& tri : scene.meshes[0].triangles)
    for (const Vertex& v : tri.corners) {
      const glm::vec3 expected = 2.0f * (glm::transpose(glm::mat3(world[size_t(v.bone)])) *
                                         (v.position - glm::vec3(world[size_t(v.bone)][3])));
      const bool found = std::any_of(sub.vertices.begin(), sub.vertices.end(),
                                     [&](auto p) { return glm::length(p - expected) < 1e-4f; });
      EXPECT_TRUE(found) << expected.x << " " << expected.y << " " << expected.z;
    }
  for (const glm::vec3& n : sub.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

// Does stored triangle `t` stand for `src` (corners reversed unless `reverse`), up to a
// rotation that keeps its winding? Compares bone and cube-local position (bone 1 at z = 10).
bool stands_for(const compiled::SubModel& sub, const StoredTriangle& t, const Triangle& src,
                bool reverse) {
  for (int r = 0; r < 3; ++r) {
    bool match = true;
    for (int i = 0; i < 3 && match; ++i) {
      const Corner& c = t[size_t((i + r) % 3)];
      const Vertex& v = src.corners[size_t(reverse ? i : 2 - i)];
      const glm::vec3 local = v.bone == 1 ? v.position - glm::vec3(0, 0, 10) : v.position;
      match = sub.vertex_bones[size_t(c.vertex)] == v.bone &&
              glm::length(sub.vertices[size_t(c.vertex)] - local) < 1e-5f;
    }
    if (match) return true;
  }
  return false;
}

void expect_every_source_triangle(const Scene& scene, bool reverse) {
  const compiled::Model model = compile_scene(scene);
  const compiled::SubModel& sub = model.body_parts[0].models[0];
  const std::vector<StoredTriangle> tris = decoded(sub);
  ASSERT_EQ(tris.size(), scene.meshes[0].triangles.size());
  for (const Triangle& src : scene.meshes[0].triangles) {
    const auto n = std::count_if(tris.begin(), tris.end(), [&](const StoredTriangle& t) {
      return stands_for(sub, t, src, reverse);
    });
    EXPECT_EQ(n, 1);
  }
}

TEST(CompileGeometry, StripsDecodeToEveryTriangleFlipped) {
  expect_every_source_triangle(test::cube_scene(), false);
}

TEST(CompileGeometry, ReverseKeepsTheSourceWinding) {
  Scene scene = test::cube_scene();
  scene.game.body_parts[0].models[0].reverse = true;
  expect_every_source_triangle(scene, true);
}

TEST(CompileGeometry, TexelsGiveBackTheUvs) {
  Scene scene = test::cube_scene();
  Triangle& tri = scene.meshes[0].triangles[0];
  tri.corners[0].uv = {0.25f, 0.75f};
  tri.corners[1].uv = {1.5f, -0.5f}; // outside [0,1]: kept, the engine wraps
  tri.corners[2].uv = {0.3f, 0.1f};
  const compiled::Texture tex = compile_scene(scene).textures[0];
  EXPECT_EQ(tex.width, 16);
  EXPECT_EQ(tex.height, 8);
  const auto st = compile::texel_coordinates(tri, tex, "test");
  for (int i = 0; i < 3; ++i) {
    const glm::vec2 uv = tri.corners[size_t(i)].uv;
    EXPECT_NEAR(float(st[size_t(i)][0]) / 16.0f, uv.x, 0.5f / 16.0f);
    EXPECT_NEAR(float(st[size_t(i)][1]) / 8.0f, 1.0f - uv.y, 0.5f / 8.0f);
  }
  EXPECT_EQ(st[0][0], 4);
  EXPECT_EQ(st[0][1], 2);
  // Far away: moved by whole repeats into the i16 range.
  tri.corners[0].uv = tri.corners[1].uv = tri.corners[2].uv = {5000.25f, 0.0f};
  const auto far = compile::texel_coordinates(tri, tex, "test");
  EXPECT_EQ(far[0][0], 4);
}

TEST(CompileGeometry, ChromeTexturesGetFlagsWindowAndFixedTexels) {
  Scene scene = test::cube_scene();
  scene.materials[0].name = "Metal_CHROME.bmp";
  std::vector<std::string> messages;
  const compiled::Model model = compile_scene(scene, &messages);
  const compiled::Texture& tex = model.textures[0];
  EXPECT_EQ(tex.flags & (kChrome | kFlatshade), kChrome | kFlatshade);
  EXPECT_EQ(tex.width, 64);
  EXPECT_EQ(tex.height, 64);
  EXPECT_EQ(tex.pixels.size(), 64u * 64u);
  ASSERT_EQ(messages.size(), 1u); // the source is 16x8, not 64x64
  EXPECT_NE(messages[0].find("64x64"), std::string::npos);
  for (const auto& cmd : model.body_parts[0].models[0].meshes[0].commands)
    for (const auto& c : cmd.corners) {
      EXPECT_EQ(c.s, 0);
      EXPECT_EQ(c.t, 63);
    }
}

TEST(CompileGeometry, MaterialFlagsAndGammaAreApplied) {
  Scene scene = test::cube_scene();
  scene.materials[0].flags = kAdditive | kMasked | kFullbright;
  scene.game.gamma = 2.2f;
  scene.images[0].palette[3] = 128;
  const compiled::Texture tex = compile_scene(scene).textures[0];
  EXPECT_EQ(tex.flags, int32_t(kAdditive | kMasked | kFullbright));
  EXPECT_EQ(tex.palette[3], uint8_t(255.0 * std::pow(128.0 / 255.0, 2.2 / 1.8)));
  EXPECT_EQ(tex.palette[0], 0);
  scene.game.gamma = 1.8f;
  EXPECT_EQ(compile_scene(scene).textures[0].palette[3], 128); // default: untouched
}

TEST(CompileGeometry, MeshesFollowFirstTextureUseAndSkinFamiliesMapSlots) {
  Scene scene = test::cube_scene();
  Material second;
  second.name = "second.bmp";
  second.image = 1;
  Material alt;
  alt.name = "alt.bmp";
  alt.image = 2;
  scene.materials.push_back(second);
  scene.materials.push_back(alt);
  scene.images.push_back(test::test_image("second.bmp", 8, 8));
  scene.images.push_back(test::test_image("alt.bmp", 8, 8));
  for (size_t i = 0; i < 4; ++i) scene.meshes[0].triangles[i].material = 1;
  scene.game.texture_groups.push_back({"skins", {{1}, {2}}});
  const compiled::Model model = compile_scene(scene);
  const auto& meshes = model.body_parts[0].models[0].meshes;
  ASSERT_EQ(meshes.size(), 2u);
  EXPECT_EQ(meshes[0].skin_ref, 1); // second.bmp is used first
  EXPECT_EQ(meshes[1].skin_ref, 0);
  EXPECT_EQ(meshes[0].normal_count + meshes[1].normal_count,
            int(model.body_parts[0].models[0].normals.size()));
  ASSERT_EQ(model.textures.size(), 3u);
  EXPECT_EQ(model.skin_ref_count, 2);
  ASSERT_EQ(model.skin_families.size(), 2u);
  EXPECT_EQ(model.skin_families[0], (std::vector<int16_t>{0, 1}));
  EXPECT_EQ(model.skin_families[1], (std::vector<int16_t>{0, 2}));
}

TEST(CompileGeometry, BlankModelsAreEmptyAndBasesMultiply) {
  Scene scene = test::cube_scene();
  BodyPart heads;
  heads.name = "heads";
  heads.models.push_back({"blank", -1});
  heads.models.push_back({"cube_ref", 0});
  scene.game.body_parts.insert(scene.game.body_parts.begin(), heads);
  const compiled::Model model = compile_scene(scene);
  ASSERT_EQ(model.body_parts.size(), 2u);
  EXPECT_EQ(model.body_parts[0].base, 1);
  EXPECT_EQ(model.body_parts[1].base, 2);
  EXPECT_EQ(model.body_parts[0].models[0].name, "blank");
  EXPECT_TRUE(model.body_parts[0].models[0].vertices.empty());
  EXPECT_TRUE(model.body_parts[0].models[0].meshes.empty());
}

TEST(CompileGeometry, MissingImageIsAnErrorNamingTheTexture) {
  Scene scene = test::cube_scene();
  scene.materials[0].image = -1;
  try {
    compile_scene(scene);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("skin.bmp"), std::string::npos) << e.what();
  }
}

TEST(CompileGeometry, TooManyVerticesIsAnErrorWithCountAndLimit) {
  Scene scene = test::cube_scene();
  Mesh& mesh = scene.meshes[0];
  mesh.triangles.clear();
  // 683 separate triangles = 2049 distinct vertices.
  for (int i = 0; i < 683; ++i) {
    const float x = float(i) * 3.0f;
    Triangle t;
    t.corners = {test::corner({x, 0, 0}, {0, 0, 1}, {0, 0}),
                 test::corner({x + 1, 0, 0}, {0, 0, 1}, {1, 0}),
                 test::corner({x, 1, 0}, {0, 0, 1}, {0, 1})};
    mesh.triangles.push_back(t);
  }
  try {
    compile_scene(scene);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cube_ref"), std::string::npos) << what;
    EXPECT_NE(what.find("2049"), std::string::npos) << what;
    EXPECT_NE(what.find("2048"), std::string::npos) << what;
  }
  mesh.triangles.pop_back(); // 2046 vertices: fine
  EXPECT_EQ(compile_scene(scene).body_parts[0].models[0].vertices.size(), 2046u);
}

TEST(CompileGeometry, OversizedTextureIsAnError) {
  Scene scene = test::cube_scene();
  scene.images[0] = test::test_image("skin.bmp", 640, 480);
  EXPECT_THROW(compile_scene(scene), Error);
}

TEST(CompileGeometry, TextureReplacementTakesTheNamedImage) {
  Scene scene = test::cube_scene();
  scene.images.push_back(test::test_image("textures/other.bmp", 4, 4));
  CompileOptions options;
  options.texture_replacements = {{"other.bmp", "skin.bmp"}};
  const compiled::Texture tex = compile_scene(scene, nullptr, options).textures[0];
  EXPECT_EQ(tex.name, "other.bmp");
  EXPECT_EQ(tex.width, 4);
}

} // namespace
} // namespace gb
