// Target profiles (core/engine_limits.h): the same mesh is split for GoldSrc and kept whole for
// Xash3D, and core counts a submodel as the compiler does (core/submodel_counts.h).
#include "core/error.h"
#include "core/submodel_counts.h"
#include "core/to_goldsrc/body_parts.h"
#include "core/to_goldsrc/prepare.h"

#include <gtest/gtest.h>

namespace gb {
namespace {

// A flat grid of `n` x `n` quads sharing their corners: (n + 1)^2 vertices, one normal.
Mesh grid_mesh(int n) {
  Mesh mesh;
  mesh.name = "grid";
  auto corner = [](int x, int y) {
    Vertex v;
    v.position = {float(x), float(y), 0.0f};
    v.normal = {0, 0, 1};
    v.uv = {float(x) / 64.0f, float(y) / 64.0f};
    v.bone = 0;
    return v;
  };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      mesh.triangles.push_back({0, {corner(x, y), corner(x + 1, y), corner(x + 1, y + 1)}});
      mesh.triangles.push_back({0, {corner(x, y), corner(x + 1, y + 1), corner(x, y + 1)}});
    }
  return mesh;
}

Scene grid_scene(int n) {
  Scene scene;
  scene.bones = {{"root", -1, {}}};
  scene.meshes = {grid_mesh(n)};
  return scene;
}

size_t counted_vertices(const Mesh& mesh) {
  SubmodelCounter counter;
  for (const Triangle& t : mesh.triangles) {
    SubmodelCounter::Corner corners[3];
    for (size_t i = 0; i < 3; ++i)
      corners[i] = {t.corners[i].bone, t.corners[i].position, t.corners[i].normal};
    EXPECT_TRUE(counter.add_within(t.material, corners, SIZE_MAX, SIZE_MAX));
  }
  return counter.vertices();
}

TEST(Targets, AMeshOver2048VerticesIsOneBodyPartForXashAndSplitForGoldsrc) {
  Scene goldsrc = grid_scene(50); // 2601 vertices, 5000 triangles
  ASSERT_EQ(counted_vertices(goldsrc.meshes[0]), 2601u);
  build_body_parts(goldsrc, kGoldsrcLimits, "grid.obj", nullptr);
  EXPECT_EQ(goldsrc.game.body_parts.size(), 2u);
  size_t triangles = 0;
  for (const Mesh& mesh : goldsrc.meshes) {
    EXPECT_LE(counted_vertices(mesh), 2048u);
    triangles += mesh.triangles.size();
  }
  EXPECT_EQ(triangles, 5000u);

  Scene xash = grid_scene(50);
  std::vector<std::string> report;
  build_body_parts(xash, kXashLimits, "grid.obj", &report);
  EXPECT_EQ(xash.game.body_parts.size(), 1u);
  EXPECT_EQ(xash.meshes[0].triangles.size(), 5000u);
  EXPECT_TRUE(report.empty()) << report.front();
}

// Corners within the merge distance are one vertex for the compiler, so they are one for the
// fitting too: a grid whose copies lie 0.0005 apart fits where exact counting would split it.
TEST(Targets, CoreCountsVerticesMergedAsTheCompilerStoresThem) {
  Scene scene = grid_scene(40); // 1681 vertices
  Mesh copy = grid_mesh(40);
  for (Triangle& t : copy.triangles)
    for (Vertex& v : t.corners) v.position.z += 0.0005f;
  scene.meshes[0].triangles.insert(scene.meshes[0].triangles.end(), copy.triangles.begin(),
                                   copy.triangles.end());
  EXPECT_EQ(counted_vertices(scene.meshes[0]), 1681u);
  build_body_parts(scene, kGoldsrcLimits, "grid.obj", nullptr);
  EXPECT_EQ(scene.game.body_parts.size(), 1u);
}

TEST(Targets, TextureSizeBeyondTheTargetIsRefusedBeforeAnyWork) {
  GoldsrcOptions options;
  options.source = "model.glb";
  options.textures.max_size = 1024;
  try {
    check_goldsrc_options(options);
    FAIL() << "--max-texture 1024 accepted for goldsrc";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("model.glb"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("512"), std::string::npos) << e.what();
  }
  options.textures.max_size = 512;
  EXPECT_NO_THROW(check_goldsrc_options(options));
  options.limits = kXashLimits;
  options.textures.max_size = 4096;
  EXPECT_NO_THROW(check_goldsrc_options(options));
  options.max_bones = 128;
  EXPECT_NO_THROW(check_goldsrc_options(options));
  options.limits = kGoldsrcLimits;
  options.textures.max_size = 512;
  EXPECT_THROW(check_goldsrc_options(options), Error); // 128 bones: studiomdl stops there
}

TEST(Targets, AKeptEightBitTextureOverTheTargetIsRefusedBeforeAnyWork) {
  Scene scene = grid_scene(2);
  Image image;
  image.name = "big.bmp";
  image.width = image.height = 1024;
  image.pixels.assign(size_t(1024) * 1024, 0);
  scene.images = {image};
  Material material;
  material.name = "big";
  material.image = 0;
  scene.materials = {material};
  GoldsrcOptions options;
  options.source = "model.smd";
  const Scene before = scene;
  try {
    prepare_for_goldsrc(scene, options);
    FAIL() << "a 1024 x 1024 8-bit texture accepted for goldsrc";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("big.bmp' is 1024x1024"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(scene == before) << "work was done before the refusal";
  options.limits = kXashLimits;
  prepare_for_goldsrc(scene, options);
  EXPECT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].width, 1024);
}

TEST(Targets, ProfilesHoldTheirEnginesNumbers) {
  EXPECT_EQ(largest_square_texture(kGoldsrcLimits), 512);
  EXPECT_EQ(largest_square_texture(kXashLimits), 8192);
  Target target;
  ASSERT_TRUE(parse_target("xash", &target));
  EXPECT_EQ(&engine_limits(target), &kXashLimits);
  EXPECT_FALSE(parse_target("source", &target));
  EXPECT_GT(kXashLimits.vertices, kGoldsrcLimits.vertices);
  EXPECT_GT(kXashLimits.bones, kGoldsrcLimits.bones);
}

} // namespace
} // namespace gb
