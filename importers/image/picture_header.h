// The width and height a PNG or JPEG says it has, read from its header before anything is
// decoded, so that a damaged or hostile header (0 x 0, 100000 x 1, 60000 x 60000) is refused
// at its byte instead of being decoded, resampled or allocated.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace gb {

// The longest side a source image (PNG, JPEG, ... of a glTF, FBX or OBJ) may have. A longer
// one is a damaged header, not a texture: GoldSrc textures are resized to 512 at most.
constexpr int kMaxSourceImageSide = 16384;

// The pixels all images of one model may hold together before any is decoded (the default of
// --max-pixels): 64 megapixels of 2^20, so that one legal 8192 x 8192 texture fits exactly.
constexpr uint64_t kDefaultMaxModelPixels = uint64_t(64) << 20;

struct PictureHeader {
  const char* format = ""; // "PNG" or "JPEG"
  uint32_t width = 0;
  uint32_t height = 0;
  size_t size_offset = 0; // byte of the width (PNG) or height (JPEG) field
};

// The header of a PNG (its IHDR) or a baseline/progressive JPEG (its first SOF marker); empty
// for anything else, and for a JPEG whose markers end before a SOF.
std::optional<PictureHeader> read_picture_header(std::span<const uint8_t> bytes);

// Empty when `bytes` are not a PNG or JPEG or say a size within 1..kMaxSourceImageSide on
// both sides; else "byte N of the PNG: <what is wrong>".
std::string picture_size_problem(std::span<const uint8_t> bytes);

} // namespace gb
