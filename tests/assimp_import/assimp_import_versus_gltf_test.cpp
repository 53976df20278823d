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
#include <set>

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

// At bind: Blender's FBX writes the armature's current pose as the nodes' transforms (the
// rest pose is only in the skin's bind matrices), its glTF the rest pose; the bind poses agree.
TEST(AssimpImportVersusGltf, SameSkeletonAtBind) {
  Pair p;
  if (!load_pair(p)) GTEST_SKIP() << "fixtures/blender not made";
  ASSERT_EQ(p.fbx.bones.size(), 17u);
  ASSERT_EQ(p.gltf.bones.size(), 17u);
  const auto fbx_world = world_matrices(p.fbx.bones, p.fbx.meshes.at(0).bind_pose);
  const auto gltf_world = world_matrices(p.gltf.bones, p.gltf.meshes.at(0).bind_pose);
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

std::vector<BonePose> frame_of(const Animation& a, int f) {
  return {a.poses.begin() + f * a.bone_count, a.poses.begin() + (f + 1) * a.bone_count};
}

// Blender's FBX bake keeps curves only where walk moves something; an FBX channel without a
// curve takes the node's transform, which Blender writes from the armature's pose at export
// time, not from its rest pose (the glTF holds every channel). So the torso chain above the
// hips (chest and what hangs from it) legitimately differs; the hips, spine and legs, keyed in
// both, must agree frame by frame, and so must every vertex they alone move.
TEST(AssimpImportVersusGltf, SameWalkWhereBothFilesKeyIt) {
  Pair p;
  if (!load_pair(p)) GTEST_SKIP() << "fixtures/blender not made";
  const Animation* fbx = named(p.fbx, "walk");
  const Animation* gltf = named(p.gltf, "walk");
  ASSERT_TRUE(fbx && gltf);
  ASSERT_EQ(fbx->frame_count(), 25); // 0 .. 24 at 24 fps
  ASSERT_EQ(gltf->frame_count(), 25);
  const std::set<std::string> keyed = {"hips",   "spine",      "upperleg_L", "lowerleg_L",
                                       "foot_L", "upperleg_R", "lowerleg_R", "foot_R"};
  std::set<int> keyed_bones;
  for (const std::string& name : keyed) keyed_bones.insert(find_bone(p.fbx, name));
  for (int f = 0; f < fbx->frame_count(); ++f) {
    SCOPED_TRACE(f);
    const auto wf = world_matrices(p.fbx.bones, frame_of(*fbx, f));
    const auto wg = world_matrices(p.gltf.bones, frame_of(*gltf, f));
    for (const std::string& name : keyed) {
      const size_t a = size_t(find_bone(p.fbx, name)), b = size_t(find_bone(p.gltf, name));
      EXPECT_LT(glm::distance(glm::vec3(wf[a][3]), glm::vec3(wg[b][3])), 1e-5f) << name;
      EXPECT_LT(glm::distance(glm::vec3(wf[a][1]), glm::vec3(wg[b][1])), 1e-4f) << name;
    }
    if (f % 6 != 0) continue;
    std::vector<glm::vec3> lower;
    const Mesh& mesh = p.fbx.meshes.at(0);
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners)
        if (std::all_of(v.weights.begin(), v.weights.end(),
                        [&](const BoneWeight& w) { return keyed_bones.count(w.bone) > 0; }))
          lower.push_back(pose_vertex(p.fbx, mesh, v, fbx, f));
    EXPECT_GT(lower.size(), 1000u);
    EXPECT_LT(farthest_nearest(lower, posed_corners(p.gltf, gltf, f)), 1e-4);
  }
  // The hips travel 1.2 m towards +Z (the character's front) over the cycle.
  const int hips = find_bone(p.fbx, "hips");
  const auto first = world_matrices(p.fbx.bones, frame_of(*fbx, 0));
  const auto last = world_matrices(p.fbx.bones, frame_of(*fbx, fbx->frame_count() - 1));
  EXPECT_NEAR(last[size_t(hips)][3].z - first[size_t(hips)][3].z, 1.2f, 1e-3f);
}

} // namespace
} // namespace gb::test
