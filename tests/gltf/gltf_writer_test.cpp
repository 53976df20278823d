// write_gltf on a hand-built scene, read back with tinygltf and checked against the scene.
#include "core/coordinates.h"
#include "core/error.h"
#include "core/files.h"
#include "core/math.h"
#include "exporters/gltf/gltf_writer.h"
#include "tests/gltf/gltf_read.h"
#include "tests/gltf/gltf_test_scene.h"
#include "tests/gltf/gltf_validator.h"
#include "tests/support/test_support.h"

#include <cstdlib>

#include <gtest/gtest.h>

namespace gb::test {
namespace {

constexpr float kMetresPerUnit = 0.0254f;

// HL (SMD frame) point to glTF metres: (x, y, z) -> (x, z, -y) * s.
glm::vec3 to_gltf(const glm::vec3& p) {
  return glm::vec3(p.x, p.z, -p.y) * kMetresPerUnit;
}

std::filesystem::path export_scene(const std::string& folder, const std::string& file) {
  const std::filesystem::path out = scratch_dir(folder) / file;
  write_gltf(gltf_test_scene(), out, GltfWriteOptions{});
  return out;
}

int node_named(const tinygltf::Model& model, const std::string& name) {
  for (size_t i = 0; i < model.nodes.size(); ++i)
    if (model.nodes[i].name == name) return int(i);
  return -1;
}

// Where the rest pose must show mesh `m`'s vertices: moved through their bone from the mesh's
// bind pose to the bones' rest pose, then into glTF metres.
std::vector<glm::vec3> expected_positions(const Scene& scene, int m) {
  const Mesh& mesh = scene.meshes[size_t(m)];
  std::vector<glm::mat4> rest = rest_world_matrices(scene.bones);
  std::vector<glm::mat4> bind =
      mesh.bind_pose.empty() ? rest : world_matrices(scene.bones, mesh.bind_pose);
  std::vector<glm::vec3> out;
  for (const Triangle& t : mesh.triangles)
    for (const Vertex& v : t.corners) {
      glm::mat4 move = rest[size_t(v.bone)] * glm::inverse(bind[size_t(v.bone)]);
      out.push_back(to_gltf(glm::vec3(move * glm::vec4(v.position, 1.0f))));
    }
  return out;
}

// Every point of `actual` is within 1 mm of one of `expected`, and every expected one is hit.
void expect_same_points(const std::vector<glm::vec3>& actual,
                        const std::vector<glm::vec3>& expected) {
  std::vector<bool> hit(expected.size(), false);
  for (const glm::vec3& a : actual) {
    bool found = false;
    for (size_t i = 0; i < expected.size(); ++i)
      if (glm::length(a - expected[i]) < 0.001f) found = hit[i] = true;
    EXPECT_TRUE(found) << "unexpected vertex " << a.x << " " << a.y << " " << a.z;
  }
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_TRUE(hit[i]) << "vertex " << i << " missing";
}

void check_skeleton(const tinygltf::Model& model) {
  ASSERT_EQ(model.skins.size(), 1u);
  const tinygltf::Skin& skin = model.skins[0];
  ASSERT_EQ(skin.joints.size(), 2u);
  std::vector<glm::mat4> world = node_world_matrices(model);
  std::vector<glm::mat4> ibm = inverse_binds(model, skin);
  ASSERT_EQ(ibm.size(), 2u);
  Scene scene = gltf_test_scene();
  std::vector<glm::mat4> hl_rest = rest_world_matrices(scene.bones);
  for (size_t j = 0; j < 2; ++j) {
    glm::mat4 product = world[size_t(skin.joints[j])] * ibm[j];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
    glm::vec3 origin = to_gltf(glm::vec3(hl_rest[j][3]));
    EXPECT_NEAR(glm::length(glm::vec3(world[size_t(skin.joints[j])][3]) - origin), 0.0f, 1e-5f);
  }
  int muzzle = node_named(model, "muzzle");
  ASSERT_GE(muzzle, 0);
  EXPECT_EQ(model.nodes[1].children, std::vector<int>{muzzle});
}

// The quad's uv: SMD v = 0 at the bottom becomes glTF v = 1 (top-left origin); and its
// triangles stay counter-clockwise: the right-hand face normal agrees with the vertex normals.
void check_quad_corners(const tinygltf::Model& model, const tinygltf::Primitive& p) {
  std::vector<float> positions = accessor_floats(model, p.attributes.at("POSITION"));
  std::vector<float> normals = accessor_floats(model, p.attributes.at("NORMAL"));
  std::vector<float> uvs = accessor_floats(model, p.attributes.at("TEXCOORD_0"));
  for (size_t v = 0; v < uvs.size() / 2; ++v)
    EXPECT_EQ(uvs[v * 2 + 1], positions[v * 3 + 1] < 0.2f ? 1.0f : 0.0f) << "corner " << v;
  std::vector<uint32_t> indices = accessor_indices(model, p.indices);
  auto at = [&](uint32_t i) {
    return glm::vec3(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]);
  };
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    glm::vec3 face =
        glm::cross(at(indices[t + 1]) - at(indices[t]), at(indices[t + 2]) - at(indices[t]));
    glm::vec3 normal(normals[indices[t] * 3], normals[indices[t] * 3 + 1],
                     normals[indices[t] * 3 + 2]);
    EXPECT_GT(glm::dot(face, normal), 0.0f) << "triangle " << t / 3;
    EXPECT_GT(normal.z, 0.99f) << "the quad faced -Y in the SMD frame, so +Z in glTF";
  }
}

void check_meshes(const tinygltf::Model& model) {
  Scene scene = gltf_test_scene();
  const char* names[] = {"body/quad", "body/other"};
  for (int m = 0; m < 2; ++m) {
    int node = node_named(model, names[m]);
    ASSERT_GE(node, 0) << names[m];
    ASSERT_GE(model.nodes[size_t(node)].mesh, 0);
    for (const tinygltf::Primitive& p :
         model.meshes[size_t(model.nodes[size_t(node)].mesh)].primitives) {
      const tinygltf::Accessor& positions = model.accessors[size_t(p.attributes.at("POSITION"))];
      EXPECT_EQ(positions.minValues.size(), 3u);
      EXPECT_EQ(positions.maxValues.size(), 3u);
      EXPECT_EQ(positions.count, 4u) << "a quad has four unique corners";
      EXPECT_TRUE(p.extensions.count("KHR_materials_variants"));
      if (m == 0) check_quad_corners(model, p);
    }
    expect_same_points(skinned_positions(model, model.nodes[size_t(node)]),
                       expected_positions(scene, m));
  }
  EXPECT_TRUE(
      model.nodes[size_t(node_named(model, "body/quad"))].extras.Get("default").Get<bool>());
  EXPECT_FALSE(
      model.nodes[size_t(node_named(model, "body/other"))].extras.Get("default").Get<bool>());
}

void check_materials(const tinygltf::Model& model) {
  ASSERT_EQ(model.materials.size(), 2u);
  EXPECT_EQ(model.materials[0].alphaMode, "MASK");
  EXPECT_DOUBLE_EQ(model.materials[0].alphaCutoff, 0.5);
  EXPECT_EQ(model.materials[1].alphaMode, "OPAQUE");
  EXPECT_TRUE(model.materials[1].extras.Get("chrome").Get<bool>());
  const int texture = model.materials[0].pbrMetallicRoughness.baseColorTexture.index;
  ASSERT_GE(texture, 0);
  const tinygltf::Image& image = model.images[size_t(model.textures[size_t(texture)].source)];
  ASSERT_EQ(image.image.size(), 64u);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(image.image[size_t(i * 4 + 3)], i == 5 ? 0 : 255) << i;
  EXPECT_EQ(image.image[0], 0); // palette entry 0 is (0, 7, 14)
  EXPECT_EQ(image.image[1], 7);
  ASSERT_TRUE(model.extensions.count("KHR_materials_variants"));
  EXPECT_EQ(model.extensions.at("KHR_materials_variants").Get("variants").ArrayLen(), 2u);
  const tinygltf::Value& mappings =
      model.meshes[0].primitives[0].extensions.at("KHR_materials_variants").Get("mappings");
  ASSERT_EQ(mappings.ArrayLen(), 2u);
  EXPECT_EQ(mappings.Get(1).Get("material").GetNumberAsInt(), 1);
  EXPECT_EQ(mappings.Get(1).Get("variants").Get(0).GetNumberAsInt(), 1);
}

void check_animation(const tinygltf::Model& model) {
  ASSERT_EQ(model.animations.size(), 1u);
  const tinygltf::Animation& walk = model.animations[0];
  EXPECT_EQ(walk.name, "walk");
  ASSERT_EQ(walk.channels.size(), 4u); // translation + rotation for each of the 2 bones
  for (const tinygltf::AnimationSampler& s : walk.samplers) {
    EXPECT_EQ(model.accessors[size_t(s.input)].count, 5u);
    EXPECT_EQ(model.accessors[size_t(s.output)].count, 5u);
    EXPECT_EQ(s.interpolation, "LINEAR");
    EXPECT_NEAR(model.accessors[size_t(s.input)].maxValues.at(0), 0.4, 1e-6);
  }
  // LX 20 units engine-forward = SMD -Y = glTF +Z: the root walks 0.508 m toward +Z.
  for (const tinygltf::AnimationChannel& c : walk.channels) {
    if (c.target_node != 0 || c.target_path != "translation") continue;
    std::vector<float> t = accessor_floats(model, walk.samplers[size_t(c.sampler)].output);
    EXPECT_NEAR(t[12] - t[0], 0.0f, 1e-6f);
    EXPECT_NEAR(t[13] - t[1], 0.0f, 1e-6f);
    EXPECT_NEAR(t[14] - t[2], 20.0f * kMetresPerUnit, 1e-6f);
    EXPECT_NEAR(t[8] - t[2], 10.0f * kMetresPerUnit, 1e-6f); // halfway at frame 2 of 4
  }
  EXPECT_EQ(walk.extras.Get("events").Get(0).Get("event").GetNumberAsInt(), 1004);
}

void check_extras(const tinygltf::Model& model) {
  const tinygltf::Value& game = model.scenes.at(0).extras.Get("goldbridge");
  ASSERT_TRUE(game.IsObject());
  EXPECT_EQ(game.Get("model_name").Get<std::string>(), "gltf_test.mdl");
  EXPECT_EQ(game.Get("hitboxes").ArrayLen(), 1u);
  EXPECT_EQ(game.Get("sequences").Get(0).Get("activity").Get<std::string>(), "ACT_WALK");
  EXPECT_EQ(game.Get("eye_position").Get(2).GetNumberAsDouble(), 20.0);
}

void check_all(const std::filesystem::path& file) {
  tinygltf::Model model;
  ASSERT_TRUE(load_gltf(file, model));
  check_skeleton(model);
  check_meshes(model);
  check_materials(model);
  check_animation(model);
  check_extras(model);
}

TEST(GltfWriter, BinaryReadsBackAsTheScene) {
  check_all(export_scene("gltf_glb", "test.glb"));
}

TEST(GltfWriter, TextWithBinAndPngsReadsBackAsTheScene) {
  const std::filesystem::path out = export_scene("gltf_text", "test scene.gltf");
  EXPECT_TRUE(std::filesystem::exists(out.parent_path() / "test scene.bin"));
  EXPECT_TRUE(std::filesystem::exists(out.parent_path() / "test scene_0_mask_masked.png"));
  check_all(out);
}

TEST(GltfWriter, SameSceneGivesSameBytes) {
  for (const char* name : {"a.glb", "a.gltf"}) {
    const std::filesystem::path first = export_scene("gltf_same_1", name);
    const std::filesystem::path second = export_scene("gltf_same_2", name);
    EXPECT_EQ(read_file(first), read_file(second)) << name;
    if (first.extension() == ".gltf") {
      EXPECT_EQ(read_file(first.parent_path() / "a.bin"),
                read_file(second.parent_path() / "a.bin"));
    }
  }
}

// Large textures are encoded on a second thread; the file must not depend on it.
TEST(GltfWriter, TextureThreadGivesSameBytes) {
  Scene scene = gltf_test_scene();
  for (Image& image : scene.images) {
    image.width = image.height = 512;
    image.pixels.resize(512 * 512);
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = uint8_t(i * 7 + i / 512);
  }
  const std::filesystem::path folder = scratch_dir("gltf_texture_thread");
  GltfWriteOptions threaded, single;
  single.texture_thread = false;
  write_gltf(scene, folder / "threaded.glb", threaded);
  write_gltf(scene, folder / "single.glb", single);
  EXPECT_EQ(read_file(folder / "threaded.glb"), read_file(folder / "single.glb"));
  tinygltf::Model model;
  ASSERT_TRUE(load_gltf(folder / "threaded.glb", model));
  ASSERT_FALSE(model.images.empty());
  EXPECT_EQ(model.images[0].width, 512);
}

TEST(GltfWriter, AnimationsNoSequencePlaysAreKept) {
  Scene scene = gltf_test_scene();
  scene.animations.push_back(scene.animations[0]);
  scene.animations.back().name = "idle";
  scene.animations.back().fps = 5.0f;
  const std::filesystem::path out = scratch_dir("gltf_unplayed") / "x.glb";
  write_gltf(scene, out, {});
  tinygltf::Model model;
  ASSERT_TRUE(load_gltf(out, model));
  ASSERT_EQ(model.animations.size(), 2u);
  EXPECT_EQ(model.animations[1].name, "idle");
  EXPECT_EQ(model.animations[1].extras.Get("sequence_index").GetNumberAsInt(), -1);
  EXPECT_NEAR(model.accessors[size_t(model.animations[1].samplers[0].input)].maxValues.at(0), 0.8,
              1e-6);
}

TEST(GltfWriter, RefusesOtherExtensions) {
  EXPECT_THROW(write_gltf(gltf_test_scene(), scratch_dir("gltf_bad") / "x.obj", {}), Error);
}

TEST(GltfWriter, ValidatorFindsNoErrors) {
  const std::filesystem::path glb = export_scene("gltf_valid_glb", "test.glb");
  const std::filesystem::path gltf = export_scene("gltf_valid_text", "test.gltf");
  ValidatorRun run = run_gltf_validator({glb, gltf});
  if (!run.available) {
    if (std::getenv("GOLDBRIDGE_CORPUS")) FAIL() << run.why_not;
    GTEST_SKIP() << run.why_not;
  }
  std::cout << run.output;
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("test.glb: 0 errors, 0 warnings"), std::string::npos) << run.output;
}

} // namespace
} // namespace gb::test
