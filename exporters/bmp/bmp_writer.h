// BMP writer for 8-bit indexed images: 40-byte header, 256-entry palette, bottom-up rows
// padded to 4 bytes. What studiomdl and every GoldSrc tool reads.
#pragma once

#include "core/scene.h"

#include <string>

namespace gb {

// Throws gb::Error when the image is not Indexed8 or its pixel count does not match.
std::string write_bmp(const Image& image);

} // namespace gb
