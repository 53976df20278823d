// Vertex colours baked into textures (issue #17 §2): the Blender kit tree coloured only by
// COLOR_0 (fixtures/blender/kit_tree.glb) converted and compiled, then every triangle of the
// compiled model looked up in its texture as the engine does (s, t -> texel -> palette);
// the corpus' quad_skin (untextured COLOR_0) too; and the textured case on built scenes.
#include "core/textures/vertex_colors.h"
#include "importers/gltf/tiny_gltf_include.h"
#include "tests/convert_to_hl/convert_support.h"
#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace gb::test {
namespace {

namespace fs = std::filesystem;
using Rgb = std::array<int, 3>;

int srgb_byte(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  const double s = linear <= 0.0031308 ? linear * 12.92 : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return int(std::lround(s * 255.0));
}

// Triangles per colour of the file's own COLOR_0 (each triangle's first corner, 8-bit sRGB),
// read with tinygltf: the tree's faces are flat-coloured.
std::map<Rgb, int> source_triangle_colours(const fs::path& file) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, file.string())) << error;
  std::map<Rgb, int> counts;
  for (const tinygltf::Mesh& mesh : model.meshes)
    for (const tinygltf::Primitive& p : mesh.primitives) {
      const tinygltf::Accessor& colours = model.accessors[size_t(p.attributes.at("COLOR_0"))];
      const tinygltf::Accessor& indices = model.accessors[size_t(p.indices)];
      EXPECT_EQ(colours.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
      EXPECT_EQ(indices.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
      const auto bytes = [&](const tinygltf::Accessor& a) {
        const tinygltf::BufferView& view = model.bufferViews[size_t(a.bufferView)];
        return model.buffers[size_t(view.buffer)].data.data() + view.byteOffset + a.byteOffset;
      };
      const auto* colour = reinterpret_cast<const uint16_t*>(bytes(colours));
      const auto* index = reinterpret_cast<const uint16_t*>(bytes(indices));
      for (size_t t = 0; t + 2 < indices.count; t += 3) {
        const size_t v = index[t];
        Rgb rgb;
        for (int c = 0; c < 3; ++c) rgb[size_t(c)] = srgb_byte(colour[v * 4 + size_t(c)] / 65535.0);
        ++counts[rgb];
      }
    }
  return counts;
}

// Triangles per colour the engine shows: each strip or fan reads one texel at all its corners.
std::map<Rgb, int> compiled_triangle_colours(const compiled::Model& model) {
  std::map<Rgb, int> counts;
  for (const compiled::BodyPart& part : model.body_parts)
    for (const compiled::SubModel& sub : part.models)
      for (const compiled::Mesh& mesh : sub.meshes) {
        const compiled::Texture& texture =
            model.textures[size_t(model.skin_families[0][size_t(mesh.skin_ref)])];
        for (const compiled::TriangleCommand& command : mesh.commands) {
          const auto& first = command.corners.front();
          for (const auto& corner : command.corners) {
            EXPECT_EQ(corner.s, first.s) << "a triangle shows one colour";
            EXPECT_EQ(corner.t, first.t) << "a triangle shows one colour";
          }
          const int x = std::clamp(int(first.s), 0, texture.width - 1);
          const int y = std::clamp(int(first.t), 0, texture.height - 1);
          const uint8_t entry = texture.pixels[size_t(y) * size_t(texture.width) + size_t(x)];
          const Rgb rgb{texture.palette[entry * 3u], texture.palette[entry * 3u + 1],
                        texture.palette[entry * 3u + 2]};
          counts[rgb] += int(command.corners.size()) - 2;
        }
      }
  return counts;
}

void expect_same_colours(const std::map<Rgb, int>& got, const std::map<Rgb, int>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (auto g = got.begin(), w = want.begin(); w != want.end(); ++g, ++w) {
    for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(g->first[c], w->first[c], 1) << "channel " << c;
    EXPECT_EQ(g->second, w->second)
        << "triangles of colour " << w->first[0] << "," << w->first[1] << "," << w->first[2];
  }
}

bool has_line(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& line : lines)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

TEST(VertexColours, KitTreeLooksInTheEngineAsInBlender) {
  const fs::path input = source_dir() / "fixtures" / "blender" / "kit_tree.glb";
  const Conversion c = convert_to_mdl(input, scratch_dir("vertex_colours_tree"));
  const std::map<Rgb, int> want = source_triangle_colours(input);
  EXPECT_EQ(want.size(), 5u); // make_fixtures.py's TREE_COLOURS
  expect_same_colours(compiled_triangle_colours(c.model), want);
  ASSERT_EQ(c.model.textures.size(), 1u);
  EXPECT_EQ(c.model.textures[0].width, 32); // 4 x 2 blocks of 8 texels
  EXPECT_EQ(c.model.textures[0].height, 16);
  for (const std::string& line : c.report.lines) std::printf("%s\n", line.c_str());
  EXPECT_TRUE(has_line(c.report.lines, "palette texture of 5 colours"));
}

TEST(VertexColours, CorpusQuadSkinGetsItsColours) {
  GB_REQUIRE_CORPUS(corpus);
  const fs::path input = corpus / "gltf" / "quad_skin" / "quad_skin.glb";
  const Conversion c = convert_to_mdl(input, scratch_dir("vertex_colours_quad"));
  for (const std::string& line : c.report.lines) std::printf("%s\n", line.c_str());
  EXPECT_TRUE(has_line(c.report.lines, "vertex-coloured triangles baked into a"));
  EXPECT_FALSE(compiled_triangle_colours(c.model).empty());
}

// A quad of two triangles, red and green corners, on a white 8x8 texture.
Scene textured_quad(bool overlapping) {
  Scene scene;
  scene.bones.push_back(Bone{});
  Image white;
  white.name = "white.png";
  white.format = PixelFormat::Rgba8;
  white.width = white.height = 8;
  white.pixels.assign(8 * 8 * 4, 255);
  scene.images.push_back(white);
  Material material;
  material.name = "paint";
  material.image = 0;
  scene.materials.push_back(material);
  Mesh mesh;
  const glm::vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const glm::vec4 colour[2] = {{1, 0, 0, 1}, {0, 1, 0, 1}};
  const int corners[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (int t = 0; t < 2; ++t) {
    Triangle triangle;
    triangle.vertex_colored = true;
    for (int k = 0; k < 3; ++k) {
      Vertex& v = triangle.corners[size_t(k)];
      // Overlapping: the second triangle's uvs are the first's.
      v.uv = uv[overlapping ? corners[0][k] : corners[t][k]];
      v.position = glm::vec3(uv[corners[t][k]], 0.0f);
      v.color = colour[t];
    }
    mesh.triangles.push_back(triangle);
  }
  scene.meshes.push_back(mesh);
  return scene;
}

TEST(VertexColours, TexturedColoursMultiplyIntoACopyOfTheTexture) {
  Scene scene = textured_quad(false);
  std::vector<std::string> report;
  bake_vertex_colors(scene, &report);
  ASSERT_EQ(report.size(), 1u);
  EXPECT_NE(report[0].find("multiplied into a copy of texture 'white.png'"), std::string::npos)
      << report[0];
  ASSERT_EQ(scene.images.size(), 2u);
  EXPECT_EQ(scene.images[0].pixels, std::vector<uint8_t>(8 * 8 * 4, 255)) << "source kept";
  const Image& baked = scene.images[size_t(scene.materials[0].image)];
  // Below the diagonal (v < u in scene uvs: lower right in the image) red, above it green.
  const auto texel = [&](int x, int y) { return &baked.pixels[size_t(y * 8 + x) * 4]; };
  EXPECT_EQ(texel(6, 6)[0], 255);
  EXPECT_EQ(texel(6, 6)[1], 0);
  EXPECT_EQ(texel(1, 1)[0], 0);
  EXPECT_EQ(texel(1, 1)[1], 255);
}

TEST(VertexColours, OverlappingUvsKeepTheTextureWithAWarning) {
  Scene scene = textured_quad(true);
  std::vector<std::string> report;
  bake_vertex_colors(scene, &report);
  ASSERT_EQ(report.size(), 1u);
  EXPECT_NE(report[0].find("not baked"), std::string::npos) << report[0];
  EXPECT_NE(report[0].find("overlapping"), std::string::npos) << report[0];
  EXPECT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.materials[0].image, 0);
}

} // namespace
} // namespace gb::test

namespace gb::test {
namespace {

TEST(VertexColours, ManyTrianglesOverOneTextureAreRefusedWithoutRasterisingThem) {
  // A hostile file's worth: 200000 triangles each spanning the whole 2048x2048 texture would
  // be 10^12 texel visits; the uv boxes are summed first and the bake is refused.
  Scene scene = textured_quad(false);
  Image& big = scene.images[0];
  big.width = big.height = 2048;
  big.pixels.assign(size_t(2048) * 2048 * 4, 255);
  const Triangle first = scene.meshes[0].triangles[0];
  scene.meshes[0].triangles.assign(200000, first);
  std::vector<std::string> report;
  bake_vertex_colors(scene, &report);
  ASSERT_EQ(report.size(), 1u);
  EXPECT_NE(report[0].find("cover the texture many times over"), std::string::npos) << report[0];
  EXPECT_EQ(scene.materials[0].image, 0);
}

} // namespace
} // namespace gb::test
