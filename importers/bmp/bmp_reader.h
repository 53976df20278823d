// BMP reader for Half-Life textures: 8-bit palettised, uncompressed, 40-byte
// BITMAPINFOHEADER (what studiomdl accepts), palette kept exactly, biClrUsed honoured.
// Also reads 24/32-bit uncompressed BMPs as RGBA8. Every offset and size is checked against
// the file size; errors name the file and the byte offset.
#pragma once

#include "core/scene.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace gb {

Image parse_bmp(std::string_view bytes, const std::string& file_name);
Image read_bmp(const std::filesystem::path& path);

} // namespace gb
