// Images the texture tests build or decode.
#pragma once

#include "core/scene.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>

namespace gb::test {

using Texel = std::array<uint8_t, 4>;

// A width x height Rgba8 image whose texel (x, y) is texel(x, y).
Image make_rgba(int width, int height, const std::function<Texel(int, int)>& texel,
                const std::string& name = "test.png");

// A width x height Indexed8 image of varied indices and palette.
Image indexed_image(const std::string& name, int width, int height);

Texel texel_at(const Image& rgba, int x, int y);

// A file decoded by OpenImageIO to Rgba8 (grey and RGB get alpha 255).
Image read_rgba(const std::filesystem::path& path);

} // namespace gb::test
