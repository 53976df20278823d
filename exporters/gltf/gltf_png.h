// Scene images as PNG bytes (libpng, no time or text chunks, so the bytes are deterministic).
#pragma once

#include "core/scene.h"
#include "exporters/gltf/gltf_document.h"

#include <cstdint>
#include <future>
#include <vector>

namespace gb::gltf {

// PNG of `image`. Indexed8 pixels stay indices: a palette PNG with all 256 colours (a quarter
// of the bytes of RGBA to compress); with `masked`, a tRNS chunk makes palette index 255 fully
// transparent (the engine's masked texture rule) and every other texel opaque. Rgba8 images
// are written as RGBA. Throws gb::Error when the pixel count does not match width * height.
std::vector<uint8_t> encode_png(const Image& image, bool masked);

// The PNGs of `images` (their source and masked), in order. Large textures are encoded on a
// second thread while the caller builds the rest of the document; the bytes are the same
// either way. An encoding error is thrown by finish_png_encoding.
using PngEncoding = std::future<std::vector<std::vector<uint8_t>>>;
PngEncoding start_png_encoding(const std::vector<ImageFile>& images, bool may_use_a_thread);
void finish_png_encoding(PngEncoding& encoding, std::vector<ImageFile>& images);

} // namespace gb::gltf
