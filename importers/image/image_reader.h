// Image files through OpenImageIO: whatever it reads (PNG, JPEG, TGA, BMP, WebP, ...) becomes
// an RGBA8 scene Image, the first row at the top. Grey, grey+alpha and RGB gain the missing
// channels (alpha 255 when absent); 16-bit and float samples are converted to 8 bits. Alpha
// is kept unassociated (as the file stores it), so colours under transparent pixels survive.
// Only the first subimage (and mip level) is read.
#pragma once

#include "core/scene.h"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace gb {

// Errors: gb::Error naming the file (unreadable, unknown format, width or height 0, more than
// kMaxSourceImageSide pixels on a side: a PNG or JPEG header saying so is refused at its byte
// before anything is decoded).
Image read_image(const std::filesystem::path& path);

// Same from bytes in memory (embedded FBX/glTF textures): `name` names the image in messages,
// gives the format hint (its extension) and becomes Image::name.
Image decode_image(std::span<const uint8_t> bytes, const std::string& name);

} // namespace gb
