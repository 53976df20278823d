#include "core/textures/base_color.h"

#include "core/textures/srgb.h"
#include "core/textures/texture_checks.h"

namespace gb {

Image base_color_image(const glm::vec4& linear_rgba, const std::string& name) {
  Image image;
  image.name = name;
  image.width = kBaseColorSize;
  image.height = kBaseColorSize;
  image.format = PixelFormat::Rgba8;
  image.palette_colors = 0;
  const uint8_t texel[4] = {linear_to_srgb(linear_rgba.r), linear_to_srgb(linear_rgba.g),
                            linear_to_srgb(linear_rgba.b), unit_to_byte(linear_rgba.a)};
  for (int i = 0; i < kBaseColorSize * kBaseColorSize; ++i)
    image.pixels.insert(image.pixels.end(), texel, texel + 4);
  return image;
}

Image multiply_base_color(const Image& rgba, const glm::vec4& linear_rgba) {
  require_rgba8(rgba, "base colour");
  Image out = rgba;
  for (size_t i = 0; i < out.pixels.size(); i += 4) {
    for (int c = 0; c < 3; ++c)
      out.pixels[i + c] = linear_to_srgb(srgb_to_linear(out.pixels[i + c]) * linear_rgba[c]);
    out.pixels[i + 3] = unit_to_byte(out.pixels[i + 3] / 255.0f * linear_rgba.a);
  }
  return out;
}

} // namespace gb
