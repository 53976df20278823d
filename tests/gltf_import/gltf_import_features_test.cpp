// Features no corpus file exercises, in a file made here: interleaved (byteStride) data,
// KHR_mesh_quantization (SHORT positions, normalised UNSIGNED_BYTE uvs), triangle strips and
// fans, KHR_texture_transform, STEP and CUBICSPLINE sampling, points skipped with a warning.
#include "importers/gltf/gltf_reader.h"
#include "tests/gltf_import/gltf_import_support.h"
#include "tests/support/test_support.h"

#include <algorithm>
#include <cstring>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

std::string base64(const std::string& bytes) {
  static const char* const table =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t n = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) n |= uint8_t(bytes[i + 2]);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

template <typename T> void put(std::string& buffer, std::initializer_list<T> values) {
  for (T v : values) buffer.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// Buffer layout (byte offsets): 0 interleaved float position + uv, 4 vertices x 20 bytes;
// 80 ushort indices 0 1 2 3; 88 SHORT positions (x, y, z, pad) x 4; 120 normalised ubyte uvs
// x 4; 128 key times 0 1; 136 STEP translations; 160 CUBICSPLINE translations (6 x vec3).
std::string buffer_bytes() {
  std::string b;
  for (float x : {0.0f, 1.0f})
    for (float y : {0.0f, 1.0f}) put<float>(b, {x, y, 0.0f, x, y}); // 0, 20, 40, 60
  put<uint16_t>(b, {0, 1, 2, 3});                                   // 80
  for (int16_t x : {0, 2})
    for (int16_t y : {0, 2}) put<int16_t>(b, {x, y, 0, 0});              // 88 .. 119
  put<uint8_t>(b, {0, 0, 0, 255, 255, 0, 255, 255});                     // 120
  put<float>(b, {0.0f, 1.0f});                                           // 128
  put<float>(b, {0, 0, 0, 1, 0, 0});                                     // 136
  put<float>(b, {0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}); // 160: a0 v0 b0 a1 v1 b1
  return b;
}

std::string features_gltf() {
  const std::string bytes = buffer_bytes();
  return R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_mesh_quantization","KHR_texture_transform"],
"extensionsRequired":["KHR_mesh_quantization"],
"scenes":[{"nodes":[0,1,2]}],
"nodes":[{"name":"strip","mesh":0},{"name":"fan","mesh":1,"translation":[5,0,0]},{"name":"dots","mesh":2}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"indices":2,"mode":5,"material":0}]},
 {"primitives":[{"attributes":{"POSITION":3,"TEXCOORD_0":4},"indices":2,"mode":6}]},
 {"primitives":[{"attributes":{"POSITION":0},"mode":0}]}],
"materials":[{"name":"shifted","pbrMetallicRoughness":{"baseColorTexture":{"index":0,
 "extensions":{"KHR_texture_transform":{"offset":[0.5,0],"scale":[2,1]}}}}}],
"textures":[{}],
"animations":[{"name":"moves","channels":[{"sampler":0,"target":{"node":0,"path":"translation"}},
 {"sampler":1,"target":{"node":1,"path":"translation"}}],
 "samplers":[{"input":5,"output":6,"interpolation":"STEP"},{"input":5,"output":7,"interpolation":"CUBICSPLINE"}]}],
"accessors":[
 {"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},
 {"bufferView":0,"byteOffset":12,"componentType":5126,"count":4,"type":"VEC2"},
 {"bufferView":1,"componentType":5123,"count":4,"type":"SCALAR"},
 {"bufferView":2,"componentType":5122,"count":4,"type":"VEC3"},
 {"bufferView":3,"componentType":5121,"normalized":true,"count":4,"type":"VEC2"},
 {"bufferView":4,"componentType":5126,"count":2,"type":"SCALAR","min":[0],"max":[1]},
 {"bufferView":4,"byteOffset":8,"componentType":5126,"count":2,"type":"VEC3"},
 {"bufferView":4,"byteOffset":32,"componentType":5126,"count":6,"type":"VEC3"}],
"bufferViews":[{"buffer":0,"byteLength":80,"byteStride":20},{"buffer":0,"byteOffset":80,"byteLength":8},
 {"buffer":0,"byteOffset":88,"byteLength":32,"byteStride":8},{"buffer":0,"byteOffset":120,"byteLength":8},
 {"buffer":0,"byteOffset":128,"byteLength":104}],
"buffers":[{"byteLength":)" +
         std::to_string(bytes.size()) + R"(,"uri":"data:application/octet-stream;base64,)" +
         base64(bytes) + R"("}]})";
}

TEST(GltfImportFeatures, Base64HelperIsRight) {
  EXPECT_EQ(base64("M"), "TQ==");
  EXPECT_EQ(base64("Ma"), "TWE=");
  EXPECT_EQ(base64("Man"), "TWFu");
}

class GltfImportFeaturesFile : public ::testing::Test {
protected:
  void SetUp() override {
    const auto file =
        write_text(scratch_dir("gltf_import_features") / "features.gltf", features_gltf());
    scene = read_gltf(file, &warnings);
  }
  Scene scene;
  std::vector<std::string> warnings;
};

TEST_F(GltfImportFeaturesFile, StripsAndFansTriangulatedCounterClockwise) {
  ASSERT_EQ(scene.meshes.size(), 3u);
  ASSERT_EQ(scene.meshes[0].triangles.size(), 2u); // strip 0 1 2 3
  ASSERT_EQ(scene.meshes[1].triangles.size(), 2u); // fan 0 1 2 3
  EXPECT_TRUE(scene.meshes[2].triangles.empty());  // points
  EXPECT_TRUE(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return w.find("points and lines skipped") != std::string::npos;
  }));
  for (const Triangle& t : scene.meshes[0].triangles) {
    const glm::vec3 n = glm::cross(t.corners[1].position - t.corners[0].position,
                                   t.corners[2].position - t.corners[0].position);
    // Vertices (0,0) (0,1) (1,0) (1,1): strip triangles 0 1 2 and 2 1 3 face -Z.
    EXPECT_LT(n.z, 0.0f);
  }
}

TEST_F(GltfImportFeaturesFile, QuantisedAndInterleavedAttributes) {
  // Fan: SHORT positions 0..2 plus the node's translation (5, 0, 0) baked in.
  const Triangle& t = scene.meshes[1].triangles[0]; // corners 1 2 0
  EXPECT_EQ(t.corners[0].position, glm::vec3(5.0f, 2.0f, 0.0f));
  EXPECT_EQ(t.corners[1].position, glm::vec3(7.0f, 0.0f, 0.0f));
  // Normalised ubyte uv (1, 0) in glTF -> scene (1, 1 - 0).
  EXPECT_FLOAT_EQ(t.corners[1].uv.x, 1.0f);
  EXPECT_FLOAT_EQ(t.corners[1].uv.y, 1.0f);
  // Strip, interleaved with stride 20: corner 1 of triangle 0 is vertex 1 = (0, 1, 0).
  EXPECT_EQ(scene.meshes[0].triangles[0].corners[1].position, glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST_F(GltfImportFeaturesFile, TextureTransformBaked) {
  // Vertex 2 has glTF uv (1, 0): scale 2 then offset 0.5 -> (2.5, 0); scene v = 1 - 0.
  const Vertex& v = scene.meshes[0].triangles[0].corners[2];
  EXPECT_FLOAT_EQ(v.uv.x, 2.5f);
  EXPECT_FLOAT_EQ(v.uv.y, 1.0f);
}

TEST_F(GltfImportFeaturesFile, StepAndCubicSplineSampling) {
  ASSERT_EQ(scene.animations.size(), 1u);
  const Animation& a = scene.animations[0];
  EXPECT_EQ(a.name, "moves");
  ASSERT_EQ(a.frame_count(), 31); // 0 .. 1 s at 30 fps
  const int strip = 0, fan = 1;   // bones in node order
  ASSERT_EQ(scene.bones.size(), 3u);
  EXPECT_EQ(a.pose(15, strip).position, glm::vec3(0.0f)); // STEP holds the first key
  EXPECT_EQ(a.pose(30, strip).position, glm::vec3(1.0f, 0.0f, 0.0f));
  // Hermite at s = 0.5 with v0 = 0, b0 = (1, 0, 0), v1 = (1, 0, 0), a1 = 0, dt = 1: 0.625.
  EXPECT_NEAR(a.pose(15, fan).position.x, 0.625f, 1e-5f);
  EXPECT_EQ(a.bone_present, (std::vector<uint8_t>{1, 1, 0}));
}

// A two-joint skin with identity inverse bind matrices (bind worlds at the origin; tinygltf
// 2.7 insists on the property although the specification makes it optional), a
// skinned triangle weighted 0.25 / 0.75, and an unskinned prop under the second joint.
std::string skinned_gltf() {
  std::string b;
  put<float>(b, {0, 0, 0, 1, 0, 0, 0, 1, 0});                      // 0: positions
  put<uint8_t>(b, {0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0});           // 36: joints
  for (int v = 0; v < 3; ++v) put<float>(b, {0.25f, 0.75f, 0, 0}); // 48: weights
  for (int j = 0; j < 2; ++j) put<float>(b, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}); // 96
  return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0,3]}],
"nodes":[{"name":"root","translation":[0,1,0],"children":[1]},
 {"name":"arm","translation":[1,0,0],"children":[2]},
 {"name":"prop","mesh":1,"translation":[0,0,1]},
 {"name":"body","mesh":0,"skin":0,"translation":[9,9,9]}],
"skins":[{"joints":[0,1],"inverseBindMatrices":3}],
"meshes":[{"name":"body","primitives":[{"attributes":{"POSITION":0,"JOINTS_0":1,"WEIGHTS_0":2}}]},
 {"name":"prop","primitives":[{"attributes":{"POSITION":0}}]}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
 {"bufferView":1,"componentType":5121,"count":3,"type":"VEC4"},
 {"bufferView":2,"componentType":5126,"count":3,"type":"VEC4"},
 {"bufferView":3,"componentType":5126,"count":2,"type":"MAT4"}],
"bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":12},
 {"buffer":0,"byteOffset":48,"byteLength":48},{"buffer":0,"byteOffset":96,"byteLength":128}],
"buffers":[{"byteLength":224,"uri":"data:application/octet-stream;base64,)" +
         base64(b) + R"("}]})";
}

TEST(GltfImportFeatures, SkinWeightsAndRigidPropUnderJoint) {
  const auto file = write_text(scratch_dir("gltf_import_skinned") / "skinned.gltf", skinned_gltf());
  const Scene scene = read_gltf(file, nullptr);
  ASSERT_EQ(scene.bones.size(), 2u); // the joints; the prop rides on "arm"
  EXPECT_EQ(scene.bones[0].name, "root");
  EXPECT_EQ(scene.bones[1].parent, 0);
  ASSERT_EQ(scene.meshes.size(), 2u);
  // Skinned: the node's own transform (9, 9, 9) is ignored, the bind pose is the IBMs'.
  const Mesh& body = scene.meshes[1]; // meshes follow the depth-first node order
  EXPECT_EQ(body.name, "body");
  EXPECT_EQ(body.bind_pose[0].position, glm::vec3(0.0f));
  EXPECT_EQ(body.bind_pose[1].position, glm::vec3(0.0f));
  const Vertex& v = body.triangles.at(0).corners[1];
  EXPECT_EQ(v.position, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_EQ(v.bone, 1);
  ASSERT_EQ(v.weights.size(), 2u);
  EXPECT_EQ(v.weights[0].bone, 1);
  EXPECT_FLOAT_EQ(v.weights[0].weight, 0.75f);
  EXPECT_FLOAT_EQ(v.weights[1].weight, 0.25f);
  // Rigid: baked at rest (root + arm + prop translations) and bound to "arm" with weight 1.
  const Mesh& prop = scene.meshes[0];
  EXPECT_EQ(prop.bind_pose[1], scene.bones[1].rest);
  const Vertex& p = prop.triangles.at(0).corners[0];
  EXPECT_EQ(p.position, glm::vec3(1.0f, 1.0f, 1.0f));
  EXPECT_EQ(p.bone, 1);
  ASSERT_EQ(p.weights.size(), 1u);
  EXPECT_EQ(p.weights[0].weight, 1.0f);
}

} // namespace
} // namespace gb::test
