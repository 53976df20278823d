// The same Blender character (fixtures/blender: made by Blender's own exporters) through FBX
// and Assimp, and through glTF and read_gltf: the two scenes agree on the skeleton, the rest
// and animated geometry, the texture and the uv (so both readers share one set of
// conventions: Y up, metres, +Z front, v up).
#include "core/math.h"
#include "importers/assimp/assimp_reader.h"
#include "importers/gltf/gltf_reader.h"
#include "tests/assimp_import/assimp_import_support.h"
#include "tests/support/test_support.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

namespace fs = std::filesystem;

struct Pair {
  Scene fbx, gltf;
};

// Both sampled at the file's 24 fps, so that every frame falls on a Blender key.
bool load_pair(Pair& pair) {
  const fs::path dir = source_dir() / "fixtures/blender";
  if (!fs::exists(dir / "character.fbx") || !fs::exists(dir / "character.glb")) return false;
  AssimpReadOptions assimp_options;
  assimp_options.fps = 24.0f;
  GltfReadOptions gltf_options;
  gltf_options.fps = 24.0f;
  pair.fbx = read_assimp(dir / "character.fbx", nullptr, assimp_options);
  pair.gltf = read_gltf(dir / "character.glb", nullptr, gltf_options);
  return true;
}

const Animation* named(const Scene& scene, const std::string& suffix) {
  for (const Animation& a : scene.animations)
    if (a.name.size() >= suffix.size() &&
        a.name.compare(a.name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return &a;
  return nullptr;
}

TEST(AssimpImportVersusGltf, SameSkeletonAtRest) {
  Pair p;
  if (!load_pair(p)) GTEST_SKIP() << "fixtures/blender not made";
  ASSERT_EQ(p.fbx.bones.size(), 17u);
  ASSERT_EQ(p.gltf.bones.size(), 17u);
  const auto fbx_world = rest_world_matrices(p.fbx.bones);
  const auto gltf_world = rest_world_matrices(p.gltf.bones);
  for (size_t b = 0; b < p.fbx.bones.size(); ++b) {
    const Bone& bone = p.fbx.bones[b];
    SCOPED_TRACE(bone.name);
    const int g = find_bone(p.gltf, bone.name);
    ASSERT_GE(g, 0);
    const std::string parent = bone.parent >= 0 ? p.fbx.bones[size_t(bone.parent)].name : "";
    const int gp = p.gltf.bones[size_t(g)].parent;
    EXPECT_EQ(parent, gp >= 0 ? p.gltf.bones[size_t(gp)].name : "");
    EXPECT_LT(glm::distance(glm::vec3(fbx_world[b][3]), glm::vec3(gltf_world[size_t(g)][3])),
              1e-4f);
  }
}

TEST(AssimpImportVersusGltf, SameGeometryUvAndTexture) {
  Pair p;
  if (!load_pair(p)) GTEST_SKIP() << "fixtures/blender not made";
  EXPECT_EQ(triangle_count(p.fbx), 1340u);
  EXPECT_EQ(triangle_count(p.gltf), 1340u);
  ASSERT_EQ(p.fbx.materials.size(), 1u);
  ASSERT_GE(p.fbx.materials[0].image, 0);
  const Image& fbx_image = p.fbx.images[size_t(p.fbx.materials[0].image)];
  const Image& gltf_image = p.gltf.images.at(size_t(p.gltf.materials.at(0).image));
  EXPECT_EQ(fbx_image.width, 300);
  EXPECT_EQ(fbx_image.height, 200);
  EXPECT_EQ(fbx_image.pixels, gltf_image.pixels) << "the same embedded PNG";
  // Every FBX corner has a glTF corner at the same place with the same uv and normal.
  std::vector<const Vertex*> gltf_corners;
  for (const Triangle& t : p.gltf.meshes.at(0).triangles)
    for (const Vertex& v : t.corners) gltf_corners.push_back(&v);
  for (const Triangle& t : p.fbx.meshes.at(0).triangles)
    for (const Vertex& v : t.corners) {
      bool found = false;
      for (const Vertex* g : gltf_corners)
        found |= glm::distance(v.position, g->position) < 1e-4f &&
                 glm::distance(v.uv, g->uv) < 1e-4f && glm::dot(v.normal, g->normal) > 0.999f;
      ASSERT_TRUE(found) << v.position.x << " " << v.position.y << " " << v.position.z << " uv "
                         << v.uv.x << " " << v.uv.y;
    }
}

TEST(AssimpImportVersusGltf, SameWalkFrameByFrame) {
  Pair p;
  if (!load_pair(p)) GTEST_SKIP() << "fixtures/blender not made";
  const Animation* fbx = named(p.fbx, "walk");
  const Animation* gltf = named(p.gltf, "walk");
  ASSERT_TRUE(fbx && gltf);
  ASSERT_EQ(fbx->frame_count(), 25); // 0 .. 24 at 24 fps
  ASSERT_EQ(gltf->frame_count(), 25);
  double worst = 0.0;
  for (int f = 0; f < fbx->frame_count(); f += 3) {
    const auto a = posed_corners(p.fbx, fbx, f);
    const auto b = posed_corners(p.gltf, gltf, f);
    worst = std::max({worst, farthest_nearest(a, b), farthest_nearest(b, a)});
  }
  // Blender simplifies FBX curves (bake_anim_simplify_factor 1) and keeps Euler angles; the
  // glTF holds every frame as quaternions. What is left is the simplification's error.
  EXPECT_LT(worst, 2e-3) << worst;
  // The hips travel 1.2 m towards +Z over the cycle.
  const int hips = find_bone(p.fbx, "hips");
  ASSERT_GE(hips, 0);
  const auto first = world_matrices(
      p.fbx.bones, std::vector<BonePose>(fbx->poses.begin(), fbx->poses.begin() + fbx->bone_count));
  const auto last = world_matrices(
      p.fbx.bones, std::vector<BonePose>(fbx->poses.end() - fbx->bone_count, fbx->poses.end()));
  EXPECT_NEAR(last[size_t(hips)][3].z - first[size_t(hips)][3].z, 1.2f, 1e-3f);
}

} // namespace
} // namespace gb::test
