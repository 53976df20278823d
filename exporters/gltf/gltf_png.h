// Scene images as PNG bytes (libpng, no time or text chunks, so the bytes are deterministic).
#pragma once

#include "core/scene.h"

#include <cstdint>
#include <vector>

namespace gb::gltf {

// RGBA PNG of `image`. Indexed8 pixels take their palette colour; with `masked`, palette index
// 255 becomes fully transparent (the engine's masked texture rule) and every other texel
// opaque. Throws gb::Error when the pixel count does not match width * height.
std::vector<uint8_t> encode_png(const Image& image, bool masked);

} // namespace gb::gltf
