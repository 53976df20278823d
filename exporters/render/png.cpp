// The picture as PNG, through the glTF exporter's libpng encoder (one PNG writer in the project).
#include "exporters/render/render.h"

#include "core/scene.h"
#include "exporters/gltf/gltf_png.h"

namespace gb::render {

std::vector<uint8_t> encode_png(const RgbaImage& image) {
  Image rgba;
  rgba.name = "render";
  rgba.width = image.width;
  rgba.height = image.height;
  rgba.format = PixelFormat::Rgba8;
  rgba.pixels = image.pixels;
  return gltf::encode_png(rgba, false);
}

} // namespace gb::render
