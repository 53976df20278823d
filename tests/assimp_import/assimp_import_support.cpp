#include "tests/assimp_import/assimp_import_support.h"

#include "core/math.h"

#include <cfloat>
#include <cmath>
#include <map>
#include <set>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

namespace gb::test {

size_t triangle_count(const Scene& scene) {
  size_t count = 0;
  for (const Mesh& mesh : scene.meshes) count += mesh.triangles.size();
  return count;
}

Extents extents(const std::vector<glm::vec3>& points) {
  Extents e{glm::vec3(FLT_MAX), glm::vec3(-FLT_MAX)};
  for (const glm::vec3& p : points) {
    e.min = glm::min(e.min, p);
    e.max = glm::max(e.max, p);
  }
  return e;
}

std::vector<glm::vec3> corner_positions(const Scene& scene) {
  std::vector<glm::vec3> points;
  for (const Mesh& mesh : scene.meshes)
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners) points.push_back(v.position);
  return points;
}

namespace {

std::vector<BonePose> frame_poses(const Scene& scene, const Animation* animation, int frame) {
  std::vector<BonePose> poses;
  for (size_t b = 0; b < scene.bones.size(); ++b)
    poses.push_back(animation && animation->bone_present[b] ? animation->pose(frame, int(b))
                                                            : scene.bones[b].rest);
  return poses;
}

glm::vec3 skin(const std::vector<glm::mat4>& pose, const std::vector<glm::mat4>& bind,
               const Vertex& v) {
  glm::vec3 sum(0.0f);
  for (const BoneWeight& w : v.weights)
    sum += w.weight * glm::vec3(pose[size_t(w.bone)] * glm::inverse(bind[size_t(w.bone)]) *
                                glm::vec4(v.position, 1.0f));
  return sum;
}

glm::dvec3 file_axis(const aiVector3D& p, int axis) {
  const double value = axis % 3 == 0 ? p.x : axis % 3 == 1 ? p.y : p.z;
  return glm::dvec3(axis >= 3 ? -value : value);
}

void node_worlds(const aiNode* node, const aiMatrix4x4& parent,
                 const std::map<std::string, aiMatrix4x4>& animated,
                 std::map<std::string, aiMatrix4x4>& out) {
  const auto found = animated.find(node->mName.C_Str());
  const aiMatrix4x4 world =
      parent * (found != animated.end() ? found->second : node->mTransformation);
  out.emplace(node->mName.C_Str(), world);
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    node_worlds(node->mChildren[c], world, animated, out);
}

template <typename Key> const Key& end_key(const Key* keys, unsigned count, bool last) {
  return keys[last ? count - 1 : 0];
}

} // namespace

glm::vec3 pose_vertex(const Scene& scene, const Mesh& mesh, const Vertex& v,
                      const Animation* animation, int frame) {
  return skin(world_matrices(scene.bones, frame_poses(scene, animation, frame)),
              world_matrices(scene.bones, mesh.bind_pose), v);
}

std::vector<glm::vec3> posed_corners(const Scene& scene, const Animation* animation, int frame) {
  const std::vector<glm::mat4> pose =
      world_matrices(scene.bones, frame_poses(scene, animation, frame));
  std::vector<glm::vec3> points;
  for (const Mesh& mesh : scene.meshes) {
    const std::vector<glm::mat4> bind = world_matrices(scene.bones, mesh.bind_pose);
    for (const Triangle& t : mesh.triangles)
      for (const Vertex& v : t.corners) points.push_back(skin(pose, bind, v));
  }
  return points;
}

std::vector<glm::vec3> assimp_skinned(const std::filesystem::path& file, int animation, bool last,
                                      const FileFrame& frame) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate);
  EXPECT_NE(scene, nullptr) << importer.GetErrorString();
  if (!scene) return {};
  std::map<std::string, aiMatrix4x4> animated, world;
  if (animation >= 0) {
    const aiAnimation& a = *scene->mAnimations[animation];
    for (unsigned c = 0; c < a.mNumChannels; ++c) {
      const aiNodeAnim& ch = *a.mChannels[c];
      animated[ch.mNodeName.C_Str()] =
          aiMatrix4x4(end_key(ch.mScalingKeys, ch.mNumScalingKeys, last).mValue,
                      end_key(ch.mRotationKeys, ch.mNumRotationKeys, last).mValue,
                      end_key(ch.mPositionKeys, ch.mNumPositionKeys, last).mValue);
    }
  }
  node_worlds(scene->mRootNode, aiMatrix4x4(), animated, world);
  std::vector<glm::vec3> points;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    if (mesh.mNumBones == 0) continue;
    std::vector<aiVector3D> sum(mesh.mNumVertices, aiVector3D(0, 0, 0));
    std::vector<float> total(mesh.mNumVertices, 0.0f);
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
      const aiBone& bone = *mesh.mBones[b];
      const aiMatrix4x4 m4 = world.at(bone.mName.C_Str()) * bone.mOffsetMatrix;
      for (unsigned w = 0; w < bone.mNumWeights; ++w) {
        const aiVertexWeight& vw = bone.mWeights[w];
        sum[vw.mVertexId] += vw.mWeight * (m4 * mesh.mVertices[vw.mVertexId]);
        total[vw.mVertexId] += vw.mWeight;
      }
    }
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      if (total[v] <= 0.0f) continue;
      const aiVector3D p = sum[v] / total[v];
      const glm::dvec3 scene_point(file_axis(p, frame.x).x, file_axis(p, frame.y).x,
                                   file_axis(p, frame.z).x);
      points.push_back(glm::vec3(scene_point * frame.metres_per_unit));
    }
  }
  return points;
}

double farthest_nearest(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  double farthest = 0.0;
  for (const glm::vec3& p : a) {
    double nearest = DBL_MAX;
    for (const glm::vec3& q : b) nearest = std::min(nearest, double(glm::distance(p, q)));
    farthest = std::max(farthest, nearest);
  }
  return farthest;
}

} // namespace gb::test

namespace gb::test {

namespace {

void expect_valid_vertex(const Scene& scene, const Vertex& v, const std::string& what) {
  ASSERT_GE(v.bone, 0) << what;
  ASSERT_LT(size_t(v.bone), scene.bones.size()) << what;
  ASSERT_FALSE(v.weights.empty()) << what;
  EXPECT_EQ(v.bone, v.weights[0].bone) << what;
  float sum = 0.0f;
  for (size_t i = 0; i < v.weights.size(); ++i) {
    const BoneWeight& w = v.weights[i];
    ASSERT_GE(w.bone, 0) << what;
    ASSERT_LT(size_t(w.bone), scene.bones.size()) << what;
    EXPECT_GT(w.weight, 0.0f) << what;
    if (i > 0) {
      EXPECT_LE(w.weight, v.weights[i - 1].weight) << what;
      if (w.weight == v.weights[i - 1].weight) {
        EXPECT_GT(w.bone, v.weights[i - 1].bone) << what << ": ties go to the lowest bone";
      }
    }
    sum += w.weight;
  }
  EXPECT_NEAR(sum, 1.0f, 1e-5f) << what;
  EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f) << what;
  EXPECT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.position.y) &&
              std::isfinite(v.position.z))
      << what;
}

} // namespace

void expect_valid_scene(const Scene& scene, const std::string& what) {
  EXPECT_EQ(scene.coordinates.up, UpAxis::Y) << what;
  EXPECT_EQ(scene.coordinates.metres_per_unit, 1.0) << what;
  std::set<std::string> names;
  for (size_t b = 0; b < scene.bones.size(); ++b) {
    EXPECT_LT(scene.bones[b].parent, int(b)) << what << " bone " << b;
    EXPECT_TRUE(names.insert(scene.bones[b].name).second) << what << ": " << scene.bones[b].name;
  }
  for (const Material& m : scene.materials) EXPECT_LT(m.image, int(scene.images.size())) << what;
  for (const Image& image : scene.images) {
    EXPECT_EQ(image.format, PixelFormat::Rgba8) << what;
    EXPECT_EQ(image.pixels.size(), size_t(image.width) * size_t(image.height) * 4) << what;
  }
  ASSERT_FALSE(scene.meshes.empty()) << what;
  for (const Mesh& mesh : scene.meshes) {
    EXPECT_EQ(mesh.bind_pose.size(), scene.bones.size()) << what << " " << mesh.name;
    for (const Triangle& t : mesh.triangles) {
      ASSERT_GE(t.material, 0) << what;
      ASSERT_LT(size_t(t.material), scene.materials.size()) << what;
      for (const Vertex& v : t.corners) expect_valid_vertex(scene, v, what + " " + mesh.name);
    }
  }
  for (const Animation& a : scene.animations) {
    EXPECT_EQ(size_t(a.bone_count), scene.bones.size()) << what << " " << a.name;
    EXPECT_EQ(a.bone_present.size(), scene.bones.size()) << what << " " << a.name;
    EXPECT_GT(a.frame_count(), 0) << what << " " << a.name;
    EXPECT_EQ(a.poses.size(), size_t(a.frame_count()) * scene.bones.size()) << what;
  }
}

} // namespace gb::test
