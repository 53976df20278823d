// make_textures_indexed and base_color_image on a small scene.
#include "core/textures/base_color.h"
#include "core/textures/image_compare.h"
#include "core/textures/scene_textures.h"
#include "core/textures/srgb.h"
#include "tests/textures/test_images.h"

#include <cmath>

#include <gtest/gtest.h>

namespace gb {
namespace {

using test::indexed_image;
using test::make_rgba;
using test::Texel;
using test::texel_at;

TEST(BaseColor, EncodesLinearFactorAsSrgb) {
  const Image image = base_color_image({0.5f, 0.2159f, 1.0f, 0.25f}, "paint");
  EXPECT_EQ(image.name, "paint");
  EXPECT_EQ(image.width, 8);
  EXPECT_EQ(image.height, 8);
  ASSERT_EQ(image.format, PixelFormat::Rgba8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(texel_at(image, x, y), (Texel{188, 128, 255, 64}));
}

TEST(BaseColor, OutOfRangeFactorsAreClamped) {
  const Image image = base_color_image({2.0f, -1.0f, std::nanf(""), 1.5f}, "x");
  EXPECT_EQ(texel_at(image, 3, 3), (Texel{255, 0, 0, 255}));
}

TEST(BaseColor, MultiplyByOneIsIdentity) {
  const Image rgba = make_rgba(16, 16, [](int x, int y) {
    return Texel{uint8_t(x * 16 + y), uint8_t(255 - x * 16 - y), uint8_t(x * y), uint8_t(y * 16)};
  });
  EXPECT_EQ(multiply_base_color(rgba, glm::vec4(1.0f)), rgba);
}

Material material(const std::string& name, int image, glm::vec4 factor = glm::vec4(1.0f),
                  uint32_t flags = 0) {
  Material m;
  m.name = name;
  m.image = image;
  m.base_color = factor;
  m.flags = flags;
  return m;
}

// A gradient with more colours than a palette holds, 37x35.
Image gradient() {
  return make_rgba(
      37, 35,
      [](int x, int y) {
        return Texel{uint8_t(x * 7), uint8_t(y * 7), uint8_t(128 + x - y), 255};
      },
      "grad.png");
}

// 16x16 grey with a transparent corner.
Image cutout() {
  return make_rgba(
      16, 16,
      [](int x, int y) {
        return x < 4 && y < 4 ? Texel{0, 0, 0, 0} : Texel{200, 200, 200, 255};
      },
      "leaf.png");
}

struct Fixture {
  Scene scene;
  Image indexed = indexed_image("skin.bmp", 20, 12);
  Fixture() {
    scene.images = {gradient(), indexed,
                    make_rgba(
                        4, 4, [](int, int) { return Texel{}; }, "unused.png"),
                    cutout()};
    scene.materials = {
        material("a", 0, glm::vec4(1.0f), kMasked), // not transparent: the flag goes
        material("b", 0),                           // shares a's image and factor
        material("paint", -1, {0.5f, 0.2159f, 1.0f, 1.0f}),
        material("skin", 1, {0.1f, 0.1f, 0.1f, 1.0f}, kChrome), // indexed: left as it is
        material("leaf", 3, {0.5f, 0.5f, 0.5f, 1.0f}),
        material("red", 0, {1.0f, 0.0f, 0.0f, 1.0f}), // same image, other factor: a copy
    };
  }
};

TEST(SceneTextures, EveryMaterialEndsIndexed) {
  Fixture f;
  std::vector<std::string> report;
  make_textures_indexed(f.scene, {}, &report);
  Scene& scene = f.scene;

  // grad, grad copy, skin.bmp, leaf, paint; unused.png dropped.
  ASSERT_EQ(scene.images.size(), 5u);
  ASSERT_EQ(report.size(), 5u);
  for (const Material& m : scene.materials) {
    ASSERT_GE(m.image, 0);
    ASSERT_LT(size_t(m.image), scene.images.size());
    EXPECT_EQ(scene.images[size_t(m.image)].format, PixelFormat::Indexed8) << m.name;
  }
  for (const Image& image : scene.images) EXPECT_NE(image.name, "unused.png");

  const Image& grad = scene.images[size_t(scene.materials[0].image)];
  EXPECT_EQ(scene.materials[1].image, scene.materials[0].image);
  EXPECT_EQ(grad.name, "grad.png");
  EXPECT_EQ(grad.width, 32);
  EXPECT_EQ(grad.height, 32);
  EXPECT_EQ(scene.materials[0].flags & kMasked, 0u);
  EXPECT_EQ(report[0].rfind("grad.png 37x35 -> 32x32, ", 0), 0u) << report[0];

  EXPECT_EQ(scene.images[size_t(scene.materials[3].image)], f.indexed);
  EXPECT_EQ(scene.materials[3].flags, uint32_t(kChrome));
  EXPECT_EQ(report[2], "skin.bmp 20x12, 8-bit, kept");
  EXPECT_EQ(report[3], "leaf.png 16x16 -> 16x16, 2 colours, masked");
  EXPECT_EQ(report[4], "paint (base colour) 8x8 -> 8x8, 1 colour");
  EXPECT_NE(report[1].find(", as grad_2.png"), std::string::npos) << report[1];
}

TEST(SceneTextures, FactorsAreMultipliedIntoTexels) {
  Fixture f;
  make_textures_indexed(f.scene, {});
  const Scene& scene = f.scene;

  // leaf: grey 200 (linear 0.578) times 0.5 -> linear 0.289 -> sRGB 146; corner masked.
  const Material& leaf = scene.materials[4];
  EXPECT_NE(leaf.flags & kMasked, 0u);
  const Image leaf_rgba = indexed_to_rgba(scene.images[size_t(leaf.image)], true);
  EXPECT_EQ(texel_at(leaf_rgba, 0, 0), (Texel{0, 0, 0, 0}));
  EXPECT_EQ(texel_at(leaf_rgba, 10, 10), (Texel{146, 146, 146, 255}));

  // red: the gradient with green and blue removed, under its own name.
  const Image& red = scene.images[size_t(scene.materials[5].image)];
  EXPECT_NE(scene.materials[5].image, scene.materials[0].image);
  EXPECT_EQ(red.name, "grad_2.png");
  const Image red_rgba = indexed_to_rgba(red, false);
  for (size_t i = 0; i < red_rgba.pixels.size(); i += 4) {
    ASSERT_EQ(red_rgba.pixels[i + 1], 0);
    ASSERT_EQ(red_rgba.pixels[i + 2], 0);
  }

  // paint: a base-colour texture of one colour.
  const Image& paint = scene.images[size_t(scene.materials[2].image)];
  EXPECT_EQ(paint.name, "paint");
  EXPECT_EQ(paint.width, 8);
  const Image paint_rgba = indexed_to_rgba(paint, false);
  EXPECT_EQ(texel_at(paint_rgba, 5, 2), (Texel{188, 128, 255, 255}));
}

TEST(SceneTextures, MaxSizeAndImageOrder) {
  Fixture f;
  TextureOptions options;
  options.max_size = 16;
  make_textures_indexed(f.scene, options);
  const Scene& scene = f.scene;
  // Source order kept (grad before skin before leaf), copies after their source, base
  // colours last.
  ASSERT_EQ(scene.images.size(), 5u);
  EXPECT_EQ(scene.images[0].name, "grad.png");
  EXPECT_EQ(scene.images[1].name, "grad_2.png");
  EXPECT_EQ(scene.images[2].name, "skin.bmp");
  EXPECT_EQ(scene.images[3].name, "leaf.png");
  EXPECT_EQ(scene.images[4].name, "paint");
  EXPECT_EQ(scene.images[0].width, 16);
  EXPECT_EQ(scene.images[0].height, 16);
}

TEST(SceneTextures, RunTwiceGivesTheSameScene) {
  Fixture first, second;
  make_textures_indexed(first.scene, {});
  make_textures_indexed(second.scene, {});
  EXPECT_EQ(first.scene, second.scene);
  // A second pass finds only Indexed8 images and changes nothing.
  Scene again = first.scene;
  make_textures_indexed(again, {});
  EXPECT_EQ(again, first.scene);
}

} // namespace
} // namespace gb
